// Private to SonicFieldMarch*.cxx: one leaf of the marched input and how it is seen.
#ifndef SonicFieldMarchBlock_h
#define SonicFieldMarchBlock_h

#include "SonicFieldMarch.h"
#include "SonicFieldSampler.h"
#include "TraceMarch.h"

#include <functional>
#include <memory>

namespace sonicvolume
{
namespace adapter
{

struct FieldMarch::Block
{
  enum class Kind
  {
    Image, // image point data: MarchExact on its grid
    Axis,  // rectilinear grids and image cell data: GridTraces
    Cells  // any other dataset: the cell locator and the core's cell traces
  };
  Kind kind = Kind::Cells;
  vtkDataSet* data = nullptr;
  vtkDataArray* array = nullptr;
  bool onPoints = true;
  int component = 0;
  int priority = 0;
  GridField grid;                                            // Image
  AxisGrid axes;                                             // Axis
  std::function<void(const double[3], double[3])> toGrid;    // Axis on an oriented image
  CellRayTracer* tracer = nullptr;                           // Cells (owned by FieldMarch)
  std::unique_ptr<FieldSampler> sampler;                     // Image, under the fixed step
  TraceSet traces; // Axis, Cells: the current ray's, in world distances from its p1

  /// The traces of `ray` through this leaf into `traces` (Axis, Cells), sorted.
  void TraceRay(const ScanRay& ray, FallbackCells& fallback);
};

} // namespace adapter
} // namespace sonicvolume

#endif
