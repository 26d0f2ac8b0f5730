// Core tests of the exact march over cells (TraceMarch.h) on whole meshes, against closed
// forms: a linear field f = a.x + b.y + c.z + e is reproduced exactly by linear (tetrahedra)
// and iso-parametric (hexahedra) interpolation, so the boundaries of its modal areas are where
// the ray meets the threshold planes. Rays: the issue's ray along x, oblique ones, one along
// grid faces, one through grid vertices (along edges shared by six tetrahedra). Cell data:
// boundaries on the cells' faces. Rectilinear grids (GridTraces), and the combination of
// pieces with priorities (AMR levels) and gaps. Negative controls: the old fixed step of 0.1
// world units marched through the same cells misses boundaries or errs by far more than 1e-9.
// Plain C++17 and GoogleTest; no VTK.
#include "TraceMarch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{
ScaleMapping MakeMapping(double lo, double hi, OutsideRange outside = OutsideRange::Tonic)
{
  MappingParameters p;
  p.scale = Scale::Major;
  p.octaves = 2;
  p.rangeMin = lo;
  p.rangeMax = hi;
  p.outside = outside;
  p.tonicKey = 60;
  ScaleMapping m;
  std::string error;
  EXPECT_TRUE(m.Configure(p, error)) << error;
  return m;
}

struct Linear
{
  double a[3];
  double e;
  double operator()(const double* x) const { return a[0] * x[0] + a[1] * x[1] + a[2] * x[2] + e; }
};

// A structured mesh of the unit cube, N cells per side, points (i, j, k) / N, interior
// points moved by up to `perturb` cells. Tetrahedra: each cube split into the six of the Kuhn
// triangulation (all along its main diagonal; conforming across cubes). Hexahedra: VTK order.
struct Mesh
{
  int n = 4;
  std::vector<std::array<double, 3>> points;
  std::vector<CellNodes> cells;
};

// A rotation about the axis (1, 2, 3) by 0.7 rad (Rodrigues): rotated meshes put faces and
// edges at directions no coordinate represents exactly, so a ray along a face meets it to
// rounding only.
void Rotate(const double p[3], double q[3])
{
  const double k[3] = { 1.0 / std::sqrt(14.0), 2.0 / std::sqrt(14.0), 3.0 / std::sqrt(14.0) };
  const double c = std::cos(0.7), s = std::sin(0.7);
  const double kp = k[0] * p[0] + k[1] * p[1] + k[2] * p[2];
  const double kxp[3] = { k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0] };
  for (int a = 0; a < 3; ++a)
  {
    q[a] = p[a] * c + kxp[a] * s + k[a] * kp * (1.0 - c);
  }
}

Mesh MakeMesh(int n, double perturb, bool tetrahedra, const Linear& f, unsigned seed = 1,
  bool rotated = false)
{
  Mesh mesh;
  mesh.n = n;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto id = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= n; ++k)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        std::array<double, 3> p = { double(i) / n, double(j) / n, double(k) / n };
        const bool interior = i > 0 && i < n && j > 0 && j < n && k > 0 && k < n;
        for (int a = 0; a < 3 && interior; ++a)
        {
          p[a] += perturb / n * u(rng);
        }
        mesh.points.push_back(p);
      }
    }
  }
  static const int hexOrder[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 },
    { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  static const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
    { 2, 0, 1 }, { 2, 1, 0 } };
  auto node = [&](CellNodes& cell, int slot, int pointId) {
    for (int a = 0; a < 3; ++a)
    {
      cell.x[slot][a] = mesh.points[pointId][a];
    }
    cell.values[slot] = f(cell.x[slot]);
    if (rotated)
    {
      const double p[3] = { cell.x[slot][0], cell.x[slot][1], cell.x[slot][2] };
      Rotate(p, cell.x[slot]);
    }
  };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        if (!tetrahedra)
        {
          CellNodes hex;
          hex.shape = CellShape::Hexahedron;
          for (int c = 0; c < 8; ++c)
          {
            node(hex, c, id(i + hexOrder[c][0], j + hexOrder[c][1], k + hexOrder[c][2]));
          }
          mesh.cells.push_back(hex);
          continue;
        }
        for (const auto& perm : permutations)
        {
          CellNodes tet;
          tet.shape = CellShape::Tetra;
          int c[3] = { i, j, k };
          node(tet, 0, id(c[0], c[1], c[2]));
          for (int s = 0; s < 3; ++s)
          {
            ++c[perm[s]];
            node(tet, s + 1, id(c[0], c[1], c[2]));
          }
          mesh.cells.push_back(tet);
        }
      }
    }
  }
  return mesh;
}

TraceSet TraceMesh(const Mesh& mesh, const double p1[3], const double p2[3])
{
  TraceSet set;
  const RayLine line = MakeRayLine(p1, p2);
  for (std::size_t c = 0; c < mesh.cells.size(); ++c)
  {
    TraceCell(mesh.cells[c], line, static_cast<std::int64_t>(c), set);
  }
  return set;
}

double Length(const double p1[3], const double p2[3])
{
  return std::hypot(p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]);
}

// The exact march's areas of the ray (the gaps filled as the filters fill them).
std::vector<ModalArea> ExactAreas(TraceSet& set, const ScaleMapping& mapping, double length,
  double& entry, double& exit)
{
  TraceMarchReport report;
  std::vector<CoveredAreas> pieces(1);
  pieces[0] = MarchTraces(set, mapping, 0.0, length, 1e-12 * length, report);
  std::vector<ModalArea> areas;
  CombineCoverage(pieces, mapping.Map(std::nan("")), 1e-12 * length, areas, entry, exit);
  return areas;
}

// The closed-form boundaries of the linear field along p1 -> p2 within [entry, exit].
std::vector<double> ExpectedBoundaries(const Linear& f, const ScaleMapping& mapping,
  const double p1[3], const double p2[3], double entry, double exit)
{
  const double length = Length(p1, p2);
  double u[3];
  for (int a = 0; a < 3; ++a)
  {
    u[a] = (p2[a] - p1[a]) / length;
  }
  const double at0 = f(p1);
  const double slope = f.a[0] * u[0] + f.a[1] * u[1] + f.a[2] * u[2];
  std::vector<double> boundaries;
  for (int n = 1; n < mapping.NumberOfDegrees(); ++n)
  {
    const double d = (mapping.Threshold(n) - at0) / slope;
    if (d > entry + 1e-9 && d < exit - 1e-9)
    {
      boundaries.push_back(d);
    }
  }
  std::sort(boundaries.begin(), boundaries.end());
  return boundaries;
}

// The largest error of the area boundaries against the expected ones, or infinity when their
// numbers differ (notes lost or added).
double BoundaryError(const std::vector<ModalArea>& areas, const std::vector<double>& expected)
{
  if (areas.size() != expected.size() + 1)
  {
    return INFINITY;
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    worst = std::max(worst, std::fabs(areas[i + 1].start - expected[i]));
  }
  return worst;
}

// The old fixed step through the same cells: samples every `step` from the entry.
std::vector<ModalArea> FixedStepAreas(const TraceSet& set, const ScaleMapping& mapping,
  double entry, double exit, double step)
{
  MarchReport report;
  std::string error;
  auto sample = [&set](double d) {
    double v = std::nan("");
    SampleTraces(set, d, v);
    return v;
  };
  return MarchFixedStep(sample, mapping, entry, exit, step, 1 << 24, report, error);
}

struct Ray
{
  const char* name;
  double p1[3];
  double p2[3];
  bool onGridLines; // along faces or through vertices of the unperturbed mesh
};
} // namespace

TEST(TraceMarch, LinearFieldBoundariesAreExactOnTetrahedraAndCurvilinearHexahedra)
{
  const Linear f{ { 0.8, 0.35, -0.2 }, 0.1 };
  const ScaleMapping mapping = MakeMapping(-0.2, 1.25);
  const Ray rays[] = {
    { "along x (the issue's ray)", { -0.5, 0.37, 0.61 }, { 1.5, 0.37, 0.61 }, false },
    { "oblique", { -0.3, -0.2, 1.2 }, { 1.3, 1.1, -0.1 }, false },
    { "along a grid face y = 0.5", { -0.5, 0.5, 0.3 }, { 1.5, 0.5, 0.7 }, true },
    { "through the grid vertices (main diagonal)", { -0.25, -0.25, -0.25 }, { 1.25, 1.25, 1.25 }, true },
  };
  for (int tetrahedra = 1; tetrahedra >= 0; --tetrahedra)
  {
    for (int variant = 0; variant < 3; ++variant) // plain, perturbed, rotated
    {
      const double perturb = variant == 1 ? 0.25 : 0.0;
      const bool rotated = variant == 2;
      const Mesh mesh = MakeMesh(6, perturb, tetrahedra, f, 1, rotated);
      for (const Ray& ray : rays)
      {
        if (perturb > 0.0 && ray.onGridLines)
        {
          continue; // faces and vertices move off the ray when perturbed
        }
        double q1[3], q2[3];
        std::copy(ray.p1, ray.p1 + 3, q1);
        std::copy(ray.p2, ray.p2 + 3, q2);
        if (rotated)
        {
          Rotate(ray.p1, q1);
          Rotate(ray.p2, q2);
        }
        TraceSet set = TraceMesh(mesh, q1, q2);
        double entry = 0.0, exit = 0.0;
        const std::vector<ModalArea> areas =
          ExactAreas(set, mapping, Length(ray.p1, ray.p2), entry, exit);
        const std::vector<double> expected =
          ExpectedBoundaries(f, mapping, ray.p1, ray.p2, entry, exit);
        ASSERT_GE(expected.size(), 6u) << ray.name;
        const double error = BoundaryError(areas, expected) / Length(ray.p1, ray.p2);
        std::printf("[ measured ] %s, %s%s: %zu boundaries, max error %.3g of the ray\n",
          tetrahedra ? "tetrahedra" : "hexahedra",
          perturb > 0 ? "perturbed, " : (rotated ? "rotated, " : ""), ray.name, expected.size(),
          error);
        // The issue's goal: within 1e-9 of the ray with the default settings.
        EXPECT_LT(error, 1e-9) << ray.name << " variant " << variant;
        // Negative control: the old default, a fixed step of 0.1 world units through the very
        // same cells, fails the same check (notes lost, or boundaries off by up to 0.05).
        const double old = BoundaryError(FixedStepAreas(set, mapping, entry, exit, 0.1), expected);
        EXPECT_GT(old / Length(ray.p1, ray.p2), 1e-9) << ray.name;
      }
    }
  }
}

TEST(TraceMarch, IssueScenarioFourteenModesNotTen)
{
  // The issue's table: f = x on the unit cube, 23 x 5 x 5 points, Major, two octaves, range
  // [0, 1], the ray along x from -0.5 to 1.5. The 13 inner boundaries are at x = k / 14.
  // Here as a rectilinear grid with uneven x spacing (GridTraces).
  AxisGrid grid;
  for (int i = 0; i < 23; ++i)
  {
    const double t = i / 22.0;
    grid.x[0].push_back(t + 0.3 * t * (1.0 - t) * std::sin(7.0 * t)); // uneven, ascending
  }
  for (int i = 0; i < 5; ++i)
  {
    grid.x[1].push_back(i / 4.0);
    grid.x[2].push_back(i / 4.0);
  }
  grid.value = [&grid](std::int64_t id) { return grid.x[0][id % 23]; };
  const ScaleMapping mapping = MakeMapping(0.0, 1.0);
  const double p1[3] = { -0.5, 0.4, 0.6 }, p2[3] = { 1.5, 0.4, 0.6 };
  TraceSet set;
  ASSERT_TRUE(GridTraces(grid, p1, p2, set));
  double entry = 0.0, exit = 0.0;
  const std::vector<ModalArea> areas = ExactAreas(set, mapping, 2.0, entry, exit);
  EXPECT_DOUBLE_EQ(entry, 0.5);
  EXPECT_DOUBLE_EQ(exit, 1.5);
  ASSERT_EQ(areas.size(), 14u);
  double worst = 0.0;
  for (int k = 1; k < 14; ++k)
  {
    worst = std::max(worst, std::fabs(areas[k].start - (0.5 + k / 14.0)));
  }
  std::printf("[ measured ] rectilinear, uneven x: 14 modes, max boundary error %.3g\n", worst);
  EXPECT_LT(worst, 1e-15 * 4);
  // Negative control: the old fixed step of 0.1 hears 10 modes, as the issue measured.
  EXPECT_EQ(FixedStepAreas(set, mapping, entry, exit, 0.1).size(), 10u);
}

TEST(TraceMarch, CellDataBoundariesAreTheCellFaces)
{
  // Cell data on a rectilinear grid: the value of each cell is its centre's x, so the degree
  // changes exactly at the faces between cells whose centres map to different degrees.
  AxisGrid grid;
  for (double x : { 0.0, 0.05, 0.13, 0.2, 0.31, 0.42, 0.5, 0.58, 0.66, 0.8, 0.9, 1.0 })
  {
    grid.x[0].push_back(x);
  }
  grid.x[1] = { 0.0, 1.0 };
  grid.x[2] = { 0.0 }; // a flat axis: 2D cells
  grid.cellData = true;
  grid.value = [&grid](std::int64_t id) {
    const std::size_t i = static_cast<std::size_t>(id % 11);
    return 0.5 * (grid.x[0][i] + grid.x[0][i + 1]);
  };
  const ScaleMapping mapping = MakeMapping(0.0, 1.0);
  const double p1[3] = { -1.0, 0.5, 0.0 }, p2[3] = { 2.0, 0.5, 0.0 };
  TraceSet set;
  ASSERT_TRUE(GridTraces(grid, p1, p2, set));
  double entry = 0.0, exit = 0.0;
  const std::vector<ModalArea> areas = ExactAreas(set, mapping, 3.0, entry, exit);
  std::vector<double> expected;
  for (std::size_t i = 1; i + 1 < grid.x[0].size(); ++i)
  {
    const double left = 0.5 * (grid.x[0][i - 1] + grid.x[0][i]);
    const double right = 0.5 * (grid.x[0][i] + grid.x[0][i + 1]);
    if (mapping.Degree(left) != mapping.Degree(right))
    {
      expected.push_back(1.0 + grid.x[0][i]);
    }
  }
  ASSERT_EQ(areas.size(), expected.size() + 1);
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(areas[i + 1].start, expected[i]);
  }
  // Cell data on tetrahedra: every boundary is the end of a trace, i.e. on a cell face
  // (TestCellTrace checks that trace ends lie on the faces).
  const Linear f{ { 1.0, 0.3, 0.2 }, 0.0 };
  Mesh mesh = MakeMesh(5, 0.25, true, f, 9);
  for (CellNodes& cell : mesh.cells)
  {
    double centre = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      centre += cell.values[i] / 4.0;
    }
    cell.pointData = false;
    cell.values[0] = centre;
  }
  const double q1[3] = { -0.2, 0.1, 0.3 }, q2[3] = { 1.2, 0.8, 0.6 };
  TraceSet tets = TraceMesh(mesh, q1, q2);
  const std::vector<ModalArea> tetAreas =
    ExactAreas(tets, MakeMapping(0.0, 1.5), Length(q1, q2), entry, exit);
  ASSERT_GT(tetAreas.size(), 5u);
  for (std::size_t i = 1; i < tetAreas.size(); ++i)
  {
    double nearest = INFINITY;
    for (const CellTrace& trace : tets.traces)
    {
      nearest = std::min({ nearest, std::fabs(trace.start - tetAreas[i].start),
        std::fabs(trace.end - tetAreas[i].start) });
    }
    EXPECT_LT(nearest, 1e-12) << "boundary " << i << " is not on a face";
  }
}

TEST(TraceMarch, RectilinearGridEqualsTheImageMarchOnARegularGrid)
{
  // The same regular grid as a RegularGrid (MarchExact, images) and as an AxisGrid: a random
  // trilinear field, an oblique ray: the same areas to rounding.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 9;
  std::vector<double> values(n * n * n);
  for (double& v : values)
  {
    v = u(rng);
  }
  RegularGrid image;
  AxisGrid axes;
  for (int a = 0; a < 3; ++a)
  {
    image.dims[a] = n;
    image.spacing[a] = 0.25;
    image.origin[a] = -1.0;
    for (int i = 0; i < n; ++i)
    {
      axes.x[a].push_back(-1.0 + 0.25 * i);
    }
  }
  image.value = [&](int i, int j, int k) { return values[i + n * (j + n * k)]; };
  axes.value = [&](std::int64_t id) { return values[id]; };
  const ScaleMapping mapping = MakeMapping(0.0, 1.0);
  const double p1[3] = { -1.3, -0.9, -1.1 }, p2[3] = { 1.2, 1.05, 0.9 };
  MarchReport report;
  const std::vector<ModalArea> reference = MarchExact(image, mapping, p1, p2, report);
  TraceSet set;
  ASSERT_TRUE(GridTraces(axes, p1, p2, set));
  double entry = 0.0, exit = 0.0;
  const std::vector<ModalArea> areas = ExactAreas(set, mapping, Length(p1, p2), entry, exit);
  ASSERT_EQ(areas.size(), reference.size());
  for (std::size_t i = 0; i < areas.size(); ++i)
  {
    EXPECT_NEAR(areas[i].start, reference[i].start, 1e-13);
    EXPECT_EQ(areas[i].key, reference[i].key);
  }
}

TEST(TraceMarch, CombineCoverageTakesTheFinestLevelAndFillsGaps)
{
  const ScaleMapping mapping = MakeMapping(0.0, 1.0, OutsideRange::Silent);
  const Note gap = mapping.Map(std::nan(""));
  auto area = [](double a, double b, int key) { return ModalArea{ a, b, key, key, 100.0 + key }; };
  // AMR: a coarse level over [0, 10], a finer one (priority 1) over [3, 5] and [8, 12].
  std::vector<CoveredAreas> pieces(2);
  pieces[0].areas = { area(0, 4, 1), area(4, 10, 2) };
  pieces[1].priority = 1;
  pieces[1].areas = { area(3, 5, 3), area(8, 12, 2) };
  std::vector<ModalArea> areas;
  double entry = 0.0, exit = 0.0;
  ASSERT_TRUE(CombineCoverage(pieces, gap, 1e-12, areas, entry, exit));
  const double starts[] = { 0, 3, 5 };
  const int keys[] = { 1, 3, 2 };
  ASSERT_EQ(areas.size(), 3u);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_EQ(areas[i].start, starts[i]);
    EXPECT_EQ(areas[i].key, keys[i]);
  }
  EXPECT_EQ(areas.back().end, 12.0);
  EXPECT_EQ(entry, 0.0);
  EXPECT_EQ(exit, 12.0);
  // Two blocks with a hole between them: the hole is outside the data (Silent here).
  pieces[0].areas = { area(0, 2, 1) };
  pieces[1].areas = { area(3, 4, 1) };
  pieces[1].priority = 0;
  ASSERT_TRUE(CombineCoverage(pieces, gap, 1e-12, areas, entry, exit));
  ASSERT_EQ(areas.size(), 3u);
  EXPECT_EQ(areas[1].start, 2.0);
  EXPECT_EQ(areas[1].key, SilentKey);
  // One piece: its areas bit for bit (the serial path).
  std::vector<CoveredAreas> one(1);
  one[0].areas = { area(0.1, 0.30000000000000004, 1), area(0.30000000000000004, 0.7, 2) };
  ASSERT_TRUE(CombineCoverage(one, gap, 1e-12, areas, entry, exit));
  ASSERT_EQ(areas.size(), 2u);
  EXPECT_EQ(areas[1].start, 0.30000000000000004);
  EXPECT_EQ(areas[1].frequency, 102.0);
}

TEST(TraceMarch, FixedStepThroughTracesDefaultsToAQuarterCell)
{
  const Linear f{ { 1.0, 0.0, 0.0 }, 0.0 };
  const Mesh mesh = MakeMesh(8, 0.0, false, f);
  const double p1[3] = { -0.5, 0.3, 0.3 }, p2[3] = { 1.5, 0.3, 0.3 };
  TraceSet set = TraceMesh(mesh, p1, p2);
  SortTraces(set);
  std::int64_t count = 0;
  EXPECT_NEAR(MeanTraceLength(set, 0.0, 2.0, count), 1.0 / 8.0, 1e-14);
  EXPECT_EQ(count, 8);
  double v = 0.0;
  ASSERT_TRUE(SampleTraces(set, 0.5 + 0.3, v));
  EXPECT_NEAR(v, 0.3, 1e-14);
  EXPECT_FALSE(SampleTraces(set, 0.2, v)); // before the entry
}
