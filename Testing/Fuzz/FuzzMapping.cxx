// libFuzzer target for the auditory transfer function: ScaleMapping::Configure, Degree, Map,
// Threshold, ContinuousKey/ContinuousFrequency and the whole-array BulkMapper, with random
// scales (built-in, custom, invalid), octaves, tonics, A4, policies, ranges (random bits, huge,
// tiny, denormal, inverted, non-finite, degenerate) and values (random bits, specials, and the
// thresholds with their ulp neighbours). Built with clang++ -fsanitize=fuzzer,address,undefined
// (Testing/Fuzz/CMakeLists.txt); a crash, a sanitizer report or a broken invariant
// (__builtin_trap) fails.
//
// Invariants checked for every configured mapping:
//   - Configure fails with a message, or: N >= 1 keys in 0..127, finite positive frequencies;
//   - thresholds T(0..N) finite and non-decreasing, T(0) = f_min, T(N) = f_max;
//   - Degree(f) in [-1, N-1], and exact: T(n) <= f < T(n+1) inside the range (f = f_max in the
//     top degree; a degenerate range gives the tonic), the OutsideRange policy outside it;
//   - Map(f) = (degree, Keys[degree], Frequencies[degree] or the continuous frequency), finite;
//   - ContinuousKey inside [K_0, K_{N-1}] for values in the range, finite everywhere;
//   - BulkMapper on double and float arrays, with every combination of targets and at an
//     unaligned start, equals ScaleMapping::Map value by value, and counts what it should.
#include "BulkMapping.h"
#include "ScaleMapping.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{
void Require(bool condition)
{
  if (!condition)
  {
    __builtin_trap();
  }
}

bool SameDouble(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0 || (a == b);
}

double Special(FuzzedDataProvider& in)
{
  static const double table[] = { 0.0, -0.0, 1.0, -1.0, 0.5, 157.0, 1e-300, -1e-300, 1e-320,
    -1e-320, std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
    std::numeric_limits<double>::min(), -std::numeric_limits<double>::min(),
    std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 1.7e308, -1.7e308,
    1e306, -1e306, 3.4028234663852886e38, -3.4028234663852886e38, 3.4028235677973366e38,
    1.1754943508222875e-38, 1.401298464324817e-45, 16777217.0, 9007199254740993.0,
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::quiet_NaN() };
  return table[in.ConsumeIntegralInRange<std::size_t>(0, sizeof table / sizeof table[0] - 1)];
}

// A double from one of several families, so that the fuzzer reaches every regime quickly.
double AnyDouble(FuzzedDataProvider& in)
{
  switch (in.ConsumeIntegralInRange<int>(0, 4))
  {
    case 0:
      return Special(in);
    case 1:
    {
      const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    case 2:
      return static_cast<double>(in.ConsumeIntegralInRange<int>(-300, 300));
    case 3:
      return std::ldexp(in.ConsumeFloatingPointInRange<double>(-1.0, 1.0),
        in.ConsumeIntegralInRange<int>(-1074, 1023));
    default:
    {
      const std::uint32_t bits = in.ConsumeIntegral<std::uint32_t>();
      float f;
      std::memcpy(&f, &bits, sizeof f);
      return f;
    }
  }
}

// Steps `ulps` representable doubles away from x (towards +inf for positive counts).
double Nudge(double x, int ulps)
{
  for (int i = 0; i < ulps; ++i)
    x = std::nextafter(x, std::numeric_limits<double>::infinity());
  for (int i = 0; i > ulps; --i)
    x = std::nextafter(x, -std::numeric_limits<double>::infinity());
  return x;
}

void CheckBulk(const ScaleMapping& mapping, const std::vector<double>& values)
{
  const MappingParameters& p = mapping.Parameters();
  const std::size_t n = values.size();
  std::vector<float> floats(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    floats[i] = static_cast<float>(values[i]); // out-of-range doubles become +-inf floats
  }
  BulkMapper bulk(mapping);
  for (int kind = 0; kind < 2; ++kind)
  {
    for (int targets = 1; targets < 8; ++targets)
    {
      for (std::size_t start : { std::size_t(0), std::size_t(n > 3 ? 3 : 0) })
      {
        const std::size_t m = n - start;
        std::vector<std::int8_t> keys(m + 1, 99), degrees(m + 1, 99);
        std::vector<double> hz(m + 1, -7.0);
        BulkTargets out;
        out.keys = (targets & 1) ? keys.data() : nullptr;
        out.degrees = (targets & 2) ? degrees.data() : nullptr;
        out.frequencies = (targets & 4) ? hz.data() : nullptr;
        BulkCounts counts;
        if (kind == 0)
          bulk.Map(values.data() + start, m, out, counts);
        else
          bulk.Map(floats.data() + start, m, out, counts);
        std::int64_t outside = 0, nonFinite = 0;
        for (std::size_t i = 0; i < m; ++i)
        {
          const double f = kind == 0 ? values[start + i] : static_cast<double>(floats[start + i]);
          const Note note = mapping.Map(f);
          if (out.keys)
            Require(keys[i] == note.key);
          if (out.degrees)
            Require(degrees[i] == note.degree);
          if (out.frequencies)
            Require(SameDouble(hz[i], note.frequency));
          outside += !(f >= p.rangeMin && f <= p.rangeMax);
          nonFinite += !std::isfinite(f);
        }
        // Nothing written past the end.
        Require(keys[m] == 99 && degrees[m] == 99 && hz[m] == -7.0);
        Require(counts.notInRange == outside);
        Require(counts.nonFinite == nonFinite);
      }
    }
  }
}

void CheckMapping(const ScaleMapping& mapping, const std::vector<double>& values)
{
  const MappingParameters& p = mapping.Parameters();
  const int N = mapping.NumberOfDegrees();
  Require(N >= 1);
  Require(mapping.Keys().size() == static_cast<std::size_t>(N));
  Require(mapping.Frequencies().size() == static_cast<std::size_t>(N));
  for (int d = 0; d < N; ++d)
  {
    Require(mapping.Keys()[d] >= 0 && mapping.Keys()[d] <= 127);
    Require(d == 0 || mapping.Keys()[d] > mapping.Keys()[d - 1]);
    Require(std::isfinite(mapping.Frequencies()[d]) && mapping.Frequencies()[d] > 0.0);
  }
  Require(mapping.Threshold(0) == p.rangeMin);
  Require(mapping.Threshold(N) == p.rangeMax);
  for (int t = 0; t <= N; ++t)
  {
    Require(std::isfinite(mapping.Threshold(t)));
    Require(t == 0 || mapping.Threshold(t) >= mapping.Threshold(t - 1));
  }
  const double k0 = mapping.Keys().front();
  const double kTop = mapping.Keys().back();
  for (double f : values)
  {
    const int d = mapping.Degree(f);
    Require(d >= -1 && d <= N - 1);
    const bool inside = f >= p.rangeMin && f <= p.rangeMax;
    if (inside)
    {
      if (mapping.IsDegenerate())
      {
        Require(d == 0);
      }
      else
      {
        Require(d >= 0);
        Require(mapping.Threshold(d) <= f);
        Require(f < mapping.Threshold(d + 1) || (d == N - 1 && f == p.rangeMax));
      }
    }
    else
    {
      switch (p.outside)
      {
        case OutsideRange::Tonic:
          Require(d == 0);
          break;
        case OutsideRange::Silent:
          Require(d == SilentDegree);
          break;
        case OutsideRange::Clamp:
          Require(d == (f > p.rangeMax ? N - 1 : 0));
          break;
      }
    }
    const Note note = mapping.Map(f);
    Require(note.degree == d);
    Require(std::isfinite(note.frequency) && note.frequency >= 0.0);
    if (d < 0)
    {
      Require(note.key == SilentKey && note.frequency == 0.0);
    }
    else
    {
      Require(note.key == mapping.Keys()[d]);
      Require(p.continuousPitch ? SameDouble(note.frequency, mapping.ContinuousFrequency(f))
                                : SameDouble(note.frequency, mapping.Frequencies()[d]));
      Require(note.frequency > 0.0);
    }
    const double ck = mapping.ContinuousKey(f);
    Require(std::isfinite(ck));
    if (d < 0)
    {
      Require(ck == SilentKey);
    }
    else
    {
      // Linear between the tonic and the top key; a hair of rounding allowed.
      Require(ck >= k0 - 1e-9 && ck <= kTop + 1e-9);
    }
    const double cf = mapping.ContinuousFrequency(f);
    Require(std::isfinite(cf) && cf >= 0.0);
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  MappingParameters p;
  // 0..7 are the scales, 8 and -1 unknown ones that Configure must reject.
  p.scale = static_cast<Scale>(in.ConsumeIntegralInRange<int>(-1, 8));
  const int stepCount = in.ConsumeIntegralInRange<int>(0, 13);
  for (int i = 0; i < stepCount; ++i)
  {
    p.customSteps.push_back(in.ConsumeIntegralInRange<int>(-1, 13));
  }
  p.octaves = in.ConsumeIntegralInRange<int>(-1, 12);
  if (in.ConsumeBool())
  {
    p.octaves = in.ConsumeIntegral<int>(); // huge and negative counts too
  }
  p.tonicKey = in.ConsumeIntegralInRange<int>(-2, 130);
  p.outside = static_cast<OutsideRange>(in.ConsumeIntegralInRange<int>(0, 3));
  p.continuousPitch = in.ConsumeBool();
  p.a4Hz = in.ConsumeBool() ? AnyDouble(in) : in.ConsumeFloatingPointInRange<double>(1.0, 2000.0);
  // The range: two independent doubles, or a tiny range around one (a few ulps wide), or one
  // end the negated other (a symmetric, possibly overflowing range); then maybe inverted.
  const int rangeKind = in.ConsumeIntegralInRange<int>(0, 2);
  p.rangeMin = AnyDouble(in);
  if (rangeKind == 0)
    p.rangeMax = AnyDouble(in);
  else if (rangeKind == 1)
    p.rangeMax = Nudge(p.rangeMin, in.ConsumeIntegralInRange<int>(0, 40));
  else
    p.rangeMax = -p.rangeMin;
  if (in.ConsumeBool() && p.rangeMax < p.rangeMin)
  {
    std::swap(p.rangeMin, p.rangeMax); // mostly valid ranges; the rest tests the rejection
  }

  ScaleMapping mapping;
  std::string error;
  if (!mapping.Configure(p, error))
  {
    Require(!error.empty());
    return 0;
  }
  const int N = mapping.NumberOfDegrees();

  // Values: each a random double, a threshold, or a threshold a few ulps off.
  std::vector<double> values;
  while (in.remaining_bytes() > 0 && values.size() < 600)
  {
    switch (in.ConsumeIntegralInRange<int>(0, 2))
    {
      case 0:
        values.push_back(AnyDouble(in));
        break;
      case 1:
        values.push_back(mapping.Threshold(in.ConsumeIntegralInRange<int>(0, N)));
        break;
      default:
      {
        const double t = mapping.Threshold(in.ConsumeIntegralInRange<int>(0, N));
        values.push_back(Nudge(t, in.ConsumeIntegralInRange<int>(-3, 3)));
        break;
      }
    }
  }
  for (int t = 0; t <= N && values.size() < 700; ++t)
  {
    values.push_back(mapping.Threshold(t));
    values.push_back(Nudge(mapping.Threshold(t), -1));
    values.push_back(Nudge(mapping.Threshold(t), 1));
  }
  CheckMapping(mapping, values);
  CheckBulk(mapping, values);
  return 0;
}
