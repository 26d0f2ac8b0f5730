// SonicVolume core: what the closed-form and the iso-parametric cell tracing (CellTrace.cxx,
// CellTraceIso.cxx) share. Private to Filters/Core; callers include CellTrace.h.
#ifndef SonicVolume_CellTraceDetail_h
#define SonicVolume_CellTraceDetail_h

#include "CellTrace.h"

namespace sonicvolume
{
namespace celltrace_detail
{

inline double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// A multilinear cell (every shape but the tetrahedron) in the frame of the ray: corner c of
/// the unit box (bit a: r_a = 1) at geometry.corner[k][c], k the frame coordinates (n1, n2 and
/// distance along the line for a 3D cell; in-plane offset and distance for a 2D cell), the
/// distance relative to `offset`.
struct Frame
{
  CellShape shape = CellShape::Hexahedron;
  int dims = 3;
  bool triangle = false;  // parametric domain r0 + r1 <= 1 (wedge, triangle)
  bool pyramid = false;   // the face r2 = 1 is the apex
  bool affine = false;    // the parametric map is affine
  bool degenerate = false;
  double offset = 0.0;
  double size = 1.0;
  MultilinearSystem geometry;
  double values[8] = {};
};

/// The frame of `cell` for `line`. False for a 2D cell the line is not in the plane of (then
/// `degenerate` says whether the cell has no area at all) and for a cell without extent.
bool MakeFrame(const CellNodes& cell, const RayLine& line, Frame& frame);

/// Solves the n x n system M x = rhs (M and rhs are overwritten); false when singular.
bool SolveLinear(int n, double M[3][3], double rhs[3], double x[3]);

/// The traces of a non-affine cell (CellTraceIso.cxx).
void TraceIsoparametric(const Frame& frame, const CellNodes& cell, std::int64_t cellId, TraceSet& set);

/// The field at distance d on an iso-parametric trace.
double IsoValue(const IsoCell& iso, const CellTrace& trace, double d);

/// The crossings of `threshold` on an iso-parametric trace, appended to `crossings`.
void IsoCrossings(TraceSet& set, const CellTrace& trace, double threshold,
  std::vector<double>& crossings);

} // namespace celltrace_detail
} // namespace sonicvolume

#endif
