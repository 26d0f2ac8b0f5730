// Tests of AudioPlayer's streaming mode through OpenAL Soft's loopback device (rendered on
// demand, so the checks are on the device's sample clock, never on the wall clock): silence
// until a render comes, a render's samples out bit for bit after its fade-in from the frame
// its record says, at most the queued periods between a submit and its first sample, the
// queue never above its bound, the table player untouched beside the stream, and the clocked
// loopback device (rendered in real time by the player) capturing what it played.
#include "AudioPlayer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

using namespace sonicvolume;

namespace
{
constexpr int Rate = 48000;
constexpr double Pi = 3.14159265358979323846;

std::vector<float> Tone(std::size_t n, double hz, double a)
{
  std::vector<float> x(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    x[i] = static_cast<float>(a * std::sin(2 * Pi * hz * static_cast<double>(i) / Rate));
  }
  return x;
}

struct Stream
{
  AudioPlayer player;
  std::string error;
  StreamSettings settings;
  Stream()
  {
    PlaybackDevice d;
    d.kind = PlaybackDevice::Loopback;
    d.loopbackRate = Rate;
    EXPECT_TRUE(this->player.Open(d, this->error)) << this->error;
    EXPECT_TRUE(this->player.StartStream(Rate, this->settings, this->error)) << this->error;
  }
  std::vector<float> Render(int frames, int piece = 480)
  {
    std::vector<float> out(2 * static_cast<std::size_t>(frames));
    for (int done = 0; done < frames; done += piece)
    {
      const int n = std::min(piece, frames - done);
      EXPECT_TRUE(this->player.RenderLoopback(out.data() + 2 * done, n, this->error)) << this->error;
      // The bound on queued audio holds after every refill.
      const StreamStatus s = this->player.GetStreamStatus();
      EXPECT_LE(s.queuedFrames, this->settings.periodFrames * this->settings.queuedPeriods);
    }
    return out;
  }
};
} // namespace

TEST(AudioStream, PlaysSilenceUntilARenderComes)
{
  Stream s;
  const std::vector<float> out = s.Render(9600);
  for (float v : out)
  {
    ASSERT_EQ(v, 0.0f);
  }
  const StreamStatus status = s.player.GetStreamStatus();
  EXPECT_TRUE(status.streaming);
  EXPECT_EQ(status.underruns, 0u);
  EXPECT_EQ(status.submitted, 0u);
}

TEST(AudioStream, ARenderComesOutBitForBitWhereItsRecordSays)
{
  Stream s;
  s.Render(2000);
  const std::vector<float> left = Tone(24000, 440.0, 0.6), right = Tone(24000, 550.0, 0.4);
  const double clock = s.player.ClockFrame();
  EXPECT_EQ(clock, 2000.0);
  const std::uint64_t id = s.player.SubmitRender(left, right, 0, clock, "tone", s.error);
  ASSERT_NE(id, 0u) << s.error;
  const std::vector<float> out = s.Render(24000);
  StreamRenderRecord r;
  ASSERT_TRUE(s.player.StreamRecord(id, r));
  EXPECT_EQ(r.label, "tone");
  ASSERT_GE(r.outputFrame, 2000.0);
  // Latency on the sample clock: the render waits behind at most the queued periods (and the
  // period being rendered).
  const int bound = s.settings.periodFrames * (s.settings.queuedPeriods + 1);
  EXPECT_LE(r.outputFrame - r.eventFrame, bound);
  const std::size_t first = static_cast<std::size_t>(r.outputFrame) - 2000;
  const std::size_t fade = static_cast<std::size_t>(s.settings.crossfadeFrames);
  for (std::size_t i = fade; i < 20000; ++i)
  {
    ASSERT_EQ(out[2 * (first + i)], left[i]) << "frame " << i;
    ASSERT_EQ(out[2 * (first + i) + 1], right[i]) << "frame " << i;
  }
  EXPECT_EQ(s.player.GetStreamStatus().underruns, 0u);
}

TEST(AudioStream, SuccessiveRendersEachStartWithinTheQueueBound)
{
  Stream s;
  s.Render(1000);
  const int bound = s.settings.periodFrames * (s.settings.queuedPeriods + 1);
  for (int k = 0; k < 8; ++k)
  {
    const double clock = s.player.ClockFrame();
    const std::uint64_t id =
      s.player.SubmitRender(Tone(48000, 300.0 + 50 * k, 0.5), {}, 0, clock, "", s.error);
    ASSERT_NE(id, 0u) << s.error;
    s.Render(1440); // 30 ms between updates
    StreamRenderRecord r;
    ASSERT_TRUE(s.player.StreamRecord(id, r));
    EXPECT_GE(r.outputFrame, clock);
    EXPECT_LE(r.outputFrame - clock, bound) << "render " << k;
  }
  EXPECT_EQ(s.player.GetStreamStatus().started, 8u);
}

TEST(AudioStream, TheTablePlayerStillPlaysBesideTheStream)
{
  Stream s;
  const std::vector<float> table = Tone(9600, 1000.0, 0.25);
  ASSERT_TRUE(s.player.SetAudio(table, {}, Rate, s.error)) << s.error;
  ASSERT_TRUE(s.player.Play(s.error)) << s.error;
  const std::vector<float> out = s.Render(12000);
  // Nothing on the stream: the table alone, bit for bit from its first nonzero sample (the
  // sine's sample 0 is 0).
  std::size_t start = 0;
  while (start < 12000 && out[2 * start] == 0.0f)
  {
    ++start;
  }
  ASSERT_LT(start + 9599, 12000u);
  for (std::size_t i = 0; i + 1 < 9600; ++i)
  {
    ASSERT_EQ(out[2 * (start + i)], table[1 + i]) << "frame " << i;
  }
}

TEST(AudioStream, StopsAndRestarts)
{
  Stream s;
  s.player.StopStream();
  EXPECT_FALSE(s.player.IsStreaming());
  EXPECT_EQ(s.player.SubmitRender(Tone(100, 440, 0.5), {}, 0, -1, "", s.error), 0u);
  EXPECT_FALSE(s.error.empty());
  StreamSettings bad;
  bad.queuedPeriods = 1;
  EXPECT_FALSE(s.player.StartStream(Rate, bad, s.error));
  ASSERT_TRUE(s.player.StartStream(Rate, s.settings, s.error)) << s.error;
  EXPECT_NE(s.player.SubmitRender(Tone(100, 440, 0.5), {}, 0, -1, "", s.error), 0u);
}

TEST(AudioStream, ClockedLoopbackCapturesWhatItPlays)
{
  AudioPlayer player;
  std::string error;
  PlaybackDevice d;
  d.kind = PlaybackDevice::ClockedLoopback;
  d.loopbackRate = Rate;
  ASSERT_TRUE(player.Open(d, error)) << error;
  float dummy[2];
  EXPECT_FALSE(player.RenderLoopback(dummy, 1, error)); // it renders itself
  ASSERT_TRUE(player.StartStream(Rate, StreamSettings(), error)) << error;
  const std::vector<float> tone = Tone(9600, 440.0, 0.5);
  const std::uint64_t id = player.SubmitRender(tone, {}, 0, player.ClockFrame(), "", error);
  ASSERT_NE(id, 0u) << error;
  // Wait (on the player's own clock) until the whole tone has come out.
  StreamRenderRecord r;
  for (int i = 0; i < 400 && !(player.StreamRecord(id, r) && r.outputFrame >= 0 &&
         player.ClockFrame() > r.outputFrame + 10000);
       ++i)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(r.outputFrame, 0.0);
  const std::vector<float> capture = player.Capture();
  const std::size_t first = static_cast<std::size_t>(r.outputFrame);
  ASSERT_GE(capture.size(), 2 * (first + 9600));
  for (std::size_t i = 480; i < 9600 - 480; ++i)
  {
    ASSERT_EQ(capture[2 * (first + i)], tone[i]) << "frame " << i;
  }
  player.Close();
}
