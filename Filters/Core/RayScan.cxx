#include "RayScan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sonicvolume
{
namespace
{
double Distance(const double a[3], const double b[3])
{
  return std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
    (b[2] - a[2]) * (b[2] - a[2]));
}

// A ray from its end points; false when they are equal or not finite.
bool MakeRay(const double p1[3], const double p2[3], ScanRay& ray)
{
  ray = ScanRay{};
  for (int a = 0; a < 3; ++a)
  {
    ray.p1[a] = p1[a];
    ray.p2[a] = p2[a];
  }
  ray.length = Distance(ray.p1, ray.p2);
  return ray.length > 0.0 && std::isfinite(ray.length);
}

// The end points of ray j of `count` parallel rays: point1/point2 moved by f sweep, with
// f = j / (count - 1) (0 for a single ray).
void ParallelRayEnds(const double point1[3], const double point2[3], const double sweep[3],
  int count, int j, double p1[3], double p2[3])
{
  const double f = count > 1 ? static_cast<double>(j) / (count - 1) : 0.0;
  for (int a = 0; a < 3; ++a)
  {
    p1[a] = point1[a] + f * sweep[a];
    p2[a] = point2[a] + f * sweep[a];
  }
}
} // namespace

void ScanRay::PointAt(double d, double x[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    const double dir = (this->p2[a] - this->p1[a]) / this->length;
    x[a] = this->p1[a] + dir * d;
  }
}

void ScanRay::SourceEnds(double entryPoint[3], double exitPoint[3]) const
{
  const double d0 = this->hit ? this->entry : 0.0, d1 = this->hit ? this->exit : this->length;
  this->PointAt(d0, entryPoint);
  this->PointAt(d1, exitPoint);
}

void MergeAreas(std::vector<ModalArea>& areas, double tolerance)
{
  std::sort(areas.begin(), areas.end(),
    [](const ModalArea& a, const ModalArea& b) { return a.start < b.start; });
  std::vector<ModalArea> merged;
  for (const ModalArea& a : areas)
  {
    if (!merged.empty() && merged.back().key == a.key && merged.back().degree == a.degree &&
      a.start - merged.back().end <= tolerance)
    {
      merged.back().end = std::max(merged.back().end, a.end);
    }
    else
    {
      merged.push_back(a);
    }
  }
  areas.swap(merged);
}

Listener DefaultCameraListener(const double bounds[6])
{
  // vtkRenderer::ResetCamera: the distance that fits the bounding sphere in the 30 degree view
  // angle. 0.017453292519943295 is vtkMath::RadiansFromDegrees's factor (same rounding).
  Listener listener;
  double radius = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    listener.position[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    radius += 0.25 * (bounds[2 * a + 1] - bounds[2 * a]) * (bounds[2 * a + 1] - bounds[2 * a]);
  }
  radius = std::sqrt(radius);
  listener.position[2] += radius > 0.0 ? radius / std::sin(15.0 * 0.017453292519943295) : 1.0;
  const double forward[3] = { 0.0, 0.0, -1.0 }, up[3] = { 0.0, 1.0, 0.0 };
  std::copy(forward, forward + 3, listener.forward);
  std::copy(up, up + 3, listener.up);
  return listener;
}

bool CrossedSubExtent(const double point1[3], const double point2[3], const double sweep[3],
  int rays, const int whole[6], const double origin[3], const double spacing[3], int extent[6])
{
  double bounds[6];
  for (int a = 0; a < 3; ++a)
  {
    const double lo = origin[a] + whole[2 * a] * spacing[a];
    const double hi = origin[a] + whole[2 * a + 1] * spacing[a];
    bounds[2 * a] = std::min(lo, hi);
    bounds[2 * a + 1] = std::max(lo, hi);
  }
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = std::numeric_limits<int>::max();
    extent[2 * a + 1] = std::numeric_limits<int>::lowest();
  }
  bool any = false;
  for (int j = 0; j < rays; ++j)
  {
    double p1[3], p2[3];
    ParallelRayEnds(point1, point2, sweep, rays, j, p1, p2);
    double t0, t1;
    if (!ClipSegmentToBox(p1, p2, bounds, t0, t1))
    {
      continue;
    }
    any = true;
    for (int a = 0; a < 3; ++a)
    {
      if (spacing[a] == 0.0)
      {
        extent[2 * a] = whole[2 * a];
        extent[2 * a + 1] = whole[2 * a + 1];
        continue;
      }
      const double i0 = (p1[a] + t0 * (p2[a] - p1[a]) - origin[a]) / spacing[a];
      const double i1 = (p1[a] + t1 * (p2[a] - p1[a]) - origin[a]) / spacing[a];
      // One point of margin each side: the cells on the ray need all their corners.
      extent[2 * a] = std::min(extent[2 * a], static_cast<int>(std::floor(std::min(i0, i1))) - 1);
      extent[2 * a + 1] =
        std::max(extent[2 * a + 1], static_cast<int>(std::ceil(std::max(i0, i1))) + 1);
    }
  }
  if (!any)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = std::max(extent[2 * a], whole[2 * a]);
    extent[2 * a + 1] = std::min(extent[2 * a + 1], whole[2 * a + 1]);
  }
  return true;
}

std::vector<Mode> NoteSequenceModes(
  const std::vector<int>& keys, double seconds, double a4Frequency)
{
  std::vector<Mode> modes;
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    Mode mode;
    mode.key = keys[i];
    mode.frequency = KeyToFrequency(keys[i], a4Frequency);
    mode.onset = static_cast<double>(i) * seconds;
    mode.duration = seconds;
    mode.amplitude = 0.5;
    modes.push_back(mode);
  }
  return modes;
}

bool SynthesizeRays(const std::vector<std::vector<Mode>>& modes,
  const std::vector<double>& durations, const SynthParameters& synth,
  std::vector<std::vector<float>>& channels, std::vector<SynthReport>& reports, std::string& error,
  const ProgressCallback& progress)
{
  channels.clear();
  reports.clear();
  const std::size_t rays = std::min(modes.size(), durations.size());
  for (std::size_t j = 0; j < rays; ++j)
  {
    std::vector<float> samples;
    SynthReport report;
    ProgressCallback rayProgress;
    if (progress)
    {
      rayProgress = [&progress, j, rays](double done) { return progress((j + done) / rays); };
    }
    if (!Synthesize(modes[j], durations[j], synth, samples, report, error, rayProgress))
    {
      std::vector<std::vector<float>>().swap(channels); // the caller's message needs memory too
      return false;
    }
    channels.push_back(std::move(samples));
    reports.push_back(report);
  }
  return true;
}

bool RayScan::SetParallelRays(const double point1[3], const double point2[3],
  const double sweep[3], int count, std::string& error)
{
  this->RayList.clear();
  if (count < 1)
  {
    error = "the number of rays must be at least 1";
    return false;
  }
  this->RayList.resize(static_cast<std::size_t>(count));
  for (int j = 0; j < count; ++j)
  {
    double p1[3], p2[3];
    ParallelRayEnds(point1, point2, sweep, count, j, p1, p2);
    if (!MakeRay(p1, p2, this->RayList[j]))
    {
      this->RayList.clear();
      error = "Point1 and Point2 must be distinct finite points";
      return false;
    }
  }
  return true;
}

bool RayScan::SetRays(const std::vector<std::array<double, 6>>& ends, std::string& error)
{
  this->RayList.assign(ends.size(), ScanRay{});
  for (std::size_t j = 0; j < ends.size(); ++j)
  {
    if (!MakeRay(ends[j].data(), ends[j].data() + 3, this->RayList[j]))
    {
      this->RayList.clear();
      error = "each ray needs two distinct finite end points";
      return false;
    }
  }
  return true;
}

namespace
{
// The exact areas of `ray` through `field` with `mapping` (in world distances from p1).
std::vector<ModalArea> ExactAreas(const ScanRay& ray, const GridField& field,
  const ScaleMapping& mapping, MarchReport& report, const ProgressCallback& progress)
{
  if (!field.toGrid)
  {
    return sonicvolume::MarchExact(field.grid, mapping, ray.p1, ray.p2, report, progress);
  }
  // The grid's frame: the ray is a straight line there too (the transform is affine), with
  // the same parameter in [0, 1]; distances scale by the ratio of the lengths.
  double q1[3], q2[3];
  field.toGrid(ray.p1, q1);
  field.toGrid(ray.p2, q2);
  std::vector<ModalArea> areas =
    sonicvolume::MarchExact(field.grid, mapping, q1, q2, report, progress);
  const double world =
    std::hypot(ray.p2[0] - ray.p1[0], ray.p2[1] - ray.p1[1], ray.p2[2] - ray.p1[2]);
  const double local = std::hypot(q2[0] - q1[0], q2[1] - q1[1], q2[2] - q1[2]);
  if (local > 0.0 && std::isfinite(local) && world != local)
  {
    const double scale = world / local;
    for (ModalArea& area : areas)
    {
      area.start *= scale;
      area.end *= scale;
    }
    report.entry *= scale;
    report.exit *= scale;
  }
  return areas;
}

// Multiplies the modes' amplitudes by gain (nothing for 1: the default voice stays
// bit-identical).
void ApplyGain(std::vector<Mode>& modes, double gain)
{
  if (gain == 1.0)
  {
    return;
  }
  for (Mode& mode : modes)
  {
    mode.amplitude *= gain;
  }
}
} // namespace

std::vector<ModalArea> MarchGridField(const ScanRay& ray, const GridField& field,
  const ScaleMapping& mapping, MarchReport& report, const ProgressCallback& progress)
{
  return ExactAreas(ray, field, mapping, report, progress);
}

bool RayScan::MarchExact(std::size_t j, const GridField& field, const ProgressCallback& progress)
{
  ScanRay& ray = this->RayList.at(j);
  MarchReport report;
  ray.areas = ExactAreas(ray, field, this->Map, report, progress);
  ray.aborted = report.aborted;
  if (report.aborted)
  {
    return false;
  }
  ray.hit = report.hit;
  ray.entry = report.entry;
  ray.exit = report.exit;
  return true;
}

bool RayScan::MarchVoiceExact(
  std::size_t v, std::size_t j, const GridField& field, const ProgressCallback& progress)
{
  ScanVoice& voice = this->Voices.at(v);
  const ScanRay& ray = this->RayList.at(j);
  voice.areas.resize(this->RayList.size());
  voice.areas[j].clear();
  if (!ray.hit)
  {
    return true;
  }
  MarchReport report;
  voice.areas[j] = ExactAreas(ray, field, voice.mapping, report, progress);
  return !report.aborted;
}

bool RayScan::MarchVoiceFixedStep(std::size_t v, std::size_t j,
  const std::function<double(double)>& sampleAt, double step, std::int64_t maxSamples,
  std::string& error, const ProgressCallback& progress)
{
  ScanVoice& voice = this->Voices.at(v);
  const ScanRay& ray = this->RayList.at(j);
  voice.areas.resize(this->RayList.size());
  voice.areas[j].clear();
  if (!ray.hit)
  {
    return true;
  }
  MarchReport report;
  voice.areas[j] = sonicvolume::MarchFixedStep(
    sampleAt, voice.mapping, ray.entry, ray.exit, step, maxSamples, report, error, progress);
  return error.empty();
}

bool RayScan::MarchFixedStep(std::size_t j, const std::function<double(double)>& sampleAt,
  double entry, double exit, double step, std::int64_t maxSamples, std::string& error,
  const ProgressCallback& progress)
{
  ScanRay& ray = this->RayList.at(j);
  MarchReport report;
  ray.areas = sonicvolume::MarchFixedStep(
    sampleAt, this->Map, entry, exit, step, maxSamples, report, error, progress);
  if (!error.empty())
  {
    return false;
  }
  ray.aborted = report.aborted;
  ray.hit = true;
  ray.entry = entry;
  ray.exit = exit;
  return true;
}

std::function<double(double)> RayScan::AlongRay(const ScanRay& ray, const PointSampler& sampler)
{
  return [&ray, sampler](double distance) {
    double x[3], v = std::numeric_limits<double>::quiet_NaN();
    for (int a = 0; a < 3; ++a)
    {
      x[a] = ray.p1[a] + (ray.p2[a] - ray.p1[a]) * (distance / ray.length);
    }
    const bool ok = sampler && sampler(x, v);
    return ok ? v : std::numeric_limits<double>::quiet_NaN();
  };
}

bool RayScan::SpanInBounds(std::size_t j, const double bounds[6], double& entry, double& exit) const
{
  const ScanRay& ray = this->RayList.at(j);
  double t0 = 0.0, t1 = 0.0;
  if (!ClipSegmentToBox(ray.p1, ray.p2, bounds, t0, t1))
  {
    return false;
  }
  entry = t0 * ray.length;
  exit = t1 * ray.length;
  return true;
}

bool RayScan::BuildModes(const TimeMapping& time, const AmplitudeModel& amplitude, std::string& error)
{
  const std::size_t rays = this->RayList.size();
  this->ModeList.assign(rays, std::vector<Mode>());
  this->DurationList.assign(rays, 0.0);
  this->VoiceList.assign(rays, std::vector<int>());
  const bool scanSpeed = time.mode == TimeMapping::ScanSpeed;
  for (std::size_t j = 0; j < rays; ++j)
  {
    const ScanRay& ray = this->RayList[j];
    if (!ray.hit)
    {
      // Silence as long as the scan would last.
      this->DurationList[j] = scanSpeed ? ray.length / time.speed : time.totalDuration;
      if (!(this->DurationList[j] > 0.0) || !std::isfinite(this->DurationList[j]))
      {
        error = "ScanSpeed and TotalDuration must be positive";
        return false;
      }
      continue;
    }
    std::vector<Mode>& modes = this->ModeList[j];
    if (!sonicvolume::BuildModes(ray.areas, this->Map, ray.entry, ray.exit, time, amplitude, modes, error))
    {
      return false;
    }
    ApplyGain(modes, this->Gain);
    this->VoiceList[j].assign(modes.size(), 1);
    // The extra voices: each its own mapping and gain; Absorption in place of Compositing.
    AmplitudeModel voiceAmplitude = amplitude;
    voiceAmplitude.mode = AmplitudeModel::Absorption;
    for (std::size_t v = 0; v < this->Voices.size(); ++v)
    {
      const ScanVoice& voice = this->Voices[v];
      if (j >= voice.areas.size())
      {
        continue;
      }
      std::vector<Mode> voiceModes;
      if (!sonicvolume::BuildModes(voice.areas[j], voice.mapping, ray.entry, ray.exit, time,
            voiceAmplitude, voiceModes, error))
      {
        return false;
      }
      ApplyGain(voiceModes, voice.gain);
      modes.insert(modes.end(), voiceModes.begin(), voiceModes.end());
      this->VoiceList[j].resize(modes.size(), static_cast<int>(v) + 2);
    }
    this->DurationList[j] = scanSpeed ? (ray.exit - ray.entry) / time.speed : time.totalDuration;
  }
  return true;
}

std::string RayScan::NyquistWarning(double sampleRate, const Timbre& timbre) const
{
  NyquistCount nyquist;
  for (const auto& rayModes : this->ModeList)
  {
    CountAboveNyquist(rayModes, sampleRate, nyquist, timbre);
  }
  return NyquistMessage(nyquist, sampleRate);
}

bool RayScan::Synthesize(
  const SynthParameters& synth, bool everyRay, std::string& error, const ProgressCallback& progress)
{
  const std::size_t rays =
    everyRay ? this->ModeList.size() : std::min<std::size_t>(1, this->ModeList.size());
  // The first `rays` rays (SynthesizeRays stops at the shorter list; the modes are not copied).
  const std::vector<double> durations(
    this->DurationList.begin(), this->DurationList.begin() + static_cast<std::ptrdiff_t>(rays));
  std::vector<SynthReport> reports;
  return SynthesizeRays(this->ModeList, durations, synth, this->ChannelList, reports, error, progress);
}

bool RayScan::Spatialize(const ScanSpatialSettings& settings, const SynthParameters& synth,
  std::string& error, const ProgressCallback& progress)
{
  std::vector<float>().swap(this->LeftChannel);
  std::vector<float>().swap(this->RightChannel);
  this->Description = "mono";
  if (settings.mode == SpatialMode::Mono)
  {
    return true;
  }
  if (this->RayList.empty() || this->ChannelList.empty() || this->DurationList.empty())
  {
    error = "nothing to spatialise: march, build the modes and synthesise first";
    return false;
  }
  // The source moves linearly from the entry point at t = 0 to the exit point at the duration.
  const ScanRay& ray = this->RayList[0];
  double entry[3], exit[3], middle[3];
  ray.SourceEnds(entry, exit);
  for (int a = 0; a < 3; ++a)
  {
    middle[a] = 0.5 * (entry[a] + exit[a]);
  }
  Trajectory path;
  path.times = { 0.0, this->DurationList[0] };
  path.points = { { entry[0], entry[1], entry[2] }, { exit[0], exit[1], exit[2] } };
  const Listener listener =
    settings.automaticListener ? DefaultCameraListener(settings.bounds) : settings.listener;

  SpatialParameters params;
  params.mode = settings.mode == SpatialMode::Hrtf ? SpatialMode::Hrtf : SpatialMode::StereoPan;
  params.sampleRate = synth.sampleRate;
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    d2 += (listener.position[a] - middle[a]) * (listener.position[a] - middle[a]);
  }
  params.referenceDistance =
    settings.referenceDistance > 0.0 ? settings.referenceDistance : std::sqrt(d2);
  std::string description = "constant-power pan";
  if (params.mode == SpatialMode::Hrtf)
  {
    if (!settings.hrtf)
    {
      error = "HRTF spatialisation needs an HRTF";
      return false;
    }
    params.hrtf = settings.hrtf;
    description = params.hrtf->Description();
  }
  SpatialReport report;
  if (!sonicvolume::Spatialize(this->ChannelList[0], path, listener, params, this->LeftChannel,
        this->RightChannel, report, error, progress))
  {
    return false;
  }
  NormalizeChannels({ &this->LeftChannel, &this->RightChannel }, synth.normalization, synth.peakLevel);
  this->Description = description;
  return true;
}

void RayScan::ReleaseAudio()
{
  std::vector<std::vector<float>>().swap(this->ChannelList);
  std::vector<float>().swap(this->LeftChannel);
  std::vector<float>().swap(this->RightChannel);
}

void RayScan::FillMatrix(int columns, int* keys) const
{
  for (std::size_t j = 0; j < this->RayList.size(); ++j)
  {
    const ScanRay& ray = this->RayList[j];
    std::size_t area = 0;
    for (int c = 0; c < columns; ++c)
    {
      const double d = (c + 0.5) / columns * ray.length;
      while (area < ray.areas.size() && ray.areas[area].end <= d)
      {
        ++area;
      }
      const bool inside = area < ray.areas.size() && ray.areas[area].start <= d;
      keys[j * static_cast<std::size_t>(columns) + c] = inside ? ray.areas[area].key : SilentKey;
    }
  }
}

void RayScan::MatrixGeometry(
  int columns, const double sweep[3], double spacing[3], double origin[3]) const
{
  const int rows = static_cast<int>(this->RayList.size());
  const double length = this->RayList.empty() ? 1.0 : this->RayList[0].length;
  const double rowSpacing = rows > 1
    ? std::sqrt(sweep[0] * sweep[0] + sweep[1] * sweep[1] + sweep[2] * sweep[2]) / (rows - 1)
    : 1.0;
  spacing[0] = length / columns;
  spacing[1] = rowSpacing > 0 ? rowSpacing : 1.0;
  spacing[2] = 1.0;
  origin[0] = 0.5 * length / columns;
  origin[1] = 0.0;
  origin[2] = 0.0;
}

} // namespace sonicvolume
