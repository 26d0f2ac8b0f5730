// Core tests of the continuous-pitch option of the mapping (ScaleMapping::ContinuousKey) and
// of its use on rays (each modal area keeps its quantised timing and sounds at the continuous
// pitch of its mean value). Ground truth from the closed forms; no VTK.
#include "ModalSynth.h"
#include "RayMarch.h"
#include "ScaleMapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace sonicvolume;

namespace
{
ScaleMapping Make(bool continuous, double lo = 0.0, double hi = 1.0, OutsideRange outside = OutsideRange::Tonic)
{
  MappingParameters p;
  p.scale = Scale::Major;
  p.octaves = 2;
  p.tonicKey = 60;
  p.rangeMin = lo;
  p.rangeMax = hi;
  p.outside = outside;
  p.continuousPitch = continuous;
  ScaleMapping m;
  std::string error;
  EXPECT_TRUE(m.Configure(p, error)) << error;
  return m;
}

double Cents(double f1, double f2)
{
  return 1200.0 * std::log2(f2 / f1);
}
} // namespace

TEST(ContinuousPitch, KeyIsLinearFromTonicToTopDegree)
{
  // C major over two octaves: K_0 = 60, K_13 = 83; k(f) = 60 + 23 (f - lo) / (hi - lo).
  const ScaleMapping m = Make(true, 2.0, 6.0);
  EXPECT_DOUBLE_EQ(m.ContinuousKey(2.0), 60.0);
  EXPECT_DOUBLE_EQ(m.ContinuousKey(6.0), 83.0);
  EXPECT_DOUBLE_EQ(m.ContinuousKey(4.0), 71.5);
  EXPECT_NEAR(m.ContinuousFrequency(4.0), 440.0 * std::exp2((71.5 - 69.0) / 12.0), 1e-9);
  // Not quantised: a relative change of 1e-6 of the value is 23e-6 * 4 / 4 semitones.
  const double f = 5.0, df = 1e-6;
  EXPECT_NEAR(Cents(m.ContinuousFrequency(f), m.ContinuousFrequency(f + df)), 100.0 * 23.0 * df / 4.0, 1e-9);
  // Map(): quantised degree and key, continuous frequency.
  const Note note = m.Map(4.0);
  const ScaleMapping q = Make(false, 2.0, 6.0);
  EXPECT_EQ(note.degree, q.Map(4.0).degree);
  EXPECT_EQ(note.key, q.Map(4.0).key);
  EXPECT_DOUBLE_EQ(note.frequency, m.ContinuousFrequency(4.0));
  EXPECT_DOUBLE_EQ(q.Map(4.0).frequency, KeyToFrequency(q.Map(4.0).key));
  // Off by default.
  EXPECT_FALSE(MappingParameters{}.continuousPitch);
}

TEST(ContinuousPitch, OutsideRangeFollowsThePolicy)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ScaleMapping tonic = Make(true, 0, 1, OutsideRange::Tonic);
  EXPECT_DOUBLE_EQ(tonic.ContinuousKey(-3.0), 60.0);
  EXPECT_DOUBLE_EQ(tonic.ContinuousKey(7.0), 60.0);
  EXPECT_DOUBLE_EQ(tonic.ContinuousKey(nan), 60.0);
  const ScaleMapping clamp = Make(true, 0, 1, OutsideRange::Clamp);
  EXPECT_DOUBLE_EQ(clamp.ContinuousKey(-3.0), 60.0);
  EXPECT_DOUBLE_EQ(clamp.ContinuousKey(7.0), 83.0);
  EXPECT_DOUBLE_EQ(clamp.ContinuousKey(nan), 60.0);
  const ScaleMapping silent = Make(true, 0, 1, OutsideRange::Silent);
  EXPECT_EQ(silent.ContinuousFrequency(7.0), 0.0);
  EXPECT_EQ(silent.Map(7.0).frequency, 0.0);
  EXPECT_EQ(silent.ContinuousFrequency(nan), 0.0);
  // A degenerate range: the tonic.
  const ScaleMapping flat = Make(true, 2, 2);
  EXPECT_DOUBLE_EQ(flat.ContinuousKey(2.0), 60.0);
}

namespace
{
// f(x, y, z) on an n x 2 x 2 grid, spacing h.
RegularGrid Grid(int n, double h, double (*f)(double))
{
  RegularGrid g;
  g.dims[0] = n;
  g.dims[1] = 2;
  g.dims[2] = 2;
  g.spacing[0] = h;
  g.value = [f, h](int i, int, int) { return f(i * h); };
  return g;
}
double Ramp(double x) { return x; }
double Square(double x) { return x * x; }
} // namespace

TEST(ContinuousPitch, ExactMarchUsesEachAreasMeanValue)
{
  // A ramp f = x on [0, 10]: each modal area [x0, x1] has mean (x0 + x1)/2, exactly.
  const RegularGrid ramp = Grid(11, 1.0, Ramp);
  const ScaleMapping m = Make(true, 0.0, 10.0);
  const double p1[3] = { 0, 0.5, 0.5 }, p2[3] = { 10, 0.5, 0.5 };
  MarchReport report;
  const std::vector<ModalArea> areas = MarchExact(ramp, m, p1, p2, report);
  ASSERT_EQ(areas.size(), 14u);
  for (const ModalArea& a : areas)
  {
    EXPECT_NEAR(a.frequency, m.ContinuousFrequency(0.5 * (a.start + a.end)), 1e-9 * a.frequency);
  }
  // The quantised mapping still gives the degree's frequency (unchanged behaviour).
  const ScaleMapping q = Make(false, 0.0, 10.0);
  const std::vector<ModalArea> qa = MarchExact(ramp, q, p1, p2, report);
  ASSERT_EQ(qa.size(), areas.size());
  for (std::size_t k = 0; k < qa.size(); ++k)
  {
    EXPECT_EQ(qa[k].frequency, q.Frequencies()[qa[k].degree]);
    EXPECT_EQ(qa[k].key, areas[k].key);
    EXPECT_EQ(qa[k].start, areas[k].start);
  }
  // A curved field: f = x^2 sampled at x = 0..4, so the interpolant is piecewise linear; the
  // mean over each area is checked against a fine midpoint-rule integral of that interpolant.
  const RegularGrid square = Grid(5, 1.0, Square);
  const ScaleMapping ms = Make(true, 0.0, 16.0);
  const double s1[3] = { 0, 0.5, 0.5 }, s2[3] = { 4, 0.5, 0.5 };
  const std::vector<ModalArea> sa = MarchExact(square, ms, s1, s2, report);
  ASSERT_GT(sa.size(), 5u);
  for (const ModalArea& a : sa)
  {
    const int steps = 20000;
    double sum = 0.0;
    for (int k = 0; k < steps; ++k)
    {
      const double x = a.start + (k + 0.5) * (a.end - a.start) / steps;
      const int i = std::min(3, static_cast<int>(std::floor(x)));
      sum += Square(i) + (x - i) * (Square(i + 1) - Square(i));
    }
    const double expected = ms.ContinuousFrequency(sum / steps);
    EXPECT_NEAR(a.frequency, expected, 1e-7 * expected); // midpoint rule error ~ 1e-9 relative
  }
}

TEST(ContinuousPitch, FixedStepMarchAveragesItsSamples)
{
  const ScaleMapping m = Make(true, 0.0, 10.0);
  auto sample = [](double d) { return d; };
  MarchReport report;
  std::string error;
  const std::vector<ModalArea> areas = MarchFixedStep(sample, m, 0.0, 10.0, 0.01, 100000, report, error);
  ASSERT_TRUE(error.empty()) << error;
  ASSERT_EQ(areas.size(), 14u);
  for (const ModalArea& a : areas)
  {
    // Each sample weighs the stretch between midpoints: the mean of a ramp is the centre
    // within a step.
    const double expected = m.ContinuousFrequency(0.5 * (a.start + a.end));
    EXPECT_NEAR(a.frequency, expected, 1e-3 * expected);
  }
}

TEST(ContinuousPitch, TinyFieldDifferenceGivesTinyPitchDifference)
{
  // A tent 0 -> peak -> 0 along the ray, with the peak lowered by 1e-4 of the range in the
  // second field. Quantised, both rays sound the same keys. Continuous, the top area (around
  // the peak) sounds lower: its mean is between the top threshold t and the peak P, (t + P)/2
  // for a tent, so it drops by 0.5e-4 of the range = 100 * 23 * 0.5e-4 = 0.115 cents. On the
  // monotonic flanks an area between two thresholds keeps its mean (the boundaries move
  // instead): 0 cents there. (The Symmetry Probe therefore also compares over common areas.)
  const ScaleMapping m = Make(true, 0.0, 1.0);
  const double peakA = 1.0, peakB = 1.0 - 1e-4;
  auto tentA = [peakA](double d) { return peakA * (1.0 - std::fabs(d - 1.0)); };
  auto tentB = [peakB](double d) { return peakB * (1.0 - std::fabs(d - 1.0)); };
  MarchReport report;
  std::string error;
  const auto a = MarchFixedStep(tentA, m, 0.0, 2.0, 1e-6, 10000000, report, error);
  const auto b = MarchFixedStep(tentB, m, 0.0, 2.0, 1e-6, 10000000, report, error);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 27u); // 13 degrees up, the top one around the peak, 13 down
  const std::size_t top = 13;
  EXPECT_EQ(a[top].degree, 13);
  EXPECT_NEAR(Cents(a[top].frequency, b[top].frequency), -100.0 * 23.0 * 0.5e-4, 0.002);
  for (std::size_t k = 1; k + 1 < a.size(); ++k)
  {
    EXPECT_EQ(a[k].key, b[k].key);
    if (k != top)
      EXPECT_NEAR(Cents(a[k].frequency, b[k].frequency), 0.0, 1e-3) << k;
  }
}
