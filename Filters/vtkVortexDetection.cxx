#include "vtkVortexDetection.h"

#include "SonicLargeArrays.h"
#include "SonicFieldAccess.h"

#include "VortexDetection.h"
#include "VortexLattice.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDelaunay2D.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <new>
#include <cmath>
#include <set>
#include <string>
#include <utility>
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
    sonicvolume::adapter::RequestWholeExtent(inputVector[0]->GetInformationObject(0));
    return 1;
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return sonicvolume::adapter::ReportingOutOfMemory(this, "Vortex Detection",
      [&] { return this->RequestData(request, inputVector, outputVector); });
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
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
  vx::Grid2D grid;
  grid.nx = nx;
  grid.ny = ny;
  grid.origin[0] = origin[0] + extent[0] * spacing[0];
  grid.origin[1] = origin[1] + extent[2] * spacing[1];
  grid.spacing[0] = spacing[0];
  grid.spacing[1] = spacing[1];
  const double z = origin[2] + (extent[4] + layer) * spacing[2];
  const vtkIdType offset = static_cast<vtkIdType>(layer) * nx * ny;
  if (!(spacing[0] > 0.0) || !(spacing[1] > 0.0))
  {
    vtkErrorMacro("Vortex Detection: the image spacing must be positive in x and y.");
    return 0;
  }

  // Array 0: psi as (Re, Im); else array 1, the density, with array 2, the phase.
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  const int form = this->InputForm;
  vtkDataArray* psiArray = (form == AUTO_FORM || form == COMPLEX)
    ? this->GetInputArrayToProcess(0, inputVector, association)
    : nullptr;
  if (form == COMPLEX && !psiArray)
  {
    vtkErrorMacro("Vortex Detection: Input Form is Complex but there is no Order Parameter array.");
    return 0;
  }
  if (psiArray && (psiArray->GetNumberOfComponents() != 2 || association != vtkDataObject::FIELD_ASSOCIATION_POINTS))
  {
    if (form == COMPLEX)
    {
      vtkErrorMacro("Vortex Detection: the order parameter must be a two-component (Re, Im) point array.");
      return 0;
    }
    vtkWarningMacro("Vortex Detection: the order parameter must be a two-component (Re, Im) point "
                    "array; '"
      << (psiArray->GetName() ? psiArray->GetName() : "") << "' is ignored.");
    psiArray = nullptr;
  }
  vtkDataArray* densityArray = nullptr;
  vtkDataArray* phaseArray = nullptr;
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
      return 0;
    }
    int phaseAssociation = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    phaseArray = form == DENSITY_ONLY ? nullptr : this->GetInputArrayToProcess(2, inputVector, phaseAssociation);
    if (form == DENSITY_PHASE && (!phaseArray || phaseArray == densityArray))
    {
      vtkErrorMacro("Vortex Detection: Input Form is Density And Phase but no phase array (other "
                    "than the density) is chosen.");
      return 0;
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

  std::vector<vx::DetectedVortex> vortices;
  vx::DetectionReport report;
  std::string error;
  auto progress = [this](double done) {
    this->UpdateProgress(0.7 * done);
    return !this->GetAbortExecute();
  };
  const bool fromMinima = !psiArray && !phaseArray;
  if (fromMinima)
  {
    vtkWarningMacro("Vortex Detection: no phase: vortices from the minima of |psi|^2 (below "
      << this->MinimaThreshold << " of its mean); the winding is unknown (0). Give psi as (Re, Im) "
                                  "or a phase array for exact winding numbers.");
    std::vector<double> psi2(grid.Size());
    for (vtkIdType k = 0; k < static_cast<vtkIdType>(grid.Size()); ++k)
    {
      const double v = densityArray->GetComponent(offset + k, 0);
      psi2[k] = this->DensityIsSquared ? v : v * v;
    }
    if (!vx::DetectMinima(grid, psi2, this->MinimaThreshold, vortices, report, error))
    {
      vtkErrorMacro("Vortex Detection: " << error << ".");
      return 0;
    }
  }
  else
  {
    vx::ComplexField field;
    field.grid = grid;
    field.psi.resize(grid.Size());
    // Typed fast paths for the common (Re, Im) arrays; the generic API otherwise.
    const vtkIdType count = static_cast<vtkIdType>(grid.Size());
    bool done = false;
    if (auto* d = vtkDoubleArray::SafeDownCast(psiArray))
    {
      const double* v = d->GetPointer(2 * offset);
      for (vtkIdType k = 0; k < count; ++k)
      {
        field.psi[k] = vx::Complex(v[2 * k], v[2 * k + 1]);
      }
      done = true;
    }
    else if (auto* f = vtkFloatArray::SafeDownCast(psiArray))
    {
      const float* v = f->GetPointer(2 * offset);
      for (vtkIdType k = 0; k < count; ++k)
      {
        field.psi[k] = vx::Complex(v[2 * k], v[2 * k + 1]);
      }
      done = true;
    }
    for (vtkIdType k = 0; k < count; ++k)
    {
      if (done)
      {
        if (!std::isfinite(field.psi[k].real()) || !std::isfinite(field.psi[k].imag()))
        {
          field.psi[k] = vx::Complex(0.0, 0.0);
        }
        continue;
      }
      if (psiArray)
      {
        field.psi[k] = vx::Complex(psiArray->GetComponent(offset + k, 0), psiArray->GetComponent(offset + k, 1));
      }
      else
      {
        const double v = densityArray->GetComponent(offset + k, 0);
        const double amplitude = this->DensityIsSquared ? std::sqrt(std::max(0.0, v)) : v;
        field.psi[k] = std::polar(amplitude, phaseArray->GetComponent(offset + k, 0));
      }
      if (!std::isfinite(field.psi[k].real()) || !std::isfinite(field.psi[k].imag()))
      {
        field.psi[k] = vx::Complex(0.0, 0.0);
      }
    }
    vx::Gauge gauge;
    int mode = this->GaugeMode;
    vtkFieldData* fd = input->GetFieldData();
    if (mode == AUTO)
    {
      const int type = static_cast<int>(FieldValue(fd, "VortexGaugeType", 0, 0.0));
      gauge.type = static_cast<vx::GaugeType>(type == 1 || type == 2 ? type : 0);
      gauge.b = FieldValue(fd, "VortexGaugeB", 0, 0.0);
      gauge.x0 = FieldValue(fd, "VortexGaugeOrigin", 0, 0.0);
      gauge.y0 = FieldValue(fd, "VortexGaugeOrigin", 1, 0.0);
    }
    else if (mode != NONE)
    {
      gauge.type = mode == LANDAU ? vx::GaugeType::Landau : vx::GaugeType::Symmetric;
      gauge.b = this->MagneticField;
      gauge.x0 = this->GaugeOrigin[0];
      gauge.y0 = this->GaugeOrigin[1];
    }
    vx::SetLinksFromGauge(field, gauge);
    if (!vx::DetectVortices(field, vortices, report, error, progress))
    {
      vtkErrorMacro("Vortex Detection: " << error << ".");
      return 0;
    }
    if (report.aborted)
    {
      return 0;
    }
    if (report.unresolved > 0)
    {
      vtkWarningMacro("Vortex Detection: " << report.unresolved
                                           << " cells wind without a zero of the bilinear interpolant "
                                              "inside; their vortices sit at the nearest point of the cell.");
    }
  }
  if (vortices.empty())
  {
    vtkWarningMacro("Vortex Detection: no vortex found.");
  }

  // Delaunay neighbours.
  std::vector<vx::Bond> bonds;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const vx::DetectedVortex& v : vortices)
  {
    points->InsertNextPoint(v.x, v.y, 0.0);
  }
  if (vortices.size() >= 3)
  {
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(points);
    vtkNew<vtkDelaunay2D> delaunay;
    delaunay->SetInputData(cloud);
    delaunay->Update();
    vtkPolyData* triangles = delaunay->GetOutput();
    std::set<std::pair<int, int>> edges;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
    {
      triangles->GetCellPoints(c, ids);
      const vtkIdType n = ids->GetNumberOfIds();
      for (vtkIdType e = 0; e < n; ++e)
      {
        int a = static_cast<int>(ids->GetId(e)), b = static_cast<int>(ids->GetId((e + 1) % n));
        if (a > b)
        {
          std::swap(a, b);
        }
        if (a != b)
        {
          edges.insert({ a, b });
        }
      }
    }
    for (const auto& e : edges)
    {
      bonds.push_back(vx::Bond{ e.first, e.second });
    }
  }
  this->UpdateProgress(0.8);
  const double bounds[4] = { grid.X(0), grid.X(nx - 1), grid.Y(0), grid.Y(ny - 1) };
  const vx::LatticeAnalysis analysis = vx::AnalyseLattice(vortices, bonds, bounds, this->BoundaryMargin);

  // Output 0: the vortices.
  {
    vtkNew<vtkPoints> out;
    out->SetDataTypeToDouble();
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkIntArray> winding, coordination, nearest, boundary, id;
    winding->SetName("Winding");
    coordination->SetName("Coordination");
    nearest->SetName("NearestNeighbours");
    boundary->SetName("Boundary");
    id->SetName("VortexId");
    vtkNew<vtkDoubleArray> psi6, psi6m, nnd;
    psi6->SetName("Psi6");
    psi6->SetNumberOfComponents(2);
    psi6m->SetName("Psi6Magnitude");
    nnd->SetName("NearestNeighbourDistance");
    for (std::size_t k = 0; k < vortices.size(); ++k)
    {
      const vtkIdType pid = out->InsertNextPoint(vortices[k].x, vortices[k].y, z);
      verts->InsertNextCell(1, &pid);
      winding->InsertNextValue(vortices[k].winding);
      coordination->InsertNextValue(analysis.coordination[k]);
      nearest->InsertNextValue(analysis.nearestCount[k]);
      boundary->InsertNextValue(analysis.boundary[k]);
      id->InsertNextValue(static_cast<int>(k));
      psi6->InsertNextTuple2(analysis.psi6[k].real(), analysis.psi6[k].imag());
      psi6m->InsertNextValue(std::abs(analysis.psi6[k]));
      nnd->InsertNextValue(analysis.nearestDistance[k]);
    }
    vortexOut->SetPoints(out);
    vortexOut->SetVerts(verts);
    for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{ winding, coordination, nearest,
           boundary, id, psi6, psi6m, nnd })
    {
      vortexOut->GetPointData()->AddArray(a);
    }
    vtkFieldData* fd = vortexOut->GetFieldData();
    auto addInt = [fd](const char* name, int value) {
      vtkNew<vtkIntArray> a;
      a->SetName(name);
      a->InsertNextValue(value);
      fd->AddArray(a);
    };
    auto addDouble = [fd](const char* name, double value) {
      vtkNew<vtkDoubleArray> a;
      a->SetName(name);
      a->InsertNextValue(value);
      fd->AddArray(a);
    };
    addInt("NumberOfVortices", static_cast<int>(vortices.size()));
    addInt("TotalWinding", report.totalWinding);
    addInt("InteriorVortices", analysis.interiorCount);
    addDouble("MeanNearestNeighbourDistance", analysis.medianNearestDistance);
    addDouble("MeanBondLength", analysis.meanBondLength);
    addDouble("MeanPsi6Magnitude", analysis.meanAbsPsi6);
    addDouble("GlobalPsi6Magnitude", std::abs(analysis.meanPsi6));
    addDouble("SymmetryAngle",
      (this->SymmetryAngle != 0.0 ? this->SymmetryAngle : analysis.symmetryAngle * 180.0 / Pi));
    vtkNew<vtkStringArray> method;
    method->SetName("DetectionMethod");
    method->InsertNextValue(fromMinima ? "minima" : "winding");
    fd->AddArray(method);
  }

  // Output 1: the ROI on the analysed layer.
  roiOut->SetExtent(extent[0], extent[1], extent[2], extent[3], extent[4] + layer, extent[4] + layer);
  roiOut->SetOrigin(origin);
  roiOut->SetSpacing(spacing);
  {
    vtkPointData* in = input->GetPointData();
    vtkPointData* out = roiOut->GetPointData();
    const vtkIdType plane = static_cast<vtkIdType>(nx) * ny;
    for (int a = 0; a < in->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* src = in->GetAbstractArray(a);
      if (!src || src->GetNumberOfTuples() < offset + plane)
      {
        continue;
      }
      vtkAbstractArray* copy = src->NewInstance();
      copy->SetName(src->GetName());
      copy->SetNumberOfComponents(src->GetNumberOfComponents());
      copy->InsertTuples(0, plane, offset, src); // one block copy for arrays of the same type
      out->AddArray(copy);
      copy->Delete();
    }
    if (in->GetScalars() && in->GetScalars()->GetName())
    {
      out->SetActiveScalars(in->GetScalars()->GetName());
    }
    vtkNew<vtkUnsignedCharArray> roi;
    roi->SetName("ROI");
    roi->SetNumberOfTuples(plane);
    roi->FillValue(0);
    vtkNew<vtkIntArray> nearestId;
    nearestId->SetName("VortexId");
    nearestId->SetNumberOfTuples(plane);
    nearestId->FillValue(-1);
    std::vector<double> best(static_cast<std::size_t>(plane), 1e300);
    const double radius = this->ROIRadius * analysis.medianNearestDistance;
    if (radius > 0.0)
    {
      for (std::size_t v = 0; v < vortices.size(); ++v)
      {
        const int i0 = std::max(0, static_cast<int>(std::floor((vortices[v].x - radius - grid.origin[0]) / spacing[0])));
        const int i1 = std::min(nx - 1, static_cast<int>(std::ceil((vortices[v].x + radius - grid.origin[0]) / spacing[0])));
        const int j0 = std::max(0, static_cast<int>(std::floor((vortices[v].y - radius - grid.origin[1]) / spacing[1])));
        const int j1 = std::min(ny - 1, static_cast<int>(std::ceil((vortices[v].y + radius - grid.origin[1]) / spacing[1])));
        for (int j = j0; j <= j1; ++j)
        {
          for (int i = i0; i <= i1; ++i)
          {
            const double dx = grid.X(i) - vortices[v].x, dy = grid.Y(j) - vortices[v].y;
            const double r2 = dx * dx + dy * dy;
            const std::size_t k = grid.Index(i, j);
            if (r2 <= radius * radius && r2 < best[k])
            {
              best[k] = r2;
              roi->SetValue(static_cast<vtkIdType>(k), 1);
              nearestId->SetValue(static_cast<vtkIdType>(k), static_cast<int>(v));
            }
          }
        }
      }
    }
    out->AddArray(roi);
    out->AddArray(nearestId);
    roiOut->GetFieldData()->PassData(input->GetFieldData());
  }
  this->UpdateProgress(0.9);

  // Output 2: the suggested ray pairs.
  {
    vx::GuidanceOptions options;
    options.kind = this->RayKind == ACROSS_BOND ? vx::GuidanceOptions::AcrossBond : vx::GuidanceOptions::AlongBond;
    options.extension = this->RayExtension;
    options.angle = this->SymmetryAngle * Pi / 180.0;
    options.maximumPairs = this->MaximumNumberOfPairs;
    options.useCentre = this->UseGuidanceCentre;
    options.centre[0] = this->GuidanceCentre[0];
    options.centre[1] = this->GuidanceCentre[1];
    const std::vector<vx::RayPair> pairs = vx::SuggestRayPairs(vortices, analysis, bounds, options);
    vtkNew<vtkPoints> rp;
    rp->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkIntArray> pairId, member, centre, neighbour;
    pairId->SetName("PairId");
    member->SetName("Member");
    centre->SetName("CentreVortex");
    neighbour->SetName("NeighbourVortex");
    vtkNew<vtkDoubleArray> angle;
    angle->SetName("Angle");
    for (std::size_t k = 0; k < pairs.size(); ++k)
    {
      for (int m = 0; m < 2; ++m)
      {
        const vx::ScanRay& ray = m == 0 ? pairs[k].a : pairs[k].b;
        const vtkIdType ids[2] = { rp->InsertNextPoint(ray.p1[0], ray.p1[1], z),
          rp->InsertNextPoint(ray.p2[0], ray.p2[1], z) };
        lines->InsertNextCell(2, ids);
        pairId->InsertNextValue(static_cast<int>(k));
        member->InsertNextValue(m);
        centre->InsertNextValue(pairs[k].centre);
        neighbour->InsertNextValue(pairs[k].neighbour);
        angle->InsertNextValue(pairs[k].angle * 180.0 / Pi);
      }
    }
    raysOut->SetPoints(rp);
    raysOut->SetLines(lines);
    for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{ pairId, member, centre, neighbour, angle })
    {
      raysOut->GetCellData()->AddArray(a);
    }
    raysOut->GetCellData()->SetActiveScalars("PairId");
    if (pairs.empty() && !vortices.empty())
    {
      vtkWarningMacro("Vortex Detection: no ray pair fits inside the data (no interior vortex with "
                      "neighbours, or the rotated rays leave the data).");
    }
  }

  // Output 3: the bonds.
  {
    vtkNew<vtkPoints> bp;
    bp->SetDataTypeToDouble();
    for (const vx::DetectedVortex& v : vortices)
    {
      bp->InsertNextPoint(v.x, v.y, z);
    }
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkDoubleArray> length;
    length->SetName("Length");
    for (const vx::Bond& b : bonds)
    {
      const vtkIdType ids[2] = { b.a, b.b };
      lines->InsertNextCell(2, ids);
      length->InsertNextValue(std::hypot(vortices[b.b].x - vortices[b.a].x, vortices[b.b].y - vortices[b.a].y));
    }
    bondsOut->SetPoints(bp);
    bondsOut->SetLines(lines);
    bondsOut->GetCellData()->AddArray(length);
  }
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
