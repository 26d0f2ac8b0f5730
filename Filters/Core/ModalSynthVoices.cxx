// SonicVolume core: rendering the synthesiser's voices (ModalSynthVoices.h); the semantics
// are in ModalSynth.cxx's header comment.
#include "ModalSynthVoices.h"

#include <algorithm>
#include <cmath>

namespace sonicvolume
{
namespace modal_detail
{
namespace
{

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

/// A voice's oscillator and envelope while it is rendered: offset m, sin, cos, envelope.
struct VoiceState
{
  std::int64_t m = 0;
  double s = 0.0;
  double c = 1.0;
  double env = 1.0;
};

/// The exact state at absolute sample a: no error carried over between blocks.
VoiceState Begin(const Voice& v, std::int64_t a)
{
  VoiceState st;
  st.m = a - v.n0;
  const double angle = TwoPi * CyclesAt(v, st.m);
  st.s = std::sin(angle);
  st.c = std::cos(angle);
  st.env = std::exp(-v.kps * (static_cast<double>(st.m) + v.d));
  return st;
}

/// Adds the voice's samples from st.m up to (not including) offset `stop` to acc, with the
/// ramp gains (general) or without them (steady, only inside [mA, mR)).
void General(const Voice& v, VoiceState& st, std::int64_t stop, double* acc, std::int64_t blockStart)
{
  double* out = acc + (v.n0 + st.m - blockStart);
  for (; st.m < stop; ++st.m)
  {
    const double g = RampGain(v, static_cast<double>(st.m) + v.d);
    *out++ += v.amp * g * st.env * st.s;
    const double ns = st.s * v.cr + st.c * v.sr;
    st.c = st.c * v.cr - st.s * v.sr;
    st.s = ns;
    st.env *= v.q;
  }
}

/// General with the ramps' cosines by recurrence (rotators of step pi / Ta and -pi / Tr,
/// set exactly at the call's first sample; a ramp lasts a few hundred samples, so they drift
/// by ~1e-14 at most) instead of a cos() per sample: for timbres of several partials, where
/// every partial has its ramps. Sine keeps General, bit for bit.
void GeneralRecurrent(
  const Voice& v, VoiceState& st, std::int64_t stop, double* acc, std::int64_t blockStart)
{
  if (st.m >= stop)
  {
    return;
  }
  const double tau0 = static_cast<double>(st.m) + v.d;
  const double wa = v.taS > 0.0 ? Pi / v.taS : 0.0;
  const double wr = v.trS > 0.0 ? Pi / v.trS : 0.0;
  double ac = std::cos(wa * tau0), as = std::sin(wa * tau0);
  double rc = std::cos(wr * (v.lifeS - tau0)), rs = std::sin(wr * (v.lifeS - tau0));
  const double acr = std::cos(wa), asr = std::sin(wa), rcr = std::cos(wr), rsr = std::sin(wr);
  double* out = acc + (v.n0 + st.m - blockStart);
  for (; st.m < stop; ++st.m)
  {
    const double tauS = static_cast<double>(st.m) + v.d;
    double g = 1.0;
    if (tauS < v.taS)
    {
      g = tauS <= 0.0 ? 0.0 : 0.5 - 0.5 * ac;
    }
    const double remaining = v.lifeS - tauS;
    if (remaining < v.trS)
    {
      g *= remaining <= 0.0 ? 0.0 : 0.5 - 0.5 * rc;
    }
    *out++ += v.amp * g * st.env * st.s;
    const double ns = st.s * v.cr + st.c * v.sr;
    st.c = st.c * v.cr - st.s * v.sr;
    st.s = ns;
    st.env *= v.q;
    const double nac = ac * acr - as * asr; // attack angle + wa
    as = as * acr + ac * asr;
    ac = nac;
    const double nrc = rc * rcr + rs * rsr; // release angle - wr
    rs = rs * rcr - rc * rsr;
    rc = nrc;
  }
}

void Steady(const Voice& v, VoiceState& st, std::int64_t stop, double* acc, std::int64_t blockStart)
{
  double* out = acc + (v.n0 + st.m - blockStart);
  const double cr = v.cr, sr = v.sr, q = v.q, amp = v.amp;
  double s = st.s, c = st.c, env = st.env;
  std::int64_t m = st.m;
  for (; m < stop; ++m)
  {
    *out++ += amp * env * s;
    const double ns = s * cr + c * sr;
    c = c * cr - s * sr;
    s = ns;
    env *= q;
  }
  if (m > st.m)
  {
    st = VoiceState{ m, s, c, env };
  }
}

/// Renders the voice from st.m up to absolute sample nStop: ramps where they apply (by
/// recurrence with `recurrentRamps`).
void RenderUpTo(const Voice& v, VoiceState& st, std::int64_t nStop, double* acc,
  std::int64_t blockStart, bool recurrentRamps = false)
{
  const auto general = recurrentRamps ? GeneralRecurrent : General;
  const std::int64_t stop = nStop - v.n0;
  general(v, st, std::min(stop, v.mA), acc, blockStart);
  Steady(v, st, std::min(stop, v.mR), acc, blockStart);
  general(v, st, stop, acc, blockStart);
}

} // namespace

void RenderVoice(const Voice& v, std::int64_t a, std::int64_t b, std::int64_t blockStart,
  double* acc, bool recurrentRamps)
{
  VoiceState st = Begin(v, a);
  RenderUpTo(v, st, b, acc, blockStart, recurrentRamps);
}

namespace
{

/// Four voices over absolute samples [a, b), where all four are steady: the same arithmetic
/// per voice as Steady, but four independent recurrences per sample, so the processor
/// overlaps their latencies instead of waiting on one rotator at a time (the per-voice loop
/// is bound by the multiply-add latency of its rotator). Only for timbres of several
/// partials: the sum of four terms rounds differently from four additions, and Sine keeps
/// the old order bit for bit.
void Steady4(const Voice* const v[4], VoiceState* const st[4], std::int64_t a, std::int64_t b,
  double* acc, std::int64_t blockStart)
{
  double s[4], c[4], env[4], cr[4], sr[4], q[4], amp[4];
  for (int i = 0; i < 4; ++i)
  {
    s[i] = st[i]->s;
    c[i] = st[i]->c;
    env[i] = st[i]->env;
    cr[i] = v[i]->cr;
    sr[i] = v[i]->sr;
    q[i] = v[i]->q;
    amp[i] = v[i]->amp;
  }
  for (std::int64_t n = a; n < b; ++n)
  {
    double t[4];
    for (int i = 0; i < 4; ++i)
    {
      t[i] = amp[i] * env[i] * s[i];
      const double ns = s[i] * cr[i] + c[i] * sr[i];
      c[i] = c[i] * cr[i] - s[i] * sr[i];
      s[i] = ns;
      env[i] *= q[i];
    }
    acc[n - blockStart] += (t[0] + t[1]) + (t[2] + t[3]);
  }
  for (int i = 0; i < 4; ++i)
  {
    *st[i] = VoiceState{ st[i]->m + (b - a), s[i], c[i], env[i] };
  }
}

} // namespace

/// Renders the active voices' samples in block [b0, b1) for a timbre of several partials:
/// four voices at a time over the part of the block where all four are steady, the rest
/// (ramps, the last voices) one by one.
void RenderBlockGrouped(const std::vector<Voice>& active, std::int64_t b0, std::int64_t b1, double* acc)
{
  std::size_t i = 0;
  for (; i + 4 <= active.size(); i += 4)
  {
    const Voice* v[4];
    VoiceState states[4];
    VoiceState* st[4];
    std::int64_t a = b0, b = b1; // the common steady range, absolute
    for (int k = 0; k < 4; ++k)
    {
      v[k] = &active[i + k];
      st[k] = &states[k];
      a = std::max({ a, v[k]->n0, v[k]->n0 + v[k]->mA });
      b = std::min({ b, v[k]->end, v[k]->n0 + v[k]->mR });
    }
    if (!(a < b))
    {
      for (int k = 0; k < 4; ++k)
      {
        RenderVoice(*v[k], std::max(v[k]->n0, b0), std::min(v[k]->end, b1), b0, acc, true);
      }
      continue;
    }
    for (int k = 0; k < 4; ++k) // a is at or after each start and before each end
    {
      states[k] = Begin(*v[k], std::max(v[k]->n0, b0));
      RenderUpTo(*v[k], states[k], a, acc, b0, true);
    }
    Steady4(v, st, a, b, acc, b0);
    for (int k = 0; k < 4; ++k)
    {
      RenderUpTo(*v[k], states[k], std::min(v[k]->end, b1), acc, b0, true);
    }
  }
  for (; i < active.size(); ++i)
  {
    const Voice& v = active[i];
    RenderVoice(v, std::max(v.n0, b0), std::min(v.end, b1), b0, acc, true);
  }
}

} // namespace modal_detail
} // namespace sonicvolume
