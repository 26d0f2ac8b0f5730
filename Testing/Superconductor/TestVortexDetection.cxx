// Core tests of vortex detection, lattice analysis and scan guidance against the exact vortex
// positions of the model lattices (VortexLattice): positions within 0.05 xi of the truth,
// winding numbers, the flux count on a torus, gauge invariance, the minima fallback,
// coordination / psi_6, and the geometry of the suggested ray pairs. No VTK.
#include "VortexDetection.h"
#include "VortexLattice.h"

#include "SquareGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sonicvolume::vortex;

namespace
{
const double Pi = 3.14159265358979323846;

GeneratedLattice Generate(const LatticeParameters& p, const Grid2D& grid)
{
  GeneratedLattice out;
  std::string error;
  EXPECT_TRUE(GenerateLattice(p, grid, out, error)) << error;
  return out;
}

// Matches every true vortex strictly inside the grid (one cell from the edge) to the nearest
// detection; returns the largest distance, and counts detections with no true vortex nearby.
double WorstError(const GeneratedLattice& lattice, const std::vector<DetectedVortex>& found,
  int& unmatchedTruth, int& spurious)
{
  const Grid2D& g = lattice.field.grid;
  const double x0 = g.X(0) + g.spacing[0], x1 = g.X(g.nx - 1) - g.spacing[0];
  const double y0 = g.Y(0) + g.spacing[1], y1 = g.Y(g.ny - 1) - g.spacing[1];
  double worst = 0.0;
  unmatchedTruth = 0;
  for (const TrueVortex& t : lattice.truth)
  {
    if (t.x < x0 || t.x > x1 || t.y < y0 || t.y > y1)
      continue;
    double best = 1e300;
    for (const DetectedVortex& v : found)
      best = std::min(best, std::hypot(v.x - t.x, v.y - t.y));
    if (best > 0.5)
      ++unmatchedTruth;
    else
      worst = std::max(worst, best);
  }
  spurious = 0;
  for (const DetectedVortex& v : found)
  {
    double best = 1e300;
    for (const TrueVortex& t : lattice.truth)
      best = std::min(best, std::hypot(v.x - t.x, v.y - t.y));
    if (best > 0.5)
      ++spurious;
  }
  return worst;
}
} // namespace

TEST(BilinearZero, ExactForBilinearFields)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0), coef(-2.0, 2.0);
  int tested = 0;
  for (int trial = 0; trial < 1000; ++trial)
  {
    const double u0 = unit(rng), v0 = unit(rng);
    const Complex alpha(coef(rng), coef(rng)), beta(coef(rng), coef(rng)), gamma(coef(rng), coef(rng));
    if (std::fabs(std::imag(std::conj(alpha) * beta)) < 0.2)
      continue; // nearly parallel gradients: an ill-conditioned zero
    ++tested;
    // Linear: the only zero is (u0, v0).
    auto L = [&](double u, double v) { return alpha * (u - u0) + beta * (v - v0); };
    double u, v;
    ASSERT_TRUE(BilinearZero(L(0, 0), L(1, 0), L(0, 1), L(1, 1), u, v));
    EXPECT_NEAR(u, u0, 1e-9);
    EXPECT_NEAR(v, v0, 1e-9);
    // A global phase does not move the zero (the gauge-covariance used by the detector).
    const Complex w = std::polar(1.0, 2.0 * Pi * unit(rng));
    double uw, vw;
    BilinearZero(w * L(0, 0), w * L(1, 0), w * L(0, 1), w * L(1, 1), uw, vw);
    EXPECT_NEAR(uw, u0, 1e-9);
    EXPECT_NEAR(vw, v0, 1e-9);
    // With a u v term a bilinear function may have two zeros in the cell: the one returned
    // must be a zero.
    auto P = [&](double a, double b) { return L(a, b) + 0.3 * gamma * (a - u0) * (b - v0); };
    ASSERT_TRUE(BilinearZero(P(0, 0), P(1, 0), P(0, 1), P(1, 1), u, v));
    const Complex bilinear = P(0, 0) * (1 - u) * (1 - v) + P(1, 0) * u * (1 - v) + P(0, 1) * (1 - u) * v + P(1, 1) * u * v;
    EXPECT_LT(std::abs(bilinear), 1e-9);
  }
  EXPECT_GT(tested, 300);
  // No zero in the cell: false.
  double u, v;
  EXPECT_FALSE(BilinearZero(Complex(1, 0), Complex(1.1, 0.1), Complex(0.9, 0.2), Complex(1.2, 0.1), u, v));
}

TEST(VortexDetection, PositionsWithinFiveHundredthsOfXi)
{
  // The acceptance bound of the issue: detected positions within 0.05 xi of the truth, for
  // regular, distorted and low-field lattices at h = 0.2 xi (10-20 points per vortex spacing).
  struct Case
  {
    const char* name;
    LatticeParameters p;
  };
  std::vector<Case> cases;
  LatticeParameters p;
  p.b = 0.5;
  p.anchor[0] = 0.31;
  p.anchor[1] = -0.17;
  cases.push_back({ "triangular", p });
  p.type = LatticeType::Square;
  cases.push_back({ "square", p });
  p.type = LatticeType::Triangular;
  p.shear = 0.25;
  cases.push_back({ "sheared", p });
  p.shear = 0.0;
  p.stretch = 1.4;
  cases.push_back({ "stretched", p });
  p.stretch = 1.0;
  p.displacement[0] = 0.4;
  p.displacement[1] = 0.25;
  cases.push_back({ "displaced", p });
  p.displacement[0] = p.displacement[1] = 0.0;
  p.randomSigma = 0.3;
  cases.push_back({ "random", p });
  LatticeParameters low;
  low.model = LatticeModel::LowField;
  low.b = 0.08;
  low.anchor[0] = 0.37;
  cases.push_back({ "low field Pade", low });
  low.profile = CoreProfile::Clem;
  low.randomSigma = 0.5;
  cases.push_back({ "low field Clem random", low });
  low.coreEllipticity = 1.8;
  low.coreAngle = 0.4;
  cases.push_back({ "low field elliptical", low });
  for (const Case& c : cases)
  {
    GeneratedLattice lattice = Generate(c.p, SquareGrid(161, 0.2, -16.0, -16.0));
    std::vector<DetectedVortex> found;
    DetectionReport report;
    std::string error;
    ASSERT_TRUE(DetectVortices(lattice.field, found, report, error)) << error;
    int unmatched = 0, spurious = 0;
    const double worst = WorstError(lattice, found, unmatched, spurious);
    EXPECT_LT(worst, 0.05) << c.name;
    EXPECT_EQ(unmatched, 0) << c.name;
    EXPECT_EQ(spurious, 0) << c.name;
    EXPECT_EQ(report.antivortices, 0) << c.name;
    EXPECT_LT(report.worstIntegerError, 1e-9) << c.name;
    EXPECT_EQ(report.unresolved, 0) << c.name;
    for (const DetectedVortex& v : found)
      EXPECT_EQ(v.winding, 1) << c.name;
    std::printf("  %-24s %3zu vortices, worst position error %.2e xi\n", c.name, found.size(), worst);
  }
}

TEST(VortexDetection, ErrorShrinksWithTheGrid)
{
  // The bilinear zero is at least second-order accurate: halving h divides the rms position
  // error by at least 3 each time (4 for a clean h^2 law; measured ~8 for the LLL, since the
  // leading error term cancels by symmetry in parts of the cell).
  LatticeParameters p;
  p.b = 0.5;
  p.anchor[0] = 0.123;
  p.anchor[1] = 0.456;
  double previous = 0.0;
  for (double h : { 0.4, 0.2, 0.1 })
  {
    const int n = static_cast<int>(std::round(24.0 / h)) + 1;
    GeneratedLattice lattice = Generate(p, SquareGrid(n, h, -12.0, -12.0));
    std::vector<DetectedVortex> found;
    DetectionReport report;
    std::string error;
    ASSERT_TRUE(DetectVortices(lattice.field, found, report, error));
    double sum = 0.0;
    int count = 0;
    for (const TrueVortex& t : lattice.truth)
    {
      double best = 1e300;
      for (const DetectedVortex& v : found)
        best = std::min(best, std::hypot(v.x - t.x, v.y - t.y));
      ASSERT_LT(best, 0.1);
      sum += best * best;
      ++count;
    }
    const double rms = std::sqrt(sum / count);
    if (previous > 0.0)
    {
      EXPECT_GT(previous / rms, 3.0) << "h = " << h;
    }
    previous = rms;
  }
}

TEST(VortexDetection, WindingCountEqualsFluxOnATorusAndIsGaugeInvariant)
{
  LatticeParameters p;
  p.b = 0.5;
  p.randomSigma = 0.2; // the seam does not matter to the count
  LatticeGeometry g;
  std::string error;
  ASSERT_TRUE(ResolveLattice(LatticeType::Triangular, 0.5, 0, 0, 1, 0, g, error));
  Grid2D torus;
  torus.nx = 6 * 14;
  torus.ny = 6 * 16;
  torus.spacing[0] = g.d / 14;
  torus.spacing[1] = g.L1 / 16;
  GeneratedLattice lattice;
  ASSERT_TRUE(GeneratePeriodicLattice(p, torus, lattice, error)) << error;
  std::vector<DetectedVortex> found;
  DetectionReport report;
  ASSERT_TRUE(DetectVortices(lattice.field, found, report, error));
  EXPECT_EQ(report.totalWinding, 36);
  // Random gauge: the same integers and positions to round-off.
  ComplexField f = lattice.field;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-Pi, Pi);
  std::vector<double> chi(f.psi.size());
  for (double& c : chi)
    c = angle(rng);
  GaugeTransform(f, chi);
  std::vector<DetectedVortex> again;
  DetectionReport r2;
  ASSERT_TRUE(DetectVortices(f, again, r2, error));
  ASSERT_EQ(again.size(), found.size());
  for (std::size_t k = 0; k < found.size(); ++k)
  {
    EXPECT_EQ(again[k].winding, found[k].winding);
    EXPECT_NEAR(again[k].x, found[k].x, 1e-10);
    EXPECT_NEAR(again[k].y, found[k].y, 1e-10);
  }
  // Negative control: the transformed psi read with plain phases (no links) is noise.
  f.ux.clear();
  f.uy.clear();
  f.periodic = false;
  DetectionReport noise;
  ASSERT_TRUE(DetectVortices(f, again, noise, error));
  EXPECT_GT(noise.vortices + noise.antivortices, 1000);
}

TEST(VortexDetection, PlainPhaseWorksWithoutLinks)
{
  // Without links (gauge None) the winding is that of the phase itself: the same vortices
  // while the gauge's phase gradient stays below pi per cell (small grid near the gauge origin).
  LatticeParameters p;
  p.b = 0.5;
  GeneratedLattice lattice = Generate(p, SquareGrid(101, 0.2, -10, -10));
  ComplexField plain = lattice.field;
  plain.ux.clear();
  plain.uy.clear();
  std::vector<DetectedVortex> a, b;
  DetectionReport ra, rb;
  std::string error;
  ASSERT_TRUE(DetectVortices(lattice.field, a, ra, error));
  ASSERT_TRUE(DetectVortices(plain, b, rb, error));
  EXPECT_EQ(ra.totalWinding, rb.totalWinding);
  int unmatched, spurious;
  EXPECT_LT(WorstError(lattice, b, unmatched, spurious), 0.1);
  EXPECT_EQ(spurious, 0);
}

TEST(VortexDetection, MinimaFallbackFindsTheCores)
{
  // |psi|^2 only: minima with a parabola. Near a core |psi|^2 ~ c r^2, which the per-axis
  // parabola fits exactly; the error is from the r^4 terms.
  LatticeParameters p;
  p.b = 0.5;
  p.anchor[0] = 0.2;
  GeneratedLattice lattice = Generate(p, SquareGrid(161, 0.2, -16, -16));
  std::vector<double> psi2(lattice.field.psi.size());
  for (std::size_t k = 0; k < psi2.size(); ++k)
    psi2[k] = std::norm(lattice.field.psi[k]);
  std::vector<DetectedVortex> found;
  DetectionReport report;
  std::string error;
  ASSERT_TRUE(DetectMinima(lattice.field.grid, psi2, 0.25, found, report, error));
  EXPECT_TRUE(report.fromMinima);
  int unmatched, spurious;
  const double worst = WorstError(lattice, found, unmatched, spurious);
  EXPECT_LT(worst, 0.05);
  EXPECT_EQ(unmatched, 0);
  EXPECT_EQ(spurious, 0);
  for (const DetectedVortex& v : found)
    EXPECT_EQ(v.winding, 0);
  // Bad input.
  EXPECT_FALSE(DetectMinima(lattice.field.grid, std::vector<double>(3), 0.25, found, report, error));
}

TEST(LatticeAnalysis, TriangularAndSquareOrder)
{
  for (LatticeType type : { LatticeType::Triangular, LatticeType::Square })
  {
    LatticeParameters p;
    p.type = type;
    p.b = 0.5;
    GeneratedLattice lattice = Generate(p, SquareGrid(201, 0.15, -15, -15));
    std::vector<DetectedVortex> found;
    DetectionReport report;
    std::string error;
    ASSERT_TRUE(DetectVortices(lattice.field, found, report, error));
    const double a = lattice.geometry.NearestNeighbourDistance();
    // Bonds to the first shell only (a), or with the square's diagonals (sqrt 2 a).
    const double cutoff = type == LatticeType::Triangular ? 1.2 * a : 1.5 * a;
    const std::vector<Bond> bonds = BondsWithin(found, cutoff);
    const double bounds[4] = { -15, 15, -15, 15 };
    LatticeAnalysis an = AnalyseLattice(found, bonds, bounds, 1.0);
    ASSERT_GT(an.interiorCount, 10);
    EXPECT_NEAR(an.medianNearestDistance, a, 0.01 * a);
    for (std::size_t i = 0; i < found.size(); ++i)
    {
      if (an.boundary[i])
        continue;
      if (type == LatticeType::Triangular)
      {
        EXPECT_EQ(an.coordination[i], 6);
        EXPECT_GT(std::abs(an.psi6[i]), 0.999);
      }
      else
      {
        EXPECT_EQ(an.coordination[i], 8);
        EXPECT_EQ(an.nearestCount[i], 4);
      }
    }
    EXPECT_NEAR(an.symmetryAngle, type == LatticeType::Triangular ? Pi / 3 : Pi / 2, 1e-12);
  }
}

TEST(ScanGuidance, RotatedRaysLandOnNeighboursOfAnUndistortedLattice)
{
  // Along-bond rays without extension run from a vortex to its neighbour; rotated by the
  // lattice angle about the first vortex they must end on another neighbour (up to the
  // detection error), and both rays have the bond's length.
  for (LatticeType type : { LatticeType::Triangular, LatticeType::Square })
  {
    LatticeParameters p;
    p.type = type;
    p.b = 0.5;
    GeneratedLattice lattice = Generate(p, SquareGrid(201, 0.15, -15, -15));
    std::vector<DetectedVortex> found;
    DetectionReport report;
    std::string error;
    ASSERT_TRUE(DetectVortices(lattice.field, found, report, error));
    const double a = lattice.geometry.NearestNeighbourDistance();
    const double bounds[4] = { -15, 15, -15, 15 };
    LatticeAnalysis an = AnalyseLattice(found, BondsWithin(found, 1.5 * a), bounds, 1.0);
    GuidanceOptions options;
    options.extension = 0.0;
    options.maximumPairs = 20;
    const std::vector<RayPair> pairs = SuggestRayPairs(found, an, bounds, options);
    ASSERT_EQ(pairs.size(), 20u);
    for (const RayPair& pr : pairs)
    {
      EXPECT_NEAR(pr.angle, type == LatticeType::Triangular ? Pi / 3 : Pi / 2, 1e-12);
      EXPECT_EQ(an.boundary[pr.centre], 0);
      double best = 1e300;
      for (const DetectedVortex& v : found)
        best = std::min(best, std::hypot(v.x - pr.b.p2[0], v.y - pr.b.p2[1]));
      EXPECT_LT(best, 0.05);
      EXPECT_NEAR(std::hypot(pr.a.p2[0] - pr.a.p1[0], pr.a.p2[1] - pr.a.p1[1]),
        std::hypot(pr.b.p2[0] - pr.b.p1[0], pr.b.p2[1] - pr.b.p1[1]), 1e-9);
      EXPECT_NEAR(std::hypot(pr.a.p2[0] - pr.a.p1[0], pr.a.p2[1] - pr.a.p1[1]), a, 0.01);
    }
    // Nearest the centre first.
    const double c0 = std::hypot(found[pairs.front().centre].x, found[pairs.front().centre].y);
    const double c1 = std::hypot(found[pairs.back().centre].x, found[pairs.back().centre].y);
    EXPECT_LE(c0, c1);
    // Across-bond rays pass through the bond's midpoint, perpendicular to it.
    options.kind = GuidanceOptions::AcrossBond;
    const std::vector<RayPair> across = SuggestRayPairs(found, an, bounds, options);
    ASSERT_FALSE(across.empty());
    const RayPair& q = across.front();
    const DetectedVortex& c = found[q.centre];
    const DetectedVortex& n = found[q.neighbour];
    EXPECT_NEAR(0.5 * (q.a.p1[0] + q.a.p2[0]), 0.5 * (c.x + n.x), 1e-12);
    EXPECT_NEAR(0.5 * (q.a.p1[1] + q.a.p2[1]), 0.5 * (c.y + n.y), 1e-12);
    EXPECT_NEAR((q.a.p2[0] - q.a.p1[0]) * (n.x - c.x) + (q.a.p2[1] - q.a.p1[1]) * (n.y - c.y), 0.0, 1e-9);
  }
}

TEST(VortexDetection, BadInput)
{
  ComplexField f;
  f.grid = SquareGrid(1, 0.1, 0, 0);
  std::vector<DetectedVortex> found;
  DetectionReport report;
  std::string error;
  EXPECT_FALSE(DetectVortices(f, found, report, error));
  f.grid = SquareGrid(4, 0.1, 0, 0);
  f.psi.resize(5);
  EXPECT_FALSE(DetectVortices(f, found, report, error));
  f.psi.resize(16);
  f.ux.resize(3);
  EXPECT_FALSE(DetectVortices(f, found, report, error));
  // A field without vortices.
  f.ux.clear();
  std::fill(f.psi.begin(), f.psi.end(), Complex(1.0, 0.0));
  ASSERT_TRUE(DetectVortices(f, found, report, error));
  EXPECT_TRUE(found.empty());
}
