// Core tests of the spatialisation (Hrtf.h, Binaural.h): the listener frame, the synthetic
// spherical head (exact Woodworth delays and level differences), the KEMAR SOFA file through
// libmysofa (ITD and ILD against Woodworth's model and the measured values in
// ../shared/notes/audio-facts.md), the time-varying renderer against plain convolution, the
// click metric of a moving source against hard switching, constant-power panning, and bad
// SOFA files. Ground truth is analytic or independent (a direct convolution in double
// precision); every tolerance says why. No timing assertions.
#include "Binaural.h"
#include "SofaHrtf.h"

#include <fftw3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Fs = 48000.0;
constexpr double HeadRadius = 0.0875; // Woodworth's a, m
constexpr double SoundSpeed = 343.0;  // c, m/s

double Deg(double d)
{
  return d * Pi / 180.0;
}

double Woodworth(double theta)
{
  return HeadRadius / SoundSpeed * (theta + std::sin(theta));
}

std::vector<float> Noise(size_t n, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  std::vector<float> x(n);
  for (float& v : x)
  {
    v = u(gen);
  }
  return x;
}

std::vector<float> Tone(size_t n, double f, double amplitude = 0.5)
{
  std::vector<float> x(n);
  for (size_t i = 0; i < n; ++i)
  {
    x[i] = static_cast<float>(amplitude * std::sin(2.0 * Pi * f * i / Fs));
  }
  return x;
}

// A source fixed at `dir` (SOFA coordinates) for a listener at the origin looking along +x
// with +z up, so world coordinates are SOFA coordinates.
Trajectory Fixed(double x, double y, double z)
{
  Trajectory t;
  t.times = { 0.0 };
  t.points = { { x, y, z } };
  return t;
}

Trajectory Azimuth(double degrees, double r = 1.4)
{
  return Fixed(r * std::cos(Deg(degrees)), r * std::sin(Deg(degrees)), 0.0);
}

struct Stereo
{
  std::vector<float> left, right;
};

Stereo Render(const std::vector<float>& mono, const Trajectory& t, const SpatialParameters& p,
  SpatialReport* reportOut = nullptr)
{
  Stereo s;
  SpatialReport report;
  std::string error;
  EXPECT_TRUE(Spatialize(mono, t, Listener(), p, s.left, s.right, report, error)) << error;
  EXPECT_EQ(s.left.size(), mono.size());
  if (reportOut)
  {
    *reportOut = report;
  }
  return s;
}

// Interaural time difference by cross-correlation, positive when the left ear leads: the lag
// tau maximising sum L[n] R[n + tau], refined by a parabola through the peak and its
// neighbours.
double CrossCorrelationItd(const Stereo& s, size_t skip, int maxLag = 64)
{
  const size_t n = s.left.size();
  std::vector<double> c(2 * maxLag + 1, 0.0);
  for (int lag = -maxLag; lag <= maxLag; ++lag)
  {
    double sum = 0.0;
    for (size_t i = skip; i + maxLag < n; ++i)
    {
      sum += double(s.left[i]) * s.right[i + lag];
    }
    c[lag + maxLag] = sum;
  }
  const int k = static_cast<int>(std::max_element(c.begin(), c.end()) - c.begin());
  double offset = 0.0;
  if (k > 0 && k < 2 * maxLag)
  {
    const double a = c[k - 1], b = c[k], d = c[k + 1];
    offset = 0.5 * (a - d) / (a - 2.0 * b + d);
  }
  return (k - maxLag + offset) / Fs;
}

double IldDb(const Stereo& s, size_t skip)
{
  double el = 0.0, er = 0.0;
  for (size_t i = skip; i < s.left.size(); ++i)
  {
    el += double(s.left[i]) * s.left[i];
    er += double(s.right[i]) * s.right[i];
  }
  return 10.0 * std::log10(el / er);
}

double BesselI0(double x)
{
  double sum = 1.0, term = 1.0;
  for (int k = 1; k < 200; ++k)
  {
    term *= (x / (2.0 * k)) * (x / (2.0 * k));
    sum += term;
    if (term < 1e-20 * sum)
    {
      break;
    }
  }
  return sum;
}

// The click metric: the fraction of a channel's energy above `cutoff` Hz, from a short-time
// spectrum (hop a quarter frame).
//  - Hann window, 1024-sample frames (21 ms, a usual analysis frame): the static tone's own
//    leakage above 6 kHz is about 1e-12 (-120 dB) of its energy, the same fraction at every
//    direction and level: the floor the "2x the static source" is measured against.
//  - Kaiser window (beta = 24, sidelobes below -200 dB), 4096-sample frames: the floor becomes
//    float rounding (about 3e-16), which shows what is left of the filter switching itself.
enum class Window
{
  Hann1024,
  Kaiser4096
};
double HighFrequencyFraction(const std::vector<float>& x, double cutoff, size_t skip, Window window)
{
  const int N = window == Window::Hann1024 ? 1024 : 4096, hop = N / 4;
  const double beta = 24.0;
  std::vector<double> w(N);
  for (int i = 0; i < N; ++i)
  {
    const double r = 2.0 * i / (N - 1) - 1.0;
    w[i] = window == Window::Hann1024
      ? 0.5 - 0.5 * std::cos(2.0 * Pi * i / (N - 1))
      : BesselI0(beta * std::sqrt(std::max(0.0, 1.0 - r * r))) / BesselI0(beta);
  }
  double* in = fftw_alloc_real(N);
  fftw_complex* out = fftw_alloc_complex(N / 2 + 1);
  fftw_plan plan = fftw_plan_dft_r2c_1d(N, in, out, FFTW_ESTIMATE);
  const int first = static_cast<int>(std::ceil(cutoff / Fs * N));
  double high = 0.0, total = 0.0;
  for (size_t start = skip; start + N <= x.size(); start += hop)
  {
    for (int i = 0; i < N; ++i)
    {
      in[i] = w[i] * x[start + i];
    }
    fftw_execute(plan);
    for (int k = 0; k <= N / 2; ++k)
    {
      const double e = out[k][0] * out[k][0] + out[k][1] * out[k][1];
      total += e;
      if (k >= first)
      {
        high += e;
      }
    }
  }
  fftw_destroy_plan(plan);
  fftw_free(in);
  fftw_free(out);
  return high / total;
}

std::shared_ptr<const HrtfSource> Kemar()
{
  std::string error;
  auto h = OpenSofaHrtf(SONIC_DEFAULT_SOFA, Fs, error);
  EXPECT_TRUE(h) << error;
  return h;
}

std::shared_ptr<const HrtfSource> Head(SphericalHeadParameters p = SphericalHeadParameters())
{
  std::string error;
  auto h = MakeSphericalHeadHrtf(Fs, p, error);
  EXPECT_TRUE(h) << error;
  return h;
}

SpatialParameters HrtfParams(std::shared_ptr<const HrtfSource> h)
{
  SpatialParameters p;
  p.mode = SpatialMode::Hrtf;
  p.sampleRate = Fs;
  p.hrtf = std::move(h);
  return p;
}

// Phase delay (seconds) of an impulse response at frequency f, by a direct DFT.
double PhaseDelay(const std::vector<float>& h, double f)
{
  double re = 0.0, im = 0.0;
  for (size_t n = 0; n < h.size(); ++n)
  {
    re += h[n] * std::cos(2.0 * Pi * f * n / Fs);
    im -= h[n] * std::sin(2.0 * Pi * f * n / Fs);
  }
  return -std::atan2(im, re) / (2.0 * Pi * f);
}
} // namespace

// ---- geometry ----

TEST(ListenerFrame, ConvertsWorldToSofaCoordinates)
{
  // A listener at (10, 0, 0) looking back along -x with +z up: its left is world -y
  // (left = up x front = z x (-x) = -y). Worked by hand.
  Listener l;
  l.position[0] = 10.0;
  l.forward[0] = -1.0;
  l.forward[1] = l.forward[2] = 0.0;
  ListenerFrame f;
  std::string error;
  ASSERT_TRUE(f.Set(l, error)) << error;
  double s[3];
  const double inFront[3] = { 7.0, 0.0, 0.0 };
  f.ToSofa(inFront, s);
  EXPECT_NEAR(s[0], 3.0, 1e-12);
  EXPECT_NEAR(s[1], 0.0, 1e-12);
  EXPECT_NEAR(s[2], 0.0, 1e-12);
  const double toTheLeft[3] = { 10.0, -5.0, 2.0 };
  f.ToSofa(toTheLeft, s);
  EXPECT_NEAR(s[0], 0.0, 1e-12);
  EXPECT_NEAR(s[1], 5.0, 1e-12);
  EXPECT_NEAR(s[2], 2.0, 1e-12);
}

TEST(ListenerFrame, OrthogonalisesUpAndRejectsDegenerateFrames)
{
  Listener l;           // forward +x
  l.up[0] = 3.0;        // up (3, 0, 2): its component along forward is dropped
  l.up[2] = 2.0;
  ListenerFrame f;
  std::string error;
  ASSERT_TRUE(f.Set(l, error)) << error;
  double s[3];
  const double above[3] = { 0.0, 0.0, 4.0 };
  f.ToSofa(above, s);
  EXPECT_NEAR(s[2], 4.0, 1e-12);
  EXPECT_NEAR(s[0], 0.0, 1e-12);

  l.up[0] = -2.0;
  l.up[2] = 0.0; // parallel to forward
  EXPECT_FALSE(f.Set(l, error));
  EXPECT_NE(error.find("parallel"), std::string::npos) << error;
  Listener zero;
  zero.forward[0] = 0.0;
  EXPECT_FALSE(f.Set(zero, error));
  Listener nan;
  nan.position[1] = std::nan("");
  EXPECT_FALSE(f.Set(nan, error));
}

TEST(Trajectory, InterpolatesLinearlyAndHoldsAtTheEnds)
{
  Trajectory t;
  t.times = { 1.0, 3.0 };
  t.points = { { 0.0, 0.0, 0.0 }, { 4.0, -2.0, 8.0 } };
  double p[3];
  t.At(2.5, p);
  EXPECT_DOUBLE_EQ(p[0], 3.0);
  EXPECT_DOUBLE_EQ(p[1], -1.5);
  EXPECT_DOUBLE_EQ(p[2], 6.0);
  t.At(-1.0, p);
  EXPECT_DOUBLE_EQ(p[0], 0.0);
  t.At(10.0, p);
  EXPECT_DOUBLE_EQ(p[2], 8.0);
}

// ---- the synthetic spherical head: exact checks ----

TEST(SphericalHead, WoodworthReferenceValues)
{
  // (a/c)(theta + sin theta) with a = 8.75 cm, c = 343 m/s: 261, 488, 656 us (the issue's
  // numbers), and per ear: -(a/c) sin(theta) near, (a/c) theta far.
  const double expected[3] = { 261e-6, 488e-6, 656e-6 };
  const double angles[3] = { 30.0, 60.0, 90.0 };
  for (int i = 0; i < 3; ++i)
  {
    const double th = Deg(angles[i]);
    const double dir[3] = { std::cos(th), std::sin(th), 0.0 };
    const double itd = WoodworthEarDelay(dir, false, HeadRadius, SoundSpeed) -
      WoodworthEarDelay(dir, true, HeadRadius, SoundSpeed);
    EXPECT_NEAR(itd, expected[i], 0.5e-6) << angles[i]; // the references are rounded to 1 us
    EXPECT_NEAR(WoodworthEarDelay(dir, true, HeadRadius, SoundSpeed),
      -HeadRadius / SoundSpeed * std::sin(th), 1e-15);
  }
}

TEST(SphericalHead, FiltersHaveTheExactDelaysAndGains)
{
  // Each ear is a windowed sinc at delay halfWidth + (a/c + tau_ear) * fs samples with DC gain
  // 1 + shadow cos(gamma). At 500 Hz the phase delay of a symmetric windowed sinc equals its
  // centre to far below 0.01 us (its passband phase error); the DC gain is set by normalising.
  SphericalHeadParameters p;
  auto head = Head(p);
  ASSERT_TRUE(head);
  const int L = head->FilterLength();
  std::vector<float> hl(L), hr(L);
  for (double az : { 0.0, 30.0, 60.0, 90.0, 135.0, -45.0 })
  {
    for (double el : { 0.0, 40.0 })
    {
      const double dir[3] = { std::cos(Deg(el)) * std::cos(Deg(az)),
        std::cos(Deg(el)) * std::sin(Deg(az)), std::sin(Deg(el)) };
      head->GetFilter(dir, hl.data(), hr.data());
      const double base = p.halfWidth / Fs + p.radius / p.speedOfSound;
      EXPECT_NEAR(PhaseDelay(hl, 500.0), base + WoodworthEarDelay(dir, true, p.radius, p.speedOfSound), 1e-8)
        << az << " " << el;
      EXPECT_NEAR(PhaseDelay(hr, 500.0), base + WoodworthEarDelay(dir, false, p.radius, p.speedOfSound), 1e-8)
        << az << " " << el;
      double sl = 0.0, sr = 0.0;
      for (int n = 0; n < L; ++n)
      {
        sl += hl[n];
        sr += hr[n];
      }
      // float taps: the sum of ~32 float roundings of values below 1.5
      EXPECT_NEAR(sl, SphericalHeadEarGain(dir, true, p.shadow), 1e-6);
      EXPECT_NEAR(sr, SphericalHeadEarGain(dir, false, p.shadow), 1e-6);
    }
  }
}

TEST(SphericalHead, RenderedItdIldAndMirrorSymmetry)
{
  // Through the renderer, with noise low-passed by the sinc itself: the cross-correlation
  // ITD equals Woodworth's within 2 us (a tenth of a sample: the parabolic peak
  // interpolation's bias on this band-limited noise), the ILD equals 20 log10(gL/gR) within
  // 0.05 dB (the two fractional-delay kernels differ slightly in their high-frequency gain),
  // and a mirrored source swaps the channels bit for bit (the filters are computed from
  // mirrored formulas).
  auto head = Head();
  ASSERT_TRUE(head);
  const std::vector<float> noise = Noise(24000, 7);
  for (double az : { 30.0, 60.0, 90.0 })
  {
    const Stereo s = Render(noise, Azimuth(az), HrtfParams(head));
    const double itd = CrossCorrelationItd(s, 2048);
    EXPECT_NEAR(itd, Woodworth(Deg(az)), 2e-6) << az;
    const double gl = 1.0 + 0.5 * std::sin(Deg(az)), gr = 1.0 - 0.5 * std::sin(Deg(az));
    EXPECT_NEAR(IldDb(s, 2048), 20.0 * std::log10(gl / gr), 0.05) << az;
    const Stereo m = Render(noise, Azimuth(-az), HrtfParams(head));
    EXPECT_EQ(s.left, m.right) << az;
    EXPECT_EQ(s.right, m.left) << az;
    std::printf("spherical head %4.0f deg: ITD %.1f us (Woodworth %.1f), ILD %.3f dB (exact %.3f)\n",
      az, 1e6 * itd, 1e6 * Woodworth(Deg(az)), IldDb(s, 2048), 20.0 * std::log10(gl / gr));
  }
}

// ---- KEMAR through libmysofa ----

TEST(Kemar, OpensOnceAndIsCachedPerRate)
{
  std::string error;
  const int before = SofaOpenCount();
  auto a = OpenSofaHrtf(SONIC_DEFAULT_SOFA, Fs, error);
  ASSERT_TRUE(a) << error;
  auto b = OpenSofaHrtf(SONIC_DEFAULT_SOFA, Fs, error);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_LE(SofaOpenCount() - before, 1);
  // 512 taps at 44.1 kHz resampled to 48 kHz by libmysofa: 558 (audio-facts.md); 1.4 m.
  EXPECT_EQ(a->FilterLength(), 558);
  EXPECT_NEAR(a->MeasurementDistance(), 1.4, 0.01);
  const int afterTwo = SofaOpenCount();
  auto c = OpenSofaHrtf(SONIC_DEFAULT_SOFA, 44100.0, error);
  ASSERT_TRUE(c) << error;
  EXPECT_NE(a.get(), c.get());
  EXPECT_EQ(c->FilterLength(), 512);
  EXPECT_EQ(SofaOpenCount(), afterTwo + 1);
}

TEST(Kemar, ZeroDirectionIsGuarded)
{
  // libmysofa returns NaN at (0, 0, 0); the source counts as straight ahead instead.
  auto k = Kemar();
  ASSERT_TRUE(k);
  const int L = k->FilterLength();
  std::vector<float> zl(L), zr(L), fl(L), fr(L);
  const double zero[3] = { 0.0, 0.0, 0.0 }, front[3] = { 2.0, 0.0, 0.0 };
  k->GetFilter(zero, zl.data(), zr.data());
  k->GetFilter(front, fl.data(), fr.data());
  for (int n = 0; n < L; ++n)
  {
    ASSERT_TRUE(std::isfinite(zl[n]) && std::isfinite(zr[n]));
  }
  EXPECT_EQ(zl, fl);
  EXPECT_EQ(zr, fr);
}

TEST(Kemar, ItdFollowsWoodworthWithTheRightSign)
{
  // The tolerance: within 15 % or 100 us of Woodworth, whichever is looser (KEMAR's
  // head is not a sphere: audio-facts.md measured 249, 522, 726 us). A source at +y (left)
  // must make the left ear lead (positive ITD), at -y the right ear.
  auto k = Kemar();
  ASSERT_TRUE(k);
  const std::vector<float> noise = Noise(24000, 11);
  for (double az : { 30.0, 60.0, 90.0 })
  {
    const double w = Woodworth(Deg(az));
    const double tolerance = std::max(0.15 * w, 100e-6);
    const Stereo s = Render(noise, Azimuth(az), HrtfParams(k));
    const double itd = CrossCorrelationItd(s, 2048);
    EXPECT_NEAR(itd, w, tolerance) << az;
    const Stereo m = Render(noise, Azimuth(-az), HrtfParams(k));
    const double mirrored = CrossCorrelationItd(m, 2048);
    EXPECT_NEAR(mirrored, -w, tolerance) << -az;
    std::printf("KEMAR %4.0f deg: ITD %+.1f us, mirrored %+.1f us (Woodworth %.1f)\n", az,
      1e6 * itd, 1e6 * mirrored, 1e6 * w);
  }
  // Straight ahead and behind: no interaural delay (within one sample, 20.8 us).
  for (double az : { 0.0, 180.0 })
  {
    const Stereo s = Render(noise, Azimuth(az), HrtfParams(k));
    EXPECT_NEAR(CrossCorrelationItd(s, 2048), 0.0, 1.0 / Fs) << az;
  }
}

TEST(Kemar, IldHasTheRightSignAndIsMirrorSymmetric)
{
  // The near ear is louder: positive ILD (left over right) for a source at +y. Mirror
  // symmetry: ILD(-theta) = -ILD(theta) within 1.5 dB (a real mannequin and a real measurement
  // are not exactly symmetric; the mirrored responses agree to this level), and near 0 dB
  // straight ahead and behind (within 1 dB). audio-facts.md: about 8.5, 14, 12 dB.
  auto k = Kemar();
  ASSERT_TRUE(k);
  const std::vector<float> noise = Noise(24000, 13);
  for (double az : { 30.0, 60.0, 90.0 })
  {
    const double ild = IldDb(Render(noise, Azimuth(az), HrtfParams(k)), 2048);
    const double mirrored = IldDb(Render(noise, Azimuth(-az), HrtfParams(k)), 2048);
    EXPECT_GT(ild, 3.0) << az;
    EXPECT_LT(mirrored, -3.0) << az;
    EXPECT_NEAR(ild, -mirrored, 1.5) << az;
    std::printf("KEMAR %4.0f deg: ILD %+.2f dB, mirrored %+.2f dB\n", az, ild, mirrored);
  }
  for (double az : { 0.0, 180.0 })
  {
    EXPECT_NEAR(IldDb(Render(noise, Azimuth(az), HrtfParams(k)), 2048), 0.0, 1.0) << az;
  }
}

// ---- the renderer ----

TEST(Renderer, StaticSourceEqualsDirectConvolution)
{
  // A static source through the block renderer (overlap-save, crossfades armed) equals plain
  // convolution with the same taps times the distance gain, computed here directly in double
  // precision: within 1e-6 (the bound; the float output rounds at ~1e-7).
  for (int blockSize : { 64, 256, 1000 })
  {
    auto k = Kemar();
    ASSERT_TRUE(k);
    const std::vector<float> x = Noise(9000, 17);
    SpatialParameters p = HrtfParams(k);
    p.blockSize = blockSize;
    p.crossfade = std::min(128, blockSize);
    p.referenceDistance = 1.0; // the source is 2 m away: gain 1/2
    const double dir[3] = { 1.2, -1.0, 0.4 };
    const double r = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    SpatialReport report;
    const Stereo s = Render(x, Fixed(dir[0] / r * 2, dir[1] / r * 2, dir[2] / r * 2), p, &report);
    EXPECT_EQ(report.filterUpdates, 0);
    const int L = k->FilterLength();
    std::vector<float> hl(L), hr(L);
    const double unit[3] = { dir[0] / r * 2, dir[1] / r * 2, dir[2] / r * 2 };
    k->GetFilter(unit, hl.data(), hr.data());
    double worst = 0.0;
    for (size_t n = 0; n < x.size(); ++n)
    {
      double yl = 0.0, yr = 0.0;
      for (int j = 0; j < L && j <= static_cast<int>(n); ++j)
      {
        yl += double(hl[j]) * x[n - j];
        yr += double(hr[j]) * x[n - j];
      }
      worst = std::max(worst, std::abs(0.5 * yl - s.left[n]));
      worst = std::max(worst, std::abs(0.5 * yr - s.right[n]));
    }
    EXPECT_LT(worst, 1e-6) << blockSize;
    std::printf("static source, block %d: largest difference from direct convolution %.2g\n",
      blockSize, worst);
  }
}

TEST(Renderer, MovingSourceHasNoClicksButHardSwitchingDoes)
{
  // A 1 kHz tone moving past the head (azimuth +80 to -80 degrees over 2 s at 1.4 m: a new
  // filter every 256-sample block, 375 of them). Click metric: the fraction of the energy
  // above 6 kHz (HighFrequencyFraction).
  //  - The criterion (Hann analysis): with the default crossfade (the whole block) it
  //    stays within 2x of the static tone's; hard switching (crossfade 0, the negative
  //    control) must exceed 2x. (OpenAL Soft's 128 samples in a 256-sample block measure
  //    about 13x here, which is why the default crossfades over the whole block.)
  //  - Sharper (Kaiser analysis): the default leaves less than 1e-13 (-130 dB) of the energy
  //    above 6 kHz (measured 3e-15: static sources along the path measure 3e-16 to 1.6e-15,
  //    their float rounding filtered by direction-dependent responses); hard switching more
  //    than 1e-9 (measured 2e-7).
  auto k = Kemar();
  ASSERT_TRUE(k);
  const double seconds = 2.0;
  const std::vector<float> tone = Tone(static_cast<size_t>(seconds * Fs), 1000.0);
  Trajectory path;
  for (int i = 0; i <= 160; ++i)
  {
    const double az = Deg(80.0 - i);
    path.times.push_back(seconds * i / 160.0);
    path.points.push_back({ 1.4 * std::cos(az), 1.4 * std::sin(az), 0.0 });
  }
  SpatialParameters p = HrtfParams(k);
  SpatialReport report;
  const Stereo moving = Render(tone, path, p, &report);
  EXPECT_EQ(p.crossfade, p.blockSize);
  EXPECT_GT(report.filterUpdates, 300);
  p.crossfade = 128;
  const Stereo openal = Render(tone, path, p);
  p.crossfade = 0;
  const Stereo hard = Render(tone, path, p);
  const Stereo still = Render(tone, Azimuth(0.0), HrtfParams(k));
  const size_t skip = 2048; // past the start-up transient of the tone's onset
  for (int ear = 0; ear < 2; ++ear)
  {
    auto pick = [ear](const Stereo& s) -> const std::vector<float>& { return ear == 0 ? s.left : s.right; };
    for (Window w : { Window::Hann1024, Window::Kaiser4096 })
    {
      const double floor = HighFrequencyFraction(pick(still), 6000.0, skip, w);
      const double crossfaded = HighFrequencyFraction(pick(moving), 6000.0, skip, w);
      const double short128 = HighFrequencyFraction(pick(openal), 6000.0, skip, w);
      const double switched = HighFrequencyFraction(pick(hard), 6000.0, skip, w);
      if (w == Window::Hann1024)
      {
        EXPECT_LE(crossfaded, 2.0 * floor) << "ear " << ear;
        EXPECT_GT(switched, 2.0 * floor) << "ear " << ear;
      }
      else
      {
        EXPECT_LT(crossfaded, 1e-13) << "ear " << ear;
        EXPECT_GT(switched, 1e-9) << "ear " << ear;
      }
      std::printf("ear %d, %s: energy above 6 kHz: static %.3g, crossfade 256 %.3g (x%.2f), "
                  "crossfade 128 %.3g (x%.1f), hard %.3g (x%.3g)\n",
        ear, w == Window::Hann1024 ? "Hann 1024" : "Kaiser 4096", floor, crossfaded,
        crossfaded / floor, short128, short128 / floor, switched, switched / floor);
    }
  }
}

TEST(Renderer, DistanceGainIsOneOverR)
{
  // Gain = referenceDistance / r: a source at 4 m with reference 1 m is 12.04 dB below the same
  // source at 1 m (libmysofa clamps the radius, so the responses are the same).
  auto head = Head();
  const std::vector<float> x = Noise(8000, 3);
  SpatialParameters p = HrtfParams(head);
  p.referenceDistance = 1.0;
  const Stereo nearSource = Render(x, Fixed(0.6, 0.8, 0.0), p);
  const Stereo farSource = Render(x, Fixed(2.4, 3.2, 0.0), p);
  for (size_t n = 0; n < x.size(); ++n)
  {
    ASSERT_NEAR(farSource.left[n], 0.25f * nearSource.left[n], 1e-6);
  }
  // A source at the listener's position: finite (minimum distance, straight ahead).
  const Stereo atHead = Render(x, Fixed(0.0, 0.0, 0.0), p);
  for (size_t n = 0; n < x.size(); ++n)
  {
    ASSERT_TRUE(std::isfinite(atHead.left[n]) && std::isfinite(atHead.right[n]));
  }
}

TEST(Renderer, RejectsBadParameters)
{
  std::vector<float> l, r;
  SpatialReport report;
  std::string error;
  SpatialParameters p;
  p.mode = SpatialMode::Hrtf; // no HRTF
  EXPECT_FALSE(Spatialize(Noise(100, 1), Fixed(1, 0, 0), Listener(), p, l, r, report, error));
  EXPECT_NE(error.find("HRTF"), std::string::npos) << error;
  p.hrtf = Kemar();
  p.sampleRate = 44100.0; // the HRTF was opened at 48 kHz
  EXPECT_FALSE(Spatialize(Noise(100, 1), Fixed(1, 0, 0), Listener(), p, l, r, report, error));
  EXPECT_NE(error.find("sample rate"), std::string::npos) << error;
  p.sampleRate = Fs;
  p.crossfade = 512; // longer than the block
  EXPECT_FALSE(Spatialize(Noise(100, 1), Fixed(1, 0, 0), Listener(), p, l, r, report, error));
  p.crossfade = 128;
  int calls = 0;
  auto abort = [&calls](double) { return ++calls < 2; };
  EXPECT_FALSE(Spatialize(Noise(100000, 1), Fixed(1, 0, 0), Listener(), p, l, r, report, error, abort));
  EXPECT_TRUE(report.aborted);
}

// ---- stereo panning ----

TEST(StereoPan, ConstantPowerByLateralAngle)
{
  for (double az = -180.0; az <= 180.0; az += 15.0)
  {
    const double dir[3] = { std::cos(Deg(az)), std::sin(Deg(az)), 0.0 };
    double l, r;
    ConstantPowerPan(dir, l, r);
    EXPECT_NEAR(l * l + r * r, 1.0, 1e-12) << az;
    // left = cos(pi/4 (1 - sin az)): hand values at 0 and +-90 degrees
    if (az == 0.0)
    {
      EXPECT_NEAR(l, std::sqrt(0.5), 1e-12);
      EXPECT_NEAR(r, std::sqrt(0.5), 1e-12);
    }
    if (az == 90.0)
    {
      EXPECT_NEAR(l, 1.0, 1e-12);
      EXPECT_NEAR(r, 0.0, 1e-12);
    }
    if (az == -90.0)
    {
      EXPECT_NEAR(l, 0.0, 1e-12);
      EXPECT_NEAR(r, 1.0, 1e-12);
    }
  }
  // A static panned source is the mono signal times the two gains, exactly.
  const std::vector<float> x = Noise(1000, 5);
  SpatialParameters p;
  p.mode = SpatialMode::StereoPan;
  const Stereo s = Render(x, Azimuth(30.0), p);
  const double dir[3] = { std::cos(Deg(30.0)), std::sin(Deg(30.0)), 0.0 };
  double gl, gr;
  ConstantPowerPan(dir, gl, gr);
  for (size_t n = 0; n < x.size(); ++n)
  {
    ASSERT_NEAR(s.left[n], gl * x[n], 1e-7);
    ASSERT_NEAR(s.right[n], gr * x[n], 1e-7);
  }
}

TEST(Normalize, LimitsJointlyAndPeaks)
{
  std::vector<float> a = { 0.5f, -2.0f }, b = { 1.0f, std::nanf("") };
  const double g = NormalizeChannels({ &a, &b }, SynthParameters::Limit, 0.891);
  EXPECT_NEAR(g, 0.891 / 2.0, 1e-12);
  EXPECT_LE(std::abs(a[1]), 0.891f);
  EXPECT_EQ(b[1], 0.0f);
  std::vector<float> c = { 0.1f, -0.2f };
  EXPECT_EQ(NormalizeChannels({ &c }, SynthParameters::Limit, 0.891), 1.0);
  EXPECT_NEAR(NormalizeChannels({ &c }, SynthParameters::Peak, 0.5), 2.5, 1e-6);
}

// ---- bad SOFA files ----

TEST(SofaErrors, MissingTruncatedAndForeignFilesGiveClearErrors)
{
  std::string error;
  EXPECT_FALSE(OpenSofaHrtf("/nonexistent/dir/none.sofa", Fs, error));
  EXPECT_NE(error.find("/nonexistent/dir/none.sofa"), std::string::npos) << error;
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;

  // Truncated copies of the real file, at several lengths (HDF5 headers, data).
  std::ifstream in(SONIC_DEFAULT_SOFA, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 100000u);
  for (double fraction : { 0.001, 0.05, 0.5, 0.99 })
  {
    const std::string path = std::string(SONIC_TEST_TMP) + "/truncated.sofa";
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() * fraction));
    }
    error.clear();
    EXPECT_FALSE(OpenSofaHrtf(path, Fs, error)) << fraction;
    EXPECT_NE(error.find("cannot read HRTF file"), std::string::npos) << error;
    std::printf("truncated to %.1f %%: %s\n", 100 * fraction, error.c_str());
    std::remove(path.c_str());
  }
  const std::string text = std::string(SONIC_TEST_TMP) + "/not-a-sofa.sofa";
  {
    std::ofstream out(text);
    out << "this is not an HDF5 file\n";
  }
  EXPECT_FALSE(OpenSofaHrtf(text, Fs, error));
  EXPECT_NE(error.find("not a valid SOFA"), std::string::npos) << error;
  std::remove(text.c_str());
  EXPECT_FALSE(OpenSofaHrtf(SONIC_TEST_TMP, Fs, error)); // a directory
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  EXPECT_FALSE(OpenSofaHrtf(SONIC_DEFAULT_SOFA, 0.0, error));
}

// libmysofa 1.3 loops forever on some malformed files (found by the SOFA fuzz target): opening
// one must end in an error after the timeout, not hang ParaView. The reproducer is the fuzz
// input without its first byte (the fuzzer's sample-rate selector).
TEST(SofaHrtf, AFileLibmysofaLoopsOnGivesAnErrorAfterTheTimeout)
{
  std::ifstream in(SONIC_HANG_SOFA, std::ios::binary);
  ASSERT_TRUE(in) << SONIC_HANG_SOFA;
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1u);
  const std::string path = std::string(SONIC_TEST_TMP) + "/libmysofa-hang.sofa";
  std::ofstream(path, std::ios::binary).write(bytes.data() + 1, static_cast<std::streamsize>(bytes.size() - 1));
  setenv("SONICVOLUME_SOFA_TIMEOUT", "1", 1);
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  EXPECT_FALSE(OpenSofaHrtf(path, 44100.0, error));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  unsetenv("SONICVOLUME_SOFA_TIMEOUT");
  EXPECT_NE(error.find("did not finish reading"), std::string::npos) << error;
  EXPECT_LT(seconds, 10.0);
  // A good file still opens afterwards (the stuck reader holds no lock).
  EXPECT_TRUE(OpenSofaHrtf(SONIC_DEFAULT_SOFA, 44100.0, error)) << error;
}
