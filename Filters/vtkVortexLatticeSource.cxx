#include "vtkVortexLatticeSource.h"

#include "SonicLargeArrays.h"
#include "SonicFieldAccess.h"

#include "VortexLattice.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <cmath>
#include <new>
#include <string>

vtkStandardNewMacro(vtkVortexLatticeSource);

namespace
{
namespace vx = sonicvolume::vortex;

constexpr double MaximumPoints = 64.0 * 1024 * 1024;

vtkSmartPointer<vtkDataArray> MakeArray(bool doublePrecision, const char* name, int components, vtkIdType tuples)
{
  vtkSmartPointer<vtkDataArray> a;
  if (doublePrecision)
  {
    a = vtkSmartPointer<vtkDoubleArray>::New();
  }
  else
  {
    a = vtkSmartPointer<vtkFloatArray>::New();
  }
  a->SetName(name);
  a->SetNumberOfComponents(components);
  if (!sonicvolume::adapter::AllocateTuples(a, tuples))
  {
    throw std::bad_alloc(); // VTK reported the failed allocation; ProcessRequest says why
  }
  return a;
}

void AddDouble(vtkFieldData* fd, const char* name, std::initializer_list<double> values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  for (double v : values)
  {
    a->InsertNextValue(v);
  }
  fd->AddArray(a);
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
  if (this->FitToUnitCells)
  {
    vx::LatticeGeometry g;
    std::string error;
    if (!vx::ResolveLattice(static_cast<vx::LatticeType>(this->LatticeType), this->MagneticField,
          this->CustomL1, this->CustomShift, this->Stretch, this->Shear, g, error))
    {
      if (report)
      {
        vtkErrorMacro("Vortex Lattice: " << error << ".");
      }
      return false;
    }
    if (this->UnitCells[0] < 1 || this->UnitCells[1] < 1 || this->PointsPerCell[0] < 2 ||
      this->PointsPerCell[1] < 2)
    {
      if (report)
      {
        vtkErrorMacro("Vortex Lattice: UnitCells must be at least 1 x 1 and PointsPerCell at "
                      "least 2 x 2; got "
          << this->UnitCells[0] << " x " << this->UnitCells[1] << " and " << this->PointsPerCell[0]
          << " x " << this->PointsPerCell[1] << ".");
      }
      return false;
    }
    const double nx = static_cast<double>(this->UnitCells[0]) * this->PointsPerCell[0] + 1;
    const double ny = static_cast<double>(this->UnitCells[1]) * this->PointsPerCell[1] + 1;
    if (nx * ny * std::max(1, this->NumberOfLayers) > MaximumPoints)
    {
      if (report)
      {
        vtkErrorMacro("Vortex Lattice: " << nx << " x " << ny << " x " << this->NumberOfLayers
                                         << " points is more than the limit of 64 Mi points.");
      }
      return false;
    }
    dims[0] = static_cast<int>(nx);
    dims[1] = static_cast<int>(ny);
    spacing[0] = g.d / this->PointsPerCell[0];
    spacing[1] = g.L1 / this->PointsPerCell[1];
    return true;
  }
  if (this->Dimensions[0] < 2 || this->Dimensions[1] < 2 || !(this->Spacing[0] > 0.0) ||
    !(this->Spacing[1] > 0.0) || !std::isfinite(this->Spacing[0]) || !std::isfinite(this->Spacing[1]))
  {
    if (report)
    {
      vtkErrorMacro("Vortex Lattice: Dimensions must be at least 2 x 2 and Spacing positive; got "
        << this->Dimensions[0] << " x " << this->Dimensions[1] << " and " << this->Spacing[0] << ", "
        << this->Spacing[1] << ".");
    }
    return false;
  }
  if (static_cast<double>(this->Dimensions[0]) * this->Dimensions[1] * std::max(1, this->NumberOfLayers) >
    MaximumPoints)
  {
    if (report)
    {
      vtkErrorMacro("Vortex Lattice: the grid is larger than the limit of 64 Mi points.");
    }
    return false;
  }
  dims[0] = this->Dimensions[0];
  dims[1] = this->Dimensions[1];
  spacing[0] = this->Spacing[0];
  spacing[1] = this->Spacing[1];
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
  const double dz = this->LayerSpacing > 0.0 ? this->LayerSpacing : 0.5 * (spacing[0] + spacing[1]);
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, layers - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double s3[3] = { spacing[0], spacing[1], dz };
  const double o3[3] = { origin[0], origin[1], 0.0 };
  info->Set(vtkDataObject::SPACING(), s3, 3);
  info->Set(vtkDataObject::ORIGIN(), o3, 3);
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

  vx::LatticeParameters p;
  p.model = this->Model == LOW_FIELD ? vx::LatticeModel::LowField : vx::LatticeModel::LowestLandauLevel;
  p.type = static_cast<vx::LatticeType>(this->LatticeType);
  p.b = this->MagneticField;
  p.customL1 = this->CustomL1;
  p.customS = this->CustomShift;
  p.stretch = this->Stretch;
  p.shear = this->Shear;
  p.kappa = this->Kappa;
  p.anchor[0] = origin[0] + this->LatticeOffset[0];
  p.anchor[1] = origin[1] + this->LatticeOffset[1];
  p.profile = this->CoreProfile == CLEM ? vx::CoreProfile::Clem : vx::CoreProfile::Pade;
  p.clemXiV = this->ClemCoreSize;
  p.coreEllipticity = this->CoreEllipticity;
  p.coreAngle = this->CoreAngle * 3.14159265358979323846 / 180.0;
  p.cutoff = this->CoreCutoff;
  p.displacement[0] = this->Displacement[0];
  p.displacement[1] = this->Displacement[1];
  p.displaceNearPoint = this->DisplaceNearPoint;
  p.displacedPoint[0] = this->DisplacedVortexPoint[0];
  p.displacedPoint[1] = this->DisplacedVortexPoint[1];
  p.randomSigma = this->RandomDisplacement;
  p.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->RandomSeed));

  vx::Grid2D grid;
  grid.nx = dims[0];
  grid.ny = dims[1];
  grid.origin[0] = origin[0];
  grid.origin[1] = origin[1];
  grid.spacing[0] = spacing[0];
  grid.spacing[1] = spacing[1];

  const bool relax = this->RelaxationSteps > 0;
  const bool periodic = relax && this->PeriodicRelaxation && this->FitToUnitCells &&
    p.model == vx::LatticeModel::LowestLandauLevel;
  if (relax && this->PeriodicRelaxation && !periodic)
  {
    vtkWarningMacro("Vortex Lattice: magnetic periodic boundaries need the LLL model on whole "
                    "unit cells (FitToUnitCells); relaxing with open boundaries (n.D psi = 0).");
  }
  const double generationShare = relax ? 0.2 : 0.9;
  auto progress = [this, generationShare](double done) {
    this->UpdateProgress(generationShare * done);
    return !this->GetAbortExecute();
  };

  std::string error;
  vx::GeneratedLattice lattice;
  vx::ComplexField torus; // the periodic field, when relaxed on a torus
  if (periodic)
  {
    vx::Grid2D t = grid;
    t.nx -= 1;
    t.ny -= 1;
    if (!vx::GeneratePeriodicLattice(p, t, lattice, error, progress))
    {
      vtkErrorMacro("Vortex Lattice: " << error << ".");
      return 0;
    }
  }
  else if (!vx::GenerateLattice(p, grid, lattice, error, progress))
  {
    vtkErrorMacro("Vortex Lattice: " << error << ".");
    return 0;
  }
  for (const std::string& w : lattice.warnings)
  {
    vtkWarningMacro("Vortex Lattice: " << w << ".");
  }

  if (relax)
  {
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
  }

  // The current (on the torus when periodic), then the closed grid of the output.
  std::vector<double> jx, jy;
  vx::Supercurrent(lattice.field, jx, jy);
  std::vector<vx::Complex> psi;
  if (periodic)
  {
    const vx::Grid2D& t = lattice.field.grid;
    psi.resize(grid.Size());
    std::vector<double> cx(grid.Size()), cy(grid.Size());
    for (int j = 0; j < grid.ny; ++j)
    {
      for (int i = 0; i < grid.nx; ++i)
      {
        const int it = i % t.nx, jt = j % t.ny;
        const std::size_t kt = t.Index(it, jt);
        vx::Complex value = lattice.field.psi[kt];
        if (i == t.nx)
        {
          // psi(x + Lx, y) = U_wrap(y) psi(x, y): the link that wraps round in x.
          value *= lattice.field.ux[t.Index(t.nx - 1, jt)];
        }
        psi[grid.Index(i, j)] = value;
        cx[grid.Index(i, j)] = jx[kt];
        cy[grid.Index(i, j)] = jy[kt];
      }
    }
    jx.swap(cx);
    jy.swap(cy);
  }
  else
  {
    psi.swap(lattice.field.psi);
  }

  // Output 0: the field, extruded along z.
  const int layers = this->NumberOfLayers;
  const double dz = this->LayerSpacing > 0.0 ? this->LayerSpacing : 0.5 * (spacing[0] + spacing[1]);
  image->SetExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, layers - 1);
  image->SetOrigin(origin[0], origin[1], 0.0);
  image->SetSpacing(spacing[0], spacing[1], dz);
  const vtkIdType plane = static_cast<vtkIdType>(grid.Size());
  const vtkIdType total = plane * layers;
  const bool dp = this->DoublePrecision;
  auto psi2 = MakeArray(dp, "psi2", 1, total);
  auto phase = MakeArray(dp, "phase", 1, total);
  auto reim = MakeArray(dp, "psi", 2, total);
  auto current = MakeArray(dp, "J", 3, total);
  auto currentMagnitude = MakeArray(dp, "JMagnitude", 1, total);
  vtkIdType nonFinite = 0;
  for (vtkIdType k = 0; k < plane; ++k)
  {
    const vx::Complex v = psi[static_cast<std::size_t>(k)];
    if (!std::isfinite(std::norm(v)))
    {
      ++nonFinite;
    }
    const double j3[3] = { jx[k], jy[k], 0.0 };
    const double ri[2] = { v.real(), v.imag() };
    for (int layer = 0; layer < layers; ++layer)
    {
      const vtkIdType id = k + layer * plane;
      psi2->SetComponent(id, 0, std::norm(v));
      phase->SetComponent(id, 0, std::arg(v));
      reim->SetTuple(id, ri);
      current->SetTuple(id, j3);
      currentMagnitude->SetComponent(id, 0, std::hypot(jx[k], jy[k]));
    }
  }
  if (nonFinite > 0)
  {
    vtkWarningMacro("Vortex Lattice: " << nonFinite << " of " << plane
                                       << " points of the plane have a non-finite psi2 (NaN or "
                                          "Inf); check the parameters (e.g. RandomDisplacement "
                                       << this->RandomDisplacement << ", MagneticField "
                                       << this->MagneticField << ").");
  }
  vtkPointData* pd = image->GetPointData();
  pd->AddArray(psi2);
  pd->AddArray(phase);
  pd->AddArray(reim);
  pd->AddArray(current);
  pd->AddArray(currentMagnitude);
  pd->SetActiveScalars("psi2");
  pd->SetActiveVectors("J");

  vtkFieldData* fd = image->GetFieldData();
  const vx::Gauge& gauge = lattice.gauge;
  vtkNew<vtkIntArray> gaugeType;
  gaugeType->SetName("VortexGaugeType");
  gaugeType->InsertNextValue(static_cast<int>(gauge.type));
  fd->AddArray(gaugeType);
  AddDouble(fd, "VortexGaugeB", { gauge.b });
  AddDouble(fd, "VortexGaugeOrigin", { gauge.x0, gauge.y0 });
  const vx::LatticeGeometry& geo = lattice.geometry;
  AddDouble(fd, "LatticeL1", { geo.L1 });
  AddDouble(fd, "LatticeShift", { geo.s });
  AddDouble(fd, "LatticeD", { geo.d });
  AddDouble(fd, "LatticeConstant", { geo.NearestNeighbourDistance() });
  AddDouble(fd, "MagneticField", { p.b });
  if (p.model == vx::LatticeModel::LowestLandauLevel)
  {
    AddDouble(fd, "BetaA", { lattice.betaA });
    AddDouble(fd, "MeanPsi2Target", { lattice.meanPsi2 });
  }
  const double area = (dims[0] - 1) * spacing[0] * (dims[1] - 1) * spacing[1];
  AddDouble(fd, "FluxQuanta", { p.b * area / (2.0 * 3.14159265358979323846) });
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfVortices");
  count->InsertNextValue(static_cast<int>(lattice.truth.size()));
  fd->AddArray(count);
  vtkNew<vtkStringArray> model;
  model->SetName("VortexModel");
  model->InsertNextValue(p.model == vx::LatticeModel::LowField
      ? (this->CoreProfile == CLEM ? "LowField/Clem" : "LowField/Pade")
      : "LowestLandauLevel");
  fd->AddArray(model);
  vtkNew<vtkIntArray> steps;
  steps->SetName("RelaxationSteps");
  steps->InsertNextValue(this->RelaxationSteps);
  fd->AddArray(steps);

  // Output 1: the true vortices.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> winding, index, exact;
  winding->SetName("Winding");
  index->SetName("LatticeIndex");
  index->SetNumberOfComponents(2);
  exact->SetName("Exact");
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  for (const vx::TrueVortex& v : lattice.truth)
  {
    const vtkIdType id = points->InsertNextPoint(v.x, v.y, 0.0);
    verts->InsertNextCell(1, &id);
    winding->InsertNextValue(v.winding);
    const int nm[2] = { v.n, v.m };
    index->InsertNextTypedTuple(nm);
    exact->InsertNextValue(relax ? 0 : 1);
    displacement->InsertNextTuple3(v.dx, v.dy, 0.0);
  }
  truthOut->SetPoints(points);
  truthOut->SetVerts(verts);
  truthOut->GetPointData()->AddArray(winding);
  truthOut->GetPointData()->AddArray(index);
  truthOut->GetPointData()->AddArray(exact);
  truthOut->GetPointData()->AddArray(displacement);
  truthOut->GetFieldData()->PassData(fd);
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
