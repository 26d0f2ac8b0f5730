#include "vtkVortexDetection.h"

#include "SonicFieldAccess.h"
#include "SonicLargeArrays.h"
#include "SonicVortexOutputs.h"

#include "VortexDetection.h"
#include "VortexLattice.h"
#include "VortexPlaneDetection.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkVortexDetection);

namespace
{
namespace vx = sonicvolume::vortex;
constexpr double Pi = 3.14159265358979323846;

double FieldValue(vtkFieldData* fd, const char* name, int component, double fallback)
{
  vtkDataArray* a = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  if (!a || a->GetNumberOfTuples() < 1 || component >= a->GetNumberOfComponents() * a->GetNumberOfTuples())
  {
    return fallback;
  }
  return a->GetComponent(component / a->GetNumberOfComponents(), component % a->GetNumberOfComponents());
}

// Layer `offset` of the chosen arrays into the plane: psi (Re, Im), else the density and the phase.
void ReadPlane(vtkDataArray* psiArray, vtkDataArray* densityArray, vtkDataArray* phaseArray,
  vtkIdType offset, vx::OrderParameterPlane& plane)
{
  const vtkIdType count = static_cast<vtkIdType>(plane.grid.Size());
  if (psiArray)
  {
    plane.psi.resize(plane.grid.Size());
    // Typed fast paths for the common (Re, Im) arrays; the generic API otherwise.
    if (auto* d = vtkDoubleArray::SafeDownCast(psiArray))
    {
      const double* v = d->GetPointer(2 * offset);
      for (vtkIdType k = 0; k < count; ++k)
      {
        plane.psi[k] = vx::Complex(v[2 * k], v[2 * k + 1]);
      }
    }
    else if (auto* f = vtkFloatArray::SafeDownCast(psiArray))
    {
      const float* v = f->GetPointer(2 * offset);
      for (vtkIdType k = 0; k < count; ++k)
      {
        plane.psi[k] = vx::Complex(v[2 * k], v[2 * k + 1]);
      }
    }
    else
    {
      for (vtkIdType k = 0; k < count; ++k)
      {
        plane.psi[k] = vx::Complex(psiArray->GetComponent(offset + k, 0), psiArray->GetComponent(offset + k, 1));
      }
    }
    return;
  }
  plane.density.resize(plane.grid.Size());
  for (vtkIdType k = 0; k < count; ++k)
  {
    plane.density[k] = densityArray->GetComponent(offset + k, 0);
  }
  if (phaseArray)
  {
    plane.phase.resize(plane.grid.Size());
    for (vtkIdType k = 0; k < count; ++k)
    {
      plane.phase[k] = phaseArray->GetComponent(offset + k, 0);
    }
  }
}

// The gauge of the phase: the one recorded in the input's field data (AUTO), none, or the one given.
vx::Gauge GaugeOf(vtkVortexDetection* self, vtkFieldData* fd)
{
  vx::Gauge gauge;
  const int mode = self->GetGaugeMode();
  if (mode == vtkVortexDetection::AUTO)
  {
    gauge = vx::RecordedGauge(FieldValue(fd, "VortexGaugeType", 0, 0.0), FieldValue(fd, "VortexGaugeB", 0, 0.0),
      FieldValue(fd, "VortexGaugeOrigin", 0, 0.0), FieldValue(fd, "VortexGaugeOrigin", 1, 0.0));
  }
  else if (mode != vtkVortexDetection::NONE)
  {
    gauge.type = mode == vtkVortexDetection::LANDAU ? vx::GaugeType::Landau : vx::GaugeType::Symmetric;
    gauge.b = self->GetMagneticField();
    gauge.x0 = self->GetGaugeOrigin()[0];
    gauge.y0 = self->GetGaugeOrigin()[1];
  }
  return gauge;
}

// The scan guidance properties.
vx::GuidanceOptions GuidanceOf(vtkVortexDetection* self)
{
  vx::GuidanceOptions options;
  options.kind = self->GetRayKind() == vtkVortexDetection::ACROSS_BOND ? vx::GuidanceOptions::AcrossBond
                                                                       : vx::GuidanceOptions::AlongBond;
  options.extension = self->GetRayExtension();
  options.angle = self->GetSymmetryAngle() * Pi / 180.0;
  options.maximumPairs = self->GetMaximumNumberOfPairs();
  options.useCentre = self->GetUseGuidanceCentre();
  options.centre[0] = self->GetGuidanceCentre()[0];
  options.centre[1] = self->GetGuidanceCentre()[1];
  return options;
}
} // namespace

vtkVortexDetection::vtkVortexDetection()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(4);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi");
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi2");
  this->SetInputArrayToProcess(2, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "phase");
}

int vtkVortexDetection::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkVortexDetection::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

vtkTypeBool vtkVortexDetection::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    // Output 1 is one layer of the input: a 2D image produced whole.
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    vtkInformation* roiInfo = outputVector->GetInformationObject(1);
    if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      int whole[6];
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
      const int layers = whole[5] - whole[4] + 1;
      const int k = whole[4] + (this->Slice >= 0 && this->Slice < layers ? this->Slice : layers / 2);
      whole[4] = whole[5] = k;
      roiInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
    }
    return 1;
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    // The whole input: vortices and neighbours need the whole layer.
    sonicvolume::adapter::RequestWholeExtent(
      inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
    return 1;
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return sonicvolume::adapter::ReportingOutOfMemory(this, "Vortex Detection",
      [&] { return this->RequestData(request, inputVector, outputVector); });
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

bool vtkVortexDetection::ChooseOrderParameter(vtkInformationVector** inputVector,
  vtkDataArray*& psiArray, vtkDataArray*& densityArray, vtkDataArray*& phaseArray)
{
  // Array 0: psi as (Re, Im); else array 1, the density, with array 2, the phase.
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  const int form = this->InputForm;
  psiArray = (form == AUTO_FORM || form == COMPLEX)
    ? this->GetInputArrayToProcess(0, inputVector, association)
    : nullptr;
  densityArray = nullptr;
  phaseArray = nullptr;
  if (form == COMPLEX && !psiArray)
  {
    vtkErrorMacro("Vortex Detection: Input Form is Complex but there is no Order Parameter array.");
    return false;
  }
  if (psiArray && (psiArray->GetNumberOfComponents() != 2 || association != vtkDataObject::FIELD_ASSOCIATION_POINTS))
  {
    if (form == COMPLEX)
    {
      vtkErrorMacro("Vortex Detection: the order parameter must be a two-component (Re, Im) point array.");
      return false;
    }
    vtkWarningMacro("Vortex Detection: the order parameter must be a two-component (Re, Im) point "
                    "array; '"
      << (psiArray->GetName() ? psiArray->GetName() : "") << "' is ignored.");
    psiArray = nullptr;
  }
  if (!psiArray)
  {
    int densityAssociation = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    densityArray = this->GetInputArrayToProcess(1, inputVector, densityAssociation);
    if (!densityArray || densityArray->GetNumberOfComponents() != 1 ||
      densityAssociation != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      vtkErrorMacro("Vortex Detection: no order parameter: choose psi as a two-component (Re, Im) "
                    "point array, or a one-component density |psi|^2 (with a phase array for "
                    "winding numbers).");
      return false;
    }
    int phaseAssociation = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    phaseArray = form == DENSITY_ONLY ? nullptr : this->GetInputArrayToProcess(2, inputVector, phaseAssociation);
    if (form == DENSITY_PHASE && (!phaseArray || phaseArray == densityArray))
    {
      vtkErrorMacro("Vortex Detection: Input Form is Density And Phase but no phase array (other "
                    "than the density) is chosen.");
      return false;
    }
    if (phaseArray == densityArray)
    {
      phaseArray = nullptr; // the same array twice: there is no phase
    }
    if (phaseArray && (phaseArray->GetNumberOfComponents() != 1 ||
                        phaseAssociation != vtkDataObject::FIELD_ASSOCIATION_POINTS))
    {
      vtkWarningMacro("Vortex Detection: the phase must be a one-component point array; '"
        << (phaseArray->GetName() ? phaseArray->GetName() : "") << "' is ignored.");
      phaseArray = nullptr;
    }
  }
  return true;
}

int vtkVortexDetection::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* vortexOut = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* roiOut = vtkImageData::GetData(outputVector, 1);
  vtkPolyData* raysOut = vtkPolyData::GetData(outputVector, 2);
  vtkPolyData* bondsOut = vtkPolyData::GetData(outputVector, 3);
  if (!input || !vortexOut || !roiOut || !raysOut || !bondsOut)
  {
    vtkErrorMacro("Vortex Detection needs vtkImageData input.");
    return 0;
  }
  if (!sonicvolume::adapter::IsFirstPiece(outputVector->GetInformationObject(0)))
  {
    return 1; // distributed: piece 0 analyses the whole layer; the others stay empty
  }
  int extent[6];
  input->GetExtent(extent);
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1, nz = extent[5] - extent[4] + 1;
  if (input->GetNumberOfPoints() == 0 || nx < 2 || ny < 2)
  {
    vtkErrorMacro("Vortex Detection: the input needs at least 2 x 2 points in x and y, got "
      << nx << " x " << ny << ".");
    return 0;
  }
  const int layer = this->Slice >= 0 && this->Slice < nz ? this->Slice : nz / 2;
  if (this->Slice >= nz)
  {
    vtkWarningMacro("Vortex Detection: Slice " << this->Slice << " does not exist (" << nz
                                               << " layers); using layer " << layer << ".");
  }
  double spacing[3], origin[3];
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  vx::OrderParameterPlane plane;
  vx::Grid2D& grid = plane.grid;
  grid.nx = nx;
  grid.ny = ny;
  grid.origin[0] = origin[0] + extent[0] * spacing[0];
  grid.origin[1] = origin[1] + extent[2] * spacing[1];
  grid.spacing[0] = spacing[0];
  grid.spacing[1] = spacing[1];
  const double z = origin[2] + (extent[4] + layer) * spacing[2];
  if (!(spacing[0] > 0.0) || !(spacing[1] > 0.0))
  {
    vtkErrorMacro("Vortex Detection: the image spacing must be positive in x and y.");
    return 0;
  }
  vtkDataArray *psiArray, *densityArray, *phaseArray;
  if (!this->ChooseOrderParameter(inputVector, psiArray, densityArray, phaseArray))
  {
    return 0;
  }
  plane.densityIsSquared = this->DensityIsSquared;
  ReadPlane(psiArray, densityArray, phaseArray, static_cast<vtkIdType>(layer) * nx * ny, plane);

  const bool fromMinima = !plane.HasPhase();
  if (fromMinima)
  {
    vtkWarningMacro("Vortex Detection: no phase: vortices from the minima of |psi|^2 (below "
      << this->MinimaThreshold << " of its mean); the winding is unknown (0). Give psi as (Re, Im) "
                                  "or a phase array for exact winding numbers.");
  }
  const vx::Gauge gauge = GaugeOf(this, input->GetFieldData());
  vx::PlaneDetection found;
  std::string error;
  auto progress = [this](double done) {
    this->UpdateProgress(0.7 * done);
    return !this->GetAbortExecute();
  };
  if (!vx::DetectInPlane(plane, gauge, this->MinimaThreshold, found, error, progress))
  {
    vtkErrorMacro("Vortex Detection: " << error << ".");
    return 0;
  }
  if (found.report.aborted)
  {
    return 0;
  }
  if (found.report.unresolved > 0)
  {
    vtkWarningMacro("Vortex Detection: " << found.report.unresolved
                                         << " cells wind without a zero of the bilinear interpolant "
                                            "inside; their vortices sit at the nearest point of the cell.");
  }
  const std::vector<vx::DetectedVortex>& vortices = found.vortices;
  if (vortices.empty())
  {
    vtkWarningMacro("Vortex Detection: no vortex found.");
  }

  const std::vector<vx::Bond> bonds = sonicvolume::adapter::DelaunayBonds(vortices);
  this->UpdateProgress(0.8);
  vx::LatticeMeasureSettings settings;
  settings.boundaryMargin = this->BoundaryMargin;
  settings.roiRadius = this->ROIRadius;
  settings.guidance = GuidanceOf(this);
  vx::MeasuredLattice measured;
  vx::MeasureDetectedLattice(grid, vortices, bonds, settings, measured);

  namespace out = sonicvolume::adapter;
  out::WriteDetectedVortices(vortexOut, vortices, measured.analysis, found.report.totalWinding, fromMinima,
    (this->SymmetryAngle != 0.0 ? this->SymmetryAngle : measured.analysis.symmetryAngle * 180.0 / Pi), z);
  out::WriteDetectionROI(roiOut, input, extent, layer, measured);
  this->UpdateProgress(0.9);
  out::WriteRayPairs(raysOut, measured.pairs, z);
  if (measured.pairs.empty() && !vortices.empty())
  {
    vtkWarningMacro("Vortex Detection: no ray pair fits inside the data (no interior vortex with "
                    "neighbours, or the rotated rays leave the data).");
  }
  out::WriteBonds(bondsOut, vortices, bonds, measured.bondLengths, z);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkVortexDetection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Slice: " << this->Slice << "\n";
  os << indent << "GaugeMode: " << this->GaugeMode << "\n";
  os << indent << "MinimaThreshold: " << this->MinimaThreshold << "\n";
  os << indent << "ROIRadius: " << this->ROIRadius << "\n";
  os << indent << "RayKind: " << this->RayKind << "\n";
  os << indent << "SymmetryAngle: " << this->SymmetryAngle << "\n";
  os << indent << "MaximumNumberOfPairs: " << this->MaximumNumberOfPairs << "\n";
}
