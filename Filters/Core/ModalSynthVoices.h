// SonicVolume core: the voices of the synthesiser (ModalSynth.cxx) and how they are rendered
// (ModalSynthVoices.cxx). Private to Filters/Core; callers include ModalSynth.h.
#ifndef SonicVolume_ModalSynthVoices_h
#define SonicVolume_ModalSynthVoices_h

#include <cstdint>
#include <vector>

namespace sonicvolume
{
namespace modal_detail
{

constexpr double Pi = 3.14159265358979323846264338327950288;
constexpr double TwoPi = 6.28318530717958647692528676655900577;

/// One sounding partial of a mode while it is alive. Times in samples, relative to the mode's first sample
/// n0 (offset m = n - n0); tau_samples(m) = m + d is the time since the exact onset.
struct Voice
{
  std::int64_t n0 = 0;  // first sample
  std::int64_t end = 0; // one past the last sample (absolute)
  double d = 0.0;       // n0 - exact onset sample, in [0, 1) up to rounding
  double rh = 0.0;      // f / fs = rh + rl (rl the rounding error of rh)
  double rl = 0.0;
  double c0 = 0.0;      // cycles elapsed at m = 0: (f / fs) * d
  double cr = 1.0;      // rotator step cos(2 pi f / fs), sin(2 pi f / fs)
  double sr = 0.0;
  double kps = 0.0;     // envelope decay per sample, k / fs
  double q = 1.0;       // exp(-kps)
  double amp = 0.0;     // amplitude (scaled so that the loudest mode is in [1, 2))
  double taS = 0.0;     // attack, release and life in samples
  double trS = 0.0;
  double lifeS = 0.0;
  std::int64_t mA = 0;  // [mA, mR): offsets certainly outside both ramps (steady loop)
  std::int64_t mR = 0;
};

/// Adds the voice's samples in [a, b) (absolute, within its life) to acc[a - blockStart ...],
/// the ramps' cosines computed per sample (the single-partial synthesis, kept bit for bit) or
/// by recurrence (`recurrentRamps`).
void RenderVoice(const Voice& v, std::int64_t a, std::int64_t b, std::int64_t blockStart,
  double* acc, bool recurrentRamps = false);

/// Renders the active voices' samples in block [b0, b1) (acc[0] is sample b0) for a timbre of
/// several partials: four voices at a time over the part of the block where all four are
/// past their ramps, the rest one by one, ramps by recurrence.
void RenderBlockGrouped(const std::vector<Voice>& active, std::int64_t b0, std::int64_t b1, double* acc);

} // namespace modal_detail
} // namespace sonicvolume

#endif
