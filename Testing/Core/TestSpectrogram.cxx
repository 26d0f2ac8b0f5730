// The short-time Fourier transform (Filters/Core/Spectrogram.h) against closed forms: a sine's
// peak bin and level, a linear chirp's peak following f(t) = f0 + c t, and Parseval's theorem
// for the windowed frames. GoogleTest, no VTK.
#include "Spectrogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using namespace sonicvolume;

namespace
{
const double Pi = 3.14159265358979323846;

std::vector<float> Sine(double hz, double amplitude, double rate, std::size_t count)
{
  std::vector<float> x(count);
  for (std::size_t n = 0; n < count; ++n)
    x[n] = static_cast<float>(amplitude * std::sin(2.0 * Pi * hz * n / rate));
  return x;
}

int PeakBin(const SpectrogramResult& r, int frame)
{
  const double* row = r.power.data() + static_cast<std::size_t>(frame) * r.bins;
  int best = 0;
  for (int k = 1; k < r.bins; ++k)
    if (row[k] > row[best])
      best = k;
  return best;
}
} // namespace

TEST(Spectrogram, FrameAndBinLayout)
{
  SpectrogramSettings s;
  s.windowLength = 1024;
  s.hop = 256;
  SpectrogramResult r;
  std::string error;
  const auto x = Sine(440.0, 0.5, 8000.0, 8000);
  ASSERT_TRUE(ComputeSpectrogram(x.data(), x.size(), 8000.0, s, r, error)) << error;
  EXPECT_EQ(r.bins, 513);
  EXPECT_EQ(r.frames, (8000 - 1) / 256 + 1); // centres 0, 256, ... below 8000
  EXPECT_DOUBLE_EQ(r.binHz, 8000.0 / 1024);
  EXPECT_DOUBLE_EQ(r.hopSeconds, 256.0 / 8000);
  EXPECT_EQ(r.power.size(), static_cast<std::size_t>(r.frames) * r.bins);
}

TEST(Spectrogram, SineOnABinPeaksThereAtItsLevel)
{
  // 100 bins up at 8 kHz / 1024: 781.25 Hz, amplitude 0.5 = -6.0206 dBFS. On a bin centre a
  // Hann-windowed sine's peak is A sum(w) / 2 plus the leakage of its negative-frequency
  // image 200 bins away (Hann sidelobes fall as 1/k^3: ~1e-7 relative), so 0.001 dB.
  SpectrogramSettings s;
  s.windowLength = 1024;
  s.hop = 512;
  const double rate = 8000.0, hz = 100 * rate / 1024;
  const auto x = Sine(hz, 0.5, rate, 16000);
  SpectrogramResult r;
  std::string error;
  ASSERT_TRUE(ComputeSpectrogram(x.data(), x.size(), rate, s, r, error)) << error;
  const std::vector<float> db = SpectrogramDecibels(r, -120.0);
  for (int t = 2; t < r.frames - 2; ++t) // interior frames: the window lies inside the signal
  {
    ASSERT_EQ(PeakBin(r, t), 100) << "frame " << t;
    EXPECT_NEAR(db[static_cast<std::size_t>(t) * r.bins + 100], 20.0 * std::log10(0.5), 1e-3)
      << "frame " << t;
  }
}

TEST(Spectrogram, SineOffABinPeaksWithinHalfABin)
{
  const double rate = 44100.0;
  for (double hz : { 1000.3, 2345.6, 440.0, 15000.9 })
  {
    for (auto window : { SpectrogramWindow::Hann, SpectrogramWindow::Hamming,
           SpectrogramWindow::Blackman, SpectrogramWindow::Rectangular })
    {
      SpectrogramSettings s;
      s.windowLength = 2048;
      s.hop = 1024;
      s.window = window;
      const auto x = Sine(hz, 0.8, rate, 22050);
      SpectrogramResult r;
      std::string error;
      ASSERT_TRUE(ComputeSpectrogram(x.data(), x.size(), rate, s, r, error)) << error;
      for (int t = 2; t < r.frames - 2; ++t)
      {
        EXPECT_LE(std::abs(PeakBin(r, t) * r.binHz - hz), r.binHz / 2)
          << hz << " Hz, window " << static_cast<int>(window) << ", frame " << t;
      }
    }
  }
}

TEST(Spectrogram, ChirpPeakFollowsTheClosedForm)
{
  // x(t) = sin(2 pi (f0 t + c t^2 / 2)), instantaneous frequency f(t) = f0 + c t. A symmetric
  // window centred at t_c sees a spectrum symmetric about f(t_c), so the peak is the bin
  // nearest f(t_c): half a bin, plus a quarter bin for near-ties when f(t_c) falls between
  // two bins (the sweep across one 32 ms window is 14.4 Hz, under half a 31.25 Hz bin).
  const double rate = 8000.0, f0 = 200.0, c = 450.0, seconds = 4.0;
  std::vector<float> x(static_cast<std::size_t>(rate * seconds));
  for (std::size_t n = 0; n < x.size(); ++n)
  {
    const double t = n / rate;
    x[n] = static_cast<float>(std::sin(2.0 * Pi * (f0 * t + 0.5 * c * t * t)));
  }
  SpectrogramSettings s;
  s.windowLength = 256;
  s.hop = 128;
  SpectrogramResult r;
  std::string error;
  ASSERT_TRUE(ComputeSpectrogram(x.data(), x.size(), rate, s, r, error)) << error;
  int checked = 0;
  for (int t = 2; t < r.frames - 2; ++t)
  {
    const double expected = f0 + c * t * r.hopSeconds;
    EXPECT_LE(std::abs(PeakBin(r, t) * r.binHz - expected), 0.75 * r.binHz) << "frame " << t;
    ++checked;
  }
  EXPECT_GT(checked, 240);
}

TEST(Spectrogram, ParsevalForOverlappingHannFrames)
{
  // Sum over frames and both-sided bins of |X|^2 = N sum_t sum_n (w x)^2 (Parseval per frame),
  // and the periodic Hann's square overlaps to the constant sum(w^2) / hop = 1.5 at hop N/4,
  // so it equals 1.5 N sum x^2 for a signal whose every sample is covered by all its frames
  // (zero in the first and last N samples). Only rounding differs: 1e-9 relative.
  const int n = 512;
  std::vector<float> x(20000, 0.0f);
  std::uint32_t seed = 12345;
  double energy = 0.0;
  for (std::size_t i = n; i < x.size() - n; ++i)
  {
    seed = seed * 1664525u + 1013904223u;
    x[i] = static_cast<float>((seed >> 8) / 16777216.0 - 0.5);
    energy += static_cast<double>(x[i]) * x[i];
  }
  SpectrogramSettings s;
  s.windowLength = n;
  s.hop = n / 4;
  SpectrogramResult r;
  std::string error;
  ASSERT_TRUE(ComputeSpectrogram(x.data(), x.size(), 48000.0, s, r, error)) << error;
  EXPECT_NEAR(r.windowSquareSum, 3.0 * n / 8, 1e-9);
  double total = 0.0;
  for (int t = 0; t < r.frames; ++t)
  {
    const double* row = r.power.data() + static_cast<std::size_t>(t) * r.bins;
    total += row[0] + row[r.bins - 1]; // DC and Nyquist once, the others twice
    for (int k = 1; k < r.bins - 1; ++k)
      total += 2.0 * row[k];
  }
  EXPECT_NEAR(total / (1.5 * n * energy), 1.0, 1e-9);
}

TEST(Spectrogram, BadInputIsAnError)
{
  const std::vector<float> x(100, 0.0f);
  SpectrogramSettings s;
  SpectrogramResult r;
  std::string error;
  s.windowLength = 1;
  EXPECT_FALSE(ComputeSpectrogram(x.data(), x.size(), 8000.0, s, r, error));
  EXPECT_NE(error.find("window length"), std::string::npos) << error;
  s.windowLength = 64;
  s.hop = 0;
  EXPECT_FALSE(ComputeSpectrogram(x.data(), x.size(), 8000.0, s, r, error));
  EXPECT_NE(error.find("hop"), std::string::npos) << error;
  s.hop = 16;
  EXPECT_FALSE(ComputeSpectrogram(x.data(), 0, 8000.0, s, r, error));
  EXPECT_FALSE(ComputeSpectrogram(x.data(), x.size(), 0.0, s, r, error));
  std::vector<float> bad = x;
  bad[42] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(ComputeSpectrogram(bad.data(), bad.size(), 8000.0, s, r, error));
  EXPECT_NE(error.find("index 42"), std::string::npos) << error;
}

TEST(Spectrogram, EqualTemperament)
{
  EXPECT_DOUBLE_EQ(EqualTemperedHz(69, 440.0), 440.0);
  EXPECT_NEAR(EqualTemperedHz(60, 440.0), 261.6255653, 1e-6);
  EXPECT_NEAR(EqualTemperedHz(81, 442.0), 884.0, 1e-9);
}
