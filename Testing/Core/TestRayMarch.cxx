// Core ray-march tests: exact crossings against closed forms (linear ramp, sphere, sinusoid),
// convergence under refinement, the fixed-step bound, misses, non-finite cells, a million
// modal areas, the cubic solver and the clip. Ground truth is always analytic; the measured
// errors are printed as "[ measured ]" lines so that they can be reported.
// Plain C++17 and GoogleTest; no VTK. No timing assertions anywhere.
#include "RayMarch.h"
#include "ScaleMapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <utility>
#include <vector>

using namespace sonicvolume;

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Eps = std::numeric_limits<double>::epsilon();

ScaleMapping MakeMapping(Scale scale, int octaves, double lo, double hi,
  OutsideRange outside = OutsideRange::Silent, int tonicKey = 60)
{
  MappingParameters p;
  p.scale = scale;
  p.octaves = octaves;
  p.rangeMin = lo;
  p.rangeMax = hi;
  p.outside = outside;
  p.tonicKey = tonicKey;
  ScaleMapping m;
  std::string error;
  EXPECT_TRUE(m.Configure(p, error)) << error;
  return m;
}

double Length(const double p1[3], const double p2[3])
{
  return std::sqrt((p2[0] - p1[0]) * (p2[0] - p1[0]) + (p2[1] - p1[1]) * (p2[1] - p1[1]) +
    (p2[2] - p1[2]) * (p2[2] - p1[2]));
}

// An expected boundary: the distance where an area starts and the degree it has.
struct Expected
{
  double start;
  int degree;
};

// Compares areas[1..] starts with the expected boundaries (areas[0] starts at the entry),
// checks the degrees and keys, the chaining end == next start, and returns the largest
// |D_i - exact|.
double CompareBoundaries(const std::vector<ModalArea>& areas, const std::vector<Expected>& expected,
  const ScaleMapping& mapping, const MarchReport& report)
{
  EXPECT_EQ(areas.size(), expected.size());
  if (areas.size() != expected.size() || areas.empty())
  {
    return std::numeric_limits<double>::infinity();
  }
  EXPECT_EQ(areas.front().start, report.entry);
  EXPECT_EQ(areas.back().end, report.exit);
  double worst = 0.0;
  for (std::size_t i = 0; i < areas.size(); ++i)
  {
    EXPECT_EQ(areas[i].degree, expected[i].degree) << "area " << i;
    const int key = areas[i].degree < 0 ? SilentKey : mapping.Keys()[areas[i].degree];
    EXPECT_EQ(areas[i].key, key) << "area " << i;
    EXPECT_LT(areas[i].start, areas[i].end) << "area " << i;
    if (i + 1 < areas.size())
    {
      EXPECT_EQ(areas[i].end, areas[i + 1].start) << "area " << i;
    }
    if (i > 0)
    {
      worst = std::max(worst, std::fabs(areas[i].start - expected[i].start));
    }
  }
  return worst;
}

// Expected areas of a field that is linear along the ray, f(d) = f1 + (df / L) d: the
// closed-form crossing of every threshold inside (entry, exit), and the degree of each piece
// from the mapping applied to the analytic field at the piece's middle.
std::vector<Expected> LinearExpected(double f1, double df, double L, double entry, double exit,
  const ScaleMapping& mapping)
{
  std::vector<double> cuts;
  for (int n = 0; n <= mapping.NumberOfDegrees(); ++n)
  {
    const double d = (mapping.Threshold(n) - f1) / df * L;
    if (d > entry && d < exit)
    {
      cuts.push_back(d);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<Expected> expected;
  double start = entry;
  for (std::size_t i = 0; i <= cuts.size(); ++i)
  {
    const double end = i < cuts.size() ? cuts[i] : exit;
    expected.push_back({ start, mapping.Degree(f1 + df * (0.5 * (start + end)) / L) });
    start = end;
  }
  return expected;
}

void Measured(const char* what, double value)
{
  std::printf("[ measured ] %s = %.3g\n", what, value);
}

// ---- Linear ramp f = x ------------------------------------------------------------------

// The grid samples f = x (world x) exactly, so its trilinear interpolant is f = x everywhere
// and the crossing of threshold T is t = (T - p1x) / (p2x - p1x) in closed form.
// With the Silent policy every threshold 0..N is a boundary: silent | 0 | 1 | ... | N-1 |
// silent. Returns max |D_i - exact| / length.
double RampRelativeError(double scale, const int dims[3], const double origin[3],
  const double spacing[3], const double p1u[3], const double p2u[3], double rangeLo,
  double rangeHi, Scale musicalScale, int octaves)
{
  RegularGrid grid;
  double p1[3];
  double p2[3];
  for (int a = 0; a < 3; ++a)
  {
    grid.dims[a] = dims[a];
    grid.origin[a] = origin[a] * scale;
    grid.spacing[a] = spacing[a] * scale;
    p1[a] = p1u[a] * scale;
    p2[a] = p2u[a] * scale;
  }
  const double ox = grid.origin[0];
  const double sx = grid.spacing[0];
  grid.value = [ox, sx](int i, int, int) { return ox + i * sx; };
  const ScaleMapping mapping =
    MakeMapping(musicalScale, octaves, rangeLo * scale, rangeHi * scale, OutsideRange::Silent);

  MarchReport report;
  const std::vector<ModalArea> areas = MarchExact(grid, mapping, p1, p2, report);
  EXPECT_TRUE(report.hit);
  EXPECT_FALSE(report.aborted);
  EXPECT_EQ(report.nonFiniteCells, 0);
  const double length = Length(p1, p2);
  // The ray enters and leaves through the x faces (by construction of the callers).
  const double dx = p2[0] - p1[0];
  const double xmin = ox;
  const double xmax = ox + (dims[0] - 1) * sx;
  EXPECT_NEAR(report.entry, (xmin - p1[0]) / dx * length, 1e-14 * length);
  EXPECT_NEAR(report.exit, (xmax - p1[0]) / dx * length, 1e-14 * length);

  std::vector<Expected> expected;
  expected.push_back({ report.entry, SilentDegree });
  const int n = mapping.NumberOfDegrees();
  for (int d = 0; d <= n; ++d)
  {
    const double t = (mapping.Threshold(d) - p1[0]) / dx;
    expected.push_back({ t * length, d < n ? d : SilentDegree });
  }
  return CompareBoundaries(areas, expected, mapping, report) / length;
}

const int RampDims[3] = { 33, 5, 5 };
const double RampOrigin[3] = { -3.0, 2.0, 5.0 };
const double RampSpacing[3] = { 0.5, 0.7, 1.3 };
// Oblique: all three components move; enters at x = -3 and leaves at x = 13 with y and z
// inside the box all the way.
const double RampP1[3] = { -4.0, 2.3, 5.4 };
const double RampP2[3] = { 14.0, 4.6, 9.9 };

} // namespace

TEST(MarchExactRamp, UnitGridObliqueRayHitsClosedFormCrossings)
{
  const int dims[3] = { 33, 5, 5 };
  const double origin[3] = { 0, 0, 0 };
  const double spacing[3] = { 1, 1, 1 };
  const double p1[3] = { -1.0, 0.3, 3.9 };
  const double p2[3] = { 33.5, 3.8, 0.2 };
  const double err = RampRelativeError(1.0, dims, origin, spacing, p1, p2, 1.3, 30.9,
    Scale::Chromatic, 2);
  Measured("ramp unit grid: max |D_i - exact| / length", err);
  // 1e-12 of the ray length: the brief's precision goal. Rounding alone gives ~1e-16 per
  // operation; a few dozen operations and the grid values' own rounding stay far below it.
  EXPECT_LE(err, 1e-12);
}

TEST(MarchExactRamp, NonUnitSpacingAndOffsetOrigin)
{
  const double err = RampRelativeError(1.0, RampDims, RampOrigin, RampSpacing, RampP1, RampP2,
    -2.3, 12.1, Scale::Major, 2);
  Measured("ramp spacing (0.5,0.7,1.3) origin (-3,2,5): max |D_i - exact| / length", err);
  EXPECT_LE(err, 1e-12); // same budget as above: only rounding separates the two
}

TEST(MarchExactRamp, ThresholdsOnGridPlanes)
{
  // Range [-2.5, 12.5] with 12 degrees: thresholds every 1.25, so every second one lies
  // exactly on a grid plane x = -3 + 0.5 i, where the crossing is at a cell face.
  const double err = RampRelativeError(1.0, RampDims, RampOrigin, RampSpacing, RampP1, RampP2,
    -2.5, 12.5, Scale::Chromatic, 1);
  Measured("ramp thresholds on cell faces: max |D_i - exact| / length", err);
  EXPECT_LE(err, 1e-12);
}

TEST(MarchExactRamp, RelativePrecisionFromNanoToGigaLengthRays)
{
  const double unitLength = Length(RampP1, RampP2);
  for (double target : { 1e-9, 1e-3, 1.0, 1e3, 1e9 })
  {
    const double scale = target / unitLength;
    const double err = RampRelativeError(scale, RampDims, RampOrigin, RampSpacing, RampP1,
      RampP2, -2.3, 12.1, Scale::Major, 2);
    char label[128];
    std::snprintf(label, sizeof label, "ramp ray length %.0e: max |D_i - exact| / length", target);
    Measured(label, err);
    // Relative precision must not depend on the ray length: the same 1e-12 at every scale
    // (the march works in local cell coordinates, so nothing scales with the world size).
    EXPECT_LE(err, 1e-12) << "ray length " << target;
  }
}

TEST(MarchExactRamp, ConstantDegreeAcrossManyCellsIsOneArea)
{
  // f = x over [0, 32], but the mapping's range puts all of the ray's part in one degree:
  // 32 cells, one modal area.
  RegularGrid grid;
  grid.dims[0] = 33;
  grid.dims[1] = 3;
  grid.dims[2] = 3;
  grid.value = [](int i, int, int) { return static_cast<double>(i); };
  // 7 degrees over [-100, 75]: dd = 25, degree 4 = [0, 25), degree 5 = [25, 50).
  const ScaleMapping mapping = MakeMapping(Scale::Major, 1, -100.0, 75.0);
  const double p1[3] = { -1, 0.5, 0.5 };
  const double p2[3] = { 20, 1.5, 1.5 };
  MarchReport report;
  const auto areas = MarchExact(grid, mapping, p1, p2, report);
  ASSERT_EQ(areas.size(), 1u);
  EXPECT_EQ(areas[0].degree, 4);
  EXPECT_EQ(areas[0].key, mapping.Keys()[4]);
  EXPECT_EQ(areas[0].frequency, mapping.Frequencies()[4]);
  EXPECT_EQ(areas[0].start, report.entry);
  EXPECT_EQ(areas[0].end, report.exit);
  EXPECT_GE(report.cellsVisited, 20);
}

TEST(MarchExactRamp, NegativeSpacing)
{
  // Spacing -0.5 along x from origin 10: points at x = 10 - 0.5 i, bounds [-6, 10]. f = x.
  RegularGrid grid;
  grid.dims[0] = 33;
  grid.dims[1] = 3;
  grid.dims[2] = 3;
  grid.origin[0] = 10.0;
  grid.spacing[0] = -0.5;
  grid.value = [](int i, int, int) { return 10.0 - 0.5 * i; };
  const ScaleMapping mapping = MakeMapping(Scale::Major, 2, -5.1, 8.3, OutsideRange::Silent);
  const double p1[3] = { -7.0, 0.2, 1.9 };
  const double p2[3] = { 11.0, 1.7, 0.3 };
  MarchReport report;
  const auto areas = MarchExact(grid, mapping, p1, p2, report);
  const double L = Length(p1, p2);
  ASSERT_TRUE(report.hit);
  EXPECT_NEAR(report.entry, 1.0 / 18.0 * L, 1e-14 * L);
  EXPECT_NEAR(report.exit, 17.0 / 18.0 * L, 1e-14 * L);
  const auto expected =
    LinearExpected(p1[0], p2[0] - p1[0], L, report.entry, report.exit, mapping);
  EXPECT_EQ(expected.size(), 16u); // silent | 14 degrees | silent
  EXPECT_LE(CompareBoundaries(areas, expected, mapping, report), 1e-12 * L); // exact field
}

TEST(MarchExactRamp, DegenerateMapping)
{
  // f_min == f_max == 5 (a constant-field mapping): only the single value 5 is in range.
  RegularGrid grid;
  grid.dims[0] = 11;
  grid.dims[1] = 2;
  grid.dims[2] = 2;
  grid.value = [](int i, int, int) { return static_cast<double>(i); };
  const double p1[3] = { -1, 0.5, 0.5 };
  const double p2[3] = { 11, 0.5, 0.5 };
  for (OutsideRange policy : { OutsideRange::Tonic, OutsideRange::Silent })
  {
    const ScaleMapping mapping = MakeMapping(Scale::Major, 1, 5.0, 5.0, policy);
    ASSERT_TRUE(mapping.IsDegenerate());
    MarchReport report;
    const auto areas = MarchExact(grid, mapping, p1, p2, report);
    // Tonic: everything is the tonic. Silent: everything is silent except the single point
    // x = 5, which has no length and leaves no area.
    ASSERT_EQ(areas.size(), 1u) << OutsideRangeName(policy);
    EXPECT_EQ(areas[0].degree, policy == OutsideRange::Tonic ? 0 : SilentDegree);
    EXPECT_EQ(areas[0].start, report.entry);
    EXPECT_EQ(areas[0].end, report.exit);
  }
}

// ---- Radial field f = |x - c| (not trilinear) ---------------------------------------------

namespace
{
struct RadialResult
{
  double maxError = 0.0;     // max |D_i - exact|
  double rmsError = 0.0;
  double maxBoundRatio = 0.0; // max |D_i - exact| / (bound of that crossing)
};

// Grid over [0,1]^3 with N cells per axis sampling f = |x - c|. The ray crosses each sphere
// |x - c| = r twice, at t = tc -+ sqrt(r^2 - b^2) / L (b: the ray's distance from c).
//
// Error bound: tensor-product linear interpolation errs by at most (1/8) sum_i h^2
// max|d^2 f / dx_i^2|, and for f = |x - c| that sum is (3 - 1)/rho = 2/rho, so
// |f - If| <= h^2 / (4 rho_min) with rho_min = r - sqrt(3) h the closest point of a cell that
// contains the crossing. The field changes along the ray at rate cos(theta) = sqrt(1 - b^2/r^2),
// so the boundary moves by at most |f - If| / cos(theta) to first order; a factor 2 covers the
// second-order terms (the interpolant's own slope differs from f's by O(h/rho)).
RadialResult RadialErrors(int cellsPerAxis)
{
  const double h = 1.0 / cellsPerAxis;
  const double c[3] = { 0.51, 0.47, 0.53 };
  RegularGrid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.dims[a] = cellsPerAxis + 1;
    grid.spacing[a] = h;
  }
  grid.value = [h, c](int i, int j, int k) {
    return std::sqrt((i * h - c[0]) * (i * h - c[0]) + (j * h - c[1]) * (j * h - c[1]) +
      (k * h - c[2]) * (k * h - c[2]));
  };
  const ScaleMapping mapping = MakeMapping(Scale::Chromatic, 2, 0.15, 0.42, OutsideRange::Silent);
  const double p1[3] = { 0.03, 0.06, 0.09 };
  const double p2[3] = { 0.97, 0.91, 0.95 };
  MarchReport report;
  const auto areas = MarchExact(grid, mapping, p1, p2, report);

  const double L = Length(p1, p2);
  double d[3];
  double w[3];
  for (int a = 0; a < 3; ++a)
  {
    d[a] = (p2[a] - p1[a]) / L; // unit direction
    w[a] = c[a] - p1[a];
  }
  const double sc = w[0] * d[0] + w[1] * d[1] + w[2] * d[2]; // distance of closest approach
  const double b2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - sc * sc;
  EXPECT_LT(b2, 0.05 * 0.05); // the ray passes close to the centre (keeps cos(theta) ~ 1)

  const int n = mapping.NumberOfDegrees();
  std::vector<Expected> expected;
  std::vector<double> bounds;
  expected.push_back({ report.entry, SilentDegree });
  bounds.push_back(1.0);
  for (int m = n; m >= 0; --m) // entering: f decreases from the outside in
  {
    const double r = mapping.Threshold(m);
    expected.push_back({ sc - std::sqrt(r * r - b2), m == n ? n - 1 : (m == 0 ? SilentDegree : m - 1) });
    bounds.push_back(2.0 * h * h / (4.0 * (r - std::sqrt(3.0) * h) * std::sqrt(1.0 - b2 / (r * r))));
  }
  for (int m = 0; m <= n; ++m) // leaving: f increases
  {
    const double r = mapping.Threshold(m);
    expected.push_back({ sc + std::sqrt(r * r - b2), m < n ? m : SilentDegree });
    bounds.push_back(2.0 * h * h / (4.0 * (r - std::sqrt(3.0) * h) * std::sqrt(1.0 - b2 / (r * r))));
  }
  RadialResult result;
  result.maxError = CompareBoundaries(areas, expected, mapping, report);
  if (areas.size() == expected.size())
  {
    double sum = 0.0;
    for (std::size_t i = 1; i < areas.size(); ++i)
    {
      const double e = std::fabs(areas[i].start - expected[i].start);
      sum += e * e;
      result.maxBoundRatio = std::max(result.maxBoundRatio, e / bounds[i]);
    }
    result.rmsError = std::sqrt(sum / static_cast<double>(areas.size() - 1));
  }
  return result;
}
} // namespace

TEST(MarchExactRadial, SphereCrossingsWithinInterpolationBoundAndSecondOrder)
{
  std::vector<RadialResult> results;
  for (int cells : { 32, 64, 128 })
  {
    results.push_back(RadialErrors(cells));
    char label[160];
    std::snprintf(label, sizeof label, "radial h = 1/%d: max |D_i - exact|", cells);
    Measured(label, results.back().maxError);
    std::snprintf(label, sizeof label, "radial h = 1/%d: rms |D_i - exact|", cells);
    Measured(label, results.back().rmsError);
    std::snprintf(label, sizeof label, "radial h = 1/%d: max error / derived bound", cells);
    Measured(label, results.back().maxBoundRatio);
    // Each crossing within its derived bound h^2 / (2 rho_min cos(theta)) (see above).
    EXPECT_LE(results.back().maxBoundRatio, 1.0) << "h = 1/" << cells;
  }
  for (std::size_t i = 1; i < results.size(); ++i)
  {
    const double ratio = results[i - 1].rmsError / results[i].rmsError;
    Measured("radial rms error ratio when h halves", ratio);
    // Second order: halving h divides the error by 4. The error of one crossing also depends
    // on where it falls in its cell, which changes with h, so the ratio of the rms over the
    // 50 crossings is 4 only up to that scatter: [3, 5.5] accepts it while rejecting first
    // order (2) and anything of third order or better (8).
    EXPECT_GE(ratio, 3.0);
    EXPECT_LE(ratio, 5.5);
  }
}

// ---- Sinusoid f = sin(k x) ---------------------------------------------------------------

namespace
{
struct SineResult
{
  double maxError = 0.0;
  double rmsError = 0.0;
  double bound = 0.0;
};

// f = sin(k x) on x in [0, 3] with h = 3 / cells, constant in y and z (2 x 2 points there),
// so the interpolant is the 1D piecewise-linear interpolant in x. k = 2 pi * golden ratio:
// incommensurate with the grid, so the ~240 crossings fall at all positions within their
// cells (with k = 2 pi the same few cell positions repeat every period, and the error ratio
// under refinement then depends on which positions those happen to be). Crossings of T:
// x = (asin T + 2 pi m) / k and x = (pi - asin T + 2 pi m) / k.
// Bound: |f - If| <= h^2 k^2 / 8; on the range [-0.8, 0.79] |f'| = k |cos| >= 0.6 k, so the
// crossing moves by at most (h^2 k^2 / 8) / (0.6 k) in x, times L / dx in ray distance; a
// factor 1.5 covers the second-order term (the slope varies over the displacement).
constexpr double Frequency = 1.6180339887498949;

SineResult SineErrors(int cells)
{
  const double k = 2.0 * Pi * Frequency;
  const double h = 3.0 / cells;
  RegularGrid grid;
  grid.dims[0] = cells + 1;
  grid.dims[1] = 2;
  grid.dims[2] = 2;
  grid.spacing[0] = h;
  grid.value = [h, k](int i, int, int) { return std::sin(k * (i * h)); };
  // Not symmetric about 0, so that f = 0 at the entry face is not on a threshold.
  const ScaleMapping mapping = MakeMapping(Scale::Chromatic, 2, -0.8, 0.79, OutsideRange::Silent);
  const double p1[3] = { -0.1, 0.2, 0.3 };
  const double p2[3] = { 3.1, 0.7, 0.45 };
  MarchReport report;
  const auto areas = MarchExact(grid, mapping, p1, p2, report);
  const double L = Length(p1, p2);
  const double dx = p2[0] - p1[0];

  // All crossings x in (0, 3) with the degree that starts there.
  const int n = mapping.NumberOfDegrees();
  std::vector<std::pair<double, int>> crossings;
  for (int m = 0; m <= n; ++m)
  {
    const double a = std::asin(mapping.Threshold(m)) / k;
    for (int period = -1; period <= 6; ++period)
    {
      const double up = (a * k + 2.0 * Pi * period) / k;  // f rising through T_m
      const double down = (Pi - a * k + 2.0 * Pi * period) / k; // f falling through T_m
      if (up > 0.0 && up < 3.0)
      {
        crossings.push_back({ up, m < n ? m : SilentDegree });
      }
      if (down > 0.0 && down < 3.0)
      {
        crossings.push_back({ down, m > 0 ? m - 1 : SilentDegree });
      }
    }
  }
  std::sort(crossings.begin(), crossings.end());
  std::vector<Expected> expected;
  expected.push_back({ report.entry, mapping.Degree(0.0) }); // sin(0) = 0 at the entry face
  EXPECT_GT(crossings.size(), 200u);
  for (const auto& cr : crossings)
  {
    expected.push_back({ (cr.first - p1[0]) / dx * L, cr.second });
  }
  SineResult result;
  result.maxError = CompareBoundaries(areas, expected, mapping, report);
  result.bound = 1.5 * (h * h * k * k / 8.0) / (0.6 * k) * (L / dx);
  if (areas.size() == expected.size())
  {
    double sum = 0.0;
    for (std::size_t i = 1; i < areas.size(); ++i)
    {
      const double e = std::fabs(areas[i].start - expected[i].start);
      sum += e * e;
    }
    result.rmsError = std::sqrt(sum / static_cast<double>(areas.size() - 1));
  }
  return result;
}
} // namespace

TEST(MarchExactSine, ArcsinCrossingsConvergeSecondOrder)
{
  std::vector<SineResult> results;
  for (int cells : { 48, 96, 192 })
  {
    results.push_back(SineErrors(cells));
    char label[160];
    std::snprintf(label, sizeof label, "sine h = 3/%d: max |D_i - exact|", cells);
    Measured(label, results.back().maxError);
    std::snprintf(label, sizeof label, "sine h = 3/%d: rms |D_i - exact|", cells);
    Measured(label, results.back().rmsError);
    std::snprintf(label, sizeof label, "sine h = 3/%d: max error / derived bound", cells);
    Measured(label, results.back().maxError / results.back().bound);
    EXPECT_LE(results.back().maxError, results.back().bound) << "cells " << cells;
  }
  for (std::size_t i = 1; i < results.size(); ++i)
  {
    const double ratio = results[i - 1].rmsError / results[i].rmsError;
    Measured("sine rms error ratio when h halves", ratio);
    // O(h^2): 4 per halving. One crossing's error is h^2 |f''| s (1 - s) / (2 |f'|) to
    // leading order (s: its position in the cell); over ~240 crossings spread over all s the
    // rms follows h^2 up to a few per cent plus the O(h^3) term, so [3.5, 4.5] accepts second
    // order and rejects first (2) or third (8).
    EXPECT_GE(ratio, 3.5);
    EXPECT_LE(ratio, 4.5);
  }
}

// ---- Fixed step --------------------------------------------------------------------------

TEST(MarchFixedStep, ErrorAtMostHalfAStepAndExactMarchBeatsIt)
{
  // Unit voxels; f = x is exactly trilinear, so the exact march and the analytic sampler
  // describe the same field.
  RegularGrid grid;
  grid.dims[0] = 33;
  grid.dims[1] = 5;
  grid.dims[2] = 5;
  grid.value = [](int i, int, int) { return static_cast<double>(i); };
  // 7 degrees over [2.3, 29.7]: each 3.9 voxels wide, wider than the largest step, so no
  // step can skip a degree and the two marches have the same areas.
  const ScaleMapping mapping = MakeMapping(Scale::Major, 1, 2.3, 29.7, OutsideRange::Silent);
  const double p1[3] = { -2.0, 0.4, 3.6 };
  const double p2[3] = { 34.0, 3.7, 0.5 };
  const double L = Length(p1, p2);
  const double dx = p2[0] - p1[0];

  MarchReport exactReport;
  const auto exact = MarchExact(grid, mapping, p1, p2, exactReport);
  std::vector<Expected> expected;
  expected.push_back({ exactReport.entry, SilentDegree });
  for (int d = 0; d <= 7; ++d)
  {
    expected.push_back({ (mapping.Threshold(d) - p1[0]) / dx * L, d < 7 ? d : SilentDegree });
  }
  const double exactError = CompareBoundaries(exact, expected, mapping, exactReport);
  Measured("fixed-step test ramp, exact march: max |D_i - exact|", exactError);

  const auto sample = [&](double distance) { return p1[0] + distance / L * dx; };
  for (int level = 0; level <= 6; ++level)
  {
    const double h = std::ldexp(1.0, -level); // 1, 1/2, ..., 1/64 voxel
    MarchReport report;
    std::string error;
    const auto areas = MarchFixedStep(sample, mapping, exactReport.entry, exactReport.exit, h,
      1000000, report, error);
    EXPECT_TRUE(error.empty()) << error;
    EXPECT_EQ(report.cellsVisited, static_cast<std::int64_t>(
                                     std::ceil((exactReport.exit - exactReport.entry) / h)));
    const double err = CompareBoundaries(areas, expected, mapping, report);
    char label[128];
    std::snprintf(label, sizeof label, "fixed step h = 1/%d voxel: max |D_i - exact|", 1 << level);
    Measured(label, err);
    // The two samples around a crossing are at most h apart and bracket it (f is monotonic
    // along the ray), so the midpoint is within h/2; 1e-12 L allows for rounding.
    EXPECT_LE(err, 0.5 * h + 1e-12 * L) << "h = " << h;
    EXPECT_LT(exactError, err) << "h = " << h;
  }
}

TEST(MarchFixedStep, SamplePositionsAndClampedLastSample)
{
  // Record where the samples are taken: entry + (k + 1/2) h, the last one clamped to exit.
  const ScaleMapping mapping = MakeMapping(Scale::Major, 1, 0.0, 1.0);
  std::vector<double> where;
  MarchReport report;
  std::string error;
  const auto areas = MarchFixedStep(
    [&](double d) {
      where.push_back(d);
      return 0.5;
    },
    mapping, 2.0, 4.5, 0.75, 100, report, error);
  ASSERT_TRUE(error.empty()) << error;
  // ceil(2.5 / 0.75) = 4 samples: 2.375, 3.125, 3.875, and 4.625 clamped to 4.5 (all exact
  // in binary, so compared exactly).
  ASSERT_EQ(where.size(), 4u);
  EXPECT_EQ(where[0], 2.375);
  EXPECT_EQ(where[1], 3.125);
  EXPECT_EQ(where[2], 3.875);
  EXPECT_EQ(where[3], 4.5);
  ASSERT_EQ(areas.size(), 1u);
  EXPECT_EQ(areas[0].start, 2.0);
  EXPECT_EQ(areas[0].end, 4.5);
  EXPECT_EQ(areas[0].degree, 3);
  EXPECT_TRUE(report.hit);
}

TEST(MarchFixedStep, RejectsBadStepsAndTooManySamples)
{
  const ScaleMapping mapping = MakeMapping(Scale::Major, 1, 0.0, 1.0);
  const auto sample = [](double) { return 0.5; };
  for (double step : { 0.0, -1.0, NaN, std::numeric_limits<double>::infinity() })
  {
    MarchReport report;
    std::string error;
    const auto areas = MarchFixedStep(sample, mapping, 0.0, 10.0, step, 1000, report, error);
    EXPECT_TRUE(areas.empty()) << step;
    EXPECT_FALSE(error.empty()) << step;
    EXPECT_FALSE(report.hit);
  }
  MarchReport report;
  std::string error;
  auto areas = MarchFixedStep(sample, mapping, 0.0, 10.0, 0.001, 1000, report, error);
  EXPECT_TRUE(areas.empty());
  EXPECT_EQ(error,
    "the fixed step 0.001 would need 10000 samples, more than the limit 1000; use a larger step");
  // A step so small the count does not fit any integer still gives the message, not a crash.
  areas = MarchFixedStep(sample, mapping, 0.0, 1e10, 1e-300, 1000, report, error);
  EXPECT_TRUE(areas.empty());
  EXPECT_NE(error.find("more than the limit 1000"), std::string::npos) << error;
  // Exactly at the limit is allowed.
  areas = MarchFixedStep(sample, mapping, 0.0, 7.8125, 0.0078125, 1000, report, error);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(report.cellsVisited, 1000);
  // An empty interval is a miss, not an error.
  areas = MarchFixedStep(sample, mapping, 5.0, 5.0, 0.1, 1000, report, error);
  EXPECT_TRUE(areas.empty());
  EXPECT_TRUE(error.empty());
  EXPECT_FALSE(report.hit);
}

TEST(MarchFixedStep, NonFiniteSamplesFollowThePolicy)
{
  const ScaleMapping mapping = MakeMapping(Scale::Major, 1, 0.0, 7.0, OutsideRange::Silent);
  // f = distance except NaN on [3, 5): samples at 0.5, 1.5, ..., 9.5.
  const auto sample = [](double d) { return (d >= 3.0 && d < 5.0) ? NaN : d; };
  MarchReport report;
  std::string error;
  const auto areas = MarchFixedStep(sample, mapping, 0.0, 10.0, 1.0, 100, report, error);
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_EQ(report.nonFiniteCells, 2);
  // Degrees 0 | 1 | 2 | silent (NaN) | 5 | 6 | silent (>7): boundaries halfway between samples.
  const std::vector<Expected> expected = { { 0.0, 0 }, { 1.0, 1 }, { 2.0, 2 }, { 3.0, SilentDegree },
    { 5.0, 5 }, { 6.0, 6 }, { 7.0, SilentDegree } };
  EXPECT_EQ(CompareBoundaries(areas, expected, mapping, report), 0.0); // all exact halves
}

// ---- Misses ------------------------------------------------------------------------------

TEST(MarchExactMiss, OutsideCornerEdgeFaceTouchAndZeroLength)
{
  RegularGrid grid;
  grid.dims[0] = grid.dims[1] = grid.dims[2] = 5; // box [0, 4]^3
  grid.value = [](int i, int j, int k) { return 0.1 * (i + j + k); };
  const ScaleMapping mapping = MakeMapping(Scale::Major, 1, 0.0, 1.2);
  const double bounds[6] = { 0, 4, 0, 4, 0, 4 };
  const double cases[][2][3] = {
    { { -2, -2, -2 }, { -1, 6, 6 } },       // entirely at x < 0
    { { -1, 1, -1 }, { 1, -1, 1 } },        // touches the corner (0, 0, 0) only
    { { -1, 1, 2 }, { 1, -1, 2 } },         // touches the edge x = y = 0 at one point
    { { -1, 2, 2 }, { 0, 2, 2 } },          // ends on the face x = 0
    { { 4, 2, 2 }, { 6, 3, 1 } },           // starts on the face x = 4, goes outwards
    { { 2, 2, 2 }, { 2, 2, 2 } },           // zero length, inside
    { { 1, 1, -1e-9 }, { 3, 3, -1e-9 } },   // parallel to the face z = 0, just outside it
    { { 5, 5, 5 }, { 9, 9, 9 } },           // pointing away
  };
  int index = 0;
  for (const auto& c : cases)
  {
    double t0 = -1;
    double t1 = -1;
    EXPECT_FALSE(ClipSegmentToBox(c[0], c[1], bounds, t0, t1)) << "case " << index;
    MarchReport report;
    report.hit = true; // must be reset by the march
    const auto areas = MarchExact(grid, mapping, c[0], c[1], report);
    EXPECT_FALSE(report.hit) << "case " << index;
    EXPECT_TRUE(areas.empty()) << "case " << index;
    EXPECT_EQ(report.cellsVisited, 0) << "case " << index;
    ++index;
  }
}

// ---- Non-finite cells --------------------------------------------------------------------

namespace
{
std::vector<ModalArea> MarchWithHoles(OutsideRange policy, MarchReport& report, ScaleMapping& mapping)
{
  // f = x on 11 x 2 x 2 unit points, NaN at point (5,0,0) and +Inf at (8,1,1). The ray runs
  // along x through y = z = 1/2, so cells 4, 5 (NaN) and 7, 8 (Inf) have a non-finite corner.
  RegularGrid grid;
  grid.dims[0] = 11;
  grid.dims[1] = 2;
  grid.dims[2] = 2;
  grid.value = [](int i, int j, int k) {
    if (i == 5 && j == 0 && k == 0)
    {
      return NaN;
    }
    if (i == 8 && j == 1 && k == 1)
    {
      return std::numeric_limits<double>::infinity();
    }
    return static_cast<double>(i);
  };
  // 7 degrees on [0, 10]: thresholds at 10 n / 7.
  mapping = MakeMapping(Scale::Major, 1, 0.0, 10.0, policy);
  const double p1[3] = { -1, 0.5, 0.5 };
  const double p2[3] = { 11, 0.5, 0.5 };
  return MarchExact(grid, mapping, p1, p2, report);
}
} // namespace

TEST(MarchExactNonFinite, PolicyAppliesToWholeCellsAndIsCounted)
{
  for (OutsideRange policy : { OutsideRange::Tonic, OutsideRange::Silent, OutsideRange::Clamp })
  {
    MarchReport report;
    ScaleMapping mapping;
    const auto areas = MarchWithHoles(policy, report, mapping);
    EXPECT_EQ(report.nonFiniteCells, 4) << OutsideRangeName(policy);
    const int hole = mapping.Map(NaN).degree; // 0 for Tonic and Clamp, -1 for Silent
    EXPECT_EQ(hole, policy == OutsideRange::Silent ? SilentDegree : 0);
    // Distances from p1 (x = -1): x = d - 1. Areas: [0, 10/7) 0, [10/7, 20/7) 1, [20/7, 4) 2,
    // [4, 6) hole, [6, 7) 4 (since 40/7 < 6 < 7 < 50/7), [7, 9) hole, [9, 10] 6 (60/7 < 9).
    const std::vector<Expected> expected = { { 1.0, 0 }, { 1.0 + 10.0 / 7.0, 1 },
      { 1.0 + 20.0 / 7.0, 2 }, { 5.0, hole }, { 7.0, 4 }, { 8.0, hole }, { 10.0, 6 } };
    // Closed forms from exactly representable corner values: only rounding, 1e-13 of the
    // 12-unit ray.
    EXPECT_LE(CompareBoundaries(areas, expected, mapping, report), 1e-13 * 12)
      << OutsideRangeName(policy);
    for (const auto& a : areas)
    {
      EXPECT_TRUE(std::isfinite(a.start) && std::isfinite(a.end));
      EXPECT_TRUE(std::isfinite(a.frequency));
      if (a.degree == SilentDegree)
      {
        EXPECT_EQ(a.key, SilentKey);
        EXPECT_EQ(a.frequency, 0.0);
      }
    }
  }
}

TEST(MarchExactNonFinite, AllNaNGridIsOneAreaOfThePolicy)
{
  RegularGrid grid;
  grid.dims[0] = grid.dims[1] = grid.dims[2] = 4;
  grid.value = [](int, int, int) { return NaN; };
  const ScaleMapping mapping = MakeMapping(Scale::Major, 1, 0.0, 1.0, OutsideRange::Tonic);
  const double p1[3] = { -1, 0.2, 0.3 };
  const double p2[3] = { 4, 2.7, 2.9 };
  MarchReport report;
  const auto areas = MarchExact(grid, mapping, p1, p2, report);
  ASSERT_EQ(areas.size(), 1u);
  EXPECT_EQ(areas[0].degree, 0);
  EXPECT_EQ(areas[0].key, mapping.Keys()[0]);
  EXPECT_EQ(report.nonFiniteCells, report.cellsVisited);
  EXPECT_GT(report.cellsVisited, 3);
}

// ---- A million modal areas ---------------------------------------------------------------

TEST(MarchExactMillion, ZigzagFieldGivesAnalyticCountOfModalAreas)
{
  // A 1D grid (dims n x 1 x 1: two flat axes) holding a zigzag: sweeps of C = 7 cells going
  // linearly from lo to hi and back. Chromatic, 10 octaves, tonic key 0: 120 degrees over
  // [0, 1], dd = 1/120; lo = dd/4 and hi = 1 - dd/4 lie inside the first and last degree, so
  // every sweep crosses thresholds 1 .. 119 once: 1 + 119 S areas for S sweeps.
  const int C = 7;
  const int S = 8500;
  const double dd = 1.0 / 120.0;
  const double lo = 0.25 * dd;
  const double hi = 1.0 - 0.25 * dd;
  RegularGrid grid;
  grid.dims[0] = C * S + 1;
  grid.value = [=](int i, int, int) {
    const int phase = i % (2 * C);
    const int up = phase <= C ? phase : 2 * C - phase;
    return lo + (hi - lo) * (static_cast<double>(up) / C);
  };
  const ScaleMapping mapping = MakeMapping(Scale::Chromatic, 10, 0.0, 1.0, OutsideRange::Silent, 0);
  ASSERT_EQ(mapping.NumberOfDegrees(), 120);
  const double p1[3] = { -0.5, 0.0, 0.0 }; // in the plane y = z = 0 of the data
  const double p2[3] = { C * S + 0.5, 0.0, 0.0 };
  MarchReport report;
  const auto areas = MarchExact(grid, mapping, p1, p2, report);
  const std::size_t expectedCount = 1 + 119 * static_cast<std::size_t>(S);
  ASSERT_EQ(areas.size(), expectedCount);
  EXPECT_GE(areas.size(), 1000000u);
  EXPECT_EQ(report.cellsVisited, C * S);

  // Analytic boundaries: in sweep s, threshold n is crossed at x = s C + C (T_n - lo)/(hi - lo)
  // rising (s even) and at (s + 1) C - C (T_n - lo)/(hi - lo) falling (s odd). Distance = x + 0.5.
  double worst = 0.0;
  std::size_t index = 1;
  bool increasing = true;
  bool degreesOk = areas[0].degree == 0 && areas[0].start == 0.5;
  for (int s = 0; s < S; ++s)
  {
    const bool rising = s % 2 == 0;
    for (int m = 1; m <= 119; ++m)
    {
      const int n = rising ? m : 120 - m;
      const double fraction = (mapping.Threshold(n) - lo) / (hi - lo);
      const double x = rising ? s * C + C * fraction : (s + 1) * C - C * fraction;
      const ModalArea& a = areas[index];
      worst = std::max(worst, std::fabs(a.start - (x + 0.5)));
      degreesOk = degreesOk && a.degree == (rising ? n : n - 1) && a.key == a.degree;
      increasing = increasing && a.start > areas[index - 1].start && a.start < a.end &&
        areas[index - 1].end == a.start;
      ++index;
    }
  }
  EXPECT_TRUE(increasing);
  EXPECT_TRUE(degreesOk);
  const double length = Length(p1, p2);
  Measured("zigzag 1e6 areas: max |D_i - exact| / length", worst / length);
  // Same 1e-12-of-the-ray budget as the ramp: the zigzag is linear inside each cell.
  EXPECT_LE(worst, 1e-12 * length);
}

// ---- Random trilinear field: self-consistency --------------------------------------------

namespace
{
// Direct trilinear interpolation at a world point, independent of the marcher's cubic.
double Trilinear(const std::vector<double>& v, const int dims[3], double x, double y, double z)
{
  const double g[3] = { x, y, z };
  int c[3];
  double u[3];
  for (int a = 0; a < 3; ++a)
  {
    c[a] = std::min(std::max(static_cast<int>(std::floor(g[a])), 0), dims[a] - 2);
    u[a] = g[a] - c[a];
  }
  auto at = [&](int i, int j, int k) { return v[(k * dims[1] + j) * dims[0] + i]; };
  double result = 0.0;
  for (int di = 0; di < 2; ++di)
    for (int dj = 0; dj < 2; ++dj)
      for (int dk = 0; dk < 2; ++dk)
      {
        const double w = (di ? u[0] : 1 - u[0]) * (dj ? u[1] : 1 - u[1]) * (dk ? u[2] : 1 - u[2]);
        result += w * at(c[0] + di, c[1] + dj, c[2] + dk);
      }
  return result;
}
} // namespace

TEST(MarchExactRandom, DegreeOfEveryAreaMatchesTheInterpolatedField)
{
  // A random (strongly non-linear) trilinear field: between the boundaries the march reports,
  // mapping.Degree of the directly interpolated field must equal the area's degree. Points
  // closer than 1e-9 L to a boundary are skipped: there the two evaluations may round to
  // opposite sides of a threshold (value rounding ~1e-16 over slopes ~10/L moves the
  // crossing by ~1e-15 L, so 1e-9 L is a wide margin).
  const int dims[3] = { 7, 6, 5 };
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> values(dims[0] * dims[1] * dims[2]);
  for (double& v : values)
  {
    v = unit(rng);
  }
  RegularGrid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.dims[a] = dims[a];
  }
  grid.value = [&](int i, int j, int k) { return values[(k * dims[1] + j) * dims[0] + i]; };
  const ScaleMapping mapping = MakeMapping(Scale::Major, 2, 0.1, 0.9, OutsideRange::Silent);
  std::uniform_real_distribution<double> coord(-1.0, 7.0);
  // First some rays on grid lines and planes, backwards and forwards (cell faces, edges and
  // the box's faces are where a DDA goes wrong), then random ones.
  const double special[][6] = { { 6.5, 2, 3, -1, 2, 3 }, { -1, 2, 3, 6.5, 2, 3 },
    { 3, 5, 4, 3, -1, 0 }, { 0, 0, 0, 6, 5, 4 }, { 6, 5, 4, 0, 0, 0 }, { 6, 5, 0, -1, -1, 0 },
    { 2, 7, 4, 2, -2, 4 }, { 6, 0.5, 1.5, 6, 4.5, 3.5 }, { 1.5, 2.5, 4, 5.5, 0.5, 4 } };
  const int specialCount = static_cast<int>(sizeof special / sizeof special[0]);
  int checked = 0;
  for (int ray = 0; ray < 40 + specialCount; ++ray)
  {
    double p1[3];
    double p2[3];
    for (int a = 0; a < 3; ++a)
    {
      p1[a] = ray < specialCount ? special[ray][a] : coord(rng);
      p2[a] = ray < specialCount ? special[ray][3 + a] : coord(rng);
    }
    MarchReport report;
    const auto areas = MarchExact(grid, mapping, p1, p2, report);
    if (!report.hit)
    {
      EXPECT_TRUE(areas.empty());
      continue;
    }
    ASSERT_FALSE(areas.empty());
    const double L = Length(p1, p2);
    EXPECT_EQ(areas.front().start, report.entry);
    EXPECT_EQ(areas.back().end, report.exit);
    for (std::size_t i = 0; i < areas.size(); ++i)
    {
      EXPECT_LT(areas[i].start, areas[i].end);
      if (i > 0)
      {
        EXPECT_EQ(areas[i - 1].end, areas[i].start);
        EXPECT_FALSE(areas[i - 1].key == areas[i].key && areas[i - 1].degree == areas[i].degree)
          << "unmerged neighbours";
      }
    }
    std::size_t current = 0;
    for (int sample = 0; sample <= 2000; ++sample)
    {
      const double d = report.entry + (report.exit - report.entry) * sample / 2000.0;
      while (current + 1 < areas.size() && d >= areas[current].end)
      {
        ++current;
      }
      if (std::fabs(d - areas[current].start) < 1e-9 * L || std::fabs(d - areas[current].end) < 1e-9 * L)
      {
        continue;
      }
      const double t = d / L;
      const double f = Trilinear(values, dims, p1[0] + t * (p2[0] - p1[0]),
        p1[1] + t * (p2[1] - p1[1]), p1[2] + t * (p2[2] - p1[2]));
      EXPECT_EQ(mapping.Degree(f), areas[current].degree) << "ray " << ray << " d " << d;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30000);
}

// ---- CubicRootsInInterval ----------------------------------------------------------------

namespace
{
std::vector<double> Roots(double a, double b, double c, double d, double value, double lo, double hi)
{
  std::vector<double> roots = { 42.0 }; // must be cleared
  CubicRootsInInterval(a, b, c, d, value, lo, hi, roots);
  EXPECT_TRUE(std::is_sorted(roots.begin(), roots.end()));
  EXPECT_TRUE(std::adjacent_find(roots.begin(), roots.end()) == roots.end()) << "duplicate root";
  return roots;
}
} // namespace

TEST(CubicRoots, SimpleRoots)
{
  // (t-1)(t-2)(t-3): exact coefficients, well separated simple roots: a few ulps (4e-16 * 3).
  auto r = Roots(1, -6, 11, -6, 0, 0, 4);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0], 1.0, 4 * Eps);
  EXPECT_NEAR(r[1], 2.0, 8 * Eps);
  EXPECT_NEAR(r[2], 3.0, 12 * Eps);
  // Only the roots inside the interval.
  r = Roots(1, -6, 11, -6, 0, 1.5, 2.5);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], 2.0, 8 * Eps);
  // Negative leading coefficient and a value: -t^3 = -8 -> t = 2.
  r = Roots(-1, 0, 0, 0, -8, -5, 5);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], 2.0, 4 * Eps);
  // t^3 = 2 on [0, 2]: cbrt(2), to an ulp or two.
  r = Roots(1, 0, 0, 0, 2, 0, 2);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], std::cbrt(2.0), 4 * Eps);
}

TEST(CubicRoots, RootsAtTheIntervalEnds)
{
  // p(1) and p(3) evaluate to exactly 0, so both ends are roots, each reported once.
  auto r = Roots(1, -6, 11, -6, 0, 1, 3);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], 1.0);
  EXPECT_NEAR(r[1], 2.0, 8 * Eps);
  EXPECT_EQ(r[2], 3.0);
  // A degenerate interval [2, 2] on a root.
  r = Roots(1, -6, 11, -6, 0, 2, 2);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], 2.0);
  // Linear root at lo.
  r = Roots(0, 0, 2, -1, 0, 0.5, 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], 0.5);
}

TEST(CubicRoots, TripleAndDoubleRoots)
{
  // (t - 1/2)^3 with exact coefficients: the critical point is exactly 1/2, where p == 0:
  // one root, exactly.
  auto r = Roots(1, -1.5, 0.75, -0.125, 0, 0, 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], 0.5);
  // (t - 0.3)^3 with rounded coefficients: a triple root is ill-conditioned, a coefficient
  // perturbation of eps moves it by ~ cbrt(eps) = 6e-6; accept 1..3 roots within 2e-5.
  r = Roots(1, -0.9, 0.27, -0.027, 0, 0, 1);
  ASSERT_GE(r.size(), 1u);
  ASSERT_LE(r.size(), 3u);
  for (double x : r)
  {
    EXPECT_NEAR(x, 0.3, 2e-5);
  }
  // Double root touching the value: (t-1)^2 (t-3) = t^3 - 5t^2 + 7t - 3. p(1) == 0 exactly
  // at the critical point t = 1: reported once. On [0, 2] only that root; on [0, 4] also 3.
  r = Roots(1, -5, 7, -3, 0, 0, 2);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], 1.0);
  r = Roots(1, -5, 7, -3, 0, 0, 4);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0], 1.0);
  EXPECT_NEAR(r[1], 3.0, 12 * Eps);
  // The same quadratic touching: (t-1)^2 = 0.
  r = Roots(0, 1, -2, 1, 0, -3, 3);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], 1.0);
  // A value just below the minimum of (t-1)^2: no root.
  r = Roots(0, 1, -2, 1, -1e-12, -3, 3);
  EXPECT_TRUE(r.empty());
}

TEST(CubicRoots, QuadraticLinearAndConstant)
{
  // a == 0: t^2 - 3t + 2.
  auto r = Roots(0, 1, -3, 2, 0, 0, 5);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0], 1.0, 4 * Eps);
  EXPECT_NEAR(r[1], 2.0, 4 * Eps);
  // t^2 = 2: sqrt(2) to an ulp or two.
  r = Roots(0, 1, 0, 0, 2, 0, 2);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], std::sqrt(2.0), 4 * Eps);
  // a == b == 0: 3t + 1 = 0 -> -1/3 in [-1, 0], none in [0, 1].
  r = Roots(0, 0, 3, 1, 0, -1, 0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], -1.0 / 3.0, 2 * Eps);
  EXPECT_TRUE(Roots(0, 0, 3, 1, 0, 0, 1).empty());
  // Constant: never a root, even when equal to the value.
  EXPECT_TRUE(Roots(0, 0, 0, 5, 5, 0, 1).empty());
  EXPECT_TRUE(Roots(0, 0, 0, 5, 4, 0, 1).empty());
  EXPECT_TRUE(Roots(0, 0, 0, 0, 0, 0, 1).empty());
}

TEST(CubicRoots, HugeAndTinyScales)
{
  // The equation scaled by 1e300 or 1e-300 has the same roots (the solver rescales exactly by
  // a power of two; without it 1e300 t^3 overflows and 1e-300 t^3 underflows to zero).
  for (double s : { 1e300, 1e-300, 1e-310 })
  {
    auto r = Roots(s, -6 * s, 11 * s, -6 * s, 0, 0, 4);
    ASSERT_EQ(r.size(), 3u) << s;
    // Rounded coefficients (6e300 is not exact): simple roots move by cond * eps ~ 1e-14.
    EXPECT_NEAR(r[0], 1.0, 1e-13) << s;
    EXPECT_NEAR(r[1], 2.0, 1e-13) << s;
    EXPECT_NEAR(r[2], 3.0, 1e-13) << s;
  }
  // Roots 1e6, 2e6, 3e6 (exact coefficients): relative 1e-14 (a few ulps of slack).
  auto r = Roots(1, -6e6, 11e12, -6e18, 0, 0, 4e6);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0], 1e6, 1e-14 * 1e6);
  EXPECT_NEAR(r[1], 2e6, 1e-14 * 2e6);
  EXPECT_NEAR(r[2], 3e6, 1e-14 * 3e6);
  // Roots 1e-6, 2e-6, 3e-6 (rounded coefficients): relative 1e-12 (cond * eps ~ 1e-14).
  r = Roots(1, -6e-6, 11e-12, -6e-18, 0, 0, 4e-6);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0], 1e-6, 1e-12 * 1e-6);
  EXPECT_NEAR(r[1], 2e-6, 1e-12 * 2e-6);
  EXPECT_NEAR(r[2], 3e-6, 1e-12 * 3e-6);
}

TEST(CubicRoots, RandomCubicsWithKnownRoots)
{
  // a (t - r1)(t - r2)(t - r3) with roots at least 0.05 apart in [-1, 1] and |a| in
  // [1e-3, 1e3]: the roots are well conditioned (|p'| >= |a| 0.05^2 at a root), so the
  // coefficient rounding moves them by ~ eps |a| / (|a| 0.0025) ~ 1e-13 at most.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> root(-1.0, 1.0);
  std::uniform_real_distribution<double> expo(-3.0, 3.0);
  int tested = 0;
  while (tested < 2000)
  {
    double r[3] = { root(rng), root(rng), root(rng) };
    std::sort(r, r + 3);
    if (r[1] - r[0] < 0.05 || r[2] - r[1] < 0.05)
    {
      continue;
    }
    const double a = std::pow(10.0, expo(rng)) * (tested % 2 ? -1.0 : 1.0);
    const double b = -a * (r[0] + r[1] + r[2]);
    const double c = a * (r[0] * r[1] + r[0] * r[2] + r[1] * r[2]);
    const double d = -a * r[0] * r[1] * r[2];
    const auto found = Roots(a, b, c, d, 0.0, -1.5, 1.5);
    ASSERT_EQ(found.size(), 3u) << tested;
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(found[i], r[i], 1e-12) << tested;
    }
    ++tested;
  }
}

TEST(CubicRoots, BadInputGivesNoRoots)
{
  EXPECT_TRUE(Roots(1, 0, 0, 0, 0, 1, -1).empty()); // lo > hi
  EXPECT_TRUE(Roots(NaN, 0, 0, 0, 0, -1, 1).empty());
  EXPECT_TRUE(Roots(1, 0, 0, 0, NaN, -1, 1).empty());
  EXPECT_TRUE(Roots(1, 0, 0, 0, 0, NaN, 1).empty());
}

// ---- Progress and abort ------------------------------------------------------------------

namespace
{
RegularGrid LongLine(int cells)
{
  RegularGrid grid;
  grid.dims[0] = cells + 1;
  grid.value = [](int i, int, int) { return (i % 10) / 10.0; };
  return grid;
}
} // namespace

TEST(MarchProgress, AbortStopsTheMarch)
{
  const RegularGrid grid = LongLine(100000);
  const ScaleMapping mapping = MakeMapping(Scale::Major, 1, 0.0, 1.0);
  const double p1[3] = { -1, 0, 0 };
  const double p2[3] = { 100001, 0, 0 };
  MarchReport report;
  int calls = 0;
  const auto areas = MarchExact(grid, mapping, p1, p2, report, [&](double) {
    ++calls;
    return false;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(report.aborted);
  EXPECT_TRUE(report.hit);
  EXPECT_EQ(report.cellsVisited, 4096); // stopped at the first progress call
  ASSERT_FALSE(areas.empty());
  // Where the march stopped: the face x = 4096, distance 4097 (up to the rounding of t).
  EXPECT_NEAR(areas.back().end, 1.0 + 4096.0, 1e-9);
  EXPECT_LT(areas.back().end, report.exit);

  // A callback that lets it finish sees increasing fractions in (0, 1], one per 4096 cells.
  std::vector<double> fractions;
  MarchReport full;
  MarchExact(grid, mapping, p1, p2, full, [&](double f) {
    fractions.push_back(f);
    return true;
  });
  EXPECT_FALSE(full.aborted);
  EXPECT_EQ(full.cellsVisited, 100000);
  EXPECT_EQ(fractions.size(), 100000u / 4096u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_GT(fractions.front(), 0.0);
  EXPECT_LE(fractions.back(), 1.0);

  // The fixed-step march aborts the same way.
  MarchReport fixedReport;
  std::string error;
  const auto fixed = MarchFixedStep([](double d) { return std::fmod(d, 1.0); }, mapping, 0.0,
    100000.0, 1.0, 1000000, fixedReport, error, [](double) { return false; });
  EXPECT_TRUE(error.empty());
  EXPECT_TRUE(fixedReport.aborted);
  EXPECT_EQ(fixedReport.cellsVisited, 4096);
  ASSERT_FALSE(fixed.empty());
  EXPECT_LT(fixed.back().end, 100000.0);
}

// ---- Clip --------------------------------------------------------------------------------

TEST(ClipSegmentToBox, AxisParallelRays)
{
  const double bounds[6] = { 0, 5, 0, 5, 0, 5 };
  double t0 = 0;
  double t1 = 0;
  const double a1[3] = { -1, 2, 3 };
  const double a2[3] = { 6, 2, 3 };
  ASSERT_TRUE(ClipSegmentToBox(a1, a2, bounds, t0, t1));
  // 1/7 and 6/7 to an ulp (a single division each).
  EXPECT_NEAR(t0, 1.0 / 7.0, Eps);
  EXPECT_NEAR(t1, 6.0 / 7.0, Eps);
  // Backwards along y.
  const double b1[3] = { 2, 9, 3 };
  const double b2[3] = { 2, -1, 3 };
  ASSERT_TRUE(ClipSegmentToBox(b1, b2, bounds, t0, t1));
  EXPECT_NEAR(t0, 0.4, Eps);
  EXPECT_NEAR(t1, 0.9, Eps);
  // Entirely inside: the whole segment.
  const double c1[3] = { 1, 1, 1 };
  const double c2[3] = { 4, 1, 1 };
  ASSERT_TRUE(ClipSegmentToBox(c1, c2, bounds, t0, t1));
  EXPECT_EQ(t0, 0.0);
  EXPECT_EQ(t1, 1.0);
  // Parallel to x but outside in z.
  const double d1[3] = { -1, 2, 6 };
  const double d2[3] = { 6, 2, 6 };
  EXPECT_FALSE(ClipSegmentToBox(d1, d2, bounds, t0, t1));
}

TEST(ClipSegmentToBox, RaysInAFaceOrAlongAnEdge)
{
  const double bounds[6] = { 0, 5, 0, 5, 0, 5 };
  double t0 = 0;
  double t1 = 0;
  // In the face z = 0, oblique in x and y.
  const double a1[3] = { -1, 1, 0 };
  const double a2[3] = { 6, 4, 0 };
  ASSERT_TRUE(ClipSegmentToBox(a1, a2, bounds, t0, t1));
  EXPECT_NEAR(t0, 1.0 / 7.0, Eps);
  EXPECT_NEAR(t1, 6.0 / 7.0, Eps);
  // In the face z = 5.
  const double b1[3] = { -1, 1, 5 };
  const double b2[3] = { 6, 4, 5 };
  EXPECT_TRUE(ClipSegmentToBox(b1, b2, bounds, t0, t1));
  // Along the edge y = 0, z = 0.
  const double c1[3] = { -5, 0, 0 };
  const double c2[3] = { 5, 0, 0 };
  ASSERT_TRUE(ClipSegmentToBox(c1, c2, bounds, t0, t1));
  EXPECT_EQ(t0, 0.5);
  EXPECT_EQ(t1, 1.0);
  // In the plane of a face but beside it.
  const double d1[3] = { -1, 6, 0 };
  const double d2[3] = { 6, 7, 0 };
  EXPECT_FALSE(ClipSegmentToBox(d1, d2, bounds, t0, t1));
}

TEST(ClipSegmentToBox, FlatBoxes)
{
  // A 2D box (zero thickness in z): a ray in its plane is a hit, a ray through it a miss.
  const double bounds[6] = { 0, 4, 0, 3, 0, 0 };
  double t0 = 0;
  double t1 = 0;
  const double a1[3] = { -1, 0.5, 0 };
  const double a2[3] = { 5, 2.5, 0 };
  ASSERT_TRUE(ClipSegmentToBox(a1, a2, bounds, t0, t1));
  EXPECT_NEAR(t0, 1.0 / 6.0, Eps);
  EXPECT_NEAR(t1, 5.0 / 6.0, Eps);
  const double b1[3] = { 1, 1, -1 };
  const double b2[3] = { 2, 2, 1 };
  EXPECT_FALSE(ClipSegmentToBox(b1, b2, bounds, t0, t1));
  // A 1D box (a segment of the x axis): a ray along it hits.
  const double line[6] = { 0, 4, 0, 0, 0, 0 };
  const double c1[3] = { -2, 0, 0 };
  const double c2[3] = { 2, 0, 0 };
  ASSERT_TRUE(ClipSegmentToBox(c1, c2, line, t0, t1));
  EXPECT_EQ(t0, 0.5);
  EXPECT_EQ(t1, 1.0);
  // Inverted or NaN bounds: miss.
  const double inverted[6] = { 1, 0, 0, 1, 0, 1 };
  EXPECT_FALSE(ClipSegmentToBox(c1, c2, inverted, t0, t1));
  const double nanBounds[6] = { 0, NaN, 0, 1, 0, 1 };
  EXPECT_FALSE(ClipSegmentToBox(c1, c2, nanBounds, t0, t1));
}

TEST(MarchExactFlat, ImageInThePlaneZ0)
{
  // A 2D image: 9 x 7 x 1 points in the plane z = 0, spacing (0.5, 0.25), origin (1, -2, 0),
  // f = 2x - y (bilinear, so the interpolant is exact and crossings are closed form).
  RegularGrid grid;
  grid.dims[0] = 9;
  grid.dims[1] = 7;
  grid.dims[2] = 1;
  grid.origin[0] = 1.0;
  grid.origin[1] = -2.0;
  grid.spacing[0] = 0.5;
  grid.spacing[1] = 0.25;
  grid.spacing[2] = 7.0; // irrelevant on a flat axis
  grid.value = [](int i, int j, int) { return 2.0 * (1.0 + 0.5 * i) - (-2.0 + 0.25 * j); };
  // x in [1, 5], y in [-2, -0.5]: f in [2.5, 12].
  const ScaleMapping mapping = MakeMapping(Scale::Major, 1, 3.0, 11.0, OutsideRange::Silent);
  const double p1[3] = { 0.0, -1.9, 0.0 };
  const double p2[3] = { 6.0, -0.7, 0.0 };
  MarchReport report;
  const auto areas = MarchExact(grid, mapping, p1, p2, report);
  ASSERT_TRUE(report.hit);
  const double L = Length(p1, p2);
  // Along the ray f(t) = f(p1) + t (2 dx - dy).
  const double f1 = 2.0 * p1[0] - p1[1];
  const double df = 2.0 * (p2[0] - p1[0]) - (p2[1] - p1[1]);
  EXPECT_NEAR(report.entry, (1.0 - p1[0]) / (p2[0] - p1[0]) * L, 1e-14 * L);
  EXPECT_NEAR(report.exit, (5.0 - p1[0]) / (p2[0] - p1[0]) * L, 1e-14 * L);
  const auto expected = LinearExpected(f1, df, L, report.entry, report.exit, mapping);
  EXPECT_GE(expected.size(), 7u);
  const double err = CompareBoundaries(areas, expected, mapping, report);
  Measured("2D image z = 0: max |D_i - exact| / length", err / L);
  EXPECT_LE(err, 1e-12 * L); // exact field: rounding only, as for the 3D ramp

  // Just off the plane, or crossing it: a miss.
  const double q1[3] = { 0.0, -1.9, 1e-12 };
  const double q2[3] = { 6.0, -0.7, 1e-12 };
  EXPECT_TRUE(MarchExact(grid, mapping, q1, q2, report).empty());
  EXPECT_FALSE(report.hit);
  const double r1[3] = { 3.0, -1.0, -1.0 };
  const double r2[3] = { 3.0, -1.0, 1.0 };
  EXPECT_TRUE(MarchExact(grid, mapping, r1, r2, report).empty());
  EXPECT_FALSE(report.hit);
}

TEST(MarchExactFlat, OneDimensionalGridAndRaysOnGridPlanes)
{
  // 1D: 17 points on the x axis, f = x^2 at the points (piecewise linear in between).
  RegularGrid line;
  line.dims[0] = 17;
  line.value = [](int i, int, int) { return static_cast<double>(i * i); };
  const ScaleMapping mapping = MakeMapping(Scale::Chromatic, 1, 0.0, 256.0, OutsideRange::Silent);
  const double p1[3] = { -3.0, 0.0, 0.0 };
  const double p2[3] = { 13.0, 0.0, 0.0 };
  MarchReport report;
  auto areas = MarchExact(line, mapping, p1, p2, report);
  ASSERT_TRUE(report.hit);
  EXPECT_EQ(report.cellsVisited, 13);
  // Piecewise linear: threshold T = 256 n / 12 is crossed in cell i = floor(sqrt(T)) at
  // x = i + (T - i^2) / (2i + 1); distance = x + 3. Degrees 0.. up to f(13) = 169 < T_8.
  std::vector<Expected> expected = { { 3.0, 0 } };
  for (int n = 1; n <= 7; ++n)
  {
    const double T = mapping.Threshold(n);
    const double i = std::floor(std::sqrt(T));
    expected.push_back({ i + (T - i * i) / (2 * i + 1) + 3.0, n });
  }
  EXPECT_LE(CompareBoundaries(areas, expected, mapping, report), 1e-12 * 16); // exact pieces

  // 3D grid, f = x + y + z (trilinear-exact), rays lying in the face z = 0 and in the
  // interior grid plane y = 2 (ray exactly on cell faces): closed-form crossings.
  RegularGrid cube;
  cube.dims[0] = cube.dims[1] = cube.dims[2] = 5;
  cube.value = [](int i, int j, int k) { return static_cast<double>(i + j + k); };
  const ScaleMapping m2 = MakeMapping(Scale::Major, 1, 0.5, 11.5, OutsideRange::Silent);
  const double rays[][2][3] = { { { -1, 0.3, 0 }, { 5, 3.1, 0 } }, { { -1, 2, 0.7 }, { 5, 2, 3.9 } },
    { { -1, 2, 4 }, { 5, 3, 4 } } };
  for (const auto& ray : rays)
  {
    MarchReport r;
    const auto a = MarchExact(cube, m2, ray[0], ray[1], r);
    ASSERT_TRUE(r.hit);
    const double L = Length(ray[0], ray[1]);
    const double f1 = ray[0][0] + ray[0][1] + ray[0][2];
    const double df = (ray[1][0] - ray[0][0]) + (ray[1][1] - ray[0][1]) + (ray[1][2] - ray[0][2]);
    const auto e = LinearExpected(f1, df, L, r.entry, r.exit, m2);
    EXPECT_GE(e.size(), 4u); // at least three crossings on each ray
    const double err = CompareBoundaries(a, e, m2, r);
    EXPECT_LE(err, 1e-12 * L) << "ray in a face / on a grid plane";
  }
}
