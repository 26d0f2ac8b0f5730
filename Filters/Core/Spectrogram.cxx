// SonicVolume core: the short-time Fourier transform (Spectrogram.h). One real-to-complex FFTW
// plan for all frames; the frames are transformed one after another in one buffer.
//
// Planning: FFTW's planner is not thread-safe. The plan is made with FFTW_ESTIMATE under this
// file's mutex; the binaural renderer guards its own planning the same way. Both run inside a
// VTK filter's RequestData, which the pipeline executes one at a time, so the two never plan
// at once (a caller planning from threads must serialise them itself).
#include "Spectrogram.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

namespace sonicvolume
{

namespace
{

std::mutex& SpectrogramPlannerMutex()
{
  static std::mutex m;
  return m;
}

struct FftwFree
{
  void operator()(void* p) const { fftw_free(p); }
};

} // namespace

std::vector<double> SpectrogramWindowValues(SpectrogramWindow window, int length)
{
  const double pi = 3.14159265358979323846;
  std::vector<double> w(static_cast<std::size_t>(std::max(length, 0)));
  for (int n = 0; n < length; ++n)
  {
    const double phase = 2.0 * pi * n / length;
    switch (window)
    {
      case SpectrogramWindow::Hamming:
        w[n] = 0.54 - 0.46 * std::cos(phase);
        break;
      case SpectrogramWindow::Blackman:
        w[n] = 0.42 - 0.5 * std::cos(phase) + 0.08 * std::cos(2.0 * phase);
        break;
      case SpectrogramWindow::Rectangular:
        w[n] = 1.0;
        break;
      default:
        w[n] = 0.5 - 0.5 * std::cos(phase);
        break;
    }
  }
  return w;
}

bool ComputeSpectrogram(const float* samples, std::size_t count, double sampleRate,
  const SpectrogramSettings& settings, SpectrogramResult& result, std::string& error)
{
  const int n = settings.windowLength;
  if (n < 2 || n > (1 << 20))
  {
    error = "window length " + std::to_string(n) + " outside 2 to 1048576 samples";
    return false;
  }
  if (settings.hop < 1)
  {
    error = "hop " + std::to_string(settings.hop) + " must be at least one sample";
    return false;
  }
  if (!(sampleRate > 0.0) || !std::isfinite(sampleRate))
  {
    error = "sample rate must be positive";
    return false;
  }
  if (count == 0 || !samples)
  {
    error = "no samples";
    return false;
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    if (!std::isfinite(samples[i]))
    {
      error = "non-finite sample at index " + std::to_string(i);
      return false;
    }
  }
  const std::size_t hop = static_cast<std::size_t>(settings.hop);
  const std::size_t frames = (count - 1) / hop + 1;
  const int bins = n / 2 + 1;
  if (frames > (static_cast<std::size_t>(1) << 31) / static_cast<std::size_t>(bins))
  {
    error = std::to_string(frames) + " frames of " + std::to_string(bins) +
      " bins are too many; raise the hop";
    return false;
  }
  const std::vector<double> w = SpectrogramWindowValues(settings.window, n);

  std::unique_ptr<double, FftwFree> in(static_cast<double*>(fftw_malloc(sizeof(double) * n)));
  std::unique_ptr<fftw_complex, FftwFree> out(
    static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * bins)));
  if (!in || !out)
  {
    error = "out of memory for a window of " + std::to_string(n) + " samples";
    return false;
  }
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(SpectrogramPlannerMutex());
    plan = fftw_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE);
  }
  SpectrogramResult r;
  r.frames = static_cast<int>(frames);
  r.bins = bins;
  r.binHz = sampleRate / n;
  r.hopSeconds = settings.hop / sampleRate;
  for (double v : w)
  {
    r.windowSum += v;
    r.windowSquareSum += v * v;
  }
  r.power.resize(frames * static_cast<std::size_t>(bins));
  const std::ptrdiff_t half = n / 2;
  for (std::size_t t = 0; t < frames; ++t)
  {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(t * hop) - half;
    for (int i = 0; i < n; ++i)
    {
      const std::ptrdiff_t s = start + i;
      in.get()[i] = (s >= 0 && s < static_cast<std::ptrdiff_t>(count)) ? w[i] * samples[s] : 0.0;
    }
    fftw_execute(plan);
    double* row = r.power.data() + t * static_cast<std::size_t>(bins);
    for (int k = 0; k < bins; ++k)
    {
      row[k] = out.get()[k][0] * out.get()[k][0] + out.get()[k][1] * out.get()[k][1];
    }
  }
  {
    std::lock_guard<std::mutex> lock(SpectrogramPlannerMutex());
    fftw_destroy_plan(plan);
  }
  result = std::move(r);
  return true;
}

std::vector<float> SpectrogramDecibels(const SpectrogramResult& result, double floorDb)
{
  // 20 log10(|X| / (sum(w)/2)) = 10 log10(|X|^2) - 20 log10(sum(w)/2).
  const double reference = 20.0 * std::log10(std::max(result.windowSum / 2.0, 1e-300));
  std::vector<float> db(result.power.size());
  for (std::size_t i = 0; i < db.size(); ++i)
  {
    const double p = result.power[i];
    const double v = p > 0.0 ? 10.0 * std::log10(p) - reference : floorDb;
    db[i] = static_cast<float>(std::max(v, floorDb));
  }
  return db;
}

double EqualTemperedHz(int key, double a4Hz)
{
  return a4Hz * std::pow(2.0, (key - 69) / 12.0);
}

} // namespace sonicvolume
