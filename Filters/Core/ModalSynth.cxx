// SonicVolume core: the synthesis of modes, paper section 3.4.2.
//
//   I(d) = sum_i A_i * M_i * env_i(d),   M_i = sin(2 pi f_i (t - t_i)),   A = A_ini exp(-m D)
//
// Semantics the header leaves open, decided here:
//
// BuildModes: see ModalModes.cxx.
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
//  - Timbre (Timbre.h): each mode sounds as one voice per partial p, of frequency r_p f,
//    amplitude A g a_p and rate k_i + c_p; everything below holds per partial voice (its own
//    life, ramps and tail). Sine's partial {1, 1, 0} multiplies by 1 and adds 0: exactly the
//    single-voice synthesis, bit for bit. Harmonic partials are not derived from the
//    fundamental's rotator (a Chebyshev recurrence would be cheaper but couples their errors):
//    each is a rotator of its own, one complex multiply per sample, no sin or exp per sample.
//  - Voices that cannot sound are skipped: key == SilentKey, frequency <= 0 or >= fs / 2 (it
//    would alias to a wrong pitch), duration <= 0, |amplitude| < 1e-30, onset past the end,
//    or an amplitude more than 1e30 times below the loudest mode.
//  - The tail criterion also ends a mode once |A_i| env_i would drop below 1e-30 of the
//    loudest mode (matters only for tailLevel == 0): no denormal arithmetic, ever.
//  - Only modes alive in the current block of 512 samples are touched. Each voice's oscillator
//    is a complex rotator (one multiply per sample) and its envelope a multiplicative
//    recurrence; with several partials, four voices are stepped together where all four are
//    past their ramps (Steady4: the same recurrences, their latencies overlapped); both are re-synchronised at every block from the exact phase (fractional
//    cycles with f / fs split in two doubles and an exact product, see CyclesAt) and
//    exp(), so the error never accumulates over more than 512 samples.
//  - maxAliveModes: the largest number of modes (not partials) sounding at one sample.
//  - Amplitudes are scaled by a power of two (exact) so the loudest is in [1, 2); samples are
//    accumulated in double per block, stored as float, and scaled at the end by the
//    normalisation gain. Limit with no scaling needed reproduces the double sum rounded once.
//  - progress(fraction) is called every 65536 samples (from sample 0 on); false aborts.
#include "ModalSynth.h"
#include "ModalSynthDetail.h"
#include "ModalSynthVoices.h"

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

constexpr std::int64_t BlockSize = 512;
constexpr std::int64_t ProgressInterval = 65536; // a multiple of BlockSize

using modal_detail::Fail;
using modal_detail::RenderBlockGrouped;
using modal_detail::RenderVoice;
using modal_detail::TwoPi;
using modal_detail::Voice;
using modal_detail::Str;
using modal_detail::TinyAmplitude;

struct Context
{
  double fs = 0.0;
  std::int64_t n = 0;
  double scale = 1.0;      // power of two applied to the amplitudes
  double timbreGain = 1.0; // g = 1 / sum |a_p| (TimbreGain)
  const SynthParameters* params = nullptr;
};

/// Sets up the voice of one partial of a mode; false when it makes no sound.
bool MakeVoice(const Mode& mode, const Partial& partial, const Context& ctx, Voice& v)
{
  const double fs = ctx.fs;
  const SynthParameters& p = *ctx.params;
  const double frequency = mode.frequency * partial.ratio;
  if (mode.key == SilentKey || !(frequency > 0.0) || !(frequency < 0.5 * fs) ||
    !(mode.duration > 0.0) || std::fabs(mode.amplitude) < TinyAmplitude)
  {
    return false;
  }
  const double amp = mode.amplitude * ctx.scale * (partial.amplitude * ctx.timbreGain);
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

  v.rh = frequency / fs;
  v.rl = std::fma(-v.rh, fs, frequency) / fs;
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
  k += partial.decay;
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

void CountAboveNyquist(
  const std::vector<Mode>& modes, double sampleRate, NyquistCount& count, const Timbre& timbre)
{
  count.partials = count.partials || timbre.partials.size() > 1;
  for (const Mode& m : modes)
  {
    if (m.key == SilentKey || !(m.duration > 0.0) || m.amplitude == 0.0)
    {
      continue;
    }
    for (const Partial& partial : timbre.partials)
    {
      if (partial.amplitude != 0.0)
      {
        ++count.sounding;
        count.above += m.frequency * partial.ratio >= 0.5 * sampleRate ? 1 : 0;
      }
    }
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
          << (count.partials ? " partials" : " modes") << " are at or above the Nyquist frequency (" << 0.5 * sampleRate
          << " Hz at SampleRate " << sampleRate << ") and are left out"
          << (count.above == count.sounding ? "; the audio is silent" : "");
  return message.str();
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

  std::string timbreError;
  if (!CheckTimbre(params.timbre, timbreError))
  {
    return Fail(error, timbreError);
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
  ctx.timbreGain = TimbreGain(params.timbre);
  const bool grouped = params.timbre.partials.size() > 1;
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
      // One voice per partial; the mode lives from their common first sample to the last end.
      std::int64_t modeStart = 0;
      std::int64_t modeEnd = -1;
      for (const Partial& partial : params.timbre.partials)
      {
        Voice v;
        if (MakeVoice(mode, partial, ctx, v))
        {
          modeStart = v.n0;
          modeEnd = std::max(modeEnd, v.end);
          active.push_back(v);
        }
      }
      if (modeEnd >= 0)
      {
        while (!ends.empty() && ends.top() <= modeStart)
        {
          ends.pop();
        }
        ends.push(modeEnd);
        report.maxAliveModes =
          std::max<std::int64_t>(report.maxAliveModes, static_cast<std::int64_t>(ends.size()));
      }
    }

    std::fill(acc.begin(), acc.end(), 0.0);
    if (grouped)
    {
      RenderBlockGrouped(active, b0, b1, acc.data());
    }
    // Sine: each voice rendered as it is visited, in this (swap-removal) order, as always.
    for (std::size_t i = 0; i < active.size();)
    {
      const Voice& v = active[i];
      if (!grouped)
      {
        RenderVoice(v, std::max(v.n0, b0), std::min(v.end, b1), b0, acc.data());
      }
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
