// Tests of the stream's mixer (StreamMixer.h), sample by sample, without a device: a render
// plays untouched between its fades; successive renders are joined by a crossfade whose
// sample-to-sample jump stays within the bound the raised cosine guarantees (and a hard
// switch, the negative control, breaks that bound); stale renders are dropped, never queued;
// a render waits for its notBefore frame; a fade-out reaches silence within one crossfade.
#include "StreamMixer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace sonicvolume;

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Rate = 48000.0;

// A stereo sine of `frames` frames: left at `hz`, right at 1.5 hz, amplitude `a`.
std::shared_ptr<StreamRender> Sine(std::size_t frames, double hz, double a, double phase = 0.0)
{
  auto r = std::make_shared<StreamRender>();
  r->frames.resize(2 * frames);
  for (std::size_t i = 0; i < frames; ++i)
  {
    r->frames[2 * i] = static_cast<float>(a * std::sin(2 * Pi * hz * i / Rate + phase));
    r->frames[2 * i + 1] = static_cast<float>(a * std::sin(3 * Pi * hz * i / Rate + phase));
  }
  return r;
}

std::vector<float> Mix(StreamMixer& mixer, int frames, int piece = 256)
{
  std::vector<float> out(2 * static_cast<std::size_t>(frames));
  for (int done = 0; done < frames; done += piece)
  {
    mixer.Mix(out.data() + 2 * done, std::min(piece, frames - done));
  }
  return out;
}

// The largest |x[n+1] - x[n]| of either channel over frames [from, to).
double MaxJump(const std::vector<float>& x, std::size_t from, std::size_t to)
{
  double jump = 0.0;
  for (std::size_t i = from; i + 1 < to; ++i)
  {
    for (int c = 0; c < 2; ++c)
    {
      jump = std::max(jump, std::abs(static_cast<double>(x[2 * (i + 1) + c]) - x[2 * i + c]));
    }
  }
  return jump;
}
double MaxJump(const StreamRender& r)
{
  return MaxJump(r.frames, 0, r.FrameCount());
}
} // namespace

TEST(StreamMixer, PlaysARenderUntouchedBetweenItsFades)
{
  const int c = 480;
  StreamMixer mixer(c);
  auto a = Sine(9600, 440.0, 0.5);
  const std::uint64_t id = mixer.Submit(a);
  EXPECT_EQ(id, 1u);
  const std::vector<float> out = Mix(mixer, 12000);
  ASSERT_NE(mixer.Record(id), nullptr);
  EXPECT_EQ(mixer.Record(id)->startFrame, 0);
  // Bit for bit from the end of the fade-in to the start of the end fade; silence after.
  for (std::size_t i = c; i < 9600 - c; ++i)
  {
    ASSERT_EQ(out[2 * i], a->frames[2 * i]) << "frame " << i;
    ASSERT_EQ(out[2 * i + 1], a->frames[2 * i + 1]) << "frame " << i;
  }
  for (std::size_t i = 9600; i < 12000; ++i)
  {
    ASSERT_EQ(out[2 * i], 0.0f);
  }
  // The fades are raised cosines: the first frame is silent, the last one nearly so.
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_LT(std::abs(out[2 * 9599]), 1e-4 * 0.5);
  EXPECT_TRUE(mixer.Idle());
}

// The crossfade's bound: y = (1 - g) a + g b with g a raised cosine over C frames changes per
// frame by at most max|da| + max|db| ... more tightly: |dy| <= max(|da|, |db|) + |dg| |a - b|,
// |dg| <= pi / (2 C), |a - b| <= 2 peak. Here a, b peak at 0.8: the bound is the renders' own
// largest jump plus pi / (2 C) * 1.6, 0.0052 for C = 480. A hard switch between sines of random
// phase jumps by about the peak: far above it.
double CrossfadeBound(const StreamRender& a, const StreamRender& b, int c, double peak)
{
  return std::max(MaxJump(a), MaxJump(b)) + Pi / (2.0 * c) * 2.0 * peak;
}

TEST(StreamMixer, CrossfadesStayWithinTheJumpBound)
{
  const int c = 480;
  StreamMixer mixer(c);
  std::vector<std::shared_ptr<StreamRender>> renders;
  std::vector<float> out;
  // Ten renders, each replacing the last after 1500 frames (31 ms, as a fast drag does).
  for (int k = 0; k < 10; ++k)
  {
    renders.push_back(Sine(24000, 220.0 * (1 + k % 4), 0.8, 0.7 * k));
    mixer.Submit(renders.back());
    const std::vector<float> part = Mix(mixer, 1500);
    out.insert(out.end(), part.begin(), part.end());
  }
  ASSERT_EQ(mixer.Started(), 10u);
  ASSERT_EQ(mixer.Dropped(), 0u);
  for (int k = 1; k < 10; ++k)
  {
    const std::int64_t start = mixer.Record(k + 1)->startFrame;
    const double bound = CrossfadeBound(*renders[k - 1], *renders[k], c, 0.8);
    const double jump = MaxJump(out, static_cast<std::size_t>(start), static_cast<std::size_t>(start + c + 1));
    EXPECT_LE(jump, bound) << "crossfade " << k << " at frame " << start;
  }
}

// The negative control of the bound above: the same renders switched hard (no crossfade) jump
// past it, so the bound does detect clicks.
TEST(StreamMixer, HardSwitchesBreakTheJumpBound)
{
  StreamMixer mixer(0);
  std::vector<std::shared_ptr<StreamRender>> renders;
  std::vector<float> out;
  for (int k = 0; k < 10; ++k)
  {
    renders.push_back(Sine(24000, 220.0 * (1 + k % 4), 0.8, 0.7 * k));
    mixer.Submit(renders.back());
    const std::vector<float> part = Mix(mixer, 1500);
    out.insert(out.end(), part.begin(), part.end());
  }
  int broken = 0;
  for (int k = 1; k < 10; ++k)
  {
    const std::int64_t start = mixer.Record(k + 1)->startFrame;
    const double bound = CrossfadeBound(*renders[k - 1], *renders[k], 480, 0.8);
    broken += MaxJump(out, static_cast<std::size_t>(start - 1), static_cast<std::size_t>(start + 1)) > bound;
  }
  EXPECT_GE(broken, 7);
}

TEST(StreamMixer, DropsStaleRendersNeverQueuesThem)
{
  const int c = 480;
  StreamMixer mixer(c);
  auto a = Sine(48000, 440.0, 0.5);
  auto b = Sine(48000, 660.0, 0.5);
  auto d = Sine(48000, 880.0, 0.5);
  mixer.Submit(a);
  Mix(mixer, 100); // a is fading in: nothing else may start before frame 480
  mixer.Submit(b);
  Mix(mixer, 100);
  mixer.Submit(d); // b never started: it is dropped
  EXPECT_EQ(mixer.Dropped(), 1u);
  EXPECT_TRUE(mixer.Record(2)->dropped);
  const std::vector<float> out = Mix(mixer, 4000);
  EXPECT_EQ(mixer.Record(2)->startFrame, -1);
  EXPECT_EQ(mixer.Record(3)->startFrame, c); // d starts as soon as a has faded in
  EXPECT_EQ(mixer.Started(), 2u);
  // After d's crossfade only d sounds: frame-exact with d, so b left no trace.
  for (std::size_t i = 2 * c; i < 3000; ++i)
  {
    ASSERT_EQ(out[2 * (i - 200)], d->frames[2 * (i - c)]) << "frame " << i;
  }
}

TEST(StreamMixer, WaitsForItsNotBeforeFrame)
{
  StreamMixer mixer(240);
  mixer.Submit(Sine(4800, 440.0, 0.5), 1000);
  Mix(mixer, 3000, 100);
  EXPECT_EQ(mixer.Record(1)->startFrame, 1000);
  std::uint64_t id = 0;
  std::int64_t offset = 0;
  ASSERT_TRUE(mixer.RenderAt(1500, id, offset));
  EXPECT_EQ(id, 1u);
  EXPECT_EQ(offset, 500);
  EXPECT_FALSE(mixer.RenderAt(999, id, offset));
}

TEST(StreamMixer, FadesOutWithinOneCrossfade)
{
  const int c = 480;
  StreamMixer mixer(c);
  mixer.Submit(Sine(48000, 440.0, 0.8));
  Mix(mixer, 2000);
  mixer.FadeOut();
  const std::vector<float> out = Mix(mixer, 2000);
  for (std::size_t i = c; i < 2000; ++i)
  {
    ASSERT_EQ(out[2 * i], 0.0f) << "frame " << i;
  }
  EXPECT_TRUE(mixer.Idle());
  // The fade-out's jumps stay within the bound of a crossfade into silence.
  EXPECT_LE(MaxJump(out, 0, c + 1), MaxJump(*Sine(48000, 440.0, 0.8)) + Pi / (2.0 * c) * 0.8);
}

TEST(StreamMixer, ARenderCutShortEndsWithoutAClick)
{
  // A piece cut out of a louder signal (one mode of a ray) ends on a large sample: the end
  // fade brings it down within the bound.
  const int c = 480;
  StreamMixer mixer(c);
  auto a = Sine(3000, 300.0, 0.8, 1.3);
  mixer.Submit(a);
  const std::vector<float> out = Mix(mixer, 4000);
  EXPECT_LE(MaxJump(out, 0, 4000), MaxJump(*a) + Pi / (2.0 * c) * 0.8);
}
