// SonicVolume core: a ray through one cell of any linear type, exactly: where the ray is inside
// the cell (its trace) and the field there with the cell's own interpolation, so that the
// march (TraceMarch.h) can find where the field crosses each degree threshold.
//
// What is exact where (VTK's linear cells, given by their nodes in VTK's order):
//  - tetrahedra and triangles: linear, so the trace and the field along it are closed forms;
//  - voxels, pixels, and hexahedra, quads and wedges whose map from parametric space is affine
//    (parallelepipeds, parallelograms, prisms with parallel congruent ends): the trace is the
//    clip of a straight parametric segment, the field along it a cubic (at most) solved as on
//    image data (CubicRootsInInterval);
//  - every other hexahedron, wedge, pyramid and quad (curvilinear cells): iso-parametric. The
//    ray is a curve in parametric space; its ends on the faces and its threshold crossings are
//    the zeros of multilinear systems, found by the certified search of MultilinearRoots.h to
//    1e-13 in parametric units.
// Two-dimensional cells count only for a ray in their plane (2D data); a ray that pierces a
// surface touches it at a point and gets no trace, as a sample would find no cell.
// Cell data is constant over each cell, so its boundaries are the traces' ends: the cells' faces.
// Plain C++17, no VTK.
#ifndef SonicVolume_CellTrace_h
#define SonicVolume_CellTrace_h

#include "MultilinearRoots.h"

#include <array>
#include <cstdint>
#include <vector>

namespace sonicvolume
{

/// The linear cell shapes the exact march knows. Nodes are given in VTK's order and the
/// parametric coordinates are VTK's (vtkTetra, vtkHexahedron, vtkWedge, vtkPyramid, ...).
enum class CellShape : std::uint8_t
{
  Triangle,
  Pixel,
  Quad,
  Tetra,
  Voxel,
  Hexahedron,
  Wedge,
  Pyramid
};

/// The number of nodes of a shape.
int NodeCount(CellShape shape);

/// One cell as plain arrays: its nodes and the field there. For cell data (`pointData`
/// false) values[0] is the cell's value, constant over it.
struct CellNodes
{
  CellShape shape = CellShape::Tetra;
  double x[8][3] = {};
  double values[8] = {};
  bool pointData = true;
};

/// The ray as a line: origin + d direction with |direction| = 1, d the distance from the
/// origin (Point1). n1, n2 complete an orthonormal frame.
struct RayLine
{
  double origin[3] = { 0.0, 0.0, 0.0 };
  double direction[3] = { 1.0, 0.0, 0.0 };
  double n1[3] = { 0.0, 1.0, 0.0 };
  double n2[3] = { 0.0, 0.0, 1.0 };
};

/// The line from p1 through p2 (distinct, finite).
RayLine MakeRayLine(const double p1[3], const double p2[3]);

enum class TraceKind : std::uint8_t
{
  Cubic,         // value = poly(s), s = (d - start) / (end - start) in [0, 1]
  Isoparametric, // value through the parametric inversion of TraceSet::iso[index]
  Samples        // TraceSet::samples[index .. index + count): (distance, value), fallback cells
};

/// One cell's share of the ray and the field on it.
struct CellTrace
{
  double start = 0.0; // distances from the line's origin
  double end = 0.0;
  double low = 0.0;   // bounds of the field on the trace (from the node values)
  double high = 0.0;
  TraceKind kind = TraceKind::Cubic;
  double poly[4] = { 0.0, 0.0, 0.0, 0.0 };
  std::int32_t index = -1;
  std::int32_t count = 0;
  std::int64_t cell = -1; // the cell's id in its dataset (for diagnostics)
};

/// An iso-parametric cell in the frame of its ray: the geometry as multilinear functions of
/// the parametric coordinates r (n1 and n2 offsets from the line, and d - offset, for a 3D cell;
/// the in-plane offset and d - offset for a 2D cell), the field's corner values, and the
/// parametric points where its trace starts and ends (starting guesses for the inversion).
struct IsoCell
{
  MultilinearSystem geometry;
  double values[8] = {};
  double offset = 0.0;  // the distance of the frame's origin
  double size = 1.0;    // the cell's size (largest corner distance), for tolerances
  bool triangle = false; // parametric domain r0 + r1 <= 1 (wedges)
  bool pointData = true;
  double rStart[3] = { 0.0, 0.0, 0.0 };
  double rEnd[3] = { 0.0, 0.0, 0.0 };
};

/// Counts of what tracing met, for the caller's messages and tests.
struct TraceStatistics
{
  std::int64_t closedForm = 0;    // cells traced in closed form
  std::int64_t isoparametric = 0; // cells traced iso-parametrically
  std::int64_t degenerate = 0;    // zero-volume (or zero-area) cells, skipped
  std::int64_t undecided = 0;     // searches that stopped (zeros not isolated: see RootReport)
  std::int64_t uncertified = 0;   // zeros below tolerance that could not be certified
};

/// The traces of one ray through the cells of one dataset (or one block).
struct TraceSet
{
  std::vector<CellTrace> traces;
  std::vector<IsoCell> iso;
  std::vector<std::array<double, 2>> samples;
  TraceStatistics statistics;
  void Clear();
};

/// Adds the traces of `line` through `cell` to `set`: none when the line misses the cell or only
/// touches it, more than one for a curved cell the line leaves and re-enters.
void TraceCell(const CellNodes& cell, const RayLine& line, std::int64_t cellId, TraceSet& set);

/// A fallback trace of samples (distance, value) of a cell the march cannot solve exactly
/// (higher-order cells): [start, end] and the samples within it, ascending.
void AddSampledTrace(double start, double end, const std::vector<std::array<double, 2>>& samples,
  double low, double high, std::int64_t cellId, TraceSet& set);

/// The field on `trace` at distance d (start <= d <= end).
double TraceValue(const TraceSet& set, const CellTrace& trace, double d);

/// The distances in (start, end) where the field on `trace` crosses `threshold`, ascending,
/// appended to `crossings` (a Samples trace has none: its pieces are its samples').
void TraceCrossings(TraceSet& set, const CellTrace& trace, double threshold,
  std::vector<double>& crossings);

/// The integral of the field over [a, b] within `trace` (continuous pitch).
double TraceIntegral(const TraceSet& set, const CellTrace& trace, double a, double b);

} // namespace sonicvolume

#endif
