// Private to the SonicVolume::Filters module: the cells a ray passes through in any vtkDataSet
// that is not image data, handed to the core's exact cell tracing (CellTrace.h) one by one.
//
// How the ray finds its cells: a vtkStaticCellLocator's FindCellsAlongLine, which returns
// every cell whose bounding box the segment meets (sorted along it); the core then clips the
// ray to each candidate exactly and drops those it misses. Chosen over a face-to-face walk
// through the cell neighbours because it needs no neighbour links, is not derailed by a ray
// through a vertex or along a face (where a walk must choose among many neighbours), crosses
// gaps between disconnected parts and between blocks, and finds the entry cell by itself; the
// price is a few candidates per crossed cell (measured in Testing/Benchmarks/README.md). The
// locator is built once per dataset and kept while the dataset is unchanged, so moving the ray
// costs one query, not a rebuild.
#ifndef SonicRayCells_h
#define SonicRayCells_h

#include "CellTrace.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <map>
#include <string>

class vtkDataArray;
class vtkDataSet;
class vtkGenericCell;
class vtkIdList;
class vtkStaticCellLocator;

namespace sonicvolume
{
namespace adapter
{

/// Cells met that the core cannot solve exactly (higher-order, polygons, polyhedra), by VTK
/// class name, with how many: they are sampled every quarter of their size along the ray.
using FallbackCells = std::map<std::string, std::int64_t>;

class CellRayTracer
{
public:
  CellRayTracer();
  ~CellRayTracer();

  /// The dataset to trace through; its locator is (re)built only when it is another dataset
  /// or it was modified since the last build.
  void SetDataSet(vtkDataSet* data);
  /// How many times the locator was built (tests and benchmarks: a ray move builds none).
  int NumberOfLocatorBuilds() const { return this->Builds; }

  /// Appends the traces of the segment p1 -> p2 (distances from p1) through every cell of the
  /// dataset it crosses, with `array` on points or cells (`component`, -1 the magnitude).
  /// Ghost cells marked duplicate or hidden are skipped (their owner traces them).
  void Trace(const double p1[3], const double p2[3], vtkDataArray* array, bool onPoints,
    int component, TraceSet& set, FallbackCells& fallback);

private:
  CellRayTracer(const CellRayTracer&) = delete;
  CellRayTracer& operator=(const CellRayTracer&) = delete;
  void Sample(vtkIdType cellId, const RayLine& line, double length, vtkDataArray* array,
    bool onPoints, int component, TraceSet& set);

  vtkDataSet* Data = nullptr;
  vtkMTimeType DataTime = 0;
  int Builds = 0;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  vtkNew<vtkIdList> Candidates;
  vtkNew<vtkIdList> Points;
  vtkNew<vtkGenericCell> Cell;
};

} // namespace adapter
} // namespace sonicvolume

#endif
