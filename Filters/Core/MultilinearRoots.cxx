// SonicVolume core: the certified search for the zeros of multilinear systems (see
// MultilinearRoots.h).
//
// Design notes
//  - A box is examined in three steps, cheapest first: the corner values (exclusion by one
//    function's sign or by two functions' planar hull), then the Krawczyk operator (exclusion,
//    or a proof of exactly one zero), then bisection along its widest side.
//  - Rounding: the Krawczyk radius is widened by a few ulps of the numbers it is made of, and
//    exclusion by the hull needs an angular gap larger than pi by a margin, so rounding makes
//    the search look at more boxes rather than drop a zero.
#include "MultilinearRoots.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sonicvolume
{

namespace
{

constexpr double Pi = 3.14159265358979323846;

struct Box
{
  double lo[3] = { 0.0, 0.0, 0.0 };
  double hi[3] = { 0.0, 0.0, 0.0 };
};

double MaxWidth(const Box& box, int n)
{
  double w = 0.0;
  for (int a = 0; a < n; ++a)
  {
    w = std::max(w, box.hi[a] - box.lo[a]);
  }
  return w;
}

void Centre(const Box& box, int n, double c[3])
{
  for (int a = 0; a < 3; ++a)
  {
    c[a] = a < n ? 0.5 * (box.lo[a] + box.hi[a]) : 0.0;
  }
}

// Solves the n x n system A x = b by Gaussian elimination with partial pivoting; false when
// A is singular to working precision.
bool SolveSmall(int n, double A[3][3], double b[3], double x[3])
{
  int order[3] = { 0, 1, 2 };
  double scale = 0.0;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      scale = std::max(scale, std::fabs(A[i][j]));
    }
  }
  if (!(scale > 0.0) || !std::isfinite(scale))
  {
    return false;
  }
  for (int col = 0; col < n; ++col)
  {
    int pivot = col;
    for (int row = col + 1; row < n; ++row)
    {
      if (std::fabs(A[order[row]][col]) > std::fabs(A[order[pivot]][col]))
      {
        pivot = row;
      }
    }
    std::swap(order[col], order[pivot]);
    const double p = A[order[col]][col];
    if (std::fabs(p) <= 1e-14 * scale)
    {
      return false;
    }
    for (int row = col + 1; row < n; ++row)
    {
      const double f = A[order[row]][col] / p;
      for (int j = col; j < n; ++j)
      {
        A[order[row]][j] -= f * A[order[col]][j];
      }
      b[order[row]] -= f * b[order[col]];
    }
  }
  for (int col = n - 1; col >= 0; --col)
  {
    double s = b[order[col]];
    for (int j = col + 1; j < n; ++j)
    {
      s -= A[order[col]][j] * x[j];
    }
    x[col] = s / A[order[col]][col];
  }
  for (int i = 0; i < n; ++i)
  {
    if (!std::isfinite(x[i]))
    {
      return false;
    }
  }
  return true;
}

void Jacobian(const MultilinearSystem& s, const double r[3], double J[3][3])
{
  for (int k = 0; k < s.n; ++k)
  {
    GradientMultilinear(s.corner[k], s.n, r, J[k]);
  }
}

bool Inverse(int n, const double J[3][3], double Y[3][3])
{
  for (int col = 0; col < n; ++col)
  {
    double A[3][3];
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        A[i][j] = J[i][j];
      }
    }
    double e[3] = { 0.0, 0.0, 0.0 };
    e[col] = 1.0;
    double x[3] = { 0.0, 0.0, 0.0 };
    if (!SolveSmall(n, A, e, x))
    {
      return false;
    }
    for (int i = 0; i < n; ++i)
    {
      Y[i][col] = x[i];
    }
  }
  return true;
}

// The corner point c (bit a: hi along a) of a box.
void CornerPoint(const Box& box, int n, int c, double r[3])
{
  for (int a = 0; a < 3; ++a)
  {
    r[a] = a < n ? (((c >> a) & 1) ? box.hi[a] : box.lo[a]) : 0.0;
  }
}

// False when the planar points (x[i], y[i]) lie in an open half-plane through the origin by a
// clear angular margin: then their convex hull misses the origin.
bool HullMayContainOrigin(const double* x, const double* y, int count)
{
  double angles[8];
  for (int i = 0; i < count; ++i)
  {
    if (x[i] == 0.0 && y[i] == 0.0)
    {
      return true;
    }
    angles[i] = std::atan2(y[i], x[i]);
  }
  for (int i = 1; i < count; ++i) // insertion sort: at most eight angles
  {
    for (int j = i; j > 0 && angles[j] < angles[j - 1]; --j)
    {
      std::swap(angles[j], angles[j - 1]);
    }
  }
  double gap = angles[0] + 2.0 * Pi - angles[count - 1];
  for (int i = 1; i < count; ++i)
  {
    gap = std::max(gap, angles[i] - angles[i - 1]);
  }
  return !(gap > Pi + 1e-9);
}

// True when the corner values prove that the box holds no zero.
bool ExcludedByCorners(const MultilinearSystem& s, const Box& box)
{
  const int corners = 1 << s.n;
  double values[3][8];
  for (int c = 0; c < corners; ++c)
  {
    double r[3];
    CornerPoint(box, s.n, c, r);
    for (int k = 0; k < s.n; ++k)
    {
      values[k][c] = EvaluateMultilinear(s.corner[k], s.n, r);
    }
  }
  for (int k = 0; k < s.n; ++k)
  {
    bool positive = true;
    bool negative = true;
    for (int c = 0; c < corners; ++c)
    {
      positive = positive && values[k][c] > 0.0;
      negative = negative && values[k][c] < 0.0;
    }
    if (positive || negative)
    {
      return true;
    }
  }
  for (int k = 0; k < s.n; ++k)
  {
    for (int l = k + 1; l < s.n; ++l)
    {
      if (!HullMayContainOrigin(values[k], values[l], corners))
      {
        return true;
      }
    }
  }
  return false;
}

enum class Verdict
{
  Empty,     // no zero in the box
  Unique,    // exactly one zero, in `narrowed`
  Undecided  // `narrowed` = K(X) ∩ X still holds every zero of X
};

// One Krawczyk step on `box`.
Verdict Krawczyk(const MultilinearSystem& s, const Box& box, Box& narrowed)
{
  const int n = s.n;
  double c[3];
  Centre(box, n, c);
  double J[3][3], Y[3][3];
  Jacobian(s, c, J);
  narrowed = box;
  if (!Inverse(n, J, Y))
  {
    return Verdict::Undecided;
  }
  // The range of every partial derivative over the box, from its corners.
  double jlo[3][3], jhi[3][3];
  for (int k = 0; k < n; ++k)
  {
    for (int a = 0; a < n; ++a)
    {
      jlo[k][a] = std::numeric_limits<double>::infinity();
      jhi[k][a] = -std::numeric_limits<double>::infinity();
    }
  }
  for (int corner = 0; corner < (1 << n); ++corner)
  {
    double r[3];
    CornerPoint(box, n, corner, r);
    double Jc[3][3];
    Jacobian(s, r, Jc);
    for (int k = 0; k < n; ++k)
    {
      for (int a = 0; a < n; ++a)
      {
        jlo[k][a] = std::min(jlo[k][a], Jc[k][a]);
        jhi[k][a] = std::max(jhi[k][a], Jc[k][a]);
      }
    }
  }
  double F[3];
  for (int k = 0; k < n; ++k)
  {
    F[k] = EvaluateMultilinear(s.corner[k], n, c);
  }
  bool inside = true;
  for (int i = 0; i < n; ++i)
  {
    double newton = c[i];
    double size = std::fabs(c[i]);
    for (int k = 0; k < n; ++k)
    {
      newton -= Y[i][k] * F[k];
      size += std::fabs(Y[i][k] * F[k]);
    }
    double radius = 0.0;
    for (int j = 0; j < n; ++j)
    {
      double lo = 0.0, hi = 0.0;
      for (int k = 0; k < n; ++k)
      {
        const double a = Y[i][k] * jlo[k][j];
        const double b = Y[i][k] * jhi[k][j];
        lo += std::min(a, b);
        hi += std::max(a, b);
      }
      const double delta = i == j ? 1.0 : 0.0;
      const double magnitude = std::max(std::fabs(delta - lo), std::fabs(delta - hi));
      radius += magnitude * 0.5 * (box.hi[j] - box.lo[j]);
    }
    // A few ulps of everything the enclosure is made of, for the rounding of its terms.
    radius = radius * (1.0 + 1e-12) + 8.0 * std::numeric_limits<double>::epsilon() * (size + radius);
    if (!std::isfinite(newton) || !std::isfinite(radius))
    {
      narrowed = box;
      return Verdict::Undecided; // an overflowing enclosure decides nothing
    }
    const double klo = newton - radius;
    const double khi = newton + radius;
    if (klo > box.hi[i] || khi < box.lo[i])
    {
      return Verdict::Empty;
    }
    inside = inside && klo > box.lo[i] && khi < box.hi[i];
    narrowed.lo[i] = std::max(box.lo[i], klo);
    narrowed.hi[i] = std::min(box.hi[i], khi);
  }
  return inside ? Verdict::Unique : Verdict::Undecided;
}

// Narrows a box holding exactly one zero until it is `tolerance` wide; its centre.
void Refine(const MultilinearSystem& s, Box box, double tolerance, double r[3])
{
  for (int iteration = 0; iteration < 100 && MaxWidth(box, s.n) > tolerance; ++iteration)
  {
    Box next;
    const Verdict verdict = Krawczyk(s, box, next);
    if (verdict == Verdict::Empty || !(MaxWidth(next, s.n) < MaxWidth(box, s.n)))
    {
      break; // at the limit of double precision
    }
    box = next;
  }
  Centre(box, s.n, r);
}

bool NonFiniteSystem(const MultilinearSystem& s)
{
  for (int k = 0; k < s.n; ++k)
  {
    for (int c = 0; c < (1 << s.n); ++c)
    {
      if (!std::isfinite(s.corner[k][c]))
      {
        return true;
      }
    }
  }
  return false;
}

} // namespace

double EvaluateMultilinear(const double corner[8], int n, const double r[3])
{
  double v[8];
  const int count = 1 << n;
  std::copy(corner, corner + count, v);
  int size = count;
  for (int a = 0; a < n; ++a)
  {
    size /= 2;
    for (int m = 0; m < size; ++m)
    {
      v[m] = v[2 * m] + r[a] * (v[2 * m + 1] - v[2 * m]);
    }
  }
  return v[0];
}

void GradientMultilinear(const double corner[8], int n, const double r[3], double gradient[3])
{
  for (int a = 0; a < 3; ++a)
  {
    gradient[a] = 0.0;
  }
  const int count = 1 << n;
  for (int a = 0; a < n; ++a)
  {
    // The difference along a, a multilinear function of the other variables.
    double difference[4];
    double others[3];
    int m = 0;
    for (int c = 0; c < count; ++c)
    {
      if ((c >> a) & 1)
      {
        continue;
      }
      difference[m++] = corner[c | (1 << a)] - corner[c];
    }
    int o = 0;
    for (int b = 0; b < n; ++b)
    {
      if (b != a)
      {
        others[o++] = r[b];
      }
    }
    // Corners with bit a removed keep the order of the other variables' bits.
    gradient[a] = n == 1 ? difference[0] : EvaluateMultilinear(difference, n - 1, others);
  }
}

void FindMultilinearRoots(const MultilinearSystem& system, const RootSearch& search,
  std::vector<MultilinearRoot>& roots, RootReport& report)
{
  roots.clear();
  report = RootReport{};
  const int n = system.n;
  if (n < 1 || n > 3 || NonFiniteSystem(system))
  {
    return;
  }
  std::vector<Box> stack;
  Box unit;
  for (int a = 0; a < n; ++a)
  {
    unit.lo[a] = -search.margin;
    unit.hi[a] = 1.0 + search.margin;
  }
  stack.push_back(unit);
  std::vector<MultilinearRoot> found;
  while (!stack.empty())
  {
    Box box = stack.back();
    stack.pop_back();
    if (++report.boxes > search.maximumBoxes)
    {
      report.exhausted = true;
      stack.push_back(box);
      for (const Box& b : stack)
      {
        double c[3];
        Centre(b, n, c);
        report.undecided.push_back({ { c[0], c[1], c[2] } });
      }
      break;
    }
    if (search.triangle && n >= 2 && box.lo[0] + box.lo[1] > 1.0 + search.margin)
    {
      continue;
    }
    if (ExcludedByCorners(system, box))
    {
      continue;
    }
    Box narrowed;
    Verdict verdict = Krawczyk(system, box, narrowed);
    if (verdict == Verdict::Empty)
    {
      continue;
    }
    const double width = MaxWidth(box, n);
    if (verdict == Verdict::Undecided && width < 1e-3)
    {
      // A zero on (or next to) the box's boundary cannot be proven inside it: try the box
      // inflated about its centre. Two boxes certifying the same zero are merged below.
      Box inflated;
      for (int a = 0; a < n; ++a)
      {
        const double c = 0.5 * (box.lo[a] + box.hi[a]);
        const double h = std::max(box.hi[a] - box.lo[a], 4.0 * search.tolerance);
        inflated.lo[a] = c - h;
        inflated.hi[a] = c + h;
      }
      Box narrowedInflated;
      if (Krawczyk(system, inflated, narrowedInflated) == Verdict::Unique)
      {
        verdict = Verdict::Unique;
        narrowed = narrowedInflated;
      }
    }
    if (verdict == Verdict::Unique)
    {
      MultilinearRoot root;
      double r[3];
      Refine(system, narrowed, search.tolerance, r);
      root.r = { { r[0], r[1], r[2] } };
      found.push_back(root);
      continue;
    }
    if (width <= search.tolerance)
    {
      MultilinearRoot root;
      double r[3];
      Centre(box, n, r);
      root.r = { { r[0], r[1], r[2] } };
      root.certified = false;
      found.push_back(root);
      continue;
    }
    // K(X) ∩ X holds every zero of X: keep it when it is much smaller, else bisect it along
    // its widest side.
    if (MaxWidth(narrowed, n) < 0.5 * width)
    {
      stack.push_back(narrowed);
      continue;
    }
    int axis = 0;
    for (int a = 1; a < n; ++a)
    {
      if (narrowed.hi[a] - narrowed.lo[a] > narrowed.hi[axis] - narrowed.lo[axis])
      {
        axis = a;
      }
    }
    const double middle = 0.5 * (narrowed.lo[axis] + narrowed.hi[axis]);
    Box left = narrowed, right = narrowed;
    left.hi[axis] = middle;
    right.lo[axis] = middle;
    stack.push_back(right);
    stack.push_back(left);
  }
  // Merge zeros found twice (certified from neighbouring boxes), and keep the domain.
  std::sort(found.begin(), found.end(),
    [](const MultilinearRoot& a, const MultilinearRoot& b) { return a.r[0] < b.r[0]; });
  const double same = std::max(1e-9, 10.0 * search.tolerance);
  for (const MultilinearRoot& root : found)
  {
    if (search.triangle && n >= 2 && root.r[0] + root.r[1] > 1.0 + search.margin)
    {
      continue;
    }
    bool duplicate = false;
    for (MultilinearRoot& kept : roots)
    {
      double distance = 0.0;
      for (int a = 0; a < n; ++a)
      {
        distance = std::max(distance, std::fabs(kept.r[a] - root.r[a]));
      }
      if (distance <= same)
      {
        duplicate = true;
        kept.certified = kept.certified || root.certified;
        break;
      }
    }
    if (!duplicate)
    {
      roots.push_back(root);
    }
  }
}

bool NewtonMultilinear(const MultilinearSystem& system, const RootSearch& search, double r[3])
{
  const int n = system.n;
  for (int iteration = 0; iteration < 40; ++iteration)
  {
    double J[3][3], F[3], step[3] = { 0.0, 0.0, 0.0 };
    Jacobian(system, r, J);
    for (int k = 0; k < n; ++k)
    {
      F[k] = -EvaluateMultilinear(system.corner[k], n, r);
    }
    if (!SolveSmall(n, J, F, step))
    {
      return false;
    }
    double size = 0.0;
    for (int a = 0; a < n; ++a)
    {
      r[a] += step[a];
      size = std::max(size, std::fabs(step[a]));
      if (!(std::fabs(r[a] - 0.5) < 2.0)) // diverging (or NaN): give up
      {
        return false;
      }
    }
    if (size <= search.tolerance)
    {
      for (int a = 0; a < n; ++a)
      {
        if (r[a] < -search.margin || r[a] > 1.0 + search.margin)
        {
          return false;
        }
      }
      return !(search.triangle && n >= 2 && r[0] + r[1] > 1.0 + search.margin);
    }
  }
  return false;
}

} // namespace sonicvolume
