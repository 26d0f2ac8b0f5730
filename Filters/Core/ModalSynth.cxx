// SonicVolume core: modes from modal areas and their synthesis, paper section 3.4.2.
//
//   I(d) = sum_i A_i * M_i * env_i(d),   M_i = sin(2 pi f_i (t - t_i)),   A = A_ini exp(-m D)
//
// Semantics the header leaves open, decided here:
//
// BuildModes
//  - Areas must be sorted by start, finite, with end >= start and inside [entry, exit] (a
//    relative tolerance of 1e-9 of the ray's extent is accepted and clamped away).
//  - Onset: ScanSpeed t_i = (start - entry) / speed; TotalDuration
//    t_i = (start - entry) / (exit - entry) * totalDuration. Duration: time to the next area's
//    onset; the last one to the exit's time. Equal starts give a duration of 0 (no sound).
//  - Silent areas (key == SilentKey) keep their onset and duration, get amplitude 0 and
//    frequency 0. For Compositing they are transparent (they have no degree, so no opacity).
//  - Absorption: A_i = A_ini * exp(-m * (D_i - entry)), D_i = the area's start, with origin
//    DataEntry (an area at the entry point gets A_ini whatever m is); A_i = A_ini *
//    exp(-m * D_i), D_i from Point1, with origin RayStart (the paper's). Compositing does
//    not apply m (the opacity function is the whole amplitude model there).
//  - Any amplitude below 1e-30 is flushed to exactly 0 (no denormals downstream).
//
// Synthesize
//  - N = ceil(totalDuration * sampleRate). Mode i starts at sample n0 = ceil(t_i * fs) with
//    M_i(n) = sin(2 pi f_i (n / fs - t_i)): phase 0 at the exact (fractional) onset time.
//  - env_i(tau) = exp(-k_i tau), tau = t - t_i: ExponentialInTime k_i = dur_i (numerically,
//    1/s), NonOverlapping k_i = -ln(decayLevel) / dur_i, Paper k_i = durationDistance * v
//    (from exp(dur_i (D_i - d)) with d - D_i = v tau, v the mode's distancePerSecond). A
//    mode whose k_i is not a finite number >= 0 is skipped.
//  - Life: a mode lives until env_i = tailLevel, or until the end of the buffer (time N / fs),
//    whichever comes first; L_i is that life in seconds. The gain is
//      att(tau) * rel(tau) * env_i(tau),
//    att a raised-cosine rise over Ta = min(attack, dur_i / 4, L_i / 2), rel a raised-cosine
//    fall over Tr = min(release, L_i / 2) that reaches 0 exactly at L_i. So the mode is faded
//    out by the time its envelope reaches tailLevel (or by the end of the buffer): no step
//    anywhere unless attack or release is 0.
//  - Modes that cannot sound are skipped: key == SilentKey, frequency <= 0 or >= fs / 2 (it
//    would alias to a wrong pitch), duration <= 0, |amplitude| < 1e-30, onset past the end,
//    or an amplitude more than 1e30 times below the loudest mode.
//  - The tail criterion also ends a mode once |A_i| env_i would drop below 1e-30 of the
//    loudest mode (matters only for tailLevel == 0): no denormal arithmetic, ever.
//  - Only modes alive in the current block of 512 samples are touched. Each mode's oscillator
//    is a complex rotator (one multiply per sample) and its envelope a multiplicative
//    recurrence; both are re-synchronised at every block from the exact phase (fractional
//    cycles with f / fs split in two doubles and an exact product, see CyclesAt) and
//    exp(), so the error never accumulates over more than 512 samples.
//  - maxAliveModes: the largest number of modes sounding at one sample.
//  - Amplitudes are scaled by a power of two (exact) so the loudest is in [1, 2); samples are
//    accumulated in double per block, stored as float, and scaled at the end by the
//    normalisation gain. Limit with no scaling needed reproduces the double sum rounded once.
//  - progress(fraction) is called every 65536 samples (from sample 0 on); false aborts.
#include "ModalSynth.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <functional>
#include <limits>
#include <new>
#include <numeric>
#include <queue>
#include <sstream>

namespace sonicvolume
{

namespace
{

constexpr double TinyAmplitude = 1e-30;
constexpr double Pi = 3.14159265358979323846264338327950288;
constexpr double TwoPi = 6.28318530717958647692528676655900577;
constexpr std::int64_t BlockSize = 512;
constexpr std::int64_t ProgressInterval = 65536; // a multiple of BlockSize

std::string Str(double v)
{
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

bool Fail(std::string& error, const std::string& message)
{
  error = message;
  return false;
}

double FlushTiny(double a)
{
  return std::fabs(a) < TinyAmplitude ? 0.0 : a;
}

bool ValidateOpacity(const OpacityFunction& f, std::string& error)
{
  if (f.x.size() != f.alpha.size())
  {
    return Fail(error,
      "the opacity function has " + std::to_string(f.x.size()) + " x values but " +
        std::to_string(f.alpha.size()) + " alpha values; they must pair up");
  }
  if (!(std::isfinite(f.unitDistance) && f.unitDistance > 0.0))
  {
    return Fail(error,
      "the opacity unit distance must be a positive finite length (got " + Str(f.unitDistance) +
        ")");
  }
  for (std::size_t i = 0; i < f.x.size(); ++i)
  {
    if (!std::isfinite(f.x[i]))
    {
      return Fail(error, "opacity point " + std::to_string(i) + " has a non-finite x");
    }
    if (i > 0 && f.x[i] < f.x[i - 1])
    {
      return Fail(error,
        "the opacity function's x values must be sorted ascending, but point " +
          std::to_string(i) + " (x = " + Str(f.x[i]) + ") comes after x = " + Str(f.x[i - 1]));
    }
    if (!(f.alpha[i] >= 0.0 && f.alpha[i] <= 1.0)) // false for NaN
    {
      return Fail(error,
        "opacity point " + std::to_string(i) + " has alpha = " + Str(f.alpha[i]) +
          ", outside [0, 1]");
    }
  }
  return true;
}

/// One sounding mode while it is alive. Times in samples, relative to the mode's first sample
/// n0 (offset m = n - n0); tau_samples(m) = m + d is the time since the exact onset.
struct Voice
{
  std::int64_t n0 = 0;  // first sample
  std::int64_t end = 0; // one past the last sample (absolute)
  double d = 0.0;       // n0 - exact onset sample, in [0, 1) up to rounding
  double rh = 0.0;      // f / fs = rh + rl (rl the rounding error of rh)
  double rl = 0.0;
  double c0 = 0.0;      // cycles elapsed at m = 0: (f / fs) * d
  double cr = 1.0;      // rotator step cos(2 pi f / fs), sin(2 pi f / fs)
  double sr = 0.0;
  double kps = 0.0;     // envelope decay per sample, k / fs
  double q = 1.0;       // exp(-kps)
  double amp = 0.0;     // amplitude (scaled so that the loudest mode is in [1, 2))
  double taS = 0.0;     // attack, release and life in samples
  double trS = 0.0;
  double lifeS = 0.0;
  std::int64_t mA = 0;  // [mA, mR): offsets certainly outside both ramps (steady loop)
  std::int64_t mR = 0;
};

/// Fractional cycles of the oscillator at offset m: frac((f / fs) * (m + d)). The product
/// rh * m is split exactly (fma) into p + e, and frac(p) is exact, so the result keeps full
/// double precision for any m below 2^53 (about 6e-17 cycles instead of m * 1e-16).
double CyclesAt(const Voice& v, std::int64_t m)
{
  const double md = static_cast<double>(m);
  const double p = v.rh * md;
  const double e = std::fma(v.rh, md, -p);
  const double pf = p - std::floor(p);
  double c = pf + (e + (v.rl * md + v.c0));
  c -= std::floor(c);
  return c;
}

/// Gain of the raised-cosine ramps at tau (samples since the exact onset).
inline double RampGain(const Voice& v, double tauS)
{
  double g = 1.0;
  if (tauS < v.taS)
  {
    g = tauS <= 0.0 ? 0.0 : 0.5 - 0.5 * std::cos(Pi * tauS / v.taS);
  }
  const double remaining = v.lifeS - tauS;
  if (remaining < v.trS)
  {
    g *= remaining <= 0.0 ? 0.0 : 0.5 - 0.5 * std::cos(Pi * remaining / v.trS);
  }
  return g;
}

/// Adds the voice's samples in [a, b) (absolute, within its life) to acc[a - blockStart ...].
void RenderVoice(const Voice& v, std::int64_t a, std::int64_t b, std::int64_t blockStart, double* acc)
{
  std::int64_t m = a - v.n0;
  const std::int64_t mEnd = b - v.n0;
  // Exact state at the first sample of this block: no error carried over between blocks.
  const double angle = TwoPi * CyclesAt(v, m);
  double s = std::sin(angle);
  double c = std::cos(angle);
  double env = std::exp(-v.kps * (static_cast<double>(m) + v.d));
  const double cr = v.cr;
  const double sr = v.sr;
  const double q = v.q;
  double* out = acc + (a - blockStart);

  auto general = [&](std::int64_t stop)
  {
    for (; m < stop; ++m)
    {
      const double g = RampGain(v, static_cast<double>(m) + v.d);
      *out++ += v.amp * g * env * s;
      const double ns = s * cr + c * sr;
      c = c * cr - s * sr;
      s = ns;
      env *= q;
    }
  };
  general(std::min(mEnd, v.mA));
  const std::int64_t steadyEnd = std::min(mEnd, v.mR);
  const double amp = v.amp;
  for (; m < steadyEnd; ++m)
  {
    *out++ += amp * env * s;
    const double ns = s * cr + c * sr;
    c = c * cr - s * sr;
    s = ns;
    env *= q;
  }
  general(mEnd);
}

struct Context
{
  double fs = 0.0;
  std::int64_t n = 0;
  double scale = 1.0; // power of two applied to the amplitudes
  const SynthParameters* params = nullptr;
};

/// Sets up a voice for a mode; false when the mode makes no sound.
bool MakeVoice(const Mode& mode, const Context& ctx, Voice& v)
{
  const double fs = ctx.fs;
  const SynthParameters& p = *ctx.params;
  if (mode.key == SilentKey || !(mode.frequency > 0.0) || !(mode.frequency < 0.5 * fs) ||
    !(mode.duration > 0.0) || std::fabs(mode.amplitude) < TinyAmplitude)
  {
    return false;
  }
  const double amp = mode.amplitude * ctx.scale;
  if (std::fabs(amp) < TinyAmplitude)
  {
    return false; // more than 1e30 below the loudest mode
  }
  // Exact onset in samples s + se (two-product), first sample n0 = ceil(s).
  const double s = mode.onset * fs;
  const double se = std::fma(mode.onset, fs, -s);
  const double n0d = std::ceil(s);
  if (!(n0d < static_cast<double>(ctx.n)))
  {
    return false;
  }
  v.n0 = static_cast<std::int64_t>(n0d);
  v.d = (n0d - s) - se;

  v.rh = mode.frequency / fs;
  v.rl = std::fma(-v.rh, fs, mode.frequency) / fs;
  v.c0 = v.rh * v.d + v.rl * v.d;
  v.cr = std::cos(TwoPi * v.rh);
  v.sr = std::sin(TwoPi * v.rh);

  double k = -std::log(p.decayLevel) / mode.duration;
  if (p.envelope == SynthParameters::ExponentialInTime)
  {
    k = mode.duration;
  }
  else if (p.envelope == SynthParameters::Paper)
  {
    k = mode.durationDistance * mode.distancePerSecond;
  }
  if (!(std::isfinite(k) && k >= 0.0))
  {
    return false; // a hand-made mode with a NaN or negative distance: it cannot sound
  }
  v.kps = k / fs;
  v.q = std::exp(-v.kps);
  v.amp = amp;

  // Life: until env = tail (tail never below 1e-30 of the loudest mode), or the buffer's end.
  const double tail = std::max(p.tailLevel, TinyAmplitude / std::fabs(amp));
  const double bufferLifeS = static_cast<double>(ctx.n - v.n0) + v.d;
  double lifeS = bufferLifeS;
  if (tail > 0.0 && v.kps > 0.0)
  {
    const double tailLifeS = -std::log(tail) / v.kps;
    lifeS = std::min(lifeS, tailLifeS);
  }
  const double mEndD = std::ceil(lifeS - v.d); // first offset with tau >= life
  const double maxM = static_cast<double>(ctx.n - v.n0);
  const std::int64_t mEnd = mEndD < maxM ? static_cast<std::int64_t>(std::max(mEndD, 0.0))
                                         : ctx.n - v.n0;
  if (mEnd <= 0)
  {
    return false;
  }
  v.end = v.n0 + mEnd;
  v.lifeS = lifeS;
  v.taS = std::min({ p.attack * fs, mode.duration * fs / 4.0, lifeS / 2.0 });
  v.trS = std::min(p.release * fs, lifeS / 2.0);
  // Conservative bounds of the ramp-free offsets; RampGain decides exactly in between.
  const double mA = std::ceil(v.taS - v.d) + 1.0;
  const double mR = std::floor(lifeS - v.trS - v.d) - 1.0;
  v.mA = static_cast<std::int64_t>(std::min(std::max(mA, 0.0), static_cast<double>(mEnd)));
  v.mR = static_cast<std::int64_t>(std::min(std::max(mR, 0.0), static_cast<double>(mEnd)));
  v.mR = std::max(v.mR, v.mA);
  return true;
}

} // namespace

double OpacityFunction::Evaluate(double value) const
{
  const std::size_t n = std::min(this->x.size(), this->alpha.size());
  if (n == 0 || std::isnan(value))
  {
    return 0.0; // NaN has no opacity: transparent
  }
  if (value <= this->x[0])
  {
    return this->alpha[0];
  }
  if (value >= this->x[n - 1])
  {
    return this->alpha[n - 1];
  }
  const auto first = this->x.begin();
  const std::size_t j = static_cast<std::size_t>(std::upper_bound(first, first + n, value) - first);
  const std::size_t i = j - 1; // x[i] <= value < x[j], so x[j] > x[i]
  const double t = (value - this->x[i]) / (this->x[j] - this->x[i]);
  return this->alpha[i] + t * (this->alpha[j] - this->alpha[i]);
}

bool BuildModes(const std::vector<ModalArea>& areas, const ScaleMapping& mapping, double entry,
  double exit, const TimeMapping& time, const AmplitudeModel& amplitude, std::vector<Mode>& modes,
  std::string& error)
{
  modes.clear();
  error.clear();
  if (!std::isfinite(entry) || !std::isfinite(exit))
  {
    return Fail(error,
      "the ray's entry and exit distances must be finite (got entry " + Str(entry) + ", exit " +
        Str(exit) + ")");
  }
  if (!(exit > entry))
  {
    return Fail(error,
      "the exit distance (" + Str(exit) + ") must be greater than the entry distance (" +
        Str(entry) + "): the ray has no extent inside the data");
  }
  const double extent = exit - entry;
  if (!std::isfinite(extent))
  {
    return Fail(error, "the ray's extent inside the data overflows");
  }

  double totalSeconds = 0.0;
  switch (time.mode)
  {
    case TimeMapping::ScanSpeed:
      if (!(std::isfinite(time.speed) && time.speed > 0.0))
      {
        return Fail(error,
          "the scan speed must be a positive finite number of world units per second (got " +
            Str(time.speed) + ")");
      }
      totalSeconds = extent / time.speed;
      break;
    case TimeMapping::TotalDuration:
      if (!(std::isfinite(time.totalDuration) && time.totalDuration > 0.0))
      {
        return Fail(error,
          "the total duration must be a positive finite number of seconds (got " +
            Str(time.totalDuration) + ")");
      }
      totalSeconds = time.totalDuration;
      break;
    default:
      return Fail(error, "unknown time mapping mode " + std::to_string(static_cast<int>(time.mode)));
  }
  if (!(std::isfinite(totalSeconds) && totalSeconds > 0.0))
  {
    return Fail(error,
      "the scan would last " + Str(totalSeconds) + " s (extent " + Str(extent) + " at speed " +
        Str(time.speed) + "); choose another scan speed");
  }

  if (!(std::isfinite(amplitude.initialAmplitude) && amplitude.initialAmplitude >= 0.0))
  {
    return Fail(error,
      "the initial amplitude must be finite and >= 0 (got " + Str(amplitude.initialAmplitude) +
        ")");
  }
  switch (amplitude.mode)
  {
    case AmplitudeModel::Absorption:
      if (!(std::isfinite(amplitude.absorption) && amplitude.absorption >= 0.0))
      {
        return Fail(error,
          "the absorption coefficient m must be finite and >= 0 (got " + Str(amplitude.absorption) +
            ")");
      }
      if (amplitude.origin != AmplitudeModel::DataEntry && amplitude.origin != AmplitudeModel::RayStart)
      {
        return Fail(error,
          "unknown absorption origin " + std::to_string(static_cast<int>(amplitude.origin)));
      }
      break;
    case AmplitudeModel::Compositing:
      if (!ValidateOpacity(amplitude.opacity, error))
      {
        return false;
      }
      break;
    default:
      return Fail(
        error, "unknown amplitude model " + std::to_string(static_cast<int>(amplitude.mode)));
  }

  const double tolerance = 1e-9 * (std::fabs(entry) + std::fabs(exit) + extent);
  for (std::size_t i = 0; i < areas.size(); ++i)
  {
    const ModalArea& a = areas[i];
    const std::string which = "modal area " + std::to_string(i);
    if (!std::isfinite(a.start) || !std::isfinite(a.end))
    {
      return Fail(error, which + " has a non-finite start or end");
    }
    if (a.end < a.start)
    {
      return Fail(error,
        which + " ends (" + Str(a.end) + ") before it starts (" + Str(a.start) + ")");
    }
    if (i > 0 && a.start < areas[i - 1].start)
    {
      return Fail(error,
        which + " starts at " + Str(a.start) + ", before the previous area (" +
          Str(areas[i - 1].start) + "): areas must be sorted along the ray");
    }
    if (a.start < entry - tolerance || a.end > exit + tolerance)
    {
      return Fail(error,
        which + " [" + Str(a.start) + ", " + Str(a.end) + "] lies outside the ray's extent [" +
          Str(entry) + ", " + Str(exit) + "]");
    }
    if (a.key != SilentKey && !(std::isfinite(a.frequency) && a.frequency >= 0.0))
    {
      return Fail(error, which + " has an invalid frequency " + Str(a.frequency));
    }
  }

  try
  {
    modes.resize(areas.size());
  }
  catch (const std::bad_alloc&)
  {
    modes.clear();
    return Fail(error, "out of memory for " + std::to_string(areas.size()) + " modes");
  }

  const double m = amplitude.absorption;
  const double a0 = amplitude.initialAmplitude;
  double accumulated = 0.0; // front-to-back accumulated opacity (eq. 3)
  for (std::size_t i = 0; i < areas.size(); ++i)
  {
    const ModalArea& a = areas[i];
    Mode& mode = modes[i];
    const double start = std::min(std::max(a.start, entry), exit);
    const double end = std::min(std::max(a.end, start), exit);
    const bool silent = a.key == SilentKey;
    mode.distance = a.start;
    mode.length = end - start;
    mode.degree = a.degree;
    mode.key = a.key;
    mode.frequency = silent ? 0.0 : a.frequency;
    if (time.mode == TimeMapping::ScanSpeed)
    {
      mode.onset = (start - entry) / time.speed;
    }
    else
    {
      mode.onset = (start - entry) / extent * time.totalDuration;
    }
    mode.onset = std::min(mode.onset, totalSeconds);

    double amp = 0.0;
    if (!silent)
    {
      if (amplitude.mode == AmplitudeModel::Absorption)
      {
        // m * distance may overflow to +inf: exp(-inf) = 0, never NaN (m and distance >= 0).
        const double absorbed = amplitude.origin == AmplitudeModel::RayStart ? start : start - entry;
        amp = a0 * std::exp(-(m * absorbed));
      }
      else
      {
        const double centre = 0.5 * (mapping.Threshold(a.degree) + mapping.Threshold(a.degree + 1));
        const double alpha = std::min(std::max(amplitude.opacity.Evaluate(centre), 0.0), 1.0);
        const double units = mode.length / amplitude.opacity.unitDistance;
        // alpha_area = 1 - (1 - alpha)^units, via expm1/log1p for small alphas and lengths.
        double alphaArea = 0.0;
        if (units > 0.0 && alpha > 0.0)
        {
          alphaArea = alpha >= 1.0 ? 1.0 : -std::expm1(units * std::log1p(-alpha));
        }
        alphaArea = std::min(std::max(alphaArea, 0.0), 1.0);
        amp = a0 * alphaArea * (1.0 - accumulated);
        accumulated += alphaArea * (1.0 - accumulated);
      }
    }
    mode.amplitude = FlushTiny(amp);
  }
  const double distancePerSecond = DistancePerSecond(time, entry, exit); // one per ray
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const double next = i + 1 < modes.size() ? modes[i + 1].onset : totalSeconds;
    modes[i].duration = std::max(0.0, next - modes[i].onset);
    const double here = std::min(std::max(modes[i].distance, entry), exit);
    const double nextStart =
      i + 1 < modes.size() ? std::min(std::max(modes[i + 1].distance, entry), exit) : exit;
    modes[i].durationDistance = std::max(0.0, nextStart - here);
    modes[i].distancePerSecond = distancePerSecond;
  }
  return true;
}

void CountAboveNyquist(const std::vector<Mode>& modes, double sampleRate, NyquistCount& count)
{
  for (const Mode& m : modes)
  {
    if (m.key == SilentKey || !(m.duration > 0.0) || m.amplitude == 0.0)
    {
      continue;
    }
    ++count.sounding;
    count.above += m.frequency >= 0.5 * sampleRate ? 1 : 0;
  }
}

std::string NyquistMessage(const NyquistCount& count, double sampleRate)
{
  if (count.above == 0)
  {
    return std::string();
  }
  std::ostringstream message;
  message << count.above << " of " << count.sounding
          << " modes are at or above the Nyquist frequency (" << 0.5 * sampleRate
          << " Hz at SampleRate " << sampleRate << ") and are left out"
          << (count.above == count.sounding ? "; the audio is silent" : "");
  return message.str();
}

double DistancePerSecond(const TimeMapping& time, double entry, double exit)
{
  return time.mode == TimeMapping::ScanSpeed ? time.speed : (exit - entry) / time.totalDuration;
}

bool Synthesize(const std::vector<Mode>& modes, double totalDuration, const SynthParameters& params,
  std::vector<float>& samples, SynthReport& report, std::string& error,
  const ProgressCallback& progress)
{
  samples.clear();
  report = SynthReport{};
  error.clear();

  const double fs = params.sampleRate;
  if (!(std::isfinite(fs) && fs > 0.0))
  {
    return Fail(error, "the sample rate must be a positive finite number of Hz (got " + Str(fs) + ")");
  }
  if (!(std::isfinite(totalDuration) && totalDuration > 0.0))
  {
    return Fail(error,
      "the audio duration must be a positive finite number of seconds (got " + Str(totalDuration) +
        ")");
  }
  if (params.maxSamples <= 0)
  {
    return Fail(error,
      "the sample limit must be positive (got " + std::to_string(params.maxSamples) + ")");
  }
  if (params.envelope != SynthParameters::ExponentialInTime &&
    params.envelope != SynthParameters::NonOverlapping && params.envelope != SynthParameters::Paper)
  {
    return Fail(error, "unknown envelope " + std::to_string(static_cast<int>(params.envelope)));
  }
  if (params.normalization != SynthParameters::Peak && params.normalization != SynthParameters::Limit)
  {
    return Fail(
      error, "unknown normalisation " + std::to_string(static_cast<int>(params.normalization)));
  }
  if (!(params.decayLevel > 0.0 && params.decayLevel < 1.0))
  {
    return Fail(error, "the decay level must be in (0, 1) (got " + Str(params.decayLevel) + ")");
  }

  if (!(std::isfinite(params.attack) && params.attack >= 0.0) ||
    !(std::isfinite(params.release) && params.release >= 0.0))
  {
    return Fail(error,
      "attack and release must be finite and >= 0 seconds (got " + Str(params.attack) + ", " +
        Str(params.release) + ")");
  }
  if (!(params.tailLevel >= 0.0 && params.tailLevel < 1.0))
  {
    return Fail(error, "the tail level must be in [0, 1) (got " + Str(params.tailLevel) + ")");
  }
  if (!(params.peakLevel > 0.0 && params.peakLevel <= 1.0))
  {
    return Fail(error, "the peak level must be in (0, 1] (got " + Str(params.peakLevel) + ")");
  }

  const double needed = std::ceil(totalDuration * fs);
  if (!(needed <= static_cast<double>(params.maxSamples)))
  {
    std::ostringstream os;
    os.precision(15);
    os << "the audio would need " << needed << " samples (" << totalDuration << " s at " << fs
       << " Hz), more than the limit " << params.maxSamples
       << "; shorten the scan or raise the limit";
    return Fail(error, os.str());
  }
  const std::int64_t n = std::max<std::int64_t>(1, static_cast<std::int64_t>(needed));

  double maxAmplitude = 0.0;
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const Mode& mode = modes[i];
    const std::string which = "mode " + std::to_string(i);
    if (!(std::isfinite(mode.onset) && mode.onset >= 0.0))
    {
      return Fail(error, which + " has an invalid onset " + Str(mode.onset) + " s");
    }
    if (!(std::isfinite(mode.duration) && mode.duration >= 0.0))
    {
      return Fail(error, which + " has an invalid duration " + Str(mode.duration) + " s");
    }
    if (!(std::isfinite(mode.frequency) && mode.frequency >= 0.0))
    {
      return Fail(error, which + " has an invalid frequency " + Str(mode.frequency) + " Hz");
    }
    if (!std::isfinite(mode.amplitude))
    {
      return Fail(error, which + " has a non-finite amplitude");
    }
    if (mode.key != SilentKey && std::fabs(mode.amplitude) >= TinyAmplitude)
    {
      maxAmplitude = std::max(maxAmplitude, std::fabs(mode.amplitude));
    }
  }

  try
  {
    samples.assign(static_cast<std::size_t>(n), 0.0f);
  }
  catch (const std::bad_alloc&)
  {
    samples.clear();
    return Fail(error, "out of memory for " + std::to_string(n) + " samples");
  }
  report.samples = n;

  Context ctx;
  ctx.fs = fs;
  ctx.n = n;
  ctx.params = &params;
  ctx.scale = maxAmplitude > 0.0 ? std::ldexp(1.0, -std::ilogb(maxAmplitude)) : 1.0;

  // Visit modes by onset; most callers pass them sorted, then no index is needed.
  const auto byOnset = [&modes](std::size_t a, std::size_t b)
  { return modes[a].onset < modes[b].onset; };
  std::vector<std::size_t> order;
  const bool sorted = std::is_sorted(modes.begin(), modes.end(),
    [](const Mode& a, const Mode& b) { return a.onset < b.onset; });
  if (!sorted)
  {
    try
    {
      order.resize(modes.size());
    }
    catch (const std::bad_alloc&)
    {
      samples.clear();
      return Fail(error, "out of memory for sorting " + std::to_string(modes.size()) + " modes");
    }
    std::iota(order.begin(), order.end(), std::size_t{ 0 });
    std::stable_sort(order.begin(), order.end(), byOnset);
  }

  std::vector<Voice> active;
  std::priority_queue<std::int64_t, std::vector<std::int64_t>, std::greater<std::int64_t>> ends;
  std::vector<double> acc(static_cast<std::size_t>(BlockSize));
  std::size_t next = 0;
  double peakScaled = 0.0;

  for (std::int64_t b0 = 0; b0 < n; b0 += BlockSize)
  {
    if (progress && b0 % ProgressInterval == 0)
    {
      if (!progress(static_cast<double>(b0) / static_cast<double>(n)))
      {
        samples.clear();
        report.aborted = true;
        return Fail(error, "aborted");
      }
    }
    const std::int64_t b1 = std::min(n, b0 + BlockSize);

    // Onsets that pass in this block join the active list.
    while (next < modes.size())
    {
      const Mode& mode = modes[sorted ? next : order[next]];
      if (!(std::ceil(mode.onset * fs) < static_cast<double>(b1)))
      {
        break;
      }
      ++next;
      Voice v;
      if (MakeVoice(mode, ctx, v))
      {
        while (!ends.empty() && ends.top() <= v.n0)
        {
          ends.pop();
        }
        ends.push(v.end);
        report.maxAliveModes =
          std::max<std::int64_t>(report.maxAliveModes, static_cast<std::int64_t>(ends.size()));
        active.push_back(v);
      }
    }

    std::fill(acc.begin(), acc.end(), 0.0);
    for (std::size_t i = 0; i < active.size();)
    {
      const Voice& v = active[i];
      RenderVoice(v, std::max(v.n0, b0), std::min(v.end, b1), b0, acc.data());
      if (v.end <= b1)
      {
        active[i] = active.back(); // its life ended: drop it
        active.pop_back();
      }
      else
      {
        ++i;
      }
    }

    float* out = samples.data() + b0;
    for (std::int64_t j = 0; j < b1 - b0; ++j)
    {
      const double x = acc[static_cast<std::size_t>(j)];
      const double ax = std::fabs(x);
      peakScaled = std::max(peakScaled, ax);
      out[j] = ax < TinyAmplitude ? 0.0f : static_cast<float>(x);
    }
  }

  // Normalisation. peakScaled is the peak of the scaled sum; the true peak is peakScaled / scale.
  const double peak = peakScaled / ctx.scale;
  report.peakBeforeNormalization = peak;
  double factor = 1.0 / ctx.scale; // undoes the exact power-of-two scale: gain 1
  report.gain = 1.0;
  if (peakScaled > 0.0 &&
    (params.normalization == SynthParameters::Peak || peak > params.peakLevel))
  {
    factor = params.peakLevel / peakScaled;
    report.gain = factor * ctx.scale;
  }
  // The largest float not above peakLevel, so that |x| <= peakLevel holds in double too.
  float limit = static_cast<float>(params.peakLevel);
  if (static_cast<double>(limit) > params.peakLevel)
  {
    limit = std::nextafter(limit, 0.0f);
  }
  for (float& x : samples)
  {
    float y = static_cast<float>(static_cast<double>(x) * factor);
    if (!(std::fabs(y) >= FLT_MIN))
    {
      y = 0.0f; // flush float denormals (and, defensively, anything non-finite would be NaN here)
    }
    x = std::min(std::max(y, -limit), limit);
  }
  return true;
}

} // namespace sonicvolume
