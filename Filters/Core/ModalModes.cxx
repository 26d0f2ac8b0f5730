// SonicVolume core: modes from modal areas (BuildModes, the opacity function, the time
// mapping's DistancePerSecond), paper section 3.4.2; their synthesis is in ModalSynth.cxx.
//
//   I(d) = sum_i A_i * M_i * env_i(d),   M_i = sin(2 pi f_i (t - t_i)),   A = A_ini exp(-m D)
//
// Semantics the header leaves open, decided here:
//
// BuildModes
//  - Areas must be sorted by start, finite, with end >= start and inside [entry, exit] (a
//    relative tolerance of 1e-9 of the ray's extent is accepted and clamped away).
//  - Onset: ScanSpeed t_i = (start - entry) / speed; TotalDuration
//    t_i = (start - entry) / (exit - entry) * totalDuration. Duration: time to the next area's
//    onset; the last one to the exit's time. Equal starts give a duration of 0 (no sound).
//  - Silent areas (key == SilentKey) keep their onset and duration, get amplitude 0 and
//    frequency 0. For Compositing they are transparent (they have no degree, so no opacity).
//  - Absorption: A_i = A_ini * exp(-m * (D_i - entry)), D_i = the area's start, with origin
//    DataEntry (an area at the entry point gets A_ini whatever m is); A_i = A_ini *
//    exp(-m * D_i), D_i from Point1, with origin RayStart (the paper's). Compositing does
//    not apply m (the opacity function is the whole amplitude model there).
//  - Any amplitude below 1e-30 is flushed to exactly 0 (no denormals downstream).
#include "ModalSynth.h"
#include "ModalSynthDetail.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>
#include <vector>

namespace sonicvolume
{

namespace
{

using modal_detail::Fail;
using modal_detail::Str;
using modal_detail::TinyAmplitude;

double FlushTiny(double a)
{
  return std::fabs(a) < TinyAmplitude ? 0.0 : a;
}

bool ValidateOpacity(const OpacityFunction& f, std::string& error)
{
  if (f.x.size() != f.alpha.size())
  {
    return Fail(error,
      "the opacity function has " + std::to_string(f.x.size()) + " x values but " +
        std::to_string(f.alpha.size()) + " alpha values; they must pair up");
  }
  if (!(std::isfinite(f.unitDistance) && f.unitDistance > 0.0))
  {
    return Fail(error,
      "the opacity unit distance must be a positive finite length (got " + Str(f.unitDistance) +
        ")");
  }
  for (std::size_t i = 0; i < f.x.size(); ++i)
  {
    if (!std::isfinite(f.x[i]))
    {
      return Fail(error, "opacity point " + std::to_string(i) + " has a non-finite x");
    }
    if (i > 0 && f.x[i] < f.x[i - 1])
    {
      return Fail(error,
        "the opacity function's x values must be sorted ascending, but point " +
          std::to_string(i) + " (x = " + Str(f.x[i]) + ") comes after x = " + Str(f.x[i - 1]));
    }
    if (!(f.alpha[i] >= 0.0 && f.alpha[i] <= 1.0)) // false for NaN
    {
      return Fail(error,
        "opacity point " + std::to_string(i) + " has alpha = " + Str(f.alpha[i]) +
          ", outside [0, 1]");
    }
  }
  return true;
}

} // namespace

double OpacityFunction::Evaluate(double value) const
{
  const std::size_t n = std::min(this->x.size(), this->alpha.size());
  if (n == 0 || std::isnan(value))
  {
    return 0.0; // NaN has no opacity: transparent
  }
  if (value <= this->x[0])
  {
    return this->alpha[0];
  }
  if (value >= this->x[n - 1])
  {
    return this->alpha[n - 1];
  }
  const auto first = this->x.begin();
  const std::size_t j = static_cast<std::size_t>(std::upper_bound(first, first + n, value) - first);
  const std::size_t i = j - 1; // x[i] <= value < x[j], so x[j] > x[i]
  const double t = (value - this->x[i]) / (this->x[j] - this->x[i]);
  return this->alpha[i] + t * (this->alpha[j] - this->alpha[i]);
}

bool BuildModes(const std::vector<ModalArea>& areas, const ScaleMapping& mapping, double entry,
  double exit, const TimeMapping& time, const AmplitudeModel& amplitude, std::vector<Mode>& modes,
  std::string& error)
{
  modes.clear();
  error.clear();
  if (!std::isfinite(entry) || !std::isfinite(exit))
  {
    return Fail(error,
      "the ray's entry and exit distances must be finite (got entry " + Str(entry) + ", exit " +
        Str(exit) + ")");
  }
  if (!(exit > entry))
  {
    return Fail(error,
      "the exit distance (" + Str(exit) + ") must be greater than the entry distance (" +
        Str(entry) + "): the ray has no extent inside the data");
  }
  const double extent = exit - entry;
  if (!std::isfinite(extent))
  {
    return Fail(error, "the ray's extent inside the data overflows");
  }

  double totalSeconds = 0.0;
  switch (time.mode)
  {
    case TimeMapping::ScanSpeed:
      if (!(std::isfinite(time.speed) && time.speed > 0.0))
      {
        return Fail(error,
          "the scan speed must be a positive finite number of world units per second (got " +
            Str(time.speed) + ")");
      }
      totalSeconds = extent / time.speed;
      break;
    case TimeMapping::TotalDuration:
      if (!(std::isfinite(time.totalDuration) && time.totalDuration > 0.0))
      {
        return Fail(error,
          "the total duration must be a positive finite number of seconds (got " +
            Str(time.totalDuration) + ")");
      }
      totalSeconds = time.totalDuration;
      break;
    default:
      return Fail(error, "unknown time mapping mode " + std::to_string(static_cast<int>(time.mode)));
  }
  if (!(std::isfinite(totalSeconds) && totalSeconds > 0.0))
  {
    return Fail(error,
      "the scan would last " + Str(totalSeconds) + " s (extent " + Str(extent) + " at speed " +
        Str(time.speed) + "); choose another scan speed");
  }

  if (!(std::isfinite(amplitude.initialAmplitude) && amplitude.initialAmplitude >= 0.0))
  {
    return Fail(error,
      "the initial amplitude must be finite and >= 0 (got " + Str(amplitude.initialAmplitude) +
        ")");
  }
  switch (amplitude.mode)
  {
    case AmplitudeModel::Absorption:
      if (!(std::isfinite(amplitude.absorption) && amplitude.absorption >= 0.0))
      {
        return Fail(error,
          "the absorption coefficient m must be finite and >= 0 (got " + Str(amplitude.absorption) +
            ")");
      }
      if (amplitude.origin != AmplitudeModel::DataEntry && amplitude.origin != AmplitudeModel::RayStart)
      {
        return Fail(error,
          "unknown absorption origin " + std::to_string(static_cast<int>(amplitude.origin)));
      }
      break;
    case AmplitudeModel::Compositing:
      if (!ValidateOpacity(amplitude.opacity, error))
      {
        return false;
      }
      break;
    default:
      return Fail(
        error, "unknown amplitude model " + std::to_string(static_cast<int>(amplitude.mode)));
  }

  const double tolerance = 1e-9 * (std::fabs(entry) + std::fabs(exit) + extent);
  for (std::size_t i = 0; i < areas.size(); ++i)
  {
    const ModalArea& a = areas[i];
    const std::string which = "modal area " + std::to_string(i);
    if (!std::isfinite(a.start) || !std::isfinite(a.end))
    {
      return Fail(error, which + " has a non-finite start or end");
    }
    if (a.end < a.start)
    {
      return Fail(error,
        which + " ends (" + Str(a.end) + ") before it starts (" + Str(a.start) + ")");
    }
    if (i > 0 && a.start < areas[i - 1].start)
    {
      return Fail(error,
        which + " starts at " + Str(a.start) + ", before the previous area (" +
          Str(areas[i - 1].start) + "): areas must be sorted along the ray");
    }
    if (a.start < entry - tolerance || a.end > exit + tolerance)
    {
      return Fail(error,
        which + " [" + Str(a.start) + ", " + Str(a.end) + "] lies outside the ray's extent [" +
          Str(entry) + ", " + Str(exit) + "]");
    }
    if (a.key != SilentKey && !(std::isfinite(a.frequency) && a.frequency >= 0.0))
    {
      return Fail(error, which + " has an invalid frequency " + Str(a.frequency));
    }
  }

  try
  {
    modes.resize(areas.size());
  }
  catch (const std::bad_alloc&)
  {
    modes.clear();
    return Fail(error, "out of memory for " + std::to_string(areas.size()) + " modes");
  }

  const double m = amplitude.absorption;
  const double a0 = amplitude.initialAmplitude;
  double accumulated = 0.0; // front-to-back accumulated opacity (eq. 3)
  for (std::size_t i = 0; i < areas.size(); ++i)
  {
    const ModalArea& a = areas[i];
    Mode& mode = modes[i];
    const double start = std::min(std::max(a.start, entry), exit);
    const double end = std::min(std::max(a.end, start), exit);
    const bool silent = a.key == SilentKey;
    mode.distance = a.start;
    mode.length = end - start;
    mode.degree = a.degree;
    mode.key = a.key;
    mode.frequency = silent ? 0.0 : a.frequency;
    if (time.mode == TimeMapping::ScanSpeed)
    {
      mode.onset = (start - entry) / time.speed;
    }
    else
    {
      mode.onset = (start - entry) / extent * time.totalDuration;
    }
    mode.onset = std::min(mode.onset, totalSeconds);

    double amp = 0.0;
    if (!silent)
    {
      if (amplitude.mode == AmplitudeModel::Absorption)
      {
        // m * distance may overflow to +inf: exp(-inf) = 0, never NaN (m and distance >= 0).
        const double absorbed = amplitude.origin == AmplitudeModel::RayStart ? start : start - entry;
        amp = a0 * std::exp(-(m * absorbed));
      }
      else
      {
        const double centre = 0.5 * (mapping.Threshold(a.degree) + mapping.Threshold(a.degree + 1));
        const double alpha = std::min(std::max(amplitude.opacity.Evaluate(centre), 0.0), 1.0);
        const double units = mode.length / amplitude.opacity.unitDistance;
        // alpha_area = 1 - (1 - alpha)^units, via expm1/log1p for small alphas and lengths.
        double alphaArea = 0.0;
        if (units > 0.0 && alpha > 0.0)
        {
          alphaArea = alpha >= 1.0 ? 1.0 : -std::expm1(units * std::log1p(-alpha));
        }
        alphaArea = std::min(std::max(alphaArea, 0.0), 1.0);
        amp = a0 * alphaArea * (1.0 - accumulated);
        accumulated += alphaArea * (1.0 - accumulated);
      }
    }
    mode.amplitude = FlushTiny(amp);
  }
  const double distancePerSecond = DistancePerSecond(time, entry, exit); // one per ray
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const double next = i + 1 < modes.size() ? modes[i + 1].onset : totalSeconds;
    modes[i].duration = std::max(0.0, next - modes[i].onset);
    const double here = std::min(std::max(modes[i].distance, entry), exit);
    const double nextStart =
      i + 1 < modes.size() ? std::min(std::max(modes[i + 1].distance, entry), exit) : exit;
    modes[i].durationDistance = std::max(0.0, nextStart - here);
    modes[i].distancePerSecond = distancePerSecond;
  }
  return true;
}

bool LeastAbsorption(const std::vector<Mode>& modes, double entry, const AmplitudeModel& amplitude,
  AbsorptionLoss& loss)
{
  if (amplitude.mode != AmplitudeModel::Absorption)
  {
    return false;
  }
  bool sounding = false;
  double least = 0.0;
  for (const Mode& m : modes)
  {
    if (m.key == SilentKey)
    {
      continue;
    }
    // BuildModes' absorbed distance: the area's start, clamped into the data.
    const double start = std::max(m.distance, entry);
    const double d = amplitude.origin == AmplitudeModel::RayStart ? start : start - entry;
    least = sounding ? std::min(least, d) : d;
    sounding = true;
  }
  if (!sounding)
  {
    return false;
  }
  const double mD = amplitude.absorption * least;
  loss.distance = least;
  loss.decibels = -20.0 / std::log(10.0) * mD; // 20 log10(exp(-m D))
  // Absorption's doing only: an A_ini that is itself below the floor is not.
  loss.flushed = amplitude.initialAmplitude >= TinyAmplitude &&
    !(amplitude.initialAmplitude * std::exp(-mD) >= TinyAmplitude);
  return true;
}

double DistancePerSecond(const TimeMapping& time, double entry, double exit)
{
  return time.mode == TimeMapping::ScanSpeed ? time.speed : (exit - entry) / time.totalDuration;
}

} // namespace sonicvolume
