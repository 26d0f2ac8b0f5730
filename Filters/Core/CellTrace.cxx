// SonicVolume core: tracing a ray through one cell (see CellTrace.h): the frame of the ray,
// the closed forms (tetrahedra, and every cell whose parametric map is affine) and the
// values, crossings and integrals of the traces. The iso-parametric cells are traced in
// CellTraceIso.cxx.
//
// Design notes
//  - Every cell is expressed relative to the point of the line closest to its centroid (the
//    frame's origin, at distance `offset`), so the numbers solved are of the cell's size
//    whatever the ray's length or the world coordinates; distances are offset + local.
//  - Hexahedra, voxels, wedges, pyramids, quads, pixels and triangles are all multilinear maps
//    of the unit box (a wedge or a triangle on its half r0 + r1 <= 1, a pyramid with its top
//    face collapsed to the apex): their corners, with the missing ones extrapolated, are the
//    corners of a unit box, so one representation serves the affine test, the closed form and
//    the iso-parametric search.
//  - Clipping is exact, so a trace ends on the face it crosses (cell data's boundaries are the
//    faces); neighbours then meet to rounding, and the march closes such sliver gaps. Only a
//    line parallel to a face is judged with a tolerance (ClipLinear), so that a ray along a face
//    shared by two cells is inside one of them at least.
#include "CellTrace.h"

#include "CellTraceDetail.h"
#include "RayMarch.h"
#include "RayMarchDetail.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sonicvolume
{

using celltrace_detail::Dot;
using celltrace_detail::Frame;

namespace
{

// A coordinate that changes by less than this over the cell's size counts as constant along
// the line (the line parallel to a face): it is then inside when within this of the bounds.
constexpr double Parallel = 1e-12;

// The interval of d where alpha + beta d >= 0 (and, with `upper`, <= 1), narrowed into
// [lo, hi]; false when empty. The bounds are exact (a trace ends on the face), except for a
// line parallel to the face, which counts as inside when within Parallel of it: a ray along a
// face shared by two cells is then inside at least one of them whatever the rounding.
bool ClipLinear(double alpha, double beta, bool upper, double size, double& lo, double& hi)
{
  const double bounds[2] = { 0.0, 1.0 };
  for (int side = 0; side < (upper ? 2 : 1); ++side)
  {
    const double bound = bounds[side];
    const bool below = side == 1; // alpha + beta d <= bound
    if (std::fabs(beta) * size <= Parallel)
    {
      if (below ? alpha > bound + Parallel : alpha < bound - Parallel)
      {
        return false;
      }
      continue;
    }
    const double d = (bound - alpha) / beta;
    if ((beta > 0.0) != below)
    {
      lo = std::max(lo, d);
    }
    else
    {
      hi = std::min(hi, d);
    }
  }
  return lo < hi;
}

void Normalize(double v[3])
{
  const double n = std::sqrt(Dot(v, v));
  for (int a = 0; a < 3; ++a)
  {
    v[a] /= n;
  }
}

void Cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

double Determinant(const double m[3][3])
{
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

void NodeRange(const CellNodes& cell, double& low, double& high)
{
  const int count = cell.pointData ? NodeCount(cell.shape) : 1;
  low = std::numeric_limits<double>::infinity();
  high = -low;
  for (int i = 0; i < count; ++i)
  {
    low = std::min(low, cell.values[i]);
    high = std::max(high, cell.values[i]);
  }
}

// A linear cell: barycentric coordinates along the line are linear in d.
void TraceTetra(const CellNodes& cell, const RayLine& line, std::int64_t cellId, TraceSet& set)
{
  double e[3][3];
  double size = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      e[a][i] = cell.x[i + 1][a] - cell.x[0][a];
    }
    size = std::max(size, std::sqrt(e[0][i] * e[0][i] + e[1][i] * e[1][i] + e[2][i] * e[2][i]));
  }
  const double det = Determinant(e);
  if (!(std::fabs(det) > 1e-12 * size * size * size))
  {
    ++set.statistics.degenerate;
    return;
  }
  // The frame's origin: the point of the line closest to node 0.
  double rel[3];
  for (int a = 0; a < 3; ++a)
  {
    rel[a] = cell.x[0][a] - line.origin[a];
  }
  const double offset = Dot(rel, line.direction);
  double o[3];
  for (int a = 0; a < 3; ++a)
  {
    o[a] = line.origin[a] + offset * line.direction[a] - cell.x[0][a];
  }
  // lambda_{1..3}(d) = E^-1 (o + d u): the inverse by cofactors.
  double inv[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      inv[i][j] = (e[i1][j1] * e[i2][j2] - e[i1][j2] * e[i2][j1]) / det;
    }
  }
  double alpha[4], beta[4];
  alpha[0] = 1.0;
  beta[0] = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    alpha[i + 1] = inv[i][0] * o[0] + inv[i][1] * o[1] + inv[i][2] * o[2];
    beta[i + 1] = inv[i][0] * line.direction[0] + inv[i][1] * line.direction[1] +
      inv[i][2] * line.direction[2];
    alpha[0] -= alpha[i + 1];
    beta[0] -= beta[i + 1];
  }
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
  {
    if (!ClipLinear(alpha[i], beta[i], false, size, lo, hi))
    {
      return;
    }
  }
  if (!(hi - lo > 1e-12 * size))
  {
    return; // touches an edge or a vertex only
  }
  CellTrace trace;
  trace.start = offset + lo;
  trace.end = offset + hi;
  trace.cell = cellId;
  if (cell.pointData)
  {
    double fa = 0.0, fb = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      fa += (alpha[i] + beta[i] * lo) * cell.values[i];
      fb += (alpha[i] + beta[i] * hi) * cell.values[i];
    }
    trace.poly[0] = fa;
    trace.poly[1] = fb - fa;
    trace.low = std::min(fa, fb);
    trace.high = std::max(fa, fb);
  }
  else
  {
    trace.poly[0] = cell.values[0];
    trace.low = trace.high = cell.values[0];
  }
  ++set.statistics.closedForm;
  set.traces.push_back(trace);
}

// An affine multilinear cell: r(d) = alpha + beta d is a straight parametric segment, clipped
// to the domain; the field along it is the (at most) cubic of the image march.
void TraceAffine(const Frame& frame, const CellNodes& cell, std::int64_t cellId, TraceSet& set)
{
  const int n = frame.dims;
  double A[3][3] = {}, rhs[3], alpha[3] = {}, beta[3] = {};
  for (int k = 0; k < n; ++k)
  {
    for (int a = 0; a < n; ++a)
    {
      A[k][a] = frame.geometry.corner[k][1 << a] - frame.geometry.corner[k][0];
    }
  }
  // alpha = A^-1 (-F0), beta = A^-1 e_d (the last frame coordinate is the distance).
  for (int pass = 0; pass < 2; ++pass)
  {
    double M[3][3];
    for (int k = 0; k < n; ++k)
    {
      for (int a = 0; a < n; ++a)
      {
        M[k][a] = A[k][a];
      }
      rhs[k] = pass == 0 ? -frame.geometry.corner[k][0] : (k == n - 1 ? 1.0 : 0.0);
    }
    if (!celltrace_detail::SolveLinear(n, M, rhs, pass == 0 ? alpha : beta))
    {
      ++set.statistics.degenerate;
      return;
    }
  }
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (int a = 0; a < n; ++a)
  {
    if (!ClipLinear(alpha[a], beta[a], true, frame.size, lo, hi))
    {
      return;
    }
  }
  if (frame.triangle &&
    !ClipLinear(1.0 - alpha[0] - alpha[1], -beta[0] - beta[1], false, frame.size, lo, hi))
  {
    return;
  }
  if (!(hi - lo > 1e-12 * frame.size))
  {
    return;
  }
  CellTrace trace;
  trace.start = frame.offset + lo;
  trace.end = frame.offset + hi;
  trace.cell = cellId;
  NodeRange(cell, trace.low, trace.high);
  if (cell.pointData)
  {
    double c[2][2][2], u0[3] = { 0.0, 0.0, 0.0 }, du[3] = { 0.0, 0.0, 0.0 };
    for (int corner = 0; corner < 8; ++corner)
    {
      const int flat = n == 2 ? (corner & 3) : corner; // a 2D cell repeats its layer
      c[corner & 1][(corner >> 1) & 1][(corner >> 2) & 1] = frame.values[flat];
    }
    for (int a = 0; a < n; ++a)
    {
      u0[a] = alpha[a] + beta[a] * lo;
      du[a] = beta[a] * (hi - lo);
    }
    raymarch_detail::TrilinearAlongSegment(c, u0, du, trace.poly);
  }
  else
  {
    trace.poly[0] = cell.values[0];
  }
  ++set.statistics.closedForm;
  set.traces.push_back(trace);
}

} // namespace

int NodeCount(CellShape shape)
{
  switch (shape)
  {
    case CellShape::Triangle:
      return 3;
    case CellShape::Pixel:
    case CellShape::Quad:
    case CellShape::Tetra:
      return 4;
    case CellShape::Pyramid:
      return 5;
    case CellShape::Wedge:
      return 6;
    case CellShape::Voxel:
    case CellShape::Hexahedron:
      return 8;
  }
  return 0;
}

RayLine MakeRayLine(const double p1[3], const double p2[3])
{
  RayLine line;
  for (int a = 0; a < 3; ++a)
  {
    line.origin[a] = p1[a];
    line.direction[a] = p2[a] - p1[a];
  }
  Normalize(line.direction);
  // n1: perpendicular to the direction, from the axis least aligned with it.
  int least = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::fabs(line.direction[a]) < std::fabs(line.direction[least]))
    {
      least = a;
    }
  }
  double axis[3] = { 0.0, 0.0, 0.0 };
  axis[least] = 1.0;
  Cross(line.direction, axis, line.n1);
  Normalize(line.n1);
  Cross(line.direction, line.n1, line.n2);
  return line;
}

void TraceSet::Clear()
{
  this->traces.clear();
  this->iso.clear();
  this->samples.clear();
  this->statistics = TraceStatistics{};
}

void TraceCell(const CellNodes& given, const RayLine& line, std::int64_t cellId, TraceSet& set)
{
  // A cell with a NaN or infinite node value is mapped whole by the OutsideRange policy, as
  // the image march maps such a cell: its trace is the constant NaN.
  const CellNodes* use = &given;
  CellNodes nonFinite;
  const int count = given.pointData ? NodeCount(given.shape) : 1;
  for (int i = 0; i < count; ++i)
  {
    if (!std::isfinite(given.values[i]))
    {
      nonFinite = given;
      nonFinite.pointData = false;
      nonFinite.values[0] = std::numeric_limits<double>::quiet_NaN();
      use = &nonFinite;
      break;
    }
  }
  const CellNodes& cell = *use;
  if (cell.shape == CellShape::Tetra)
  {
    TraceTetra(cell, line, cellId, set);
    return;
  }
  Frame frame;
  if (!celltrace_detail::MakeFrame(cell, line, frame))
  {
    if (frame.degenerate)
    {
      ++set.statistics.degenerate;
    }
    return; // a 2D cell out of the ray's plane: the ray pierces it at most
  }
  if (frame.affine)
  {
    TraceAffine(frame, cell, cellId, set);
    return;
  }
  celltrace_detail::TraceIsoparametric(frame, cell, cellId, set);
}

void AddSampledTrace(double start, double end, const std::vector<std::array<double, 2>>& samples,
  double low, double high, std::int64_t cellId, TraceSet& set)
{
  if (!(end > start) || samples.empty())
  {
    return;
  }
  CellTrace trace;
  trace.start = start;
  trace.end = end;
  trace.low = low;
  trace.high = high;
  trace.kind = TraceKind::Samples;
  trace.index = static_cast<std::int32_t>(set.samples.size());
  trace.count = static_cast<std::int32_t>(samples.size());
  trace.cell = cellId;
  set.samples.insert(set.samples.end(), samples.begin(), samples.end());
  set.traces.push_back(trace);
}

double TraceValue(const TraceSet& set, const CellTrace& trace, double d)
{
  switch (trace.kind)
  {
    case TraceKind::Cubic:
    {
      const double length = trace.end - trace.start;
      const double s = length > 0.0 ? std::min(1.0, std::max(0.0, (d - trace.start) / length)) : 0.0;
      return raymarch_detail::Evaluate(trace.poly, s);
    }
    case TraceKind::Isoparametric:
      return celltrace_detail::IsoValue(set.iso[trace.index], trace, d);
    case TraceKind::Samples:
    {
      // The sample whose piece (halfway to its neighbours) holds d.
      const auto* first = set.samples.data() + trace.index;
      const auto* last = first + trace.count;
      const auto* it = std::lower_bound(first, last, d,
        [](const std::array<double, 2>& sample, double x) { return sample[0] < x; });
      if (it == last)
      {
        return (last - 1)->at(1);
      }
      if (it != first && d - (it - 1)->at(0) < it->at(0) - d)
      {
        --it;
      }
      return it->at(1);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

void TraceCrossings(TraceSet& set, const CellTrace& trace, double threshold,
  std::vector<double>& crossings)
{
  if (!(threshold >= trace.low && threshold <= trace.high) || trace.kind == TraceKind::Samples ||
    !(trace.low < trace.high))
  {
    return; // outside the field's range on the trace, a constant, or a NaN trace
  }
  if (trace.kind == TraceKind::Isoparametric)
  {
    celltrace_detail::IsoCrossings(set, trace, threshold, crossings);
    return;
  }
  std::vector<double> roots;
  CubicRootsInInterval(trace.poly[3], trace.poly[2], trace.poly[1], trace.poly[0], threshold, 0.0,
    1.0, roots);
  const double length = trace.end - trace.start;
  for (double s : roots)
  {
    if (s > 0.0 && s < 1.0)
    {
      crossings.push_back(trace.start + s * length);
    }
  }
}

double TraceIntegral(const TraceSet& set, const CellTrace& trace, double a, double b)
{
  if (!(b > a))
  {
    return 0.0;
  }
  if (trace.kind == TraceKind::Cubic)
  {
    const double length = trace.end - trace.start;
    if (!(length > 0.0))
    {
      return trace.poly[0] * (b - a);
    }
    return raymarch_detail::IntegrateCubic(trace.poly, (a - trace.start) / length,
             (b - trace.start) / length) * length;
  }
  if (trace.kind == TraceKind::Samples)
  {
    return TraceValue(set, trace, 0.5 * (a + b)) * (b - a); // the pieces are constant
  }
  // Iso-parametric: 4-point Gauss-Legendre (exact for a cubic along the ray).
  static const double nodes[4] = { -0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
    0.8611363115940526 };
  static const double weights[4] = { 0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
    0.3478548451374538 };
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    sum += weights[i] * TraceValue(set, trace, 0.5 * (a + b) + 0.5 * (b - a) * nodes[i]);
  }
  return 0.5 * (b - a) * sum;
}

} // namespace sonicvolume
