// Tests of Vortex Detection's steps on one plane (VortexPlaneDetection): the recorded gauge,
// psi from a density and a phase, detection by winding and by minima against the model
// lattices' exact zeros, unique bonds of a triangulation, the ROI disks and their nearest-vortex
// split, and the measured square lattice (bond lengths, symmetry angle, rays inside the data).
// No VTK.
#include "VortexPlaneDetection.h"

#include "SquareGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace sonicvolume::vortex;

namespace
{
const double Pi = 3.14159265358979323846;

// Largest distance from a true vortex at least one lattice constant inside the grid to the
// nearest detection, and the number of such vortices without a detection within 0.5 xi.
double WorstError(const GeneratedLattice& lattice, const std::vector<DetectedVortex>& found, int& unmatched)
{
  const Grid2D& g = lattice.field.grid;
  const double a = lattice.geometry.NearestNeighbourDistance();
  double worst = 0.0;
  unmatched = 0;
  for (const TrueVortex& t : lattice.truth)
  {
    if (t.x < g.X(0) + a || t.x > g.X(g.nx - 1) - a || t.y < g.Y(0) + a || t.y > g.Y(g.ny - 1) - a)
      continue;
    double best = 1e300;
    for (const DetectedVortex& v : found)
      best = std::min(best, std::hypot(v.x - t.x, v.y - t.y));
    if (best > 0.5)
      ++unmatched;
    else
      worst = std::max(worst, best);
  }
  return worst;
}
} // namespace

TEST(PlaneDetection, RecordedGauge)
{
  const Gauge landau = RecordedGauge(1.0, 0.5, 0.25, -0.75);
  EXPECT_EQ(landau.type, GaugeType::Landau);
  EXPECT_EQ(landau.b, 0.5);
  EXPECT_EQ(landau.x0, 0.25);
  EXPECT_EQ(landau.y0, -0.75);
  EXPECT_EQ(RecordedGauge(2.0, 0.5, 0.0, 0.0).type, GaugeType::Symmetric);
  // Unknown types (and no record, 0) mean plain phase differences.
  EXPECT_EQ(RecordedGauge(0.0, 0.5, 0.0, 0.0).type, GaugeType::None);
  EXPECT_EQ(RecordedGauge(3.0, 0.5, 0.0, 0.0).type, GaugeType::None);
  EXPECT_EQ(RecordedGauge(-1.0, 0.5, 0.0, 0.0).type, GaugeType::None);
}

TEST(PlaneDetection, PsiFromDensityAndPhase)
{
  OrderParameterPlane plane;
  plane.grid = SquareGrid(2, 1.0, 0.0, 0.0);
  plane.density = { 4.0, -1.0, 0.25, 9.0 };
  plane.phase = { Pi / 3.0, 1.0, -Pi / 2.0, std::numeric_limits<double>::quiet_NaN() };
  const std::vector<double> squared = SquaredDensity(plane);
  EXPECT_EQ(squared, plane.density);
  ComplexField field;
  ComplexFieldOf(plane, field);
  ASSERT_EQ(field.psi.size(), 4u);
  EXPECT_NEAR(field.psi[0].real(), 2.0 * 0.5, 1e-15);
  EXPECT_NEAR(field.psi[0].imag(), 2.0 * std::sqrt(3.0) / 2.0, 1e-15);
  EXPECT_EQ(field.psi[1], Complex(0.0, 0.0)); // a negative |psi|^2 has no amplitude
  EXPECT_NEAR(field.psi[2].real(), 0.0, 1e-16);
  EXPECT_NEAR(field.psi[2].imag(), -0.5, 1e-15);
  EXPECT_EQ(field.psi[3], Complex(0.0, 0.0)); // non-finite -> 0

  // A density of |psi|: squared for the minima, used as the amplitude for psi.
  plane.densityIsSquared = false;
  plane.density = { 2.0, -3.0, 0.5, 1.0 };
  EXPECT_EQ(SquaredDensity(plane), (std::vector<double>{ 4.0, 9.0, 0.25, 1.0 }));
  ComplexFieldOf(plane, field);
  EXPECT_NEAR(std::abs(field.psi[0]), 2.0, 1e-15);
  EXPECT_NEAR(std::arg(field.psi[0]), Pi / 3.0, 1e-15);
  EXPECT_NEAR(field.psi[1].real(), -3.0 * std::cos(1.0), 1e-15);

  // psi as given, non-finite values zeroed.
  plane.psi = { Complex(1.0, 2.0), Complex(std::numeric_limits<double>::infinity(), 0.0),
    Complex(-0.5, 0.25), Complex(0.0, std::numeric_limits<double>::quiet_NaN()) };
  ComplexFieldOf(plane, field);
  EXPECT_EQ(field.psi[0], Complex(1.0, 2.0));
  EXPECT_EQ(field.psi[1], Complex(0.0, 0.0));
  EXPECT_EQ(field.psi[2], Complex(-0.5, 0.25));
  EXPECT_EQ(field.psi[3], Complex(0.0, 0.0));
  EXPECT_TRUE(field.ux.empty());
}

TEST(PlaneDetection, WindingAndMinimaFindTheModelZeros)
{
  // LLL triangular lattice at b = 0.5, h = 0.2 xi: the zeros are known exactly.
  LatticeParameters p;
  p.b = 0.5;
  p.anchor[0] = 0.31;
  p.anchor[1] = -0.17;
  const Grid2D grid = SquareGrid(121, 0.2, -12.0, -12.0);
  GeneratedLattice lattice;
  std::string error;
  ASSERT_TRUE(GenerateLattice(p, grid, lattice, error)) << error;
  ASSERT_GT(lattice.truth.size(), 20u);

  // Density and phase in the recorded gauge: every vortex winds once.
  OrderParameterPlane plane;
  plane.grid = grid;
  for (const Complex& v : lattice.field.psi)
  {
    plane.density.push_back(std::norm(v));
    plane.phase.push_back(std::arg(v));
  }
  ASSERT_TRUE(plane.HasPhase());
  const Gauge gauge = lattice.gauge;
  PlaneDetection byPhase;
  ASSERT_TRUE(DetectInPlane(plane, gauge, 0.25, byPhase, error)) << error;
  EXPECT_FALSE(byPhase.fromMinima);
  EXPECT_FALSE(byPhase.report.aborted);
  int unmatched = 0;
  EXPECT_LT(WorstError(lattice, byPhase.vortices, unmatched), 0.05);
  EXPECT_EQ(unmatched, 0);
  for (const DetectedVortex& v : byPhase.vortices)
    EXPECT_EQ(v.winding, 1);

  // psi as (Re, Im): the same vortices to round-off.
  OrderParameterPlane complexPlane;
  complexPlane.grid = grid;
  complexPlane.psi = lattice.field.psi;
  PlaneDetection byPsi;
  ASSERT_TRUE(DetectInPlane(complexPlane, gauge, 0.25, byPsi, error)) << error;
  ASSERT_EQ(byPsi.vortices.size(), byPhase.vortices.size());
  for (std::size_t k = 0; k < byPsi.vortices.size(); ++k)
  {
    EXPECT_NEAR(byPsi.vortices[k].x, byPhase.vortices[k].x, 1e-9);
    EXPECT_NEAR(byPsi.vortices[k].y, byPhase.vortices[k].y, 1e-9);
  }
  EXPECT_EQ(byPsi.report.totalWinding, byPhase.report.totalWinding);

  EXPECT_EQ(byPhase.report.totalWinding, static_cast<int>(byPhase.vortices.size()));

  // The density alone: minima, winding 0, the same cores.
  plane.phase.clear();
  ASSERT_FALSE(plane.HasPhase());
  PlaneDetection byMinima;
  ASSERT_TRUE(DetectInPlane(plane, gauge, 0.25, byMinima, error)) << error;
  EXPECT_TRUE(byMinima.fromMinima);
  EXPECT_TRUE(byMinima.report.fromMinima);
  EXPECT_LT(WorstError(lattice, byMinima.vortices, unmatched), 0.05);
  EXPECT_EQ(unmatched, 0);
  for (const DetectedVortex& v : byMinima.vortices)
    EXPECT_EQ(v.winding, 0);

  // Inconsistent sizes are errors, not crashes.
  plane.density.resize(3);
  EXPECT_FALSE(DetectInPlane(plane, gauge, 0.25, byMinima, error));
  EXPECT_FALSE(error.empty());
}

TEST(PlaneDetection, UniqueBondsOfATriangulation)
{
  // A square split along its diagonal 0-2: four sides and the diagonal, once each.
  const std::vector<Bond> bonds = UniqueBonds({ { 0, 1, 2 }, { 2, 3, 0 } });
  const std::vector<std::pair<int, int>> expected = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 2, 3 } };
  ASSERT_EQ(bonds.size(), expected.size());
  for (std::size_t k = 0; k < bonds.size(); ++k)
  {
    EXPECT_EQ(bonds[k].a, expected[k].first);
    EXPECT_EQ(bonds[k].b, expected[k].second);
  }
  const std::vector<Bond> degenerate = UniqueBonds({ { 4, 4, 1 } });
  ASSERT_EQ(degenerate.size(), 1u);
  EXPECT_EQ(degenerate[0].a, 1);
  EXPECT_EQ(degenerate[0].b, 4);
  EXPECT_TRUE(UniqueBonds({}).empty());
}

TEST(PlaneDetection, RegionsOfInterestAreDisksSplitByTheNearestVortex)
{
  // h = 0.1, radius 0.25 = 2.5 h: the lattice points with di^2 + dj^2 <= 6.25 are
  // 5 (di = 0) + 2 x 5 (|di| = 1) + 2 x 3 (|di| = 2) = 21; none lies on the circle.
  const Grid2D grid = SquareGrid(21, 0.1, 0.0, 0.0);
  std::vector<DetectedVortex> one(1);
  one[0].x = 1.0;
  one[0].y = 1.0;
  std::vector<unsigned char> roi;
  std::vector<int> id;
  RegionsOfInterest(grid, one, 0.25, roi, id);
  ASSERT_EQ(roi.size(), grid.Size());
  ASSERT_EQ(id.size(), grid.Size());
  int inside = 0;
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i)
    {
      const bool in = (i - 10) * (i - 10) + (j - 10) * (j - 10) <= 6;
      EXPECT_EQ(roi[grid.Index(i, j)], in ? 1 : 0) << i << ", " << j;
      EXPECT_EQ(id[grid.Index(i, j)], in ? 0 : -1);
      inside += roi[grid.Index(i, j)];
    }
  EXPECT_EQ(inside, 21);

  // Two overlapping disks about x = 0.5 and 0.8: split at the bisector x = 0.65.
  std::vector<DetectedVortex> two(2);
  two[0].x = 0.5;
  two[1].x = 0.8;
  two[0].y = two[1].y = 1.0;
  RegionsOfInterest(grid, two, 0.25, roi, id);
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i)
    {
      const std::size_t k = grid.Index(i, j);
      const int d0 = (i - 5) * (i - 5) + (j - 10) * (j - 10), d1 = (i - 8) * (i - 8) + (j - 10) * (j - 10);
      const int expected = d0 <= 6 && (i <= 6 || d1 > 6) ? 0 : (d1 <= 6 ? 1 : -1);
      EXPECT_EQ(id[k], expected) << i << ", " << j;
      EXPECT_EQ(roi[k], expected >= 0 ? 1 : 0);
    }

  // No radius, no ROI; a disk over the edge is clipped to the grid.
  RegionsOfInterest(grid, one, 0.0, roi, id);
  for (std::size_t k = 0; k < roi.size(); ++k)
  {
    EXPECT_EQ(roi[k], 0);
    EXPECT_EQ(id[k], -1);
  }
  one[0].x = one[0].y = 0.0;
  RegionsOfInterest(grid, one, 0.25, roi, id);
  int corner = 0;
  for (unsigned char r : roi)
    corner += r;
  EXPECT_EQ(corner, 8); // the quarter disk di, dj >= 0: 3 (di = 0) + 3 (di = 1) + 2 (di = 2)
}

TEST(PlaneDetection, MeasuredSquareLattice)
{
  // Vortices on a square lattice of constant a = 2 inside [0, 16]^2, bonds to the four nearest.
  const double a = 2.0;
  const Grid2D grid = SquareGrid(81, 0.2, 0.0, 0.0);
  std::vector<DetectedVortex> vortices;
  for (int m = 1; m <= 7; ++m)
    for (int n = 1; n <= 7; ++n)
    {
      DetectedVortex v;
      v.x = n * a;
      v.y = m * a;
      v.winding = 1;
      vortices.push_back(v);
    }
  const std::vector<Bond> bonds = BondsWithin(vortices, 1.1 * a);
  ASSERT_EQ(bonds.size(), 2u * 7u * 6u);
  double bounds[4];
  GridBounds(grid, bounds);
  EXPECT_EQ(bounds[0], 0.0);
  EXPECT_NEAR(bounds[1], 16.0, 1e-12);
  EXPECT_EQ(bounds[2], 0.0);
  EXPECT_NEAR(bounds[3], 16.0, 1e-12);

  LatticeMeasureSettings settings;
  settings.roiRadius = 0.35;
  MeasuredLattice measured;
  MeasureDetectedLattice(grid, vortices, bonds, settings, measured);
  ASSERT_EQ(measured.bondLengths.size(), bonds.size());
  for (double length : measured.bondLengths)
    EXPECT_NEAR(length, a, 1e-12);
  EXPECT_NEAR(measured.analysis.medianNearestDistance, a, 1e-12);
  EXPECT_NEAR(measured.analysis.symmetryAngle, Pi / 2.0, 1e-12);
  // ROI: radius 0.35 a = 0.7 = 3.5 h around each of the 49 vortices (grid points): the lattice
  // points with di^2 + dj^2 <= 12.25, 37 per vortex, disjoint.
  int inside = 0;
  for (unsigned char r : measured.roi)
    inside += r;
  EXPECT_EQ(inside, 49 * 37);
  EXPECT_EQ(measured.roiVortex[grid.Index(10, 10)], 0);  // (2, 2)
  EXPECT_EQ(measured.roiVortex[grid.Index(20, 10)], 1);  // (4, 2)
  EXPECT_EQ(measured.roiVortex[grid.Index(15, 10)], -1); // midway
  // Ray pairs: rotated by 90 degrees about an interior vortex, both inside the data.
  ASSERT_FALSE(measured.pairs.empty());
  for (const RayPair& pair : measured.pairs)
  {
    EXPECT_NEAR(pair.angle, Pi / 2.0, 1e-12);
    for (const ScanRay* ray : { &pair.a, &pair.b })
      for (const double* q : { ray->p1, ray->p2 })
      {
        EXPECT_GE(q[0], bounds[0] - 1e-9);
        EXPECT_LE(q[0], bounds[1] + 1e-9);
        EXPECT_GE(q[1], bounds[2] - 1e-9);
        EXPECT_LE(q[1], bounds[3] + 1e-9);
      }
    const double la = std::hypot(pair.a.p2[0] - pair.a.p1[0], pair.a.p2[1] - pair.a.p1[1]);
    const double lb = std::hypot(pair.b.p2[0] - pair.b.p1[0], pair.b.p2[1] - pair.b.p1[1]);
    EXPECT_NEAR(la, (1.0 + 2.0 * settings.guidance.extension) * a, 1e-9); // along the bond
    EXPECT_NEAR(lb, la, 1e-9);
  }
}
