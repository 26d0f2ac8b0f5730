// SonicVolume superconductor: the lattice geometry (ResolveLattice, the nearest-neighbour
// distance), the single-vortex core profiles (CoreAmplitude) and the lowest-Landau-level sum
// with its cell averages (LLLValue, LLLCellAverages); see VortexLattice.h.
#include "VortexLattice.h"
#include "VortexLatticeDetail.h"

#include <algorithm>
#include <cmath>

namespace sonicvolume
{
namespace vortex
{

namespace
{
using lattice_detail::GaussianCut;
using lattice_detail::Num;
using lattice_detail::Pi;
using lattice_detail::TwoPi;
} // namespace

double LatticeGeometry::NearestNeighbourDistance() const
{
  // Lagrange-Gauss reduction of the basis (0, L1), (d, -s) gives the shortest vector.
  double u[2] = { 0.0, this->L1 };
  double v[2] = { this->d, -this->s };
  auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1]; };
  if (dot(u, u) > dot(v, v))
  {
    std::swap(u, v);
  }
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    const double mu = std::round(dot(u, v) / dot(u, u));
    v[0] -= mu * u[0];
    v[1] -= mu * u[1];
    if (dot(v, v) >= dot(u, u))
    {
      break;
    }
    std::swap(u, v);
  }
  return std::sqrt(dot(u, u));
}

bool ResolveLattice(LatticeType type, double b, double customL1, double customS, double stretch,
  double shear, LatticeGeometry& geometry, std::string& error)
{
  if (!(b > 0.0) || !std::isfinite(b))
  {
    error = "the field b = B/B_c2 must be a positive number, got " + Num(b);
    return false;
  }
  double L1 = 0.0, s = 0.0;
  switch (type)
  {
    case LatticeType::Triangular:
      L1 = std::sqrt(4.0 * Pi / (std::sqrt(3.0) * b));
      s = 0.5 * L1;
      break;
    case LatticeType::Square:
      L1 = std::sqrt(TwoPi / b);
      s = 0.0;
      break;
    case LatticeType::Custom:
      L1 = customL1;
      s = customS;
      if (!(L1 > 0.0) || !std::isfinite(L1) || !std::isfinite(s))
      {
        error = "a custom lattice needs a positive finite L1 and a finite shift s; got L1 = " +
          Num(L1) + ", s = " + Num(s);
        return false;
      }
      break;
    default:
      error = "unknown lattice type " + std::to_string(static_cast<int>(type));
      return false;
  }
  if (!(stretch > 0.0) || !std::isfinite(stretch) || !std::isfinite(shear))
  {
    error = "the stretch must be positive and finite and the shear finite; got stretch " +
      Num(stretch) + ", shear " + Num(shear);
    return false;
  }
  double d = TwoPi / (b * L1);
  const double L1p = stretch * L1;
  const double dp = d / stretch;
  const double sp = stretch * s - shear * d / stretch;
  if (!(std::min(L1p, dp) > 1e-6 * std::max(L1p, dp)) || !std::isfinite(L1p) || !std::isfinite(dp))
  {
    error = "degenerate lattice: the cell is " + Num(dp) + " by " + Num(L1p) +
      " (one side below 1e-6 of the other)";
    return false;
  }
  geometry.L1 = L1p;
  geometry.s = sp;
  geometry.d = dp;
  geometry.b = b;
  // A shear so large that the lattice is nearly flat shows as a very short lattice vector.
  const double nn = geometry.NearestNeighbourDistance();
  if (!(nn > 1e-6 * std::sqrt(geometry.CellArea())))
  {
    error = "degenerate lattice: the shortest lattice vector is " + Num(nn) + " for a cell area of " +
      Num(geometry.CellArea());
    return false;
  }
  return true;
}

double CoreAmplitude(CoreProfile profile, double r, double clemXiV)
{
  if (profile == CoreProfile::Clem)
  {
    return r / std::sqrt(r * r + clemXiV * clemXiV);
  }
  constexpr double a1 = 11.0 / 32.0, a2 = 11.0 / 384.0, b1 = 1.0 / 3.0;
  const double r2 = r * r;
  return std::sqrt(r2 * (a1 + a2 * r2) / (1.0 + b1 * r2 + a2 * r2 * r2));
}

Complex LLLValue(const LatticeGeometry& g, double X, double Y)
{
  const double q = TwoPi / g.L1;
  const int window = static_cast<int>(std::ceil(std::sqrt(2.0 * GaussianCut / g.b) / g.d)) + 1;
  const int nc = static_cast<int>(std::floor(X / g.d));
  Complex sum(0.0, 0.0);
  for (int n = nc - window; n <= nc + window + 1; ++n)
  {
    const double dx = X - n * g.d;
    const double e = 0.5 * g.b * dx * dx;
    if (e > GaussianCut)
    {
      continue;
    }
    const double phase = Pi * std::fmod(static_cast<double>(n) * n * (g.s / g.L1), 2.0) + q * n * Y;
    sum += std::exp(-e) * std::polar(1.0, phase);
  }
  return sum;
}

void LLLCellAverages(const LatticeGeometry& g, int samples, double& betaA, double& peakRatio,
  double& meanPsi2Raw)
{
  samples = std::max(8, samples);
  auto density = [&g](double u, double v) {
    return std::norm(LLLValue(g, u * g.d, v * g.L1 - u * g.s));
  };
  double sum2 = 0.0, sum4 = 0.0, best = -1.0, bu = 0.0, bv = 0.0;
  for (int a = 0; a < samples; ++a)
  {
    for (int c = 0; c < samples; ++c)
    {
      const double u = static_cast<double>(a) / samples, v = static_cast<double>(c) / samples;
      const double f = density(u, v);
      sum2 += f;
      sum4 += f * f;
      if (f > best)
      {
        best = f;
        bu = u;
        bv = v;
      }
    }
  }
  const double n = static_cast<double>(samples) * samples;
  meanPsi2Raw = sum2 / n;
  betaA = (sum4 / n) / (meanPsi2Raw * meanPsi2Raw);
  // The maximum: shrinking pattern search around the best sample.
  double step = 1.0 / samples;
  for (int iteration = 0; iteration < 60; ++iteration)
  {
    double nbu = bu, nbv = bv;
    for (int a = -2; a <= 2; ++a)
    {
      for (int c = -2; c <= 2; ++c)
      {
        const double f = density(bu + 0.5 * a * step, bv + 0.5 * c * step);
        if (f > best)
        {
          best = f;
          nbu = bu + 0.5 * a * step;
          nbv = bv + 0.5 * c * step;
        }
      }
    }
    bu = nbu;
    bv = nbv;
    step *= 0.5;
  }
  peakRatio = best / meanPsi2Raw;
}

} // namespace vortex
} // namespace sonicvolume
