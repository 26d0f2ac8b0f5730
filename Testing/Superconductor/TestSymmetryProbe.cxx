// Core tests of the symmetry probe's building blocks: the exact ray integral of a trilinear
// field, the mode pairing and the summary. No VTK.
#include "SymmetryProbe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace sonicvolume;

namespace
{
// f = 1 + 2x - y + 0.5 z + 0.3 x y - 0.2 y z + 0.1 x y z: trilinear, so the grid interpolant is
// f itself and the integral along a ray is a closed-form polynomial integral.
double F(double x, double y, double z)
{
  return 1 + 2 * x - y + 0.5 * z + 0.3 * x * y - 0.2 * y * z + 0.1 * x * y * z;
}
RegularGrid Grid()
{
  RegularGrid g;
  g.dims[0] = 7;
  g.dims[1] = 5;
  g.dims[2] = 4;
  g.spacing[0] = 0.5;
  g.spacing[1] = 0.75;
  g.spacing[2] = 1.0;
  g.origin[0] = -1.0;
  g.value = [](int i, int j, int k) { return F(-1.0 + 0.5 * i, 0.75 * j, 1.0 * k); };
  return g;
}
} // namespace

TEST(IntegrateAlongRay, ExactForATrilinearField)
{
  // Inside the grid the interpolant equals f only if f is trilinear per cell AND globally;
  // this f is, so the integral must match a fine quadrature of f along the ray to ~1e-12.
  const RegularGrid g = Grid();
  const double p1[3] = { -0.9, 0.1, 0.2 }, p2[3] = { 1.8, 2.9, 2.7 };
  const double length = std::sqrt(2.7 * 2.7 + 2.8 * 2.8 + 2.5 * 2.5);
  const std::vector<double> breaks = { 0.0, 0.37 * length, 0.5 * length, length };
  std::vector<double> integrals, covered;
  std::string error;
  ASSERT_TRUE(IntegrateAlongRay(g, p1, p2, breaks, integrals, covered, error)) << error;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
  {
    // Simpson with many panels (a cubic along the ray: Simpson is exact already).
    const int n = 64;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i)
    {
      const double d = breaks[k] + (breaks[k + 1] - breaks[k]) * i / n;
      const double t = d / length;
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      sum += w * F(p1[0] + t * (p2[0] - p1[0]), p1[1] + t * (p2[1] - p1[1]), p1[2] + t * (p2[2] - p1[2]));
    }
    const double expected = sum * (breaks[k + 1] - breaks[k]) / (3.0 * n);
    EXPECT_NEAR(integrals[k], expected, 1e-12 * std::fabs(expected) + 1e-13);
    EXPECT_NEAR(covered[k], breaks[k + 1] - breaks[k], 1e-12);
  }
  // A ray that leaves the grid covers only its inside part.
  const double q1[3] = { -2.0, 1.0, 1.0 }, q2[3] = { 4.0, 1.0, 1.0 };
  ASSERT_TRUE(IntegrateAlongRay(g, q1, q2, { 0.0, 6.0 }, integrals, covered, error));
  EXPECT_NEAR(covered[0], 3.0, 1e-12); // x from -1 to 2
  // Bad input.
  EXPECT_FALSE(IntegrateAlongRay(g, p1, p2, { 1.0, 0.5 }, integrals, covered, error));
  EXPECT_FALSE(IntegrateAlongRay(g, p1, p1, { 0.0, 1.0 }, integrals, covered, error));
}

TEST(CompareModes, PairsBySequenceOrByKeyAndOnset)
{
  auto mode = [](double onset, int key, double hz) {
    Mode m;
    m.onset = onset;
    m.duration = 0.1;
    m.key = key;
    m.frequency = hz;
    return m;
  };
  const std::vector<Mode> a = { mode(0.0, 60, 261.6), mode(0.1, 62, 293.7), mode(0.2, 64, 329.6) };
  std::vector<Mode> b = a;
  b[1].frequency *= std::exp2(3.0 / 1200.0); // +3 cents
  b[2].onset += 0.004;
  ProbeSummary s;
  std::vector<ModePairing> p = CompareModes(a, b, s);
  EXPECT_TRUE(s.sameKeys);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[1].cents, 3.0, 1e-9);
  EXPECT_NEAR(p[1].beat, b[1].frequency - a[1].frequency, 1e-12);
  EXPECT_NEAR(s.maxAbsCents, 3.0, 1e-9);
  EXPECT_NEAR(s.maxAbsOnsetShift, 0.004, 1e-12);
  EXPECT_NEAR(s.rmsCents, std::sqrt(9.0 / 3.0), 1e-9);
  EXPECT_NE(s.text.find("symmetric within 3.000 cents"), std::string::npos) << s.text;
  // Up to a quarter tone a mistuned unison; from 50 cents on the rays are heard as different
  // notes and the summary says so (an octave apart read "symmetric within 1200.0 cents").
  for (const double apart : { 49.9, 50.0, 1196.0 })
  {
    std::vector<Mode> far = a;
    far[2].frequency *= std::exp2(apart / 1200.0);
    CompareModes(a, far, s);
    const bool symmetric = s.text.rfind("symmetric within", 0) == 0;
    EXPECT_EQ(symmetric, apart < AsymmetricCents) << apart << " cents: " << s.text;
    if (!symmetric)
    {
      char want[64];
      std::snprintf(want, sizeof(want), "not symmetric: the rays differ by up to %.1f cents", apart);
      EXPECT_EQ(s.text.rfind(want, 0), 0u) << s.text;
    }
  }
  // B misses the middle note: pairing by key and onset leaves it unpaired.
  std::vector<Mode> c = { a[0], a[2] };
  p = CompareModes(a, c, s);
  EXPECT_FALSE(s.sameKeys);
  EXPECT_EQ(s.paired, 2);
  EXPECT_EQ(s.unpairedA, 1);
  EXPECT_EQ(s.maxAbsCents, 0.0);
  // By index (common timing): pairs whatever the keys.
  std::vector<Mode> d = a;
  d[2].key = 65;
  d[2].frequency = 349.2;
  p = CompareModes(a, d, s, true);
  EXPECT_EQ(s.paired, 3);
  EXPECT_NEAR(p[2].cents, 1200 * std::log2(349.2 / 329.6), 1e-9);
}
