// Core tests of the musical queries (NotePattern): the pattern parser (every error), run-length
// encoding with the minimum run length, and the matchers (KMP and Shift-And) against planted
// patterns and against a naive reference matcher written here from the definitions (the .mid
// reader is tested in Testing/Audio). Plain C++17 and GoogleTest; no VTK.
#include "NotePattern.h"
#include "ScaleMapping.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

using namespace sonicvolume;
namespace fs = std::filesystem;

namespace
{

std::vector<int> Parse(const std::string& text)
{
  std::vector<int> keys;
  std::string error;
  EXPECT_TRUE(ParseNotePattern(text, keys, error)) << text << ": " << error;
  return keys;
}

std::string ParseError(const std::string& text)
{
  std::vector<int> keys = { 1, 2, 3 };
  std::string error;
  EXPECT_FALSE(ParseNotePattern(text, keys, error)) << text;
  EXPECT_TRUE(keys.empty()) << "keys must be cleared on error: " << text;
  return error;
}

bool Contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Parser

TEST(NotePatternParse, EveryKeyNameRoundTrips)
{
  // KeyName (ScaleMapping) writes sharps with octaves in scientific pitch notation; it is an
  // independent writer of the same notation, so parsing its output must give the key back.
  for (int key = 0; key <= 127; ++key)
  {
    int parsed = -5;
    std::string reason;
    ASSERT_TRUE(ParseNoteName(KeyName(key), parsed, reason)) << KeyName(key) << ": " << reason;
    EXPECT_EQ(parsed, key) << KeyName(key);
  }
}

TEST(NotePatternParse, AccidentalsAndEnharmonics)
{
  // Hand-derived values: C4 = 60 (middle C), each semitone one key.
  const struct
  {
    const char* name;
    int key;
  } cases[] = {
    { "C4", 60 }, { "c4", 60 }, { "A4", 69 }, { "Bb3", 58 }, { "bb3", 58 }, { "A#3", 58 },
    { "D#4", 63 }, { "Eb4", 63 }, { "Cb4", 59 }, { "B3", 59 }, { "E#4", 65 }, { "F4", 65 },
    { "Fb4", 64 }, { "B#3", 60 }, { "Cx4", 62 }, { "C##4", 62 }, { "Dbb4", 60 },
    { "C#x4", 63 }, { "Gbbbb4", 63 }, { "C-1", 0 }, { "C#-1", 1 }, { "G9", 127 },
    { "A0", 21 }, { "C\xE2\x99\xAF" "4", 61 }, { "B\xE2\x99\xAD" "3", 58 }, { "C04", 60 },
  };
  for (const auto& c : cases)
  {
    int key = -5;
    std::string reason;
    ASSERT_TRUE(ParseNoteName(c.name, key, reason)) << c.name << ": " << reason;
    EXPECT_EQ(key, c.key) << c.name;
  }
}

TEST(NotePatternParse, NameErrors)
{
  const struct
  {
    const char* name;
    const char* reason;
  } cases[] = {
    { "H4", "unknown note 'H4'" }, { "", "unknown note ''" }, { "C", "has no octave" },
    { "Bb", "has no octave" }, { "C10", "octave 10, outside -1..9" },
    { "C-2", "octave -2, outside -1..9" }, { "G#9", "MIDI key 128, outside 0..127" }, { "B#9", "MIDI key 132, outside 0..127" },
    { "Cb-1", "MIDI key -1, outside 0..127" }, { "C#b4", "mixes sharps and flats" },
    { "C#####4", "more than 4 accidentals" }, { "C4.5", "unknown note" }, { "C-", "unknown note" },
    { "4C", "unknown note" }, { "Cy4", "unknown note" },
  };
  for (const auto& c : cases)
  {
    int key = 0;
    std::string reason;
    EXPECT_FALSE(ParseNoteName(c.name, key, reason)) << c.name;
    EXPECT_TRUE(Contains(reason, c.reason)) << c.name << ": " << reason;
  }
}

TEST(NotePatternParse, NamesNumbersAndSeparators)
{
  EXPECT_EQ(Parse("C4 E4 G4"), (std::vector<int>{ 60, 64, 67 }));
  EXPECT_EQ(Parse("60 64 67"), (std::vector<int>{ 60, 64, 67 }));
  EXPECT_EQ(Parse("Bb3 D#4"), (std::vector<int>{ 58, 63 }));
  EXPECT_EQ(Parse("C4, 64;G4"), (std::vector<int>{ 60, 64, 67 }));
  EXPECT_EQ(Parse("  C4,,E4\n\tG4 ;"), (std::vector<int>{ 60, 64, 67 }));
  EXPECT_EQ(Parse("0 127 060"), (std::vector<int>{ 0, 127, 60 }));
  EXPECT_EQ(Parse("C4"), (std::vector<int>{ 60 }));
}

TEST(NotePatternParse, ErrorsNameTheTokenAndItsPosition)
{
  // The message of the issue, word for word, then the character where the token starts.
  std::string e = ParseError("C4 H4 G4");
  EXPECT_TRUE(Contains(e, "unknown note 'H4' at token 2 (character 4)")) << e;
  e = ParseError("C4,E4,,X9");
  EXPECT_TRUE(Contains(e, "unknown note 'X9' at token 3 (character 8)")) << e;
  // Characters count code points: the sharp sign is one character of three bytes.
  e = ParseError("C\xE2\x99\xAF" "4 H4");
  EXPECT_TRUE(Contains(e, "at token 2 (character 5)")) << e;
  e = ParseError("C");
  EXPECT_TRUE(Contains(e, "note 'C' at token 1 (character 1) has no octave")) << e;
  EXPECT_TRUE(Contains(e, "'C4'")) << e; // the suggested spelling
  e = ParseError("60 64 200");
  EXPECT_TRUE(Contains(e, "MIDI key 200 at token 3 (character 7) is outside 0..127")) << e;
  e = ParseError("128");
  EXPECT_TRUE(Contains(e, "MIDI key 128 at token 1")) << e;
  e = ParseError("-1 60");
  EXPECT_TRUE(Contains(e, "MIDI key -1 at token 1")) << e;
  // A number too large for any integer: named as written, not as its saturated value.
  e = ParseError("99999999999999999999");
  EXPECT_TRUE(Contains(e, "the number '99999999999999999999' at token 1 (character 1) is out of range 0..127")) << e;
  EXPECT_FALSE(Contains(e, "1000000000")) << e;
  e = ParseError("60 -99999999999999999999");
  EXPECT_TRUE(Contains(e, "'-99999999999999999999' at token 2 (character 4) is out of range 0..127")) << e;
  e = ParseError("E4 G#9");
  EXPECT_TRUE(Contains(e, "note 'G#9' at token 2 (character 4) is MIDI key 128")) << e;
  e = ParseError("C12");
  EXPECT_TRUE(Contains(e, "octave 12, outside -1..9")) << e;
  e = ParseError("C#b4");
  EXPECT_TRUE(Contains(e, "mixes sharps and flats")) << e;
  e = ParseError("Cbbbbb4");
  EXPECT_TRUE(Contains(e, "more than 4 accidentals")) << e;
  e = ParseError("60a");
  EXPECT_TRUE(Contains(e, "unknown note '60a' at token 1")) << e;
  e = ParseError("C4 E4 4.5");
  EXPECT_TRUE(Contains(e, "unknown note '4.5' at token 3")) << e;
  // Control bytes are escaped and long tokens cut, so a message stays readable.
  e = ParseError(std::string("C4 \x01Q"));
  EXPECT_TRUE(Contains(e, "'\\x01Q'")) << e;
  e = ParseError(std::string(100, 'Q'));
  EXPECT_TRUE(Contains(e, "'" + std::string(32, 'Q') + "...'")) << e;
  EXPECT_LT(e.size(), 200u);
}

TEST(NotePatternParse, EmptyPattern)
{
  for (const char* text : { "", " ", " , ;\n\t" })
  {
    const std::string e = ParseError(text);
    EXPECT_TRUE(Contains(e, "the pattern is empty")) << e;
    EXPECT_TRUE(Contains(e, "C4 E4 G4")) << e; // says what to write
  }
}

TEST(NotePatternParse, KeysToTextAndCollapse)
{
  EXPECT_EQ(KeysToString({ 60, 64, 67 }), "60 64 67");
  EXPECT_EQ(KeysToNoteNames({ 60, 63, 67 }), "C4 D#4 G4");
  EXPECT_EQ(KeysToNoteNames({ -1 }), "-");
  EXPECT_EQ(KeysToString({}), "");
  std::vector<int> keys = { 60, 60, 64, 64, 64, 60, 67 };
  EXPECT_EQ(CollapseRepeatedKeys(keys), 3u);
  EXPECT_EQ(keys, (std::vector<int>{ 60, 64, 60, 67 }));
}

// ---------------------------------------------------------------------------------------------
// Run-length encoding

namespace
{
std::vector<KeyRun> Rle(const std::vector<int>& keys, std::size_t minRun)
{
  std::vector<KeyRun> runs = { KeyRun{ 99, 9, 9 } };
  RunLengthEncode(keys.data(), keys.size(), minRun, runs);
  return runs;
}

::testing::AssertionResult RunsAre(
  const std::vector<KeyRun>& runs, const std::vector<KeyRun>& expected)
{
  if (runs.size() != expected.size())
  {
    return ::testing::AssertionFailure() << runs.size() << " runs, expected " << expected.size();
  }
  for (std::size_t i = 0; i < runs.size(); ++i)
  {
    if (runs[i].key != expected[i].key || runs[i].begin != expected[i].begin ||
      runs[i].end != expected[i].end)
    {
      return ::testing::AssertionFailure()
        << "run " << i << " is (" << runs[i].key << ", " << runs[i].begin << ", " << runs[i].end
        << "), expected (" << expected[i].key << ", " << expected[i].begin << ", "
        << expected[i].end << ")";
    }
  }
  return ::testing::AssertionSuccess();
}
} // namespace

TEST(RunLength, PlainRuns)
{
  EXPECT_TRUE(RunsAre(Rle({}, 1), {}));
  EXPECT_TRUE(RunsAre(Rle({ 60 }, 1), { { 60, 0, 1 } }));
  EXPECT_TRUE(RunsAre(Rle({ 60, 60, 62, 62, 62, 64 }, 1), { { 60, 0, 2 }, { 62, 2, 5 }, { 64, 5, 6 } }));
  EXPECT_TRUE(RunsAre(Rle({ 60, 60, 62, 62, 62, 64 }, 0), { { 60, 0, 2 }, { 62, 2, 5 }, { 64, 5, 6 } }));
  EXPECT_TRUE(RunsAre(Rle({ -1, -1, 60, -1 }, 1), { { -1, 0, 2 }, { 60, 2, 3 }, { -1, 3, 4 } }));
}

TEST(RunLength, MinimumRunDropsFlickersAndMergesNeighbours)
{
  // A one-sample flicker inside an area: the area is one run over all five samples.
  EXPECT_TRUE(RunsAre(Rle({ 60, 60, 62, 60, 60 }, 2), { { 60, 0, 5 } }));
  // A flicker between two different areas belongs to neither.
  EXPECT_TRUE(RunsAre(Rle({ 60, 60, 62, 64, 64 }, 2), { { 60, 0, 2 }, { 64, 3, 5 } }));
  // Leading and trailing flickers are dropped.
  EXPECT_TRUE(RunsAre(Rle({ 62, 60, 60, 65 }, 2), { { 60, 1, 3 } }));
  // Several flickers in a row, then the same key again: merged across all of them.
  EXPECT_TRUE(RunsAre(Rle({ 60, 60, 60, 61, 62, 61, 60, 60, 60, 64, 64 }, 3),
    { { 60, 0, 9 } }));
  EXPECT_TRUE(RunsAre(Rle({ 60, 60, 60, 61, 62, 61, 60, 60, 60, 64, 64, 64 }, 3),
    { { 60, 0, 9 }, { 64, 9, 12 } }));
  // Everything shorter than the minimum: no run at all.
  EXPECT_TRUE(RunsAre(Rle({ 60, 62, 60, 62 }, 2), {}));
  // A short "no note" run is a flicker too.
  EXPECT_TRUE(RunsAre(Rle({ 60, 60, -1, 60, 60 }, 2), { { 60, 0, 5 } }));
}

TEST(RunLength, RandomSequencesAgainstTheDefinition)
{
  // The three steps of the definition done literally, one after the other, on random data.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial)
  {
    const std::size_t n = rng() % 60;
    const std::size_t minRun = rng() % 4;
    std::vector<int> keys(n);
    for (auto& k : keys)
    {
      k = 60 + static_cast<int>(rng() % 3) - (rng() % 10 == 0 ? 61 : 0);
    }
    std::vector<KeyRun> plain;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (plain.empty() || plain.back().key != keys[i])
        plain.push_back(KeyRun{ keys[i], i, i + 1 });
      else
        plain.back().end = i + 1;
    }
    std::vector<KeyRun> kept;
    for (const KeyRun& r : plain)
      if (r.Length() >= minRun)
        kept.push_back(r);
    std::vector<KeyRun> merged;
    for (const KeyRun& r : kept)
    {
      if (!merged.empty() && merged.back().key == r.key)
        merged.back().end = r.end;
      else
        merged.push_back(r);
    }
    ASSERT_TRUE(RunsAre(Rle(keys, minRun), merged)) << "trial " << trial;
  }
}

// ---------------------------------------------------------------------------------------------
// Matching

namespace
{
// The definition, checked at every start position: O(n m), no cleverness.
std::vector<RunMatch> NaiveMatches(
  const std::vector<int>& text, const std::vector<int>& pattern, MatchMode mode, int tolerance)
{
  std::vector<RunMatch> out;
  const std::size_t m = pattern.size();
  for (std::size_t b = 0; b + m <= text.size(); ++b)
  {
    bool ok = true;
    for (std::size_t j = 0; j < m && ok; ++j)
    {
      ok = IsNoteKey(text[b + j]);
      if (ok && mode == MatchMode::Exact)
      {
        ok = std::abs(text[b + j] - pattern[j]) <= tolerance;
      }
      if (ok && mode == MatchMode::Transposed && j > 0)
      {
        const int interval = text[b + j] - text[b + j - 1];
        ok = std::abs(interval - (pattern[j] - pattern[j - 1])) <= tolerance;
      }
    }
    if (ok)
    {
      out.push_back(RunMatch{ b, b + m });
    }
  }
  return out;
}

std::vector<RunMatch> Find(
  const std::vector<int>& text, const std::vector<int>& pattern, MatchMode mode, int tolerance)
{
  NotePatternMatcher matcher;
  std::string error;
  EXPECT_TRUE(matcher.Configure(pattern, mode, tolerance, error)) << error;
  std::vector<RunMatch> out;
  matcher.Find(text, out);
  return out;
}

std::vector<std::size_t> Begins(const std::vector<RunMatch>& matches, std::size_t m)
{
  std::vector<std::size_t> b;
  for (const RunMatch& r : matches)
  {
    EXPECT_EQ(r.endRun - r.beginRun, m);
    b.push_back(r.beginRun);
  }
  return b;
}

// A background that can hold no occurrence of the test pattern C4 E4 G4 (60 64 67, intervals
// +4 +3) in any mode used below: keys 40 and 41 alternate (intervals +-1), far below it.
std::vector<int> Background(std::size_t n)
{
  std::vector<int> t(n);
  for (std::size_t i = 0; i < n; ++i)
    t[i] = 40 + static_cast<int>(i % 2);
  return t;
}

void Plant(std::vector<int>& text, std::size_t at, const std::vector<int>& keys)
{
  for (std::size_t j = 0; j < keys.size(); ++j)
    text[at + j] = keys[j];
}
} // namespace

TEST(NotePatternMatch, ExactFindsPlantedPatternsOnlyThere)
{
  const std::vector<int> pattern = { 60, 64, 67 };
  std::vector<int> text = Background(100);
  Plant(text, 10, pattern);
  Plant(text, 50, pattern);
  Plant(text, 97, pattern); // at the very end
  Plant(text, 30, { 62, 66, 69 }); // transposed: not an exact match
  Plant(text, 70, { 60, 64, 68 }); // one semitone off
  EXPECT_EQ(Begins(Find(text, pattern, MatchMode::Exact, 0), 3), (std::vector<std::size_t>{ 10, 50, 97 }));
  // Negative control: the same text without the planted copies has no match.
  EXPECT_TRUE(Find(Background(100), pattern, MatchMode::Exact, 0).empty());
}

TEST(NotePatternMatch, TransposedFindsAnyStartKey)
{
  const std::vector<int> pattern = { 60, 64, 67 };
  std::vector<int> text = Background(100);
  Plant(text, 0, pattern);
  Plant(text, 20, { 62, 66, 69 });   // up a tone
  Plant(text, 40, { 48, 52, 55 });   // down an octave
  Plant(text, 60, { 120, 124, 127 }); // at the top of the key range
  Plant(text, 80, { 60, 63, 67 });   // minor triad: other intervals
  EXPECT_EQ(Begins(Find(text, pattern, MatchMode::Transposed, 0), 3),
    (std::vector<std::size_t>{ 0, 20, 40, 60 }));
  EXPECT_EQ(Begins(Find(text, pattern, MatchMode::Exact, 0), 3), (std::vector<std::size_t>{ 0 }));
}

TEST(NotePatternMatch, ToleranceAcceptsDeviationsUpToK)
{
  const std::vector<int> pattern = { 60, 64, 67 };
  std::vector<int> text = Background(100);
  Plant(text, 5, { 61, 63, 67 });  // deviations +1 -1 0: within 1
  Plant(text, 25, { 60, 64, 67 }); // exact
  Plant(text, 45, { 59, 65, 68 }); // within 1
  Plant(text, 65, { 62, 64, 67 }); // first note 2 off
  Plant(text, 85, { 60, 64, 69 }); // last note 2 off
  EXPECT_EQ(Begins(Find(text, pattern, MatchMode::Exact, 1), 3), (std::vector<std::size_t>{ 5, 25, 45 }));
  EXPECT_EQ(Begins(Find(text, pattern, MatchMode::Exact, 2), 3),
    (std::vector<std::size_t>{ 5, 25, 45, 65, 85 }));
}

TEST(NotePatternMatch, TransposedWithToleranceComparesIntervals)
{
  const std::vector<int> pattern = { 60, 64, 67 }; // intervals +4 +3
  std::vector<int> text = Background(100);
  Plant(text, 10, { 70, 75, 78 }); // +5 +3: within 1
  Plant(text, 30, { 50, 53, 57 }); // +3 +4: within 1
  Plant(text, 50, { 50, 56, 59 }); // +6 +3: 2 off
  EXPECT_EQ(Begins(Find(text, pattern, MatchMode::Transposed, 1), 3), (std::vector<std::size_t>{ 10, 30 }));
  EXPECT_EQ(Begins(Find(text, pattern, MatchMode::Transposed, 2), 3),
    (std::vector<std::size_t>{ 10, 30, 50 }));
}

TEST(NotePatternMatch, OverlappingOccurrencesAndKmpBorders)
{
  EXPECT_EQ(Begins(Find({ 60, 62, 60, 62, 60 }, { 60, 62, 60 }, MatchMode::Exact, 0), 3),
    (std::vector<std::size_t>{ 0, 2 }));
  // A, A, B in A, A, A, B: the classic case where the failure function must fall back.
  EXPECT_EQ(Begins(Find({ 1, 1, 1, 2 }, { 1, 1, 2 }, MatchMode::Exact, 0), 3), (std::vector<std::size_t>{ 1 }));
  EXPECT_EQ(Begins(Find({ 1, 2, 1, 2, 1, 2, 3 }, { 1, 2, 1, 2, 3 }, MatchMode::Exact, 0), 5),
    (std::vector<std::size_t>{ 2 }));
  // Transposed overlap: the interval sequence +2 -2 +2 -2.
  EXPECT_EQ(Begins(Find({ 60, 62, 60, 62, 60, 70, 72, 70 }, { 50, 52, 50 }, MatchMode::Transposed, 0), 3),
    (std::vector<std::size_t>{ 0, 2, 5 }));
}

TEST(NotePatternMatch, NoNoteRunsBreakMatches)
{
  const std::vector<int> p = { 60, 64 };
  EXPECT_TRUE(Find({ 60, -1, 64 }, p, MatchMode::Exact, 0).empty());
  EXPECT_EQ(Begins(Find({ 60, 64, -1, 60, 64 }, p, MatchMode::Exact, 0), 2), (std::vector<std::size_t>{ 0, 3 }));
  // Transposed: -1 -> 3 is an interval of +4 numerically, but -1 is no note.
  EXPECT_TRUE(Find({ -1, 3 }, p, MatchMode::Transposed, 0).empty());
  EXPECT_TRUE(Find({ 124, 128 }, p, MatchMode::Transposed, 0).empty()); // 128 is no note either
  // Tolerance: |-1 - 0| <= 1, but -1 is still no note.
  EXPECT_TRUE(Find({ -1, 1 }, { 0, 1 }, MatchMode::Exact, 1).empty());
  EXPECT_EQ(Begins(Find({ 0, 1 }, { 0, 1 }, MatchMode::Exact, 1), 2), (std::vector<std::size_t>{ 0 }));
  EXPECT_TRUE(Find({ 61, -1, 65 }, p, MatchMode::Transposed, 1).empty());
}

TEST(NotePatternMatch, OneNotePatterns)
{
  EXPECT_EQ(Begins(Find({ 60, 62, 60, -1, 60 }, { 60 }, MatchMode::Exact, 0), 1),
    (std::vector<std::size_t>{ 0, 2, 4 }));
  // Transposed: any note is the one-note pattern transposed; "no note" is not.
  EXPECT_EQ(Begins(Find({ 60, 62, -1, 10 }, { 60 }, MatchMode::Transposed, 0), 1),
    (std::vector<std::size_t>{ 0, 1, 3 }));
  // Pattern longer than the text.
  EXPECT_TRUE(Find({ 60, 64 }, { 60, 64, 67 }, MatchMode::Exact, 0).empty());
  EXPECT_TRUE(Find({ 60, 64 }, { 60, 64, 67 }, MatchMode::Transposed, 1).empty());
  EXPECT_TRUE(Find({}, { 60 }, MatchMode::Exact, 0).empty());
}

TEST(NotePatternMatch, AlgorithmsAgreeWithTheDefinitionOnRandomData)
{
  // Small alphabets make many (overlapping) matches, the hard case for KMP borders and for
  // the Shift-And state; patterns of 65..150 notes exercise the multi-word Shift-And.
  std::mt19937 rng(12345);
  std::size_t total = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    const MatchMode mode = (trial % 2) ? MatchMode::Transposed : MatchMode::Exact;
    const int tolerance = static_cast<int>(rng() % 3);
    const bool longPattern = trial % 10 == 0;
    const std::size_t m = longPattern ? 65 + rng() % 86 : 1 + rng() % 6;
    std::vector<int> pattern(m);
    for (auto& k : pattern)
      k = 60 + static_cast<int>(rng() % 4);
    std::vector<int> text;
    const std::size_t n = longPattern ? 600 : 1 + rng() % 80;
    while (text.size() < n)
    {
      if (rng() % 4 == 0)
      {
        // A (possibly transposed, possibly perturbed) copy of the pattern.
        const int shift = mode == MatchMode::Transposed ? static_cast<int>(rng() % 9) - 4 : 0;
        for (int k : pattern)
          text.push_back(k + shift + (rng() % 8 == 0 ? static_cast<int>(rng() % 3) - 1 : 0));
      }
      else
      {
        const unsigned r = rng() % 20;
        text.push_back(r == 0 ? -1 : (r == 1 ? 200 : 60 + static_cast<int>(rng() % 4)));
      }
    }
    const auto expected = NaiveMatches(text, pattern, mode, tolerance);
    const auto got = Find(text, pattern, mode, tolerance);
    ASSERT_EQ(got, expected) << "trial " << trial << " mode " << MatchModeName(mode)
                             << " tolerance " << tolerance << " m " << m;
    total += expected.size();
  }
  EXPECT_GT(total, 1000u); // the random texts really contain matches
}

TEST(NotePatternMatch, ConfigureErrorsAndAlgorithmChoice)
{
  NotePatternMatcher matcher;
  std::string error;
  EXPECT_FALSE(matcher.Configure({}, MatchMode::Exact, 0, error));
  EXPECT_TRUE(Contains(error, "the pattern is empty")) << error;
  EXPECT_FALSE(matcher.Configure({ 60, 128 }, MatchMode::Exact, 0, error));
  EXPECT_TRUE(Contains(error, "pattern key 128 at position 2 is outside 0..127")) << error;
  EXPECT_FALSE(matcher.Configure({ 60 }, MatchMode::Exact, -1, error));
  EXPECT_TRUE(Contains(error, "tolerance -1")) << error;
  EXPECT_FALSE(matcher.Configure({ 60 }, MatchMode::Exact, 128, error));
  EXPECT_FALSE(matcher.Configure({ 60 }, static_cast<MatchMode>(5), 0, error));
  EXPECT_TRUE(Contains(error, "unknown match mode 5")) << error;
  std::vector<RunMatch> none;
  matcher.Find({ 60, 60 }, none); // after a failed Configure: no match, no crash
  EXPECT_TRUE(none.empty());

  ASSERT_TRUE(matcher.Configure({ 60, 64 }, MatchMode::Exact, 0, error));
  EXPECT_STREQ(matcher.Algorithm(), "KMP");
  ASSERT_TRUE(matcher.Configure({ 60, 64 }, MatchMode::Transposed, 2, error));
  EXPECT_STREQ(matcher.Algorithm(), "Shift-And");
  EXPECT_EQ(matcher.Pattern(), (std::vector<int>{ 60, 64 }));
  EXPECT_EQ(matcher.Tolerance(), 2);
  EXPECT_EQ(matcher.Mode(), MatchMode::Transposed);
}

// The byte-key encoder (used on MIDI Field's one-byte MIDIKey) finds its run ends eight keys
// at a time; it must give the runs of the int encoder on every input. Random rays with long
// and short runs, every minimum run length, lengths around the word size, and -1 keys.
TEST(RunLengthEncode, ByteKeysGiveTheSameRunsAsIntKeys)
{
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> key(-1, 127), length(1, 20), size(0, 70);
  int compared = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    std::vector<int> keys;
    const int target = size(rng);
    while (static_cast<int>(keys.size()) < target)
    {
      const int k = trial % 3 == 0 ? key(rng) % 3 + 60 : key(rng); // few distinct keys too
      keys.insert(keys.end(), static_cast<std::size_t>(length(rng) % (trial % 5 + 1) + 1), k);
    }
    keys.resize(static_cast<std::size_t>(target));
    const std::vector<std::int8_t> bytes(keys.begin(), keys.end());
    for (std::size_t minRun = 1; minRun <= 4; ++minRun)
    {
      std::vector<KeyRun> fromBytes = { KeyRun{ 99, 9, 9 } };
      RunLengthEncode(bytes.data(), bytes.size(), minRun, fromBytes);
      ASSERT_TRUE(RunsAre(fromBytes, Rle(keys, minRun))) << "trial " << trial << " minRun " << minRun;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 12000);
}

// GatherRays transposes in 8 x 8 byte blocks; every block size and edge must equal the plain
// element-by-element copy (sizes below, at and above multiples of eight, negative strides).
TEST(GatherRays, EqualsThePlainTransposition)
{
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(-128, 127);
  for (std::size_t rays : { 1u, 7u, 8u, 9u, 16u, 63u, 64u })
  {
    for (std::size_t samples : { 1u, 5u, 8u, 15u, 16u, 33u })
    {
      for (std::ptrdiff_t stride : { std::ptrdiff_t(rays), std::ptrdiff_t(rays + 13), -std::ptrdiff_t(rays + 3) })
      {
        const std::size_t rows = samples;
        const std::size_t width = static_cast<std::size_t>(std::abs(stride));
        std::vector<std::int8_t> grid(rows * width + 64);
        for (auto& v : grid)
        {
          v = static_cast<std::int8_t>(byte(rng));
        }
        // Row 0 at the start for a positive stride, at the end for a negative one.
        const std::int8_t* origin = stride > 0 ? grid.data() : grid.data() + (rows - 1) * width;
        std::vector<std::int8_t> got(rays * samples, 0), want(rays * samples, 1);
        GatherRays(origin, stride, samples, rays, got.data());
        for (std::size_t r = 0; r < rays; ++r)
        {
          for (std::size_t j = 0; j < samples; ++j)
          {
            want[r * samples + j] = origin[static_cast<std::ptrdiff_t>(j) * stride + static_cast<std::ptrdiff_t>(r)];
          }
        }
        ASSERT_EQ(got, want) << rays << " rays, " << samples << " samples, stride " << stride;
      }
    }
  }
}
