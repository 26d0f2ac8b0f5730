// SonicVolume core: modal areas from the traces of a ray through cells (CellTrace.h), and the
// combination of the areas of several pieces of data along one ray.
//
//  - MarchTraces: the exact march over any cells. Within each trace the field is the cell's
//    own interpolant; the pieces between its threshold crossings are mapped at their middles,
//    exactly as MarchExact does cell by cell on images. The result covers the stretches of the
//    ray inside the cells, and leaves open the gaps between them.
//  - GridTraces: the traces of a ray through an axis-aligned grid with any coordinates along
//    each axis (rectilinear grids; image cell data), cell by cell with a 3D-DDA.
//  - CombineCoverage: the areas of several pieces (blocks of a multiblock, levels of an AMR
//    hierarchy, the ranks of a distributed run) joined along the ray: where pieces overlap the
//    highest priority (the finest AMR level) wins, what no piece covers between the first
//    entry and the last exit is outside the data and gets the note of a non-finite value (the
//    OutsideRange policy, as a sample outside every cell always did), and neighbours of the
//    same note are joined.
//  - SampleTraces / MeanTraceLength: the fixed-step march through the same traces, with the
//    default step relative to the cells.
// Plain C++17, no VTK.
#ifndef SonicVolume_TraceMarch_h
#define SonicVolume_TraceMarch_h

#include "CellTrace.h"
#include "RayMarch.h"
#include "ScaleMapping.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace sonicvolume
{

/// The modal areas of one piece of data along a ray, with gaps where the piece has no cells
/// (area i ends before area i + 1 starts), and the piece's priority where pieces overlap.
struct CoveredAreas
{
  std::vector<ModalArea> areas;
  int priority = 0;
};

/// What a trace march met.
struct TraceMarchReport
{
  std::int64_t traces = 0;
  std::int64_t crossings = 0;
  std::int64_t nonFiniteTraces = 0;
  bool aborted = false;
};

/// Sorts the traces by start and clips their overlaps (neighbours sharing a face overlap by a
/// few ulps; a ray along a shared face lies in the cells on both sides), so that they follow
/// one another. MarchTraces and SampleTraces need it; MarchTraces calls it.
void SortTraces(TraceSet& set);

/// The exact modal areas of the ray through `set`, restricted to [clipStart, clipEnd] (the
/// segment Point1..Point2 as distances). Gaps narrower than `gapTolerance` are closed.
CoveredAreas MarchTraces(TraceSet& set, const ScaleMapping& mapping, double clipStart,
  double clipEnd, double gapTolerance, TraceMarchReport& report,
  const ProgressCallback& progress = nullptr);

/// An axis-aligned grid: point (i, j, k) at (x[0][i], x[1][j], x[2][k]), each coordinate list
/// strictly ascending, with `count` entries (1: a flat axis). `value(id)` is the field at point
/// id = i + j nx + k nx ny, or, with `cellData`, at cell id = i + j cx + k cx cy (cx = nx - 1,
/// or 1 for a flat axis).
struct AxisGrid
{
  std::vector<double> x[3];
  bool cellData = false;
  std::function<double(std::int64_t)> value;
};

/// Appends the traces of the segment p1 -> p2 through the grid's cells to `set` (distances
/// from p1). False when the grid is malformed (non-ascending coordinates, no value).
bool GridTraces(const AxisGrid& grid, const double p1[3], const double p2[3], TraceSet& set);

/// The areas of every piece along one ray combined (see above). `gapNote` is what a
/// non-finite value maps to; gaps and slivers narrower than `tolerance` are closed. entry and
/// exit: the first entry and last exit over the pieces; false when no piece covers anything.
bool CombineCoverage(const std::vector<CoveredAreas>& pieces, const Note& gapNote,
  double tolerance, std::vector<ModalArea>& areas, double& entry, double& exit);

/// The field at distance d through sorted traces (SortTraces): false outside every trace.
bool SampleTraces(const TraceSet& set, double d, double& value);

/// The mean length of the traces within [clipStart, clipEnd], the cells' size along the ray
/// (0 without traces): the default fixed step is a quarter of it.
double MeanTraceLength(const TraceSet& set, double clipStart, double clipEnd, std::int64_t& count);

} // namespace sonicvolume

#endif
