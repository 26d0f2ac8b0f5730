#include "SonicRayCells.h"

#include "RayMarch.h"
#include "SonicFieldAccess.h"

#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace sonicvolume
{
namespace adapter
{
namespace
{

// The core's shape of a VTK linear cell type; false for types it cannot solve exactly.
bool ShapeOf(int type, CellShape& shape)
{
  switch (type)
  {
    case VTK_TRIANGLE:
      shape = CellShape::Triangle;
      return true;
    case VTK_PIXEL:
      shape = CellShape::Pixel;
      return true;
    case VTK_QUAD:
      shape = CellShape::Quad;
      return true;
    case VTK_TETRA:
      shape = CellShape::Tetra;
      return true;
    case VTK_VOXEL:
      shape = CellShape::Voxel;
      return true;
    case VTK_HEXAHEDRON:
      shape = CellShape::Hexahedron;
      return true;
    case VTK_WEDGE:
      shape = CellShape::Wedge;
      return true;
    case VTK_PYRAMID:
      shape = CellShape::Pyramid;
      return true;
    default:
      return false;
  }
}

// Vertices and lines have no extent a ray can run through.
bool WithoutExtent(int type)
{
  return type == VTK_EMPTY_CELL || type == VTK_VERTEX || type == VTK_POLY_VERTEX ||
    type == VTK_LINE || type == VTK_POLY_LINE || type == VTK_QUADRATIC_EDGE ||
    type == VTK_CUBIC_LINE || type == VTK_LAGRANGE_CURVE || type == VTK_BEZIER_CURVE;
}

} // namespace

CellRayTracer::CellRayTracer() = default;
CellRayTracer::~CellRayTracer() = default;

void CellRayTracer::SetDataSet(vtkDataSet* data)
{
  if (data == this->Data && this->Locator && data && data->GetMTime() == this->DataTime)
  {
    return;
  }
  this->Data = data;
  this->DataTime = data ? data->GetMTime() : 0;
  this->Locator = nullptr;
  if (data && data->GetNumberOfCells() > 0)
  {
    this->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    this->Locator->SetDataSet(data);
    this->Locator->BuildLocator();
    ++this->Builds;
    // Lazily built cell structures (e.g. a structured grid's cell types) before any query.
    data->GetCell(0, this->Cell);
  }
}

void CellRayTracer::Trace(const double p1[3], const double p2[3], vtkDataArray* array,
  bool onPoints, int component, TraceSet& set, FallbackCells& fallback)
{
  if (!this->Locator || !array)
  {
    return;
  }
  vtkDataSet* data = this->Data;
  // Candidates: every cell whose bounds the segment meets, with a tolerance of 1e-9 of the
  // data's size so that a ray along a face or through a vertex keeps the cells on both sides.
  const double tolerance = 1e-9 * std::sqrt(std::max(data->GetLength2(), 1e-300));
  double a[3] = { p1[0], p1[1], p1[2] }, b[3] = { p2[0], p2[1], p2[2] };
  this->Locator->FindCellsAlongLine(a, b, tolerance, this->Candidates);
  const RayLine line = MakeRayLine(p1, p2);
  const double length = std::hypot(p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]);
  vtkUnsignedCharArray* ghosts = data->GetCellGhostArray();
  const unsigned char skip = vtkDataSetAttributes::DUPLICATECELL | vtkDataSetAttributes::HIDDENCELL;
  CellNodes nodes;
  nodes.pointData = onPoints;
  for (vtkIdType c = 0; c < this->Candidates->GetNumberOfIds(); ++c)
  {
    const vtkIdType cellId = this->Candidates->GetId(c);
    if (ghosts && (ghosts->GetValue(cellId) & skip))
    {
      continue;
    }
    const int type = data->GetCellType(cellId);
    if (WithoutExtent(type))
    {
      continue;
    }
    data->GetCellPoints(cellId, this->Points);
    const vtkIdType count = this->Points->GetNumberOfIds();
    // A triangle strip is triangles, and a polygon of three points is a triangle.
    if (type == VTK_TRIANGLE_STRIP || (type == VTK_POLYGON && count == 3))
    {
      nodes.shape = CellShape::Triangle;
      for (vtkIdType t = 0; t + 2 < count; ++t)
      {
        for (int i = 0; i < 3; ++i)
        {
          data->GetPoint(this->Points->GetId(t + i), nodes.x[i]);
          nodes.values[i] = onPoints ? ValueOf(array, this->Points->GetId(t + i), component) : 0.0;
        }
        if (!onPoints)
        {
          nodes.values[0] = ValueOf(array, cellId, component);
        }
        TraceCell(nodes, line, cellId, set);
      }
      continue;
    }
    if (!ShapeOf(type, nodes.shape) || count != NodeCount(nodes.shape))
    {
      const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
      ++fallback[name ? name : ("cell type " + std::to_string(type))];
      this->Sample(cellId, line, length, array, onPoints, component, set);
      continue;
    }
    for (vtkIdType i = 0; i < count; ++i)
    {
      data->GetPoint(this->Points->GetId(i), nodes.x[i]);
      if (onPoints)
      {
        nodes.values[i] = ValueOf(array, this->Points->GetId(i), component);
      }
    }
    if (!onPoints)
    {
      nodes.values[0] = ValueOf(array, cellId, component);
    }
    TraceCell(nodes, line, cellId, set);
  }
}

void CellRayTracer::Sample(vtkIdType cellId, const RayLine& line, double length,
  vtkDataArray* array, bool onPoints, int component, TraceSet& set)
{
  // A cell the core cannot solve: its own EvaluatePosition every quarter of its extent along
  // the ray, where the ray crosses its bounding box; the ends of the stretch inside it found
  // by bisection, so that it meets its neighbours' exact traces without a gap.
  this->Data->GetCell(cellId, this->Cell);
  vtkGenericCell* cell = this->Cell;
  double bounds[6];
  cell->GetBounds(bounds);
  const double p1[3] = { line.origin[0], line.origin[1], line.origin[2] };
  double p2[3];
  for (int a = 0; a < 3; ++a)
  {
    p2[a] = line.origin[a] + length * line.direction[a];
  }
  double t0 = 0.0, t1 = 0.0;
  if (!ClipSegmentToBox(p1, p2, bounds, t0, t1))
  {
    return;
  }
  std::vector<double> weights(static_cast<std::size_t>(std::max<vtkIdType>(8, cell->GetNumberOfPoints())));
  auto evaluate = [&](double d, double& value) {
    double x[3], closest[3], pcoords[3], dist2 = 0.0;
    int subId = 0;
    for (int a = 0; a < 3; ++a)
    {
      x[a] = line.origin[a] + d * line.direction[a];
    }
    if (cell->EvaluatePosition(x, closest, subId, pcoords, dist2, weights.data()) != 1)
    {
      return false;
    }
    value = 0.0;
    if (!onPoints)
    {
      value = ValueOf(array, cellId, component);
      return true;
    }
    for (vtkIdType i = 0; i < cell->GetNumberOfPoints(); ++i)
    {
      value += weights[i] * ValueOf(array, cell->GetPointId(i), component);
    }
    return true;
  };
  const double d0 = t0 * length, d1 = t1 * length;
  const double step = 0.25 * (d1 - d0);
  std::vector<std::array<double, 2>> samples;
  double low = INFINITY, high = -INFINITY;
  for (int k = 0; k < 4; ++k)
  {
    const double d = d0 + (k + 0.5) * step;
    double v = 0.0;
    if (evaluate(d, v))
    {
      samples.push_back({ { d, v } });
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  if (samples.empty())
  {
    return;
  }
  // The ends of the inside stretch, between the first (last) inside sample and the box.
  auto bisect = [&](double inside, double outside) {
    double v = 0.0;
    for (int i = 0; i < 50 && std::fabs(outside - inside) > 1e-12 * (d1 - d0); ++i)
    {
      const double m = 0.5 * (inside + outside);
      (evaluate(m, v) ? inside : outside) = m;
    }
    return inside;
  };
  const double start = bisect(samples.front()[0], d0);
  const double end = bisect(samples.back()[0], d1);
  AddSampledTrace(start, end, samples, low, high, cellId, set);
}

} // namespace adapter
} // namespace sonicvolume
