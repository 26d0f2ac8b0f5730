// BulkMapper (the MIDI Field inner loop) against ScaleMapping::Map, value by value: the ground
// truth is the per-value mapping the rest of the plugin uses, so any difference is a bug of
// the vectorised path. The values are chosen where a fast path goes wrong: exactly on a
// threshold and one ulp either side (as float and as double), the range ends, NaN, +-Inf,
// far outside the range, denormals; and ranges that overflow or underflow a double (issue 11:
// these used to cast NaN to an int and index the threshold table).
#include "BulkMapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{

ScaleMapping Make(Scale scale, int octaves, int tonic, double lo, double hi, OutsideRange outside,
  bool continuous = false)
{
  MappingParameters p;
  p.scale = scale;
  p.octaves = octaves;
  p.tonicKey = tonic;
  p.rangeMin = lo;
  p.rangeMax = hi;
  p.outside = outside;
  p.continuousPitch = continuous;
  ScaleMapping m;
  std::string error;
  EXPECT_TRUE(m.Configure(p, error)) << error;
  return m;
}

// Values that probe every threshold of `m` in type T, plus the awkward ones.
template <typename T>
std::vector<T> Probes(const ScaleMapping& m, std::size_t randomCount)
{
  std::vector<T> v;
  const T inf = std::numeric_limits<T>::infinity();
  for (int n = 0; n <= m.NumberOfDegrees(); ++n)
  {
    const T t = static_cast<T>(m.Threshold(n));
    v.push_back(t);
    v.push_back(std::nextafter(t, inf));
    v.push_back(std::nextafter(t, -inf));
  }
  const T extra[] = { std::numeric_limits<T>::quiet_NaN(), inf, -inf, T(0), -T(0),
    std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::max(),
    std::numeric_limits<T>::lowest(), std::numeric_limits<T>::min() };
  v.insert(v.end(), std::begin(extra), std::end(extra));
  const double lo = m.Parameters().rangeMin, hi = m.Parameters().rangeMax;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(-0.25, 1.25);
  for (std::size_t i = 0; i < randomCount; ++i)
  {
    const double a = unit(rng);
    v.push_back(static_cast<T>(lo * (1.0 - a) + hi * a)); // no overflow for any finite range
  }
  return v;
}

// Once with the register lookup (where this processor has it) and once with the compare
// ladder alone: both must equal Map.

template <typename T>
bool ExpectSameAsMapOnePath(
  const ScaleMapping& m, const std::vector<T>& values, const std::string& what, bool lookup)
{
  BulkMapper bulk(m);
  bulk.SetRegisterLookup(lookup);
  const std::size_t n = values.size();
  std::vector<std::int8_t> keys(n, 99), degrees(n, 99);
  std::vector<double> hz(n, -1.0);
  BulkCounts counts;
  bulk.Map(values.data(), n, BulkTargets{ keys.data(), degrees.data(), hz.data() }, counts);
  std::int64_t notInRange = 0, nonFinite = 0;
  int minKey = 127, maxKey = -128, minDegree = 127, maxDegree = -128;
  double minHz = 1e300, maxHz = -1e300;
  int wrong = 0;
  for (std::size_t i = 0; i < n && wrong < 5; ++i)
  {
    const double f = static_cast<double>(values[i]);
    const Note note = m.Map(f);
    if (keys[i] != note.key || degrees[i] != note.degree || !(hz[i] == note.frequency))
    {
      ++wrong;
      ADD_FAILURE() << what << ": value " << f << " (index " << i << "): bulk key "
                    << int(keys[i]) << " degree " << int(degrees[i]) << " Hz " << hz[i]
                    << ", Map key " << note.key << " degree " << note.degree << " Hz "
                    << note.frequency;
    }
    notInRange += !(f >= m.Parameters().rangeMin && f <= m.Parameters().rangeMax);
    nonFinite += !std::isfinite(f);
    minKey = std::min(minKey, note.key);
    maxKey = std::max(maxKey, note.key);
    minDegree = std::min(minDegree, note.degree);
    maxDegree = std::max(maxDegree, note.degree);
    minHz = std::min(minHz, note.frequency);
    maxHz = std::max(maxHz, note.frequency);
  }
  EXPECT_EQ(counts.notInRange, notInRange) << what;
  EXPECT_EQ(counts.nonFinite, nonFinite) << what;
  // The ranges of what was written, which the filter hands to VTK's range cache.
  EXPECT_EQ(counts.minKey, minKey) << what;
  EXPECT_EQ(counts.maxKey, maxKey) << what;
  EXPECT_EQ(counts.minDegree, minDegree) << what;
  EXPECT_EQ(counts.maxDegree, maxDegree) << what;
  EXPECT_EQ(counts.minHz, minHz) << what;
  EXPECT_EQ(counts.maxHz, maxHz) << what;

  // Keys alone (the default output) take the same path without the degree ladder.
  std::vector<std::int8_t> keysOnly(n, 99);
  BulkCounts counts2;
  bulk.Map(values.data(), n, BulkTargets{ keysOnly.data(), nullptr, nullptr }, counts2);
  EXPECT_EQ(keysOnly, keys) << what;
  EXPECT_EQ(counts2.notInRange, counts.notInRange) << what;
  EXPECT_EQ(counts2.minKey, counts.minKey) << what;
  EXPECT_EQ(counts2.maxKey, counts.maxKey) << what;

  // Degrees alone, and nothing at all (the counts only).
  std::vector<std::int8_t> degreesOnly(n, 99);
  BulkCounts counts3, counts4;
  bulk.Map(values.data(), n, BulkTargets{ nullptr, degreesOnly.data(), nullptr }, counts3);
  EXPECT_EQ(degreesOnly, degrees) << what;
  EXPECT_EQ(counts3.minDegree, counts.minDegree) << what;
  EXPECT_EQ(counts3.maxDegree, counts.maxDegree) << what;
  bulk.Map(values.data(), n, BulkTargets{}, counts4);
  EXPECT_EQ(counts4.notInRange, counts.notInRange) << what;
  EXPECT_EQ(counts4.nonFinite, counts.nonFinite) << what;
  return bulk.UsesRegisterLookup();
}

// Returns whether the register lookup mapped the values.
template <typename T>
bool ExpectSameAsMap(const ScaleMapping& m, const std::vector<T>& values, const char* what)
{
  ExpectSameAsMapOnePath(m, values, std::string(what) + " (ladder)", false);
  return ExpectSameAsMapOnePath(m, values, std::string(what) + " (lookup where it runs)", true);
}

struct Case
{
  Scale scale;
  int octaves, tonic;
  double lo, hi;
};

} // namespace

TEST(BulkMapping, EqualsScaleMappingForEveryScalePolicyAndType)
{
  const Case cases[] = { { Scale::Major, 2, 60, -1.0, 1.0 }, { Scale::Major, 2, 60, 0.0, 255.0 },
    { Scale::NaturalMinor, 3, 48, 37.3, 276.9 }, { Scale::MajorPentatonic, 1, 60, -1e-3, 2e-3 },
    { Scale::Chromatic, 2, 40, 1e6, 1e6 + 1.0 }, { Scale::WholeTone, 4, 30, -7.0, -6.5 },
    { Scale::HarmonicMinor, 2, 60, 0.1, 0.7 } };
  for (const Case& c : cases)
  {
    for (OutsideRange policy : { OutsideRange::Tonic, OutsideRange::Clamp, OutsideRange::Silent })
    {
      const ScaleMapping m = Make(c.scale, c.octaves, c.tonic, c.lo, c.hi, policy);
      ASSERT_TRUE(BulkMapper(m).IsVectorized());
      const std::string what = std::string(ScaleName(c.scale)) + " [" + std::to_string(c.lo) +
        ", " + std::to_string(c.hi) + "] " + OutsideRangeName(policy);
      // Ordinary ranges: the lookup's proof accepts them (so the thresholds and their ulps
      // above went through the lookup, where the processor has it).
      EXPECT_EQ(ExpectSameAsMap(m, Probes<float>(m, 5000), (what + " float").c_str()),
        sonicvolume::lookup::Available())
        << what;
      ExpectSameAsMap(m, Probes<double>(m, 5000), (what + " double").c_str());
    }
  }
}

TEST(BulkMapping, ManyDegreesUseTheScalarPathAndStillAgree)
{
  // Chromatic over 10 octaves from key 0: 120 degrees, beyond the compared ladder.
  const ScaleMapping m = Make(Scale::Chromatic, 10, 0, -3.0, 5.0, OutsideRange::Silent);
  EXPECT_FALSE(BulkMapper(m).IsVectorized());
  ExpectSameAsMap(m, Probes<float>(m, 2000), "chromatic 10 octaves float");
  ExpectSameAsMap(m, Probes<double>(m, 2000), "chromatic 10 octaves double");
}

TEST(BulkMapping, ContinuousPitchFrequenciesFollowTheValue)
{
  const ScaleMapping m = Make(Scale::Major, 2, 60, 0.0, 1.0, OutsideRange::Clamp, true);
  ExpectSameAsMap(m, Probes<float>(m, 2000), "continuous float");
}

TEST(BulkMapping, ConstantRangeMapsToTheTonic)
{
  const ScaleMapping m = Make(Scale::Major, 2, 60, 3.0, 3.0, OutsideRange::Silent);
  ASSERT_TRUE(m.IsDegenerate());
  ExpectSameAsMap(m, Probes<float>(m, 100), "degenerate float");
  const std::vector<double> v = { 3.0 };
  std::int8_t key = 0;
  BulkCounts counts;
  BulkMapper(m).Map(v.data(), 1, BulkTargets{ &key, nullptr, nullptr }, counts);
  EXPECT_EQ(key, 60);
}

TEST(BulkMapping, ChunkTailsAndOffsetsAreMapped)
{
  // Lengths around the internal chunk size, so that partial chunks are exercised.
  const ScaleMapping m = Make(Scale::Major, 2, 60, 0.0, 1.0, OutsideRange::Tonic);
  for (std::size_t n : { 1u, 7u, 255u, 256u, 257u, 1000u })
  {
    std::vector<float> v(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      v[i] = static_cast<float>(i) / static_cast<float>(n);
    }
    ExpectSameAsMap(m, v, ("length " + std::to_string(n)).c_str());
  }
}

// Ranges only a few floats wide, off the float grid: several thresholds round to one float and
// the guess from the rounded range can be two degrees off. The lookup's proof must either hold
// (then its keys are exact) or reject the mapping (then the ladder maps it); either way every
// key equals Map's.
TEST(BulkMapping, FloatNarrowRangesAgreeWithMap)
{
  int rejected = 0, accepted = 0;
  for (double lo : { 1e6 + 0.03, 1e6 + 0.01, 3.0e7 + 1.3, -2.5e5 - 0.004 })
  {
    for (double width : { 0.2, 0.5, 1.0, 3.0, 10.0 })
    {
      const ScaleMapping m = Make(Scale::Chromatic, 2, 40, lo, lo + width, OutsideRange::Silent);
      const std::string what = "narrow [" + std::to_string(lo) + ", +" + std::to_string(width) + "]";
      (ExpectSameAsMap(m, Probes<float>(m, 3000), what.c_str()) ? accepted : rejected) += 1;
    }
  }
  if (sonicvolume::lookup::Available())
  {
    EXPECT_GT(accepted, 0); // the lookup's keys were checked on some narrow ranges
    EXPECT_GT(rejected, 0); // and its proof turned others down
  }
}

// Issue 17: Top Note Closing Octave maps f = f_max alone to the closing octave key (C6 for two
// octaves of C major from C4, the paper's floor rule) and every other value as the default
// rule does; the bulk paths agree with Map on it too.
TEST(BulkMapping, ClosingOctaveChangesOnlyTheTopValue)
{
  for (OutsideRange policy : { OutsideRange::Tonic, OutsideRange::Clamp, OutsideRange::Silent })
  {
    const ScaleMapping plain = Make(Scale::Major, 2, 60, -1.0, 3.0, policy);
    MappingParameters p = plain.Parameters();
    p.topNote = TopNote::ClosingOctave;
    ScaleMapping closing;
    std::string error;
    ASSERT_TRUE(closing.Configure(p, error)) << error;
    EXPECT_EQ(closing.NumberOfDegrees(), plain.NumberOfDegrees() + 1);
    EXPECT_EQ(closing.Map(3.0).key, 84); // C6
    EXPECT_EQ(plain.Map(3.0).key, 83);   // B5, today's rule
    int compared = 0;
    for (double f : Probes<double>(plain, 4000))
    {
      if (f == 3.0 || (policy == OutsideRange::Clamp && f > 3.0))
      {
        continue; // f_max, and (Clamp) values above it: they go to the top note, now C6
      }
      ASSERT_EQ(closing.Map(f).key, plain.Map(f).key) << "f = " << f;
      ++compared;
    }
    EXPECT_GT(compared, 3000);
    if (policy == OutsideRange::Clamp)
    {
      EXPECT_EQ(closing.Map(7.0).key, 84);
    }
    ExpectSameAsMap(closing, Probes<float>(closing, 3000), "closing octave float");
    ExpectSameAsMap(closing, Probes<double>(closing, 3000), "closing octave double");
  }
  // A closing note past key 127 is refused with a message.
  MappingParameters high;
  high.tonicKey = 116; // G#8: the top degree is key 127, the closing note would be 128
  high.octaves = 1;
  high.topNote = TopNote::ClosingOctave;
  ScaleMapping m;
  std::string error;
  EXPECT_FALSE(m.Configure(high, error));
  EXPECT_NE(error.find("closing octave"), std::string::npos) << error;
}

// Issue 11: ranges whose width overflows, or is too narrow to divide, crashed the mapping.
TEST(ScaleMappingExtremeRanges, AnyFiniteRangeGivesValidDegrees)
{
  const double big = std::numeric_limits<double>::max();
  const struct
  {
    double lo, hi;
  } ranges[] = { { -big, big }, { -1.7e308, 1.7e308 }, { (37.0 - 157.0) * 1.4e306, (277.0 - 157.0) * 1.4e306 },
    { 0.0, 1e-322 }, { 1e-322, 3e-322 }, { -4.9e-324, 4.9e-324 }, { 37.0 * 1e-322, 300.0 * 1e-322 } };
  int rejected = 0;
  for (const auto& r : ranges)
  {
    for (OutsideRange policy : { OutsideRange::Tonic, OutsideRange::Clamp, OutsideRange::Silent })
    {
      const ScaleMapping m = Make(Scale::Major, 2, 60, r.lo, r.hi, policy);
      // Thresholds are finite, inside the range and never step backwards.
      for (int n = 0; n <= m.NumberOfDegrees(); ++n)
      {
        ASSERT_TRUE(std::isfinite(m.Threshold(n))) << r.lo << " " << r.hi << " n=" << n;
        ASSERT_GE(m.Threshold(n), r.lo);
        ASSERT_LE(m.Threshold(n), r.hi);
        if (n > 0)
        {
          ASSERT_LE(m.Threshold(n - 1), m.Threshold(n));
        }
      }
      // Every value maps to a degree in range, exactly between its thresholds.
      for (double f : Probes<double>(m, 2000))
      {
        const int d = m.Degree(f);
        ASSERT_GE(d, policy == OutsideRange::Silent ? -1 : 0);
        ASSERT_LT(d, m.NumberOfDegrees());
        if (f >= r.lo && f <= r.hi && !m.IsDegenerate())
        {
          EXPECT_LE(m.Threshold(d), f) << "range [" << r.lo << ", " << r.hi << "] f=" << f;
          if (d < m.NumberOfDegrees() - 1)
          {
            EXPECT_LT(f, m.Threshold(d + 1)) << "range [" << r.lo << ", " << r.hi << "] f=" << f;
          }
        }
        EXPECT_TRUE(std::isfinite(m.Map(f).frequency));
        EXPECT_TRUE(std::isfinite(m.ContinuousFrequency(f)));
      }
      ExpectSameAsMap(m, Probes<double>(m, 2000), "extreme double");
      rejected += !ExpectSameAsMap(m, Probes<float>(m, 2000), "extreme float");
    }
  }
  // These ranges overflow the lookup's guess (hi - lo is Inf as a float) or are a few floats
  // wide or empty as floats: its proof must reject them (they agreed with Map above through
  // the ladder). A proof that accepted them gives wrong keys here.
  if (sonicvolume::lookup::Available())
  {
    EXPECT_GT(rejected, 0);
  }
}

TEST(ScaleMappingExtremeRanges, SymmetricHugeRangePutsZeroInTheMiddle)
{
  // [-1.7e308, 1.7e308] over 14 degrees: 0 is threshold 7, the 8th degree (C5).
  const ScaleMapping m = Make(Scale::Major, 2, 60, -1.7e308, 1.7e308, OutsideRange::Tonic);
  EXPECT_EQ(m.Degree(0.0), 7);
  EXPECT_EQ(m.Degree(-1.0), 6);
  EXPECT_EQ(m.Degree(1.7e308), 13);
  EXPECT_EQ(m.Degree(-1.7e308), 0);
}

// Issue 11: A4 = 1e308 wrote Inf into Frequency; now the mapping refuses it with a message.
TEST(ScaleMappingExtremeRanges, A4ThatMakesAFrequencyNonFiniteIsRejected)
{
  for (double a4 : { 1e308, 1.7e308 })
  {
    MappingParameters p;
    p.a4Hz = a4;
    ScaleMapping m;
    std::string error;
    EXPECT_FALSE(m.Configure(p, error)) << a4;
    EXPECT_NE(error.find("not a finite positive number"), std::string::npos) << error;
  }
  MappingParameters ok;
  ok.a4Hz = 1e6; // high but finite for every key: accepted
  ScaleMapping m;
  std::string error;
  EXPECT_TRUE(m.Configure(ok, error)) << error;
}
