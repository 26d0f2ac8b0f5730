#include "TemporalChange.h"

#include "ScaleMapping.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace sonicvolume
{
namespace
{
struct Candidate
{
  double overlap;
  std::size_t before;
  std::size_t after;
};

// Sounding modes as indices, sorted by where they start on the ray.
std::vector<std::size_t> SoundingByDistance(const std::vector<Mode>& modes)
{
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    if (IsSoundingMode(modes[i]))
    {
      order.push_back(i);
    }
  }
  std::stable_sort(order.begin(), order.end(),
    [&modes](std::size_t a, std::size_t b) { return modes[a].distance < modes[b].distance; });
  return order;
}

Mode Tone(double onset, double duration, double frequency, double amplitude)
{
  Mode mode;
  mode.key = 0; // not SilentKey: the synthesiser sounds it; the frequency is what plays
  mode.frequency = frequency;
  mode.onset = onset;
  mode.duration = duration;
  mode.amplitude = amplitude;
  return mode;
}

// Renders `modes` (onsets from 0) for `seconds` into sequence[first, first + count).
bool RenderInto(const std::vector<Mode>& modes, double seconds, const SynthParameters& synth,
  std::vector<float>& sequence, std::size_t first, std::size_t count, std::string& error)
{
  if (count == 0 || modes.empty())
  {
    return true;
  }
  SynthParameters cue = synth;
  cue.envelope = SynthParameters::NonOverlapping; // the cue's own decay, whatever the scan's
  cue.normalization = SynthParameters::Limit;     // its amplitudes are kept below the limit
  std::vector<float> samples;
  SynthReport report;
  if (!Synthesize(modes, seconds, cue, samples, report, error))
  {
    return false;
  }
  const std::size_t n = std::min(count, samples.size());
  std::copy(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(n),
    sequence.begin() + static_cast<std::ptrdiff_t>(first));
  return true;
}
} // namespace

bool IsSoundingMode(const Mode& mode)
{
  return mode.key != SilentKey && mode.length > 0.0;
}

StepChange CompareSteps(const std::vector<Mode>& before, const std::vector<Mode>& after)
{
  const std::vector<std::size_t> a = SoundingByDistance(before);
  const std::vector<std::size_t> b = SoundingByDistance(after);
  // The overlapping pairs: both lists are sorted by start, so a sweep finds every pair whose
  // intervals overlap (at most |a| + |b| pairs for the disjoint areas of one ray).
  std::vector<Candidate> candidates;
  std::size_t first = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const Mode& ma = before[a[i]];
    const double aEnd = ma.distance + ma.length;
    while (first < b.size() && after[b[first]].distance + after[b[first]].length <= ma.distance)
    {
      ++first;
    }
    for (std::size_t j = first; j < b.size() && after[b[j]].distance < aEnd; ++j)
    {
      const Mode& mb = after[b[j]];
      const double overlap =
        std::min(aEnd, mb.distance + mb.length) - std::max(ma.distance, mb.distance);
      if (overlap > 0.0)
      {
        candidates.push_back({ overlap, i, j });
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const Candidate& x, const Candidate& y) {
      return std::tie(y.overlap, x.before, x.after) < std::tie(x.overlap, y.before, y.after);
    });
  std::vector<bool> usedA(a.size(), false), usedB(b.size(), false);
  StepChange change;
  for (const Candidate& c : candidates)
  {
    if (usedA[c.before] || usedB[c.after])
    {
      continue;
    }
    usedA[c.before] = usedB[c.after] = true;
    const Mode& ma = before[a[c.before]];
    const Mode& mb = after[b[c.after]];
    ++change.matched;
    if (ma.frequency > 0.0 && mb.frequency > 0.0)
    {
      change.maxCents =
        std::max(change.maxCents, std::abs(1200.0 * std::log2(mb.frequency / ma.frequency)));
    }
    change.maxOnsetShift = std::max(change.maxOnsetShift, std::abs(mb.onset - ma.onset));
    if (ma.key != mb.key)
    {
      ++change.changedKeys;
    }
  }
  change.removed = static_cast<int>(std::count(usedA.begin(), usedA.end(), false));
  change.added = static_cast<int>(std::count(usedB.begin(), usedB.end(), false));
  return change;
}

bool IsAlarm(const StepChange& change, const AlarmRule& rule)
{
  const bool cents = rule.thresholdCents >= 0.0 && change.maxCents > rule.thresholdCents;
  const bool modes = rule.changedModes > 0 && change.ChangedModes() >= rule.changedModes;
  return cents || modes;
}

std::vector<Mode> AlarmCueModes(double onset, double a4Frequency)
{
  const double low = 4.0 * a4Frequency;            // A6
  const double high = low * std::exp2(6.0 / 12.0); // a tritone up: D#7
  const double tone = AlarmCueDuration / 4.0;
  std::vector<Mode> modes;
  for (int i = 0; i < 4; ++i)
  {
    modes.push_back(Tone(onset + i * tone, tone, i % 2 == 0 ? low : high, 0.5));
  }
  return modes;
}

std::vector<Mode> StepMarkerModes(double onset, double a4Frequency)
{
  return { Tone(onset, StepMarkerDuration, 8.0 * a4Frequency, 0.15) };
}

std::string NoteNames(const std::vector<Mode>& modes)
{
  std::string names;
  for (const std::size_t i : SoundingByDistance(modes))
  {
    names += (names.empty() ? "" : " ") + KeyName(modes[i].key);
  }
  return names;
}

bool PlanSequence(int steps, double totalDuration, double markerDuration, SequenceLayout& layout,
  std::string& error)
{
  if (steps < 1)
  {
    error = "there is no time step to sonify";
    return false;
  }
  if (!(totalDuration > 0.0) || !std::isfinite(totalDuration) || !(markerDuration >= 0.0) ||
    !std::isfinite(markerDuration))
  {
    error = "TotalDuration must be positive and MarkerDuration zero or positive";
    return false;
  }
  layout.steps = steps;
  layout.slot = totalDuration / steps;
  layout.marker = markerDuration;
  layout.scan = layout.slot - markerDuration;
  if (!(layout.scan > 0.0))
  {
    error = "each of the " + std::to_string(steps) + " steps gets " +
      std::to_string(layout.slot) + " s of TotalDuration, not more than MarkerDuration (" +
      std::to_string(markerDuration) + " s): raise TotalDuration or lower MarkerDuration";
    return false;
  }
  return true;
}

bool AssembleSequence(const SequenceLayout& layout, const std::vector<std::vector<float>>& scans,
  const std::vector<bool>& alarms, double a4Frequency, const SynthParameters& synth,
  std::vector<float>& sequence, std::string& error)
{
  const double rate = synth.sampleRate;
  const auto at = [rate](double seconds) {
    return static_cast<std::int64_t>(std::llround(seconds * rate));
  };
  const std::int64_t total = at(layout.steps * layout.slot);
  if (total > synth.maxSamples)
  {
    error = "the sequence of " + std::to_string(layout.steps * layout.slot) +
      " s exceeds MaximumDuration";
    return false;
  }
  sequence.assign(static_cast<std::size_t>(total), 0.0f);
  for (int i = 0; i < layout.steps; ++i)
  {
    const std::int64_t slotStart = at(layout.SlotStart(i));
    const std::int64_t scanStart = std::min(at(layout.ScanStart(i)), total);
    const std::int64_t slotEnd = std::min(at(layout.SlotStart(i + 1)), total);
    const bool alarm = static_cast<std::size_t>(i) < alarms.size() && alarms[i];
    const std::vector<Mode> cue =
      alarm ? AlarmCueModes(0.0, a4Frequency) : StepMarkerModes(0.0, a4Frequency);
    if (!RenderInto(cue, layout.marker, synth, sequence, static_cast<std::size_t>(slotStart),
          static_cast<std::size_t>(std::max<std::int64_t>(0, scanStart - slotStart)), error))
    {
      return false;
    }
    if (static_cast<std::size_t>(i) < scans.size())
    {
      const std::vector<float>& scan = scans[i];
      const std::size_t n = static_cast<std::size_t>(std::min<std::int64_t>(
        static_cast<std::int64_t>(scan.size()), std::max<std::int64_t>(0, slotEnd - scanStart)));
      std::copy(scan.begin(), scan.begin() + static_cast<std::ptrdiff_t>(n),
        sequence.begin() + scanStart);
    }
  }
  return true;
}

} // namespace sonicvolume
