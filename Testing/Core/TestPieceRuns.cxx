// Core tests of the distributed query's runs (PatternScan.h: FilterRuns, PieceRuns,
// MatchPieceRuns): rays cut into pieces at random borders, with shared samples, unknown
// samples and samples no piece holds, must match exactly as the whole rays match serially.
// Plain C++17 and GoogleTest; no VTK.
#include "PatternScan.h"
#include "PreparedPatternFor.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{
// (ray, first, last, keys) of every match, in order: what the outputs are made of.
std::vector<std::vector<std::int64_t>> Records(PatternScanResults& r, std::size_t m)
{
  r.SortInOrder();
  std::vector<std::vector<std::int64_t>> out;
  for (const FoundMatch& f : r.found)
  {
    std::vector<std::int64_t> rec{ f.ray, f.firstSample, f.lastSample };
    const int* k = r.KeysOf(f);
    rec.insert(rec.end(), k, k + m);
    out.push_back(rec);
  }
  return out;
}
} // namespace

TEST(PieceRuns, FilterRunsEqualsRunLengthEncode)
{
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> key(60, 63), length(1, 4);
  for (int trial = 0; trial < 200; ++trial)
  {
    std::vector<int> keys;
    while (keys.size() < 60)
    {
      keys.insert(keys.end(), static_cast<std::size_t>(length(rng)), trial % 5 == 0 ? SilentKey : key(rng));
    }
    std::vector<KeyRun> plain, filtered, expected;
    RunLengthEncode(keys.data(), keys.size(), 1, plain);
    for (std::size_t minRun : { 1, 2, 3, 5 })
    {
      FilterRuns(plain, minRun, filtered);
      RunLengthEncode(keys.data(), keys.size(), minRun, expected);
      ASSERT_EQ(filtered.size(), expected.size()) << "trial " << trial << " minRun " << minRun;
      for (std::size_t r = 0; r < expected.size(); ++r)
      {
        EXPECT_EQ(filtered[r].key, expected[r].key);
        EXPECT_EQ(filtered[r].begin, expected[r].begin);
        EXPECT_EQ(filtered[r].end, expected[r].end);
      }
    }
  }
}

TEST(PieceRuns, RaysCutIntoPiecesMatchAsWholeRays)
{
  // Random rays of few keys (so that patterns occur often and cross the cuts), cut into two or
  // three pieces that share a sample at each border, in a random piece order; some samples
  // held by no piece (silent serially); UnknownKey where a piece does not hold a sample.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> key(60, 63), length(1, 3);
  const std::int64_t rays = 40, n = 50;
  struct Setting
  {
    const char* pattern;
    MatchMode mode;
    int tolerance, minRun;
  };
  for (const Setting& setting : { Setting{ "60 61 62", MatchMode::Exact, 0, 1 },
         Setting{ "60 62 61 63", MatchMode::Transposed, 1, 2 }, Setting{ "61 60", MatchMode::Exact, 0, 3 } })
  {
    const PreparedPattern pattern = Prepare(setting.pattern, setting.mode, setting.tolerance, setting.minRun);
    const std::size_t m = pattern.matcher.Pattern().size();
    std::vector<std::vector<int>> whole(rays);
    RayMatchCollector serial;
    for (std::int64_t r = 0; r < rays; ++r)
    {
      std::vector<int>& keys = whole[r];
      while (static_cast<std::int64_t>(keys.size()) < n)
      {
        keys.insert(keys.end(), static_cast<std::size_t>(length(rng)), key(rng));
      }
      keys.resize(n);
      if (r % 7 == 3)
      {
        for (std::int64_t s = 20; s < 24; ++s)
        {
          keys[s] = SilentKey; // outside every piece: no piece gives these
        }
      }
      serial.MatchRay(pattern, keys.data(), keys.size(), r);
    }
    PatternScanResults expected;
    expected.Collect(serial);

    // Pieces: [0, b1], [b1, b2], [b2, n-1] (shared border samples), appended in a shuffled order.
    std::vector<PieceRuns> pieces(3);
    for (std::int64_t r = 0; r < rays; ++r)
    {
      const std::int64_t b1 = 5 + static_cast<std::int64_t>(rng() % 20), b2 = b1 + 1 + static_cast<std::int64_t>(rng() % 20);
      const std::int64_t bounds[3][2] = { { 0, b1 }, { b1, b2 }, { b2, n - 1 } };
      for (int p = 0; p < 3; ++p)
      {
        std::vector<int> keys(whole[r].begin() + bounds[p][0], whole[r].begin() + bounds[p][1] + 1);
        for (std::size_t k = 0; k < keys.size(); ++k)
        {
          if (keys[k] == SilentKey)
          {
            keys[k] = UnknownKey; // this piece does not hold it (and neither does another)
          }
        }
        pieces[p].Add(r, bounds[p][0], keys.data(), keys.size());
      }
    }
    for (const std::vector<int>& order : { std::vector<int>{ 0, 1, 2 }, std::vector<int>{ 2, 0, 1 } })
    {
      PieceRuns all;
      for (int p = 0; p < 3; ++p)
      {
        all.Append(pieces[order[p]]);
      }
      PatternScanResults joined;
      MatchPieceRuns(pattern, all, rays, [n](std::int64_t) { return n; }, joined);
      EXPECT_EQ(joined.maxRuns, expected.maxRuns) << setting.pattern;
      EXPECT_EQ(Records(joined, m), Records(expected, m)) << setting.pattern;
      EXPECT_GE(expected.found.size(), 10u) << "enough matches to compare: " << setting.pattern;
    }
  }
}

TEST(PieceRuns, RaysNoPieceHoldsAreOneSilentRunAndMissesAreSkipped)
{
  const PreparedPattern pattern = Prepare("60 62", MatchMode::Exact, 0, 1);
  PieceRuns all;
  const int keys[4] = { 60, 62, 60, 62 };
  all.Add(1, 3, keys, 4); // ray 1: samples 3..6 known, 0..2 and 7..9 held by no piece
  PatternScanResults r;
  MatchPieceRuns(pattern, all, 3, [](std::int64_t ray) { return ray == 2 ? 0 : 10; }, r);
  // ray 0: one silent run; ray 1: silent, 60, 62, 60, 62, silent; ray 2 misses (0 samples).
  EXPECT_EQ(r.maxRuns, 6);
  ASSERT_EQ(r.found.size(), 2u);
  EXPECT_EQ(r.found[0].ray, 1);
  EXPECT_EQ(r.found[0].firstSample, 3);
  EXPECT_EQ(r.found[0].lastSample, 4);
  EXPECT_EQ(r.found[1].firstSample, 5);
}

TEST(PieceRuns, RaysMatchedWholeByAPieceIgnoreOtherPiecesParts)
{
  // A line wholly in one piece's cells, whose end another piece also sees: the part alone
  // would read as notes between silences and match where the whole ray does not.
  const PreparedPattern pattern = Prepare("60 62", MatchMode::Exact, 0, 1);
  PieceRuns part;
  const int keys[2] = { 60, 62 };
  part.Add(0, 8, keys, 2);
  PatternScanResults r;
  MatchPieceRuns(pattern, part, 1, [](std::int64_t) { return 10; }, r);
  EXPECT_EQ(r.found.size(), 1u) << "the part alone matches";
  part.complete.push_back(0);
  PatternScanResults skipped;
  MatchPieceRuns(pattern, part, 1, [](std::int64_t) { return 10; }, skipped);
  EXPECT_TRUE(skipped.found.empty()) << "a ray matched whole elsewhere is skipped";
}
