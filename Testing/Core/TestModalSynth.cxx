// Core tests of the modal synthesis (paper section 3.4.2): modes from modal areas (timing,
// absorption, compositing) and the synthesiser (pitch, onsets, clicks, clipping, stability,
// oscillator drift, abort). Ground truth is derived analytically; every tolerance says why.
// Plain C++17 and GoogleTest; no VTK. No timing assertions.
#include "ModalSynth.h"
#include "RayMarch.h"
#include "ScaleMapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{

constexpr double Pi = 3.14159265358979323846264338327950288;
constexpr long double TwoPiL = 6.283185307179586476925286766559005768L;

ScaleMapping DefaultMapping()
{
  ScaleMapping m;
  std::string error;
  MappingParameters p;
  EXPECT_TRUE(m.Configure(p, error)) << error;
  return m;
}

ModalArea Area(double start, double end, int key, int degree = 0)
{
  ModalArea a;
  a.start = start;
  a.end = end;
  a.key = key;
  a.degree = key == SilentKey ? SilentDegree : degree;
  a.frequency = key == SilentKey ? 0.0 : KeyToFrequency(key);
  return a;
}

/// Contiguous areas starting at `starts` and ending at the next start (the last at `exit`).
std::vector<ModalArea> Chain(const std::vector<double>& starts, const std::vector<int>& keys, double exit)
{
  std::vector<ModalArea> areas;
  for (std::size_t i = 0; i < starts.size(); ++i)
  {
    areas.push_back(Area(starts[i], i + 1 < starts.size() ? starts[i + 1] : exit, keys[i]));
  }
  return areas;
}

Mode MakeMode(double onset, double duration, double frequency, double amplitude, int key = 60)
{
  Mode m;
  m.onset = onset;
  m.duration = duration;
  m.frequency = frequency;
  m.amplitude = amplitude;
  m.key = key;
  return m;
}

std::vector<float> Render(const std::vector<Mode>& modes, double total, const SynthParameters& p,
  SynthReport* reportOut = nullptr)
{
  std::vector<float> samples;
  SynthReport report;
  std::string error;
  EXPECT_TRUE(Synthesize(modes, total, p, samples, report, error)) << error;
  EXPECT_EQ(static_cast<std::int64_t>(samples.size()), report.samples);
  if (reportOut)
  {
    *reportOut = report;
  }
  return samples;
}

/// Every sample finite, not subnormal, and within the peak level.
void ExpectSane(const std::vector<float>& x, double peakLevel)
{
  std::size_t bad = 0;
  for (float v : x)
  {
    const int c = std::fpclassify(v);
    bad += (c != FP_NORMAL && c != FP_ZERO) || std::fabs(static_cast<double>(v)) > peakLevel;
  }
  EXPECT_EQ(bad, 0u) << "samples that are non-finite, subnormal or above the peak level";
}

double MaxAbs(const std::vector<float>& x, std::size_t begin = 0, std::size_t end = SIZE_MAX)
{
  double m = 0.0;
  for (std::size_t i = begin; i < std::min(end, x.size()); ++i)
  {
    m = std::max(m, std::fabs(static_cast<double>(x[i])));
  }
  return m;
}

double MaxStep(const std::vector<float>& x, std::size_t begin, std::size_t end)
{
  double m = 0.0;
  for (std::size_t i = std::max<std::size_t>(begin, 1); i < std::min(end, x.size()); ++i)
  {
    m = std::max(m, std::fabs(static_cast<double>(x[i]) - static_cast<double>(x[i - 1])));
  }
  return m;
}

std::int64_t OnsetSample(double onset, double fs)
{
  return static_cast<std::int64_t>(std::ceil(onset * fs));
}

// --- Frequency estimation: Hann window, zero-padded FFT peak, then a golden-section search of
// |X(f)| (a direct DFT at arbitrary f) within one padded bin of the peak. The magnitude
// spectrum of (real envelope x complex exponential) is symmetric about the tone's frequency,
// so the maximum of |X| is the frequency up to leakage from the negative-frequency image.

void FFT(std::vector<std::complex<double>>& a)
{
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i)
  {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1)
    {
      j ^= bit;
    }
    j ^= bit;
    if (i < j)
    {
      std::swap(a[i], a[j]);
    }
  }
  for (std::size_t len = 2; len <= n; len <<= 1)
  {
    const double angle = -2.0 * Pi / static_cast<double>(len);
    for (std::size_t i = 0; i < n; i += len)
    {
      for (std::size_t j = 0; j < len / 2; ++j)
      {
        const std::complex<double> w = std::polar(1.0, angle * static_cast<double>(j));
        const std::complex<double> u = a[i + j];
        const std::complex<double> v = a[i + j + len / 2] * w;
        a[i + j] = u + v;
        a[i + j + len / 2] = u - v;
      }
    }
  }
}

double DFTMagnitude(const std::vector<double>& seg, double f, double fs)
{
  std::complex<double> sum = 0.0;
  for (std::size_t n = 0; n < seg.size(); ++n)
  {
    sum += seg[n] * std::polar(1.0, -2.0 * Pi * f * static_cast<double>(n) / fs);
  }
  return std::abs(sum);
}

double EstimateFrequency(const std::vector<float>& x, std::size_t begin, std::size_t end, double fs)
{
  const std::size_t len = end - begin;
  std::vector<double> seg(len);
  for (std::size_t n = 0; n < len; ++n)
  {
    const double w = 0.5 - 0.5 * std::cos(2.0 * Pi * (static_cast<double>(n) + 0.5) / len);
    seg[n] = w * x[begin + n];
  }
  std::size_t padded = 1;
  while (padded < 8 * len)
  {
    padded <<= 1;
  }
  std::vector<std::complex<double>> spectrum(padded, 0.0);
  std::copy(seg.begin(), seg.end(), spectrum.begin());
  FFT(spectrum);
  std::size_t peak = 1;
  for (std::size_t k = 1; k < padded / 2; ++k)
  {
    if (std::abs(spectrum[k]) > std::abs(spectrum[peak]))
    {
      peak = k;
    }
  }
  const double bin = fs / static_cast<double>(padded);
  double lo = (static_cast<double>(peak) - 1.0) * bin;
  double hi = (static_cast<double>(peak) + 1.0) * bin;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - g * (hi - lo);
  double b = lo + g * (hi - lo);
  double fa = DFTMagnitude(seg, a, fs);
  double fb = DFTMagnitude(seg, b, fs);
  while (hi - lo > 1e-7)
  {
    if (fa > fb)
    {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = DFTMagnitude(seg, a, fs);
    }
    else
    {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = DFTMagnitude(seg, b, fs);
    }
  }
  return 0.5 * (lo + hi);
}

} // namespace

// ------------------------------------------------------------------------------------------
// Opacity function

TEST(OpacityFunction, PiecewiseLinearClampedAndEmpty)
{
  OpacityFunction f;
  EXPECT_EQ(f.Evaluate(0.3), 0.0); // empty: 0
  f.x = { 0.0, 1.0, 3.0 };
  f.alpha = { 0.2, 0.6, 1.0 };
  // Exact binary fractions on straight pieces: interpolation is exact to a rounding or two.
  EXPECT_NEAR(f.Evaluate(0.5), 0.4, 1e-15);
  EXPECT_NEAR(f.Evaluate(2.0), 0.8, 1e-15);
  EXPECT_EQ(f.Evaluate(1.0), 0.6);
  EXPECT_EQ(f.Evaluate(-5.0), 0.2); // clamped at the ends
  EXPECT_EQ(f.Evaluate(7.0), 1.0);
  EXPECT_EQ(f.Evaluate(std::nan("")), 0.0);
}

// ------------------------------------------------------------------------------------------
// BuildModes

TEST(BuildModes, TotalDurationTimingClosedForm)
{
  const ScaleMapping mapping = DefaultMapping();
  const double entry = 2.0, exit = 12.0, T = 5.0;
  const std::vector<double> starts = { 2.0, 3.5, 7.25, 11.0 };
  const auto areas = Chain(starts, { 60, 62, 64, 65 }, exit);
  TimeMapping time;
  time.mode = TimeMapping::TotalDuration;
  time.totalDuration = T;
  std::vector<Mode> modes;
  std::string error;
  ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, time, AmplitudeModel{}, modes, error)) << error;
  ASSERT_EQ(modes.size(), starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i)
  {
    // t_i = (D_i - entry) / (exit - entry) * T; dur_i = t_{i+1} - t_i, the last to T.
    // Tolerance: a few roundings of O(1) numbers.
    const double onset = (starts[i] - entry) / (exit - entry) * T;
    const double nextOnset = i + 1 < starts.size() ? (starts[i + 1] - entry) / (exit - entry) * T : T;
    EXPECT_NEAR(modes[i].onset, onset, 1e-14) << i;
    EXPECT_NEAR(modes[i].duration, nextOnset - onset, 1e-14) << i;
    EXPECT_EQ(modes[i].distance, starts[i]);
    EXPECT_NEAR(modes[i].length, areas[i].end - areas[i].start, 1e-15);
    EXPECT_EQ(modes[i].key, areas[i].key);
    EXPECT_EQ(modes[i].frequency, areas[i].frequency);
  }
  // Hand values: onsets 0, 0.75, 2.625, 4.5; the durations sum to T.
  EXPECT_NEAR(modes[1].onset, 0.75, 1e-15);
  EXPECT_NEAR(modes[2].onset, 2.625, 1e-15);
  EXPECT_NEAR(modes[3].duration, 0.5, 1e-15);
}

TEST(BuildModes, ScanSpeedTimingClosedForm)
{
  const ScaleMapping mapping = DefaultMapping();
  const double entry = -1.0, exit = 3.0, speed = 4.0;
  const std::vector<double> starts = { -1.0, 0.0, 1.0, 2.5 };
  const auto areas = Chain(starts, { 60, 64, 67, 72 }, exit);
  TimeMapping time;
  time.mode = TimeMapping::ScanSpeed;
  time.speed = speed;
  std::vector<Mode> modes;
  std::string error;
  ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, time, AmplitudeModel{}, modes, error)) << error;
  ASSERT_EQ(modes.size(), 4u);
  // t_i = (D_i - entry) / speed: 0, 0.25, 0.5, 0.875; the last lasts (exit - D_3)/speed.
  // All exact binary fractions: the tolerance is just a rounding.
  const double onsets[] = { 0.0, 0.25, 0.5, 0.875 };
  const double durations[] = { 0.25, 0.25, 0.375, 0.125 };
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_NEAR(modes[i].onset, onsets[i], 1e-15) << i;
    EXPECT_NEAR(modes[i].duration, durations[i], 1e-15) << i;
  }
}

TEST(BuildModes, AbsorptionAmplitudes)
{
  const ScaleMapping mapping = DefaultMapping();
  const double entry = 0.5, exit = 10.0;
  const std::vector<double> starts = { 0.5, 1.0, 4.0, 9.0 };
  const auto areas = Chain(starts, { 60, 62, 64, 65 }, exit);
  AmplitudeModel amp;
  amp.mode = AmplitudeModel::Absorption;
  amp.initialAmplitude = 0.8;
  amp.absorption = 0.3;
  std::vector<Mode> modes;
  std::string error;
  ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, TimeMapping{}, amp, modes, error)) << error;
  for (std::size_t i = 0; i < starts.size(); ++i)
  {
    // A_i = A_ini exp(-m (D_i - entry)); one exp and two products: 4 ulp relative.
    const double expected = 0.8 * std::exp(-0.3 * (starts[i] - entry));
    EXPECT_NEAR(modes[i].amplitude, expected, 4e-16 * expected) << i;
  }
  EXPECT_EQ(modes[0].amplitude, 0.8); // at the entry point nothing is absorbed yet

  // m * D around 71: exp gives ~1.5e-31, below the 1e-30 flush: exactly 0.
  amp.absorption = 71.0 / 3.5;
  ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, TimeMapping{}, amp, modes, error)) << error;
  EXPECT_GT(modes[1].amplitude, 0.0);
  EXPECT_EQ(modes[2].amplitude, 0.0);
  EXPECT_EQ(modes[3].amplitude, 0.0);

  // An absurd m: m * D overflows to +inf; amplitudes are exactly 0, not NaN.
  amp.absorption = 1e308;
  ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, TimeMapping{}, amp, modes, error)) << error;
  EXPECT_EQ(modes[0].amplitude, 0.8);
  for (std::size_t i = 1; i < modes.size(); ++i)
  {
    EXPECT_EQ(modes[i].amplitude, 0.0) << i;
    EXPECT_EQ(std::fpclassify(modes[i].amplitude), FP_ZERO);
  }
}

// Issue 17: the paper's A_i = A_ini exp(-m D_i) with D_i from the ray's start point, on a ray
// that starts outside the data (entry 2.5 from Point1): even the first mode is absorbed.
TEST(BuildModes, AbsorptionFromTheRayStart)
{
  const ScaleMapping mapping = DefaultMapping();
  const double entry = 2.5, exit = 10.0;
  const std::vector<double> starts = { 2.5, 3.0, 6.0, 9.5 };
  const auto areas = Chain(starts, { 60, 62, 64, 65 }, exit);
  AmplitudeModel amp;
  amp.initialAmplitude = 0.8;
  amp.absorption = 0.3;
  amp.origin = AmplitudeModel::RayStart;
  std::vector<Mode> modes;
  std::string error;
  ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, TimeMapping{}, amp, modes, error)) << error;
  for (std::size_t i = 0; i < starts.size(); ++i)
  {
    const double expected = 0.8 * std::exp(-0.3 * starts[i]); // D_i from Point1
    EXPECT_NEAR(modes[i].amplitude, expected, 4e-16 * expected) << i;
  }
  EXPECT_LT(modes[0].amplitude, 0.8 * 0.48); // exp(-0.75) = 0.47: absorbed before the data
  // Data Entry on the same ray: the first mode is not absorbed, the others by D_i - entry.
  amp.origin = AmplitudeModel::DataEntry;
  ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, TimeMapping{}, amp, modes, error)) << error;
  EXPECT_EQ(modes[0].amplitude, 0.8);
  EXPECT_NEAR(modes[2].amplitude, 0.8 * std::exp(-0.3 * (6.0 - entry)), 1e-15);
  amp.origin = static_cast<AmplitudeModel::Origin>(7); // valid: the enum is based on int
  EXPECT_FALSE(BuildModes(areas, mapping, entry, exit, TimeMapping{}, amp, modes, error));
  EXPECT_NE(error.find("absorption origin"), std::string::npos) << error;
}

// Issue 27: what absorption takes from the least absorbed sounding mode, for the filter's
// warning. Against the closed form: D is that mode's start from Point1 (Ray Start) or from the
// entry (Data Entry), the level -20 log10(e) m D dB, and "flushed" when A_ini exp(-m D) is
// below BuildModes' 1e-30 floor, i.e. every amplitude BuildModes made is exactly 0.
TEST(BuildModes, LeastAbsorptionIsTheFirstSoundingModesClosedForm)
{
  const ScaleMapping mapping = DefaultMapping();
  const double entry = 1e6, exit = 1e6 + 20.0;
  // A Silent area first: the least absorbed sounding mode is the second, at 1e6 + 4.
  const auto areas = Chain({ entry, entry + 4.0, entry + 9.0 }, { SilentKey, 62, 64 }, exit);
  AmplitudeModel amp;
  amp.absorption = 0.05;
  amp.origin = AmplitudeModel::RayStart;
  std::vector<Mode> modes;
  std::string error;
  ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, TimeMapping{}, amp, modes, error)) << error;
  AbsorptionLoss loss;
  ASSERT_TRUE(LeastAbsorption(modes, entry, amp, loss));
  EXPECT_EQ(loss.distance, entry + 4.0);
  const double decibels = -20.0 * std::log10(std::exp(1.0)) * 0.05 * (entry + 4.0);
  EXPECT_NEAR(loss.decibels, decibels, 1e-12 * std::abs(decibels)); // -434296 dB
  EXPECT_TRUE(loss.flushed);
  for (const Mode& m : modes)
    EXPECT_EQ(m.amplitude, 0.0) << "flushed: BuildModes made every amplitude 0";

  amp.origin = AmplitudeModel::DataEntry;
  ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, TimeMapping{}, amp, modes, error)) << error;
  ASSERT_TRUE(LeastAbsorption(modes, entry, amp, loss));
  EXPECT_EQ(loss.distance, 4.0);
  EXPECT_NEAR(loss.decibels, 20.0 * std::log10(std::exp(-0.2)), 1e-12); // -1.74 dB
  EXPECT_FALSE(loss.flushed);
  EXPECT_NEAR(modes[1].amplitude, std::exp(-0.2), 1e-15);

  // m D just past ln(1e30) = 69.08: flushed; just before: not (A_ini 1).
  amp.origin = AmplitudeModel::RayStart;
  amp.absorption = 69.1 / (entry + 4.0);
  ASSERT_TRUE(LeastAbsorption(modes, entry, amp, loss));
  EXPECT_TRUE(loss.flushed);
  amp.absorption = 69.0 / (entry + 4.0);
  ASSERT_TRUE(LeastAbsorption(modes, entry, amp, loss));
  EXPECT_FALSE(loss.flushed);
  // An A_ini below the floor is not absorption's doing; no sounding mode, or Compositing:
  // nothing to say.
  amp.initialAmplitude = 1e-31;
  ASSERT_TRUE(LeastAbsorption(modes, entry, amp, loss));
  EXPECT_FALSE(loss.flushed);
  EXPECT_FALSE(LeastAbsorption({ modes[0] }, entry, amp, loss)) << "a Silent mode alone";
  amp.mode = AmplitudeModel::Compositing;
  EXPECT_FALSE(LeastAbsorption(modes, entry, amp, loss));
}

TEST(BuildModes, CompositingThreeAreasByHand)
{
  // 7 degrees (C major, one octave) over [0, 7]: degree n covers [n, n + 1), centre n + 0.5.
  MappingParameters mp;
  mp.octaves = 1;
  mp.rangeMin = 0.0;
  mp.rangeMax = 7.0;
  ScaleMapping mapping;
  std::string error;
  ASSERT_TRUE(mapping.Configure(mp, error)) << error;
  AmplitudeModel amp;
  amp.mode = AmplitudeModel::Compositing;
  amp.initialAmplitude = 0.8;
  amp.opacity.x = { 0.0, 7.0 };
  amp.opacity.alpha = { 0.0, 0.7 }; // alpha(v) = v / 10
  amp.opacity.unitDistance = 0.5;
  // Degrees 2, 5, 0 (alphas 0.25, 0.55, 0.05) over lengths 1, 0.25, 1.5 = 2, 0.5, 3 units,
  // with a silent area in between (transparent, keeps its slot).
  std::vector<ModalArea> areas = { Area(0.0, 1.0, mapping.Keys()[2], 2),
    Area(1.0, 1.25, mapping.Keys()[5], 5), Area(1.25, 2.0, SilentKey),
    Area(2.0, 3.5, mapping.Keys()[0], 0) };
  std::vector<Mode> modes;
  ASSERT_TRUE(BuildModes(areas, mapping, 0.0, 3.5, TimeMapping{}, amp, modes, error)) << error;
  ASSERT_EQ(modes.size(), 4u);
  // By hand:  a1 = 1 - 0.75^2 = 0.4375,              A1 = 0.8 * 0.4375
  //           a2 = 1 - 0.45^0.5,                      A2 = 0.8 * a2 * 0.5625
  //           (1 - accumulated) = 0.5625 * sqrt(0.45)
  //           a3 = 1 - 0.95^3 = 0.142625,             A3 = 0.8 * 0.142625 * 0.5625 * sqrt(0.45)
  const double s045 = 0.67082039324993690892; // sqrt(0.45)
  const double a1 = 0.8 * 0.4375;
  const double a2 = 0.8 * (1.0 - s045) * 0.5625;
  const double a3 = 0.8 * 0.142625 * 0.5625 * s045;
  // pow/expm1/log1p and a few products: 1e-15 relative is a handful of roundings.
  EXPECT_NEAR(modes[0].amplitude, a1, 1e-15);
  EXPECT_NEAR(modes[1].amplitude, a2, 1e-15);
  EXPECT_EQ(modes[2].amplitude, 0.0);
  EXPECT_NEAR(modes[3].amplitude, a3, 1e-15);
  EXPECT_NEAR(modes[3].amplitude, 0.04305409136427255, 1e-15); // the same, evaluated apart
}

TEST(BuildModes, SilentAreasKeepTheirSlots)
{
  const ScaleMapping mapping = DefaultMapping();
  const auto areas = Chain({ 0.0, 1.0, 3.0, 4.0 }, { 60, SilentKey, 64, SilentKey }, 5.0);
  TimeMapping time;
  time.mode = TimeMapping::TotalDuration;
  time.totalDuration = 10.0;
  std::vector<Mode> modes;
  std::string error;
  ASSERT_TRUE(BuildModes(areas, mapping, 0.0, 5.0, time, AmplitudeModel{}, modes, error)) << error;
  ASSERT_EQ(modes.size(), 4u);
  // 2 s per world unit: slots [0, 2), [2, 6), [6, 8), [8, 10) whatever is silent.
  const double onsets[] = { 0.0, 2.0, 6.0, 8.0 };
  const double durations[] = { 2.0, 4.0, 2.0, 2.0 };
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_NEAR(modes[i].onset, onsets[i], 1e-14) << i;
    EXPECT_NEAR(modes[i].duration, durations[i], 1e-14) << i;
  }
  EXPECT_EQ(modes[1].key, SilentKey);
  EXPECT_EQ(modes[1].amplitude, 0.0);
  EXPECT_EQ(modes[1].frequency, 0.0);
  EXPECT_EQ(modes[3].amplitude, 0.0);
  EXPECT_EQ(modes[2].amplitude, 1.0); // m = 0 by default: no absorption
}

TEST(BuildModes, InvalidInputsGiveErrors)
{
  const ScaleMapping mapping = DefaultMapping();
  const auto areas = Chain({ 0.0, 1.0 }, { 60, 62 }, 2.0);
  std::vector<Mode> modes;
  std::string error;
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();

  auto fails = [&](const std::vector<ModalArea>& a, double entry, double exit, const TimeMapping& t,
                 const AmplitudeModel& m, const char* word)
  {
    error.clear();
    const bool ok = BuildModes(a, mapping, entry, exit, t, m, modes, error);
    EXPECT_FALSE(ok) << word;
    EXPECT_NE(error.find(word), std::string::npos) << "message: " << error;
  };
  TimeMapping speed;
  speed.mode = TimeMapping::ScanSpeed;
  for (double v : { 0.0, -1.0, nan, inf })
  {
    speed.speed = v;
    fails(areas, 0.0, 2.0, speed, AmplitudeModel{}, "scan speed");
  }
  TimeMapping total;
  total.mode = TimeMapping::TotalDuration;
  for (double v : { 0.0, -3.0, nan, inf })
  {
    total.totalDuration = v;
    fails(areas, 0.0, 2.0, total, AmplitudeModel{}, "total duration");
  }
  fails(areas, 0.0, 0.0, TimeMapping{}, AmplitudeModel{}, "greater than the entry");
  fails(areas, 2.0, 0.0, TimeMapping{}, AmplitudeModel{}, "greater than the entry");
  fails(areas, nan, 2.0, TimeMapping{}, AmplitudeModel{}, "finite");
  AmplitudeModel m;
  m.absorption = -0.1;
  fails(areas, 0.0, 2.0, TimeMapping{}, m, "absorption");
  m.absorption = nan;
  fails(areas, 0.0, 2.0, TimeMapping{}, m, "absorption");
  m = AmplitudeModel{};
  m.initialAmplitude = nan;
  fails(areas, 0.0, 2.0, TimeMapping{}, m, "initial amplitude");
  m = AmplitudeModel{};
  m.mode = AmplitudeModel::Compositing;
  m.opacity.x = { 1.0, 0.0 };
  m.opacity.alpha = { 0.1, 0.2 };
  fails(areas, 0.0, 2.0, TimeMapping{}, m, "sorted");
  m.opacity.x = { 0.0, 1.0 };
  m.opacity.alpha = { 0.1, 1.5 };
  fails(areas, 0.0, 2.0, TimeMapping{}, m, "alpha");
  m.opacity.alpha = { 0.1 };
  fails(areas, 0.0, 2.0, TimeMapping{}, m, "pair up");
  m.opacity.alpha = { 0.1, 0.2 };
  m.opacity.unitDistance = 0.0;
  fails(areas, 0.0, 2.0, TimeMapping{}, m, "unit distance");
  // Areas out of order or outside [entry, exit].
  fails({ Area(1.0, 2.0, 60), Area(0.0, 1.0, 62) }, 0.0, 2.0, TimeMapping{}, AmplitudeModel{}, "sorted");
  fails(areas, 0.5, 2.0, TimeMapping{}, AmplitudeModel{}, "outside");
  fails({ Area(0.0, nan, 60) }, 0.0, 2.0, TimeMapping{}, AmplitudeModel{}, "non-finite");
  // A valid call clears the error.
  EXPECT_TRUE(BuildModes(areas, mapping, 0.0, 2.0, TimeMapping{}, AmplitudeModel{}, modes, error));
  EXPECT_TRUE(error.empty());
}

// ------------------------------------------------------------------------------------------
// Synthesize

namespace
{
// Modes that never overlap: a mode decays to 0.1 at the next onset but its life ends at the
// tail level 0.2, i.e. after ln(0.2)/ln(0.1) = 0.699 of its slot, followed by silence.
SynthParameters Separated()
{
  SynthParameters p;
  p.envelope = SynthParameters::NonOverlapping;
  p.decayLevel = 0.1;
  p.tailLevel = 0.2;
  return p;
}
}

TEST(Synthesize, PitchWithinOneCentAndOnsetsToTheSample)
{
  // Through the whole pipeline: areas -> modes -> audio. The starts are chosen so that the
  // onsets fall between samples (t * fs is not an integer).
  const ScaleMapping mapping = DefaultMapping();
  const int keys[] = { 48, 60, 69, 84, 100 };
  const double fs = 48000.0;
  std::vector<double> starts;
  for (int i = 0; i < 5; ++i)
  {
    starts.push_back(0.3 + 0.4 * i + 1.234567e-5 * (i + 1));
  }
  std::vector<ModalArea> areas = Chain(starts, { 48, 60, 69, 84, 100 }, 2.3);
  TimeMapping time;
  time.mode = TimeMapping::TotalDuration;
  time.totalDuration = 2.0; // 1 s per world unit
  std::vector<Mode> modes;
  std::string error;
  ASSERT_TRUE(BuildModes(areas, mapping, 0.3, 2.3, time, AmplitudeModel{}, modes, error)) << error;

  SynthParameters p = Separated();
  p.sampleRate = fs;
  SynthReport report;
  const auto x = Render(modes, 2.0, p, &report);
  ExpectSane(x, p.peakLevel);
  // Amplitude-1 modes exceed the 0.891 peak level: Limit scales the peak down to it.
  EXPECT_NEAR(report.gain * report.peakBeforeNormalization, p.peakLevel, 1e-12);
  double worstCents = 0.0;
  std::int64_t worstOnset = 0;
  for (int i = 0; i < 5; ++i)
  {
    const double f = KeyToFrequency(keys[i]);
    const std::int64_t expectedOnset = OnsetSample(modes[i].onset, fs);
    ASSERT_NE(std::fmod(modes[i].onset * fs, 1.0), 0.0) << "onset meant to fall between samples";
    // Onset: the first non-zero sample after the silence that precedes the mode (the previous
    // mode ended 0.1 s earlier). The sample at ceil(t_i fs) has phase 2 pi f (n/fs - t_i) > 0
    // and a non-zero attack gain, so it must be exactly that sample.
    std::int64_t detected = -1;
    const std::int64_t from = expectedOnset - static_cast<std::int64_t>(0.05 * fs);
    for (std::int64_t n = std::max<std::int64_t>(from, 0); n < static_cast<std::int64_t>(x.size()); ++n)
    {
      if (x[n] != 0.0f)
      {
        detected = n;
        break;
      }
    }
    if (i > 0)
    {
      EXPECT_EQ(MaxAbs(x, static_cast<std::size_t>(from), static_cast<std::size_t>(expectedOnset)), 0.0);
    }
    EXPECT_LE(std::llabs(detected - expectedOnset), 1) << "key " << keys[i];
    EXPECT_EQ(detected, expectedOnset) << "key " << keys[i];
    worstOnset = std::max<std::int64_t>(worstOnset, std::llabs(detected - expectedOnset));

    // Pitch from the mode's own segment: after the 5 ms attack, before the release, 0.25 s.
    const std::size_t b = static_cast<std::size_t>(expectedOnset + 0.01 * fs);
    const std::size_t e = static_cast<std::size_t>(expectedOnset + 0.26 * fs);
    const double measured = EstimateFrequency(x, b, e, fs);
    const double cents = 1200.0 * std::log2(measured / f);
    // 1 cent is the brief's bound; the estimator itself is far finer (leakage of the image at
    // -f through Hann sidelobes, ~1e-4 cent), so any real pitch error would show.
    EXPECT_LT(std::fabs(cents), 1.0) << "key " << keys[i] << ": " << measured << " Hz vs " << f;
    worstCents = std::max(worstCents, std::fabs(cents));
  }
  std::printf("[ measured ] worst pitch error %.3g cent, worst onset error %lld samples\n", worstCents,
    static_cast<long long>(worstOnset));
}

TEST(Synthesize, EnvelopesFollowTheirFormulas)
{
  // One mode, checked sample by sample in its steady part (after the attack, before the
  // release) against A exp(-k tau) sin(2 pi f tau), tau = n/fs - t_i. Gain is 1 (Limit with a
  // quiet signal), so the only difference is the float rounding: 2^-24 relative, plus 1e-12.
  const double fs = 44100.0, f = 523.25, onset = 0.0123, dur = 0.5, A = 0.3;
  for (auto envelope : { SynthParameters::ExponentialInTime, SynthParameters::NonOverlapping })
  {
    SynthParameters p;
    p.sampleRate = fs;
    p.envelope = envelope;
    p.decayLevel = 0.01;
    SynthReport report;
    const auto x = Render({ MakeMode(onset, dur, f, A) }, 1.0, p, &report);
    EXPECT_EQ(report.gain, 1.0);
    const double k = envelope == SynthParameters::ExponentialInTime ? dur : -std::log(0.01) / dur;
    double worst = 0.0;
    for (std::int64_t n = OnsetSample(onset + 0.006, fs); n < OnsetSample(onset + 0.45, fs); ++n)
    {
      const double tau = n / fs - onset;
      const double expected = A * std::exp(-k * tau) * std::sin(2.0 * Pi * f * tau);
      const double err = std::fabs(x[n] - expected);
      worst = std::max(worst, err / (std::ldexp(std::fabs(expected), -24) + 1e-12));
    }
    EXPECT_LE(worst, 1.0) << "envelope " << envelope;
  }
}

// Issue 17: the Paper envelope is the paper's env_i = exp(dur_i (D_i - d)), with dur_i = D_k - D_i
// and d in world units along the ray, at any scan speed: d = entry + v t for the sample time t.
// Modes overlap under it (a mode still sounds at the next onset), so each sample is compared
// with the sum of every started mode, A_i sin(2 pi f_i (t - t_i)) exp(dur_i (D_i - d)), with no
// attack, release or tail cut. The envelope itself is checked against that formula to 1e-9;
// the samples to their float rounding (2^-24 of the sum of |terms|, plus 1e-12).
TEST(Synthesize, PaperEnvelopeIsTheDistanceFormulaAtEveryScanSpeed)
{
  const ScaleMapping mapping = DefaultMapping();
  const double entry = 1.0, exit = 4.0, fs = 8000.0;
  const std::vector<double> starts = { 1.0, 1.7, 2.2, 3.1 };
  const auto areas = Chain(starts, { 60, 64, 67, 72 }, exit);
  AmplitudeModel amp;
  amp.initialAmplitude = 0.2;
  double paperVsTimeAtSpeed4 = 0.0;
  for (double speed : { 0.5, 1.0, 4.0 })
  {
    TimeMapping time;
    time.mode = TimeMapping::ScanSpeed;
    time.speed = speed;
    std::vector<Mode> modes;
    std::string error;
    ASSERT_TRUE(BuildModes(areas, mapping, entry, exit, time, amp, modes, error)) << error;
    for (std::size_t i = 0; i < modes.size(); ++i)
    {
      const double next = i + 1 < starts.size() ? starts[i + 1] : exit;
      EXPECT_NEAR(modes[i].durationDistance, next - starts[i], 1e-15) << i; // dur_i = D_k - D_i
      EXPECT_EQ(modes[i].distancePerSecond, speed);
    }
    SynthParameters p;
    p.sampleRate = fs;
    p.envelope = SynthParameters::Paper;
    p.attack = 0.0;
    p.release = 0.0;
    p.tailLevel = 0.0;
    const double total = (exit - entry) / speed;
    SynthReport report;
    const auto x = Render(modes, total, p, &report);
    ASSERT_EQ(report.gain, 1.0);
    p.envelope = SynthParameters::ExponentialInTime;
    const auto inTime = Render(modes, total, p);
    double worst = 0.0, worstEnvelope = 0.0, timeDiff = 0.0;
    for (std::size_t n = 0; n < x.size(); ++n)
    {
      const double t = n / fs;
      const double d = entry + speed * t; // where the ray is at time t
      double expected = 0.0, magnitude = 0.0;
      for (std::size_t i = 0; i < modes.size(); ++i)
      {
        if (static_cast<std::int64_t>(n) < OnsetSample(modes[i].onset, fs))
        {
          continue;
        }
        const double dur = (i + 1 < starts.size() ? starts[i + 1] : exit) - starts[i];
        const double paper = std::exp(dur * (starts[i] - d)); // the paper's envelope
        const double tau = t - modes[i].onset;
        // What the synthesiser uses per mode, exp(-durationDistance * v * tau): the same number.
        const double used = std::exp(-modes[i].durationDistance * modes[i].distancePerSecond * tau);
        worstEnvelope = std::max(worstEnvelope, std::fabs(used - paper) / paper);
        const double term = modes[i].amplitude * std::sin(2.0 * Pi * modes[i].frequency * tau) * paper;
        expected += term;
        magnitude += std::fabs(term);
      }
      worst = std::max(worst, std::fabs(x[n] - expected) / (std::ldexp(magnitude, -24) + 1e-12));
      timeDiff = std::max(timeDiff, std::fabs(static_cast<double>(inTime[n]) - x[n]));
    }
    EXPECT_LE(worstEnvelope, 1e-9) << "speed " << speed;
    EXPECT_LE(worst, 2.0) << "speed " << speed;
    if (speed == 1.0)
    {
      EXPECT_LE(timeDiff, 1e-6) << "at 1 world unit per second the two envelopes agree";
    }
    if (speed == 4.0)
    {
      paperVsTimeAtSpeed4 = timeDiff;
    }
  }
  // Negative control: the envelope in seconds is audibly different at speed 4 (16x the exponent).
  EXPECT_GT(paperVsTimeAtSpeed4, 0.05);
}

// The filters' warning about modes the synthesiser leaves out: only modes that would sound
// count, and a silent result says so.
TEST(Synthesize, NyquistCountAndMessage)
{
  std::vector<Mode> modes = { MakeMode(0.0, 0.1, 440.0, 0.5), MakeMode(0.1, 0.1, 600.0, 0.5),
    MakeMode(0.2, 0.1, 900.0, 0.5), MakeMode(0.3, 0.0, 900.0, 0.5),
    MakeMode(0.4, 0.1, 900.0, 0.0), MakeMode(0.5, 0.1, 900.0, 0.5, SilentKey) };
  NyquistCount count;
  CountAboveNyquist(modes, 1000.0, count); // Nyquist 500 Hz
  EXPECT_EQ(count.sounding, 3u);           // no duration, no amplitude, silent key: not counted
  EXPECT_EQ(count.above, 2u);
  EXPECT_EQ(NyquistMessage(count, 1000.0),
    "2 of 3 modes are at or above the Nyquist frequency (500 Hz at SampleRate 1000) and are left out");
  NyquistCount all;
  CountAboveNyquist({ modes[1] }, 1000.0, all);
  CountAboveNyquist({ modes[2] }, 1000.0, all); // counts add up over sounds
  EXPECT_EQ(NyquistMessage(all, 1000.0).substr(0, 8), "2 of 2 m");
  EXPECT_NE(NyquistMessage(all, 1000.0).find("; the audio is silent"), std::string::npos);
  EXPECT_EQ(NyquistMessage(NyquistCount{ 3, 0 }, 1000.0), "");
}

TEST(Synthesize, AttackAndReleaseRampsAvoidClicks)
{
  const double fs = 48000.0;
  const double freqs[] = { 262.0, 330.0, 392.0, 523.0, 659.0 };
  const double A = 0.5, dur = 0.2;
  std::vector<Mode> modes;
  for (int i = 0; i < 5; ++i)
  {
    modes.push_back(MakeMode(0.05 + dur * i + 1.1e-5 * i, dur, freqs[i], A));
  }
  SynthParameters p = Separated();
  p.tailLevel = 0.5; // a hard cut would jump by up to A * 0.5
  p.sampleRate = fs;
  const double k = -std::log(p.decayLevel) / dur;
  const double life = std::log(p.tailLevel) / std::log(p.decayLevel) * dur; // 0.0602 s

  // x = A g(t) sin(w tau) with g = att * rel * env <= 1: |x'| <= A sqrt(w^2 + g'^2), and
  // |g'| <= pi / (2 T) + k for a raised cosine of length T (ramps do not overlap here). By the
  // mean value theorem a sample step is at most max|x'| / fs; plus two float roundings.
  auto bound = [&](double f, double ramp)
  {
    const double w = 2.0 * Pi * f;
    const double gp = (ramp > 0.0 ? Pi / (2.0 * ramp) : 0.0) + k;
    return A * std::sqrt(w * w + gp * gp) / fs + 2.0 * std::ldexp(A, -24);
  };

  const auto x = Render(modes, 1.1, p);
  ExpectSane(x, p.peakLevel);
  double worstRatio = 0.0; // step relative to the pure-sine bound A w / fs
  for (int i = 0; i < 5; ++i)
  {
    const std::size_t n0 = static_cast<std::size_t>(OnsetSample(modes[i].onset, fs));
    const std::size_t n1 = static_cast<std::size_t>((modes[i].onset + life) * fs);
    const std::size_t ramp = static_cast<std::size_t>(0.006 * fs);
    const double onsetStep = MaxStep(x, n0 - 2, n0 + ramp);
    const double endStep = MaxStep(x, n1 - ramp, n1 + 3);
    EXPECT_LE(onsetStep, bound(freqs[i], 0.005)) << i;
    EXPECT_LE(endStep, bound(freqs[i], 0.005)) << i;
    EXPECT_LE(MaxStep(x, n0 - 2, n1 + 3), bound(freqs[i], 0.005)) << i;
    // Every rendered sample has n < (t_i + life) fs, so n1 + 1 is past the mode's end.
    EXPECT_EQ(MaxAbs(x, n1 + 1, n1 + 200), 0.0) << "silent after its life";
    worstRatio = std::max(worstRatio, std::max(onsetStep, endStep) / (A * 2.0 * Pi * freqs[i] / fs));
  }
  std::printf("[ measured ] worst step at onsets/ends: %.4f x the smooth-sine bound A*2*pi*f/fs\n",
    worstRatio);

  // Negative control: no ramps. A phase-0 onset still has no jump, but the hard cut at the
  // tail level leaves a step of A * 0.5 * |sin(phase)| at the end of each mode.
  p.attack = 0.0;
  p.release = 0.0;
  const auto y = Render(modes, 1.1, p);
  double worstCut = 0.0;
  for (int i = 0; i < 5; ++i)
  {
    const std::size_t n0 = static_cast<std::size_t>(OnsetSample(modes[i].onset, fs));
    const std::size_t n1 = static_cast<std::size_t>((modes[i].onset + life) * fs);
    EXPECT_LE(MaxStep(y, n0 - 2, n0 + 50), bound(freqs[i], 0.0)) << i;
    worstCut = std::max(worstCut, MaxStep(y, n1 - 50, n1 + 3) / bound(freqs[i], 0.0));
  }
  std::printf("[ measured ] negative control: hard cut step %.2f x the smooth bound\n", worstCut);
  EXPECT_GT(worstCut, 3.0);
}

TEST(Synthesize, NoClippingAndPeakNormalisation)
{
  // 300 loud modes that all overlap (Paper envelope with dur 0.01: k = 0.01 /s, no decay).
  std::vector<Mode> modes;
  for (int i = 0; i < 300; ++i)
  {
    modes.push_back(MakeMode(0.01 * i, 0.01, KeyToFrequency(40 + i % 60), 1.0));
  }
  SynthParameters p;
  p.envelope = SynthParameters::ExponentialInTime;
  p.normalization = SynthParameters::Limit;
  SynthReport report;
  auto x = Render(modes, 4.0, p, &report);
  ExpectSane(x, p.peakLevel);
  EXPECT_GT(report.peakBeforeNormalization, 10.0);
  EXPECT_LE(MaxAbs(x), p.peakLevel);
  // Limit scaled the peak down to peakLevel: float rounding of ~0.9 is 6e-8; 1e-6 is ample.
  EXPECT_NEAR(MaxAbs(x), p.peakLevel, 1e-6);
  EXPECT_NEAR(report.gain * report.peakBeforeNormalization, p.peakLevel, 1e-12);
  EXPECT_GE(report.maxAliveModes, 299);

  // Peak normalisation of a quiet single mode: raised to peakLevel.
  p.normalization = SynthParameters::Peak;
  p.peakLevel = 0.5;
  x = Render({ MakeMode(0.1, 0.5, 440.0, 1e-3) }, 1.0, p, &report);
  ExpectSane(x, p.peakLevel);
  EXPECT_NEAR(MaxAbs(x), 0.5, 1e-6);
  EXPECT_GT(report.gain, 400.0);
  EXPECT_NEAR(report.gain * report.peakBeforeNormalization, 0.5, 1e-12);
  // The same in Limit: left alone (gain exactly 1), peak about 1e-3.
  p.normalization = SynthParameters::Limit;
  x = Render({ MakeMode(0.1, 0.5, 440.0, 1e-3) }, 1.0, p, &report);
  EXPECT_EQ(report.gain, 1.0);
  EXPECT_NEAR(MaxAbs(x), 1e-3, 1e-5); // the envelope has barely decayed at the first peak
}

TEST(Synthesize, OrderOfModesDoesNotMatter)
{
  std::vector<Mode> modes;
  for (int i = 0; i < 40; ++i)
  {
    modes.push_back(MakeMode(0.05 * i, 0.05, KeyToFrequency(50 + i), 0.2 + 0.01 * i));
  }
  const auto sorted = Render(modes, 2.1, SynthParameters{});
  std::reverse(modes.begin(), modes.end());
  const auto reversed = Render(modes, 2.1, SynthParameters{});
  ASSERT_EQ(sorted.size(), reversed.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < sorted.size(); ++i)
  {
    worst = std::max(worst, std::fabs(static_cast<double>(sorted[i]) - reversed[i]));
  }
  EXPECT_LE(worst, 1e-7); // only the summation order may differ: a float rounding at most
}

TEST(Synthesize, AMillionShortModes)
{
  // 10^6 modes of 100 us over 100 s (4.8 samples each), NonOverlapping: each lives 4/3 of its
  // slot, so at most 2 modes (3 with sample rounding) sound at once.
  const std::size_t count = 1000000;
  const double dur = 100.0 / count;
  std::vector<Mode> modes(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    modes[i] = MakeMode(dur * i, dur, KeyToFrequency(48 + static_cast<int>(i % 40)), 1.0);
  }
  SynthParameters p;
  SynthReport report;
  const auto x = Render(modes, 100.0, p, &report);
  EXPECT_EQ(x.size(), 4800000u);
  ExpectSane(x, p.peakLevel);
  // A 100 us mode covers at most 0.13 cycle (1.3 kHz) under its ramps, so it never gets near
  // full level; it must still sound.
  EXPECT_GT(MaxAbs(x), 1e-3);
  EXPECT_GE(report.maxAliveModes, 2);
  EXPECT_LE(report.maxAliveModes, 3);
  std::printf("[ measured ] 1e6 modes: maxAliveModes %lld\n", static_cast<long long>(report.maxAliveModes));
}

TEST(Synthesize, DurationLimits)
{
  SynthParameters p;
  std::vector<float> x;
  SynthReport report;
  std::string error;
  // One hour at 48 kHz needs 172800000 samples, more than the default 20 minutes.
  EXPECT_FALSE(Synthesize({ MakeMode(0.0, 3600.0, 440.0, 1.0) }, 3600.0, p, x, report, error));
  EXPECT_NE(error.find("172800000 samples"), std::string::npos) << error;
  EXPECT_NE(error.find("3600 s at 48000 Hz"), std::string::npos) << error;
  EXPECT_NE(error.find("limit 57600000"), std::string::npos) << error;
  EXPECT_NE(error.find("shorten the scan or raise the limit"), std::string::npos) << error;
  EXPECT_EQ(x.capacity(), 0u) << "nothing of that size was allocated";

  // A 1 ms scan: 48 samples, sound in them, nothing wrong.
  const ScaleMapping mapping = DefaultMapping();
  TimeMapping time;
  time.totalDuration = 0.001;
  std::vector<Mode> modes;
  ASSERT_TRUE(BuildModes(Chain({ 0.0, 0.5 }, { 60, 72 }, 1.0), mapping, 0.0, 1.0, time,
    AmplitudeModel{}, modes, error))
    << error;
  const auto y = Render(modes, 0.001, p, &report);
  EXPECT_EQ(y.size(), 48u);
  ExpectSane(y, p.peakLevel);
  EXPECT_GT(MaxAbs(y), 1e-3);
  EXPECT_LE(MaxAbs(y, 47), 0.05) << "faded out at the buffer's end"; // last sample of the release
}

TEST(Synthesize, InvalidParametersGiveErrors)
{
  std::vector<float> x;
  SynthReport report;
  std::string error;
  const std::vector<Mode> one = { MakeMode(0.0, 0.5, 440.0, 1.0) };
  const double nan = std::nan("");
  auto fails = [&](const std::vector<Mode>& modes, double total, const SynthParameters& p, const char* word)
  {
    error.clear();
    EXPECT_FALSE(Synthesize(modes, total, p, x, report, error)) << word;
    EXPECT_NE(error.find(word), std::string::npos) << "message: " << error;
    EXPECT_TRUE(x.empty());
  };
  SynthParameters p;
  for (double rate : { 0.0, -48000.0, nan, std::numeric_limits<double>::infinity() })
  {
    p.sampleRate = rate;
    fails(one, 1.0, p, "sample rate");
  }
  p = SynthParameters{};
  fails(one, 0.0, p, "duration");
  fails(one, -1.0, p, "duration");
  fails(one, nan, p, "duration");
  p.maxSamples = 0;
  fails(one, 1.0, p, "limit");
  p = SynthParameters{};
  p.decayLevel = 1.0;
  fails(one, 1.0, p, "decay level");
  p = SynthParameters{};
  p.peakLevel = 1.5;
  fails(one, 1.0, p, "peak level");
  p = SynthParameters{};
  p.attack = -1.0;
  fails(one, 1.0, p, "attack");
  p = SynthParameters{};
  fails({ MakeMode(nan, 0.5, 440.0, 1.0) }, 1.0, p, "onset");
  fails({ MakeMode(0.0, 0.5, -440.0, 1.0) }, 1.0, p, "frequency");
  fails({ MakeMode(0.0, 0.5, 440.0, nan) }, 1.0, p, "amplitude");
  fails({ MakeMode(0.0, -0.5, 440.0, 1.0) }, 1.0, p, "duration");
}

TEST(Synthesize, TotalAbsorptionGivesExactSilence)
{
  // m so high that every area after the (silent) first is absorbed completely.
  const ScaleMapping mapping = DefaultMapping();
  AmplitudeModel amp;
  amp.absorption = 1e300;
  std::vector<Mode> modes;
  std::string error;
  ASSERT_TRUE(BuildModes(Chain({ 0.0, 0.1, 0.4, 0.7 }, { SilentKey, 60, 64, 67 }, 1.0), mapping,
    0.0, 1.0, TimeMapping{}, amp, modes, error))
    << error;
  for (const Mode& m : modes)
  {
    EXPECT_EQ(m.amplitude, 0.0);
  }
  modes.push_back(MakeMode(0.2, 0.5, 440.0, 1e-35)); // below the 1e-30 flush: skipped too
  for (auto norm : { SynthParameters::Peak, SynthParameters::Limit })
  {
    SynthParameters p;
    p.normalization = norm;
    SynthReport report;
    const auto x = Render(modes, 1.0, p, &report);
    ASSERT_EQ(x.size(), 48000u);
    EXPECT_EQ(MaxAbs(x), 0.0);
    ExpectSane(x, p.peakLevel);
    EXPECT_EQ(report.peakBeforeNormalization, 0.0);
    EXPECT_EQ(report.gain, 1.0);
    EXPECT_EQ(report.maxAliveModes, 0);
  }
}

TEST(Synthesize, ZeroTailLevelStillEndsBeforeDenormals)
{
  // tailLevel 0: a fast-decaying mode would run its envelope through the denormals; it must
  // end once |A| env is 1e-30 of the loudest mode, k tau = ln(1e30) = 69 (here 10 ms).
  SynthParameters p;
  p.tailLevel = 0.0;
  p.normalization = SynthParameters::Peak;
  const double dur = 0.001, k = -std::log(p.decayLevel) / dur;
  SynthReport report;
  const auto x = Render({ MakeMode(0.0, dur, 1000.0, 1e-20) }, 1.0, p, &report);
  ExpectSane(x, p.peakLevel);
  const std::size_t end = static_cast<std::size_t>(std::ceil(std::log(1e30) / k * p.sampleRate)) + 1;
  EXPECT_GT(MaxAbs(x, 0, end), 0.5);
  EXPECT_EQ(MaxAbs(x, end), 0.0);
  EXPECT_EQ(report.maxAliveModes, 1);
}

TEST(Synthesize, OscillatorDriftAfterTenMillionSamples)
{
  // One mode living 10^7 samples; near n = 10^7 compare with a long double reference
  // A expl(-k tau) sinl(2 pi f tau), tau = n/fs - t_i (Paper envelope, k = dur = 0.01 /s, so
  // the envelope is 0.125 there). The onset falls between samples to exercise the fraction.
  // Two pitches: C6 and G9 (12.5 kHz, 2.6e6 cycles by then, where a plain double product
  // f/fs * n would already be off by ~2e-9 rad).
  const double fs = 48000.0, onset = 0.123456789, dur = 0.01, A = 0.5;
  const std::int64_t last = 10000000;
  const std::int64_t window = 1 << 19;
  for (int key : { 84, 127 })
  {
    const double f = KeyToFrequency(key);
    SynthParameters p;
    p.envelope = SynthParameters::ExponentialInTime;
    p.sampleRate = fs;
    SynthReport report;
    const auto x = Render({ MakeMode(onset, dur, f, A) }, (last + 1000) / fs, p, &report);
    ASSERT_GE(static_cast<std::int64_t>(x.size()), last);
    EXPECT_EQ(report.gain, 1.0);

    // The output is float (2^-24 relative), too coarse to see 1e-9 sample by sample, so the
    // drift is measured by a least-squares fit over the last 2^19 samples:
    //   x[n] = R(n) (alpha sin(phi(n)) + beta cos(phi(n))),  R, phi the long double reference.
    // A phase error e gives beta = sin(e), an amplitude error alpha^2 + beta^2 = (1 + a)^2.
    // Float rounding errors are uncorrelated with the reference and average out: their effect
    // on alpha, beta is ~(ulp / 2) / sqrt(3) / R * sqrt(2 / 2^19) = 3e-11 (ulp = 2^-28 for
    // |x| < 2^-4, R = 0.0625), so 1e-9 is 30 sigma away; the fit's standard error is printed.
    std::vector<long double> u(window), v(window);
    long double suu = 0, suv = 0, svv = 0, sxu = 0, sxv = 0;
    double worstSample = 0.0;
    for (std::int64_t j = 0; j < window; ++j)
    {
      const std::int64_t n = last - window + j;
      const long double tau = static_cast<long double>(n) / fs - static_cast<long double>(onset);
      const long double cycles = static_cast<long double>(f) * tau;
      const long double phase = TwoPiL * (cycles - std::floor(cycles));
      const long double r = A * std::exp(-static_cast<long double>(dur) * tau);
      u[j] = r * std::sin(phase);
      v[j] = r * std::cos(phase);
      const long double xn = x[n];
      suu += u[j] * u[j];
      suv += u[j] * v[j];
      svv += v[j] * v[j];
      sxu += xn * u[j];
      sxv += xn * v[j];
      // Sample by sample: within float rounding (2^-24 relative) plus the 1e-9 drift allowed.
      const double err = std::fabs(static_cast<double>(xn - u[j]));
      worstSample =
        std::max(worstSample, err / (std::ldexp(std::fabs(static_cast<double>(u[j])), -24) + 1e-9 * A));
    }
    const long double det = suu * svv - suv * suv;
    const long double alpha = (sxu * svv - sxv * suv) / det;
    const long double beta = (sxv * suu - sxu * suv) / det;
    long double residual = 0;
    for (std::int64_t j = 0; j < window; ++j)
    {
      const long double e = x[last - window + j] - (alpha * u[j] + beta * v[j]);
      residual += e * e;
    }
    const double standardError = static_cast<double>(std::sqrt(residual / (window - 2) * svv / det));
    const double phaseDrift = static_cast<double>(std::atan2(beta, alpha));
    const double ampDrift = static_cast<double>(std::sqrt(alpha * alpha + beta * beta) - 1.0L);
    std::printf("[ measured ] key %d after 1e7 samples: phase drift %.3g rad, amplitude drift %.3g "
                "(relative), fit standard error %.2g; worst sample error %.3f of (float rounding + 1e-9)\n",
      key, phaseDrift, ampDrift, standardError, worstSample);
    EXPECT_LT(std::fabs(phaseDrift), 1e-9) << "key " << key;
    EXPECT_LT(std::fabs(ampDrift), 1e-9) << "key " << key;
    EXPECT_LE(worstSample, 1.0) << "key " << key;
  }
}

TEST(Synthesize, ProgressAndAbort)
{
  const std::vector<Mode> one = { MakeMode(0.0, 5.0, 440.0, 1.0) };
  SynthParameters p;
  std::vector<float> x;
  SynthReport report;
  std::string error;
  // 10 s at 48 kHz: progress at every 65536 samples, fractions rising within [0, 1).
  std::vector<double> seen;
  ASSERT_TRUE(Synthesize(one, 10.0, p, x, report, error,
    [&](double fraction)
    {
      seen.push_back(fraction);
      return true;
    }))
    << error;
  EXPECT_EQ(seen.size(), static_cast<std::size_t>((480000 + 65535) / 65536));
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_LT(seen.back(), 1.0);
  EXPECT_FALSE(report.aborted);

  // Abort at the third call.
  int calls = 0;
  EXPECT_FALSE(Synthesize(one, 10.0, p, x, report, error, [&](double) { return ++calls < 3; }));
  EXPECT_EQ(calls, 3);
  EXPECT_TRUE(report.aborted);
  EXPECT_EQ(error, "aborted");
  EXPECT_TRUE(x.empty());
}
