// Core tests of run-length (gradient) queries: the "{...}" bounds of the pattern parser
// (accepted forms, every rejection with its message), the merging of repeated bounded notes,
// the matcher's length test at k-1, k and k+1 around each kind of bound in every matching
// algorithm, Held At Least / At Most in PreparePattern, and a run cut by a piece border
// (MatchPieceRuns joins it before the length test). Plain C++17 and GoogleTest; no VTK.
#include "NotePattern.h"
#include "PatternScan.h"
#include "PreparedPatternFor.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{
constexpr std::size_t Max = RunBounds::NoMaximum;

RunBounds B(std::size_t minimum, std::size_t maximum)
{
  RunBounds b;
  b.minimum = minimum;
  b.maximum = maximum;
  return b;
}

std::vector<RunBounds> ParseBounds(const std::string& text, std::vector<int>* keysOut = nullptr)
{
  std::vector<int> keys;
  std::vector<RunBounds> bounds;
  std::string error;
  EXPECT_TRUE(ParseNotePattern(text, keys, bounds, error)) << text << ": " << error;
  EXPECT_EQ(keys.size(), bounds.size()) << text;
  if (keysOut)
  {
    *keysOut = keys;
  }
  return bounds;
}

std::string BoundsError(const std::string& text)
{
  std::vector<int> keys = { 1 };
  std::vector<RunBounds> bounds = { RunBounds() };
  std::string error;
  EXPECT_FALSE(ParseNotePattern(text, keys, bounds, error)) << text;
  EXPECT_TRUE(keys.empty() && bounds.empty()) << "cleared on error: " << text;
  // Every bounds message shows the four forms, so the user sees what to write.
  EXPECT_NE(error.find("C4{5,} (at least 5)"), std::string::npos) << error;
  return error;
}

bool Contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}

// Runs of the given keys and lengths, between background runs of key 40 (which no pattern
// below holds): the run keys and lengths the matcher sees.
struct RunText
{
  std::vector<int> keys;
  std::vector<std::size_t> lengths;
  void Add(int key, std::size_t length)
  {
    this->keys.push_back(key);
    this->lengths.push_back(length);
  }
};

std::size_t CountMatches(const std::vector<int>& pattern, const std::vector<RunBounds>& bounds,
  MatchMode mode, int tolerance, const RunText& text)
{
  NotePatternMatcher matcher;
  std::string error;
  EXPECT_TRUE(matcher.Configure(pattern, mode, tolerance, error)) << error;
  EXPECT_TRUE(matcher.SetRunBounds(bounds, error)) << error;
  std::vector<RunMatch> matches;
  matcher.Find(text.keys, text.lengths, matches);
  return matches.size();
}
} // namespace

// ---------------------------------------------------------------------------------------------
// Parser

TEST(RunLengthParse, TheFourFormsAndMixedNotes)
{
  std::vector<int> keys;
  EXPECT_EQ(ParseBounds("C4{5,}", &keys), (std::vector<RunBounds>{ B(5, Max) }));
  EXPECT_EQ(keys, (std::vector<int>{ 60 }));
  EXPECT_EQ(ParseBounds("C4{,2}"), (std::vector<RunBounds>{ B(1, 2) }));
  EXPECT_EQ(ParseBounds("C4{3,8}"), (std::vector<RunBounds>{ B(3, 8) }));
  EXPECT_EQ(ParseBounds("C4{4}"), (std::vector<RunBounds>{ B(4, 4) }));
  // "At least 0" bounds nothing below; a note without braces bounds nothing.
  EXPECT_EQ(ParseBounds("C4{0,3}"), (std::vector<RunBounds>{ B(1, 3) }));
  // Commas and spaces inside braces do not end the token; outside they still separate.
  EXPECT_EQ(ParseBounds("C4{5,} E4, 67{ 2 , 9 };Bb3{1}", &keys),
    (std::vector<RunBounds>{ B(5, Max), RunBounds(), B(2, 9), B(1, 1) }));
  EXPECT_EQ(keys, (std::vector<int>{ 60, 64, 67, 58 }));
  EXPECT_FALSE(ParseBounds("C4,E4")[0].Bounded());
  // The 3-argument parser (keys only) accepts the same text.
  std::string error;
  EXPECT_TRUE(ParseNotePattern("C4{3,8} E4", keys, error)) << error;
  EXPECT_EQ(keys, (std::vector<int>{ 60, 64 }));
}

TEST(RunLengthParse, BoundsWrittenBackParseToTheSameBounds)
{
  for (const char* text : { "C4{5,} E4 G4{,2}", "C4{3,8} D4{4} E4{1}", "C4 D4{2000000000}" })
  {
    std::vector<int> keys;
    const std::vector<RunBounds> bounds = ParseBounds(text, &keys);
    const std::string written = PatternWithBounds(keys, bounds);
    EXPECT_EQ(written, text);
    EXPECT_EQ(ParseBounds(written), bounds) << written;
  }
}

TEST(RunLengthParse, MalformedBoundsSayWhatIsWrongAndWhere)
{
  std::string e = BoundsError("E4 C4{3,1}");
  EXPECT_TRUE(Contains(e, "run-length bounds '{3,1}' of 'C4{3,1}' at token 2 (character 4)")) << e;
  EXPECT_TRUE(Contains(e, "the minimum 3 exceeds the maximum 1")) << e;
  e = BoundsError("C4{-1}");
  EXPECT_TRUE(Contains(e, "the bound '-1' is negative")) << e;
  e = BoundsError("C4{x}");
  EXPECT_TRUE(Contains(e, "the bound 'x' is not a number of samples")) << e;
  e = BoundsError("C4{2.5,}");
  EXPECT_TRUE(Contains(e, "the bound '2.5' is not a number")) << e;
  e = BoundsError("C4{}");
  EXPECT_TRUE(Contains(e, "give at least one bound")) << e;
  e = BoundsError("C4{,}");
  EXPECT_TRUE(Contains(e, "give at least one bound")) << e;
  e = BoundsError("C4{1,2,3}");
  EXPECT_TRUE(Contains(e, "at most two bounds")) << e;
  e = BoundsError("C4{0}");
  EXPECT_TRUE(Contains(e, "a maximum of 0 never matches")) << e;
  e = BoundsError("C4{3, E4");
  EXPECT_TRUE(Contains(e, "the '{' has no closing '}'")) << e;
  e = BoundsError("C4{3}x E4");
  EXPECT_TRUE(Contains(e, "unexpected 'x' after the '}'")) << e;
  e = BoundsError("C4 {3}");
  EXPECT_TRUE(Contains(e, "'{3}' at token 2 (character 4): they follow no note")) << e;
  e = BoundsError("C4{99999999999999999999}");
  EXPECT_TRUE(Contains(e, "is above 2000000000 samples")) << e;
  // The note is still checked: a bad name with good bounds is a note error.
  std::vector<int> keys;
  std::vector<RunBounds> bounds;
  EXPECT_FALSE(ParseNotePattern("H4{3}", keys, bounds, e));
  EXPECT_TRUE(Contains(e, "unknown note 'H4' at token 1")) << e;
}

TEST(RunLengthParse, RepeatedBoundedNotesMergeIntoTheirSum)
{
  std::vector<int> keys = { 60, 60, 64, 64, 64, 67 };
  std::vector<RunBounds> bounds = { B(2, 3), B(4, 4), B(5, Max), RunBounds(), RunBounds(), B(1, 2) };
  EXPECT_EQ(CollapseRepeatedKeys(keys, bounds), 3u);
  EXPECT_EQ(keys, (std::vector<int>{ 60, 64, 67 }));
  // 2..3 + 4..4 = 6..7; at least 5 then two notes of at least 1 sample each: at least 7.
  EXPECT_EQ(bounds, (std::vector<RunBounds>{ B(6, 7), B(7, Max), B(1, 2) }));
  // Unbounded notes stay unbounded (the behaviour without bounds).
  keys = { 60, 60 };
  bounds = { RunBounds(), RunBounds() };
  CollapseRepeatedKeys(keys, bounds);
  EXPECT_EQ(bounds, (std::vector<RunBounds>{ RunBounds() }));
}

// ---------------------------------------------------------------------------------------------
// Matcher: k-1, k, k+1 around every kind of bound, in every algorithm

TEST(RunLengthMatch, LengthsAroundEachBound)
{
  const std::vector<int> pattern = { 60, 64, 67 };
  const std::size_t k = 5;
  struct Kind
  {
    const char* name;
    RunBounds bounds;
    bool expected[3]; // match at k-1, k, k+1
  };
  const Kind kinds[] = {
    { "at least k", B(k, Max), { false, true, true } },
    { "at most k", B(1, k), { true, true, false } },
    { "exactly k", B(k, k), { false, true, false } },
    { "k..k+3", B(k, k + 3), { false, true, true } },
    { "k-3..k", B(k - 3, k), { true, true, false } },
  };
  struct Algorithm
  {
    MatchMode mode;
    int tolerance;
  };
  // KMP (tolerance 0) and Shift-And (tolerance 1), exact and transposed.
  const Algorithm algorithms[] = { { MatchMode::Exact, 0 }, { MatchMode::Exact, 1 },
    { MatchMode::Transposed, 0 }, { MatchMode::Transposed, 1 } };
  for (const Algorithm& a : algorithms)
  {
    for (const Kind& kind : kinds)
    {
      for (std::size_t note = 0; note < 3; ++note) // the bounded note: first, middle, last
      {
        std::vector<RunBounds> bounds(3);
        bounds[note] = kind.bounds;
        for (int d = -1; d <= 1; ++d)
        {
          // Background, the pattern with the bounded note lasting k + d, background. The
          // other notes last 100 samples: no bound of theirs to meet.
          RunText text;
          text.Add(40, 3);
          for (std::size_t j = 0; j < 3; ++j)
          {
            text.Add(pattern[j], j == note ? static_cast<std::size_t>(static_cast<int>(k) + d) : 100);
          }
          text.Add(40, 3);
          EXPECT_EQ(CountMatches(pattern, bounds, a.mode, a.tolerance, text),
            kind.expected[d + 1] ? 1u : 0u)
            << kind.name << ", note " << note << ", length k" << (d < 0 ? "-1" : d > 0 ? "+1" : "")
            << ", " << MatchModeName(a.mode) << " tolerance " << a.tolerance;
        }
      }
    }
  }
}

TEST(RunLengthMatch, OneNoteTransposedIsAnyRunOfThatLength)
{
  // "Any note held at least 4 samples": the transposed one-note pattern with a bound.
  RunText text;
  const std::size_t lengths[] = { 3, 4, 9, 1, 4 };
  for (std::size_t i = 0; i < 5; ++i)
  {
    text.Add(50 + static_cast<int>(i), lengths[i]);
  }
  NotePatternMatcher matcher;
  std::string error;
  ASSERT_TRUE(matcher.Configure({ 60 }, MatchMode::Transposed, 0, error));
  ASSERT_TRUE(matcher.SetRunBounds({ B(4, Max) }, error));
  std::vector<RunMatch> matches;
  matcher.Find(text.keys, text.lengths, matches);
  EXPECT_EQ(matches, (std::vector<RunMatch>{ { 1, 2 }, { 2, 3 }, { 4, 5 } }));
}

TEST(RunLengthMatch, RandomTextsAgainstTheDefinition)
{
  // Few keys and short runs, so key matches are frequent and the length test decides.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> key(60, 62), length(1, 6);
  const std::vector<int> pattern = { 60, 61, 62 };
  const std::vector<RunBounds> bounds = { B(2, 4), RunBounds(), B(3, Max) };
  for (int trial = 0; trial < 100; ++trial)
  {
    RunText text;
    for (int r = 0; r < 200; ++r)
    {
      text.Add(key(rng), static_cast<std::size_t>(length(rng)));
    }
    for (MatchMode mode : { MatchMode::Exact, MatchMode::Transposed })
    {
      for (int tolerance : { 0, 1 })
      {
        // The definitions: keys within the tolerance per note (exact) or per interval
        // (transposed), and every run within its note's bounds.
        std::size_t expected = 0;
        for (std::size_t i = 0; i + 3 <= text.keys.size(); ++i)
        {
          bool ok = true;
          for (std::size_t j = 0; j < 3 && ok; ++j)
          {
            const int* t = text.keys.data() + i;
            const int deviation = mode == MatchMode::Exact ? t[j] - pattern[j]
              : j == 0                                     ? 0
                       : (t[j] - t[j - 1]) - (pattern[j] - pattern[j - 1]);
            ok = std::abs(deviation) <= tolerance && bounds[j].Contains(text.lengths[i + j]);
          }
          expected += ok ? 1 : 0;
        }
        EXPECT_EQ(CountMatches(pattern, bounds, mode, tolerance, text), expected)
          << "trial " << trial << " " << MatchModeName(mode) << " tolerance " << tolerance;
      }
    }
  }
}

TEST(RunLengthMatch, SetRunBoundsErrors)
{
  NotePatternMatcher matcher;
  std::string error;
  EXPECT_FALSE(matcher.SetRunBounds({ B(1, 2) }, error)); // not configured
  ASSERT_TRUE(matcher.Configure({ 60, 64 }, MatchMode::Exact, 0, error));
  EXPECT_FALSE(matcher.SetRunBounds({ B(1, 2) }, error));
  EXPECT_TRUE(Contains(error, "1 run-length bounds for a pattern of 2 notes")) << error;
  EXPECT_FALSE(matcher.SetRunBounds({ B(3, 2), RunBounds() }, error));
  EXPECT_TRUE(Contains(error, "note 1 (3 to 2 samples) admit no run")) << error;
  // Bounds that bound nothing leave the matcher without bounds (no length test, no cost).
  EXPECT_TRUE(matcher.SetRunBounds({ RunBounds(), RunBounds() }, error));
  EXPECT_FALSE(matcher.HasRunBounds());
  EXPECT_TRUE(matcher.SetRunBounds({ RunBounds(), B(2, 2) }, error));
  EXPECT_TRUE(matcher.HasRunBounds());
  ASSERT_TRUE(matcher.Configure({ 60, 64 }, MatchMode::Exact, 0, error));
  EXPECT_FALSE(matcher.HasRunBounds()); // Configure clears them
}

// ---------------------------------------------------------------------------------------------
// PreparePattern: Held At Least / At Most

TEST(RunLengthPrepare, HeldBoundsApplyToNotesWithoutTheirOwn)
{
  PatternQuerySettings s;
  s.text = "C4 E4{,3} G4";
  s.heldAtLeast = 6;
  PreparedPattern p;
  std::vector<std::string> warnings;
  std::string error;
  ASSERT_TRUE(PreparePattern(s, p, warnings, error)) << error;
  EXPECT_EQ(p.matcher.Bounds(), (std::vector<RunBounds>{ B(6, Max), B(1, 3), B(6, Max) }));
  s.heldAtMost = 8;
  ASSERT_TRUE(PreparePattern(s, p, warnings, error)) << error;
  EXPECT_EQ(p.matcher.Bounds(), (std::vector<RunBounds>{ B(6, 8), B(1, 3), B(6, 8) }));
  // Keys from a .mid file have no bounds of their own: the held bounds apply to all.
  s.fromMidiFile = true;
  s.file = "x.mid";
  s.fileReadable = true;
  s.fileKeys = { 60, 62 };
  ASSERT_TRUE(PreparePattern(s, p, warnings, error)) << error;
  EXPECT_EQ(p.matcher.Bounds(), (std::vector<RunBounds>{ B(6, 8), B(6, 8) }));
  // Defaults (0, 0): no bounds at all, so the default query does exactly what it did.
  PatternQuerySettings plain;
  plain.text = "C4 E4 G4";
  ASSERT_TRUE(PreparePattern(plain, p, warnings, error)) << error;
  EXPECT_FALSE(p.matcher.HasRunBounds());
  EXPECT_FALSE(p.NeedsRunLengths());
}

TEST(RunLengthPrepare, BadHeldBoundsAndMergedNotesSayWhat)
{
  PatternQuerySettings s;
  s.text = "C4 E4";
  s.heldAtLeast = 9;
  s.heldAtMost = 4;
  PreparedPattern p;
  std::vector<std::string> warnings;
  std::string error;
  EXPECT_FALSE(PreparePattern(s, p, warnings, error));
  EXPECT_TRUE(Contains(error, "Held At Least (9) and Held At Most (4)")) << error;
  s.heldAtLeast = -1;
  s.heldAtMost = 0;
  EXPECT_FALSE(PreparePattern(s, p, warnings, error));
  s.heldAtLeast = 0;
  s.text = "C4{2} C4{3} E4";
  error.clear();
  ASSERT_TRUE(PreparePattern(s, p, warnings, error)) << error;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(Contains(warnings[0], "(C4{2} C4{3} E4)")) << warnings[0];
  EXPECT_TRUE(Contains(warnings[0], "searching for C4{5} E4.")) << warnings[0];
}

// ---------------------------------------------------------------------------------------------
// Scans: the length is that of the run as matched; a run cut by a piece border is joined

namespace
{
// A ray: background 40 x3, C4 x3, E4 x`held`, G4 x3, background 40 x3.
std::vector<int> Ray(std::size_t held)
{
  std::vector<int> keys(3, 40);
  keys.insert(keys.end(), 3, 60);
  keys.insert(keys.end(), held, 64);
  keys.insert(keys.end(), 3, 67);
  keys.insert(keys.end(), 3, 40);
  return keys;
}

PreparedPattern PrepareHeld(const std::string& text, int minRun = 1)
{
  PatternQuerySettings s;
  s.text = text;
  s.minimumRunLength = minRun;
  s.reportRunLengths = true;
  PreparedPattern p;
  std::vector<std::string> warnings;
  std::string error;
  EXPECT_TRUE(PreparePattern(s, p, warnings, error)) << error;
  return p;
}
} // namespace

TEST(RunLengthScan, MatchRayReportsLengthsAfterMinimumRunLength)
{
  const PreparedPattern slow = PrepareHeld("C4 E4{8,} G4");
  RayMatchCollector c;
  c.MatchRay(slow, Ray(8).data(), Ray(8).size(), 0);
  c.MatchRay(slow, Ray(7).data(), Ray(7).size(), 1);
  ASSERT_EQ(c.found.size(), 1u);
  EXPECT_EQ(c.found[0].ray, 0);
  EXPECT_EQ(c.found[0].firstSample, 3);
  EXPECT_EQ(c.found[0].lastSample, 3 + 3 + 8 + 3 - 1);
  EXPECT_EQ(c.pool.lengths, (std::vector<std::int64_t>{ 3, 8, 3 }));
  // A one-sample flicker inside E4 dropped by Minimum Run Length 2: the merged run spans it,
  // so it counts for the length (4 + 1 + 3 = 8 samples).
  std::vector<int> flicker = Ray(8);
  flicker[3 + 3 + 4] = 65;
  RayMatchCollector d;
  d.MatchRay(PrepareHeld("C4 E4{8,} G4", 2), flicker.data(), flicker.size(), 0);
  EXPECT_EQ(d.found.size(), 1u);
  RayMatchCollector e; // without the minimum, E4 is two runs of 4 and 3: no slow E4
  e.MatchRay(PrepareHeld("C4 E4{8,} G4", 1), flicker.data(), flicker.size(), 0);
  EXPECT_EQ(e.found.size(), 0u);
}

TEST(RunLengthScan, RunCutByAPieceBorderIsJoinedBeforeTheLengthTest)
{
  // E4 lasts 8 samples (6..13); piece A holds samples 0..9, piece B 9..19 (sample 9 shared):
  // each piece sees at most 4 or 5 of E4, so only the joined run can meet "at least 8".
  const std::vector<int> ray = Ray(8);
  const std::int64_t n = static_cast<std::int64_t>(ray.size());
  for (const char* text : { "C4 E4{8,} G4", "C4 E4{,7} G4" })
  {
    const PreparedPattern p = PrepareHeld(text);
    RayMatchCollector serial;
    serial.MatchRay(p, ray.data(), ray.size(), 0);
    PieceRuns a, b, all;
    a.Add(0, 0, ray.data(), 10);
    b.Add(0, 9, ray.data() + 9, ray.size() - 9);
    all.Append(b); // piece order must not matter
    all.Append(a);
    PatternScanResults joined;
    MatchPieceRuns(p, all, 1, [n](std::int64_t) { return n; }, joined);
    ASSERT_EQ(joined.found.size(), serial.found.size()) << text;
    const bool slowQuery = std::string(text).find("{8,}") != std::string::npos;
    EXPECT_EQ(joined.found.size(), slowQuery ? 1u : 0u) << text;
    if (slowQuery)
    {
      EXPECT_EQ(joined.found[0].firstSample, 3);
      EXPECT_EQ(joined.found[0].lastSample, 16);
      const std::int64_t* lengths = joined.LengthsOf(joined.found[0]);
      EXPECT_EQ(std::vector<std::int64_t>(lengths, lengths + 3), (std::vector<std::int64_t>{ 3, 8, 3 }));
    }
  }
}
