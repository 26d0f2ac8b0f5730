#include "SonicTemporalScan.h"

#include "RayMarch.h"
#include "ScaleMapping.h"
#include "SonicFieldSampler.h"
#include "SonicScanParallel.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkMultiProcessController.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace sonicvolume
{
namespace adapter
{
namespace
{
// Grid points with a NaN or infinite value at the corners of the cells the ray crosses, sampled
// every half of the smallest spacing: the policy maps them (OutsideRange), which the user should
// know about. Cheap (a few corners per cell of one ray), unlike a pass over the whole array.
bool RayCrossesNonFinite(const GridField& field, const ScanRay& ray)
{
  const RegularGrid& g = field.grid;
  if (!ray.hit || !g.value)
  {
    return false;
  }
  double smallest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    if (g.dims[a] > 1 && g.spacing[a] != 0.0)
    {
      const double s = std::abs(g.spacing[a]);
      smallest = smallest > 0.0 ? std::min(smallest, s) : s;
    }
  }
  if (!(smallest > 0.0))
  {
    return false;
  }
  const double h = 0.5 * smallest;
  const auto samples = static_cast<long long>(std::ceil((ray.exit - ray.entry) / h)) + 1;
  for (long long k = 0; k < samples; ++k)
  {
    double world[3], x[3];
    ray.PointAt(std::min(ray.exit, ray.entry + k * h), world);
    if (field.toGrid)
    {
      field.toGrid(world, x);
    }
    else
    {
      std::copy(world, world + 3, x);
    }
    int lo[3];
    for (int a = 0; a < 3; ++a)
    {
      const double u = g.dims[a] > 1 ? (x[a] - g.origin[a]) / g.spacing[a] : 0.0;
      lo[a] = std::clamp(static_cast<int>(std::floor(u)), 0, std::max(0, g.dims[a] - 2));
    }
    for (int c = 0; c < 8; ++c)
    {
      const int i = std::min(lo[0] + (c & 1), g.dims[0] - 1);
      const int j = std::min(lo[1] + ((c >> 1) & 1), g.dims[1] - 1);
      const int l = std::min(lo[2] + ((c >> 2) & 1), g.dims[2] - 1);
      if (!std::isfinite(g.value(i, j, l)))
      {
        return true;
      }
    }
  }
  return false;
}
} // namespace

bool ResolveStepRange(const MappingHolder& mapping, vtkDataArray* array, int component,
  vtkMultiProcessController* controller, double range[2], MappingHolder::RangeSource& source,
  std::string& error)
{
  return mapping.ResolveRange(array, component, controller, range, source, error);
}

StepScanSettings DefaultStepSettings(double seconds, double sampleRate)
{
  // The core structs' defaults are Ray Sonification's (Total Duration, Absorption from the data
  // entry, A_ini 1, Non Overlapping, Limit at -1 dBFS); only what differs is set here.
  StepScanSettings settings;
  settings.time.totalDuration = seconds;
  settings.amplitude.absorption = 0.05;
  settings.synth.sampleRate = sampleRate;
  settings.synth.maxSamples = static_cast<std::int64_t>(std::ceil(1200.0 * sampleRate));
  return settings;
}

bool MarchStep(vtkDataSet* input, vtkDataArray* array, int association, const MappingHolder& mapping,
  const StepScanSettings& settings, vtkMultiProcessController* controller, StepMarch& march,
  bool& aborted, std::string& error, const ProgressCallback& progress)
{
  aborted = false;
  march = StepMarch();
  const bool localEmpty = input->GetNumberOfPoints() == 0;
  int component = 0;
  if (array && !SelectComponent(mapping.Get(), array, component, error))
  {
    return false;
  }
  double range[2];
  MappingHolder::RangeSource source = MappingHolder::RangeSource::Data;
  if (!ResolveStepRange(mapping, array, component, controller, range, source, error))
  {
    return false;
  }
  const std::string name = array && array->GetName() ? array->GetName() : "";
  if (source == MappingHolder::RangeSource::NoFiniteValue)
  {
    march.warnings.push_back("'" + name + "' has no finite value; the whole ray follows the "
                                          "OutsideRange policy");
  }
  else if (source == MappingHolder::RangeSource::Data && range[0] == range[1])
  {
    march.warnings.push_back("'" + name + "' is constant (" + std::to_string(range[0]) +
      "): every point maps to the tonic; set a Custom Range to hear its value");
  }
  ScaleMapping scale;
  if (!mapping.Configure(range[0], range[1], scale, error))
  {
    return false;
  }
  RayScan scan;
  scan.SetMapping(scale);
  const double sweep[3] = { 0.0, 0.0, 0.0 };
  if (!scan.SetParallelRays(settings.point1, settings.point2, sweep, 1, error))
  {
    error = "Point1 and Point2 must be distinct finite points";
    return false;
  }
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  const bool exact = settings.exactRequested && image &&
    association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  if (settings.exactRequested && !exact && array)
  {
    march.warnings.push_back("exact crossings need image point data; marching at the fixed "
                             "StepSize of " + std::to_string(settings.stepSize) + " instead");
  }
  GridField field;
  if (exact)
  {
    if (!localEmpty)
    {
      field = ImageField(image, array, component);
      if (!scan.MarchExact(0, field, progress))
      {
        aborted = true;
        return false;
      }
    }
    if (controller)
    {
      GatherExactAreas(controller, scan.Rays()[0]);
    }
  }
  else
  {
    std::unique_ptr<FieldSampler> sampler;
    if (array && !localEmpty)
    {
      sampler.reset(new FieldSampler(
        input, array, association == vtkDataObject::FIELD_ASSOCIATION_POINTS, component));
    }
    double bounds[6];
    input->GetBounds(bounds);
    if (!MarchFixedStepRay(scan, 0, sampler.get(), bounds, localEmpty, settings.stepSize,
          controller, error, progress))
    {
      return false;
    }
    if (scan.Rays()[0].aborted)
    {
      aborted = true;
      return false;
    }
  }
  if (exact && !localEmpty && RayCrossesNonFinite(field, scan.Rays()[0]))
  {
    march.warnings.push_back("the ray crosses NaN or infinite values of '" + name +
      "'; they follow the OutsideRange policy");
  }
  march.ray = scan.Rays()[0];
  march.scale = scale;
  return true;
}

bool SoundStep(const StepMarch& march, const StepScanSettings& settings, StepSound& sound,
  std::string& error)
{
  sound = StepSound();
  sound.hit = march.ray.hit;
  sound.warnings = march.warnings;
  RayScan scan;
  scan.SetMapping(march.scale);
  const double sweep[3] = { 0.0, 0.0, 0.0 };
  if (!scan.SetParallelRays(march.ray.p1, march.ray.p2, sweep, 1, error))
  {
    error = "Point1 and Point2 must be distinct finite points";
    return false;
  }
  scan.Rays()[0] = march.ray; // the marched areas, entry and exit
  if (!scan.BuildModes(settings.time, settings.amplitude, error) ||
    !scan.Synthesize(settings.synth, false, error))
  {
    return false;
  }
  const std::string nyquist = scan.NyquistWarning(settings.synth.sampleRate, settings.synth.timbre);
  if (!nyquist.empty())
  {
    sound.warnings.push_back(nyquist);
  }
  sound.modes = scan.Modes()[0];
  sound.audio = std::move(scan.Channels()[0]);
  return true;
}

} // namespace adapter
} // namespace sonicvolume
