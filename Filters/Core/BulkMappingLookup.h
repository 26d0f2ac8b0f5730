// SonicVolume core, internal to BulkMapping: the threshold lookup in registers for float
// fields, on processors with AVX-512.
//
// Why: the compare ladder of BulkMapping.cxx costs one compare and one add per inner threshold
// per value (13 for the default two-octave major scale), which made MIDI Field's mapping pass
// three times slower than reading the field. Here the degree of an in-range value f is guessed
// as g = trunc((f - lo) * N / (hi - lo)) in float arithmetic, the two thresholds around the
// guess are looked up in registers (one permute each across a 32-entry table), and the guess
// is corrected by one degree where they say so: d = g - [f < T[g]] + [f >= T[g+1]].
//
// Why that is exact: the correction is right whenever the guess is at most one degree off.
// The guess and the true degree are both non-decreasing step functions of f (float
// subtraction, multiplication by a positive number and truncation are monotone, as long as
// nothing overflows the int conversion), so on each interval [T[n], T[n+1]) where the degree
// is n the guess is smallest at the left end and largest at the right end. Checking those two
// floats per degree when the tables are built (Prepare) proves the bound for every float in
// the range; a mapping that fails the check (extreme or float-narrow ranges) keeps the ladder.
#ifndef SonicVolume_BulkMappingLookup_h
#define SonicVolume_BulkMappingLookup_h

#include <cstdint>
#include <vector>

namespace sonicvolume
{
namespace lookup
{

/// Scales with at most this many degrees use the lookup: the table holds T[0] = -inf, the
/// inner thresholds T[1..N-1] and T[N] = +inf in 32 floats, and the keys in 32 ints.
constexpr int MaxDegrees = 31;

struct Tables
{
  alignas(64) float thresholds[32]; // rounded up to float; -inf at 0, +inf from N on
  alignas(64) std::int32_t keys[32]; // MIDI key of each degree
  float lo = 0.0f, hi = 0.0f;        // the range as floats (lo rounded up, hi rounded down)
  float degreesPerUnit = 0.0f;       // N / (hi - lo)
  std::int32_t lastDegree = 0;       // N - 1
  std::int32_t keyBelow = 0, keyAbove = 0, degreeBelow = 0, degreeAbove = 0; // the policy
};

/// What a chunk adds: the policy's counts and the range of what it wrote.
struct Totals
{
  std::int64_t notInRange = 0, nonFinite = 0;
  int minKey = 127, maxKey = -128, minDegree = 127, maxDegree = -128;
};

/// True when this processor runs the lookup (AVX-512 F and BW), and the build has it.
bool Available();

/// Fills `tables` from the inner thresholds (rounded up to float, non-decreasing), the key of
/// each degree, the float range and the policy's values, and returns whether the guess is
/// proven within one degree over the whole range (see the top of this file). False: use the
/// ladder.
bool Prepare(const std::vector<float>& innerThresholds, const std::vector<int>& keys, float lo,
  float hi, std::int32_t keyBelow, std::int32_t keyAbove, std::int32_t degreeBelow,
  std::int32_t degreeAbove, Tables& tables);

/// Maps v[0, n) into keys and/or degrees (either may be null) and adds to `totals`. Only
/// for tables that Prepare accepted, and only where Available().
void MapChunk(const float* v, int n, const Tables& tables, std::int8_t* keys,
  std::int8_t* degrees, Totals& totals);

} // namespace lookup
} // namespace sonicvolume

#endif
