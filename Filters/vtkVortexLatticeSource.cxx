#include "vtkVortexLatticeSource.h"

#include "SonicFieldAccess.h"
#include "SonicLargeArrays.h"
#include "SonicVortexOutputs.h"

#include "LatticeSampling.h"
#include "VortexLattice.h"

#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

vtkStandardNewMacro(vtkVortexLatticeSource);

namespace
{
namespace vx = sonicvolume::vortex;

// The lattice, core and symmetry-break properties; the anchor is origin + LatticeOffset.
vx::LatticeParameters ParametersOf(vtkVortexLatticeSource* self, const double origin[2])
{
  vx::LatticeParameters p;
  p.model = self->GetModel() == vtkVortexLatticeSource::LOW_FIELD ? vx::LatticeModel::LowField
                                                                  : vx::LatticeModel::LowestLandauLevel;
  p.type = static_cast<vx::LatticeType>(self->GetLatticeType());
  p.b = self->GetMagneticField();
  p.customL1 = self->GetCustomL1();
  p.customS = self->GetCustomShift();
  p.stretch = self->GetStretch();
  p.shear = self->GetShear();
  p.kappa = self->GetKappa();
  p.anchor[0] = origin[0] + self->GetLatticeOffset()[0];
  p.anchor[1] = origin[1] + self->GetLatticeOffset()[1];
  p.profile = self->GetCoreProfile() == vtkVortexLatticeSource::CLEM ? vx::CoreProfile::Clem : vx::CoreProfile::Pade;
  p.clemXiV = self->GetClemCoreSize();
  p.coreEllipticity = self->GetCoreEllipticity();
  p.coreAngle = self->GetCoreAngle() * 3.14159265358979323846 / 180.0;
  p.cutoff = self->GetCoreCutoff();
  p.displacement[0] = self->GetDisplacement()[0];
  p.displacement[1] = self->GetDisplacement()[1];
  p.displaceNearPoint = self->GetDisplaceNearPoint();
  p.displacedPoint[0] = self->GetDisplacedVortexPoint()[0];
  p.displacedPoint[1] = self->GetDisplacedVortexPoint()[1];
  p.randomSigma = self->GetRandomDisplacement();
  p.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(self->GetRandomSeed()));
  return p;
}
} // namespace

vtkVortexLatticeSource::vtkVortexLatticeSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

int vtkVortexLatticeSource::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

vtkTypeBool vtkVortexLatticeSource::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return sonicvolume::adapter::ReportingOutOfMemory(this, "Vortex Lattice",
      [&] { return this->RequestData(request, inputVector, outputVector); });
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

bool vtkVortexLatticeSource::MakeGrid(int dims[2], double spacing[2], double origin[2], bool report)
{
  origin[0] = this->Origin[0];
  origin[1] = this->Origin[1];
  vx::LatticeGridRequest request;
  request.fitToUnitCells = this->FitToUnitCells;
  request.type = static_cast<vx::LatticeType>(this->LatticeType);
  request.b = this->MagneticField;
  request.customL1 = this->CustomL1;
  request.customShift = this->CustomShift;
  request.stretch = this->Stretch;
  request.shear = this->Shear;
  for (int c = 0; c < 2; ++c)
  {
    request.unitCells[c] = this->UnitCells[c];
    request.pointsPerCell[c] = this->PointsPerCell[c];
    request.dimensions[c] = this->Dimensions[c];
    request.spacing[c] = this->Spacing[c];
  }
  request.layers = this->NumberOfLayers;
  std::string error;
  if (!vx::PlanLatticeGrid(request, dims, spacing, error))
  {
    if (report)
    {
      vtkErrorMacro("Vortex Lattice: " << error << ".");
    }
    return false;
  }
  return true;
}

int vtkVortexLatticeSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  int dims[2] = { 2, 2 };
  double spacing[2] = { 1, 1 }, origin[2] = { 0, 0 };
  if (!this->MakeGrid(dims, spacing, origin, false))
  {
    dims[0] = dims[1] = 2; // RequestData reports the error
  }
  const int layers = std::max(1, this->NumberOfLayers);
  const double dz = vx::LayerSpacingOf(this->LayerSpacing, spacing);
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, layers - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double s3[3] = { spacing[0], spacing[1], dz };
  const double o3[3] = { origin[0], origin[1], 0.0 };
  info->Set(vtkDataObject::SPACING(), s3, 3);
  info->Set(vtkDataObject::ORIGIN(), o3, 3);
  // Each piece is generated alone (RequestData), so a distributed pipeline pays for its piece.
  info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

int vtkVortexLatticeSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* truthOut = vtkPolyData::GetData(outputVector, 1);
  if (!image || !truthOut)
  {
    return 0;
  }
  int dims[2];
  double spacing[2], origin[2];
  if (!this->MakeGrid(dims, spacing, origin, true))
  {
    return 0;
  }
  if (this->NumberOfLayers < 1 || this->NumberOfLayers > 4096) // the XML's range
  {
    vtkErrorMacro("Vortex Lattice: NumberOfLayers must be in 1..4096, got " << this->NumberOfLayers << ".");
    return 0;
  }
  if (this->RelaxationSteps < 0)
  {
    vtkErrorMacro("Vortex Lattice: RelaxationSteps must not be negative.");
    return 0;
  }

  const vx::LatticeParameters p = ParametersOf(this, origin);
  vx::Grid2D grid;
  grid.nx = dims[0];
  grid.ny = dims[1];
  grid.origin[0] = origin[0];
  grid.origin[1] = origin[1];
  grid.spacing[0] = spacing[0];
  grid.spacing[1] = spacing[1];

  const bool relax = this->RelaxationSteps > 0;
  const bool periodic =
    vx::RelaxesOnTorus(p, this->RelaxationSteps, this->PeriodicRelaxation, this->FitToUnitCells);
  if (relax && this->PeriodicRelaxation && !periodic)
  {
    vtkWarningMacro("Vortex Lattice: magnetic periodic boundaries need the LLL model on whole "
                    "unit cells (FitToUnitCells); relaxing with open boundaries (n.D psi = 0).");
  }
  // The piece asked for (the whole extent serially). Without relaxation every point's value
  // depends on the settings and its neighbours only, so the piece alone is made; the TDGL
  // relaxation couples every point of the plane, so it relaxes the whole plane on each rank and
  // keeps its piece.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, std::max(1, this->NumberOfLayers) - 1 };
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  }
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4] || extent[0] < 0 ||
    extent[1] >= dims[0] || extent[2] < 0 || extent[3] >= dims[1])
  {
    image->Initialize(); // an empty piece
    this->GeneratedPoints = 0;
    return 1;
  }
  const int piece[4] = { extent[0], extent[1], extent[2], extent[3] };
  const double generationShare = relax ? 0.2 : 0.9;
  auto progress = [this, generationShare](double done) {
    this->UpdateProgress(generationShare * done);
    return !this->GetAbortExecute();
  };
  std::string error;
  vx::GeneratedLattice lattice;
  vx::LatticePlane plane;
  vx::Grid2D pieceGrid;
  if (!relax)
  {
    if (!vx::SamplePiece(p, grid, piece, lattice, plane, pieceGrid, error, progress))
    {
      vtkErrorMacro("Vortex Lattice: " << error << ".");
      return 0;
    }
    for (const std::string& w : lattice.warnings)
    {
      vtkWarningMacro("Vortex Lattice: " << w << ".");
    }
    this->GeneratedPoints = static_cast<vtkIdType>(lattice.field.grid.Size());
  }
  else
  {
    if (!vx::GenerateSeed(p, grid, periodic, lattice, error, progress))
    {
      vtkErrorMacro("Vortex Lattice: " << error << ".");
      return 0;
    }
    for (const std::string& w : lattice.warnings)
    {
      vtkWarningMacro("Vortex Lattice: " << w << ".");
    }
    this->GeneratedPoints = static_cast<vtkIdType>(lattice.field.grid.Size());
    vx::TDGLParameters tp;
    tp.steps = this->RelaxationSteps;
    tp.dt = this->TimeStep;
    vx::TDGLReport report;
    auto relaxProgress = [this](double done) {
      this->UpdateProgress(0.2 + 0.75 * done);
      return !this->GetAbortExecute();
    };
    if (!vx::RelaxTDGL(lattice.field, tp, report, error, relaxProgress))
    {
      vtkErrorMacro("Vortex Lattice: " << error << ".");
      return 0;
    }
    if (report.clamped)
    {
      vtkWarningMacro("Vortex Lattice: the TDGL time step " << this->TimeStep
                                                           << " exceeds the explicit stability limit h^2/4 = "
                                                           << report.dtLimit << "; clamped to the limit.");
    }
    if (report.aborted)
    {
      return 0;
    }
    // The current (on the torus when periodic), then the closed grid, then the piece.
    vx::SampleOnClosedGrid(lattice, grid, periodic, plane);
    vx::CropPlane(plane, grid, piece, pieceGrid);
  }
  // Output 0: the field, extruded along z, with the record in its field data.
  sonicvolume::adapter::WriteLatticeField(image, plane, pieceGrid, extent[5] - extent[4] + 1,
    vx::LayerSpacingOf(this->LayerSpacing, spacing), this->DoublePrecision);
  image->SetExtent(extent); // the same points, at their place in the whole extent
  const std::size_t nonFinite = vx::CountNonFinite(plane.psi);
  if (nonFinite > 0)
  {
    vtkWarningMacro("Vortex Lattice: " << nonFinite << " of " << pieceGrid.Size()
                                       << " points of the plane's piece have a non-finite psi2 (NaN or "
                                          "Inf); check the parameters (e.g. RandomDisplacement "
                                       << this->RandomDisplacement << ", MagneticField "
                                       << this->MagneticField << ").");
  }
  vtkFieldData* fd = image->GetFieldData();
  sonicvolume::adapter::WriteLatticeRecord(fd, lattice, p, grid, this->RelaxationSteps);

  // Output 1: the true vortices, of the whole grid, on piece 0 only (once over the ranks).
  // The piece number of the request (the image's: the truth port may not have been asked).
  const bool firstPiece = !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) ||
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) == 0;
  sonicvolume::adapter::WriteLatticeTruth(
    truthOut, firstPiece ? lattice.truth : std::vector<vx::TrueVortex>(), !relax, fd);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkVortexLatticeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Model: " << this->Model << "\n";
  os << indent << "LatticeType: " << this->LatticeType << "\n";
  os << indent << "MagneticField: " << this->MagneticField << "\n";
  os << indent << "Stretch: " << this->Stretch << " Shear: " << this->Shear << "\n";
  os << indent << "Displacement: " << this->Displacement[0] << " " << this->Displacement[1] << "\n";
  os << indent << "RandomDisplacement: " << this->RandomDisplacement << " seed " << this->RandomSeed << "\n";
  os << indent << "FitToUnitCells: " << this->FitToUnitCells << "\n";
  os << indent << "NumberOfLayers: " << this->NumberOfLayers << "\n";
  os << indent << "RelaxationSteps: " << this->RelaxationSteps << "\n";
}
