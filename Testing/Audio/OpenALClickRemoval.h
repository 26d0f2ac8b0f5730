// What OpenAL Soft itself does to the samples SonicVolume's player hands it, so that the player
// tests assert what our code controls (the samples queued, their order, the position, the gain)
// on every OpenAL Soft the supported Debian releases ship.
//
// OpenAL Soft 1.19 (bookworm) copies a direct-channels float32 source through its mixer
// unchanged and stops it dead. Later versions (1.24 in trixie) remove clicks on their own,
// measured here on 1.24.2 through the loopback device at 48 kHz:
// - Pause or Stop: the signal being heard fades out linearly over 64 frames;
// - Play after a pause: it fades back in over 64 frames;
// - a new buffer started while another was heard: the old one's 64-frame fade-out is added;
// - the end of a source's queue: the last frame is held until the end of the mixer's current
//   step, then faded out over 64 frames, never louder than that last frame. OpenAL Soft mixes
//   in steps of at most 1024 frames (its BufferLineSize), so the hold is at most that: seen
//   here 128 frames through the loopback device, 480 through the wave-file backend, and 1000
//   or so when one loopback render call of 12000 frames held the end.
// Outside these windows the output is the queued samples, bit for bit, on both versions.
#ifndef SonicVolumeOpenALClickRemoval_h
#define SonicVolumeOpenALClickRemoval_h

#include <cmath>
#include <cstddef>
#include <vector>

namespace sonicvolume
{
namespace testing
{
/// Frames after the end that OpenAL Soft may spend holding and fading the last frame: one mixer
/// step of 1024 frames, the 64-frame ramp and its resampler's 8-frame edge, rounded up (23 ms
/// at 48 kHz).
constexpr std::size_t OpenALClickRemovalFrames = 1100;
/// Frames of OpenAL Soft's gain ramp on pause, resume and restart.
constexpr std::size_t OpenALGainRampFrames = 64;

/// True if interleaved stereo frames [from, to) of `out` are silence, allowing OpenAL's fade
/// of the frame heard just before `from`: the first OpenALClickRemovalFrames frames may hold
/// values no larger than that frame's, with its sign; every later frame must be exactly 0.
/// `bad`, if given, receives the first frame that breaks the rule.
inline bool SilentAfterClickRemoval(
  const std::vector<float>& out, std::size_t from, std::size_t to, std::size_t* bad = nullptr)
{
  for (std::size_t i = from; i < to; ++i)
  {
    for (std::size_t c = 0; c < 2; ++c)
    {
      const float v = out[2 * i + c];
      if (i >= from + OpenALClickRemovalFrames || from == 0)
      {
        if (v != 0.0f)
        {
          if (bad)
          {
            *bad = i;
          }
          return false;
        }
        continue;
      }
      const float held = out[2 * (from - 1) + c];
      if (std::fabs(v) > std::fabs(held) || (v != 0.0f && std::signbit(v) != std::signbit(held)))
      {
        if (bad)
        {
          *bad = i;
        }
        return false;
      }
    }
  }
  return true;
}

/// True if `v` is the sample `x` scaled by a gain in [0, 1] (a frame inside a gain ramp).
inline bool WithinGainRamp(float v, float x)
{
  return std::fabs(v) <= std::fabs(x) && (v == 0.0f || std::signbit(v) == std::signbit(x));
}
} // namespace testing
} // namespace sonicvolume

#endif
