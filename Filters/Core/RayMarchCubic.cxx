// SonicVolume core: the roots of a cubic in an interval (CubicRootsInInterval, see
// RayMarch.h), with which the exact march finds where the field along a ray crosses the
// scale's thresholds inside a cell.
#include "RayMarch.h"
#include "RayMarchDetail.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sonicvolume
{

namespace
{

using raymarch_detail::Evaluate;

inline double EvaluateDerivative(const double k[4], double t)
{
  return (3.0 * k[3] * t + 2.0 * k[2]) * t + k[1];
}

// The root of a polynomial that is monotonic on [lo, hi] with f(lo) and f(hi) non-zero and
// of opposite signs. Safeguarded Newton: a Newton step is taken when it stays strictly inside
// the bracket and at least halves the previous step, otherwise the bracket is bisected. Every
// evaluation shrinks the bracket; the loop stops when the bracket is two adjacent doubles (it
// cannot shrink any more) or an evaluation gives exactly zero.
double SolveMonotonic(const double k[4], double lo, double hi, double flo, double fhi)
{
  const bool loNegative = flo < 0.0;
  // Start from the secant (regula falsi) point: exact for a linear polynomial.
  double x = lo - flo * ((hi - lo) / (fhi - flo));
  if (!(x > lo && x < hi))
  {
    x = lo + 0.5 * (hi - lo);
  }
  double previousStep = hi - lo;
  // Bisection alone needs at most ~2100 halvings to reach adjacent doubles from any bracket.
  for (int iteration = 0; iteration < 4000; ++iteration)
  {
    const double fx = Evaluate(k, x);
    if (fx == 0.0)
    {
      return x;
    }
    if (!std::isfinite(fx))
    {
      break; // overflow in the evaluation: keep the best bracket end
    }
    if ((fx < 0.0) == loNegative)
    {
      lo = x;
      flo = fx;
    }
    else
    {
      hi = x;
      fhi = fx;
    }
    const double mid = lo + 0.5 * (hi - lo);
    if (!(mid > lo && mid < hi))
    {
      break; // lo and hi are adjacent doubles
    }
    const double dfx = EvaluateDerivative(k, x);
    const double step = fx / dfx; // inf or NaN when dfx == 0: rejected below
    double next = mid;
    if (std::isfinite(step) && 2.0 * std::fabs(step) <= previousStep)
    {
      double candidate = x - step;
      if (candidate == x)
      {
        // The Newton step is below half an ulp: test the neighbouring double towards the
        // inside of the bracket (x is one of the bracket ends).
        candidate = std::nextafter(x, x == lo ? hi : lo);
      }
      if (candidate > lo && candidate < hi)
      {
        next = candidate;
      }
    }
    previousStep = std::fabs(next - x);
    x = next;
  }
  return std::fabs(flo) <= std::fabs(fhi) ? lo : hi;
}

// Critical points (roots of 3a t^2 + 2b t + c) of the cubic k, unsorted. Returns how many.
int CriticalPoints(const double k[4], double out[2])
{
  double qa = 3.0 * k[3];
  double qb = 2.0 * k[2];
  double qc = k[1];
  const double largest = std::max({ std::fabs(qa), std::fabs(qb), std::fabs(qc) });
  if (!(largest > 0.0))
  {
    return 0;
  }
  // Exact power-of-two scaling so that the discriminant neither overflows nor underflows.
  const int e = std::ilogb(largest);
  qa = std::ldexp(qa, -e);
  qb = std::ldexp(qb, -e);
  qc = std::ldexp(qc, -e);
  if (qa == 0.0)
  {
    if (qb == 0.0)
    {
      return 0;
    }
    out[0] = -qc / qb;
    return 1;
  }
  // b^2 - 4ac with the rounding errors of both products compensated (fma), which keeps the
  // sign of a nearly zero discriminant right.
  const double bb = qb * qb;
  const double bbError = std::fma(qb, qb, -bb);
  const double ac4 = 4.0 * qa * qc;
  const double ac4Error = std::fma(4.0 * qa, qc, -ac4);
  const double disc = (bb - ac4) + (bbError - ac4Error);
  if (disc < 0.0)
  {
    return 0;
  }
  if (disc == 0.0)
  {
    out[0] = -qb / (2.0 * qa);
    return 1;
  }
  // Citardauq form: no cancellation between qb and the square root.
  const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
  out[0] = q / qa;
  if (q != 0.0)
  {
    out[1] = qc / q;
    return 2;
  }
  return 1;
}

// Roots of the cubic k (value already subtracted) in [lo, hi], appended in ascending order.
void RootsOfCubic(const double k[4], double lo, double hi, std::vector<double>& roots)
{
  double points[4];
  int count = 0;
  points[count++] = lo;
  double critical[2];
  const int nc = CriticalPoints(k, critical);
  if (nc == 2 && critical[1] < critical[0])
  {
    std::swap(critical[0], critical[1]);
  }
  for (int i = 0; i < nc; ++i)
  {
    if (critical[i] > points[count - 1] && critical[i] < hi)
    {
      points[count++] = critical[i];
    }
  }
  if (hi > lo)
  {
    points[count++] = hi;
  }

  const std::size_t first = roots.size();
  double fPrevious = Evaluate(k, points[0]);
  if (fPrevious == 0.0)
  {
    roots.push_back(points[0]);
  }
  for (int i = 1; i < count; ++i)
  {
    const double f = Evaluate(k, points[i]);
    if (fPrevious != 0.0 && f != 0.0 && ((fPrevious < 0.0) != (f < 0.0)))
    {
      roots.push_back(SolveMonotonic(k, points[i - 1], points[i], fPrevious, f));
    }
    if (f == 0.0)
    {
      roots.push_back(points[i]);
    }
    fPrevious = f;
  }
  // Each piece gives at most one root, in order; a solver result can only coincide with a
  // piece end, so removing equal neighbours is enough to de-duplicate.
  roots.erase(std::unique(roots.begin() + static_cast<std::ptrdiff_t>(first), roots.end()),
    roots.end());
}

} // namespace

void CubicRootsInInterval(double a, double b, double c, double d, double value, double lo,
  double hi, std::vector<double>& roots)
{
  roots.clear();
  if (!(std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d) &&
        std::isfinite(value) && std::isfinite(lo) && std::isfinite(hi)) ||
    !(lo <= hi))
  {
    return;
  }
  if (a == 0.0 && b == 0.0 && c == 0.0)
  {
    // Constant: no isolated root, even when it equals the value.
    return;
  }
  // Exact power-of-two scaling of the whole equation: huge or tiny coefficients neither
  // overflow nor underflow in the evaluations, and the roots do not change.
  const double largest =
    std::max({ std::fabs(a), std::fabs(b), std::fabs(c), std::fabs(d), std::fabs(value) });
  const int e = std::ilogb(largest);
  const double k[4] = { std::ldexp(d, -e) - std::ldexp(value, -e), std::ldexp(c, -e),
    std::ldexp(b, -e), std::ldexp(a, -e) };
  RootsOfCubic(k, lo, hi, roots);
}

} // namespace sonicvolume
