#include "SonicTemporalScan.h"

#include "RayMarch.h"
#include "ScaleMapping.h"
#include "SonicFieldMarch.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkSmartPointer.h"
#include "vtkMultiProcessController.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace sonicvolume
{
namespace adapter
{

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

bool MarchStep(vtkDataObject* input, vtkDataArray* array, const std::string& name, bool onPoints,
  const MappingHolder& mapping, const StepScanSettings& settings,
  vtkMultiProcessController* controller, StepMarch& march, bool& aborted, std::string& error,
  const ProgressCallback& progress)
{
  aborted = false;
  march = StepMarch();
  int component = 0;
  if (array && !SelectComponent(mapping.Get(), array, component, error))
  {
    return false;
  }
  // The march Ray Sonification makes (SonicFieldMarch.h), on this step's data.
  FieldMarch field;
  field.Setup(input, name, onPoints, component, array);
  double range[2];
  MappingHolder::RangeSource source = MappingHolder::RangeSource::Data;
  vtkSmartPointer<vtkDataArray> rangeArray = LocalRangeArray(field);
  if (!ResolveStepRange(mapping, array ? rangeArray.Get() : nullptr, 0, controller, range, source, error))
  {
    return false;
  }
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
  MarchSettings how;
  how.exact = settings.exactRequested;
  how.stepSize = settings.stepSize;
  MarchNotes notes;
  if (!field.March(scan.Rays()[0], scale, how, controller, notes, error, progress))
  {
    return false;
  }
  if (scan.Rays()[0].aborted)
  {
    aborted = true;
    return false;
  }
  for (const std::string& warning : notes.Warnings())
  {
    march.warnings.push_back(warning);
  }
  if (notes.nonFinite > 0)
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
