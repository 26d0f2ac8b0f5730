#include "ScaleMapping.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace sonicvolume
{

std::vector<int> ScaleSteps(Scale scale)
{
  switch (scale)
  {
    case Scale::Major:
      return { 2, 2, 1, 2, 2, 2, 1 };
    case Scale::NaturalMinor:
      return { 2, 1, 2, 2, 1, 2, 2 };
    case Scale::HarmonicMinor:
      return { 2, 1, 2, 2, 1, 3, 1 };
    case Scale::MajorPentatonic:
      return { 2, 2, 3, 2, 3 };
    case Scale::MinorPentatonic:
      return { 3, 2, 2, 3, 2 };
    case Scale::Chromatic:
      return std::vector<int>(12, 1);
    case Scale::WholeTone:
      return std::vector<int>(6, 2);
    case Scale::Custom:
      break;
  }
  return {};
}

const char* ScaleName(Scale scale)
{
  switch (scale)
  {
    case Scale::Major:
      return "Major";
    case Scale::NaturalMinor:
      return "NaturalMinor";
    case Scale::HarmonicMinor:
      return "HarmonicMinor";
    case Scale::MajorPentatonic:
      return "MajorPentatonic";
    case Scale::MinorPentatonic:
      return "MinorPentatonic";
    case Scale::Chromatic:
      return "Chromatic";
    case Scale::WholeTone:
      return "WholeTone";
    case Scale::Custom:
      return "Custom";
  }
  return "Unknown";
}

const char* OutsideRangeName(OutsideRange policy)
{
  switch (policy)
  {
    case OutsideRange::Tonic:
      return "Tonic";
    case OutsideRange::Clamp:
      return "Clamp";
    case OutsideRange::Silent:
      return "Silent";
  }
  return "Unknown";
}

bool ParseSteps(const std::string& text, std::vector<int>& steps, std::string& error)
{
  steps.clear();
  std::string normalized = text;
  for (char& c : normalized)
  {
    if (c == ',' || c == ';')
    {
      c = ' ';
    }
  }
  std::istringstream in(normalized);
  std::string token;
  int position = 0;
  while (in >> token)
  {
    ++position;
    char* end = nullptr;
    const long value = std::strtol(token.c_str(), &end, 10);
    if (end == token.c_str() || *end != '\0' || value < 1 || value > 12)
    {
      error = "custom scale step '" + token + "' at position " + std::to_string(position) +
        " is not a whole number of semitones from 1 to 12";
      return false;
    }
    steps.push_back(static_cast<int>(value));
  }
  if (steps.empty())
  {
    error = "custom scale has no steps; give semitone steps such as \"2 2 1 2 2 2 1\"";
    return false;
  }
  return true;
}

std::string KeyName(int key)
{
  static const char* const names[12] = { "C", "C#", "D", "D#", "E", "F", "F#", "G", "G#", "A",
    "A#", "B" };
  if (key < 0 || key > 127)
  {
    return "-";
  }
  // MIDI 60 is C4, so MIDI 0 is C-1.
  return std::string(names[key % 12]) + std::to_string(key / 12 - 1);
}

bool ScaleMapping::Configure(const MappingParameters& params, std::string& error)
{
  this->StepPattern = params.scale == Scale::Custom ? params.customSteps : ScaleSteps(params.scale);
  if (static_cast<int>(params.scale) < 0 || static_cast<int>(params.scale) > 7)
  {
    error = "unknown scale " + std::to_string(static_cast<int>(params.scale));
    return false;
  }
  if (this->StepPattern.empty())
  {
    error = "custom scale has no steps; give semitone steps such as \"2 2 1 2 2 2 1\"";
    return false;
  }
  for (int step : this->StepPattern)
  {
    if (step < 1)
    {
      error = "scale steps must be at least one semitone, got " + std::to_string(step);
      return false;
    }
  }
  if (params.octaves < 1)
  {
    error = "Octaves must be at least 1, got " + std::to_string(params.octaves);
    return false;
  }
  if (params.tonicKey < 0 || params.tonicKey > 127)
  {
    error = "TonicKey must be a MIDI key from 0 to 127, got " + std::to_string(params.tonicKey);
    return false;
  }
  if (!(params.a4Hz > 0.0) || !std::isfinite(params.a4Hz))
  {
    error = "A4 frequency must be a positive number of Hz";
    return false;
  }
  if (!std::isfinite(params.rangeMin) || !std::isfinite(params.rangeMax))
  {
    error = "value range must be finite";
    return false;
  }
  if (params.rangeMax < params.rangeMin)
  {
    error = "value range is inverted: max " + std::to_string(params.rangeMax) + " < min " +
      std::to_string(params.rangeMin);
    return false;
  }
  if (params.outside != OutsideRange::Tonic && params.outside != OutsideRange::Clamp &&
    params.outside != OutsideRange::Silent)
  {
    error = "unknown OutsideRange policy " + std::to_string(static_cast<int>(params.outside));
    return false;
  }

  const int perOctave = static_cast<int>(this->StepPattern.size());
  const long long degrees = static_cast<long long>(perOctave) * params.octaves;
  // The top degree is N-1: one step below the closing octave note, which TopNote::ClosingOctave
  // adds as degree N.
  long long key = params.tonicKey;
  std::vector<int> keys;
  for (long long n = 0; n < degrees; ++n)
  {
    if (key > 127)
    {
      error = "the scale runs past MIDI key 127: degree " + std::to_string(n) + " of " +
        std::to_string(degrees) + " would be key " + std::to_string(key) +
        "; lower Octaves or TonicKey";
      return false;
    }
    keys.push_back(static_cast<int>(key));
    key += this->StepPattern[n % perOctave];
  }
  const int continuousTopKey = keys.back();
  if (params.topNote == TopNote::ClosingOctave)
  {
    if (key > 127)
    {
      error = "the closing octave note (Top Note: Closing Octave) would be key " +
        std::to_string(key) + ", past MIDI key 127; lower Octaves or TonicKey";
      return false;
    }
    keys.push_back(static_cast<int>(key));
  }
  else if (params.topNote != TopNote::TopDegree)
  {
    error = "unknown TopNote " + std::to_string(static_cast<int>(params.topNote));
    return false;
  }

  // Every key's frequency must be a finite, positive number of Hz (A4 = 1e308 would make the
  // keys above A4 Inf).
  std::vector<double> frequencies(keys.size());
  for (size_t n = 0; n < keys.size(); ++n)
  {
    frequencies[n] = KeyToFrequency(keys[n], params.a4Hz);
    if (!(frequencies[n] > 0.0) || !std::isfinite(frequencies[n]))
    {
      std::ostringstream message;
      message << "A4 frequency " << params.a4Hz << " Hz gives key " << keys[n] << " ("
              << KeyName(keys[n]) << ") a frequency that is not a finite positive number";
      error = message.str();
      return false;
    }
  }

  this->Params = params;
  this->DegreeKeys = std::move(keys);
  this->DegreeFrequencies = std::move(frequencies);
  this->LastDegree = static_cast<int>(this->DegreeKeys.size()) - 1; // N-1, or N with the closing note
  this->ContinuousTopKey = continuousTopKey;
  this->Degenerate = !(params.rangeMax > params.rangeMin);
  // The width overflows for ranges such as [-1e308, 1e308]; it is a denormal (or rounds to
  // one) for ranges such as [0, 1e-320]. Neither may produce Inf or NaN thresholds.
  const double span = params.rangeMax - params.rangeMin;
  const bool finiteSpan = std::isfinite(span);
  this->DegreesPerUnit = 0.0;
  if (!this->Degenerate && finiteSpan)
  {
    const double perUnit = static_cast<double>(degrees) / span;
    this->DegreesPerUnit = std::isfinite(perUnit) ? perUnit : 0.0; // 0: always search
  }
  this->Thresholds.resize(this->DegreeKeys.size() + 1);
  for (long long n = 0; n <= degrees; ++n)
  {
    const double a = static_cast<double>(n) / static_cast<double>(degrees);
    double t = finiteSpan ? params.rangeMin + span * a
                          : params.rangeMin * (1.0 - a) + params.rangeMax * a;
    // Rounding may not make the thresholds step backwards or leave the range.
    t = std::min(std::max(t, n > 0 ? this->Thresholds[n - 1] : params.rangeMin), params.rangeMax);
    this->Thresholds[n] = t;
  }
  this->Thresholds[0] = params.rangeMin;
  this->Thresholds[degrees] = params.rangeMax;
  this->Thresholds.back() = params.rangeMax; // the closing note's interval is [f_max, f_max]
  return true;
}

int ScaleMapping::SearchDegree(double f) const
{
  // The number of inner thresholds 1..N-1 at or below f: the n with T[n] <= f < T[n+1].
  const auto first = this->Thresholds.begin() + 1;
  const auto last = this->Thresholds.begin() + this->LastDegree + 1;
  return static_cast<int>(std::upper_bound(first, last, f) - first);
}

double ScaleMapping::Threshold(int n) const
{
  if (n <= 0)
  {
    return this->Params.rangeMin;
  }
  if (n >= static_cast<int>(this->Thresholds.size()))
  {
    return this->Params.rangeMax;
  }
  return this->Thresholds[n];
}

double ScaleMapping::EffectiveValue(double f) const
{
  const double lo = this->Params.rangeMin;
  const double hi = this->Params.rangeMax;
  if (f >= lo && f <= hi)
  {
    return f;
  }
  switch (this->Params.outside)
  {
    case OutsideRange::Tonic:
      return lo;
    case OutsideRange::Silent:
      return std::numeric_limits<double>::quiet_NaN();
    case OutsideRange::Clamp:
      return f > hi ? hi : lo; // NaN compares false and goes to the tonic
  }
  return lo;
}

double ScaleMapping::ContinuousKey(double f) const
{
  if (this->DegreeKeys.empty())
  {
    return SilentKey;
  }
  const double v = this->EffectiveValue(f);
  if (!(v == v))
  {
    return SilentKey;
  }
  const double k0 = this->DegreeKeys.front();
  if (this->Degenerate)
  {
    return k0;
  }
  const double lo = this->Params.rangeMin;
  const double hi = this->Params.rangeMax;
  // Halved when the width overflows a double (a range such as [-1e308, 1e308]).
  const bool finiteSpan = std::isfinite(hi - lo);
  const double t = finiteSpan ? (v - lo) / (hi - lo) : (0.5 * v - 0.5 * lo) / (0.5 * hi - 0.5 * lo);
  return k0 + (this->ContinuousTopKey - k0) * t;
}

double ScaleMapping::ContinuousFrequency(double f) const
{
  const double key = this->ContinuousKey(f);
  return key < 0.0 ? 0.0 : KeyToFrequency(key, this->Params.a4Hz);
}

int ScaleMapping::OutsideDegree(double f) const
{
  switch (this->Params.outside)
  {
    case OutsideRange::Tonic:
      return 0;
    case OutsideRange::Silent:
      return SilentDegree;
    case OutsideRange::Clamp:
      // NaN compares false both ways and lands on the tonic.
      return f > this->Params.rangeMax ? this->LastDegree : 0;
  }
  return 0;
}

} // namespace sonicvolume
