// The sound matrix as chords (Filters/Core/SoundMatrixChords.h) on hand-built key matrices:
// every frame holds exactly the distinct keys of the chosen rays at its column, the voice
// limit and the ray choice are respected, held notes are merged, and the modes carry the
// notes' timing and equal-tempered pitch. GoogleTest, no VTK.
#include "SoundMatrixChords.h"

#include "ScaleMapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace sonicvolume;

namespace
{
constexpr int S = SilentKey;

// 4 rays x 6 columns. Ray 0 holds C4 for three columns then moves; ray 2 doubles ray 0's E4 at
// column 3; ray 3 is silent (outside the data) at columns 0 and 5.
KeyMatrix Hand()
{
  KeyMatrix m;
  m.rays = 4;
  m.columns = 6;
  m.keys = {
    60, 60, 60, 64, 64, 62, // ray 0
    64, 65, 65, 65, 67, 67, // ray 1
    67, 67, 69, 64, 71, 72, // ray 2
    S, 72, 72, 72, 74, S,   // ray 3
  };
  return m;
}

// The distinct keys of `rays` at column c of m, ascending (the frame's expected keys).
std::vector<int> ColumnKeys(const KeyMatrix& m, const std::vector<int>& rays, int c)
{
  std::set<int> keys;
  for (int r : rays)
    if (m.At(r, c) != SilentKey)
      keys.insert(m.At(r, c));
  return { keys.begin(), keys.end() };
}

std::vector<int> FrameKeys(const ChordFrame& f)
{
  std::vector<int> keys;
  for (const ChordVoice& v : f.voices)
    keys.push_back(v.key);
  return keys;
}

std::vector<ChordFrame> Frames(const KeyMatrix& m, const ChordSettings& s)
{
  std::vector<ChordFrame> frames;
  std::string error;
  EXPECT_TRUE(BuildChordFrames(m, s, frames, error)) << error;
  return frames;
}
} // namespace

TEST(SoundMatrixChords, EveryFrameHasExactlyTheColumnKeysOfAllRays)
{
  const KeyMatrix m = Hand();
  const auto frames = Frames(m, ChordSettings());
  ASSERT_EQ(frames.size(), 6u);
  for (int c = 0; c < m.columns; ++c)
  {
    EXPECT_EQ(frames[c].column, c);
    EXPECT_EQ(FrameKeys(frames[c]), ColumnKeys(m, { 0, 1, 2, 3 }, c)) << "column " << c;
  }
  // Column 3: rays 0 and 2 both hold E4; it sounds once, from ray 0 (the first chosen ray).
  ASSERT_EQ(FrameKeys(frames[3]), (std::vector<int>{ 64, 65, 72 }));
  EXPECT_EQ(frames[3].voices[0].ray, 0);
}

TEST(SoundMatrixChords, RayChoiceEveryKthAndList)
{
  const KeyMatrix m = Hand();
  ChordSettings s;
  s.choice = RayChoice::EveryKth;
  s.stride = 2; // rays 0 and 2
  auto frames = Frames(m, s);
  for (int c = 0; c < m.columns; ++c)
  {
    EXPECT_EQ(FrameKeys(frames[c]), ColumnKeys(m, { 0, 2 }, c)) << "column " << c;
    for (const ChordVoice& v : frames[c].voices)
      EXPECT_TRUE(v.ray == 0 || v.ray == 2);
  }
  s.choice = RayChoice::List;
  s.rayList = { 3, 1, 3 }; // a repeat counts once
  frames = Frames(m, s);
  for (int c = 0; c < m.columns; ++c)
    EXPECT_EQ(FrameKeys(frames[c]), ColumnKeys(m, { 1, 3 }, c)) << "column " << c;
  // Column 0: ray 3 is silent, so the frame is ray 1's E4 alone.
  EXPECT_EQ(FrameKeys(frames[0]), (std::vector<int>{ 64 }));
}

TEST(SoundMatrixChords, VoiceLimitKeepsTheFirstRaysOrAnEvenSpread)
{
  // 8 rays, one column, keys 60 + 2 r: distinct, so the limit alone decides.
  KeyMatrix m;
  m.rays = 8;
  m.columns = 1;
  for (int r = 0; r < 8; ++r)
    m.keys.push_back(60 + 2 * r);
  ChordSettings s;
  s.voiceLimit = 3;
  auto frames = Frames(m, s);
  EXPECT_EQ(FrameKeys(frames[0]), (std::vector<int>{ 60, 62, 64 })); // rays 0, 1, 2
  s.priority = VoicePriority::EvenSpread;
  frames = Frames(m, s);
  // round(i * 7 / 2), i = 0, 1, 2 -> rays 0, 4 (3.5 rounds up), 7.
  EXPECT_EQ(FrameKeys(frames[0]), (std::vector<int>{ 60, 68, 74 }));
  // With an explicit list the list's order is the priority.
  s.priority = VoicePriority::RayOrder;
  s.choice = RayChoice::List;
  s.rayList = { 7, 0, 5, 2 };
  frames = Frames(m, s);
  EXPECT_EQ(FrameKeys(frames[0]), (std::vector<int>{ 60, 70, 74 })); // rays 7, 0, 5
  // The limit counts distinct keys: a doubled key does not use a voice.
  KeyMatrix d;
  d.rays = 4;
  d.columns = 1;
  d.keys = { 60, 60, 64, 67 };
  s = ChordSettings();
  s.voiceLimit = 3;
  frames = Frames(d, s);
  EXPECT_EQ(FrameKeys(frames[0]), (std::vector<int>{ 60, 64, 67 }));
  // No frame of the hand matrix exceeds the limit, under either priority.
  for (VoicePriority p : { VoicePriority::RayOrder, VoicePriority::EvenSpread })
  {
    s.priority = p;
    s.voiceLimit = 2;
    for (const ChordFrame& f : Frames(Hand(), s))
      EXPECT_LE(f.voices.size(), 2u);
  }
}

TEST(SoundMatrixChords, HeldNotesAreMergedAndReStruckOnRequest)
{
  const KeyMatrix m = Hand();
  const auto frames = Frames(m, ChordSettings());
  const auto held = ChordNotes(frames, true);
  // Ray 0: C4 columns 0-2, E4 3-4, D4 5. Ray 1: E4 0, F4 1-3, G4 4-5. Ray 2: G4 0-1, A4 2,
  // (E4 at 3 doubles ray 0's and is dropped), B4 4, C5 5. Ray 3: C5 1-3, D5 4.
  auto find = [&](int ray, int first) -> const ChordNote*
  {
    for (const ChordNote& n : held)
      if (n.ray == ray && n.firstColumn == first)
        return &n;
    return nullptr;
  };
  struct Expected { int ray, key, first, columns; };
  const Expected expected[] = { { 0, 60, 0, 3 }, { 0, 64, 3, 2 }, { 0, 62, 5, 1 }, { 1, 64, 0, 1 },
    { 1, 65, 1, 3 }, { 1, 67, 4, 2 }, { 2, 67, 0, 2 }, { 2, 69, 2, 1 }, { 2, 71, 4, 1 },
    { 2, 72, 5, 1 }, { 3, 72, 1, 3 }, { 3, 74, 4, 1 } };
  ASSERT_EQ(held.size(), std::size(expected));
  for (const Expected& e : expected)
  {
    const ChordNote* n = find(e.ray, e.first);
    ASSERT_NE(n, nullptr) << "ray " << e.ray << " column " << e.first;
    EXPECT_EQ(n->key, e.key);
    EXPECT_EQ(n->columns, e.columns) << "ray " << e.ray << " column " << e.first;
  }
  // Ordered by first column, then ray (the MIDI writer's and reader's tie order).
  for (std::size_t i = 1; i < held.size(); ++i)
    EXPECT_TRUE(held[i - 1].firstColumn < held[i].firstColumn ||
      (held[i - 1].firstColumn == held[i].firstColumn && held[i - 1].ray < held[i].ray));
  // Re-struck: one note per voice per frame, each one column long.
  const auto struck = ChordNotes(frames, false);
  std::size_t voices = 0;
  for (const ChordFrame& f : frames)
    voices += f.voices.size();
  EXPECT_EQ(struck.size(), voices);
  for (const ChordNote& n : struck)
    EXPECT_EQ(n.columns, 1);
  // Merging loses no frame: the held notes cover exactly the frames' voices.
  std::size_t covered = 0;
  for (const ChordNote& n : held)
    covered += static_cast<std::size_t>(n.columns);
  EXPECT_EQ(covered, voices);
}

TEST(SoundMatrixChords, ModesCarryTimingPitchAndDegree)
{
  const auto notes = ChordNotes(Frames(Hand(), ChordSettings()), true);
  ChordTiming t;
  t.columnSeconds = 0.5;
  t.columnDistance = 2.0;
  t.amplitude = 0.25;
  t.a4Hz = 432.0;
  const std::vector<int> degreeKeys = { 60, 62, 64, 65, 67, 69, 71 }; // C major, one octave
  const auto modes = ChordModes(notes, t, degreeKeys);
  ASSERT_EQ(modes.size(), notes.size());
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(modes[i].onset, notes[i].firstColumn * 0.5);
    EXPECT_DOUBLE_EQ(modes[i].duration, notes[i].columns * 0.5);
    EXPECT_DOUBLE_EQ(modes[i].distance, notes[i].firstColumn * 2.0);
    EXPECT_DOUBLE_EQ(modes[i].length, notes[i].columns * 2.0);
    EXPECT_DOUBLE_EQ(modes[i].durationDistance, modes[i].length);
    EXPECT_DOUBLE_EQ(modes[i].distancePerSecond, 4.0);
    EXPECT_DOUBLE_EQ(modes[i].amplitude, 0.25);
    // Equal temperament from the given A4: 1e-12 relative is a few ulps of exp2.
    EXPECT_NEAR(modes[i].frequency, 432.0 * std::pow(2.0, (notes[i].key - 69) / 12.0),
      1e-12 * modes[i].frequency);
    const auto at = std::find(degreeKeys.begin(), degreeKeys.end(), notes[i].key);
    EXPECT_EQ(modes[i].degree, at == degreeKeys.end() ? SilentDegree : int(at - degreeKeys.begin()));
  }
}

TEST(SoundMatrixChords, ARenderedChordHasOnePeakPerDistinctKey)
{
  // One column, rays C4 E4 E4 G4: the doubled E4 sounds once at the same amplitude as the
  // others, so the three partials have equal level. Checked on the synthesised samples by
  // Hann-windowed single-bin DFTs over the whole second: the partials are >= 50 Hz apart, 50
  // of the window's 1 Hz bins, where a Hann window leaks below 1e-5, so the three levels agree
  // within 1 % (same amplitude and envelope); a doubled key summed twice would read 2x.
  KeyMatrix m;
  m.rays = 4;
  m.columns = 1;
  m.keys = { 60, 64, 64, 67 };
  const auto modes = ChordModes(ChordNotes(Frames(m, ChordSettings()), true), ChordTiming{ 1.0, 1.0, 0.3, 440.0 }, {});
  ASSERT_EQ(modes.size(), 3u);
  SynthParameters p;
  p.envelope = SynthParameters::ExponentialInTime; // exp(-t): close to steady over the second
  std::vector<float> x;
  SynthReport report;
  std::string error;
  ASSERT_TRUE(Synthesize(modes, 1.0, p, x, report, error)) << error;
  auto level = [&](double hz)
  {
    double re = 0.0, im = 0.0;
    for (std::size_t n = 0; n < x.size(); ++n)
    {
      const double pi = 3.14159265358979323846;
      const double hann = 0.5 - 0.5 * std::cos(2.0 * pi * n / x.size());
      const double w = 2.0 * pi * hz * n / p.sampleRate;
      re += hann * x[n] * std::cos(w);
      im += hann * x[n] * std::sin(w);
    }
    return std::hypot(re, im);
  };
  const double c4 = level(KeyToFrequency(60)), e4 = level(KeyToFrequency(64)), g4 = level(KeyToFrequency(67));
  EXPECT_NEAR(e4 / c4, 1.0, 0.01);
  EXPECT_NEAR(g4 / c4, 1.0, 0.01);
}

TEST(SoundMatrixChords, BadInputIsRefusedWithAMessage)
{
  std::vector<ChordFrame> frames;
  std::string error;
  KeyMatrix m = Hand();
  ChordSettings s;
  s.choice = RayChoice::List;
  s.rayList = { 1, 4 };
  EXPECT_FALSE(BuildChordFrames(m, s, frames, error));
  EXPECT_NE(error.find("ray 4"), std::string::npos) << error;
  s.rayList.clear();
  EXPECT_FALSE(BuildChordFrames(m, s, frames, error));
  EXPECT_NE(error.find("empty"), std::string::npos) << error;
  s = ChordSettings();
  s.choice = RayChoice::EveryKth;
  s.stride = 0;
  EXPECT_FALSE(BuildChordFrames(m, s, frames, error));
  s = ChordSettings();
  s.voiceLimit = -1;
  EXPECT_FALSE(BuildChordFrames(m, s, frames, error));
  m.keys[7] = 200;
  EXPECT_FALSE(BuildChordFrames(m, ChordSettings(), frames, error));
  EXPECT_NE(error.find("200"), std::string::npos) << error;
  m.keys.pop_back();
  EXPECT_FALSE(BuildChordFrames(m, ChordSettings(), frames, error));
  EXPECT_NE(error.find("malformed"), std::string::npos) << error;
  EXPECT_TRUE(frames.empty());

  std::vector<int> rays;
  ASSERT_TRUE(ParseRayList(" 0, 3 5 ", rays, error)) << error;
  EXPECT_EQ(rays, (std::vector<int>{ 0, 3, 5 }));
  EXPECT_FALSE(ParseRayList("0 x3", rays, error));
  EXPECT_NE(error.find("x3"), std::string::npos) << error;
  EXPECT_FALSE(ParseRayList("-1", rays, error));
  EXPECT_FALSE(ParseRayList("  ", rays, error));
}

TEST(SoundMatrixChords, SilentColumnsGiveEmptyFrames)
{
  KeyMatrix m;
  m.rays = 2;
  m.columns = 3;
  m.keys = { S, 60, S, S, S, S };
  const auto frames = Frames(m, ChordSettings());
  EXPECT_TRUE(frames[0].voices.empty());
  EXPECT_EQ(FrameKeys(frames[1]), (std::vector<int>{ 60 }));
  EXPECT_EQ(SoundingFrames(frames), 1);
}
