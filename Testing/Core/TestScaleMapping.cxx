// Core mapping tests: known tables of keys and Hz, the degree boundaries, every scale and
// every out-of-range policy. Plain C++17 and GoogleTest; no VTK.
#include "ScaleMapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>

using namespace sonicvolume;

namespace
{
ScaleMapping Make(MappingParameters p)
{
  ScaleMapping m;
  std::string error;
  EXPECT_TRUE(m.Configure(p, error)) << error;
  return m;
}

MappingParameters Params(Scale scale, int octaves, double lo = 0.0, double hi = 1.0)
{
  MappingParameters p;
  p.scale = scale;
  p.octaves = octaves;
  p.rangeMin = lo;
  p.rangeMax = hi;
  return p;
}
}

TEST(KeyToFrequency, EqualTemperamentTable)
{
  // Reference values of 12-TET with A4 = 440 Hz (to 1e-9 relative).
  const struct
  {
    int key;
    double hz;
  } table[] = { { 69, 440.0 }, { 57, 220.0 }, { 81, 880.0 }, { 60, 261.6255653005986 },
    { 72, 523.2511306011972 }, { 21, 27.5 }, { 108, 4186.009044809578 }, { 0, 8.175798915643707 },
    { 127, 12543.853951415975 } };
  for (const auto& row : table)
  {
    EXPECT_NEAR(KeyToFrequency(row.key), row.hz, 1e-9 * row.hz) << "key " << row.key;
  }
  // A4 is adjustable: baroque pitch 415 Hz moves every key by the same ratio.
  EXPECT_NEAR(KeyToFrequency(69, 415.0), 415.0, 1e-12);
  EXPECT_NEAR(KeyToFrequency(60, 415.0) / KeyToFrequency(60), 415.0 / 440.0, 1e-12);
}

TEST(KeyName, ScientificPitchNotation)
{
  EXPECT_EQ(KeyName(60), "C4");
  EXPECT_EQ(KeyName(61), "C#4");
  EXPECT_EQ(KeyName(69), "A4");
  EXPECT_EQ(KeyName(0), "C-1");
  EXPECT_EQ(KeyName(127), "G9");
  EXPECT_EQ(KeyName(-1), "-");
  EXPECT_EQ(KeyName(128), "-");
}

TEST(ScaleSteps, EveryBuiltInScaleSpansOneOctave)
{
  for (Scale s : { Scale::Major, Scale::NaturalMinor, Scale::HarmonicMinor, Scale::MajorPentatonic,
         Scale::MinorPentatonic, Scale::Chromatic, Scale::WholeTone })
  {
    const auto steps = ScaleSteps(s);
    EXPECT_EQ(std::accumulate(steps.begin(), steps.end(), 0), 12) << ScaleName(s);
  }
  EXPECT_EQ(ScaleSteps(Scale::Major), (std::vector<int>{ 2, 2, 1, 2, 2, 2, 1 }));
  EXPECT_TRUE(ScaleSteps(Scale::Custom).empty());
}

TEST(ScaleMapping, CMajorTwoOctavesKeyTable)
{
  // The paper's case: Cmaj over two octaves from C4, 14 degrees.
  const ScaleMapping m = Make(Params(Scale::Major, 2));
  const std::vector<int> expected = { 60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83 };
  EXPECT_EQ(m.Keys(), expected);
  EXPECT_EQ(m.NumberOfDegrees(), 14);
  for (int n = 0; n < 14; ++n)
  {
    // The centre of each degree's interval maps to that degree.
    const double f = (n + 0.5) / 14.0;
    EXPECT_EQ(m.Degree(f), n);
    const Note note = m.Map(f);
    EXPECT_EQ(note.key, expected[n]);
    EXPECT_NEAR(note.frequency, 440.0 * std::exp2((expected[n] - 69) / 12.0), 1e-9);
  }
}

TEST(ScaleMapping, KeyTablesOfEveryScale)
{
  struct Row
  {
    Scale scale;
    std::vector<int> keys; // one octave from C4
  };
  const Row rows[] = {
    { Scale::NaturalMinor, { 60, 62, 63, 65, 67, 68, 70 } },
    { Scale::HarmonicMinor, { 60, 62, 63, 65, 67, 68, 71 } },
    { Scale::MajorPentatonic, { 60, 62, 64, 67, 69 } },
    { Scale::MinorPentatonic, { 60, 63, 65, 67, 70 } },
    { Scale::Chromatic, { 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71 } },
    { Scale::WholeTone, { 60, 62, 64, 66, 68, 70 } },
  };
  for (const Row& row : rows)
  {
    EXPECT_EQ(Make(Params(row.scale, 1)).Keys(), row.keys) << ScaleName(row.scale);
    // A second octave repeats the pattern 12 semitones up.
    const auto two = Make(Params(row.scale, 2)).Keys();
    ASSERT_EQ(two.size(), 2 * row.keys.size());
    for (size_t i = 0; i < row.keys.size(); ++i)
    {
      EXPECT_EQ(two[i + row.keys.size()], row.keys[i] + 12);
    }
  }
}

TEST(ScaleMapping, CustomStepsAndTonic)
{
  MappingParameters p = Params(Scale::Custom, 2);
  std::string error;
  ASSERT_TRUE(ParseSteps("3, 4 5", p.customSteps, error)) << error;
  p.tonicKey = 48;
  const ScaleMapping m = Make(p);
  EXPECT_EQ(m.Keys(), (std::vector<int>{ 48, 51, 55, 60, 63, 67 }));
}

TEST(ParseSteps, RejectsMalformedTokensByPosition)
{
  std::vector<int> steps;
  std::string error;
  EXPECT_FALSE(ParseSteps("2 2 x 2", steps, error));
  EXPECT_NE(error.find("'x' at position 3"), std::string::npos) << error;
  EXPECT_FALSE(ParseSteps("2 0", steps, error));
  EXPECT_NE(error.find("'0' at position 2"), std::string::npos) << error;
  EXPECT_FALSE(ParseSteps("2 13", steps, error));
  EXPECT_FALSE(ParseSteps("1.5", steps, error));
  EXPECT_FALSE(ParseSteps("   ", steps, error));
  EXPECT_NE(error.find("no steps"), std::string::npos);
}

TEST(ScaleMapping, BoundariesAreHalfOpenAndTopIsClosed)
{
  // Range [-3, 11] over 14 degrees: thresholds at the integers -3, -2, ..., 11.
  const ScaleMapping m = Make(Params(Scale::Major, 2, -3.0, 11.0));
  for (int n = 0; n < 14; ++n)
  {
    const double t = -3.0 + n;
    EXPECT_DOUBLE_EQ(m.Threshold(n), t);
    EXPECT_EQ(m.Degree(t), n) << "a threshold belongs to the degree above it";
    if (n > 0)
    {
      EXPECT_EQ(m.Degree(std::nextafter(t, -1e300)), n - 1) << "just below threshold " << n;
    }
  }
  // f = f_max maps to the top degree, not to an extra degree 14.
  EXPECT_EQ(m.Degree(11.0), 13);
  EXPECT_EQ(m.Map(11.0).key, 83);
}

TEST(ScaleMapping, DegreeAgreesWithThresholdsOnAwkwardRanges)
{
  // Ranges whose thresholds are not representable: Degree must still agree with Threshold,
  // which the ray marcher relies on. Checks every threshold and its two neighbours.
  const double ranges[][2] = { { 0.1, 0.7 }, { -1e-7, 3e-7 }, { 1e9, 1e9 + 1.0 },
    { -123.456, 789.012 } };
  for (const auto& r : ranges)
  {
    const ScaleMapping m = Make(Params(Scale::Chromatic, 3, r[0], r[1]));
    const int N = m.NumberOfDegrees();
    for (int n = 0; n < N; ++n)
    {
      const double t = m.Threshold(n);
      EXPECT_EQ(m.Degree(t), n) << r[0] << ".." << r[1] << " n=" << n;
      EXPECT_EQ(m.Degree(std::nextafter(t, r[1] + 1.0)), n);
      if (n > 0)
      {
        EXPECT_EQ(m.Degree(std::nextafter(t, r[0] - 1.0)), n - 1);
      }
    }
  }
}

TEST(ScaleMapping, OutsideRangePolicies)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  MappingParameters p = Params(Scale::Major, 2, 0.0, 1.0);

  p.outside = OutsideRange::Tonic;
  ScaleMapping tonic = Make(p);
  for (double f : { -0.5, 1.5, nan, inf, -inf })
  {
    EXPECT_EQ(tonic.Degree(f), 0) << f;
    EXPECT_EQ(tonic.Map(f).key, 60) << f;
  }

  p.outside = OutsideRange::Clamp;
  ScaleMapping clamp = Make(p);
  EXPECT_EQ(clamp.Degree(-0.5), 0);
  EXPECT_EQ(clamp.Degree(-inf), 0);
  EXPECT_EQ(clamp.Degree(1.5), 13);
  EXPECT_EQ(clamp.Degree(inf), 13);
  EXPECT_EQ(clamp.Degree(nan), 0) << "NaN has no nearest end: tonic";

  p.outside = OutsideRange::Silent;
  ScaleMapping silent = Make(p);
  for (double f : { -0.5, 1.5, nan, inf, -inf })
  {
    const Note note = silent.Map(f);
    EXPECT_EQ(note.degree, SilentDegree) << f;
    EXPECT_EQ(note.key, SilentKey) << f;
    EXPECT_EQ(note.frequency, 0.0) << f;
  }
  // In-range values are not affected by the policy.
  EXPECT_EQ(silent.Degree(0.5), 7);
}

TEST(ScaleMapping, ConstantRangeIsDegenerateAndMapsToTonic)
{
  const ScaleMapping m = Make(Params(Scale::Major, 2, 5.0, 5.0));
  EXPECT_TRUE(m.IsDegenerate());
  EXPECT_EQ(m.Map(5.0).key, 60);
}

TEST(ScaleMapping, RejectsInvalidParameters)
{
  ScaleMapping m;
  std::string error;

  MappingParameters p = Params(Scale::Major, 2, 1.0, 0.0);
  EXPECT_FALSE(m.Configure(p, error));
  EXPECT_NE(error.find("inverted"), std::string::npos) << error;

  p = Params(Scale::Major, 2, 0.0, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(m.Configure(p, error));

  p = Params(Scale::Major, 0);
  EXPECT_FALSE(m.Configure(p, error));

  p = Params(Scale::Custom, 2); // no steps given
  EXPECT_FALSE(m.Configure(p, error));

  p = Params(Scale::Major, 2);
  p.a4Hz = 0.0;
  EXPECT_FALSE(m.Configure(p, error));

  p = Params(Scale::Major, 2);
  p.tonicKey = 128;
  EXPECT_FALSE(m.Configure(p, error));
}

TEST(ScaleMapping, OctavesThatStayWithinMIDIAreAllowed)
{
  // From C-1 (key 0) the chromatic scale fits 10 octaves + 8 keys; 10 octaves end at 119.
  MappingParameters p = Params(Scale::Chromatic, 10);
  p.tonicKey = 0;
  EXPECT_EQ(Make(p).Keys().back(), 119);
  // Major from C4: the top degree of 5 octaves is B8 = 119; of 6 octaves B9 = 131 > 127.
  p = Params(Scale::Major, 5);
  EXPECT_EQ(Make(p).Keys().back(), 119);
  p.octaves = 6;
  ScaleMapping m;
  std::string error;
  EXPECT_FALSE(m.Configure(p, error));
  EXPECT_NE(error.find("127"), std::string::npos) << error;
  // Exactly 127 at the top is allowed: Major from G4 (67) over 5 octaves tops at 67+59 = 126;
  // tonic 68 reaches 127.
  p = Params(Scale::Major, 5);
  p.tonicKey = 68;
  EXPECT_EQ(Make(p).Keys().back(), 127);
  p.tonicKey = 69;
  EXPECT_FALSE(m.Configure(p, error));
}
