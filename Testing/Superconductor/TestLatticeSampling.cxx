// Tests of the Vortex Lattice source's steps (LatticeSampling): the grid of whole unit cells
// against the closed-form lattice (L1 = sqrt(4 pi / (sqrt 3 b)), d = 2 pi / (b L1)), the limits,
// the flux count of whole cells, the torus choice, and the closed grid sampled from a torus
// against the analytic LLL field (quasi-periodic: the closing column is the twisted first one).
// No VTK.
#include "LatticeSampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace sonicvolume::vortex;

namespace
{
const double Pi = 3.14159265358979323846;
}

TEST(LatticeSampling, WholeUnitCellsOfATriangularLattice)
{
  LatticeGridRequest request;
  request.b = 0.5;
  request.unitCells[0] = 3;
  request.unitCells[1] = 5;
  request.pointsPerCell[0] = 16;
  request.pointsPerCell[1] = 20;
  int dims[2];
  double spacing[2];
  std::string error;
  ASSERT_TRUE(PlanLatticeGrid(request, dims, spacing, error)) << error;
  EXPECT_EQ(dims[0], 3 * 16 + 1);
  EXPECT_EQ(dims[1], 5 * 20 + 1);
  const double L1 = std::sqrt(4.0 * Pi / (std::sqrt(3.0) * 0.5));
  const double d = 2.0 * Pi / (0.5 * L1);
  EXPECT_NEAR(spacing[0], d / 16.0, 1e-12 * d);
  EXPECT_NEAR(spacing[1], L1 / 20.0, 1e-12 * L1);

  // Whole cells hold one flux quantum each.
  Grid2D grid;
  grid.nx = dims[0];
  grid.ny = dims[1];
  grid.spacing[0] = spacing[0];
  grid.spacing[1] = spacing[1];
  EXPECT_NEAR(FluxQuanta(grid, 0.5), 15.0, 1e-9);

  // A stretch lambda: L1' = lambda L1, d' = d / lambda.
  request.stretch = 1.5;
  ASSERT_TRUE(PlanLatticeGrid(request, dims, spacing, error)) << error;
  EXPECT_NEAR(spacing[0], d / 1.5 / 16.0, 1e-12 * d);
  EXPECT_NEAR(spacing[1], 1.5 * L1 / 20.0, 1e-12 * L1);
}

TEST(LatticeSampling, GivenGridAndLimits)
{
  LatticeGridRequest request;
  request.fitToUnitCells = false;
  request.dimensions[0] = 40;
  request.dimensions[1] = 30;
  request.spacing[0] = 0.25;
  request.spacing[1] = 0.5;
  int dims[2];
  double spacing[2];
  std::string error;
  ASSERT_TRUE(PlanLatticeGrid(request, dims, spacing, error)) << error;
  EXPECT_EQ(dims[0], 40);
  EXPECT_EQ(dims[1], 30);
  EXPECT_EQ(spacing[0], 0.25);
  EXPECT_EQ(spacing[1], 0.5);
  Grid2D grid;
  grid.nx = 40;
  grid.ny = 30;
  grid.spacing[0] = 0.25;
  grid.spacing[1] = 0.5;
  EXPECT_NEAR(FluxQuanta(grid, 0.5), 0.5 * 39 * 0.25 * 29 * 0.5 / (2.0 * Pi), 1e-12);

  request.dimensions[0] = 1;
  EXPECT_FALSE(PlanLatticeGrid(request, dims, spacing, error));
  EXPECT_NE(error.find("Dimensions must be at least 2 x 2"), std::string::npos) << error;
  request.dimensions[0] = 40;
  request.spacing[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(PlanLatticeGrid(request, dims, spacing, error));
  request.spacing[1] = 0.5;
  request.dimensions[0] = request.dimensions[1] = 8192; // 64 Mi points exactly: allowed
  EXPECT_TRUE(PlanLatticeGrid(request, dims, spacing, error)) << error;
  request.layers = 2; // 128 Mi
  EXPECT_FALSE(PlanLatticeGrid(request, dims, spacing, error));
  EXPECT_EQ(error, "the grid is larger than the limit of 64 Mi points");

  request.fitToUnitCells = true;
  request.layers = 1;
  request.unitCells[0] = 0;
  EXPECT_FALSE(PlanLatticeGrid(request, dims, spacing, error));
  EXPECT_EQ(error, "UnitCells must be at least 1 x 1 and PointsPerCell at least 2 x 2; got 0 x 6 and 24 x 24");
  request.unitCells[0] = 512;
  request.unitCells[1] = 512;
  request.pointsPerCell[0] = request.pointsPerCell[1] = 16; // 8193 x 8193 > 64 Mi
  EXPECT_FALSE(PlanLatticeGrid(request, dims, spacing, error));
  EXPECT_EQ(error, "8193 x 8193 x 1 points is more than the limit of 64 Mi points");
  request.unitCells[0] = request.unitCells[1] = 2;
  request.b = 0.0; // no lattice
  EXPECT_FALSE(PlanLatticeGrid(request, dims, spacing, error));
}

TEST(LatticeSampling, SmallRecords)
{
  const double spacing[2] = { 0.2, 0.4 };
  EXPECT_NEAR(LayerSpacingOf(0.0, spacing), 0.3, 1e-15);
  EXPECT_NEAR(LayerSpacingOf(-1.0, spacing), 0.3, 1e-15);
  EXPECT_EQ(LayerSpacingOf(0.7, spacing), 0.7);
  EXPECT_STREQ(ModelName(LatticeModel::LowestLandauLevel, CoreProfile::Clem), "LowestLandauLevel");
  EXPECT_STREQ(ModelName(LatticeModel::LowField, CoreProfile::Pade), "LowField/Pade");
  EXPECT_STREQ(ModelName(LatticeModel::LowField, CoreProfile::Clem), "LowField/Clem");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(CountNonFinite({ Complex(1, 2), Complex(inf, 0), Complex(0, std::nan("")), Complex(1e200, 1e200) }), 3u);

  LatticeParameters p;
  EXPECT_TRUE(RelaxesOnTorus(p, 10, true, true));
  EXPECT_FALSE(RelaxesOnTorus(p, 0, true, true));
  EXPECT_FALSE(RelaxesOnTorus(p, 10, false, true));
  EXPECT_FALSE(RelaxesOnTorus(p, 10, true, false));
  p.model = LatticeModel::LowField;
  EXPECT_FALSE(RelaxesOnTorus(p, 10, true, true));
}

TEST(LatticeSampling, ClosedGridFromATorusIsTheAnalyticField)
{
  // 2 x 2 unit cells of the LLL triangular lattice with the closing row and column.
  LatticeGridRequest request;
  request.unitCells[0] = request.unitCells[1] = 2;
  request.pointsPerCell[0] = request.pointsPerCell[1] = 12;
  int dims[2];
  double spacing[2];
  std::string error;
  ASSERT_TRUE(PlanLatticeGrid(request, dims, spacing, error)) << error;
  Grid2D grid;
  grid.nx = dims[0];
  grid.ny = dims[1];
  grid.spacing[0] = spacing[0];
  grid.spacing[1] = spacing[1];
  LatticeParameters p;
  p.b = request.b;

  GeneratedLattice open, torus;
  ASSERT_TRUE(GenerateSeed(p, grid, false, open, error)) << error;
  ASSERT_TRUE(GenerateSeed(p, grid, true, torus, error)) << error;
  EXPECT_EQ(open.field.grid.nx, grid.nx);
  EXPECT_EQ(torus.field.grid.nx, grid.nx - 1);
  EXPECT_EQ(torus.field.grid.ny, grid.ny - 1);
  EXPECT_TRUE(torus.field.periodic);
  const std::vector<Complex> analytic = open.field.psi;
  std::vector<double> jx, jy;
  Supercurrent(open.field, jx, jy);

  LatticePlane fromOpen;
  SampleOnClosedGrid(open, grid, false, fromOpen);
  EXPECT_EQ(fromOpen.psi, analytic); // moved, unchanged
  EXPECT_EQ(fromOpen.jx, jx);
  EXPECT_EQ(fromOpen.jy, jy);

  LatticePlane fromTorus;
  SampleOnClosedGrid(torus, grid, true, fromTorus);
  ASSERT_EQ(fromTorus.psi.size(), grid.Size());
  ASSERT_EQ(fromTorus.jx.size(), grid.Size());
  double peak = 0.0;
  for (const Complex& v : analytic)
    peak = std::max(peak, std::abs(v));
  // The quasi-periodic analytic field, closing row and column included (the twist).
  double worst = 0.0;
  for (std::size_t k = 0; k < analytic.size(); ++k)
    worst = std::max(worst, std::abs(fromTorus.psi[k] - analytic[k]));
  EXPECT_LT(worst, 1e-9 * peak);
  // The current is gauge-invariant and periodic: the closing column repeats column 0.
  for (int j = 0; j < grid.ny; ++j)
  {
    EXPECT_EQ(fromTorus.jx[grid.Index(grid.nx - 1, j)], fromTorus.jx[grid.Index(0, j)]);
    EXPECT_EQ(fromTorus.jy[grid.Index(grid.nx - 1, j)], fromTorus.jy[grid.Index(0, j)]);
  }
  EXPECT_EQ(CountNonFinite(fromTorus.psi), 0u);
}
