// Core tests of the temporal comparison (TemporalChange.h): mode matching between two steps of
// one ray, the alarm rule, the earcon and the layout of the sequence. Ground truth from closed
// forms; no VTK.
#include "ModalSynth.h"
#include "RayMarch.h"
#include "ScaleMapping.h"
#include "TemporalChange.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{
Mode At(double distance, double length, int key, double frequency, double onset)
{
  Mode mode;
  mode.distance = distance;
  mode.length = length;
  mode.key = key;
  mode.degree = 0;
  mode.frequency = frequency;
  mode.onset = onset;
  mode.duration = 0.5;
  mode.amplitude = 0.5;
  return mode;
}

// Three notes C4 E4 G4 along a ray of length 3, one second each.
std::vector<Mode> Triad()
{
  return { At(0.0, 1.0, 60, KeyToFrequency(60), 0.0), At(1.0, 1.0, 64, KeyToFrequency(64), 1.0),
    At(2.0, 1.0, 67, KeyToFrequency(67), 2.0) };
}

ScaleMapping Continuous(double lo, double hi)
{
  MappingParameters p;
  p.scale = Scale::Major;
  p.octaves = 2;
  p.tonicKey = 60;
  p.rangeMin = lo;
  p.rangeMax = hi;
  p.continuousPitch = true;
  ScaleMapping m;
  std::string error;
  EXPECT_TRUE(m.Configure(p, error)) << error;
  return m;
}
} // namespace

TEST(TemporalChange, IdenticalStepsDoNotChange)
{
  const StepChange c = CompareSteps(Triad(), Triad());
  EXPECT_EQ(c.matched, 3);
  EXPECT_EQ(c.ChangedModes(), 0);
  // Exactly zero: the same modes give log2(1) = 0 and no onset difference.
  EXPECT_EQ(c.maxCents, 0.0);
  EXPECT_EQ(c.maxOnsetShift, 0.0);
  EXPECT_FALSE(IsAlarm(c, AlarmRule{}));
}

TEST(TemporalChange, ContinuousPitchGivesTheClosedFormCents)
{
  // C major over two octaves, range [0, 4]: key(v) = 60 + 23 v / 4, so a value change dv is
  // 100 * 23 dv / 4 cents: 0.01 -> 5.75 cents. Tolerance 1e-9 cents (double rounding of log2);
  // the product's requirement is 0.1 cent.
  const ScaleMapping m = Continuous(0.0, 4.0);
  const double v = 1.3, dv = 0.01;
  std::vector<Mode> before = { At(0.0, 2.0, 67, m.ContinuousFrequency(v), 0.0) };
  std::vector<Mode> after = { At(0.0, 2.0, 67, m.ContinuousFrequency(v + dv), 0.0) };
  const StepChange c = CompareSteps(before, after);
  EXPECT_NEAR(c.maxCents, 100.0 * 23.0 * dv / 4.0, 1e-9);
  EXPECT_EQ(c.ChangedModes(), 0);
  // The magnitude: the reverse change is as large.
  EXPECT_NEAR(CompareSteps(after, before).maxCents, 5.75, 1e-9);
}

TEST(TemporalChange, UnmatchedModesAreAddedAndRemoved)
{
  // The last note disappears and two new ones appear beyond the old end of the ray.
  std::vector<Mode> before = Triad();
  std::vector<Mode> after = Triad();
  after.pop_back();
  after.push_back(At(3.0, 0.5, 72, KeyToFrequency(72), 3.0));
  after.push_back(At(3.5, 0.5, 74, KeyToFrequency(74), 3.5));
  const StepChange c = CompareSteps(before, after);
  EXPECT_EQ(c.removed, 1);
  EXPECT_EQ(c.added, 2);
  EXPECT_EQ(c.matched, 2);
  EXPECT_EQ(c.ChangedModes(), 3);
}

TEST(TemporalChange, MatchesByLargestOverlapAndMeasuresShifts)
{
  // The middle boundary moves by 0.25 and E4 becomes F4: C4 still overlaps C4 most, F4 overlaps
  // E4 most (0.75 of 1), G4 is unchanged. Onset shift of the moved note: 0.25 s.
  std::vector<Mode> after = Triad();
  after[1] = At(1.25, 0.75, 65, KeyToFrequency(65), 1.25);
  after[0].length = 1.25;
  const StepChange c = CompareSteps(Triad(), after);
  EXPECT_EQ(c.matched, 3);
  EXPECT_EQ(c.changedKeys, 1);
  EXPECT_EQ(c.added + c.removed, 0);
  EXPECT_NEAR(c.maxCents, 100.0, 1e-9); // one semitone
  EXPECT_NEAR(c.maxOnsetShift, 0.25, 1e-12);
}

TEST(TemporalChange, SilentModesAreNotNotes)
{
  std::vector<Mode> after = Triad();
  after[1].key = SilentKey;
  const StepChange c = CompareSteps(Triad(), after);
  EXPECT_EQ(c.removed, 1);
  EXPECT_EQ(c.added, 0);
  EXPECT_EQ(NoteNames(Triad()), "C4 E4 G4");
  EXPECT_EQ(NoteNames(after), "C4 G4");
}

TEST(TemporalChange, AlarmRuleThresholds)
{
  StepChange c;
  c.maxCents = 50.0;
  AlarmRule rule; // 50 cents, 1 changed mode
  EXPECT_FALSE(IsAlarm(c, rule)) << "over the threshold means strictly more";
  c.maxCents = 50.01;
  EXPECT_TRUE(IsAlarm(c, rule));
  rule.thresholdCents = -1.0; // cents rule off
  EXPECT_FALSE(IsAlarm(c, rule));
  c.added = 1;
  EXPECT_TRUE(IsAlarm(c, rule));
  rule.changedModes = 2;
  EXPECT_FALSE(IsAlarm(c, rule));
  c.changedKeys = 1;
  EXPECT_TRUE(IsAlarm(c, rule));
  rule.changedModes = 0; // both rules off
  EXPECT_FALSE(IsAlarm(c, rule));
}

TEST(TemporalChange, EarconIsAHighTwoToneFigure)
{
  const std::vector<Mode> cue = AlarmCueModes(1.0, 440.0);
  ASSERT_EQ(cue.size(), 4u);
  for (std::size_t i = 0; i < cue.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(cue[i].onset, 1.0 + 0.04 * i);
    EXPECT_DOUBLE_EQ(cue[i].frequency, i % 2 == 0 ? 1760.0 : 1760.0 * std::sqrt(2.0));
  }
  EXPECT_NEAR(cue.back().onset + cue.back().duration - 1.0, AlarmCueDuration, 1e-12);
  // It follows the tuning: A4 = 432 Hz moves every tone by the same ratio.
  EXPECT_DOUBLE_EQ(AlarmCueModes(0.0, 432.0)[0].frequency, 4.0 * 432.0);
  // And the neutral marker is one quiet tone, not two.
  ASSERT_EQ(StepMarkerModes(0.0, 440.0).size(), 1u);
  EXPECT_LT(StepMarkerModes(0.0, 440.0)[0].amplitude, cue[0].amplitude);
}

TEST(TemporalChange, PlanRejectsSlotsShorterThanTheMarker)
{
  SequenceLayout layout;
  std::string error;
  ASSERT_TRUE(PlanSequence(4, 10.0, 0.5, layout, error)) << error;
  EXPECT_DOUBLE_EQ(layout.slot, 2.5);
  EXPECT_DOUBLE_EQ(layout.scan, 2.0);
  EXPECT_DOUBLE_EQ(layout.ScanStart(2), 5.5);
  EXPECT_FALSE(PlanSequence(20, 10.0, 0.5, layout, error));
  EXPECT_NE(error.find("MarkerDuration"), std::string::npos) << error;
  EXPECT_FALSE(PlanSequence(0, 10.0, 0.5, layout, error));
}

TEST(TemporalChange, SequencePutsEachScanAfterItsMarker)
{
  SequenceLayout layout;
  std::string error;
  ASSERT_TRUE(PlanSequence(3, 3.0, 0.25, layout, error)) << error;
  SynthParameters synth;
  synth.sampleRate = 8000.0;
  // Each step's scan a constant, so its place in the sequence is plain to see.
  std::vector<std::vector<float>> scans(3);
  for (int i = 0; i < 3; ++i)
  {
    scans[i].assign(static_cast<std::size_t>(std::ceil(layout.scan * 8000.0)), 0.1f * (i + 1));
  }
  std::vector<float> sequence;
  ASSERT_TRUE(AssembleSequence(layout, scans, { false, true, false }, 440.0, synth, sequence, error))
    << error;
  ASSERT_EQ(sequence.size(), 24000u);
  for (int i = 0; i < 3; ++i)
  {
    const std::size_t scanStart = 8000 * i + 2000;
    EXPECT_EQ(sequence[scanStart], 0.1f * (i + 1));
    EXPECT_EQ(sequence[8000 * (i + 1) - 1], 0.1f * (i + 1));
  }
  // The markers: energy of the alarmed slot's marker well above the plain tick's (four loud
  // tones against one quiet short one: more than 10 times the energy).
  const auto energy = [&sequence](std::size_t from, std::size_t count) {
    double e = 0.0;
    for (std::size_t k = from; k < from + count; ++k)
    {
      e += double(sequence[k]) * sequence[k];
    }
    return e;
  };
  EXPECT_GT(energy(0, 2000), 0.0);
  EXPECT_GT(energy(8000, 2000), 10.0 * energy(0, 2000));
  EXPECT_FALSE(AssembleSequence(layout, scans, {}, 440.0,
    [&] { SynthParameters s = synth; s.maxSamples = 1000; return s; }(), sequence, error));
}
