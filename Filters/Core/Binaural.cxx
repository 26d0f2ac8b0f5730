#include "Binaural.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>

namespace sonicvolume
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// FFTW's planner is not thread-safe (executing a plan is): every plan is made and destroyed
// under this lock.
std::mutex& PlannerMutex()
{
  static std::mutex m;
  return m;
}

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

int NextPowerOfTwo(int n)
{
  int p = 1;
  while (p < n)
  {
    p *= 2;
  }
  return p;
}

template <typename T>
struct FftwDeleter
{
  void operator()(T* p) const { fftw_free(p); }
};
template <typename T>
using FftwBuffer = std::unique_ptr<T[], FftwDeleter<T>>;

template <typename T>
FftwBuffer<T> Allocate(size_t n)
{
  T* p = static_cast<T*>(fftw_malloc(sizeof(T) * n));
  if (!p)
  {
    throw std::bad_alloc();
  }
  std::memset(static_cast<void*>(p), 0, sizeof(T) * n);
  return FftwBuffer<T>(p);
}
} // namespace

bool ListenerFrame::Set(const Listener& listener, std::string& error)
{
  double f[3], u[3];
  for (int a = 0; a < 3; ++a)
  {
    f[a] = listener.forward[a];
    u[a] = listener.up[a];
    this->Origin[a] = listener.position[a];
  }
  const double fn = std::sqrt(Dot(f, f));
  if (!(fn > 0.0) || !std::isfinite(fn) || !std::isfinite(Dot(u, u)) ||
    !std::isfinite(Dot(this->Origin, this->Origin)))
  {
    error = "the listener's position, forward and up directions must be finite, and forward "
            "must not be zero";
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    f[a] /= fn;
  }
  const double along = Dot(u, f);
  for (int a = 0; a < 3; ++a)
  {
    u[a] -= along * f[a];
  }
  const double un = std::sqrt(Dot(u, u));
  if (!(un > 1e-9 * std::sqrt(Dot(listener.up, listener.up))) || !(un > 0.0))
  {
    error = "the listener's up direction must not be zero or parallel to its forward direction";
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    this->Front[a] = f[a];
    this->Up[a] = u[a] / un;
  }
  // left = up x front
  this->Left[0] = this->Up[1] * this->Front[2] - this->Up[2] * this->Front[1];
  this->Left[1] = this->Up[2] * this->Front[0] - this->Up[0] * this->Front[2];
  this->Left[2] = this->Up[0] * this->Front[1] - this->Up[1] * this->Front[0];
  return true;
}

void ListenerFrame::ToSofa(const double world[3], double sofa[3]) const
{
  const double d[3] = { world[0] - this->Origin[0], world[1] - this->Origin[1],
    world[2] - this->Origin[2] };
  sofa[0] = Dot(d, this->Front);
  sofa[1] = Dot(d, this->Left);
  sofa[2] = Dot(d, this->Up);
}

void Trajectory::At(double t, double p[3]) const
{
  const size_t n = std::min(this->times.size(), this->points.size());
  if (n == 0)
  {
    p[0] = p[1] = p[2] = 0.0;
    return;
  }
  if (n == 1 || !(t > this->times[0]))
  {
    std::copy(this->points[0].begin(), this->points[0].end(), p);
    return;
  }
  if (t >= this->times[n - 1])
  {
    std::copy(this->points[n - 1].begin(), this->points[n - 1].end(), p);
    return;
  }
  const size_t k =
    static_cast<size_t>(std::upper_bound(this->times.begin(), this->times.begin() + n, t) -
      this->times.begin());
  const double t0 = this->times[k - 1], t1 = this->times[k];
  const double f = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
  for (int a = 0; a < 3; ++a)
  {
    p[a] = this->points[k - 1][a] + f * (this->points[k][a] - this->points[k - 1][a]);
  }
}

struct BinauralRenderer::Impl
{
  std::shared_ptr<const HrtfSource> Hrtf;
  int B = 0;  // block size
  int C = 0;  // crossfade length
  int L = 0;  // filter length
  int N = 0;  // FFT size
  int Bins = 0;
  fftw_plan Forward = nullptr;
  fftw_plan Inverse = nullptr;
  FftwBuffer<double> History, Real;
  FftwBuffer<fftw_complex> Input, Work;
  FftwBuffer<fftw_complex> Current[2], Next[2]; // filter spectra, left and right
  std::vector<float> TapsLeft, TapsRight;
  std::vector<double> NewOut, OldOut;
  bool HaveFilter = false;
  double LastDir[3] = { 0.0, 0.0, 0.0 };
  double LastGain = 0.0;

  ~Impl() { this->DestroyPlans(); }
  void DestroyPlans()
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    if (this->Forward)
    {
      fftw_destroy_plan(this->Forward);
    }
    if (this->Inverse)
    {
      fftw_destroy_plan(this->Inverse);
    }
    this->Forward = this->Inverse = nullptr;
  }

  void FilterSpectrum(const std::vector<float>& taps, double gain, fftw_complex* out)
  {
    std::fill(this->Real.get(), this->Real.get() + this->N, 0.0);
    for (int i = 0; i < this->L; ++i)
    {
      this->Real[i] = gain * static_cast<double>(taps[i]);
    }
    fftw_execute_dft_r2c(this->Forward, this->Real.get(), out);
  }

  // Real output of Input x spectrum: the last B samples of the circular convolution, which
  // are exactly the linear convolution (N - B >= L - 1).
  void Filter(const fftw_complex* spectrum, std::vector<double>& out)
  {
    const double scale = 1.0 / this->N;
    for (int k = 0; k < this->Bins; ++k)
    {
      const double xr = this->Input[k][0], xi = this->Input[k][1];
      const double hr = spectrum[k][0], hi = spectrum[k][1];
      this->Work[k][0] = (xr * hr - xi * hi) * scale;
      this->Work[k][1] = (xr * hi + xi * hr) * scale;
    }
    fftw_execute_dft_c2r(this->Inverse, this->Work.get(), this->Real.get());
    out.assign(this->Real.get() + (this->N - this->B), this->Real.get() + this->N);
  }
};

BinauralRenderer::BinauralRenderer()
  : P(new Impl)
{
}

BinauralRenderer::~BinauralRenderer() = default;

bool BinauralRenderer::Configure(
  std::shared_ptr<const HrtfSource> hrtf, int blockSize, int crossfade, std::string& error)
{
  if (!hrtf)
  {
    error = "binaural rendering needs an HRTF";
    return false;
  }
  if (blockSize < 16 || blockSize > 16384)
  {
    error = "the spatialisation block size must be in [16, 16384] samples";
    return false;
  }
  if (crossfade < 0 || crossfade > blockSize)
  {
    error = "the crossfade must be in [0, block size] samples";
    return false;
  }
  const int L = hrtf->FilterLength();
  if (L < 1 || L > (1 << 20))
  {
    error = "the HRTF filter length is out of range";
    return false;
  }
  Impl& p = *this->P;
  p.DestroyPlans();
  p.Hrtf = std::move(hrtf);
  p.B = blockSize;
  p.C = crossfade;
  p.L = L;
  p.N = NextPowerOfTwo(blockSize + L - 1);
  p.Bins = p.N / 2 + 1;
  p.History = Allocate<double>(p.N);
  p.Real = Allocate<double>(p.N);
  p.Input = Allocate<fftw_complex>(p.Bins);
  p.Work = Allocate<fftw_complex>(p.Bins);
  for (int e = 0; e < 2; ++e)
  {
    p.Current[e] = Allocate<fftw_complex>(p.Bins);
    p.Next[e] = Allocate<fftw_complex>(p.Bins);
  }
  p.TapsLeft.assign(L, 0.0f);
  p.TapsRight.assign(L, 0.0f);
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    // FFTW_ESTIMATE: planning in microseconds, not seconds; the plans are reused with other
    // buffers of the same alignment (fftw_malloc) through the new-array execute functions.
    p.Forward = fftw_plan_dft_r2c_1d(p.N, p.Real.get(), p.Input.get(), FFTW_ESTIMATE);
    p.Inverse = fftw_plan_dft_c2r_1d(p.N, p.Work.get(), p.Real.get(), FFTW_ESTIMATE);
  }
  if (!p.Forward || !p.Inverse)
  {
    error = "FFTW could not plan a transform of size " + std::to_string(p.N);
    return false;
  }
  this->Reset();
  return true;
}

int BinauralRenderer::BlockSize() const
{
  return this->P->B;
}

int BinauralRenderer::FftSize() const
{
  return this->P->N;
}

void BinauralRenderer::Reset()
{
  Impl& p = *this->P;
  if (p.History)
  {
    std::fill(p.History.get(), p.History.get() + p.N, 0.0);
  }
  p.HaveFilter = false;
}

bool BinauralRenderer::Process(
  const float* in, const double direction[3], double gain, float* left, float* right)
{
  Impl& p = *this->P;
  // Slide the input window by one block and transform it once for both ears and filters.
  std::memmove(p.History.get(), p.History.get() + p.B, sizeof(double) * (p.N - p.B));
  for (int i = 0; i < p.B; ++i)
  {
    p.History[p.N - p.B + i] = in[i];
  }
  std::copy(p.History.get(), p.History.get() + p.N, p.Real.get());
  fftw_execute_dft_r2c(p.Forward, p.Real.get(), p.Input.get());

  const bool same = p.HaveFilter && gain == p.LastGain && direction[0] == p.LastDir[0] &&
    direction[1] == p.LastDir[1] && direction[2] == p.LastDir[2];
  const bool changed = p.HaveFilter && !same;
  if (!same)
  {
    p.Hrtf->GetFilter(direction, p.TapsLeft.data(), p.TapsRight.data());
    p.FilterSpectrum(p.TapsLeft, gain, p.Next[0].get());
    p.FilterSpectrum(p.TapsRight, gain, p.Next[1].get());
    std::swap(p.Current[0], p.Next[0]); // Current: the new filter; Next: the old one
    std::swap(p.Current[1], p.Next[1]);
    std::copy(direction, direction + 3, p.LastDir);
    p.LastGain = gain;
    p.HaveFilter = true;
  }
  float* outs[2] = { left, right };
  for (int e = 0; e < 2; ++e)
  {
    p.Filter(p.Current[e].get(), p.NewOut);
    if (changed && p.C > 0)
    {
      p.Filter(p.Next[e].get(), p.OldOut);
      for (int i = 0; i < p.C; ++i)
      {
        const double w = (i + 0.5) / p.C; // linear, old -> new
        p.NewOut[i] = (1.0 - w) * p.OldOut[i] + w * p.NewOut[i];
      }
    }
    for (int i = 0; i < p.B; ++i)
    {
      outs[e][i] = static_cast<float>(p.NewOut[i]);
    }
  }
  return changed;
}

void ConstantPowerPan(const double direction[3], double& left, double& right)
{
  const double n = std::sqrt(Dot(direction, direction));
  double s = (n > 0.0 && std::isfinite(n)) ? direction[1] / n : 0.0;
  s = std::clamp(s, -1.0, 1.0);
  const double angle = 0.25 * Pi * (1.0 - s);
  left = std::cos(angle);
  right = std::sin(angle);
}

bool Spatialize(const std::vector<float>& mono, const Trajectory& trajectory,
  const Listener& listener, const SpatialParameters& params, std::vector<float>& left,
  std::vector<float>& right, SpatialReport& report, std::string& error,
  const ProgressCallback& progress)
{
  report = SpatialReport();
  left.clear();
  right.clear();
  if (!(params.sampleRate > 0.0) || !std::isfinite(params.sampleRate))
  {
    error = "the sample rate must be positive";
    return false;
  }
  ListenerFrame frame;
  if (!frame.Set(listener, error))
  {
    return false;
  }
  if (params.mode == SpatialMode::Mono)
  {
    left = mono;
    right = mono;
    return true;
  }
  const int B = params.blockSize;
  if (B < 16 || B > 16384 || params.crossfade < 0 || params.crossfade > B)
  {
    error = "the spatialisation block size must be in [16, 16384] samples and the crossfade "
            "in [0, block size]";
    return false;
  }
  const bool distanceGain = params.referenceDistance > 0.0 && std::isfinite(params.referenceDistance);
  const double minimum = params.minimumDistance > 0.0 ? params.minimumDistance
                                                      : 1e-2 * params.referenceDistance;
  BinauralRenderer renderer;
  if (params.mode == SpatialMode::Hrtf)
  {
    if (!params.hrtf)
    {
      error = "HRTF spatialisation needs an HRTF";
      return false;
    }
    if (std::abs(params.hrtf->SampleRate() - params.sampleRate) > 1e-9 * params.sampleRate)
    {
      error = "the HRTF's sample rate does not match the audio's";
      return false;
    }
    if (!renderer.Configure(params.hrtf, B, params.crossfade, error))
    {
      return false;
    }
  }

  const size_t n = mono.size();
  left.assign(n, 0.0f);
  right.assign(n, 0.0f);
  const size_t blocks = (n + B - 1) / B;
  std::vector<float> in(B), outL(B), outR(B);
  double lastPan[2] = { 0.0, 0.0 };
  report.minDistance = std::numeric_limits<double>::infinity();
  report.maxDistance = 0.0;
  for (size_t b = 0; b < blocks; ++b)
  {
    if (progress && (b % 64) == 0 && !progress(static_cast<double>(b) / blocks))
    {
      report.aborted = true;
      error = "spatialisation aborted";
      left.clear();
      right.clear();
      return false;
    }
    const size_t start = b * B;
    const size_t count = std::min<size_t>(B, n - start);
    std::fill(in.begin(), in.end(), 0.0f);
    std::copy(mono.begin() + start, mono.begin() + start + count, in.begin());
    // The source position at the block's centre.
    double world[3], dir[3];
    trajectory.At((start + 0.5 * B) / params.sampleRate, world);
    frame.ToSofa(world, dir);
    const double r = std::sqrt(Dot(dir, dir));
    report.minDistance = std::min(report.minDistance, r);
    report.maxDistance = std::max(report.maxDistance, r);
    const double gain = distanceGain ? params.referenceDistance / std::max(r, minimum) : 1.0;
    if (params.mode == SpatialMode::Hrtf)
    {
      if (renderer.Process(in.data(), dir, gain, outL.data(), outR.data()))
      {
        ++report.filterUpdates;
      }
    }
    else
    {
      double pan[2];
      ConstantPowerPan(dir, pan[0], pan[1]);
      pan[0] *= gain;
      pan[1] *= gain;
      if (b == 0)
      {
        lastPan[0] = pan[0];
        lastPan[1] = pan[1];
      }
      if (pan[0] != lastPan[0] || pan[1] != lastPan[1])
      {
        ++report.filterUpdates;
      }
      // Ramp the gains linearly over the crossfade (a hard step with crossfade 0).
      for (int i = 0; i < B; ++i)
      {
        const double w = params.crossfade > 0 ? std::min(1.0, (i + 0.5) / params.crossfade) : 1.0;
        outL[i] = static_cast<float>(in[i] * ((1.0 - w) * lastPan[0] + w * pan[0]));
        outR[i] = static_cast<float>(in[i] * ((1.0 - w) * lastPan[1] + w * pan[1]));
      }
      lastPan[0] = pan[0];
      lastPan[1] = pan[1];
    }
    std::copy(outL.begin(), outL.begin() + count, left.begin() + start);
    std::copy(outR.begin(), outR.begin() + count, right.begin() + start);
    ++report.blocks;
  }
  if (blocks == 0)
  {
    report.minDistance = report.maxDistance = 0.0;
  }
  if (progress)
  {
    progress(1.0);
  }
  return true;
}

double NormalizeChannels(const std::vector<std::vector<float>*>& channels,
  SynthParameters::Normalization normalization, double peakLevel)
{
  double peak = 0.0;
  for (std::vector<float>* c : channels)
  {
    for (float& x : *c)
    {
      if (!std::isfinite(x))
      {
        x = 0.0f;
      }
      peak = std::max(peak, static_cast<double>(std::abs(x)));
    }
  }
  double gain = 1.0;
  if (peak > 0.0)
  {
    if (normalization == SynthParameters::Peak || peak > peakLevel)
    {
      gain = peakLevel / peak;
    }
  }
  if (gain != 1.0)
  {
    // float rounding must not push a sample past the level
    float limit = static_cast<float>(peakLevel);
    if (limit > peakLevel)
    {
      limit = std::nextafter(limit, 0.0f);
    }
    for (std::vector<float>* c : channels)
    {
      for (float& x : *c)
      {
        x = std::clamp(static_cast<float>(x * gain), -limit, limit);
      }
    }
  }
  return gain;
}

} // namespace sonicvolume
