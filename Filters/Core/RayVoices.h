// SonicVolume core: the derived quantities a scan ray can voice besides the field itself
// (issue 16, the paper's future work: "mapping the field and its additional derived features
// (gradient, curvature) to sound"), computed only at the nodes of the cells the ray crosses.
//
// The closed form. The trilinear interpolant of the field is linear along each axis inside a
// cell, so its own second derivative along x is 0 there and its gradient jumps between cells:
// differentiating the interpolant cannot say "curvature 2" on f = x^2. Instead the derivatives
// are taken at the grid nodes by finite differences that are exact for quadratics,
//   first:  (f[i+1] - f[i-1]) / 2h, and (-3 f[0] + 4 f[1] - f[2]) / 2h at the ends (mirrored),
//   second: (f[i+1] - 2 f[i] + f[i-1]) / h^2, the nearest interior stencil at the ends,
//   mixed:  the first-difference operator along a applied to the first difference along b,
// and these node values are interpolated trilinearly like the field (a derived voice is again
// a trilinear field, so MarchExact finds its crossings exactly). On f = x^2 this gives the
// gradient 2x exactly (linear node values interpolate to themselves) and the curvature
// d.H.d = 2 d_x^2 everywhere. An axis with 2 points has the one-sided first difference and
// no second derivative; an axis with 1 point (a 2D or 1D grid) no derivative at all.
//
//   GradientMagnitude: |grad f| at the nodes, interpolated (not |interpolated grad f|: the
//                      node form keeps the voice trilinear, and both agree at the nodes).
//   Curvature:         the second directional derivative d.H.d along the ray's unit
//                      direction d (in the grid's frame), Hessian H at the nodes.
// Plain C++17, no VTK.
#ifndef SonicVolume_RayVoices_h
#define SonicVolume_RayVoices_h

#include "RayMarch.h"

#include <cstdint>
#include <functional>

namespace sonicvolume
{

/// What a voice of a scan says along the ray.
enum class VoiceQuantity : int
{
  Field = 0,             // the scanned field itself (its own mapping)
  GradientMagnitude = 1, // |grad f|, node closed form above
  Curvature = 2,         // d.H.d along the ray, node closed form above
  PointArray = 3         // another point array (one component or the magnitude)
};

/// "Field", "GradientMagnitude", "Curvature" or "PointArray".
const char* VoiceQuantityName(VoiceQuantity quantity);

/// The gradient of the field at node (i, j, k) by the differences above (grid units of the
/// field per world unit along each grid axis).
void NodeGradient(const RegularGrid& field, int i, int j, int k, double gradient[3]);

/// The Hessian of the field at node (i, j, k) by the differences above (symmetric).
void NodeHessian(const RegularGrid& field, int i, int j, int k, double hessian[3][3]);

/// A grid whose node values are `quantity` of `field` at its nodes (GradientMagnitude or
/// Curvature; Field and PointArray give `field` back). `direction` is the ray's direction in
/// the grid's frame (normalised here; used by Curvature). Nodes are computed when the march
/// reads them (a small cache keeps the nodes of the last cells), so only the nodes of the
/// crossed cells and their stencils are touched, nothing else of the volume. Copies share the
/// cache; not for concurrent use.
RegularGrid DerivedGrid(const RegularGrid& field, VoiceQuantity quantity, const double direction[3]);

/// The largest finite |value| of `field` at the nodes the derived quantities of the crossed
/// cells' corners read: the corners of the cells the segment q1 -> q2 (grid frame) crosses,
/// widened by two nodes along each axis (the reach of the stencils above: the one-sided ones
/// at the faces read two nodes inwards). 0 when the segment misses or no value is finite.
double MaxMagnitudeNearSegment(const RegularGrid& field, const double q1[3], const double q2[3]);

/// A bound on the rounding error of `quantity` (GradientMagnitude or Curvature; 0 for the
/// others) at any node whose stencil reads values of size at most `maxMagnitude`, each value
/// carrying a relative error of at most `valueEpsilon` (the machine epsilon of the array's
/// type: FLT_EPSILON for float, DBL_EPSILON for double, 0 for small integers) and the
/// differences computed in double. A stencil sum_p w_p f_p of k values is off by at most
/// (valueEpsilon + k DBL_EPSILON) maxMagnitude sum_p |w_p| (the stored values' error, then
/// the recursive summation's gamma_k <= k eps), so:
///   GradientMagnitude  (valueEpsilon + 6 eps) M sum_a 4 / h_a
///     (each component a sum of at most 3 values with sum |w| <= 4 / h_a, the one-sided form
///     at the faces; |g~| - |g| <= sum_a |e_a|; squares and root add 3 eps |g|);
///   Curvature  (valueEpsilon + 18 eps) M (sum_a 4 d_a^2 / h_a^2 + sum_{a != b} 16 |d_a d_b| /
///     (h_a h_b))
///     (second differences sum |w| = 4 / h^2; mixed ones at most (4 / h_a)(4 / h_b) over 9
///     values; the d.H.d sum of up to 6 terms adds 6 eps of its size),
/// with M = maxMagnitude, h the spacings of the axes with 2 or more points and d the unit
/// direction (Curvature only counts the axes d uses, as DerivedAt). Values of a field that is
/// exactly linear (curvature 0) or has a constant gradient stay within this of the true
/// constant, so node values spread by no more than twice the bound are rounding noise.
double DerivedRoundingBound(const RegularGrid& field, VoiceQuantity quantity,
  const double direction[3], double maxMagnitude, double valueEpsilon);

/// Calls visit(i, j, k) once for each cell of `grid` that the segment q1 -> q2 (in the grid's
/// frame) crosses with a part of positive length, in order along the segment. A flat axis (1
/// point) has cell index 0. False when the segment misses the grid.
bool ForEachCrossedCell(const RegularGrid& grid, const double q1[3], const double q2[3],
  const std::function<void(int, int, int)>& visit);

/// Widens `range` (start it at {+inf, -inf}) to the finite node values at the corners of the
/// cells the segment crosses: the range of the trilinear interpolant over those cells, which
/// contains its values along the ray. False when no corner value is finite (or a miss).
bool NodeRangeAlongSegment(
  const RegularGrid& grid, const double q1[3], const double q2[3], double range[2]);

/// Widens `range` to the finite values of `sampleAt` at the distances MarchFixedStep samples
/// (entry + (k + 1/2) step, the last clamped to exit, at most maxSamples). False when none is
/// finite.
bool SampleRangeAlongRay(const std::function<double(double)>& sampleAt, double entry,
  double exit, double step, std::int64_t maxSamples, double range[2]);

} // namespace sonicvolume

#endif
