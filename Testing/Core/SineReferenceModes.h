// The mode lists and settings on which TestTimbre compares the synthesis with the default
// timbre against the Sine preset and the presets' partials one by one. Varied on purpose: every envelope,
// both normalisations, two rates, overlapping and unsorted modes, short modes (shortened
// attack), a silent mode, a mode above Nyquist, and a mode running past the buffer's end.
#ifndef SonicVolume_SineReferenceModes_h
#define SonicVolume_SineReferenceModes_h

#include "ModalSynth.h"

#include <vector>

namespace sonicvolume
{
namespace sine_reference
{

/// The modes, amplitudes times `scale` (Limit cases use 0.25: no normalisation gain).
inline std::vector<Mode> Modes(double scale)
{
  std::vector<Mode> modes;
  const double onsets[] = { 0.0, 0.137, 0.41, 0.4102, 0.9, 1.333, 1.7, 0.2, 2.05, 2.3 };
  const double durations[] = { 0.137, 0.273, 0.0002, 0.4898, 0.433, 0.367, 0.35, 0.5, 0.25, 0.9 };
  const double frequencies[] = { 261.6255653, 440.0, 1046.5, 30000.0, 97.998858, 659.25511,
    3520.0, 123.47, 0.0, 880.0 };
  const double amplitudes[] = { 1.0, 0.8, 0.3, 0.5, 0.95, 0.6, 0.25, 0.4, 0.7, 1.7 };
  for (int i = 0; i < 10; ++i)
  {
    Mode m;
    m.onset = onsets[i];
    m.duration = durations[i];
    m.frequency = frequencies[i];
    m.amplitude = scale * amplitudes[i];
    m.key = i == 8 ? SilentKey : 60 + i;
    m.durationDistance = 2.0 * durations[i];
    m.distancePerSecond = 0.75;
    modes.push_back(m);
  }
  return modes;
}

struct Case
{
  double rate;
  SynthParameters::Envelope envelope;
  SynthParameters::Normalization normalization;
  double scale; // of the amplitudes (Modes)
};

constexpr double TotalDuration = 2.6; // the last mode runs past the end

inline SynthParameters Parameters(const Case& c)
{
  SynthParameters p;
  p.sampleRate = c.rate;
  p.envelope = c.envelope;
  p.normalization = c.normalization;
  return p;
}

} // namespace sine_reference
} // namespace sonicvolume

#endif
