// The voices of a scan ray (RayVoices.h, RayScan's extra voices) against closed forms: on
// f = x^2 the gradient voice is 2x and the curvature voice the constant 2, on a linear field
// the curvature is 0, and along a rotated direction d.H.d is the quadratic form of the known
// Hessian. Every derivative stencil is exact for quadratics, so the only error is rounding:
// 1e-9 relative is many orders above it and far below any mistake of a stencil weight (the
// smallest one would be off by a factor).
#include "RayScan.h"
#include "RayVoices.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
using namespace sonicvolume;

constexpr double Relative = 1e-9;

void ExpectNear(double expected, double actual, const char* what)
{
  EXPECT_NEAR(expected, actual, Relative * std::max(1.0, std::abs(expected))) << what;
}

// Points 0..20 along x at spacing 0.5 (x in [1, 11] from origin 1), 4 x 3 points in y and z
// (spacing 0.25 and 2), so the ends of every axis use the one-sided stencils.
RegularGrid QuadraticGrid(const std::function<double(double, double, double)>& f)
{
  RegularGrid grid;
  grid.dims[0] = 21;
  grid.dims[1] = 4;
  grid.dims[2] = 3;
  grid.origin[0] = 1.0;
  grid.origin[1] = -0.5;
  grid.origin[2] = 0.0;
  grid.spacing[0] = 0.5;
  grid.spacing[1] = 0.25;
  grid.spacing[2] = 2.0;
  const RegularGrid g = grid;
  grid.value = [g, f](int i, int j, int k) {
    return f(g.origin[0] + i * g.spacing[0], g.origin[1] + j * g.spacing[1],
      g.origin[2] + k * g.spacing[2]);
  };
  return grid;
}

double NodeX(const RegularGrid& g, int i)
{
  return g.origin[0] + i * g.spacing[0];
}

double NodeY(const RegularGrid& g, int j)
{
  return g.origin[1] + j * g.spacing[1];
}

ScaleMapping MajorOver(const double range[2], int tonic = 48, int octaves = 2)
{
  MappingParameters p;
  p.scale = Scale::Major;
  p.octaves = octaves;
  p.tonicKey = tonic;
  p.rangeMin = range[0];
  p.rangeMax = range[1];
  ScaleMapping mapping;
  std::string error;
  EXPECT_TRUE(mapping.Configure(p, error)) << error;
  return mapping;
}

TEST(RayVoices, NodeDerivativesOfXSquaredAreExactAtEveryNodeIncludingTheEnds)
{
  const RegularGrid g = QuadraticGrid([](double x, double, double) { return x * x; });
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
      {
        double gradient[3], h[3][3];
        NodeGradient(g, i, j, k, gradient);
        NodeHessian(g, i, j, k, h);
        ExpectNear(2.0 * NodeX(g, i), gradient[0], "df/dx = 2x");
        ExpectNear(0.0, gradient[1], "df/dy = 0");
        ExpectNear(0.0, gradient[2], "df/dz = 0");
        ExpectNear(2.0, h[0][0], "d2f/dx2 = 2");
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            if (a + b > 0)
            {
              ExpectNear(0.0, h[a][b], "the other Hessian entries are 0");
            }
      }
}

// The march of a voice along x from x = 1.3 to x = 10.6 on f = x^2, inside the grid.
struct VoiceRun
{
  std::vector<ModalArea> areas;
  ScaleMapping mapping;
  double range[2] = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  double entry = 0.0;
};

VoiceRun MarchVoiceAlongX(const RegularGrid& field, VoiceQuantity quantity)
{
  RayScan scan;
  const double fieldRange[2] = { 0.0, 121.0 };
  scan.SetMapping(MajorOver(fieldRange, 60));
  const double p1[3] = { 1.3, 0.1, 1.0 }, p2[3] = { 10.6, 0.1, 1.0 }, sweep[3] = { 0, 0, 0 };
  std::string error;
  EXPECT_TRUE(scan.SetParallelRays(p1, p2, sweep, 1, error)) << error;
  GridField fieldOnGrid;
  fieldOnGrid.grid = field;
  EXPECT_TRUE(scan.MarchExact(0, fieldOnGrid));
  const double direction[3] = { p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2] };
  GridField voiceField;
  voiceField.grid = DerivedGrid(field, quantity, direction);
  VoiceRun run;
  EXPECT_TRUE(NodeRangeAlongSegment(voiceField.grid, p1, p2, run.range));
  run.mapping = MajorOver(run.range);
  scan.ExtraVoices().resize(1);
  scan.ExtraVoices()[0].mapping = run.mapping;
  EXPECT_TRUE(scan.MarchVoiceExact(0, 0, voiceField));
  run.areas = scan.ExtraVoices()[0].areas[0];
  run.entry = scan.Rays()[0].entry;
  return run;
}

TEST(RayVoices, GradientVoiceOfXSquaredFollowsTheMappingOf2xAtEveryArea)
{
  const RegularGrid g = QuadraticGrid([](double x, double, double) { return x * x; });
  const VoiceRun run = MarchVoiceAlongX(g, VoiceQuantity::GradientMagnitude);
  // The crossed cells span the nodes x = 1 .. 11: their gradients 2 and 22 bound the range.
  ExpectNear(2.0, run.range[0], "range min = 2 x at the first crossed node");
  ExpectNear(22.0, run.range[1], "range max = 2 x at the last crossed node");
  // 2x runs from 2.6 to 21.2 over 14 degrees of width 20/14: most of them are crossed.
  ASSERT_GE(run.areas.size(), 12u);
  for (std::size_t a = 0; a < run.areas.size(); ++a)
  {
    const ModalArea& area = run.areas[a];
    const double x0 = 1.3 + area.start, x1 = 1.3 + area.end;
    // The key of 2x in the middle of the area, and 2x at an inner boundary is the threshold.
    EXPECT_EQ(run.mapping.Map(2.0 * 0.5 * (x0 + x1)).key, area.key) << "area " << a;
    if (a > 0)
    {
      ExpectNear(run.mapping.Threshold(area.degree), 2.0 * x0, "2x at the area's start");
    }
  }
  EXPECT_NEAR(run.entry, run.areas.front().start, 1e-12);
}

TEST(RayVoices, CurvatureVoiceOfXSquaredIsTheConstant2AndOneKey)
{
  const RegularGrid g = QuadraticGrid([](double x, double, double) { return x * x; });
  const VoiceRun run = MarchVoiceAlongX(g, VoiceQuantity::Curvature);
  ExpectNear(2.0, run.range[0], "d.H.d = 2 along x");
  ExpectNear(2.0, run.range[1], "d.H.d = 2 along x");
  ASSERT_EQ(1u, run.areas.size()); // one key for the whole ray
  EXPECT_EQ(48, run.areas[0].key); // a constant range maps to the tonic
}

TEST(RayVoices, LinearFieldHasZeroCurvatureAndConstantGradient)
{
  const RegularGrid g =
    QuadraticGrid([](double x, double y, double z) { return 3.0 * x + 2.0 * y - z; });
  const double direction[3] = { 0.3, -0.5, 0.8 };
  const RegularGrid curvature = DerivedGrid(g, VoiceQuantity::Curvature, direction);
  const RegularGrid gradient = DerivedGrid(g, VoiceQuantity::GradientMagnitude, direction);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
      {
        // 1e-9 absolute: the stencils' rounding on values up to ~35 divided by h^2 = 1/16.
        EXPECT_NEAR(0.0, curvature.value(i, j, k), 1e-9);
        ExpectNear(std::sqrt(14.0), gradient.value(i, j, k), "|(3, 2, -1)|");
      }
}

// Issue 27: the rounding of the differences, bounded relative to the field's size and the grid
// (DerivedRoundingBound), not to the derived values. On linear fields of every size the
// curvature (0 exactly) and the gradient (constant exactly) are off by rounding only, and that
// must stay within the bound at every node, ends included (the one-sided stencils), along the
// axis and off it, with the values stored as doubles or rounded to floats. The fields include
// the report's f = 1000 + 0.001 x. Negative control: the curvature bound without its M factor
// (the field's size) fails here at once, on that field.
TEST(RayVoices, RoundingBoundCoversTheNoiseOfLinearFieldsOfEverySize)
{
  struct Linear
  {
    double c0, gx, gy, gz;
  };
  const std::vector<Linear> fields = { { 1000.0, 0.001, 0.0, 0.0 }, { 1e6, 1e-6, 0.0, 0.0 },
    { -5e4, 3.0, -2.0, 0.7 }, { 1.0, 1e-3, 1e-3, 1e-3 }, { 1e12, 12.5, 0.0, -4.0 } };
  const double directions[3][3] = { { 1.0, 0.0, 0.0 }, { 0.3, -0.5, 0.8 }, { 1.0, 1.0, 1.0 } };
  double worstRatio = 0.0; // the largest noise / bound seen
  for (const bool asFloat : { false, true })
  {
    for (const Linear& l : fields)
    {
      RegularGrid g = QuadraticGrid([l, asFloat](double x, double y, double z) {
        const double v = l.c0 + l.gx * x + l.gy * y + l.gz * z;
        return asFloat ? static_cast<double>(static_cast<float>(v)) : v;
      });
      double largest = 0.0;
      for (int k = 0; k < g.dims[2]; ++k)
        for (int j = 0; j < g.dims[1]; ++j)
          for (int i = 0; i < g.dims[0]; ++i)
            largest = std::max(largest, std::abs(g.value(i, j, k)));
      const double epsilon = asFloat ? FLT_EPSILON : DBL_EPSILON;
      const double slope = std::sqrt(l.gx * l.gx + l.gy * l.gy + l.gz * l.gz);
      for (const auto& d : directions)
      {
        const RegularGrid curvature = DerivedGrid(g, VoiceQuantity::Curvature, d);
        const RegularGrid gradient = DerivedGrid(g, VoiceQuantity::GradientMagnitude, d);
        const double cb = DerivedRoundingBound(g, VoiceQuantity::Curvature, d, largest, epsilon);
        const double gb =
          DerivedRoundingBound(g, VoiceQuantity::GradientMagnitude, d, largest, epsilon);
        ASSERT_GT(cb, 0.0);
        ASSERT_GT(gb, 0.0);
        for (int k = 0; k < g.dims[2]; ++k)
          for (int j = 0; j < g.dims[1]; ++j)
            for (int i = 0; i < g.dims[0]; ++i)
            {
              // Stored as float, the field is no longer linear: its rounding is the noise the
              // bound's valueEpsilon covers.
              const double c = std::abs(curvature.value(i, j, k));
              const double e = std::abs(gradient.value(i, j, k) - slope);
              ASSERT_LE(c, cb) << "f = " << l.c0 << " + ..., float " << asFloat << ", node "
                               << i << " " << j << " " << k;
              ASSERT_LE(e, gb) << "f = " << l.c0 << " + ..., float " << asFloat << ", node "
                               << i << " " << j << " " << k;
              worstRatio = std::max({ worstRatio, c / cb, e / gb });
            }
      }
    }
  }
  // The bound is a bound, not a wild guess: the worst noise comes within 1/100 of it (0.25
  // measured here), so a real curvature a few hundred times the stencils' rounding is never
  // mistaken for it.
  EXPECT_GT(worstRatio, 1.0 / 100.0);
}

// The size the bound is taken over: the corners of the crossed cells and two nodes beyond
// along each axis (the stencils' reach), not further, non-finite values left out.
TEST(RayVoices, MaxMagnitudeNearSegmentReachesTwoNodesBeyondTheCrossedCells)
{
  RegularGrid g;
  g.dims[0] = 20;
  g.dims[1] = g.dims[2] = 7;
  int hot[3] = { 0, 0, 0 };
  double hotValue = 0.0;
  g.value = [&hot, &hotValue](int i, int j, int k) {
    if (i == hot[0] && j == hot[1] && k == hot[2])
      return hotValue;
    return i == 5 && j == 3 && k == 3 ? std::nan("") : 1.0; // inside the reach: left out
  };
  // Along x at y = z = 3.5: the crossed cells' corners have j, k in 3..4, so nodes with j, k in
  // 1..6 count and j = 0 does not.
  const double q1[3] = { 2.5, 3.5, 3.5 }, q2[3] = { 12.5, 3.5, 3.5 };
  hotValue = -50.0;
  for (const auto& node : { std::array<int, 3>{ 7, 1, 3 }, std::array<int, 3>{ 0, 4, 6 },
         std::array<int, 3>{ 15, 3, 4 } })
  {
    std::copy(node.begin(), node.end(), hot);
    EXPECT_EQ(50.0, MaxMagnitudeNearSegment(g, q1, q2))
      << "node " << node[0] << " " << node[1] << " " << node[2];
  }
  for (const auto& node : { std::array<int, 3>{ 7, 0, 3 }, std::array<int, 3>{ 16, 3, 3 },
         std::array<int, 3>{ 7, 3, 0 } })
  {
    std::copy(node.begin(), node.end(), hot);
    EXPECT_EQ(1.0, MaxMagnitudeNearSegment(g, q1, q2))
      << "node " << node[0] << " " << node[1] << " " << node[2] << " is beyond the reach";
  }
  const double far1[3] = { 40.0, 40.0, 40.0 }, far2[3] = { 41.0, 40.0, 40.0 };
  EXPECT_EQ(0.0, MaxMagnitudeNearSegment(g, far1, far2)) << "a miss";
}

TEST(RayVoices, CurvatureAlongARotatedDirectionIsTheHessianQuadraticForm)
{
  // f = x^2 + 3 x y - y^2 / 2 + z^2: H = [[2, 3, 0], [3, -1, 0], [0, 0, 2]], every node.
  const RegularGrid g = QuadraticGrid(
    [](double x, double y, double z) { return x * x + 3.0 * x * y - 0.5 * y * y + z * z; });
  const double theta = 0.5236, phi = 0.3; // a direction off every axis
  const double d[3] = { std::cos(theta) * std::cos(phi), std::sin(theta) * std::cos(phi),
    std::sin(phi) };
  const double scaled[3] = { 4.0 * d[0], 4.0 * d[1], 4.0 * d[2] }; // normalised inside
  const double expected = 2.0 * d[0] * d[0] + 6.0 * d[0] * d[1] - d[1] * d[1] + 2.0 * d[2] * d[2];
  const RegularGrid curvature = DerivedGrid(g, VoiceQuantity::Curvature, scaled);
  const RegularGrid gradient = DerivedGrid(g, VoiceQuantity::GradientMagnitude, scaled);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
      {
        ExpectNear(expected, curvature.value(i, j, k), "d.H.d");
        const double x = NodeX(g, i), y = NodeY(g, j), z = g.origin[2] + k * g.spacing[2];
        const double gx = 2.0 * x + 3.0 * y, gy = 3.0 * x - y, gz = 2.0 * z;
        ExpectNear(std::sqrt(gx * gx + gy * gy + gz * gz), gradient.value(i, j, k), "|grad f|");
      }
}

TEST(RayVoices, CrossedCellsOfADiagonalSegmentAreOnePerPlaneCrossing)
{
  RegularGrid g;
  g.dims[0] = g.dims[1] = g.dims[2] = 6;
  g.value = [](int, int, int) { return 0.0; };
  // From (0.5, 0.2, 0.7) to (3.7, 2.4, 0.9): crosses x = 1, 2, 3 and y = 1, 2 (no two at once),
  // so 1 + 5 cells, starting in cell (0, 0, 0) and ending in (3, 2, 0).
  const double q1[3] = { 0.5, 0.2, 0.7 }, q2[3] = { 3.7, 2.4, 0.9 };
  std::vector<std::array<int, 3>> cells;
  ASSERT_TRUE(ForEachCrossedCell(g, q1, q2, [&](int i, int j, int k) { cells.push_back({ i, j, k }); }));
  ASSERT_EQ(6u, cells.size());
  EXPECT_EQ((std::array<int, 3>{ 0, 0, 0 }), cells.front());
  EXPECT_EQ((std::array<int, 3>{ 3, 2, 0 }), cells.back());
  const double outside1[3] = { 7.0, 7.0, 7.0 }, outside2[3] = { 9.0, 8.0, 7.0 };
  EXPECT_FALSE(ForEachCrossedCell(g, outside1, outside2, [](int, int, int) {}));
}

TEST(RayVoices, BuildModesAppendsEachVoiceWithItsGain)
{
  // f = x on 0..12: the field voice has 12 chromatic areas; a second voice with the same
  // areas and gain 0.25 must give the same modes at a quarter of the amplitude.
  RegularGrid grid;
  grid.dims[0] = 13;
  grid.dims[1] = grid.dims[2] = 3;
  grid.value = [](int i, int, int) { return static_cast<double>(i); };
  MappingParameters p;
  p.scale = Scale::Chromatic;
  p.octaves = 1;
  p.rangeMax = 12.0;
  ScaleMapping chromatic;
  std::string error;
  ASSERT_TRUE(chromatic.Configure(p, error)) << error;
  RayScan scan;
  scan.SetMapping(chromatic);
  const double p1[3] = { -2.0, 1.0, 1.0 }, p2[3] = { 14.0, 1.0, 1.0 }, sweep[3] = { 0, 0, 0 };
  ASSERT_TRUE(scan.SetParallelRays(p1, p2, sweep, 1, error)) << error;
  GridField field;
  field.grid = grid;
  ASSERT_TRUE(scan.MarchExact(0, field));
  TimeMapping time;
  AmplitudeModel amplitude;
  amplitude.absorption = 0.1;
  ASSERT_TRUE(scan.BuildModes(time, amplitude, error)) << error;
  const std::vector<Mode> alone = scan.Modes()[0];
  scan.SetFieldGain(0.5);
  scan.ExtraVoices().resize(1);
  scan.ExtraVoices()[0].mapping = chromatic;
  scan.ExtraVoices()[0].gain = 0.25;
  ASSERT_TRUE(scan.MarchVoiceExact(0, 0, field));
  ASSERT_TRUE(scan.BuildModes(time, amplitude, error)) << error;
  const std::vector<Mode>& mixed = scan.Modes()[0];
  const std::vector<int>& voices = scan.ModeVoices()[0];
  ASSERT_EQ(2 * alone.size(), mixed.size());
  ASSERT_EQ(mixed.size(), voices.size());
  for (std::size_t m = 0; m < alone.size(); ++m)
  {
    EXPECT_EQ(1, voices[m]);
    EXPECT_EQ(2, voices[alone.size() + m]);
    // Multiplying by a power of two is exact.
    EXPECT_EQ(0.5 * alone[m].amplitude, mixed[m].amplitude);
    EXPECT_EQ(0.25 * alone[m].amplitude, mixed[alone.size() + m].amplitude);
    EXPECT_EQ(alone[m].key, mixed[alone.size() + m].key);
    EXPECT_EQ(alone[m].onset, mixed[alone.size() + m].onset);
  }
}

} // namespace
