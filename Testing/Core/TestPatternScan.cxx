// Core tests of the query orchestration (PatternScan): scan-line geometry (line clipping with
// closed-form entry and exit, the parallel line set, automatic spacings, size limits), grid
// lines and grid sampling, pattern preparation and its messages, and the whole path from the
// keys of rays to match records and highlighted samples, with patterns planted at known
// samples. Plain C++17 and GoogleTest; no VTK.
#include "PatternScan.h"
#include "PreparedPatternFor.h"
#include "RayMarch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{
constexpr double Tight = 1e-12;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

} // namespace

// ---- line clipping ---------------------------------------------------------------------------

TEST(PatternScanGeometry, ClipLineToBoxClosedForm)
{
  // Box [1, 3] x [0, 2] x [-1, 1]; the line (0, 1, 0) + t (1, 0, 0) enters at x = 1 and
  // leaves at x = 3.
  const double box[6] = { 1, 3, 0, 2, -1, 1 };
  const double p[3] = { 0, 1, 0 };
  const double d[3] = { 1, 0, 0 };
  double t0 = -100, t1 = 100;
  ASSERT_TRUE(ClipLineToBox(p, d, box, t0, t1));
  EXPECT_DOUBLE_EQ(t0, 1.0);
  EXPECT_DOUBLE_EQ(t1, 3.0);
  // The interval of interest narrows the result: [-100, 2] -> [1, 2].
  t0 = -100;
  t1 = 2;
  ASSERT_TRUE(ClipLineToBox(p, d, box, t0, t1));
  EXPECT_DOUBLE_EQ(t0, 1.0);
  EXPECT_DOUBLE_EQ(t1, 2.0);
  // A diagonal through the unit cube's centre: |t| <= sqrt(3)/2 for a unit direction.
  const double cube[6] = { 0, 1, 0, 1, 0, 1 };
  const double c[3] = { 0.5, 0.5, 0.5 };
  const double s = 1.0 / std::sqrt(3.0);
  const double diag[3] = { s, -s, s };
  t0 = -10;
  t1 = 10;
  ASSERT_TRUE(ClipLineToBox(c, diag, cube, t0, t1));
  EXPECT_NEAR(t0, -std::sqrt(3.0) / 2, Tight);
  EXPECT_NEAR(t1, std::sqrt(3.0) / 2, Tight);
  // A miss (parallel, outside a slab) and an interval before the box leave t0, t1 alone.
  const double outside[3] = { 0, 5, 0 };
  t0 = -7;
  t1 = 7;
  EXPECT_FALSE(ClipLineToBox(outside, d, box, t0, t1));
  EXPECT_EQ(t0, -7);
  EXPECT_EQ(t1, 7);
  t0 = -7;
  t1 = 0.5;
  EXPECT_FALSE(ClipLineToBox(p, d, box, t0, t1));
  EXPECT_EQ(t1, 0.5);
  // ClipSegmentToBox is the same clipping over [0, 1] of p1 -> p2.
  const double p2[3] = { 4, 1, 0 };
  ASSERT_TRUE(ClipSegmentToBox(p, p2, box, t0, t1));
  EXPECT_DOUBLE_EQ(t0, 0.25);
  EXPECT_DOUBLE_EQ(t1, 0.75);
}

TEST(PatternScanGeometry, ClipScanLineSamplesAndGrazing)
{
  const double cube[6] = { 0, 1, 0, 1, 0, 1 };
  const double s = 1.0 / std::sqrt(3.0);
  const double diag[3] = { s, s, s };
  const double c[3] = { 0.5, 0.5, 0.5 };
  double t0 = 0;
  // Length sqrt(3) at step 0.1: floor(17.32) + 1 = 18 samples from t0 = -sqrt(3)/2.
  EXPECT_EQ(ClipScanLine(c, diag, cube, 2.0, 0.1, 1e-9, t0), 18u);
  EXPECT_NEAR(t0, -std::sqrt(3.0) / 2, Tight);
  // A step that divides the length exactly keeps the exit sample: 1 / 0.25 -> 5 samples.
  const double x[3] = { 1, 0, 0 };
  const double mid[3] = { 0.5, 0.25, 0.75 };
  EXPECT_EQ(ClipScanLine(mid, x, cube, 1.0, 0.25, 1e-9, t0), 5u);
  EXPECT_NEAR(t0, -0.5, Tight);
  // A line that misses: no samples.
  const double far[3] = { 0.5, 3, 0.5 };
  EXPECT_EQ(ClipScanLine(far, x, cube, 1.0, 0.25, 1e-9, t0), 0u);
  // A line touching the edge x = y = 1 at one point (t = 0): the exact clip is a single point
  // (a miss), the slack gives one sample within the slack of the edge.
  const double h = 1.0 / std::sqrt(2.0);
  const double edge[3] = { 1, 1, 0.5 };
  const double across[3] = { h, -h, 0 };
  double lo = -1, hi = 1;
  EXPECT_FALSE(ClipLineToBox(edge, across, cube, lo, hi));
  EXPECT_EQ(ClipScanLine(edge, across, cube, 1.0, 0.1, 1e-9, t0), 1u);
  EXPECT_LE(std::abs(t0), 2e-9);
  // A line in a face plane is inside (faces included).
  const double inFace[3] = { 0.5, 1.0, 0.5 };
  EXPECT_EQ(ClipScanLine(inFace, x, cube, 1.0, 0.5, 0.0, t0), 3u);
}

TEST(PatternScanGeometry, ScanLinesCoverTheBoxOnItsGridLines)
{
  // A Y scan of [0, 4] x [0, 10] x [0, 2] with spacing 1 hits the grid lines x = 0..4 and
  // z = 0..2 (u = x runs fastest, v = z).
  const double bounds[6] = { 0, 4, 0, 10, 0, 2 };
  const double y[3] = { 0, 3, 0 }; // any length
  ScanLineSet lines;
  ASSERT_TRUE(MakeScanLines(y, bounds, 1.0, 0.5, lines));
  EXPECT_EQ(lines.nu * lines.nv, 15);
  EXPECT_NEAR(lines.halfLength, 5.0, 1e-9);
  EXPECT_GE(lines.halfLength, 5.0);
  EXPECT_NEAR(lines.dir[1], 1.0, Tight);
  std::set<std::pair<long, long>> hit;
  for (std::int64_t line = 0; line < lines.NumberOfLines(); ++line)
  {
    double p[3];
    lines.Origin(line, p);
    EXPECT_NEAR(p[1], 5.0, Tight);
    const double ix = std::round(p[0]);
    const double iz = std::round(p[2]);
    EXPECT_NEAR(p[0], ix, 1e-12);
    EXPECT_NEAR(p[2], iz, 1e-12);
    hit.insert({ static_cast<long>(ix), static_cast<long>(iz) });
  }
  EXPECT_EQ(hit.size(), 15u);
  EXPECT_EQ(hit.begin()->first, 0);
  EXPECT_EQ(hit.rbegin()->first, 4);
  // An oblique direction: u, v, dir orthonormal; every line passes within the box's
  // circumscribed sphere, and the lines' spread covers the box's projection.
  const double oblique[3] = { 1, 2, -0.5 };
  ASSERT_TRUE(MakeScanLines(oblique, bounds, 0.7, 0.3, lines));
  EXPECT_NEAR(Dot(lines.dir, lines.dir), 1.0, Tight);
  EXPECT_NEAR(Dot(lines.u, lines.u), 1.0, Tight);
  EXPECT_NEAR(Dot(lines.v, lines.v), 1.0, Tight);
  EXPECT_NEAR(Dot(lines.u, lines.dir), 0.0, Tight);
  EXPECT_NEAR(Dot(lines.v, lines.dir), 0.0, Tight);
  EXPECT_NEAR(Dot(lines.u, lines.v), 0.0, Tight);
  double extent = 0; // largest |corner - centre| along dir
  for (int corner = 0; corner < 8; ++corner)
  {
    double q[3];
    for (int c = 0; c < 3; ++c)
    {
      q[c] = bounds[2 * c + ((corner >> c) & 1)] - lines.center[c];
    }
    extent = std::max(extent, std::abs(Dot(q, lines.dir)));
  }
  EXPECT_NEAR(lines.halfLength, extent, 1e-9 * extent);
  EXPECT_GE(lines.halfLength, extent);
  // Zero or non-finite directions are refused.
  const double zero[3] = { 0, 0, 0 };
  const double nan[3] = { NAN, 1, 0 };
  EXPECT_FALSE(MakeScanLines(zero, bounds, 1, 1, lines));
  EXPECT_FALSE(MakeScanLines(nan, bounds, 1, 1, lines));
}

TEST(PatternScanGeometry, PlanScanLinesAutomaticAndLimits)
{
  const double bounds[6] = { 0, 4, 0, 10, 0, 2 };
  ScanLineSettings settings;
  ScanLineSet lines;
  std::string error;
  ASSERT_TRUE(PlanScanLines(settings, bounds, 2.0, lines, error)) << error;
  EXPECT_EQ(lines.step, 2.0);
  EXPECT_EQ(lines.spacing, 2.0);
  EXPECT_EQ(lines.nu * lines.nv, 3 * 2); // x: 0, 2, 4 (floor(4/2)+1); z: floor(2/2)+1
  settings.stepSize = 0.25;
  ASSERT_TRUE(PlanScanLines(settings, bounds, 2.0, lines, error));
  EXPECT_EQ(lines.step, 0.25);
  EXPECT_EQ(lines.spacing, 2.0);
  // 1e-4 spacing: 4e4 x 2e4 lines, beyond MaximumScanLines.
  settings.raySpacing = 1e-4;
  EXPECT_FALSE(PlanScanLines(settings, bounds, 2.0, lines, error));
  EXPECT_NE(error.find("increase Step Size or Ray Spacing."), std::string::npos) << error;
  settings.direction[0] = settings.direction[1] = settings.direction[2] = 0.0;
  EXPECT_FALSE(PlanScanLines(settings, bounds, 2.0, lines, error));
  EXPECT_EQ(error, "the scan Direction must be a non-zero finite vector; got (0, 0, 0).");
}

TEST(PatternScanGeometry, AutomaticSpacings)
{
  const double spacing[3] = { 0.5, -0.25, 0.1 };
  const int dims[3] = { 10, 10, 1 }; // z flat: its spacing does not count
  EXPECT_DOUBLE_EQ(SmallestGridSpacing(spacing, dims), 0.25);
  const int point[3] = { 1, 1, 1 };
  EXPECT_DOUBLE_EQ(SmallestGridSpacing(spacing, point), 1.0);
  // A 10 x 10 square holding 100 points: one point per unit area.
  const double square[6] = { 0, 10, 0, 10, 3, 3 };
  EXPECT_NEAR(MeanPointSpacing(square, 100), 1.0, Tight);
  // A 2 x 4 x 8 box holding 1000 points: (64 / 1000)^(1/3) = 0.4.
  const double box[6] = { 0, 2, 0, 4, 0, 8 };
  EXPECT_NEAR(MeanPointSpacing(box, 1000), 0.4, Tight);
  const double single[6] = { 1, 1, 2, 2, 3, 3 };
  EXPECT_EQ(MeanPointSpacing(single, 1), 1.0);
}

// ---- grids -----------------------------------------------------------------------------------

TEST(PatternScanGrid, GridLinesAndSampleIds)
{
  const std::int64_t points[3] = { 4, 3, 2 };
  const GridLineScan y = GridLineScan::Make(points, false, 1);
  EXPECT_EQ(y.u, 0);
  EXPECT_EQ(y.v, 2);
  EXPECT_EQ(y.NumberOfRays(), 8);
  EXPECT_EQ(y.SamplesPerRay(), 3);
  // Every (ray, sample) is a distinct point id i + 4 j + 12 k, and SampleIndex inverts it.
  std::set<std::int64_t> ids;
  for (std::int64_t ray = 0; ray < y.NumberOfRays(); ++ray)
  {
    for (std::int64_t s = 0; s < y.SamplesPerRay(); ++s)
    {
      const std::int64_t id = y.Base(ray) + s * y.stride[y.axis];
      std::int64_t ijk[3];
      y.SampleIndex(ray, s, ijk);
      EXPECT_EQ(id, ijk[0] + 4 * ijk[1] + 12 * ijk[2]);
      EXPECT_EQ(ijk[1], s);
      ids.insert(id);
    }
  }
  EXPECT_EQ(ids.size(), 24u);
  EXPECT_EQ(*ids.rbegin(), 23);
  // Cells: 3 x 2 x 1; along Z the rays are the 6 cells of the one layer.
  const GridLineScan z = GridLineScan::Make(points, true, 2);
  EXPECT_EQ(z.dims[0], 3);
  EXPECT_EQ(z.dims[2], 1);
  EXPECT_EQ(z.u, 0);
  EXPECT_EQ(z.v, 1);
  EXPECT_EQ(z.NumberOfRays(), 6);
  EXPECT_EQ(z.Base(4), 1 + 1 * 3);
}

TEST(PatternScanGrid, NearestAndTrilinear)
{
  GridSampling g;
  g.pointDims[0] = 4;
  g.pointDims[1] = 3;
  g.pointDims[2] = 1; // flat
  const auto value = [](std::int64_t id) { // f = 2 i + 3 j at point (i, j)
    return 2.0 * double(id % 4) + 3.0 * double(id / 4);
  };
  // A linear field is reproduced exactly by the interpolant.
  const double x[3] = { 1.25, 0.5, 0.0 };
  EXPECT_NEAR(g.Trilinear(x, value), 2 * 1.25 + 3 * 0.5, Tight);
  const double corner[3] = { 3.0, 2.0, 0.0 };
  EXPECT_NEAR(g.Trilinear(corner, value), 12.0, Tight);
  EXPECT_EQ(g.NearestId(x), 1 + 4 * 1); // (1.25, 0.5) rounds to (1, 1)
  const double outside[3] = { 7.0, -2.0, 0.0 };
  EXPECT_EQ(g.NearestId(outside), 3); // clamped to (3, 0)
  g.cells = true; // 3 x 2 x 1 cells: (1.25, 0.5) is in cell (1, 0)
  EXPECT_EQ(g.NearestId(x), 1);
  EXPECT_EQ(g.NearestId(corner), 2 + 3 * 1); // the face x = 3 belongs to the last cell
}

// ---- the pattern -----------------------------------------------------------------------------

TEST(PatternScanPattern, PrepareMessages)
{
  PatternQuerySettings s;
  PreparedPattern p;
  std::vector<std::string> warnings;
  std::string error;
  s.text = "C4 C4 E4";
  ASSERT_TRUE(PreparePattern(s, p, warnings, error));
  EXPECT_EQ(p.keys, (std::vector<int>{ 60, 64 }));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "the pattern repeats notes (C4 C4 E4); neighbouring runs never share a "
                         "key, so repeated notes were merged: searching for C4 E4.");
  // With a tolerance repeated notes are kept (neighbouring runs may be within it).
  warnings.clear();
  s.tolerance = 1;
  s.minimumRunLength = 3;
  ASSERT_TRUE(PreparePattern(s, p, warnings, error));
  EXPECT_EQ(p.keys, (std::vector<int>{ 60, 60, 64 }));
  EXPECT_EQ(p.minRun, 3u);
  EXPECT_TRUE(warnings.empty());
  s.text = "G4";
  s.tolerance = 0;
  s.mode = MatchMode::Transposed;
  ASSERT_TRUE(PreparePattern(s, p, warnings, error));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "a one-note pattern in Transposed mode matches every run.");
  s.text = "C4 H4";
  EXPECT_FALSE(PreparePattern(s, p, warnings, error));
  EXPECT_EQ(error.rfind("unknown note 'H4' at token 2", 0), 0u) << error;
  EXPECT_EQ(error.back(), '.');
  s.fromMidiFile = true;
  EXPECT_FALSE(PreparePattern(s, p, warnings, error));
  EXPECT_EQ(error, "Pattern Source is MIDI File but no Pattern File is set.");
  // The caller reads the file (Filters/Audio): its error, or its keys, reach the pattern.
  s.file = "/nonexistent/pattern.mid";
  s.fileReadable = false;
  s.fileError = "cannot open the MIDI file '/nonexistent/pattern.mid'";
  EXPECT_FALSE(PreparePattern(s, p, warnings, error));
  EXPECT_EQ(error, "cannot open the MIDI file '/nonexistent/pattern.mid'.");
  s.fileReadable = true;
  s.fileKeys = { 60, 64, 67 };
  ASSERT_TRUE(PreparePattern(s, p, warnings, error)) << error;
  EXPECT_EQ(p.keys, (std::vector<int>{ 60, 64, 67 }));
  EXPECT_EQ(TooFewRunsWarning(3, 3), "");
  EXPECT_EQ(TooFewRunsWarning(4, 2).rfind("the pattern has 4 notes but no ray has more than 2 runs", 0), 0u);
}

// ---- from keys to matches and marks --------------------------------------------------------

TEST(PatternScanMatching, PlantedPatternOnGridLines)
{
  // A 5 x 6 x 2 grid of keys 50 (no pattern), with C4 E4 G4 planted along Y on the grid line
  // (i, k) = (3, 1) at samples j = 1 (C4, two samples: 1..2), 3 (E4), 4..5 (G4); and on the
  // line (1, 0) a transposed copy D4 F#4 A4 at j = 0..2.
  const std::int64_t points[3] = { 5, 6, 2 };
  const GridLineScan grid = GridLineScan::Make(points, false, 1);
  std::vector<int> keys(5 * 6 * 2, 50);
  const auto at = [](int i, int j, int k) { return i + 5 * j + 30 * k; };
  keys[at(3, 1, 1)] = 60;
  keys[at(3, 2, 1)] = 60;
  keys[at(3, 3, 1)] = 64;
  keys[at(3, 4, 1)] = 67;
  keys[at(3, 5, 1)] = 67;
  keys[at(1, 0, 0)] = 62;
  keys[at(1, 1, 0)] = 66;
  keys[at(1, 2, 0)] = 69;
  for (const MatchMode mode : { MatchMode::Exact, MatchMode::Transposed })
  {
    const PreparedPattern pattern = Prepare("C4 E4 G4", mode);
    // Two "threads" take alternate rays; gathered and sorted the ids follow the rays.
    RayMatchCollector threads[2];
    std::vector<int> ray(6);
    for (std::int64_t r = grid.NumberOfRays() - 1; r >= 0; --r)
    {
      for (int s = 0; s < 6; ++s)
      {
        ray[s] = keys[grid.Base(r) + s * grid.stride[1]];
      }
      threads[r % 2].MatchRay(pattern, ray.data(), ray.size(), r);
    }
    PatternScanResults results;
    results.Collect(threads[0]);
    results.Collect(threads[1]);
    EXPECT_TRUE(threads[0].found.empty());
    results.SortInOrder();
    EXPECT_EQ(results.maxRuns, 4); // 50 | 60 | 64 | 67 on the planted line
    const std::size_t expected = mode == MatchMode::Exact ? 1 : 2;
    ASSERT_EQ(results.found.size(), expected);
    const FoundMatch& planted = results.found.back(); // ray 3 + 5 * 1 = 8 comes last
    EXPECT_EQ(planted.ray, 8);
    EXPECT_EQ(planted.firstSample, 1);
    EXPECT_EQ(planted.lastSample, 5);
    EXPECT_EQ(std::vector<int>(results.KeysOf(planted), results.KeysOf(planted) + 3),
      (std::vector<int>{ 60, 64, 67 }));
    if (mode == MatchMode::Transposed)
    {
      EXPECT_EQ(results.found.front().ray, 1);
      EXPECT_EQ(results.found.front().firstSample, 0);
      EXPECT_EQ(results.found.front().lastSample, 2);
    }
    // The marks: exactly the planted samples carry the match's id.
    std::vector<std::uint8_t> marks(keys.size(), 0);
    std::vector<MarkedRun> runs;
    const MarkSummary summary =
      MarkMatches(results, &grid, marks.data(), static_cast<std::int64_t>(marks.size()), runs);
    EXPECT_EQ(summary.markedSamples, mode == MatchMode::Exact ? 5 : 8);
    EXPECT_EQ(summary.largestId, static_cast<std::int64_t>(expected));
    for (int j = 0; j < 6; ++j)
    {
      EXPECT_EQ(marks[at(3, j, 1)], j >= 1 ? expected : 0u) << j;
    }
    ASSERT_EQ(runs.size(), expected);
    EXPECT_EQ(runs.back().first, at(3, 1, 1));
    EXPECT_EQ(runs.back().stride, 5);
    EXPECT_EQ(runs.back().count, 5);
  }
}

TEST(PatternScanMatching, LineMatchesPositionsAndOverlaps)
{
  // One scan line p0 + t dir sampled at t = -1, -0.5, ..., with the overlapping pattern
  // "60 62 60" twice in 60 62 60 62 60; sample s highlights id 100 + s, one sample misses (-1).
  const PreparedPattern pattern = Prepare("60 62 60");
  const std::vector<int> keys = { 60, 62, 60, 62, 60, -1 };
  std::vector<double> t;
  std::vector<std::int64_t> ids;
  for (int s = 0; s < 6; ++s)
  {
    t.push_back(-1.0 + 0.5 * s);
    ids.push_back(s == 5 ? -1 : 100 + s);
  }
  const double p0[3] = { 1, 2, 3 };
  const double dir[3] = { 0, 0.6, 0.8 };
  RayMatchCollector c;
  c.MatchLine(pattern, keys.data(), keys.size(), 7, t.data(), p0, dir, ids.data());
  PatternScanResults results;
  results.Collect(c);
  results.SortInOrder();
  ASSERT_EQ(results.found.size(), 2u);
  const FoundMatch& a = results.found[0];
  const FoundMatch& b = results.found[1];
  EXPECT_EQ(a.firstSample, 0);
  EXPECT_EQ(a.lastSample, 2);
  EXPECT_EQ(b.firstSample, 2);
  EXPECT_EQ(b.lastSample, 4);
  // Start of a at t = -1, end of b at t = 1.
  EXPECT_NEAR(a.start[1], 2 - 0.6, Tight);
  EXPECT_NEAR(a.start[2], 3 - 0.8, Tight);
  EXPECT_NEAR(b.end[1], 2 + 0.6, Tight);
  EXPECT_NEAR(b.end[2], 3 + 0.8, Tight);
  EXPECT_EQ(results.MarksOf(b)[0], 102);
  // Overlap: sample 2 keeps the lower id; ids beyond the array are skipped.
  std::vector<std::uint16_t> marks(104, 0);
  std::vector<MarkedRun> runs;
  const MarkSummary summary = MarkMatches(results, nullptr, marks.data(), 104, runs);
  EXPECT_EQ(marks[100], 1);
  EXPECT_EQ(marks[101], 1);
  EXPECT_EQ(marks[102], 1);
  EXPECT_EQ(marks[103], 2);
  EXPECT_EQ(summary.markedSamples, 4); // 104 is outside
  EXPECT_EQ(summary.largestId, 2);
  EXPECT_TRUE(runs.empty());
}

TEST(PatternScanMatching, MinimumRunLengthAndByteKeys)
{
  // 60 60 61 64 64 67 67 with minimum run 2: the flicker 61 is dropped, so the match spans
  // samples 0..6 in both key widths.
  const PreparedPattern pattern = Prepare("C4 E4 G4", MatchMode::Exact, 0, 2);
  const std::vector<int> keys = { 60, 60, 61, 64, 64, 67, 67 };
  const std::vector<std::int8_t> bytes(keys.begin(), keys.end());
  RayMatchCollector c;
  c.MatchRay(pattern, keys.data(), keys.size(), 0);
  c.MatchRay(pattern, bytes.data(), bytes.size(), 1);
  ASSERT_EQ(c.found.size(), 2u);
  for (const FoundMatch& f : c.found)
  {
    EXPECT_EQ(f.firstSample, 0);
    EXPECT_EQ(f.lastSample, 6);
  }
  EXPECT_EQ(c.maxRuns, 3);
}

TEST(PatternScanMatching, BatchesCoverEveryRayOnceAndStop)
{
  std::vector<int> seen(25, 0);
  int reports = 0;
  const auto run = [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      ++seen[static_cast<std::size_t>(i)];
    }
  };
  EXPECT_TRUE(RunInBatches(25, 1e7, run, [&](double done) {
    ++reports;
    EXPECT_GT(done, 0.0);
    return true;
  }));
  EXPECT_EQ(reports, 10); // a large scan: 10 batches
  for (int v : seen)
  {
    EXPECT_EQ(v, 1);
  }
  reports = 0;
  EXPECT_TRUE(RunInBatches(25, 100, run, [&](double done) {
    ++reports;
    EXPECT_EQ(done, 1.0);
    return true;
  }));
  EXPECT_EQ(reports, 1); // a small one: one batch
  // Stopping after the first of 10 batches: rays 0..1 (25 * 1 / 10 = 2) only.
  std::fill(seen.begin(), seen.end(), 0);
  EXPECT_FALSE(RunInBatches(25, 1e7, run, [](double) { return false; }));
  EXPECT_EQ(seen[0] + seen[1], 2);
  EXPECT_EQ(seen[2], 0);
}
