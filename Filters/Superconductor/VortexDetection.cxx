// SonicVolume superconductor: vortex detection, lattice analysis and scan guidance (see
// VortexDetection.h).
#include "VortexDetection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sonicvolume
{
namespace vortex
{

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2.0 * Pi;

double Cross(Complex a, Complex b)
{
  return a.real() * b.imag() - a.imag() * b.real(); // Im(conj(a) b)
}
} // namespace

bool BilinearZero(Complex p00, Complex p10, Complex p01, Complex p11, double& u, double& v)
{
  // P = a + b u + c v + d u v. From P = 0: u = -(a + c v) / (b + d v), real only if
  // Im((a + c v) conj(b + d v)) = 0: alpha v^2 + beta v + gamma = 0.
  const Complex a = p00, b = p10 - p00, c = p01 - p00, d = p11 - p10 - p01 + p00;
  const double alpha = Cross(d, c);       // Im(c conj(d))
  const double beta = Cross(d, a) + Cross(b, c);
  const double gamma = Cross(b, a);       // Im(a conj(b))
  double roots[2];
  int count = 0;
  const double scale = std::max({ std::fabs(alpha), std::fabs(beta), std::fabs(gamma) });
  if (scale == 0.0)
  {
    u = v = 0.5;
    return false;
  }
  if (std::fabs(alpha) <= 1e-14 * scale)
  {
    if (beta != 0.0)
    {
      roots[count++] = -gamma / beta;
    }
  }
  else
  {
    const double disc = beta * beta - 4.0 * alpha * gamma;
    if (disc >= 0.0)
    {
      const double sq = std::sqrt(disc);
      const double qq = -0.5 * (beta + (beta >= 0.0 ? sq : -sq));
      roots[count++] = qq / alpha;
      if (qq != 0.0)
      {
        roots[count++] = gamma / qq;
      }
    }
  }
  // A zero within 2% of a cell outside counts as this cell's (the winding number, exact,
  // says the zero is here; the bilinear interpolant can put it just across an edge).
  const double tol = 0.02;
  double bestU = 0.5, bestV = 0.5, bestOut = std::numeric_limits<double>::infinity();
  for (int r = 0; r < count; ++r)
  {
    const double vv = roots[r];
    const Complex num = a + c * vv, den = b + d * vv;
    const double den2 = std::norm(den);
    double uu;
    if (den2 > 0.0)
    {
      uu = -(num.real() * den.real() + num.imag() * den.imag()) / den2;
    }
    else
    {
      continue;
    }
    // How far outside the unit square (0 inside).
    const double out = std::max({ 0.0, -uu, uu - 1.0, -vv, vv - 1.0 });
    if (out < bestOut)
    {
      bestOut = out;
      bestU = uu;
      bestV = vv;
    }
  }
  u = std::min(1.0, std::max(0.0, bestU));
  v = std::min(1.0, std::max(0.0, bestV));
  return bestOut <= tol;
}

bool DetectVortices(const ComplexField& field, std::vector<DetectedVortex>& vortices,
  DetectionReport& report, std::string& error, const Progress& progress)
{
  report = DetectionReport{};
  vortices.clear();
  const Grid2D& g = field.grid;
  if (g.nx < 2 || g.ny < 2 || field.psi.size() != g.Size())
  {
    error = "vortex detection needs psi on a grid of at least 2 x 2 points";
    return false;
  }
  if ((!field.ux.empty() && field.ux.size() != g.Size()) || (!field.uy.empty() && field.uy.size() != g.Size()))
  {
    error = "the link variables do not match the grid";
    return false;
  }
  const int ci = field.periodic ? g.nx : g.nx - 1;
  const int cj = field.periodic ? g.ny : g.ny - 1;
  const std::vector<Complex>& psi = field.psi;
  for (int j = 0; j < cj; ++j)
  {
    const int j1 = (j + 1) % g.ny;
    for (int i = 0; i < ci; ++i)
    {
      const int i1 = (i + 1) % g.nx;
      const std::size_t k0 = g.Index(i, j), k1 = g.Index(i1, j), k2 = g.Index(i1, j1), k3 = g.Index(i, j1);
      const Complex u01 = field.UX(k0);
      const Complex u12 = field.UY(k1);
      const Complex u32 = field.UX(k3); // link 3 -> 2
      const Complex u03 = field.UY(k0); // link 0 -> 3
      // Transported to corner 0.
      const Complex t1 = u01 * psi[k1];
      const Complex t3 = u03 * psi[k3];
      const Complex t2a = u01 * u12 * psi[k2];
      const Complex holonomy = u01 * u12 * std::conj(u32) * std::conj(u03);
      const Complex e0 = std::conj(psi[k0]) * t1, e1 = std::conj(t1) * t2a,
                    e2 = std::conj(t2a) * t3 * holonomy, e3 = std::conj(t3) * psi[k0];
      ++report.plaquettes;
      // Fast path, exact: when every edge phase is within 3 pi / 8 (Re e > cos(3 pi/8) |e|,
      // tested without a square root) and the plaquette's flux is below pi / 4, the sum of the
      // four phases lies within 3 pi / 2 of 0 and so cannot equal 2 pi k - flux for k != 0.
      // Most plaquettes of a smooth field take it and need no atan2.
      constexpr double cos2 = 0.14644660940672624; // cos^2(3 pi / 8)
      auto small = [](const Complex& e) { return e.real() > 0.0 && e.real() * e.real() > cos2 * std::norm(e); };
      if (small(e0) && small(e1) && small(e2) && small(e3) && holonomy.real() > 0.7071067811865476)
      {
        continue;
      }
      const double flux = -std::arg(holonomy);
      const double sum = std::arg(e0) + std::arg(e1) + std::arg(e2) + std::arg(e3);
      // Edge gamma values: arg(conj psi_a U_ab psi_b). With the transported values the first,
      // second and fourth are as written; the third (2 -> 3) is arg(conj(psi2) conj(u32) psi3)
      // = arg(conj(t2a) * holonomy * t3) since t2a = u01 u12 psi2 and t3 = u03 psi3.
      const double kReal = (sum + flux) / TwoPi;
      const int k = static_cast<int>(std::lround(kReal));
      report.worstIntegerError = std::max(report.worstIntegerError, std::fabs(kReal - k));
      if (k == 0)
      {
        continue;
      }
      report.totalWinding += k;
      (k > 0 ? report.vortices : report.antivortices) += std::abs(k);
      const Complex t2 = t2a * std::polar(1.0, 0.5 * flux); // mean of the two paths
      double u = 0.5, v = 0.5;
      const bool ok = BilinearZero(psi[k0], t1, t3, t2, u, v);
      DetectedVortex dv;
      dv.x = g.X(i) + u * g.spacing[0];
      dv.y = g.Y(j) + v * g.spacing[1];
      dv.winding = k;
      dv.cellI = i;
      dv.cellJ = j;
      dv.resolved = ok;
      if (!ok)
      {
        ++report.unresolved;
      }
      vortices.push_back(dv);
    }
    if (progress && (j & 31) == 0 && !progress(static_cast<double>(j) / cj))
    {
      report.aborted = true;
      return true;
    }
  }
  return true;
}

bool DetectMinima(const Grid2D& g, const std::vector<double>& psi2, double threshold,
  std::vector<DetectedVortex>& vortices, DetectionReport& report, std::string& error)
{
  report = DetectionReport{};
  report.fromMinima = true;
  vortices.clear();
  if (g.nx < 3 || g.ny < 3 || psi2.size() != g.Size())
  {
    error = "minimum search needs |psi|^2 on a grid of at least 3 x 3 points";
    return false;
  }
  double sum = 0.0;
  std::size_t finite = 0;
  for (double f : psi2)
  {
    if (std::isfinite(f))
    {
      sum += f;
      ++finite;
    }
  }
  if (finite == 0)
  {
    error = "|psi|^2 has no finite value";
    return false;
  }
  const double limit = threshold * sum / finite;
  for (int j = 1; j + 1 < g.ny; ++j)
  {
    for (int i = 1; i + 1 < g.nx; ++i)
    {
      const double f = psi2[g.Index(i, j)];
      if (!(f < limit))
      {
        continue;
      }
      bool minimum = true;
      for (int dj = -1; dj <= 1 && minimum; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          if (di == 0 && dj == 0)
          {
            continue;
          }
          const double n = psi2[g.Index(i + di, j + dj)];
          // Strict against earlier neighbours, non-strict against later ones: a plateau of
          // equal values gives one minimum.
          const bool earlier = dj < 0 || (dj == 0 && di < 0);
          if (!(earlier ? f < n : f <= n))
          {
            minimum = false;
            break;
          }
        }
      }
      if (!minimum)
      {
        continue;
      }
      auto vertex = [](double fm, double f0, double fp) {
        const double curvature = fm - 2.0 * f0 + fp;
        if (!(curvature > 0.0))
        {
          return 0.0;
        }
        return std::max(-0.5, std::min(0.5, 0.5 * (fm - fp) / curvature));
      };
      DetectedVortex dv;
      dv.x = g.X(i) + g.spacing[0] * vertex(psi2[g.Index(i - 1, j)], f, psi2[g.Index(i + 1, j)]);
      dv.y = g.Y(j) + g.spacing[1] * vertex(psi2[g.Index(i, j - 1)], f, psi2[g.Index(i, j + 1)]);
      dv.winding = 0;
      dv.cellI = i;
      dv.cellJ = j;
      vortices.push_back(dv);
    }
  }
  report.vortices = static_cast<int>(vortices.size());
  return true;
}

LatticeAnalysis AnalyseLattice(const std::vector<DetectedVortex>& vortices,
  const std::vector<Bond>& bonds, const double bounds[4], double boundaryMargin)
{
  LatticeAnalysis out;
  const int n = static_cast<int>(vortices.size());
  out.coordination.assign(n, 0);
  out.nearestCount.assign(n, 0);
  out.psi6.assign(n, Complex(0.0, 0.0));
  out.nearestDistance.assign(n, 0.0);
  out.boundary.assign(n, 0);
  out.neighbours.assign(n, {});
  double bondSum = 0.0;
  int bondCount = 0;
  for (const Bond& bd : bonds)
  {
    if (bd.a < 0 || bd.b < 0 || bd.a >= n || bd.b >= n || bd.a == bd.b)
    {
      continue;
    }
    auto& na = out.neighbours[bd.a];
    if (std::find(na.begin(), na.end(), bd.b) != na.end())
    {
      continue; // duplicate
    }
    na.push_back(bd.b);
    out.neighbours[bd.b].push_back(bd.a);
    bondSum += std::hypot(vortices[bd.b].x - vortices[bd.a].x, vortices[bd.b].y - vortices[bd.a].y);
    ++bondCount;
  }
  out.meanBondLength = bondCount ? bondSum / bondCount : 0.0;
  std::vector<double> nearest;
  for (int i = 0; i < n; ++i)
  {
    const auto& nb = out.neighbours[i];
    out.coordination[i] = static_cast<int>(nb.size());
    double shortest = std::numeric_limits<double>::infinity();
    Complex sum(0.0, 0.0);
    for (int j : nb)
    {
      const double dx = vortices[j].x - vortices[i].x, dy = vortices[j].y - vortices[i].y;
      shortest = std::min(shortest, std::hypot(dx, dy));
      sum += std::polar(1.0, 6.0 * std::atan2(dy, dx));
    }
    if (!nb.empty())
    {
      out.psi6[i] = sum / static_cast<double>(nb.size());
      out.nearestDistance[i] = shortest;
      nearest.push_back(shortest);
      for (int j : nb)
      {
        if (std::hypot(vortices[j].x - vortices[i].x, vortices[j].y - vortices[i].y) <= 1.15 * shortest)
        {
          ++out.nearestCount[i];
        }
      }
    }
  }
  if (!nearest.empty())
  {
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
    out.medianNearestDistance = nearest[nearest.size() / 2];
  }
  const double margin = boundaryMargin * out.medianNearestDistance;
  int counts[13] = { 0 };
  for (int i = 0; i < n; ++i)
  {
    const double edge = std::min({ vortices[i].x - bounds[0], bounds[1] - vortices[i].x,
      vortices[i].y - bounds[2], bounds[3] - vortices[i].y });
    out.boundary[i] = (edge < margin || out.neighbours[i].empty()) ? 1 : 0;
    if (!out.boundary[i])
    {
      ++out.interiorCount;
      out.meanPsi6 += out.psi6[i];
      out.meanAbsPsi6 += std::abs(out.psi6[i]);
      counts[std::min(12, out.nearestCount[i])]++;
    }
  }
  if (out.interiorCount > 0)
  {
    out.meanPsi6 /= static_cast<double>(out.interiorCount);
    out.meanAbsPsi6 /= out.interiorCount;
  }
  const int mode = static_cast<int>(std::max_element(counts, counts + 13) - counts);
  out.symmetryAngle = mode == 4 ? 0.5 * Pi : (mode == 2 ? Pi : Pi / 3.0);
  return out;
}

std::vector<RayPair> SuggestRayPairs(const std::vector<DetectedVortex>& vortices,
  const LatticeAnalysis& analysis, const double bounds[4], const GuidanceOptions& options)
{
  std::vector<RayPair> pairs;
  const int n = static_cast<int>(vortices.size());
  if (n == 0 || static_cast<int>(analysis.neighbours.size()) != n || options.maximumPairs <= 0)
  {
    return pairs;
  }
  const double angle = options.angle != 0.0 ? options.angle : analysis.symmetryAngle;
  const double cx = options.useCentre ? options.centre[0] : 0.5 * (bounds[0] + bounds[1]);
  const double cy = options.useCentre ? options.centre[1] : 0.5 * (bounds[2] + bounds[3]);
  std::vector<int> order;
  for (int i = 0; i < n; ++i)
  {
    if (!analysis.boundary[i])
    {
      order.push_back(i);
    }
  }
  std::stable_sort(order.begin(), order.end(), [&](int p, int q) {
    return std::hypot(vortices[p].x - cx, vortices[p].y - cy) <
      std::hypot(vortices[q].x - cx, vortices[q].y - cy);
  });
  const double tol = 1e-9 * std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  auto inside = [&](const double p[2]) {
    return p[0] >= bounds[0] - tol && p[0] <= bounds[1] + tol && p[1] >= bounds[2] - tol &&
      p[1] <= bounds[3] + tol;
  };
  const double ca = std::cos(angle), sa = std::sin(angle);
  for (int c : order)
  {
    const double px = vortices[c].x, py = vortices[c].y;
    std::vector<int> nb;
    for (int j : analysis.neighbours[c])
    {
      if (std::hypot(vortices[j].x - px, vortices[j].y - py) <= 1.15 * analysis.nearestDistance[c])
      {
        nb.push_back(j);
      }
    }
    std::sort(nb.begin(), nb.end(), [&](int p, int q) {
      return std::atan2(vortices[p].y - py, vortices[p].x - px) < std::atan2(vortices[q].y - py, vortices[q].x - px);
    });
    for (int j : nb)
    {
      const double dx = vortices[j].x - px, dy = vortices[j].y - py;
      RayPair pair;
      pair.centre = c;
      pair.neighbour = j;
      pair.angle = angle;
      if (options.kind == GuidanceOptions::AcrossBond)
      {
        const double mx = px + 0.5 * dx, my = py + 0.5 * dy;
        pair.a.p1[0] = mx + 0.5 * dy;
        pair.a.p1[1] = my - 0.5 * dx;
        pair.a.p2[0] = mx - 0.5 * dy;
        pair.a.p2[1] = my + 0.5 * dx;
      }
      else
      {
        pair.a.p1[0] = px - options.extension * dx;
        pair.a.p1[1] = py - options.extension * dy;
        pair.a.p2[0] = px + (1.0 + options.extension) * dx;
        pair.a.p2[1] = py + (1.0 + options.extension) * dy;
      }
      auto rotate = [&](const double in[2], double out[2]) {
        const double rx = in[0] - px, ry = in[1] - py;
        out[0] = px + ca * rx - sa * ry;
        out[1] = py + sa * rx + ca * ry;
      };
      rotate(pair.a.p1, pair.b.p1);
      rotate(pair.a.p2, pair.b.p2);
      if (!inside(pair.a.p1) || !inside(pair.a.p2) || !inside(pair.b.p1) || !inside(pair.b.p2))
      {
        continue;
      }
      pairs.push_back(pair);
      if (static_cast<int>(pairs.size()) >= options.maximumPairs)
      {
        return pairs;
      }
    }
  }
  return pairs;
}

std::vector<Bond> BondsWithin(const std::vector<DetectedVortex>& vortices, double cutoff)
{
  std::vector<Bond> bonds;
  for (std::size_t i = 0; i < vortices.size(); ++i)
  {
    for (std::size_t j = i + 1; j < vortices.size(); ++j)
    {
      if (std::hypot(vortices[j].x - vortices[i].x, vortices[j].y - vortices[i].y) < cutoff)
      {
        bonds.push_back(Bond{ static_cast<int>(i), static_cast<int>(j) });
      }
    }
  }
  return bonds;
}

} // namespace vortex
} // namespace sonicvolume
