// SonicVolume superconductor: vortex lattice models and the TDGL relaxation (see VortexLattice.h).
//
// Implementation notes
//  - The LLL sum is separable on a grid: psi(x_i, y_j) = sum_n G_n(x_i) E_n(y_j) with the real
//    Gaussians G_n = exp(-b (X - n d)^2 / 2) and the phases E_n = exp(i (pi n^2 s / L1 + q n Y)).
//    Terms with b (X - n d)^2 / 2 > 40 (below 4e-18 of the peak) are left out.
//  - The phase is given in a Landau gauge centred on the grid: the lattice anchor is moved by
//    a whole number j of columns d with the magnetic translation
//        psi(X + j d, Y) = (phase) psi(X, Y + j s),
//    which leaves |psi| unchanged, so the gauge potential and the phase gradient stay small on
//    the grid (and the link phases small per cell).
//  - Random displacements come from a counter-based generator keyed by (seed, n, m), so a
//    vortex moves the same way whatever grid it is drawn on.
#include "VortexLattice.h"
#include "VortexLatticeDetail.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

// splitmix64: a counter-based generator for reproducible per-vortex draws.
std::uint64_t Mix(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double Uniform(std::uint64_t key)
{
  // (0, 1): 53 random bits, never exactly 0.
  return (static_cast<double>(Mix(key) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

// Two independent standard normals for vortex (n, m) (Box-Muller).
void Normals(std::uint64_t seed, int n, int m, double& g1, double& g2)
{
  const std::uint64_t key = Mix(seed ^ Mix(static_cast<std::uint64_t>(static_cast<std::int64_t>(n)) * 0x100000001B3ull ^
    Mix(static_cast<std::uint64_t>(static_cast<std::int64_t>(m)) + 0x632BE59BD9B4E019ull)));
  const double u1 = Uniform(key);
  const double u2 = Uniform(key + 1);
  const double r = std::sqrt(-2.0 * std::log(u1));
  g1 = r * std::cos(TwoPi * u2);
  g2 = r * std::sin(TwoPi * u2);
}

struct LatticeSite
{
  int n, m;
  double x0, y0; // the undisplaced position
  double x, y;   // the final position
};
} // namespace

bool GenerateLattice(const LatticeParameters& p, const Grid2D& grid, GeneratedLattice& result,
  std::string& error, const Progress& progress, const Grid2D* window)
{
  result = GeneratedLattice{};
  if (grid.nx < 2 || grid.ny < 2)
  {
    error = "the grid needs at least 2 x 2 points, got " + std::to_string(grid.nx) + " x " +
      std::to_string(grid.ny);
    return false;
  }
  if (!(grid.spacing[0] > 0.0) || !(grid.spacing[1] > 0.0) || !std::isfinite(grid.spacing[0]) ||
    !std::isfinite(grid.spacing[1]) || !std::isfinite(grid.origin[0]) || !std::isfinite(grid.origin[1]))
  {
    error = "the grid spacing must be positive and the origin finite";
    return false;
  }
  if (grid.Size() > static_cast<std::size_t>(1) << 31)
  {
    error = "the grid has more than 2^31 points";
    return false;
  }
  if (p.model != LatticeModel::LowestLandauLevel && p.model != LatticeModel::LowField)
  {
    error = "unknown lattice model " + std::to_string(static_cast<int>(p.model));
    return false;
  }
  const bool lll = p.model == LatticeModel::LowestLandauLevel;
  if (lll && !(p.b < 1.0))
  {
    error = "the lowest-Landau-level lattice needs 0 < b < 1 (b = B/B_c2 >= 1 is the normal "
            "state), got b = " + Num(p.b);
    return false;
  }
  if (p.kappa != 0.0 && !(p.kappa > std::sqrt(0.5) && std::isfinite(p.kappa)))
  {
    error = "kappa must exceed 1/sqrt(2) (a type-II superconductor), or be 0 for kappa -> "
            "infinity; got " + Num(p.kappa);
    return false;
  }
  LatticeGeometry& geo = result.geometry;
  if (!ResolveLattice(p.type, p.b, p.customL1, p.customS, p.stretch, p.shear, geo, error))
  {
    return false;
  }
  if (!std::isfinite(p.anchor[0]) || !std::isfinite(p.anchor[1]) || !std::isfinite(p.displacement[0]) ||
    !std::isfinite(p.displacement[1]) || !(p.randomSigma >= 0.0) || !std::isfinite(p.randomSigma))
  {
    error = "the lattice anchor and the displacements must be finite (sigma >= 0)";
    return false;
  }
  if (!lll)
  {
    if (!(p.coreEllipticity > 0.0) || !std::isfinite(p.coreEllipticity) || !std::isfinite(p.coreAngle))
    {
      error = "the core ellipticity must be positive, got " + Num(p.coreEllipticity);
      return false;
    }
    if (p.profile == CoreProfile::Clem && !(p.clemXiV > 0.0 && std::isfinite(p.clemXiV)))
    {
      error = "Clem's core size xi_v must be positive, got " + Num(p.clemXiV);
      return false;
    }
    if (!(p.cutoff > 0.0) || !std::isfinite(p.cutoff))
    {
      error = "the core cutoff must be a positive number of lattice constants, got " + Num(p.cutoff);
      return false;
    }
    if (p.profile != CoreProfile::Pade && p.profile != CoreProfile::Clem)
    {
      error = "unknown core profile " + std::to_string(static_cast<int>(p.profile));
      return false;
    }
  }
  else if (p.coreEllipticity != 1.0)
  {
    result.warnings.push_back("elliptical cores apply to the low-field model; in the LLL an "
                              "anisotropic lattice is a Stretch (ellipticity ignored)");
  }

  const double a = geo.NearestNeighbourDistance();
  const double h = std::max(grid.spacing[0], grid.spacing[1]);
  if (h > a / 6.0)
  {
    result.warnings.push_back("the grid spacing " + Num(h) + " is coarse for the lattice constant " +
      Num(a) + " (fewer than 6 points per vortex spacing)");
  }

  const double xmin = grid.X(0), xmax = grid.X(grid.nx - 1);
  const double ymin = grid.Y(0), ymax = grid.Y(grid.ny - 1);
  const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);

  // The vortices in and around the grid, displaced as asked.
  const double margin = lll ? 2.0 * a : (p.cutoff + 1.0) * a + 2.0 * p.randomSigma;
  std::vector<LatticeSite> sites;
  {
    const int n0 = static_cast<int>(std::floor((xmin - margin - p.anchor[0]) / geo.d)) - 1;
    const int n1 = static_cast<int>(std::ceil((xmax + margin - p.anchor[0]) / geo.d)) + 1;
    const double count = (n1 - n0 + 1.0) * ((ymax - ymin + 2 * margin) / geo.L1 + 3.0);
    if (count > 5e6)
    {
      error = "the grid holds too many vortices (" + Num(count) + "); lower b or the grid size";
      return false;
    }
    for (int n = n0; n <= n1; ++n)
    {
      const double x = p.anchor[0] + (n + 0.5) * geo.d;
      const double yOffset = p.anchor[1] - (n + 0.5) * geo.s;
      const int m0 = static_cast<int>(std::floor((ymin - margin - yOffset) / geo.L1)) - 1;
      const int m1 = static_cast<int>(std::ceil((ymax + margin - yOffset) / geo.L1)) + 1;
      for (int m = m0; m <= m1; ++m)
      {
        const double y = yOffset + (m + 0.5) * geo.L1;
        if (x < xmin - margin || x > xmax + margin || y < ymin - margin || y > ymax + margin)
        {
          continue;
        }
        LatticeSite site{ n, m, x, y, x, y };
        if (p.randomSigma > 0.0)
        {
          double g1, g2;
          Normals(p.seed, n, m, g1, g2);
          site.x += p.randomSigma * g1;
          site.y += p.randomSigma * g2;
        }
        sites.push_back(site);
      }
    }
  }
  const double tolerance = 1e-9 * std::max(1.0, std::max(std::fabs(xmax - xmin), std::fabs(ymax - ymin)));
  auto inside = [&](double x, double y) {
    return x >= xmin - tolerance && x <= xmax + tolerance && y >= ymin - tolerance && y <= ymax + tolerance;
  };
  // The single displaced vortex: the lattice site nearest the chosen point (the grid's centre
  // by default), so the choice does not depend on the grid when a point is given.
  const bool displaceOne = p.displacement[0] != 0.0 || p.displacement[1] != 0.0;
  if (displaceOne)
  {
    const double px = p.displaceNearPoint ? p.displacedPoint[0] : cx;
    const double py = p.displaceNearPoint ? p.displacedPoint[1] : cy;
    if (!std::isfinite(px) || !std::isfinite(py))
    {
      error = "the point choosing the displaced vortex must be finite";
      return false;
    }
    if (sites.empty())
    {
      error = "there is no vortex to displace";
      return false;
    }
    std::size_t chosen = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < sites.size(); ++k)
    {
      const double r2 = (sites[k].x0 - px) * (sites[k].x0 - px) + (sites[k].y0 - py) * (sites[k].y0 - py);
      if (r2 < best - 1e-12 * a * a)
      {
        best = r2;
        chosen = k;
      }
    }
    if (p.displaceNearPoint && best > 4.0 * a * a + margin * margin)
    {
      error = "no vortex near the point chosen for the displacement";
      return false;
    }
    sites[chosen].x += p.displacement[0];
    sites[chosen].y += p.displacement[1];
  }
  for (const LatticeSite& s : sites)
  {
    if (inside(s.x, s.y))
    {
      TrueVortex v;
      v.x = s.x;
      v.y = s.y;
      v.winding = 1;
      v.n = s.n;
      v.m = s.m;
      v.dx = s.x - s.x0;
      v.dy = s.y - s.y0;
      result.truth.push_back(v);
    }
  }

  ComplexField& field = result.field;
  // The points evaluated: the whole grid, or the window of it asked for.
  const Grid2D& W = window ? *window : grid;
  field.grid = W;
  field.psi.assign(W.Size(), Complex(0.0, 0.0));
  auto report = [&](double done) { return !progress || progress(done); };

  if (lll)
  {
    double betaA = 0.0, peak = 0.0, raw = 0.0;
    LLLCellAverages(geo, 64, betaA, peak, raw);
    result.betaA = betaA;
    const double kappaFactor = p.kappa > 0.0 ? 1.0 - 1.0 / (2.0 * p.kappa * p.kappa) : 1.0;
    result.meanPsi2 = (1.0 - p.b) / (kappaFactor * betaA);
    const double scale = std::sqrt(result.meanPsi2 / raw);

    // Centred Landau gauge: anchor moved by j columns (magnetic translation).
    const int jShift = static_cast<int>(std::round((cx - p.anchor[0]) / geo.d));
    const double xg = p.anchor[0] + jShift * geo.d;
    const double yShift = -p.anchor[1] + jShift * geo.s;
    result.gauge = Gauge{ GaugeType::Landau, p.b, xg, 0.0 };
    const double q = TwoPi / geo.L1;

    const int window = static_cast<int>(std::ceil(std::sqrt(2.0 * GaussianCut / p.b) / geo.d)) + 1;
    const int nLo = static_cast<int>(std::floor((xmin - xg) / geo.d)) - window - 1;
    const int nHi = static_cast<int>(std::ceil((xmax - xg) / geo.d)) + window + 1;
    const int nCount = nHi - nLo + 1;
    std::vector<Complex> rows(static_cast<std::size_t>(nCount) * W.ny);
    for (int n = nLo; n <= nHi; ++n)
    {
      const double c = Pi * std::fmod(static_cast<double>(n) * n * (geo.s / geo.L1), 2.0);
      for (int j = 0; j < W.ny; ++j)
      {
        rows[static_cast<std::size_t>(n - nLo) * W.ny + j] =
          std::polar(scale, c + q * n * (W.Y(j) + yShift));
      }
    }
    std::vector<double> gauss(nCount);
    for (int i = 0; i < W.nx; ++i)
    {
      const double X = W.X(i) - xg;
      int first = nCount, last = -1;
      for (int k = 0; k < nCount; ++k)
      {
        const double dx = X - (nLo + k) * geo.d;
        const double e = 0.5 * p.b * dx * dx;
        gauss[k] = e > GaussianCut ? 0.0 : std::exp(-e);
        if (gauss[k] > 0.0)
        {
          first = std::min(first, k);
          last = std::max(last, k);
        }
      }
      for (int j = 0; j < W.ny; ++j)
      {
        Complex sum(0.0, 0.0);
        for (int k = first; k <= last; ++k)
        {
          sum += gauss[k] * rows[static_cast<std::size_t>(k) * W.ny + j];
        }
        field.psi[W.Index(i, j)] = sum;
      }
      if ((i & 63) == 0 && !report(0.5 * i / W.nx))
      {
        error = "aborted";
        return false;
      }
    }

    // Displaced zeros: psi *= (z - z') / (z - z_k), exact for the zero at z_k.
    struct Move
    {
      Complex from, to;
    };
    std::vector<Move> moves;
    for (const LatticeSite& s : sites)
    {
      if (s.x != s.x0 || s.y != s.y0)
      {
        moves.push_back(Move{ Complex(s.x0, s.y0), Complex(s.x, s.y) });
      }
    }
    if (!moves.empty())
    {
      // Each factor acts within R2 = max(2 a, 4 |delta|) of its vortex: exact inside R1 = R2/2,
      // raised to a raised-cosine weight w between R1 and R2 (there |delta / (z - z_k)| <= 1/2,
      // so the principal logarithm is continuous), 1 beyond. The zero moves exactly; the
      // defect stays local, as it would in a screened lattice.
      auto raw0 = [&](double x, double y) {
        return scale * LLLValue(geo, x - xg, y + yShift);
      };
      const double tiny = 1e-9 * a;
      auto radius = [a](const Move& mv) { return std::max(2.0 * a, 4.0 * std::abs(mv.to - mv.from)); };
      // The tapered factor of one move at z (1 beyond its radius; z must not be its vortex).
      auto factor = [&](const Move& mv, Complex z) {
        const Complex dz = z - mv.from;
        const double r = std::abs(dz), r2 = radius(mv), r1 = 0.5 * r2;
        if (r >= r2)
        {
          return Complex(1.0, 0.0);
        }
        const Complex ratio = (z - mv.to) / dz;
        if (r <= r1)
        {
          return ratio;
        }
        const double w = 0.5 * (1.0 + std::cos(Pi * (r - r1) / (r2 - r1)));
        return std::exp(w * std::log(ratio));
      };
      for (std::size_t k = 0; k < moves.size(); ++k)
      {
        const Move& mv = moves[k];
        const double r2 = radius(mv);
        // The grid's indices around the vortex, as indices of the window evaluated.
        const int ox = W.offset[0] - grid.offset[0], oy = W.offset[1] - grid.offset[1];
        const int i0 = std::max(0, static_cast<int>(std::floor((mv.from.real() - r2 - grid.origin[0]) / grid.spacing[0])) - ox);
        const int i1 = std::min(W.nx - 1, static_cast<int>(std::ceil((mv.from.real() + r2 - grid.origin[0]) / grid.spacing[0])) - ox);
        const int j0 = std::max(0, static_cast<int>(std::floor((mv.from.imag() - r2 - grid.origin[1]) / grid.spacing[1])) - oy);
        const int j1 = std::min(W.ny - 1, static_cast<int>(std::ceil((mv.from.imag() + r2 - grid.origin[1]) / grid.spacing[1])) - oy);
        for (int j = j0; j <= j1; ++j)
        {
          for (int i = i0; i <= i1; ++i)
          {
            const Complex z(W.X(i), W.Y(j));
            Complex& value = field.psi[W.Index(i, j)];
            if (std::abs(z - mv.from) < tiny)
            {
              // A grid point on the zero being moved: psi ~ c (z - z_k) there, with c from a
              // nearby value (raw, times the factors applied so far), then times (z - z').
              const double eps = 1e-6 * a;
              const Complex near(z.real() + eps, z.imag());
              Complex c = raw0(near.real(), near.imag()) / Complex(eps, 0.0);
              for (std::size_t other = 0; other < k; ++other)
              {
                c *= factor(moves[other], near);
              }
              value = c * (z - mv.to);
              continue;
            }
            value *= factor(mv, z);
          }
        }
        if ((k & 15) == 0 && !report(0.5 + 0.5 * static_cast<double>(k) / moves.size()))
        {
          error = "aborted";
          return false;
        }
      }
    }
  }
  else
  {
    result.gauge = Gauge{ GaugeType::Symmetric, p.b, cx, cy };
    const double rc = p.cutoff * a;
    const double rTaper = rc + a;
    const double ca = std::cos(p.coreAngle), sa = std::sin(p.coreAngle);
    const double e = p.coreEllipticity;
    for (int j = 0; j < W.ny; ++j)
    {
      const double y = W.Y(j);
      for (int i = 0; i < W.nx; ++i)
      {
        const double x = W.X(i);
        double logAmplitude = 0.0;
        bool zero = false;
        Complex phase(1.0, 0.0);
        int sinceNormalised = 0;
        for (const LatticeSite& s : sites)
        {
          const double dx = x - s.x, dy = y - s.y;
          const double r2 = dx * dx + dy * dy;
          if (r2 == 0.0)
          {
            zero = true;
            break;
          }
          phase *= Complex(dx, dy);
          if (++sinceNormalised == 16)
          {
            phase /= std::abs(phase);
            sinceNormalised = 0;
          }
          if (r2 < rTaper * rTaper)
          {
            const double r = std::sqrt(r2);
            const double u = ca * dx + sa * dy, v = -sa * dx + ca * dy;
            const double re = std::sqrt(u * u / e + v * v * e);
            const double w = r <= rc ? 1.0 : 0.5 * (1.0 + std::cos(Pi * (r - rc) / a));
            logAmplitude += w * std::log(CoreAmplitude(p.profile, re, p.clemXiV));
          }
        }
        field.psi[W.Index(i, j)] =
          zero ? Complex(0.0, 0.0) : std::exp(logAmplitude) * (phase / std::abs(phase));
      }
      if ((j & 7) == 0 && !report(static_cast<double>(j) / W.ny))
      {
        error = "aborted";
        return false;
      }
    }
  }
  SetLinksFromGauge(field, result.gauge);
  return true;
}

bool GeneratePeriodicLattice(const LatticeParameters& params, const Grid2D& torus,
  GeneratedLattice& result, std::string& error, const Progress& progress)
{
  if (params.model != LatticeModel::LowestLandauLevel)
  {
    error = "a periodic box is made for the lowest-Landau-level lattice only";
    return false;
  }
  Grid2D closed = torus;
  closed.nx += 1;
  closed.ny += 1;
  GeneratedLattice ext;
  if (!GenerateLattice(params, closed, ext, error, progress))
  {
    return false;
  }
  result = GeneratedLattice{};
  result.gauge = ext.gauge;
  result.geometry = ext.geometry;
  result.betaA = ext.betaA;
  result.meanPsi2 = ext.meanPsi2;
  result.warnings = ext.warnings;
  ComplexField& field = result.field;
  field.grid = torus;
  field.psi.resize(torus.Size());
  for (int j = 0; j < torus.ny; ++j)
  {
    for (int i = 0; i < torus.nx; ++i)
    {
      field.psi[torus.Index(i, j)] = ext.field.psi[closed.Index(i, j)];
    }
  }
  // The twist in x, measured on the row where psi is largest.
  const double b = params.b;
  const double Lx = torus.nx * torus.spacing[0];
  int best = 0;
  for (int j = 1; j < torus.ny; ++j)
  {
    if (std::abs(ext.field.psi[closed.Index(0, j)]) > std::abs(ext.field.psi[closed.Index(0, best)]))
    {
      best = j;
    }
  }
  const double wrap = std::arg(ext.field.psi[closed.Index(torus.nx, best)] *
                        std::conj(ext.field.psi[closed.Index(0, best)])) -
    b * Lx * (best * torus.spacing[1]);
  if (!MakePeriodicLandauLinks(field, b, result.gauge.x0, wrap, error))
  {
    return false;
  }
  // Does the seed fit the box?
  double seam = 0.0, peak = 0.0;
  for (int j = 0; j < torus.ny; ++j)
  {
    const Complex twisted = std::polar(1.0, b * Lx * (j * torus.spacing[1]) + wrap) *
      ext.field.psi[closed.Index(0, j)];
    seam = std::max(seam, std::abs(ext.field.psi[closed.Index(torus.nx, j)] - twisted));
    peak = std::max(peak, std::abs(ext.field.psi[closed.Index(0, j)]));
  }
  for (int i = 0; i < torus.nx; ++i)
  {
    seam = std::max(seam, std::abs(ext.field.psi[closed.Index(i, torus.ny)] - ext.field.psi[closed.Index(i, 0)]));
  }
  if (seam > 1e-6 * peak)
  {
    result.warnings.push_back("the lattice does not fit the periodic box (the seed jumps by " +
      Num(seam / peak) + " of its peak at the seam)");
  }
  const double tolerance = 1e-9 * std::max(Lx, torus.ny * torus.spacing[1]);
  for (const TrueVortex& v : ext.truth)
  {
    if (v.x < torus.origin[0] + Lx - tolerance && v.y < torus.origin[1] + torus.ny * torus.spacing[1] - tolerance)
    {
      result.truth.push_back(v);
    }
  }
  return true;
}

} // namespace vortex
} // namespace sonicvolume
