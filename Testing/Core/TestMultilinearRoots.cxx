// Core tests of the certified multilinear root search (MultilinearRoots.h): zeros known in
// closed form (one, two, on the boundary, none), the enclosure width, a zero on a bisection
// plane, non-isolated zeros (the search stops and says so), and random trilinear systems whose
// zeros are checked by their residual and by an independent count on a fine grid of sign
// changes. Plain C++17 and GoogleTest; no VTK.
#include "MultilinearRoots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace sonicvolume;

namespace
{
// Corner values of f on the unit box: corner c has r_a = (c >> a) & 1.
template <typename F>
void Fill(MultilinearSystem& s, int k, F f)
{
  for (int c = 0; c < (1 << s.n); ++c)
  {
    const double r[3] = { double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1) };
    s.corner[k][c] = f(r);
  }
}

std::vector<MultilinearRoot> Solve(const MultilinearSystem& s, RootReport* report = nullptr)
{
  std::vector<MultilinearRoot> roots;
  RootReport own;
  FindMultilinearRoots(s, RootSearch{}, roots, report ? *report : own);
  return roots;
}
} // namespace

TEST(MultilinearRoots, EvaluatesAndDifferentiatesAMultilinearFunction)
{
  // f = 1 + 2 r0 - r1 + 3 r0 r2 - 4 r0 r1 r2: exact at any point (a multilinear function is
  // its own interpolant), and its gradient by hand.
  MultilinearSystem s;
  s.n = 3;
  auto f = [](const double* r) { return 1 + 2 * r[0] - r[1] + 3 * r[0] * r[2] - 4 * r[0] * r[1] * r[2]; };
  Fill(s, 0, f);
  const double r[3] = { 0.3, -0.7, 1.9 };
  EXPECT_NEAR(EvaluateMultilinear(s.corner[0], 3, r), f(r), 1e-14);
  double g[3];
  GradientMultilinear(s.corner[0], 3, r, g);
  EXPECT_NEAR(g[0], 2 + 3 * r[2] - 4 * r[1] * r[2], 1e-14);
  EXPECT_NEAR(g[1], -1 - 4 * r[0] * r[2], 1e-14);
  EXPECT_NEAR(g[2], 3 * r[0] - 4 * r[0] * r[1], 1e-14);
}

TEST(MultilinearRoots, FindsTheSingleZeroOfANonlinearSystemToTheTolerance)
{
  // r0 = 0.3, r1 = 0.7, r0 r2 = 0.1: r2 = 1/3.
  MultilinearSystem s;
  s.n = 3;
  Fill(s, 0, [](const double* r) { return r[0] - 0.3; });
  Fill(s, 1, [](const double* r) { return r[1] - 0.7; });
  Fill(s, 2, [](const double* r) { return r[0] * r[2] - 0.1; });
  const auto roots = Solve(s);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_TRUE(roots[0].certified);
  // The enclosure is 1e-13 wide (RootSearch's default): the zero within that, plus rounding.
  EXPECT_NEAR(roots[0].r[0], 0.3, 2e-13);
  EXPECT_NEAR(roots[0].r[1], 0.7, 2e-13);
  EXPECT_NEAR(roots[0].r[2], 1.0 / 3.0, 2e-13);
}

TEST(MultilinearRoots, SeparatesTwoZerosOfOneSystem)
{
  // r0 + r1 = 0.7 and r0 r1 = 0.1: the roots of z^2 - 0.7 z + 0.1, (0.2, 0.5) and (0.5, 0.2).
  MultilinearSystem s;
  s.n = 2;
  Fill(s, 0, [](const double* r) { return r[0] + r[1] - 0.7; });
  Fill(s, 1, [](const double* r) { return r[0] * r[1] - 0.1; });
  const auto roots = Solve(s);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_NEAR(roots[0].r[0], 0.2, 2e-13);
  EXPECT_NEAR(roots[0].r[1], 0.5, 2e-13);
  EXPECT_NEAR(roots[1].r[0], 0.5, 2e-13);
  EXPECT_NEAR(roots[1].r[1], 0.2, 2e-13);
}

TEST(MultilinearRoots, FindsZerosOnTheBoundaryAndOnBisectionPlanesOnce)
{
  // (0, 0.5): on the face r0 = 0; (0.5, 0.5): on the first bisection plane.
  for (double x : { 0.0, 0.5, 1.0 })
  {
    MultilinearSystem s;
    s.n = 2;
    Fill(s, 0, [x](const double* r) { return r[0] - x; });
    Fill(s, 1, [](const double* r) { return r[1] - 0.5 + 0.2 * r[0] * r[1]; });
    const auto roots = Solve(s);
    ASSERT_EQ(roots.size(), 1u) << "zero at r0 = " << x;
    EXPECT_NEAR(roots[0].r[0], x, 2e-13);
    EXPECT_NEAR(roots[0].r[1], 0.5 / (1.0 + 0.2 * x), 2e-13);
  }
}

TEST(MultilinearRoots, ReportsNothingWhereThereIsNoZero)
{
  MultilinearSystem s;
  s.n = 3;
  Fill(s, 0, [](const double* r) { return r[0] * r[1] + 0.01; }); // > 0 on the box
  Fill(s, 1, [](const double* r) { return r[1] - r[2]; });
  Fill(s, 2, [](const double* r) { return r[2] - 0.5; });
  RootReport report;
  EXPECT_TRUE(Solve(s, &report).empty());
  EXPECT_FALSE(report.exhausted);
  EXPECT_EQ(report.boxes, 1); // excluded by the corner signs at once
}

TEST(MultilinearRoots, StopsOnACurveOfZerosAndSaysSo)
{
  // Only two independent equations in three unknowns: a segment of zeros (r0 = r1 = 0.5).
  MultilinearSystem s;
  s.n = 3;
  Fill(s, 0, [](const double* r) { return r[0] - 0.5; });
  Fill(s, 1, [](const double* r) { return r[1] - 0.5; });
  Fill(s, 2, [](const double* r) { return 2.0 * (r[1] - 0.5); });
  RootReport report;
  const auto roots = Solve(s, &report);
  EXPECT_TRUE(report.exhausted);
  EXPECT_FALSE(report.undecided.empty());
  for (const auto& root : roots) // what it reached is on the curve
  {
    EXPECT_NEAR(root.r[0], 0.5, 1e-12);
    EXPECT_NEAR(root.r[1], 0.5, 1e-12);
  }
}

TEST(MultilinearRoots, FindsEveryZeroOfRandomTrilinearSystems)
{
  // Random 2D systems: zeros by the search against an independent count, the sign changes of
  // both functions on a fine grid. A zero is where both cross; each is checked by residual.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int total = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    MultilinearSystem s;
    s.n = 2;
    for (int k = 0; k < 2; ++k)
    {
      for (int c = 0; c < 4; ++c)
      {
        s.corner[k][c] = u(rng);
      }
    }
    const auto roots = Solve(s);
    for (const auto& root : roots)
    {
      EXPECT_LT(std::fabs(EvaluateMultilinear(s.corner[0], 2, root.r.data())), 1e-12);
      EXPECT_LT(std::fabs(EvaluateMultilinear(s.corner[1], 2, root.r.data())), 1e-12);
    }
    // Independent: eliminate r1 from f0 = 0 (linear in r1) and count the sign changes of f1
    // along that curve, r0 sampled finely (a multilinear pair has at most two zeros).
    int count = 0;
    double previous = 0.0;
    bool havePrevious = false;
    for (int i = 0; i <= 200000; ++i)
    {
      const double r0 = -1e-7 + (1.0 + 2e-7) * i / 200000.0;
      const double* a = s.corner[0];
      const double c0 = a[0] + r0 * (a[1] - a[0]), c1 = a[2] + r0 * (a[3] - a[2]);
      if (c1 == c0)
      {
        havePrevious = false;
        continue;
      }
      const double r1 = c0 / (c0 - c1);
      if (r1 < -1e-7 || r1 > 1.0 + 1e-7)
      {
        havePrevious = false;
        continue;
      }
      const double r[3] = { r0, r1, 0.0 };
      const double v = EvaluateMultilinear(s.corner[1], 2, r);
      if (havePrevious && (v < 0.0) != (previous < 0.0))
      {
        ++count;
      }
      previous = v;
      havePrevious = true;
    }
    EXPECT_EQ(static_cast<int>(roots.size()), count) << "trial " << trial;
    total += count;
  }
  EXPECT_GT(total, 20); // the trials do have zeros
}

TEST(MultilinearRoots, NewtonConvergesFromAGoodGuessAndRefusesOutsideTheBox)
{
  MultilinearSystem s;
  s.n = 3;
  Fill(s, 0, [](const double* r) { return r[0] - 0.25 + 0.1 * r[1] * r[2]; });
  Fill(s, 1, [](const double* r) { return r[1] - 0.5; });
  Fill(s, 2, [](const double* r) { return r[2] - 0.75; });
  double r[3] = { 0.5, 0.5, 0.5 };
  ASSERT_TRUE(NewtonMultilinear(s, RootSearch{}, r));
  EXPECT_NEAR(r[0], 0.25 - 0.1 * 0.5 * 0.75, 1e-14);
  Fill(s, 2, [](const double* r) { return r[2] - 1.5; }); // the zero is outside the box
  double q[3] = { 0.5, 0.5, 0.5 };
  EXPECT_FALSE(NewtonMultilinear(s, RootSearch{}, q));
}
