// SonicVolume core: marching a scan ray through a field and cutting it into modal areas
// (runs of constant scale degree), paper section 3.4.2 and Fig. 4.
//
// Two ways, so that run time can be weighed against error:
//  - MarchExact: for a regular grid with trilinear interpolation. It walks the cells the ray
//    crosses (3D-DDA) and, inside each cell, solves where the interpolated field crosses each
//    degree threshold. Along a ray the trilinear interpolant is a cubic in the ray parameter,
//    so the crossings are the roots of a cubic, found on its monotonic pieces.
//  - MarchFixedStep: samples any field at a fixed step and puts each boundary halfway between
//    the two samples that differ (error at most half a step). Works for any dataset through a
//    sampling callback.
// Plain C++17, no VTK.
#ifndef SonicVolume_RayMarch_h
#define SonicVolume_RayMarch_h

#include "ScaleMapping.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sonicvolume
{

/// One run of constant key along the ray. Distances are measured from the ray's start
/// point (Point1) in world units; `end` of one area is `start` of the next.
struct ModalArea
{
  double start = 0.0;
  double end = 0.0;
  int degree = 0;     // scale degree, or SilentDegree
  int key = 0;        // MIDI key, or SilentKey
  /// The degree's frequency; with a continuous-pitch mapping (ScaleMapping::IsContinuous) the
  /// continuous pitch of the area's mean value along the ray instead (the policy's value
  /// standing in for out-of-range and non-finite stretches): the areas keep the quantised
  /// degrees for their timing, and a tiny field difference gives a tiny frequency difference.
  double frequency = 0.0;
};

/// Clips the segment p1 -> p2 to an axis-aligned box (xmin, xmax, ymin, ymax, zmin, zmax).
/// On a hit returns true with the parametric interval [t0, t1] within [0, 1]; a segment that
/// only touches the box at one point counts as a miss. Handles zero-length directions.
bool ClipSegmentToBox(const double p1[3], const double p2[3], const double bounds[6], double& t0,
  double& t1);

/// The same for the line origin + t direction: narrows [t0, t1] (in/out, the part of the line
/// of interest) to the part inside the box. On a miss (or a single point) returns false and
/// leaves t0, t1 unchanged. ClipSegmentToBox is this line clipping with [0, 1].
bool ClipLineToBox(const double origin[3], const double direction[3], const double bounds[6],
  double& t0, double& t1);

/// A regular grid (vtkImageData-like): point (i, j, k) sits at origin + (i, j, k) * spacing.
/// `value(i, j, k)` returns the scalar at a point (NaN allowed). Dimensions of 1 along an axis
/// are allowed (2D and 1D grids): that axis is then not interpolated.
struct RegularGrid
{
  int dims[3] = { 1, 1, 1 };
  double origin[3] = { 0, 0, 0 };
  double spacing[3] = { 1, 1, 1 };
  std::function<double(int, int, int)> value;
};

/// Status of a march, for the caller's warnings.
struct MarchReport
{
  bool hit = false;          // did the ray cross the data at all
  double entry = 0.0;        // distance from Point1 where it enters the data
  double exit = 0.0;         // and leaves it
  std::int64_t cellsVisited = 0;
  std::int64_t nonFiniteCells = 0; // cells with a NaN/Inf corner (mapped by the policy)
  bool aborted = false;
};

/// Called now and then with the fraction done; return false to abort.
using ProgressCallback = std::function<bool(double)>;

/// Exact modal areas of the trilinear field along p1 -> p2, clipped to the grid's bounds.
/// Adjacent runs of the same key are merged, so each area is one modal area. Returns an empty
/// vector (and report.hit == false) when the ray misses the grid.
std::vector<ModalArea> MarchExact(const RegularGrid& grid, const ScaleMapping& mapping,
  const double p1[3], const double p2[3], MarchReport& report,
  const ProgressCallback& progress = nullptr);

/// Modal areas from samples at distances entry + (k + 1/2) h for k = 0 .. ceil(len / h) - 1
/// (the last sample clamped inside), where `sample(distance)` returns the field at that
/// distance from Point1. Boundaries are placed halfway between differing samples.
/// `entry`/`exit` are the distances where the ray is inside the data (e.g. from
/// ClipSegmentToBox). step must be > 0; at most maxSamples samples are taken (an error
/// message is returned through `error` beyond that).
std::vector<ModalArea> MarchFixedStep(const std::function<double(double)>& sample,
  const ScaleMapping& mapping, double entry, double exit, double step, std::int64_t maxSamples,
  MarchReport& report, std::string& error, const ProgressCallback& progress = nullptr);

/// Real roots of a*t^3 + b*t^2 + c*t + d = value in [lo, hi], ascending. Robust for degenerate
/// cubics (a, b or c zero): the interval is split at the critical points and each monotonic
/// piece is solved by safeguarded bisection/Newton to full double precision.
void CubicRootsInInterval(double a, double b, double c, double d, double value, double lo,
  double hi, std::vector<double>& roots);

} // namespace sonicvolume

#endif
