// SonicVolume core: the auditory transfer function over whole arrays, the inner loop of MIDI
// Field. Every output equals ScaleMapping::Map of the same value exactly; only the way it is
// computed differs.
//
// Why not call ScaleMapping::Map per value: its guess-and-check indexes a threshold table per
// value, which the compiler can only turn into gathers, and gathers cost more here than
// reading the field. Instead a chunk of values is compared against every inner threshold in
// turn (key = K_0 + sum over thresholds t of step_t * [f >= T_t]); those loops have no
// data-dependent index and no branch, so they vectorise, and float fields are compared as
// floats against thresholds rounded up to float (for a float f, f >= T exactly when f >= the
// smallest float >= T), so nothing is converted to double. Scales with more degrees than
// MaxComparedDegrees use the scalar ScaleMapping::Map per value instead. On processors with
// AVX-512, float fields of scales with up to lookup::MaxDegrees degrees skip the ladder: the
// degree is guessed, corrected by one from thresholds looked up in registers, and proven
// exact once per mapping (BulkMappingLookup.h); mappings the proof rejects keep the ladder.
#ifndef SonicVolume_BulkMapping_h
#define SonicVolume_BulkMapping_h

#include "BulkMappingLookup.h"
#include "ScaleMapping.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sonicvolume
{

/// Where a bulk mapping writes; null pointers are skipped (ask only for what the scene needs).
struct BulkTargets
{
  std::int8_t* keys = nullptr;       // MIDI key 0..127, or SilentKey (-1)
  std::int8_t* degrees = nullptr;    // scale degree 0..N-1, or SilentDegree (-1)
  double* frequencies = nullptr;     // Hz as Note::frequency, 0 for silence
};

/// What the OutsideRange policy handled, counted on the way, and the range of what was
/// written (so that the array's range is known without another pass over it).
struct BulkCounts
{
  std::int64_t notInRange = 0; // outside [f_min, f_max], NaN and Inf included
  std::int64_t nonFinite = 0;  // NaN or Inf
  int minKey = 127, maxKey = -128;       // of the keys written (empty: min > max)
  int minDegree = 127, maxDegree = -128; // of the degrees written
  double minHz = 1e300, maxHz = -1e300;  // of the frequencies written

  /// Adds another part's counts and ranges.
  void Merge(const BulkCounts& o);
};

class BulkMapper
{
public:
  /// More inner thresholds than this and the per-value scalar path is quicker.
  static constexpr int MaxComparedDegrees = 48;

  /// Precomputes the comparison tables of `mapping`, which must outlive the mapper.
  explicit BulkMapper(const ScaleMapping& mapping);

  /// Maps values[0, n) into each non-null target [0, n) and adds to `counts`.
  void Map(const float* values, std::size_t n, const BulkTargets& out, BulkCounts& counts) const;
  void Map(const double* values, std::size_t n, const BulkTargets& out, BulkCounts& counts) const;

  /// False when the scale has more than MaxComparedDegrees degrees (scalar path).
  bool IsVectorized() const { return this->Vectorized; }

  /// True when float arrays go through the register lookup (on by default where it can).
  bool UsesRegisterLookup() const { return this->RegisterLookup; }
  /// Switches the register lookup off (or back on where it can run): for the tests and the
  /// benchmarks, which compare it with the ladder.
  void SetRegisterLookup(bool on) { this->RegisterLookup = on && this->LookupPossible; }

private:
  template <typename T>
  void MapAny(const T* values, std::size_t n, const BulkTargets& out, BulkCounts& counts) const;

  const ScaleMapping& Mapping;
  bool Vectorized = false;
  // Inner thresholds T_1..T_{N-1} (none for a degenerate range), as doubles and rounded up to
  // float, with the key step at each and a step of one for degrees.
  std::vector<double> ThresholdsD;
  std::vector<float> ThresholdsF;
  std::vector<std::int32_t> KeySteps;
  std::vector<std::int32_t> DegreeSteps;
  double LoD = 0.0, HiD = 0.0; // the range, and as floats: lo rounded up, hi rounded down
  float LoF = 0.0f, HiF = 0.0f;
  std::int32_t TonicKey = 0;
  std::int32_t KeyBelow = 0, KeyAbove = 0;       // the policy's key below / above the range
  std::int32_t DegreeBelow = 0, DegreeAbove = 0; // (NaN counts as below)
  lookup::Tables Lookup;
  bool LookupPossible = false;
  bool RegisterLookup = false;
};

} // namespace sonicvolume

#endif
