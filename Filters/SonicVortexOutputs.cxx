#include "SonicVortexOutputs.h"

#include "SonicFieldAccess.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDelaunay2D.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <initializer_list>
#include <new>

namespace sonicvolume
{
namespace adapter
{
namespace
{
namespace vx = sonicvolume::vortex;
constexpr double Pi = 3.14159265358979323846;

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
  if (!AllocateTuples(a, tuples))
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

void AddInt(vtkFieldData* fd, const char* name, int value)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

void WriteLatticeField(vtkImageData* image, const vx::LatticePlane& plane, const vx::Grid2D& grid,
  int layers, double dz, bool doublePrecision)
{
  image->SetExtent(0, grid.nx - 1, 0, grid.ny - 1, 0, layers - 1);
  image->SetOrigin(grid.origin[0], grid.origin[1], 0.0);
  image->SetSpacing(grid.spacing[0], grid.spacing[1], dz);
  const vtkIdType count = static_cast<vtkIdType>(grid.Size());
  const vtkIdType total = count * layers;
  const bool dp = doublePrecision;
  auto psi2 = MakeArray(dp, "psi2", 1, total);
  auto phase = MakeArray(dp, "phase", 1, total);
  auto reim = MakeArray(dp, "psi", 2, total);
  auto current = MakeArray(dp, "J", 3, total);
  auto currentMagnitude = MakeArray(dp, "JMagnitude", 1, total);
  const std::vector<double>& jx = plane.jx;
  const std::vector<double>& jy = plane.jy;
  for (vtkIdType k = 0; k < count; ++k)
  {
    const vx::Complex v = plane.psi[static_cast<std::size_t>(k)];
    const double j3[3] = { jx[k], jy[k], 0.0 };
    const double ri[2] = { v.real(), v.imag() };
    for (int layer = 0; layer < layers; ++layer)
    {
      const vtkIdType id = k + layer * count;
      psi2->SetComponent(id, 0, std::norm(v));
      phase->SetComponent(id, 0, std::arg(v));
      reim->SetTuple(id, ri);
      current->SetTuple(id, j3);
      currentMagnitude->SetComponent(id, 0, std::hypot(jx[k], jy[k]));
    }
  }
  vtkPointData* pd = image->GetPointData();
  pd->AddArray(psi2);
  pd->AddArray(phase);
  pd->AddArray(reim);
  pd->AddArray(current);
  pd->AddArray(currentMagnitude);
  pd->SetActiveScalars("psi2");
  pd->SetActiveVectors("J");
}

void WriteLatticeRecord(vtkFieldData* fd, const vx::GeneratedLattice& lattice,
  const vx::LatticeParameters& params, const vx::Grid2D& grid, int relaxationSteps)
{
  const vx::Gauge& gauge = lattice.gauge;
  AddInt(fd, "VortexGaugeType", static_cast<int>(gauge.type));
  AddDouble(fd, "VortexGaugeB", { gauge.b });
  AddDouble(fd, "VortexGaugeOrigin", { gauge.x0, gauge.y0 });
  const vx::LatticeGeometry& geo = lattice.geometry;
  AddDouble(fd, "LatticeL1", { geo.L1 });
  AddDouble(fd, "LatticeShift", { geo.s });
  AddDouble(fd, "LatticeD", { geo.d });
  AddDouble(fd, "LatticeConstant", { geo.NearestNeighbourDistance() });
  AddDouble(fd, "MagneticField", { params.b });
  if (params.model == vx::LatticeModel::LowestLandauLevel)
  {
    AddDouble(fd, "BetaA", { lattice.betaA });
    AddDouble(fd, "MeanPsi2Target", { lattice.meanPsi2 });
  }
  AddDouble(fd, "FluxQuanta", { vx::FluxQuanta(grid, params.b) });
  AddInt(fd, "NumberOfVortices", static_cast<int>(lattice.truth.size()));
  vtkNew<vtkStringArray> model;
  model->SetName("VortexModel");
  model->InsertNextValue(vx::ModelName(params.model, params.profile));
  fd->AddArray(model);
  AddInt(fd, "RelaxationSteps", relaxationSteps);
}

void WriteLatticeTruth(vtkPolyData* truth, const std::vector<vx::TrueVortex>& vortices, bool exact,
  vtkFieldData* record)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> winding, index, exactArray;
  winding->SetName("Winding");
  index->SetName("LatticeIndex");
  index->SetNumberOfComponents(2);
  exactArray->SetName("Exact");
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  for (const vx::TrueVortex& v : vortices)
  {
    const vtkIdType id = points->InsertNextPoint(v.x, v.y, 0.0);
    verts->InsertNextCell(1, &id);
    winding->InsertNextValue(v.winding);
    const int nm[2] = { v.n, v.m };
    index->InsertNextTypedTuple(nm);
    exactArray->InsertNextValue(exact ? 1 : 0);
    displacement->InsertNextTuple3(v.dx, v.dy, 0.0);
  }
  truth->SetPoints(points);
  truth->SetVerts(verts);
  truth->GetPointData()->AddArray(winding);
  truth->GetPointData()->AddArray(index);
  truth->GetPointData()->AddArray(exactArray);
  truth->GetPointData()->AddArray(displacement);
  truth->GetFieldData()->PassData(record);
}

void WriteDetectedVortices(vtkPolyData* vortexOut, const std::vector<vx::DetectedVortex>& vortices,
  const vx::LatticeAnalysis& analysis, int totalWinding, bool fromMinima, double symmetryAngleDegrees,
  double z)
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
  auto addDouble = [fd](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  };
  AddInt(fd, "NumberOfVortices", static_cast<int>(vortices.size()));
  AddInt(fd, "TotalWinding", totalWinding);
  AddInt(fd, "InteriorVortices", analysis.interiorCount);
  addDouble("MeanNearestNeighbourDistance", analysis.medianNearestDistance);
  addDouble("MeanBondLength", analysis.meanBondLength);
  addDouble("MeanPsi6Magnitude", analysis.meanAbsPsi6);
  addDouble("GlobalPsi6Magnitude", std::abs(analysis.meanPsi6));
  addDouble("SymmetryAngle", symmetryAngleDegrees);
  vtkNew<vtkStringArray> method;
  method->SetName("DetectionMethod");
  method->InsertNextValue(fromMinima ? "minima" : "winding");
  fd->AddArray(method);
}

void WriteDetectionROI(vtkImageData* roiOut, vtkImageData* input, const int extent[6], int layer,
  const vx::MeasuredLattice& measured)
{
  double spacing[3], origin[3];
  input->GetSpacing(spacing);
  input->GetOrigin(origin);
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const vtkIdType offset = static_cast<vtkIdType>(layer) * nx * ny;
  roiOut->SetExtent(extent[0], extent[1], extent[2], extent[3], extent[4] + layer, extent[4] + layer);
  roiOut->SetOrigin(origin);
  roiOut->SetSpacing(spacing);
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
  vtkNew<vtkIntArray> nearestId;
  nearestId->SetName("VortexId");
  nearestId->SetNumberOfTuples(plane);
  for (vtkIdType k = 0; k < plane; ++k)
  {
    roi->SetValue(k, measured.roi[static_cast<std::size_t>(k)]);
    nearestId->SetValue(k, measured.roiVortex[static_cast<std::size_t>(k)]);
  }
  out->AddArray(roi);
  out->AddArray(nearestId);
  roiOut->GetFieldData()->PassData(input->GetFieldData());
}

void WriteRayPairs(vtkPolyData* raysOut, const std::vector<vx::RayPair>& pairs, double z)
{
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
}

void WriteBonds(vtkPolyData* bondsOut, const std::vector<vx::DetectedVortex>& vortices,
  const std::vector<vx::Bond>& bonds, const std::vector<double>& lengths, double z)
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
  for (std::size_t k = 0; k < bonds.size(); ++k)
  {
    const vtkIdType ids[2] = { bonds[k].a, bonds[k].b };
    lines->InsertNextCell(2, ids);
    length->InsertNextValue(lengths[k]);
  }
  bondsOut->SetPoints(bp);
  bondsOut->SetLines(lines);
  bondsOut->GetCellData()->AddArray(length);
}

std::vector<vx::Bond> DelaunayBonds(const std::vector<vx::DetectedVortex>& vortices)
{
  if (vortices.size() < 3)
  {
    return {};
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const vx::DetectedVortex& v : vortices)
  {
    points->InsertNextPoint(v.x, v.y, 0.0);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkDelaunay2D> delaunay;
  delaunay->SetInputData(cloud);
  delaunay->Update();
  vtkPolyData* triangles = delaunay->GetOutput();
  std::vector<std::vector<int>> polygons(static_cast<std::size_t>(triangles->GetNumberOfCells()));
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
  {
    triangles->GetCellPoints(c, ids);
    for (vtkIdType e = 0; e < ids->GetNumberOfIds(); ++e)
    {
      polygons[static_cast<std::size_t>(c)].push_back(static_cast<int>(ids->GetId(e)));
    }
  }
  return vx::UniqueBonds(polygons);
}

} // namespace adapter
} // namespace sonicvolume
