// Core tests of the timbres (Timbre.h, issue 16): the default synthesis is the Sine preset; every preset's partials are found by FFT within 1 cent
// with the amplitudes the model predicts; partials at or above Nyquist are left out and
// counted; bad timbres are refused. Plain C++17, GoogleTest and the core's FFT; no VTK.
#include "ModalSynth.h"
#include "SineReferenceModes.h"
#include "Spectrogram.h"
#include "Timbre.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{

constexpr double Pi = 3.14159265358979323846;
constexpr double Rate = 48000.0;

std::vector<float> Render(const std::vector<Mode>& modes, double total, const SynthParameters& p,
  SynthReport* reportOut = nullptr)
{
  std::vector<float> samples;
  SynthReport report;
  std::string error;
  EXPECT_TRUE(Synthesize(modes, total, p, samples, report, error)) << error;
  if (reportOut)
  {
    *reportOut = report;
  }
  return samples;
}

// The default synthesis is the Sine preset, sample for sample, on every envelope, both
// normalisations and two rates. (That the sine synthesis itself follows the paper's formulas is
// TestModalSynth's job, against closed forms; that it did not change with timbres, the demo's
// sha256 list.)
TEST(Timbre, SinePresetIsTheDefaultSynthesis)
{
  using sine_reference::Case;
  const Case cases[] = {
    { 48000, SynthParameters::ExponentialInTime, SynthParameters::Peak, 1.00 },
    { 48000, SynthParameters::ExponentialInTime, SynthParameters::Limit, 0.25 },
    { 48000, SynthParameters::NonOverlapping, SynthParameters::Peak, 1.00 },
    { 48000, SynthParameters::NonOverlapping, SynthParameters::Limit, 0.25 },
    { 48000, SynthParameters::Paper, SynthParameters::Peak, 1.00 },
    { 48000, SynthParameters::Paper, SynthParameters::Limit, 0.25 },
    { 44100, SynthParameters::ExponentialInTime, SynthParameters::Peak, 1.00 },
    { 44100, SynthParameters::ExponentialInTime, SynthParameters::Limit, 0.25 },
    { 44100, SynthParameters::NonOverlapping, SynthParameters::Peak, 1.00 },
    { 44100, SynthParameters::NonOverlapping, SynthParameters::Limit, 0.25 },
    { 44100, SynthParameters::Paper, SynthParameters::Peak, 1.00 },
    { 44100, SynthParameters::Paper, SynthParameters::Limit, 0.25 },
  };
  for (const Case& c : cases)
  {
    SynthParameters p = sine_reference::Parameters(c);
    const std::vector<Mode> modes = sine_reference::Modes(c.scale);
    const std::vector<float> byDefault = Render(modes, sine_reference::TotalDuration, p);
    ASSERT_FALSE(byDefault.empty());
    p.timbre = MakeTimbre(Timbre::Sine); // the preset is the default, sample for sample
    EXPECT_TRUE(Render(modes, sine_reference::TotalDuration, p) == byDefault)
      << "rate " << c.rate << " envelope " << c.envelope << " normalisation " << c.normalization;
  }
}

TEST(Timbre, PresetsNamesAndGeneralMidiPrograms)
{
  // 0-based programs as written in the file; GM's 1-based list: 1 Acoustic Grand Piano,
  // 20 Church Organ, 10 Glockenspiel, 15 Tubular Bells.
  const struct
  {
    int preset;
    const char* name;
    int program;
    std::size_t partials;
  } expected[] = { { Timbre::Sine, "Sine", 0, 1 }, { Timbre::Harmonic, "Harmonic", 19, 6 },
    { Timbre::Bar, "Bar", 9, 5 }, { Timbre::Bell, "Bell", 14, 7 } };
  for (const auto& e : expected)
  {
    const Timbre t = MakeTimbre(e.preset);
    EXPECT_EQ(t.name, e.name);
    EXPECT_EQ(t.gmProgram, e.program) << e.name;
    EXPECT_EQ(t.partials.size(), e.partials) << e.name;
    std::string error;
    EXPECT_TRUE(CheckTimbre(t, error)) << error;
  }
  // The bell's ratios to the prime: hum, prime, tierce, quint, nominal, deciem, duodeciem
  // (Rossing & Perrin 1987; exact ratios of a well-tuned bell).
  const double bell[] = { 0.5, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0 };
  for (std::size_t i = 0; i < 7; ++i)
  {
    EXPECT_EQ(MakeTimbre(Timbre::Bell).partials[i].ratio, bell[i]) << i;
  }
  for (std::size_t n = 0; n < 6; ++n) // integer harmonics, amplitude 1/n
  {
    EXPECT_EQ(MakeTimbre(Timbre::Harmonic).partials[n].ratio, n + 1.0);
    EXPECT_EQ(MakeTimbre(Timbre::Harmonic).partials[n].amplitude, 1.0 / (n + 1.0));
  }
  EXPECT_EQ(MakeTimbre(17).name, "Sine"); // out of range: the default
}

TEST(Timbre, BarRatiosAreTheFreeFreeBeamRoots)
{
  // Fletcher & Rossing section 2.15: f_n proportional to x_n^2, cos x_n cosh x_n = 1,
  // x = 4.7300, 7.8532, 10.9956, 14.1372, 17.2788 (tabulated to 4 decimals, so the ratios
  // agree to about 2 * 0.5e-4 / x relative: 1e-4 absolute is the table's own precision).
  const std::vector<double> ratios = FreeFreeBarRatios(5);
  const double x[5] = { 4.7300, 7.8532, 10.9956, 14.1372, 17.2788 };
  ASSERT_EQ(ratios.size(), 5u);
  for (int n = 0; n < 5; ++n)
  {
    EXPECT_NEAR(ratios[n], (x[n] / x[0]) * (x[n] / x[0]), 1e-4 * ratios[n]) << n;
  }
  // The ratios the issue quotes, truncated to 3 decimals (2.7565 -> 2.756): within 1e-3.
  EXPECT_NEAR(ratios[1], 2.756, 1e-3);
  EXPECT_NEAR(ratios[2], 5.404, 1e-3);
  EXPECT_NEAR(ratios[3], 8.933, 1e-3);
}

// The windowed spectrum of `samples` as one Hann frame of length N centred on sample 0: the
// signal (which starts at 0) is weighted by the window's falling half, w(n + N/2) =
// 0.5 + 0.5 cos(2 pi n / N), so a partial decaying from its onset is seen where it is loud.
// A real window has a spectrum whose magnitude is even about 0, so each partial's peak sits
// exactly at its frequency, whatever its decay.
std::vector<double> Spectrum(const std::vector<float>& samples, int n, double& binHz)
{
  SpectrogramSettings settings;
  settings.windowLength = n;
  settings.hop = n; // one frame, t = 0
  settings.window = SpectrogramWindow::Hann;
  SpectrogramResult result;
  std::string error;
  EXPECT_TRUE(ComputeSpectrogram(samples.data(), samples.size(), Rate, settings, result, error))
    << error;
  binHz = result.binHz;
  return std::vector<double>(result.power.begin(), result.power.begin() + result.bins);
}

struct Peak
{
  double hz = 0.0;
  double magnitude = 0.0;
};

// The largest bin within +-30 cents of `hz`, refined by fitting a parabola to the log power
// of it and its neighbours (Gaussian interpolation).
Peak FindPeak(const std::vector<double>& power, double binHz, double hz)
{
  const double lo = hz * std::pow(2.0, -30.0 / 1200.0) / binHz;
  const double hi = hz * std::pow(2.0, 30.0 / 1200.0) / binHz;
  std::size_t k = static_cast<std::size_t>(std::ceil(lo));
  for (std::size_t j = k; j <= static_cast<std::size_t>(hi); ++j)
  {
    k = power[j] > power[k] ? j : k;
  }
  const double a = std::log(power[k - 1]);
  const double b = std::log(power[k]);
  const double c = std::log(power[k + 1]);
  const double delta = 0.5 * (a - c) / (a - 2.0 * b + c);
  Peak peak;
  peak.hz = (static_cast<double>(k) + delta) * binHz;
  peak.magnitude = std::sqrt(std::exp(b - 0.25 * (a - c) * delta));
  return peak;
}

class TimbrePartials : public ::testing::TestWithParam<int>
{
};

// For each preset: one long mode at 440 Hz whose own envelope does not decay (Paper, dur = 0),
// so each partial decays at its extra rate alone. The FFT must find every partial within 1
// cent, and the ratio of each partial's peak magnitude to the loudest one must match the model.
//
// Why 1 cent is resolvable: N = 2^19 at 48 kHz gives bins of 0.092 Hz; the lowest partial
// (the bell's hum, 220 Hz) has 1 cent = 0.127 Hz = 1.4 bins, so even the raw peak bin (error
// <= 0.5 bin) would pass, and Gaussian interpolation brings the error to a few thousandths
// of a bin (the worst seen here: 0.0011 cent, the bell). The other partials are >= 88 Hz (~1000 bins)
// away, where the window's leakage is below 1e-4 of their level.
TEST_P(TimbrePartials, FftFindsEveryPartialWithinOneCent)
{
  const Timbre timbre = MakeTimbre(GetParam());
  constexpr int N = 1 << 19;
  const std::size_t count = N / 2; // the window's falling half
  Mode mode;
  mode.onset = 0.0;
  mode.frequency = 440.0;
  mode.amplitude = 0.5;
  mode.duration = count / Rate;
  mode.durationDistance = 0.0; // Paper envelope, k = 0
  mode.key = 69;
  SynthParameters p;
  p.sampleRate = Rate;
  p.envelope = SynthParameters::Paper;
  p.normalization = SynthParameters::Limit;
  p.peakLevel = 1.0; // no normalisation gain: the timbre gain keeps the peak below 0.5
  p.timbre = timbre;
  SynthReport report;
  const std::vector<float> samples = Render({ mode }, count / Rate, p, &report);
  ASSERT_EQ(samples.size(), count);
  EXPECT_EQ(report.gain, 1.0);
  EXPECT_LE(report.peakBeforeNormalization, 0.5); // sum of g a_p = 1: never above A

  double binHz = 0.0;
  const std::vector<double> power = Spectrum(samples, N, binHz);
  // The model's peak magnitude of partial p: (A g a_p / 2) S_p, S_p = sum over the signal of
  // window * attack ramp * exp(-c_p t) (the release ends each partial at level <= 1e-4).
  const double attackS = p.attack * Rate;
  auto expectedSum = [&](double decay)
  {
    double s = 0.0;
    for (std::size_t n = 0; n < count; ++n)
    {
      const double w = 0.5 + 0.5 * std::cos(2.0 * Pi * n / N);
      const double ramp = n < attackS ? 0.5 - 0.5 * std::cos(Pi * n / attackS) : 1.0;
      s += w * ramp * std::exp(-decay * n / Rate);
    }
    return s;
  };
  std::vector<Peak> found;
  std::vector<double> expected;
  double worstCents = 0.0;
  for (const Partial& partial : timbre.partials)
  {
    const double hz = mode.frequency * partial.ratio;
    ASSERT_LT(hz, 0.5 * Rate);
    found.push_back(FindPeak(power, binHz, hz));
    const double cents = 1200.0 * std::log2(found.back().hz / hz);
    worstCents = std::max(worstCents, std::fabs(cents));
    EXPECT_LT(std::fabs(cents), 1.0) << timbre.name << " partial at " << hz << " Hz found at "
                                     << found.back().hz << " Hz";
    expected.push_back(std::fabs(partial.amplitude) * expectedSum(partial.decay));
  }
  const std::size_t loudest =
    std::max_element(expected.begin(), expected.end()) - expected.begin();
  // Amplitude ratios within 1 %: what is measured errs by the Gaussian interpolation of the
  // peak height (< 0.01 %) and by leakage from the neighbouring partials through the window
  // (the attack ramp keeps some of it: 0.2 % on the bell, whose prime and tierce are only
  // 88 Hz apart; 0.01 % on the bar, 0.002 % on the harmonics); float rounding is 1e-7. 1 %
  // leaves a 5x margin and still catches a partial's amplitude off by more than 1 %.
  double worstRatio = 0.0;
  for (std::size_t i = 0; i < found.size(); ++i)
  {
    const double measured = found[i].magnitude / found[loudest].magnitude;
    const double model = expected[i] / expected[loudest];
    worstRatio = std::max(worstRatio, std::fabs(measured / model - 1.0));
    EXPECT_NEAR(measured / model, 1.0, 0.01) << timbre.name << " partial " << i;
  }
  std::printf("%s: worst frequency error %.4f cent, worst amplitude ratio error %.4f %%\n",
    timbre.name.c_str(), worstCents, 100.0 * worstRatio);
}

INSTANTIATE_TEST_SUITE_P(Presets, TimbrePartials,
  ::testing::Values(Timbre::Sine, Timbre::Harmonic, Timbre::Bar, Timbre::Bell),
  [](const ::testing::TestParamInfo<int>& info) { return MakeTimbre(info.param).name; });

TEST(Timbre, AllPartialsTogetherEqualEachPartialAlone)
{
  // A timbre of several partials renders four voices at a time with recurrent ramps; each
  // partial alone (a one-partial timbre, the single-voice path) is the reference. Modes with
  // overlaps, short modes (shortened ramps), an onset in mid-block, a mode past the end:
  // the sum of the partials rendered alone must equal the whole, to float rounding (each
  // output sample is rounded to float once, the reference P times: |error| <= (P + 1) *
  // 2^-24 * peak ~ 4e-7 for P = 7, peak 1; 1e-6 leaves margin, and a sample rendered twice
  // or not at all would be off by ~1e-2).
  for (int preset : { Timbre::Harmonic, Timbre::Bar, Timbre::Bell })
  {
    const Timbre whole = MakeTimbre(preset);
    for (auto envelope : { SynthParameters::NonOverlapping, SynthParameters::Paper })
    {
      SynthParameters p;
      p.envelope = envelope;
      p.normalization = SynthParameters::Limit;
      p.peakLevel = 1.0;
      p.timbre = whole;
      const std::vector<Mode> modes = sine_reference::Modes(0.25);
      SynthReport report;
      const std::vector<float> together = Render(modes, sine_reference::TotalDuration, p, &report);
      ASSERT_EQ(report.gain, 1.0);
      std::vector<double> sum(together.size(), 0.0);
      const double g = TimbreGain(whole);
      for (const Partial& partial : whole.partials)
      {
        Timbre alone; // a one-partial timbre is normalised to amplitude 1: weigh it after
        alone.partials = { Partial{ partial.ratio, 1.0, partial.decay } };
        p.timbre = alone;
        const std::vector<float> one = Render(modes, sine_reference::TotalDuration, p, &report);
        ASSERT_EQ(report.gain, 1.0);
        for (std::size_t n = 0; n < one.size(); ++n)
        {
          sum[n] += partial.amplitude * g * one[n];
        }
      }
      double worst = 0.0;
      for (std::size_t n = 0; n < sum.size(); ++n)
      {
        worst = std::max(worst, std::fabs(sum[n] - together[n]));
      }
      EXPECT_LT(worst, 1e-6) << whole.name << " envelope " << envelope;
      std::printf("%s, envelope %d: worst difference %.3g\n", whole.name.c_str(), envelope, worst);
    }
  }
}

TEST(Timbre, PartialsAtOrAboveNyquistAreLeftOutAndCounted)
{
  // A 10 kHz mode with the Harmonic timbre at 48 kHz: partials 10 and 20 kHz sound, 30, 40,
  // 50 and 60 kHz are at or above Nyquist (24 kHz).
  Mode mode;
  mode.frequency = 10000.0;
  mode.amplitude = 0.5;
  mode.duration = 1.0;
  mode.key = 60;
  SynthParameters p;
  p.timbre = MakeTimbre(Timbre::Harmonic);
  NyquistCount count;
  CountAboveNyquist({ mode }, Rate, count, p.timbre);
  EXPECT_EQ(count.sounding, 6u);
  EXPECT_EQ(count.above, 4u);
  EXPECT_EQ(NyquistMessage(count, Rate).substr(0, 15), "4 of 6 partials");
  NyquistCount sine;
  CountAboveNyquist({ mode }, Rate, sine); // the default timbre counts modes
  EXPECT_EQ(NyquistMessage(sine, Rate), "");

  // Left out, not aliased: 30, 40, 50, 60 kHz would fold to 18, 8, 2 and 12 kHz.
  const std::vector<float> samples = Render({ mode }, 1.0, p);
  std::vector<float> frame(samples.begin(), samples.begin() + 32768);
  double binHz = 0.0;
  SpectrogramSettings settings;
  settings.windowLength = 16384;
  settings.hop = 16384;
  SpectrogramResult result;
  std::string error;
  ASSERT_TRUE(ComputeSpectrogram(frame.data(), frame.size(), Rate, settings, result, error));
  binHz = result.binHz;
  const double* frame1 = result.power.data() + result.bins; // frame 1: samples [0, 16384)
  auto levelAt = [&](double hz)
  {
    const int k = static_cast<int>(std::lround(hz / binHz));
    double m = 0.0;
    for (int j = k - 3; j <= k + 3; ++j)
    {
      m = std::max(m, frame1[j]);
    }
    return m;
  };
  const double fundamental = levelAt(10000.0);
  EXPECT_GT(levelAt(20000.0), 1e-3 * fundamental); // the 2nd partial sounds (a_2 = 1/2)
  // An aliased partial would be as loud as its a_p (>= 1/6, -16 dB in amplitude); what is
  // there is window leakage of the real partials, far below -100 dB in power.
  for (double alias : { 18000.0, 8000.0, 2000.0, 12000.0 })
  {
    EXPECT_LT(levelAt(alias), 1e-10 * fundamental) << alias << " Hz";
  }
}

TEST(Timbre, BadTimbresAreRefused)
{
  const std::vector<Mode> modes = sine_reference::Modes(1.0);
  auto refused = [&](const Timbre& t, const char* word)
  {
    SynthParameters p;
    p.timbre = t;
    std::vector<float> samples;
    SynthReport report;
    std::string error;
    EXPECT_FALSE(Synthesize(modes, 1.0, p, samples, report, error)) << word;
    EXPECT_NE(error.find(word), std::string::npos) << error;
  };
  Timbre t;
  t.partials.clear();
  refused(t, "partials");
  t.partials = { { -1.0, 1.0, 0.0 } };
  refused(t, "ratio");
  t.partials = { { 1.0, 1.0, std::nan("") } };
  refused(t, "decay");
  t.partials = { { 1.0, 0.0, 0.0 }, { 2.0, 0.0, 0.0 } };
  refused(t, "amplitude 0");
  t.partials = { { 1.0, 1.0, 0.0 } };
  t.gmProgram = 128;
  refused(t, "GM program");
  t.gmProgram = 0;
  t.partials.assign(MaxPartials + 1, Partial{});
  refused(t, "partials");
}

} // namespace
