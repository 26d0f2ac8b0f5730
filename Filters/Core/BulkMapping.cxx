#include "BulkMapping.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

// The comparison loops are compiled for AVX-512, AVX2 and the x86-64 baseline, and the loader
// picks the best the processor has (GCC function multi-versioning): a plugin built once runs
// at full width on the machine it lands on without -march=native.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define SONIC_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define SONIC_VECTOR_CLONES
#endif

namespace sonicvolume
{
namespace
{

// Values per chunk: the accumulators stay in L1 while every threshold passes over them.
constexpr int Chunk = 256;

// The smallest float >= d, and the largest float <= d: for a float f, f >= d exactly when
// f >= RoundUp(d), and f <= d exactly when f <= RoundDown(d).
float RoundUp(double d)
{
  float f = static_cast<float>(d);
  if (static_cast<double>(f) < d)
  {
    f = std::nextafter(f, std::numeric_limits<float>::infinity());
  }
  return f;
}

float RoundDown(double d)
{
  float f = static_cast<float>(d);
  if (static_cast<double>(f) > d)
  {
    f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  }
  return f;
}

// The compare tables of one output (keys or degrees).
template <typename T>
struct Ladder
{
  const T* thresholds;
  const std::int32_t* steps;
  int count;
  T lo, hi;
  std::int32_t base, below, above;
};

// out[i] = base + sum_t steps[t] [v[i] >= thresholds[t]] inside [lo, hi], the policy's value
// outside; counts what the policy handled. No branch and no index that depends on the data.
// What one climb adds up: the policy's counts (when asked) and the range of the output.
struct ClimbTotals
{
  std::int64_t* notInRange;
  std::int64_t* nonFinite;
  int* minOut;
  int* maxOut;
};

template <typename T>
inline __attribute__((always_inline)) void ClimbChunk(const T* __restrict v, int n,
  const Ladder<T>& ladder, std::int8_t* __restrict out, const ClimbTotals& totals)
{
  // Everything the loops read into locals first: `out` holds bytes, and a byte store may
  // alias anything, so fields read through `ladder` would be reloaded after every store.
  const T* const thresholds = ladder.thresholds;
  const std::int32_t* const steps = ladder.steps;
  const int count = ladder.count;
  const std::int32_t base = ladder.base;
  const std::int32_t below = ladder.below;
  const std::int32_t above = ladder.above;
  const T lo = ladder.lo;
  const T hi = ladder.hi;
  alignas(64) std::int32_t acc[Chunk];
  for (int i = 0; i < n; ++i)
  {
    acc[i] = base;
  }
  for (int t = 0; t < count; ++t)
  {
    const T threshold = thresholds[t];
    const std::int32_t step = steps[t];
    for (int i = 0; i < n; ++i)
    {
      acc[i] += v[i] >= threshold ? step : 0;
    }
  }
  std::int32_t outside = 0, odd = 0;
  std::int32_t lowest = 127, highest = -128;
  for (int i = 0; i < n; ++i)
  {
    const T f = v[i];
    const bool inside = (f >= lo) & (f <= hi); // false for NaN
    const std::int32_t policy = f > hi ? above : below;
    const std::int32_t result = inside ? acc[i] : policy;
    out[i] = static_cast<std::int8_t>(result);
    lowest = result < lowest ? result : lowest;
    highest = result > highest ? result : highest;
    outside += !inside;
    odd += (f - f) != T(0); // NaN for NaN and +-Inf, 0 otherwise
  }
  if (totals.notInRange)
  {
    *totals.notInRange += outside;
    *totals.nonFinite += odd;
  }
  *totals.minOut = std::min(*totals.minOut, static_cast<int>(lowest));
  *totals.maxOut = std::max(*totals.maxOut, static_cast<int>(highest));
}

SONIC_VECTOR_CLONES
void ClimbFloat(const float* v, int n, const Ladder<float>& ladder, std::int8_t* out,
  const ClimbTotals& totals)
{
  ClimbChunk(v, n, ladder, out, totals);
}

SONIC_VECTOR_CLONES
void ClimbDouble(const double* v, int n, const Ladder<double>& ladder, std::int8_t* out,
  const ClimbTotals& totals)
{
  ClimbChunk(v, n, ladder, out, totals);
}

inline void Climb(
  const float* v, int n, const Ladder<float>& l, std::int8_t* out, const ClimbTotals& totals)
{
  ClimbFloat(v, n, l, out, totals);
}

inline void Climb(
  const double* v, int n, const Ladder<double>& l, std::int8_t* out, const ClimbTotals& totals)
{
  ClimbDouble(v, n, l, out, totals);
}

} // namespace

void BulkCounts::Merge(const BulkCounts& o)
{
  this->notInRange += o.notInRange;
  this->nonFinite += o.nonFinite;
  this->minKey = std::min(this->minKey, o.minKey);
  this->maxKey = std::max(this->maxKey, o.maxKey);
  this->minDegree = std::min(this->minDegree, o.minDegree);
  this->maxDegree = std::max(this->maxDegree, o.maxDegree);
  this->minHz = std::min(this->minHz, o.minHz);
  this->maxHz = std::max(this->maxHz, o.maxHz);
}

BulkMapper::BulkMapper(const ScaleMapping& mapping)
  : Mapping(mapping)
{
  const MappingParameters& p = mapping.Parameters();
  const int degrees = mapping.NumberOfDegrees();
  const std::vector<int>& keys = mapping.Keys();
  this->Vectorized = degrees >= 1 && degrees <= MaxComparedDegrees;
  if (!this->Vectorized)
  {
    return;
  }
  this->LoD = p.rangeMin;
  this->HiD = p.rangeMax;
  this->LoF = RoundUp(p.rangeMin);
  this->HiF = RoundDown(p.rangeMax);
  this->TonicKey = keys.front();
  if (!mapping.IsDegenerate()) // a constant field: every value in range is the tonic
  {
    for (int t = 1; t < degrees; ++t)
    {
      this->ThresholdsD.push_back(mapping.Threshold(t));
      this->ThresholdsF.push_back(RoundUp(mapping.Threshold(t)));
      this->KeySteps.push_back(keys[t] - keys[t - 1]);
      this->DegreeSteps.push_back(1);
    }
  }
  switch (p.outside)
  {
    case OutsideRange::Tonic:
      this->KeyBelow = this->KeyAbove = keys.front();
      this->DegreeBelow = this->DegreeAbove = 0;
      break;
    case OutsideRange::Clamp:
      this->KeyBelow = keys.front();
      this->KeyAbove = keys.back();
      this->DegreeBelow = 0;
      this->DegreeAbove = degrees - 1;
      break;
    case OutsideRange::Silent:
      this->KeyBelow = this->KeyAbove = SilentKey;
      this->DegreeBelow = this->DegreeAbove = SilentDegree;
      break;
  }

  // The register lookup, where this processor has it and the guess is proven within a degree.
  this->LookupPossible = lookup::Available() &&
    lookup::Prepare(this->ThresholdsF, keys, this->LoF, this->HiF, this->KeyBelow,
      this->KeyAbove, this->DegreeBelow, this->DegreeAbove, this->Lookup);
  this->RegisterLookup = this->LookupPossible;
}

void BulkMapper::Map(
  const float* values, std::size_t n, const BulkTargets& out, BulkCounts& counts) const
{
  this->MapAny(values, n, out, counts);
}

void BulkMapper::Map(
  const double* values, std::size_t n, const BulkTargets& out, BulkCounts& counts) const
{
  this->MapAny(values, n, out, counts);
}

template <typename T>
void BulkMapper::MapAny(
  const T* values, std::size_t n, const BulkTargets& out, BulkCounts& counts) const
{
  const ScaleMapping& mapping = this->Mapping;
  if (!this->Vectorized)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      const double f = static_cast<double>(values[i]);
      const Note note = mapping.Map(f);
      if (out.keys)
      {
        out.keys[i] = static_cast<std::int8_t>(note.key);
        counts.minKey = std::min(counts.minKey, note.key);
        counts.maxKey = std::max(counts.maxKey, note.key);
      }
      if (out.degrees)
      {
        out.degrees[i] = static_cast<std::int8_t>(note.degree);
        counts.minDegree = std::min(counts.minDegree, note.degree);
        counts.maxDegree = std::max(counts.maxDegree, note.degree);
      }
      if (out.frequencies)
      {
        out.frequencies[i] = note.frequency;
        counts.minHz = std::min(counts.minHz, note.frequency);
        counts.maxHz = std::max(counts.maxHz, note.frequency);
      }
      const bool inside = f >= mapping.Parameters().rangeMin && f <= mapping.Parameters().rangeMax;
      counts.notInRange += !inside;
      counts.nonFinite += !std::isfinite(f);
    }
    return;
  }

  constexpr bool isFloat = std::is_same<T, float>::value;
  const T* thresholds;
  if constexpr (isFloat)
  {
    thresholds = this->ThresholdsF.data();
  }
  else
  {
    thresholds = this->ThresholdsD.data();
  }
  const int count = static_cast<int>(this->KeySteps.size());
  const T lo = isFloat ? static_cast<T>(this->LoF) : static_cast<T>(this->LoD);
  const T hi = isFloat ? static_cast<T>(this->HiF) : static_cast<T>(this->HiD);
  const Ladder<T> keyLadder{ thresholds, this->KeySteps.data(), count, lo, hi, this->TonicKey,
    this->KeyBelow, this->KeyAbove };
  const Ladder<T> degreeLadder{ thresholds, this->DegreeSteps.data(), count, lo, hi, 0,
    this->DegreeBelow, this->DegreeAbove };
  const bool continuous = mapping.IsContinuous();
  const std::vector<double>& hz = mapping.Frequencies();
  // Degrees are computed when asked for or when frequencies are (they are looked up by
  // degree); keys when asked for, or when nothing is (the counts still ride along).
  alignas(64) std::int8_t degreeScratch[Chunk];
  alignas(64) std::int8_t keyScratch[Chunk];
  const bool needDegrees = out.degrees || out.frequencies;
  const bool needKeys = out.keys || !needDegrees;

  BulkCounts part; // locals of this call: the loops need not reload through `counts`
  int sinkMin = 127, sinkMax = -128;
  for (std::size_t begin = 0; begin < n; begin += Chunk)
  {
    const int m = static_cast<int>(std::min<std::size_t>(Chunk, n - begin));
    const T* v = values + begin;
    std::int8_t* const keys = needKeys ? (out.keys ? out.keys + begin : keyScratch) : nullptr;
    std::int8_t* const degrees =
      needDegrees ? (out.degrees ? out.degrees + begin : degreeScratch) : nullptr;
    bool mapped = false;
    if constexpr (isFloat)
    {
      if (this->RegisterLookup)
      {
        lookup::Totals chunk;
        lookup::MapChunk(v, m, this->Lookup, keys, degrees, chunk);
        part.notInRange += chunk.notInRange;
        part.nonFinite += chunk.nonFinite;
        if (out.keys)
        {
          part.minKey = std::min(part.minKey, chunk.minKey);
          part.maxKey = std::max(part.maxKey, chunk.maxKey);
        }
        if (out.degrees)
        {
          part.minDegree = std::min(part.minDegree, chunk.minDegree);
          part.maxDegree = std::max(part.maxDegree, chunk.maxDegree);
        }
        mapped = true;
      }
    }
    if (!mapped)
    {
      // The counts ride along with the first ladder that runs.
      if (keys)
      {
        Climb(v, m, keyLadder, keys,
          { &part.notInRange, &part.nonFinite, out.keys ? &part.minKey : &sinkMin,
            out.keys ? &part.maxKey : &sinkMax });
      }
      if (degrees)
      {
        Climb(v, m, degreeLadder, degrees,
          { keys ? nullptr : &part.notInRange, keys ? nullptr : &part.nonFinite,
            out.degrees ? &part.minDegree : &sinkMin, out.degrees ? &part.maxDegree : &sinkMax });
      }
    }
    if (out.frequencies)
    {
      double* f = out.frequencies + begin;
      for (int i = 0; i < m; ++i)
      {
        const int d = degrees[i];
        f[i] = d < 0 ? 0.0
                     : (continuous ? mapping.ContinuousFrequency(static_cast<double>(v[i]))
                                   : hz[static_cast<std::size_t>(d)]);
        part.minHz = std::min(part.minHz, f[i]);
        part.maxHz = std::max(part.maxHz, f[i]);
      }
    }
  }
  counts.Merge(part);
}

} // namespace sonicvolume
