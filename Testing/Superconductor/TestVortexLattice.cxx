// Core tests of the vortex lattice models and the TDGL relaxation against known answers:
// the Abrikosov ratios of the literature, the exact zeros of the LLL solution, the flux count,
// the lattice constant, the exact kappa -> infinity core profile, the LLL current identity
// J = (1/2) z x grad |psi|^2, and the gauge invariance of the TDGL step. No VTK.
#include "VortexDetection.h"
#include "VortexLattice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sonicvolume::vortex;

namespace
{
const double Pi = 3.14159265358979323846;

// A grid spanning cx x cy rectangular cells d x L1 with px x py points per cell side, plus the
// closing row and column; the periodic average leaves those out.
Grid2D CellGrid(const LatticeGeometry& g, int cx, int cy, int px, int py, double x0 = 0, double y0 = 0)
{
  Grid2D grid;
  grid.nx = cx * px + 1;
  grid.ny = cy * py + 1;
  grid.spacing[0] = g.d / px;
  grid.spacing[1] = g.L1 / py;
  grid.origin[0] = x0;
  grid.origin[1] = y0;
  return grid;
}

LatticeGeometry Geometry(LatticeType type, double b, double stretch = 1.0, double shear = 0.0,
  double L1 = 0.0, double s = 0.0)
{
  LatticeGeometry g;
  std::string error;
  EXPECT_TRUE(ResolveLattice(type, b, L1, s, stretch, shear, g, error)) << error;
  return g;
}

GeneratedLattice Generate(const LatticeParameters& p, const Grid2D& grid)
{
  GeneratedLattice out;
  std::string error;
  EXPECT_TRUE(GenerateLattice(p, grid, out, error)) << error;
  return out;
}

// |psi|^2 at one point, from a 2 x 2 grid whose first point is there.
double DensityAt(const LatticeParameters& p, double x, double y)
{
  Grid2D grid;
  grid.nx = grid.ny = 2;
  grid.origin[0] = x;
  grid.origin[1] = y;
  grid.spacing[0] = grid.spacing[1] = 0.05;
  GeneratedLattice out = Generate(p, grid);
  return std::norm(out.field.psi[0]);
}
} // namespace

TEST(VortexLattice, AbrikosovRatiosOfTheUnitCell)
{
  // Literature: beta_A = 1.159595 (triangular), 1.180341 (square); the peak ratios 1.4610 and
  // 1.6693 are quoted to 4 decimals, so they are checked to 1e-4.
  double beta, peak, raw;
  LLLCellAverages(Geometry(LatticeType::Triangular, 0.5), 64, beta, peak, raw);
  EXPECT_NEAR(beta, 1.159595, 2e-6);
  EXPECT_NEAR(peak, 1.4610, 1e-4);
  LLLCellAverages(Geometry(LatticeType::Square, 0.5), 64, beta, peak, raw);
  EXPECT_NEAR(beta, 1.180341, 2e-6);
  EXPECT_NEAR(peak, 1.6693, 1e-4);
  // beta_A depends on the lattice's shape only, not on b.
  LLLCellAverages(Geometry(LatticeType::Triangular, 0.13), 64, beta, peak, raw);
  EXPECT_NEAR(beta, 1.159595, 2e-6);
}

TEST(VortexLattice, GeneratedGridReproducesBetaAAndPeakRatio)
{
  // Whole unit cells, 48 points per side: the periodic trapezoid rule of a smooth periodic
  // function converges exponentially, and 48 is a multiple of 6 and 4, so the maxima (the
  // centroids of the vortex triangles, the centres of the squares) are grid points.
  struct Case
  {
    LatticeType type;
    double beta, peak;
  } cases[] = { { LatticeType::Triangular, 1.159595, 1.4610 }, { LatticeType::Square, 1.180341, 1.6693 } };
  for (const Case& c : cases)
  {
    for (double b : { 0.3, 0.5, 0.8 })
    {
      LatticeParameters p;
      p.type = c.type;
      p.b = b;
      const LatticeGeometry g = Geometry(c.type, b);
      GeneratedLattice out = Generate(p, CellGrid(g, 4, 3, 48, 48));
      double m2, m4, mx;
      FieldAverages(out.field, true, m2, m4, mx);
      EXPECT_NEAR(m4 / (m2 * m2), c.beta, 1e-4) << "b = " << b;
      EXPECT_NEAR(mx / m2, c.peak, 1e-4) << "b = " << b;
      // Normalisation: <|psi|^2> = (1 - b) / beta_A for kappa -> infinity.
      EXPECT_NEAR(m2, (1.0 - b) / c.beta, 1e-6 * (1.0 - b));
      EXPECT_NEAR(out.betaA, c.beta, 2e-6);
    }
  }
  // With kappa: <|psi|^2> = (1 - b) / ((1 - 1/(2 kappa^2)) beta_A).
  LatticeParameters p;
  p.b = 0.5;
  p.kappa = 2.0;
  GeneratedLattice out = Generate(p, CellGrid(Geometry(LatticeType::Triangular, 0.5), 2, 2, 48, 48));
  double m2, m4, mx;
  FieldAverages(out.field, true, m2, m4, mx);
  EXPECT_NEAR(m2, 0.5 / ((1.0 - 1.0 / 8.0) * 1.159595), 1e-5);
}

TEST(VortexLattice, ZerosAreWhereTheFormulaPutsThem)
{
  // Every listed vortex is a zero of psi, for regular, sheared, stretched and custom lattices,
  // anywhere in the plane (including far from the gauge origin); the density between vortices
  // is of order <|psi|^2>.
  struct Case
  {
    LatticeType type;
    double stretch, shear, L1, s;
  } cases[] = { { LatticeType::Triangular, 1, 0, 0, 0 }, { LatticeType::Square, 1, 0, 0, 0 },
    { LatticeType::Triangular, 1, 0.2, 0, 0 }, { LatticeType::Triangular, 1.3, 0, 0, 0 },
    { LatticeType::Custom, 1, 0, 3.1, 0.7 }, { LatticeType::Square, 0.8, -0.35, 0, 0 } };
  for (const Case& c : cases)
  {
    LatticeParameters p;
    p.type = c.type;
    p.b = 0.45;
    p.stretch = c.stretch;
    p.shear = c.shear;
    p.customL1 = c.L1;
    p.customS = c.s;
    p.anchor[0] = 1.7;
    p.anchor[1] = -2.3;
    Grid2D grid;
    grid.nx = grid.ny = 81;
    grid.spacing[0] = grid.spacing[1] = 0.5;
    grid.origin[0] = -5.0;
    grid.origin[1] = 3.0;
    GeneratedLattice out = Generate(p, grid);
    ASSERT_GT(out.truth.size(), 20u);
    const double mean = 0.55 / out.betaA;
    for (std::size_t k = 0; k < out.truth.size(); k += 7)
    {
      EXPECT_LT(DensityAt(p, out.truth[k].x, out.truth[k].y), 1e-20 * mean)
        << "vortex at " << out.truth[k].x << ", " << out.truth[k].y;
      // Half a nearest-neighbour distance away the density is of order the mean.
      const double a = out.geometry.NearestNeighbourDistance();
      EXPECT_GT(DensityAt(p, out.truth[k].x + 0.3 * a, out.truth[k].y), 0.05 * mean);
    }
  }
}

TEST(VortexLattice, VortexCountEqualsFluxCount)
{
  for (LatticeType type : { LatticeType::Triangular, LatticeType::Square })
  {
    for (double b : { 0.2, 0.5, 0.9 })
    {
      LatticeParameters p;
      p.type = type;
      p.b = b;
      const LatticeGeometry g = Geometry(type, b);
      const Grid2D grid = CellGrid(g, 5, 4, 12, 12);
      GeneratedLattice out = Generate(p, grid);
      const double area = (grid.nx - 1) * grid.spacing[0] * (grid.ny - 1) * grid.spacing[1];
      EXPECT_EQ(static_cast<double>(out.truth.size()), std::round(b * area / (2 * Pi)));
      EXPECT_EQ(out.truth.size(), 20u);
    }
  }
}

TEST(VortexLattice, LatticeConstant)
{
  // Triangular: a = sqrt(2 Phi0 / (sqrt(3) B)) = 1.0746 sqrt(Phi0 / B), Phi0 = 2 pi; the
  // smallest distance between the listed vortices.
  for (double b : { 0.1, 0.5 })
  {
    LatticeParameters p;
    p.b = b;
    const LatticeGeometry g = Geometry(LatticeType::Triangular, b);
    GeneratedLattice out = Generate(p, CellGrid(g, 4, 4, 8, 8));
    double nearest = 1e300;
    for (std::size_t i = 0; i < out.truth.size(); ++i)
      for (std::size_t j = i + 1; j < out.truth.size(); ++j)
        nearest = std::min(nearest, std::hypot(out.truth[i].x - out.truth[j].x, out.truth[i].y - out.truth[j].y));
    EXPECT_NEAR(nearest, 1.0746 * std::sqrt(2 * Pi / b), 1e-4 * nearest);
    EXPECT_NEAR(g.NearestNeighbourDistance(), std::sqrt(4 * Pi / (std::sqrt(3.0) * b)), 1e-12);
  }
  // Square: a = sqrt(2 pi / b).
  EXPECT_NEAR(Geometry(LatticeType::Square, 0.5).NearestNeighbourDistance(), std::sqrt(4 * Pi), 1e-12);
}

TEST(VortexLattice, ShearAndStretchGiveTheAffineImage)
{
  // Stretch lambda (x -> x/lambda, y -> lambda y) then shear gamma (y -> y + gamma x) of the
  // triangular basis (0, L1), (d, -s): the images must be lattice vectors of the result.
  const LatticeGeometry g0 = Geometry(LatticeType::Triangular, 0.5);
  const double lambda = 1.2, gamma = 0.15;
  const LatticeGeometry g = Geometry(LatticeType::Triangular, 0.5, lambda, gamma);
  auto map = [&](double x, double y, double& X, double& Y) {
    X = x / lambda;
    Y = lambda * y + gamma * x / lambda;
  };
  double X, Y;
  map(0.0, g0.L1, X, Y);
  EXPECT_NEAR(X, 0.0, 1e-12);
  EXPECT_NEAR(Y, g.L1, 1e-12);
  map(g0.d, -g0.s, X, Y);
  EXPECT_NEAR(X, g.d, 1e-12);
  EXPECT_NEAR(Y, -g.s, 1e-12);
  EXPECT_NEAR(g.CellArea(), g0.CellArea(), 1e-12);
}

TEST(VortexLattice, CoreProfilesAgainstTheExactSolution)
{
  // Exact kappa -> infinity core f(r) (the notes' table), with the stated maximal errors of the
  // approximations: Pade 0.0098, Clem (xi_v = sqrt 2) 0.060.
  const double r[] = { 0.5, 1, 1.5, 2, 3, 4, 6 };
  const double f[] = { 0.2828, 0.5201, 0.6921, 0.8050, 0.9175, 0.9595, 0.9847 };
  for (int k = 0; k < 7; ++k)
  {
    EXPECT_NEAR(CoreAmplitude(CoreProfile::Pade, r[k]), f[k], 0.0098 + 5e-5) << r[k];
    EXPECT_NEAR(CoreAmplitude(CoreProfile::Clem, r[k], std::sqrt(2.0)), f[k], 0.060 + 5e-5) << r[k];
  }
  // |psi|^2 = 1/2 at r = 1.555 (Pade within its error: 2 x 0.0098 x 0.71 in f^2).
  const double f2 = std::pow(CoreAmplitude(CoreProfile::Pade, 1.555), 2);
  EXPECT_NEAR(f2, 0.5, 0.014);
  EXPECT_EQ(CoreAmplitude(CoreProfile::Pade, 0.0), 0.0);
  EXPECT_NEAR(CoreAmplitude(CoreProfile::Pade, 1e4), 1.0, 1e-6);
}

TEST(VortexLattice, LowFieldCoresAndPhaseWinding)
{
  LatticeParameters p;
  p.model = LatticeModel::LowField;
  p.b = 0.05; // a = 12.0 xi
  const LatticeGeometry g = Geometry(LatticeType::Triangular, 0.05);
  GeneratedLattice out = Generate(p, CellGrid(g, 3, 3, 40, 40));
  ASSERT_EQ(out.truth.size(), 9u);
  // Far from the cores |psi| -> 1 (the product of the neighbours' tails); at a core it is 0.
  for (const TrueVortex& v : out.truth)
  {
    EXPECT_LT(DensityAt(p, v.x, v.y), 1e-20);
    // Near one core only, |psi| follows the Pade profile times the neighbours' tails (> 0.9).
    const double f = std::sqrt(DensityAt(p, v.x + 1.0, v.y));
    // The neighbours' tails: Pade's overshoot (below 4.5e-4 each past r = 9.8) and the deficit
    // of the next shells; together within 1%.
    EXPECT_NEAR(f / CoreAmplitude(CoreProfile::Pade, 1.0), 1.0, 0.01);
  }
  double overshoot = 0.0;
  for (double r = 0.0; r < 100.0; r += 0.01)
    overshoot = std::max(overshoot, CoreAmplitude(CoreProfile::Pade, r) - 1.0);
  EXPECT_LT(overshoot, 4.5e-4);
  EXPECT_LT(CoreAmplitude(CoreProfile::Pade, 9.7), 1.0);
  // Elliptical cores: ellipticity 2 along x: the own core's density at distance r along x
  // equals that at r/2 along y (r_e^2 = u^2/e + v^2 e); the neighbours' tails differ by
  // ~1e-5 between the two points. Without ellipticity the two differ threefold.
  const TrueVortex& v = out.truth[4];
  const double rx = DensityAt(p, v.x + 1.0, v.y), ry = DensityAt(p, v.x, v.y + 0.5);
  EXPECT_GT(rx / ry, 3.0);
  p.coreEllipticity = 2.0;
  const double fx = DensityAt(p, v.x + 1.0, v.y), fy = DensityAt(p, v.x, v.y + 0.5);
  EXPECT_NEAR(fx, fy, 1e-4 * fx);
  // The long axis along y now. A neighbour sits 12 xi away on the y axis, so the two points see
  // its tail differently: d(f^2)/dr ~ 2/r^3 ~ 1e-3 per xi there, hence 1e-3.
  p.coreAngle = 0.5 * Pi;
  EXPECT_NEAR(DensityAt(p, v.x, v.y + 1.0), DensityAt(p, v.x + 0.5, v.y), 1e-3 * fx);
}

TEST(VortexLattice, DisplacedVortexMovesExactly)
{
  for (LatticeModel model : { LatticeModel::LowestLandauLevel, LatticeModel::LowField })
  {
    LatticeParameters p;
    p.model = model;
    p.b = model == LatticeModel::LowField ? 0.05 : 0.5;
    const LatticeGeometry g = Geometry(LatticeType::Triangular, p.b);
    const Grid2D grid = CellGrid(g, 4, 4, 16, 16);
    GeneratedLattice reference = Generate(p, grid);
    p.displacement[0] = 0.3;
    p.displacement[1] = -0.2;
    p.displaceNearPoint = true; // so that DensityAt's small grids displace the same vortex
    p.displacedPoint[0] = 0.5 * (grid.X(0) + grid.X(grid.nx - 1));
    p.displacedPoint[1] = 0.5 * (grid.Y(0) + grid.Y(grid.ny - 1));
    GeneratedLattice moved = Generate(p, grid);
    ASSERT_EQ(moved.truth.size(), reference.truth.size());
    int changed = 0;
    for (std::size_t k = 0; k < moved.truth.size(); ++k)
    {
      const double dx = moved.truth[k].x - reference.truth[k].x, dy = moved.truth[k].y - reference.truth[k].y;
      if (dx != 0.0 || dy != 0.0)
      {
        ++changed;
        EXPECT_NEAR(dx, 0.3, 1e-12);
        EXPECT_NEAR(dy, -0.2, 1e-12);
        const double mean = model == LatticeModel::LowField ? 1.0 : moved.meanPsi2;
        EXPECT_LT(DensityAt(p, moved.truth[k].x, moved.truth[k].y), 1e-20 * mean);
        EXPECT_GT(DensityAt(p, reference.truth[k].x, reference.truth[k].y), 1e-3 * mean);
      }
      else
      {
        EXPECT_LT(DensityAt(p, moved.truth[k].x, moved.truth[k].y), 1e-20);
      }
    }
    EXPECT_EQ(changed, 1);
  }
}

TEST(VortexLattice, RandomDisplacementsAreSeededAndHaveTheirSigma)
{
  LatticeParameters p;
  p.b = 0.5;
  p.randomSigma = 0.2;
  p.seed = 42;
  const LatticeGeometry g = Geometry(LatticeType::Triangular, 0.5);
  GeneratedLattice a = Generate(p, CellGrid(g, 40, 40, 2, 2));
  GeneratedLattice b = Generate(p, CellGrid(g, 40, 40, 2, 2));
  ASSERT_EQ(a.truth.size(), b.truth.size());
  double sum2 = 0.0;
  for (std::size_t k = 0; k < a.truth.size(); ++k)
  {
    EXPECT_EQ(a.truth[k].dx, b.truth[k].dx);
    sum2 += a.truth[k].dx * a.truth[k].dx + a.truth[k].dy * a.truth[k].dy;
  }
  // About 3200 normal draws: the relative standard error of the rms is 1/sqrt(2 N) = 1.3%, so
  // 5% is a 4-sigma bound.
  const double rms = std::sqrt(sum2 / (2.0 * a.truth.size()));
  EXPECT_NEAR(rms, 0.2, 0.05 * 0.2);
  // Another seed moves them differently; the same vortex moves the same way on another grid.
  p.seed = 43;
  GeneratedLattice c = Generate(p, CellGrid(g, 40, 40, 2, 2));
  EXPECT_NE(c.truth[10].dx, a.truth[10].dx);
  p.seed = 42;
  GeneratedLattice small = Generate(p, CellGrid(g, 5, 5, 4, 4));
  int matched = 0;
  for (const TrueVortex& v : small.truth)
    for (const TrueVortex& w : a.truth)
      if (v.n == w.n && v.m == w.m)
      {
        EXPECT_EQ(v.dx, w.dx);
        ++matched;
      }
  EXPECT_GT(matched, 15);
}

TEST(VortexLattice, LLLCurrentIsHalfCurlOfDensity)
{
  // Near B_c2: J = (1/2) z x grad|psi|^2 exactly. Both sides here are central differences,
  // O(h^2): the discrepancy must fall by ~4 when h halves, and be small at the finer grid.
  double previous = 0.0;
  for (int px : { 16, 32 })
  {
    LatticeParameters p;
    p.b = 0.5;
    const LatticeGeometry g = Geometry(LatticeType::Triangular, 0.5);
    GeneratedLattice out = Generate(p, CellGrid(g, 3, 3, px, px));
    std::vector<double> jx, jy;
    Supercurrent(out.field, jx, jy);
    const Grid2D& grid = out.field.grid;
    double worst = 0.0, peak = 0.0;
    for (int j = 1; j + 1 < grid.ny; ++j)
      for (int i = 1; i + 1 < grid.nx; ++i)
      {
        auto rho = [&](int a, int c) { return std::norm(out.field.psi[grid.Index(a, c)]); };
        const double gx = (rho(i + 1, j) - rho(i - 1, j)) / (2 * grid.spacing[0]);
        const double gy = (rho(i, j + 1) - rho(i, j - 1)) / (2 * grid.spacing[1]);
        const std::size_t k = grid.Index(i, j);
        worst = std::max(worst, std::hypot(jx[k] + 0.5 * gy, jy[k] - 0.5 * gx));
        peak = std::max(peak, std::hypot(jx[k], jy[k]));
      }
    if (px == 32)
    {
      EXPECT_LT(worst, 0.01 * peak);
      EXPECT_NEAR(previous / worst, 4.0, 0.6); // second order
    }
    previous = worst;
  }
}

TEST(VortexLattice, BadParametersAreErrors)
{
  Grid2D grid;
  grid.nx = grid.ny = 16;
  grid.spacing[0] = grid.spacing[1] = 0.2;
  auto fails = [&](LatticeParameters p, const char* what) {
    GeneratedLattice out;
    std::string error;
    EXPECT_FALSE(GenerateLattice(p, grid, out, error)) << what;
    EXPECT_FALSE(error.empty()) << what;
  };
  LatticeParameters p;
  p.b = 0.0;
  fails(p, "b = 0");
  p.b = -1;
  fails(p, "b < 0");
  p.b = 1.0;
  fails(p, "b = 1 in the LLL");
  p.b = std::nan("");
  fails(p, "b NaN");
  p = LatticeParameters{};
  p.type = LatticeType::Custom;
  p.customL1 = 0.0;
  fails(p, "L1 = 0");
  p.customL1 = -2;
  fails(p, "L1 < 0");
  p = LatticeParameters{};
  p.stretch = 0.0;
  fails(p, "stretch 0");
  p.stretch = 1e-8;
  fails(p, "flat lattice");
  p = LatticeParameters{};
  p.kappa = 0.5;
  fails(p, "type I kappa");
  p = LatticeParameters{};
  p.model = LatticeModel::LowField;
  p.coreEllipticity = 0.0;
  fails(p, "ellipticity 0");
  p = LatticeParameters{};
  GeneratedLattice out;
  std::string error;
  Grid2D tiny;
  tiny.nx = 1;
  tiny.ny = 5;
  EXPECT_FALSE(GenerateLattice(p, tiny, out, error));
  // A coarse grid is a warning, not an error.
  Grid2D coarse = grid;
  coarse.spacing[0] = coarse.spacing[1] = 2.0;
  EXPECT_TRUE(GenerateLattice(p, coarse, out, error));
  EXPECT_FALSE(out.warnings.empty());
}

namespace
{
// The 6 x 6 triangular box of the notes (36 flux quanta) on a torus.
GeneratedLattice TorusLattice(double b, int px, int py)
{
  LatticeParameters p;
  p.b = b;
  const LatticeGeometry g = Geometry(LatticeType::Triangular, b);
  Grid2D torus;
  torus.nx = 6 * px;
  torus.ny = 6 * py;
  torus.spacing[0] = g.d / px;
  torus.spacing[1] = g.L1 / py;
  GeneratedLattice out;
  std::string error;
  EXPECT_TRUE(GeneratePeriodicLattice(p, torus, out, error)) << error;
  EXPECT_TRUE(out.warnings.empty()) << (out.warnings.empty() ? "" : out.warnings[0]);
  return out;
}
} // namespace

TEST(TDGL, PeriodicSeedIsALowestLandauLevelState)
{
  // The twisted links must make the seed an eigenfunction of -D^2 with eigenvalue b (the LLL)
  // up to the O(h^2) discretisation; a wrong twist leaves an O(1) residual at the seam.
  for (int px : { 12, 24 })
  {
    GeneratedLattice out = TorusLattice(0.5, px, px);
    ComplexField f = out.field;
    std::vector<Complex> scratch;
    const std::vector<Complex> before = f.psi;
    // One step with dt: (psi' - psi)/dt = D^2 psi + (1 - |psi|^2) psi.
    const double dt = 1e-3;
    TDGLStep(f, dt, scratch);
    double residual = 0.0, norm = 0.0;
    for (std::size_t k = 0; k < before.size(); ++k)
    {
      const Complex lap = (f.psi[k] - before[k]) / dt - (1.0 - std::norm(before[k])) * before[k];
      residual = std::max(residual, std::abs(lap + 0.5 * before[k]));
      norm = std::max(norm, std::abs(before[k]));
    }
    // At px = 24 (h ~ 0.14): the O(h^2) error of the discrete Laplacian, ~ h^2 b^2 / 12 x |psi|
    // scale, well below 1%.
    EXPECT_LT(residual, (px == 12 ? 0.02 : 0.006) * norm) << px;
  }
}

TEST(TDGL, StepIsGaugeInvariant)
{
  GeneratedLattice out = TorusLattice(0.5, 12, 12);
  ComplexField a = out.field;
  // Perturb so the step does real work (not only the LLL eigenvalue).
  for (std::size_t k = 0; k < a.psi.size(); ++k)
    a.psi[k] *= 1.0 + 0.1 * std::sin(0.37 * k);
  ComplexField b = a;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-Pi, Pi);
  std::vector<double> chi(b.psi.size());
  for (double& c : chi)
    c = angle(rng);
  GaugeTransform(b, chi);
  TDGLParameters tp;
  tp.steps = 200;
  TDGLReport ra, rb;
  std::string error;
  ASSERT_TRUE(RelaxTDGL(a, tp, ra, error)) << error;
  ASSERT_TRUE(RelaxTDGL(b, tp, rb, error)) << error;
  double d2 = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < a.psi.size(); ++k)
  {
    d2 = std::max(d2, std::fabs(std::norm(a.psi[k]) - std::norm(b.psi[k])));
    peak = std::max(peak, std::norm(a.psi[k]));
  }
  EXPECT_LT(d2, 1e-12 * peak);
  std::vector<double> jax, jay, jbx, jby;
  Supercurrent(a, jax, jay);
  Supercurrent(b, jbx, jby);
  double dj = 0.0, jpeak = 0.0;
  for (std::size_t k = 0; k < jax.size(); ++k)
  {
    dj = std::max(dj, std::hypot(jax[k] - jbx[k], jay[k] - jby[k]));
    jpeak = std::max(jpeak, std::hypot(jax[k], jay[k]));
  }
  EXPECT_LT(dj, 1e-11 * jpeak);
  std::vector<DetectedVortex> va, vb;
  DetectionReport da, db;
  ASSERT_TRUE(DetectVortices(a, va, da, error));
  ASSERT_TRUE(DetectVortices(b, vb, db, error));
  ASSERT_EQ(va.size(), vb.size());
  EXPECT_EQ(da.totalWinding, 36); // the flux count of the torus
  for (std::size_t k = 0; k < va.size(); ++k)
  {
    EXPECT_NEAR(va[k].x, vb[k].x, 1e-9);
    EXPECT_NEAR(va[k].y, vb[k].y, 1e-9);
    EXPECT_EQ(va[k].winding, vb[k].winding);
  }
  // Negative control: the untransformed links with the transformed psi give other currents.
  ComplexField c = b;
  c.ux = a.ux;
  c.uy = a.uy;
  std::vector<double> jcx, jcy;
  Supercurrent(c, jcx, jcy);
  double dc = 0.0;
  for (std::size_t k = 0; k < jcx.size(); ++k)
    dc = std::max(dc, std::hypot(jax[k] - jcx[k], jay[k] - jcy[k]));
  EXPECT_GT(dc, 0.1 * jpeak);
}

TEST(TDGL, StepIsClampedToTheStabilityLimit)
{
  GeneratedLattice out = TorusLattice(0.5, 8, 8);
  const double hx = out.field.grid.spacing[0], hy = out.field.grid.spacing[1];
  TDGLParameters tp;
  tp.steps = 400;
  tp.dt = 10.0 * hx * hy; // far above h^2/4
  TDGLReport report;
  std::string error;
  ASSERT_TRUE(RelaxTDGL(out.field, tp, report, error)) << error;
  EXPECT_TRUE(report.clamped);
  EXPECT_DOUBLE_EQ(report.dt, 1.0 / (2.0 / (hx * hx) + 2.0 / (hy * hy)));
  EXPECT_TRUE(std::isfinite(report.meanPsi2));
  EXPECT_LT(report.meanPsi2, 1.0);
  // Negative control: the unclamped explicit step at 4x the limit blows up.
  GeneratedLattice raw = TorusLattice(0.5, 8, 8);
  for (std::size_t k = 0; k < raw.field.psi.size(); ++k)
    raw.field.psi[k] *= 1.0 + 0.01 * std::sin(1.7 * k);
  std::vector<Complex> scratch;
  double change = 0.0;
  for (int s = 0; s < 400 && std::isfinite(change) && change < 1e10; ++s)
    change = TDGLStep(raw.field, 4.0 * report.dtLimit, scratch);
  EXPECT_FALSE(change < 1e10);
  // Invalid requests.
  tp.dt = -1.0;
  EXPECT_FALSE(RelaxTDGL(out.field, tp, report, error));
  tp.dt = 0.0;
  tp.steps = -3;
  EXPECT_FALSE(RelaxTDGL(out.field, tp, report, error));
}

TEST(TDGL, RelaxedDensityMatchesTheCheckedNumbers)
{
  // The notes' 6 x 6 triangular box: <|psi|^2> = 0.439 at b = 0.5 and 0.089 at b = 0.9 after
  // relaxation (kappa -> infinity), here at h ~ 0.2. The LLL seed starts at (1 - b)/beta_A =
  // 0.431 and 0.0862. Tolerance 0.005: the O(h^2) discretisation (halving h to 0.1 moved the
  // relaxed value by 0.0008 at b = 0.5 and 0.0023 at b = 0.9, measured once) plus the quoted
  // last digit.
  struct Case
  {
    double b, expected;
  } cases[] = { { 0.5, 0.439 }, { 0.9, 0.089 } };
  for (const Case& c : cases)
  {
    const LatticeGeometry g = Geometry(LatticeType::Triangular, c.b);
    const int px = static_cast<int>(std::ceil(g.d / 0.2));
    GeneratedLattice out = TorusLattice(c.b, px, static_cast<int>(std::ceil(g.L1 / 0.2)));
    TDGLParameters tp;
    tp.steps = static_cast<int>(std::ceil(60.0 / (0.9 * 0.25 * std::pow(g.d / px, 2))));
    TDGLReport report;
    std::string error;
    ASSERT_TRUE(RelaxTDGL(out.field, tp, report, error)) << error;
    EXPECT_NEAR(report.meanPsi2, c.expected, 0.005) << "b = " << c.b;
    EXPECT_LT(report.lastChange, 1e-4);
    // Still 36 vortices.
    std::vector<DetectedVortex> v;
    DetectionReport dr;
    ASSERT_TRUE(DetectVortices(out.field, v, dr, error));
    EXPECT_EQ(dr.totalWinding, 36);
    EXPECT_EQ(dr.antivortices, 0);
  }
}
