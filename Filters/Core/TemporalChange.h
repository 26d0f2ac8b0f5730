// SonicVolume core: how the sound of one ray changes from one time step to another (the Temporal
// Sonification filter, issue 14), the alarm on that change, the alarm's earcon and the layout of
// the step-by-step sequence.
//
// Matching modes between two steps: the same ray is marched at both steps, so a mode is the same
// feature at both steps when it covers the same stretch of the ray. Only sounding modes count
// (a key, a positive length); each mode is an interval [distance, distance + length] along the
// ray. Every pair of overlapping intervals (one from each step) is a candidate; pairs are taken
// by decreasing overlap, each mode in at most one pair (ties: the earlier mode of `before`, then
// of `after`). Modes of `after` left without a pair were added, those of `before` removed.
// For a pair, the pitch change is 1200 log2(f_after / f_before) cents (fractional with continuous
// pitch) and the onset shift t_after - t_before seconds; the change reports their largest
// magnitudes.
//
// Plain C++17, no VTK.
#ifndef SonicVolume_TemporalChange_h
#define SonicVolume_TemporalChange_h

#include "ModalSynth.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sonicvolume
{

/// How the sounding modes of one step differ from those of another.
struct StepChange
{
  double maxCents = 0.0;      // largest |1200 log2(f'/f)| over matched pairs
  int added = 0;              // modes of the later step without a match
  int removed = 0;            // modes of the earlier step without a match
  int changedKeys = 0;        // matched pairs whose MIDI key differs
  double maxOnsetShift = 0.0; // largest |t' - t| over matched pairs, seconds
  int matched = 0;            // pairs found

  /// The modes that changed: added + removed + matched pairs with another key.
  int ChangedModes() const { return this->added + this->removed + this->changedKeys; }
};

/// True for a mode that makes a sound: a key (not SilentKey) and a positive length on the ray.
bool IsSoundingMode(const Mode& mode);

/// The change from `before` to `after` (modes of the same ray at two steps), as the header says.
StepChange CompareSteps(const std::vector<Mode>& before, const std::vector<Mode>& after);

/// The alarm rule: a step is flagged when its change exceeds either threshold.
struct AlarmRule
{
  double thresholdCents = 50.0; // alarm when maxCents > thresholdCents; negative: off
  int changedModes = 1;         // alarm when ChangedModes() >= changedModes; 0: off
};
bool IsAlarm(const StepChange& change, const AlarmRule& rule);

/// The earcon that flags an alarmed step: four fast alternating tones a tritone apart, two and
/// two and a half octaves above A4 (1760 Hz and 2489 Hz at A4 = 440 Hz), 40 ms each, starting at
/// `onset` (seconds). Unmistakably not a field mode: the field's modes are one note per modal
/// area of the mapping's scale, typically hundreds of milliseconds long and below two octaves
/// above the tonic; this is a rapid siren-like figure far above them, on a dissonant interval.
/// It lasts AlarmCueDuration seconds. Also the AudioPlayer's alarm cue.
std::vector<Mode> AlarmCueModes(double onset, double a4Frequency);
constexpr double AlarmCueDuration = 0.16;

/// The neutral marker between steps: one soft 20 ms tick three octaves above A4 (3520 Hz at 440
/// Hz, below the Nyquist frequency of 8 kHz audio) at `onset`, quiet (amplitude 0.15) so that the
/// alarm's earcon stands out from it.
std::vector<Mode> StepMarkerModes(double onset, double a4Frequency);
constexpr double StepMarkerDuration = 0.02;

/// Note names of the sounding modes in order along the ray, separated by spaces ("C4 E4 G4").
std::string NoteNames(const std::vector<Mode>& modes);

/// How the sequence is laid out: `steps` slots of `slot` seconds back to back; each slot begins
/// with a marker of `marker` seconds (the step marker, or the earcon for an alarmed step)
/// followed by the step's scan, which lasts `scan` = slot - marker seconds.
struct SequenceLayout
{
  int steps = 0;
  double slot = 0.0;
  double marker = 0.0;
  double scan = 0.0;
  double SlotStart(int step) const { return step * this->slot; }
  double ScanStart(int step) const { return step * this->slot + this->marker; }
};

/// The layout of `steps` steps over `totalDuration` seconds with markers of `markerDuration`.
/// False with a message unless steps >= 1, totalDuration > 0, markerDuration >= 0 and each
/// step's scan gets a positive time.
bool PlanSequence(int steps, double totalDuration, double markerDuration, SequenceLayout& layout,
  std::string& error);

/// The whole sequence: for step i, the marker (the earcon when alarms[i], else the step marker,
/// rendered with `synth`'s sample rate and envelope, each cut to the marker's time) from the
/// sample llround(SlotStart(i) * rate), then scans[i] (the step's own audio, as Ray
/// Sonification renders it for `scan` seconds) from llround(ScanStart(i) * rate), cut where the
/// next slot starts. The length is llround(steps * slot * rate). False with a message when that
/// exceeds synth.maxSamples.
bool AssembleSequence(const SequenceLayout& layout, const std::vector<std::vector<float>>& scans,
  const std::vector<bool>& alarms, double a4Frequency, const SynthParameters& synth,
  std::vector<float>& sequence, std::string& error);

} // namespace sonicvolume

#endif
