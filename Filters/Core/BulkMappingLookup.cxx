#include "BulkMappingLookup.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SONIC_HAVE_LOOKUP 1
// GCC 12 warns inside its own AVX-512 headers (_mm512_undefined_* in the reductions and
// masked loads are "maybe uninitialized" by design).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>
#else
#define SONIC_HAVE_LOOKUP 0
#endif

#include <algorithm>
#include <cmath>
#include <limits>

namespace sonicvolume
{
namespace lookup
{
namespace
{

// The guess exactly as the vector code computes it: float subtraction and multiplication,
// truncation, clamped to the degrees. Only called where (hi - lo) * perUnit is known not to
// overflow the conversion, so the vector's INT_MIN for out-of-range values never arises.
int Guess(float f, const Tables& t)
{
  const volatile float x = (f - t.lo) * t.degreesPerUnit; // no contraction, no excess precision
  const int g = static_cast<int>(x);
  return std::min(std::max(g, 0), t.lastDegree);
}

} // namespace

bool Prepare(const std::vector<float>& inner, const std::vector<int>& keys, float lo, float hi,
  std::int32_t keyBelow, std::int32_t keyAbove, std::int32_t degreeBelow,
  std::int32_t degreeAbove, Tables& t)
{
  const int degrees = static_cast<int>(keys.size());
  if (degrees < 2 || degrees > MaxDegrees || static_cast<int>(inner.size()) != degrees - 1 ||
    !(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
  {
    return false;
  }
  const float inf = std::numeric_limits<float>::infinity();
  std::fill(std::begin(t.thresholds), std::end(t.thresholds), inf);
  t.thresholds[0] = -inf;
  std::copy(inner.begin(), inner.end(), t.thresholds + 1);
  std::fill(std::begin(t.keys), std::end(t.keys), keys.back());
  std::copy(keys.begin(), keys.end(), t.keys);
  t.lo = lo;
  t.hi = hi;
  t.lastDegree = degrees - 1;
  t.keyBelow = keyBelow;
  t.keyAbove = keyAbove;
  t.degreeBelow = degreeBelow;
  t.degreeAbove = degreeAbove;
  const double perUnit = degrees / (static_cast<double>(hi) - lo);
  if (!(perUnit > 0.0) || !(perUnit < 1e30))
  {
    return false;
  }
  t.degreesPerUnit = static_cast<float>(perUnit);
  // The largest product is at hi (monotone); it must convert to int without overflow.
  const float top = (hi - lo) * t.degreesPerUnit;
  if (!std::isfinite(top) || !(top < 1e6f))
  {
    return false;
  }
  // On [T[n], T[n+1]) ∩ [lo, hi] the degree is n; the guess must stay within n +- 1 there.
  for (int n = 0; n < degrees; ++n)
  {
    const float left = n == 0 ? lo : std::max(t.thresholds[n], lo);
    const float right = n == degrees - 1 ? hi : std::min(std::nextafter(t.thresholds[n + 1], -inf), hi);
    if (left > right)
    {
      continue; // empty: two thresholds round to the same float, or lie beyond hi
    }
    if (Guess(left, t) < n - 1 || Guess(right, t) > n + 1)
    {
      return false;
    }
  }
  return true;
}

#if SONIC_HAVE_LOOKUP

bool Available()
{
  // Compiled for AVX-512 below through a target attribute, so the plugin needs no -march
  // flag; this picks the path at run time.
  static const bool available =
    __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
  return available;
}

namespace
{

#define SONIC_AVX512 __attribute__((target("avx512f,avx512bw"), always_inline)) inline

// The tables and running totals of one MapChunk call, in registers.
struct Lanes
{
  __m512 thresholdsLow, thresholdsHigh, lo, hi, perUnit;
  __m512i keysLow, keysHigh, last, keyBelow, keyAbove, degreeBelow, degreeAbove;
  __m512i minKey, maxKey, minDegree, maxDegree;
  std::int64_t outside = 0, nonFinite = 0;
};

// 16 int32 lanes as bytes. A masked narrowing store (vpmovdb to memory) is microcoded on some
// processors, so whole vectors narrow in a register and store plainly; only a tail is masked.
SONIC_AVX512 void Store(std::int8_t* out, __mmask16 valid, __m512i lanes)
{
  if (valid == static_cast<__mmask16>(0xFFFF))
  {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm512_cvtepi32_epi8(lanes));
  }
  else
  {
    _mm512_mask_cvtepi32_storeu_epi8(out, valid, lanes);
  }
}

// Maps 16 values (the `valid` lanes of them).
SONIC_AVX512 void Map16(
  Lanes& s, __m512 f, __mmask16 valid, std::int8_t* keys, std::int8_t* degrees)
{
  const __m512i zero = _mm512_setzero_si512();
  const __m512i one = _mm512_set1_epi32(1);
  // Ordered compares: NaN is not inside.
  const __mmask16 inside =
    _mm512_mask_cmp_ps_mask(_mm512_cmp_ps_mask(f, s.lo, _CMP_GE_OQ), f, s.hi, _CMP_LE_OQ);
  __m512i guess = _mm512_cvttps_epi32(_mm512_mul_ps(_mm512_sub_ps(f, s.lo), s.perUnit));
  guess = _mm512_min_epi32(_mm512_max_epi32(guess, zero), s.last);
  const __m512 at = _mm512_permutex2var_ps(s.thresholdsLow, guess, s.thresholdsHigh);
  const __m512 next =
    _mm512_permutex2var_ps(s.thresholdsLow, _mm512_add_epi32(guess, one), s.thresholdsHigh);
  __m512i degree = _mm512_mask_sub_epi32(guess, _mm512_cmp_ps_mask(f, at, _CMP_LT_OQ), guess, one);
  degree = _mm512_mask_add_epi32(degree, _mm512_cmp_ps_mask(f, next, _CMP_GE_OQ), degree, one);
  __m512i key = _mm512_permutex2var_epi32(s.keysLow, degree, s.keysHigh);

  const __mmask16 outside = valid & static_cast<__mmask16>(~inside);
  if (outside) // rare in a field mapped over its own range: the policy's lanes
  {
    const __mmask16 above = _mm512_cmp_ps_mask(f, s.hi, _CMP_GT_OQ); // NaN counts as below
    // f - f is NaN exactly for NaN and +-Inf.
    const __mmask16 odd = _mm512_mask_cmp_ps_mask(
      outside, _mm512_sub_ps(f, f), _mm512_setzero_ps(), _CMP_NEQ_UQ);
    s.outside += __builtin_popcount(static_cast<unsigned>(outside));
    s.nonFinite += __builtin_popcount(static_cast<unsigned>(odd));
    key = _mm512_mask_blend_epi32(
      outside, key, _mm512_mask_blend_epi32(above, s.keyBelow, s.keyAbove));
    degree = _mm512_mask_blend_epi32(
      outside, degree, _mm512_mask_blend_epi32(above, s.degreeBelow, s.degreeAbove));
  }
  if (keys)
  {
    Store(keys, valid, key);
    s.minKey = _mm512_mask_min_epi32(s.minKey, valid, s.minKey, key);
    s.maxKey = _mm512_mask_max_epi32(s.maxKey, valid, s.maxKey, key);
  }
  if (degrees)
  {
    Store(degrees, valid, degree);
    s.minDegree = _mm512_mask_min_epi32(s.minDegree, valid, s.minDegree, degree);
    s.maxDegree = _mm512_mask_max_epi32(s.maxDegree, valid, s.maxDegree, degree);
  }
}

} // namespace

__attribute__((target("avx512f,avx512bw"))) void MapChunk(const float* v, int n,
  const Tables& t, std::int8_t* keys, std::int8_t* degrees, Totals& totals)
{
  Lanes s;
  s.thresholdsLow = _mm512_load_ps(t.thresholds);
  s.thresholdsHigh = _mm512_load_ps(t.thresholds + 16);
  s.keysLow = _mm512_load_si512(t.keys);
  s.keysHigh = _mm512_load_si512(t.keys + 16);
  s.lo = _mm512_set1_ps(t.lo);
  s.hi = _mm512_set1_ps(t.hi);
  s.perUnit = _mm512_set1_ps(t.degreesPerUnit);
  s.last = _mm512_set1_epi32(t.lastDegree);
  s.keyBelow = _mm512_set1_epi32(t.keyBelow);
  s.keyAbove = _mm512_set1_epi32(t.keyAbove);
  s.degreeBelow = _mm512_set1_epi32(t.degreeBelow);
  s.degreeAbove = _mm512_set1_epi32(t.degreeAbove);
  s.minKey = s.minDegree = _mm512_set1_epi32(127);
  s.maxKey = s.maxDegree = _mm512_set1_epi32(-128);

  int i = 0;
  const __mmask16 all = 0xFFFF;
  for (; i + 16 <= n; i += 16)
  {
    Map16(s, _mm512_loadu_ps(v + i), all, keys ? keys + i : nullptr,
      degrees ? degrees + i : nullptr);
  }
  if (i < n)
  {
    const __mmask16 tail = static_cast<__mmask16>((1u << (n - i)) - 1u);
    Map16(s, _mm512_maskz_loadu_ps(tail, v + i), tail, keys ? keys + i : nullptr,
      degrees ? degrees + i : nullptr);
  }

  totals.notInRange += s.outside;
  totals.nonFinite += s.nonFinite;
  if (keys)
  {
    totals.minKey = std::min(totals.minKey, _mm512_reduce_min_epi32(s.minKey));
    totals.maxKey = std::max(totals.maxKey, _mm512_reduce_max_epi32(s.maxKey));
  }
  if (degrees)
  {
    totals.minDegree = std::min(totals.minDegree, _mm512_reduce_min_epi32(s.minDegree));
    totals.maxDegree = std::max(totals.maxDegree, _mm512_reduce_max_epi32(s.maxDegree));
  }
}

#else

bool Available()
{
  return false;
}

void MapChunk(const float*, int, const Tables&, std::int8_t*, std::int8_t*, Totals&) {}

#endif

} // namespace lookup
} // namespace sonicvolume
