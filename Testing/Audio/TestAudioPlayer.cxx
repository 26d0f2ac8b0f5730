// Tests of the OpenAL Soft player (AudioPlayer.h) through the loopback device, which renders
// into memory: the buffer comes out bit for bit (direct channels, no re-spatialisation),
// mono goes to both channels, looping, seeking, pausing, the playing position, gain, and the
// failure to open a device that does not exist. The wave-file backend and the no-backend
// case need their own process environment: AudioPlayerEnvCheck.cxx. No timing assertions.
#include "AudioPlayer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{
constexpr int Rate = 48000;

std::vector<float> Noise(size_t n, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> u(-0.9f, 0.9f);
  std::vector<float> x(n);
  for (float& v : x)
  {
    v = u(gen);
  }
  return x;
}

struct Loopback
{
  AudioPlayer player;
  std::string error;
  Loopback()
  {
    PlaybackDevice d;
    d.kind = PlaybackDevice::Loopback;
    d.loopbackRate = Rate;
    EXPECT_TRUE(this->player.Open(d, this->error)) << this->error;
  }
  // Renders `frames` frames in pieces of `piece` frames (interleaved stereo).
  std::vector<float> Render(int frames, int piece = 1000)
  {
    std::vector<float> out(2 * static_cast<size_t>(frames));
    for (int done = 0; done < frames; done += piece)
    {
      const int n = std::min(piece, frames - done);
      EXPECT_TRUE(this->player.RenderLoopback(out.data() + 2 * done, n, this->error)) << this->error;
    }
    return out;
  }
};

// Bit-for-bit comparison of interleaved output frames [from, from + n) with the channels.
::testing::AssertionResult SameFrames(const std::vector<float>& out, size_t outFrom,
  const std::vector<float>& left, const std::vector<float>& right, size_t from, size_t n)
{
  for (size_t i = 0; i < n; ++i)
  {
    const float l = out[2 * (outFrom + i)], r = out[2 * (outFrom + i) + 1];
    if (std::memcmp(&l, &left[from + i], sizeof(float)) != 0 ||
      std::memcmp(&r, &right[from + i], sizeof(float)) != 0)
    {
      return ::testing::AssertionFailure()
        << "frame " << outFrom + i << ": (" << l << ", " << r << ") != (" << left[from + i]
        << ", " << right[from + i] << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

bool Silent(const std::vector<float>& out, size_t fromFrame, size_t toFrame)
{
  for (size_t i = 2 * fromFrame; i < 2 * toFrame; ++i)
  {
    if (out[i] != 0.0f)
    {
      return false;
    }
  }
  return true;
}
} // namespace

TEST(PlayerLoopback, RendersTheStereoBufferBitExactly)
{
  // Direct channels, source-relative at the origin, rolloff 0, gain 1, float32 at the device
  // rate: OpenAL copies the samples through its mixer unchanged (no resampling, panning, HRTF
  // or limiter). Rendered in pieces that do not divide the stream's chunks, so refills happen
  // mid-piece; then silence, and the player reports the end.
  Loopback lb;
  const size_t frames = 3 * AudioPlayer::ChunkFrames() * 2 + 123; // several queue refills
  const std::vector<float> left = Noise(frames, 1), right = Noise(frames, 2);
  ASSERT_TRUE(lb.player.SetAudio(left, right, Rate, lb.error)) << lb.error;
  EXPECT_NEAR(lb.player.Duration(), double(frames) / Rate, 1e-12);
  ASSERT_TRUE(lb.player.Play(lb.error)) << lb.error;
  EXPECT_TRUE(lb.player.IsPlaying());
  const std::vector<float> out = lb.Render(static_cast<int>(frames) + 5000, 777);
  EXPECT_TRUE(SameFrames(out, 0, left, right, 0, frames));
  EXPECT_TRUE(Silent(out, frames, frames + 5000));
  EXPECT_EQ(lb.player.GetState(), AudioPlayer::Stopped);
  EXPECT_NEAR(lb.player.Position(), lb.player.Duration(), 1e-12);
  // Play again after the end: from the start.
  ASSERT_TRUE(lb.player.Play(lb.error)) << lb.error;
  const std::vector<float> again = lb.Render(3000);
  EXPECT_TRUE(SameFrames(again, 0, left, right, 0, 3000));
}

TEST(PlayerLoopback, MonoGoesToBothChannelsAtItsOwnLevel)
{
  Loopback lb;
  const std::vector<float> mono = Noise(5000, 3);
  ASSERT_TRUE(lb.player.SetAudio(mono, {}, Rate, lb.error)) << lb.error;
  ASSERT_TRUE(lb.player.Play(lb.error));
  const std::vector<float> out = lb.Render(5000);
  EXPECT_TRUE(SameFrames(out, 0, mono, mono, 0, 5000));
}

// OpenAL Soft 1.22 and later fade a source out when it is paused or stopped, and in when it
// resumes, over 64 frames (measured with 1.24 on the loopback device; 1.19 switches at once):
// its own click suppression. The checks around pause, resume and seek allow that many frames of
// transition (with a margin: 256, 5.3 ms) and are bit-exact after it.
constexpr int Transition = 256;

TEST(PlayerLoopback, PositionPauseSeekAndLoop)
{
  Loopback lb;
  const size_t frames = 10000;
  const std::vector<float> left = Noise(frames, 4), right = Noise(frames, 5);
  ASSERT_TRUE(lb.player.SetAudio(left, right, Rate, lb.error));
  ASSERT_TRUE(lb.player.Play(lb.error));
  std::vector<float> out = lb.Render(3000);
  // The position is the frame being heard: exactly the frames rendered so far.
  EXPECT_NEAR(lb.player.Position(), 3000.0 / Rate, 1e-12);
  lb.player.Pause();
  EXPECT_EQ(lb.player.GetState(), AudioPlayer::Paused);
  out = lb.Render(1500);
  EXPECT_TRUE(Silent(out, Transition, 1500));
  EXPECT_NEAR(lb.player.Position(), 3000.0 / Rate, 1e-12);
  ASSERT_TRUE(lb.player.Play(lb.error));
  out = lb.Render(2000);
  EXPECT_TRUE(SameFrames(out, Transition, left, right, 3000 + Transition, 2000 - Transition))
    << "resumes where it paused";

  lb.player.Seek(8000.0 / Rate);
  EXPECT_TRUE(lb.player.IsPlaying());
  EXPECT_NEAR(lb.player.Position(), 8000.0 / Rate, 1e-12);
  out = lb.Render(2000);
  EXPECT_TRUE(SameFrames(out, Transition, left, right, 8000 + Transition, 2000 - Transition))
    << "plays from the seek position";

  // Loop: the buffer repeats without a gap, across chunk boundaries and the wrap.
  lb.player.Stop();
  EXPECT_NEAR(lb.player.Position(), 0.0, 1e-12);
  lb.player.SetLoop(true);
  ASSERT_TRUE(lb.player.Play(lb.error));
  out = lb.Render(static_cast<int>(2.5 * frames), 999);
  for (size_t rep = 0; rep < 2; ++rep)
  {
    EXPECT_TRUE(SameFrames(out, rep * frames, left, right, 0, frames)) << "repeat " << rep;
  }
  EXPECT_TRUE(SameFrames(out, 2 * frames, left, right, 0, frames / 2));
  EXPECT_NEAR(lb.player.Position(), 0.5 * frames / Rate, 1e-12);
  EXPECT_TRUE(lb.player.IsPlaying());
}

TEST(PlayerLoopback, GainScalesTheOutput)
{
  // A gain of 0.5 set before playing multiplies every sample by 0.5 (exact in float).
  Loopback lb;
  const std::vector<float> left = Noise(4000, 6), right = Noise(4000, 7);
  lb.player.SetGain(0.5);
  EXPECT_EQ(lb.player.GetGain(), 0.5);
  ASSERT_TRUE(lb.player.SetAudio(left, right, Rate, lb.error));
  ASSERT_TRUE(lb.player.Play(lb.error));
  const std::vector<float> out = lb.Render(4000);
  std::vector<float> hl(left), hr(right);
  for (size_t i = 0; i < hl.size(); ++i)
  {
    hl[i] *= 0.5f;
    hr[i] *= 0.5f;
  }
  EXPECT_TRUE(SameFrames(out, 0, hl, hr, 0, 4000));
}

TEST(PlayerLoopback, RejectsBadAudio)
{
  Loopback lb;
  EXPECT_FALSE(lb.player.SetAudio(Noise(10, 1), Noise(11, 1), Rate, lb.error));
  EXPECT_NE(lb.error.find("length"), std::string::npos);
  EXPECT_FALSE(lb.player.SetAudio(Noise(10, 1), {}, 0.0, lb.error));
  ASSERT_TRUE(lb.player.SetAudio({}, {}, Rate, lb.error));
  EXPECT_FALSE(lb.player.Play(lb.error));
  EXPECT_NE(lb.error.find("no audio"), std::string::npos) << lb.error;
  float frame[2];
  AudioPlayer closed;
  EXPECT_FALSE(closed.RenderLoopback(frame, 1, lb.error));
  EXPECT_FALSE(closed.Play(lb.error));
  EXPECT_NE(lb.error.find("no audio device"), std::string::npos) << lb.error;
}

TEST(PlayerDevice, ABogusDeviceNameFailsCleanly)
{
  AudioPlayer player;
  PlaybackDevice d;
  d.kind = PlaybackDevice::Named;
  d.name = "SonicVolume no such audio device";
  std::string error;
  EXPECT_FALSE(player.Open(d, error));
  EXPECT_NE(error.find("could not open the audio device 'SonicVolume no such audio device'"),
    std::string::npos) << error;
  EXPECT_NE(error.find("WAV"), std::string::npos) << error;
  EXPECT_FALSE(player.IsOpen());
  EXPECT_FALSE(player.Play(error));
  player.Stop(); // harmless
  EXPECT_EQ(player.Position(), 0.0);
}
