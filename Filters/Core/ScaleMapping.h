// SonicVolume core: the auditory transfer function of the paper, section 3.4.1.
//
//   value f  ->  scale degree n  ->  MIDI key  ->  frequency in Hz
//
// Plain C++17 with no VTK: the filters in Filters/ adapt it, and the ray sonification and
// pattern-query code reuse it so that every part of the plugin maps values to notes alike.
#ifndef SonicVolume_ScaleMapping_h
#define SonicVolume_ScaleMapping_h

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace sonicvolume
{

/// Scales with a built-in interval pattern; Custom takes the steps from the user.
enum class Scale : int
{
  Major = 0,          // T T S T T T S (the paper's Cmaj)
  NaturalMinor = 1,   // T S T T S T T
  HarmonicMinor = 2,  // T S T T S 3 S
  MajorPentatonic = 3,
  MinorPentatonic = 4,
  Chromatic = 5,
  WholeTone = 6,
  Custom = 7
};

/// What a value outside [f_min, f_max], or a NaN/Inf, becomes.
enum class OutsideRange : int
{
  Tonic = 0,  // degree 0: the paper's choice, the listener's reference pitch
  Clamp = 1,  // nearest end of the scale (NaN has no nearest end and goes to the tonic)
  Silent = 2  // degree -1, key -1, frequency 0: no sound
};

/// Which note f = f_max gets.
enum class TopNote : int
{
  TopDegree = 0,    // degree N-1, like the values just below it (every degree equally wide)
  ClosingOctave = 1 // the paper's n = floor((f - f_min) / dd) = N: the tonic an octave (or
                    // Octaves octaves) up, reached by f = f_max alone, as an extra degree N
};

/// Sentinels written for Silent values.
constexpr int SilentDegree = -1;
constexpr int SilentKey = -1;

/// Interval pattern (semitone steps between successive degrees) of a built-in scale.
/// Returns an empty vector for Scale::Custom.
std::vector<int> ScaleSteps(Scale scale);

/// Human-readable scale name, e.g. "Major".
const char* ScaleName(Scale scale);
const char* OutsideRangeName(OutsideRange policy);

/// Parses a custom step list such as "2 2 1 2 2 2 1" or "2,2,1". On failure returns false and
/// sets `error` to a message naming the offending token.
bool ParseSteps(const std::string& text, std::vector<int>& steps, std::string& error);

/// Equal-temperament frequency of a MIDI key: a4 * 2^((key - 69) / 12).
inline double KeyToFrequency(double key, double a4Hz = 440.0)
{
  return a4Hz * std::exp2((key - 69.0) / 12.0);
}

/// Note name with octave in scientific pitch notation (60 -> "C4", 61 -> "C#4").
std::string KeyName(int key);

/// Parameters of one mapping; validated by ScaleMapping::Configure.
struct MappingParameters
{
  Scale scale = Scale::Major;
  std::vector<int> customSteps; // used when scale == Custom
  int octaves = 2;
  int tonicKey = 60;            // C4
  double rangeMin = 0.0;
  double rangeMax = 1.0;
  double a4Hz = 440.0;
  OutsideRange outside = OutsideRange::Tonic;
  /// Continuous pitch (default off): Note::frequency follows the value itself instead of the
  /// degree's key (see ScaleMapping::ContinuousKey); degree and key stay quantised.
  bool continuousPitch = false;
  TopNote topNote = TopNote::TopDegree;
};

/// One mapped value.
struct Note
{
  int degree;       // 0 .. N-1, or SilentDegree
  int key;          // MIDI key, or SilentKey
  double frequency; // Hz, or 0 for silence
};

/// The value -> degree -> key -> Hz mapping.
///
/// Degrees: N = steps-per-octave * octaves. Degree n covers [f_min + n*dd, f_min + (n+1)*dd)
/// with dd = (f_max - f_min)/N, so every degree has the same width. By default the top degree
/// N-1 is closed on the right: f = f_max maps to degree N-1, not to an extra degree N that
/// only the single value f_max could reach. TopNote::ClosingOctave adds that degree N (the
/// paper's floor rule): its key closes the octave, its interval is [f_max, f_max], and
/// NumberOfDegrees() is N + 1. Clamp sends values above the range to it; continuous pitch
/// still ends at degree N-1's key.
///
/// A range with f_max == f_min (a constant field) is accepted as degenerate: every finite
/// value maps to the tonic and IsDegenerate() is true so the caller can warn.
class ScaleMapping
{
public:
  /// Validates and precomputes. Returns false with a message in `error` for: unknown or empty
  /// scale, non-positive steps, octaves < 1, keys outside 0..127, a non-finite or inverted
  /// range, or a non-positive A4.
  bool Configure(const MappingParameters& params, std::string& error);

  const MappingParameters& Parameters() const { return this->Params; }
  const std::vector<int>& Steps() const { return this->StepPattern; }
  int NumberOfDegrees() const { return static_cast<int>(this->DegreeKeys.size()); }
  bool IsDegenerate() const { return this->Degenerate; }

  /// MIDI key and frequency of each degree, 0 .. N-1.
  const std::vector<int>& Keys() const { return this->DegreeKeys; }
  const std::vector<double>& Frequencies() const { return this->DegreeFrequencies; }

  /// Degree of a value; follows the OutsideRange policy for values out of range or non-finite.
  /// Inline and branch-light: it is the inner loop of every filter.
  ///
  /// Exact for any finite range: the result is the n with Threshold(n) <= f < Threshold(n+1)
  /// (f == max in the top degree), the same thresholds the ray marcher solves for. A first
  /// guess from the scaled offset is checked against the stored thresholds; when it is wrong
  /// (a value within rounding of a threshold, or a range so wide or so narrow that the scaled
  /// offset is not representable) a binary search over the thresholds decides.
  int Degree(double f) const
  {
    if (f >= this->Params.rangeMin && f <= this->Params.rangeMax) // false for NaN
    {
      if (this->Degenerate)
      {
        return 0;
      }
      // Clamp in double before the conversion: a NaN or an out-of-range product must never
      // reach the int cast (undefined behaviour, and an index into the threshold table).
      double x = (f - this->Params.rangeMin) * this->DegreesPerUnit;
      x = x > 0.0 ? x : 0.0;
      x = x < this->LastDegree ? x : this->LastDegree;
      const int n = static_cast<int>(x);
      if (f >= this->Thresholds[n] && (n == this->LastDegree || f < this->Thresholds[n + 1]))
      {
        return n;
      }
      return this->SearchDegree(f);
    }
    return this->OutsideDegree(f);
  }

  /// The note of a value. With continuousPitch, `frequency` is ContinuousFrequency(f) (the
  /// degree and key are still the quantised ones).
  Note Map(double f) const
  {
    const int n = this->Degree(f);
    if (n < 0)
    {
      return Note{ SilentDegree, SilentKey, 0.0 };
    }
    return Note{ n, this->DegreeKeys[n],
      this->Params.continuousPitch ? this->ContinuousFrequency(f) : this->DegreeFrequencies[n] };
  }

  bool IsContinuous() const { return this->Params.continuousPitch; }

  /// The continuous-pitch key of a value, not quantised: linear in the value from the tonic
  /// key K_0 at f_min to the top degree's key K_{N-1} at f_max,
  ///   k(f) = K_0 + (K_{N-1} - K_0) (f - f_min) / (f_max - f_min),
  /// so that a tiny difference of values gives a tiny difference of pitch. Values outside the
  /// range and NaN/Inf follow the OutsideRange policy: Tonic -> K_0, Clamp -> the nearer end
  /// (NaN -> K_0), Silent -> SilentKey. A degenerate range gives K_0. Valid in either mode.
  double ContinuousKey(double f) const;

  /// KeyToFrequency(ContinuousKey(f)), or 0 for a silent value.
  double ContinuousFrequency(double f) const;

  /// The value a run of the ray counts with when its mean value gives the continuous pitch:
  /// f itself inside the range; outside it and for NaN/Inf the value the policy puts there
  /// (Tonic -> f_min, Clamp -> the nearer end, NaN -> f_min). Silent values give NaN.
  double EffectiveValue(double f) const;

  /// Lower threshold of degree n: f_min + n * dd (n = N gives f_max). Used by the ray marcher
  /// to solve for the exact crossings. Non-decreasing in n for any finite range (a range
  /// whose width overflows a double is interpolated without forming the width).
  double Threshold(int n) const;

private:
  int OutsideDegree(double f) const;
  int SearchDegree(double f) const;

  MappingParameters Params;
  std::vector<int> StepPattern;
  std::vector<int> DegreeKeys;
  std::vector<double> DegreeFrequencies;
  std::vector<double> Thresholds; // N + 1 values, Thresholds[N] == f_max (one more, also
                                  // f_max, with the closing octave note)
  double DegreesPerUnit = 0.0;
  int LastDegree = 0;
  int ContinuousTopKey = 0; // the key continuous pitch reaches at f_max (degree N-1's)
  bool Degenerate = false;
};

} // namespace sonicvolume

#endif
