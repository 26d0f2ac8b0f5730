// SonicVolume core: a ray through a multilinear cell in the ray's frame (CellTraceDetail.h):
// the frame itself, and the iso-parametric traces of cells whose parametric map is not affine
// (general hexahedra, wedges, pyramids, quads).
//
// Design notes
//  - In the ray's frame the ray is "every offset coordinate zero", so each question is a zero
//    of multilinear functions of r (MultilinearRoots.h):
//      where it enters or leaves: the offsets on each face of the parametric domain;
//      where the field crosses a threshold: the offsets and f - threshold in the whole cell;
//      the point at distance D: the offsets and d - D.
//  - The faces' hits, sorted by distance, bound the stretches where the ray may be inside; a
//    stretch counts when its middle point has a parametric preimage in the domain.
//  - Values at a distance are found by Newton's method from the straight parametric guess
//    between the trace's ends (fast; the map is one to one on a valid cell, so a converged
//    preimage inside the domain is the preimage); if Newton fails the certified search decides.
#include "CellTraceDetail.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sonicvolume
{
namespace celltrace_detail
{

namespace
{

// Corner c of the unit box as VTK nodes: x[a] + x[b] - x[c] (b = c = -1: x[a] itself).
struct CornerRule
{
  int a, b, c;
};

const CornerRule* CornerRules(CellShape shape, int& dims)
{
  static const CornerRule voxel[8] = { { 0, -1, -1 }, { 1, -1, -1 }, { 2, -1, -1 }, { 3, -1, -1 },
    { 4, -1, -1 }, { 5, -1, -1 }, { 6, -1, -1 }, { 7, -1, -1 } };
  static const CornerRule hexahedron[8] = { { 0, -1, -1 }, { 1, -1, -1 }, { 3, -1, -1 },
    { 2, -1, -1 }, { 4, -1, -1 }, { 5, -1, -1 }, { 7, -1, -1 }, { 6, -1, -1 } };
  static const CornerRule wedge[8] = { { 0, -1, -1 }, { 1, -1, -1 }, { 2, -1, -1 }, { 1, 2, 0 },
    { 3, -1, -1 }, { 4, -1, -1 }, { 5, -1, -1 }, { 4, 5, 3 } };
  static const CornerRule pyramid[8] = { { 0, -1, -1 }, { 1, -1, -1 }, { 3, -1, -1 },
    { 2, -1, -1 }, { 4, -1, -1 }, { 4, -1, -1 }, { 4, -1, -1 }, { 4, -1, -1 } };
  static const CornerRule pixel[4] = { { 0, -1, -1 }, { 1, -1, -1 }, { 2, -1, -1 }, { 3, -1, -1 } };
  static const CornerRule quad[4] = { { 0, -1, -1 }, { 1, -1, -1 }, { 3, -1, -1 }, { 2, -1, -1 } };
  static const CornerRule triangle[4] = { { 0, -1, -1 }, { 1, -1, -1 }, { 2, -1, -1 }, { 1, 2, 0 } };
  dims = 3;
  switch (shape)
  {
    case CellShape::Voxel:
      return voxel;
    case CellShape::Hexahedron:
      return hexahedron;
    case CellShape::Wedge:
      return wedge;
    case CellShape::Pyramid:
      return pyramid;
    case CellShape::Pixel:
      dims = 2;
      return pixel;
    case CellShape::Quad:
      dims = 2;
      return quad;
    case CellShape::Triangle:
      dims = 2;
      return triangle;
    case CellShape::Tetra:
      break;
  }
  return nullptr;
}

template <typename T>
T Apply(const CornerRule& rule, const T* v)
{
  return rule.b < 0 ? v[rule.a] : v[rule.a] + v[rule.b] - v[rule.c];
}

// A face of the parametric domain: r = origin + sum_b t_b axis[b], t in the unit box of
// dimension dims - 1 (on its triangle r0 + r1 <= 1 with `triangle`).
struct Face
{
  double origin[3] = { 0.0, 0.0, 0.0 };
  double axis[2][3] = { { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 } };
  bool triangle = false;
};

std::vector<Face> FacesOf(const Frame& frame)
{
  std::vector<Face> faces;
  const int n = frame.dims;
  for (int a = 0; a < n; ++a)
  {
    for (int side = 0; side < 2; ++side)
    {
      if (frame.pyramid && a == 2 && side == 1)
      {
        continue; // the apex: reached through the four side faces' top edges
      }
      if (frame.triangle && a < 2 && side == 1)
      {
        continue; // a wedge has no faces r0 = 1 or r1 = 1 (the slanted face instead)
      }
      Face face;
      face.origin[a] = side;
      int b = 0;
      for (int other = 0; other < n; ++other)
      {
        if (other != a)
        {
          face.axis[b++][other] = 1.0;
        }
      }
      face.triangle = frame.triangle && a == 2;
      faces.push_back(face);
    }
  }
  if (frame.triangle)
  {
    Face slanted; // r0 + r1 = 1: r = (1 - t0, t0, t1)
    slanted.origin[0] = 1.0;
    slanted.axis[0][0] = -1.0;
    slanted.axis[0][1] = 1.0;
    slanted.axis[1][2] = 1.0;
    faces.push_back(slanted);
  }
  return faces;
}

struct Hit
{
  double d;
  double r[3];
};

double DistanceAt(const Frame& frame, const double r[3])
{
  return frame.offset + EvaluateMultilinear(frame.geometry.corner[frame.dims - 1], frame.dims, r);
}

// Where the line crosses `face`.
void FaceHits(const Frame& frame, const Face& face, std::vector<Hit>& hits, TraceStatistics& stats)
{
  const int n = frame.dims;
  const int m = n - 1;
  MultilinearSystem system;
  system.n = m;
  for (int fc = 0; fc < (1 << m); ++fc)
  {
    double r[3];
    for (int a = 0; a < 3; ++a)
    {
      r[a] = face.origin[a];
      for (int b = 0; b < m; ++b)
      {
        r[a] += ((fc >> b) & 1) * face.axis[b][a];
      }
    }
    for (int k = 0; k < m; ++k)
    {
      system.corner[k][fc] = EvaluateMultilinear(frame.geometry.corner[k], n, r);
    }
  }
  RootSearch search;
  search.triangle = face.triangle;
  std::vector<MultilinearRoot> roots;
  RootReport report;
  FindMultilinearRoots(system, search, roots, report);
  stats.undecided += report.exhausted ? 1 : 0;
  for (const MultilinearRoot& root : roots)
  {
    stats.uncertified += root.certified ? 0 : 1;
    Hit hit;
    for (int a = 0; a < 3; ++a)
    {
      hit.r[a] = face.origin[a];
      for (int b = 0; b < m; ++b)
      {
        hit.r[a] += root.r[b] * face.axis[b][a];
      }
    }
    hit.d = DistanceAt(frame, hit.r);
    hits.push_back(hit);
  }
}

RootSearch DomainSearch(bool triangle)
{
  RootSearch search;
  search.triangle = triangle;
  return search;
}

// The offsets of the frame and d - local as one system: its zero is the preimage of the point
// at local distance `local`.
MultilinearSystem PointSystem(const MultilinearSystem& geometry, double local)
{
  MultilinearSystem system = geometry;
  for (int c = 0; c < (1 << system.n); ++c)
  {
    system.corner[system.n - 1][c] -= local;
  }
  return system;
}

// The preimage of the point at distance d: Newton from `guess`, else the certified search.
bool Preimage(const MultilinearSystem& geometry, bool triangle, double local, const double guess[3],
  double r[3])
{
  const MultilinearSystem system = PointSystem(geometry, local);
  const RootSearch search = DomainSearch(triangle);
  std::copy(guess, guess + 3, r);
  if (NewtonMultilinear(system, search, r))
  {
    return true;
  }
  std::vector<MultilinearRoot> roots;
  RootReport report;
  FindMultilinearRoots(system, search, roots, report);
  if (roots.empty())
  {
    return false;
  }
  std::copy(roots[0].r.begin(), roots[0].r.end(), r);
  return true;
}

} // namespace

bool SolveLinear(int n, double M[3][3], double rhs[3], double x[3])
{
  for (int col = 0; col < n; ++col)
  {
    int pivot = col;
    for (int row = col + 1; row < n; ++row)
    {
      if (std::fabs(M[row][col]) > std::fabs(M[pivot][col]))
      {
        pivot = row;
      }
    }
    for (int j = 0; j < n; ++j)
    {
      std::swap(M[col][j], M[pivot][j]);
    }
    std::swap(rhs[col], rhs[pivot]);
    if (!(std::fabs(M[col][col]) > 0.0))
    {
      return false;
    }
    for (int row = col + 1; row < n; ++row)
    {
      const double f = M[row][col] / M[col][col];
      for (int j = col; j < n; ++j)
      {
        M[row][j] -= f * M[col][j];
      }
      rhs[row] -= f * rhs[col];
    }
  }
  for (int col = n - 1; col >= 0; --col)
  {
    double s = rhs[col];
    for (int j = col + 1; j < n; ++j)
    {
      s -= M[col][j] * x[j];
    }
    x[col] = s / M[col][col];
    if (!std::isfinite(x[col]))
    {
      return false;
    }
  }
  return true;
}

bool MakeFrame(const CellNodes& cell, const RayLine& line, Frame& frame)
{
  frame = Frame{};
  frame.shape = cell.shape;
  int dims = 3;
  const CornerRule* rules = CornerRules(cell.shape, dims);
  if (!rules)
  {
    return false;
  }
  frame.dims = dims;
  frame.triangle = cell.shape == CellShape::Wedge || cell.shape == CellShape::Triangle;
  frame.pyramid = cell.shape == CellShape::Pyramid;
  const int nodes = NodeCount(cell.shape);
  double centroid[3] = { 0.0, 0.0, 0.0 };
  for (int i = 0; i < nodes; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      centroid[a] += cell.x[i][a] / nodes;
    }
  }
  double size = 0.0;
  for (int i = 0; i < nodes; ++i)
  {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      d2 += (cell.x[i][a] - centroid[a]) * (cell.x[i][a] - centroid[a]);
    }
    size = std::max(size, 2.0 * std::sqrt(d2));
  }
  if (!(size > 0.0) || !std::isfinite(size))
  {
    frame.degenerate = true;
    return false;
  }
  frame.size = size;
  double rel[3];
  for (int a = 0; a < 3; ++a)
  {
    rel[a] = centroid[a] - line.origin[a];
  }
  frame.offset = Dot(rel, line.direction);
  double origin[3];
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = line.origin[a] + frame.offset * line.direction[a];
  }
  const double* axes[3] = { line.n1, line.n2, line.direction };
  double inPlane[3] = { 0.0, 0.0, 0.0 };
  if (dims == 2)
  {
    // The plane of the cell (Newell's normal over its outline), which must hold the line.
    static const int outline[3][4] = { { 0, 1, 2, -1 }, { 0, 1, 3, 2 }, { 0, 1, 2, 3 } };
    const int* order = outline[cell.shape == CellShape::Triangle ? 0 : (cell.shape == CellShape::Pixel ? 1 : 2)];
    const int count = order[3] < 0 ? 3 : 4;
    double normal[3] = { 0.0, 0.0, 0.0 };
    for (int i = 0; i < count; ++i)
    {
      const double* p = cell.x[order[i]];
      const double* q = cell.x[order[(i + 1) % count]];
      normal[0] += (p[1] - q[1]) * (p[2] + q[2]);
      normal[1] += (p[2] - q[2]) * (p[0] + q[0]);
      normal[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
    const double length = std::sqrt(Dot(normal, normal));
    if (!(length > 1e-12 * size * size))
    {
      frame.degenerate = true;
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      normal[a] /= length;
    }
    double offPlane = std::fabs(Dot(normal, line.direction)) * size;
    for (int i = 0; i < nodes; ++i)
    {
      double v[3];
      for (int a = 0; a < 3; ++a)
      {
        v[a] = cell.x[i][a] - origin[a];
      }
      offPlane = std::max(offPlane, std::fabs(Dot(normal, v)));
    }
    if (offPlane > 1e-9 * size)
    {
      return false; // a non-planar quad, or a line not in the cell's plane
    }
    inPlane[0] = normal[1] * line.direction[2] - normal[2] * line.direction[1];
    inPlane[1] = normal[2] * line.direction[0] - normal[0] * line.direction[2];
    inPlane[2] = normal[0] * line.direction[1] - normal[1] * line.direction[0];
    axes[0] = inPlane;
    axes[1] = line.direction;
  }
  frame.geometry.n = dims;
  const int corners = 1 << dims;
  for (int c = 0; c < corners; ++c)
  {
    double x[3];
    for (int a = 0; a < 3; ++a)
    {
      const double v[3] = { cell.x[rules[c].a][a], rules[c].b < 0 ? 0.0 : cell.x[rules[c].b][a],
        rules[c].c < 0 ? 0.0 : cell.x[rules[c].c][a] };
      x[a] = (rules[c].b < 0 ? v[0] : v[0] + v[1] - v[2]) - origin[a];
    }
    for (int k = 0; k < dims; ++k)
    {
      frame.geometry.corner[k][c] = Dot(axes[k], x);
    }
    frame.values[c] = cell.pointData ? Apply(rules[c], cell.values) : cell.values[0];
  }
  // Affine when every cross term of the map vanishes (to 1e-10 of the cell's size).
  double cross = 0.0;
  for (int k = 0; k < dims; ++k)
  {
    const double* F = frame.geometry.corner[k];
    if (dims == 2)
    {
      cross = std::max(cross, std::fabs(F[3] - F[1] - F[2] + F[0]));
      continue;
    }
    cross = std::max(cross, std::fabs(F[3] - F[1] - F[2] + F[0]));
    cross = std::max(cross, std::fabs(F[5] - F[1] - F[4] + F[0]));
    cross = std::max(cross, std::fabs(F[6] - F[2] - F[4] + F[0]));
    cross = std::max(cross, std::fabs(F[7] - F[6] - F[5] + F[4] - F[3] + F[2] + F[1] - F[0]));
  }
  frame.affine = cross <= 1e-10 * size;
  return true;
}

void TraceIsoparametric(const Frame& frame, const CellNodes& cell, std::int64_t cellId, TraceSet& set)
{
  std::vector<Hit> hits;
  for (const Face& face : FacesOf(frame))
  {
    FaceHits(frame, face, hits, set.statistics);
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.d < b.d; });
  // Hits at an edge or a vertex are found on each of its faces: one hit.
  std::vector<Hit> distinct;
  for (const Hit& hit : hits)
  {
    if (distinct.empty() || hit.d - distinct.back().d > 1e-9 * frame.size)
    {
      distinct.push_back(hit);
    }
  }
  ++set.statistics.isoparametric;
  double low = std::numeric_limits<double>::infinity(), high = -low;
  const int nodes = cell.pointData ? NodeCount(cell.shape) : 1;
  for (int i = 0; i < nodes; ++i)
  {
    low = std::min(low, cell.values[i]);
    high = std::max(high, cell.values[i]);
  }
  for (std::size_t i = 0; i + 1 < distinct.size(); ++i)
  {
    const Hit& a = distinct[i];
    const Hit& b = distinct[i + 1];
    const double middle = 0.5 * (a.d + b.d);
    double guess[3], r[3];
    for (int k = 0; k < 3; ++k)
    {
      guess[k] = 0.5 * (a.r[k] + b.r[k]);
    }
    if (!Preimage(frame.geometry, frame.triangle, middle - frame.offset, guess, r))
    {
      continue; // between two stretches of a curved cell: outside it
    }
    CellTrace trace;
    trace.start = a.d;
    trace.end = b.d;
    trace.low = low;
    trace.high = high;
    trace.cell = cellId;
    if (!cell.pointData)
    {
      trace.poly[0] = cell.values[0];
      set.traces.push_back(trace);
      continue;
    }
    IsoCell iso;
    iso.geometry = frame.geometry;
    std::copy(frame.values, frame.values + 8, iso.values);
    iso.offset = frame.offset;
    iso.size = frame.size;
    iso.triangle = frame.triangle;
    std::copy(a.r, a.r + 3, iso.rStart);
    std::copy(b.r, b.r + 3, iso.rEnd);
    trace.kind = TraceKind::Isoparametric;
    trace.index = static_cast<std::int32_t>(set.iso.size());
    set.iso.push_back(iso);
    set.traces.push_back(trace);
  }
}

double IsoValue(const IsoCell& iso, const CellTrace& trace, double d)
{
  const double length = trace.end - trace.start;
  const double f = length > 0.0 ? std::min(1.0, std::max(0.0, (d - trace.start) / length)) : 0.0;
  double guess[3], r[3];
  for (int a = 0; a < 3; ++a)
  {
    guess[a] = iso.rStart[a] + f * (iso.rEnd[a] - iso.rStart[a]);
  }
  if (!Preimage(iso.geometry, iso.triangle, d - iso.offset, guess, r))
  {
    std::copy(f < 0.5 ? iso.rStart : iso.rEnd, (f < 0.5 ? iso.rStart : iso.rEnd) + 3, r);
  }
  return iso.pointData ? EvaluateMultilinear(iso.values, iso.geometry.n, r) : iso.values[0];
}

void IsoCrossings(TraceSet& set, const CellTrace& trace, double threshold,
  std::vector<double>& crossings)
{
  const IsoCell& iso = set.iso[trace.index];
  const int n = iso.geometry.n;
  MultilinearSystem system = iso.geometry;
  for (int c = 0; c < (1 << n); ++c)
  {
    system.corner[n - 1][c] = iso.values[c] - threshold;
  }
  std::vector<MultilinearRoot> roots;
  RootReport report;
  FindMultilinearRoots(system, DomainSearch(iso.triangle), roots, report);
  auto distance = [&iso, n](const double r[3]) {
    return iso.offset + EvaluateMultilinear(iso.geometry.corner[n - 1], n, r);
  };
  for (const MultilinearRoot& root : roots)
  {
    set.statistics.uncertified += root.certified ? 0 : 1;
    const double d = distance(root.r.data());
    if (d > trace.start && d < trace.end)
    {
      crossings.push_back(d);
    }
  }
  if (report.exhausted)
  {
    // The field equals the threshold along a stretch of the ray in this cell: no isolated
    // crossing. The pieces keep the notes of their middles; the caller warns.
    ++set.statistics.undecided;
  }
}

} // namespace celltrace_detail
} // namespace sonicvolume
