// SonicVolume core: the common zeros of n multilinear functions of n variables (n = 1, 2, 3)
// on the unit box, found by a certified search. This is how the exact march finds, in an
// iso-parametric cell (a general hexahedron, a wedge, a pyramid, a non-parallelogram quad),
// where the ray enters and leaves the cell and where the interpolated field crosses a degree
// threshold: in parametric space every such condition is a multilinear function of r.
//
// Why it is certified, not merely converged:
//  - Exclusion: a multilinear function on a box is a convex combination of its values at the
//    box's corners (the interpolation weights are non-negative and sum to one). So a box where
//    one function has corner values of one strict sign, or where the corner values of two
//    functions leave the origin outside their planar convex hull, holds no zero.
//  - Existence and uniqueness: the Krawczyk operator K(X) = c - Y F(c) + (I - Y J(X)) (X - c)
//    with J(X) the range of the Jacobian over X (again from corner values, since each partial
//    derivative is multilinear). K(X) inside X proves exactly one zero in X, and the zero lies
//    in every K(X) ∩ X; iterating that intersection narrows the enclosure to `tolerance`.
//  - Boxes that neither exclude nor certify are bisected; a zero on a bisection plane is
//    certified on a slightly inflated box. Up to floating-point rounding (the enclosure is
//    widened by a few ulps) no zero is lost, and each reported zero is within `tolerance` (in
//    parametric units) of a true one.
// Plain C++17, no VTK.
#ifndef SonicVolume_MultilinearRoots_h
#define SonicVolume_MultilinearRoots_h

#include <array>
#include <vector>

namespace sonicvolume
{

/// n multilinear functions of n variables (1 <= n <= 3), each by its values at the 2^n
/// corners of the unit box: corner c has variable a at ((c >> a) & 1).
struct MultilinearSystem
{
  int n = 3;
  double corner[3][8] = {};
};

/// A function by its corner values at r (n variables).
double EvaluateMultilinear(const double corner[8], int n, const double r[3]);

/// Its partial derivatives at r.
void GradientMultilinear(const double corner[8], int n, const double r[3], double gradient[3]);

struct RootSearch
{
  /// Width of the certified enclosure of a zero, in parametric units.
  double tolerance = 1e-13;
  /// The search box is the unit box widened by this much on every side, so that a zero on
  /// the boundary (a crossing exactly on a cell face) is interior to it.
  double margin = 1e-7;
  /// Only zeros with r0 + r1 <= 1 (+ margin) count: the triangle of a wedge or a triangle.
  bool triangle = false;
  /// Boxes examined at most; beyond that the search stops (RootReport::exhausted), which
  /// only happens when the zeros are not isolated (the field equal to a threshold along a
  /// stretch of the ray).
  int maximumBoxes = 4000;
};

struct MultilinearRoot
{
  std::array<double, 3> r{ { 0.0, 0.0, 0.0 } };
  bool certified = true; // false: a box below `tolerance` that could not be certified
};

struct RootReport
{
  int boxes = 0;
  bool exhausted = false;
  /// With `exhausted`: the centres of the boxes left undecided (diagnostics).
  std::vector<std::array<double, 3>> undecided;
};

/// Every zero of the system in the (widened) unit box, ascending in r0, duplicates removed.
void FindMultilinearRoots(const MultilinearSystem& system, const RootSearch& search,
  std::vector<MultilinearRoot>& roots, RootReport& report);

/// Newton's method from r (in/out) for the system; true when it converged (step below
/// `tolerance`) to a point within the widened box.
bool NewtonMultilinear(const MultilinearSystem& system, const RootSearch& search, double r[3]);

} // namespace sonicvolume

#endif
