// Private to the SonicVolume::Filters module: how a filter holds its MIDI mapping. The four
// filters that map values to notes (MIDI Field, Ray Sonification, Note Pattern Query, Symmetry
// Probe) each own one MappingHolder; their SetMapping / GetMapping / GetLegendAnnotations /
// GetMTime are one-line forwards to it (the client-server wrappers need those methods on each
// filter class, whose VTK superclasses differ, so a shared base class cannot carry them), and
// they resolve the value range, select the mapped component and record the mapping in their
// outputs the same way. The proxies share one XML block for the mapping
// (XML/MIDIMappingSubProxy.xml.in).
#ifndef SonicMappingHolder_h
#define SonicMappingHolder_h

#include "SonicTimeRangeSweep.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkAlgorithm;
class vtkDataArray;
class vtkInformation;
class vtkFieldData;
class vtkMIDIMapping;
class vtkMultiProcessController;

namespace sonicvolume
{
class ScaleMapping;

namespace adapter
{

/// Which component of `array` the settings map: 0..n-1, or -1 for the magnitude. False with
/// a message when the chosen component does not exist. One-component arrays always give 0.
bool SelectComponent(vtkMIDIMapping* settings, vtkDataArray* array, int& component,
  std::string& error);

/// Adds the MIDI_* arrays that record the mapping to `fieldData`.
void RecordMapping(const ScaleMapping& mapping, const char* sourceArray, int component,
  vtkFieldData* fieldData);

class MappingHolder
{
public:
  /// Starts with a fresh vtkMIDIMapping, so Get() is never null.
  MappingHolder();
  ~MappingHolder();

  /// Takes `mapping` (the proxy's Mapping subproxy); a null or the same mapping is ignored.
  /// True when the mapping changed, so the filter marks itself modified.
  bool Set(vtkMIDIMapping* mapping);
  vtkMIDIMapping* Get() const;
  /// "key;name;..." of every note of the current settings (vtkMIDIMapping's legend).
  const char* LegendAnnotations() const;
  /// The later of `own` (the filter's Superclass::GetMTime()) and the mapping's MTime.
  vtkMTimeType MTime(vtkMTimeType own) const;

  /// Where ResolveRange took the range from.
  enum class RangeSource
  {
    Custom,        // the mapping's CustomRange
    Data,          // the finite range of the array (over every rank)
    AllTimeSteps,  // the finite range over all the input's time steps (RangeOverTime)
    NoFiniteValue  // not one finite value anywhere: [0, 0], every value follows OutsideRange
  };

  /// True when the mapping asks for the range over all time steps (RangeOverTime on, custom
  /// range off).
  bool WantsAllTimeSteps() const;
  /// From the filter's RequestUpdateExtent (any filter with input port 0): with
  /// WantsAllTimeSteps, drives the sweep over the input's time steps (TimeRangeSweep).
  void RequestTimeSteps(vtkAlgorithm* self, vtkInformation* inInfo, vtkInformation* outInfo);
  /// From the filter's RequestData, first thing: true while the sweep visits more steps (the
  /// filter then returns 1 at once, with no output). False when the filter runs as usual;
  /// then, with WantsAllTimeSteps on an input without time steps, warns that the current
  /// step's range is used. `filterName` starts the warning.
  bool SweepTimeSteps(vtkAlgorithm* self, const char* filterName, vtkInformation* request,
    vtkDataArray* array, int component, vtkMultiProcessController* controller);
  /// Whether the sweep over the time steps is under way (a filter with its own sweep over the
  /// steps, Temporal Sonification, lets it finish before its own).
  bool TimeSweepInProgress() const { return this->Sweep.InProgress(); }
  /// How many sweeps over the time steps ran (tests).
  int NumberOfTimeSweeps() const { return this->Sweep.NumberOfSweeps(); }
  /// Adds MIDI_RangeSource ("Custom", "Data", "AllTimeSteps" or "NoFiniteValue": the source
  /// of the last ResolveRange) to `fieldData`.
  void RecordRangeSource(vtkFieldData* fieldData) const;
  /// The value range to map: the custom range (false, with `error`, unless both ends are finite
  /// and min < max), else with WantsAllTimeSteps the swept range over all time steps (already
  /// reduced over the ranks: no collective call) when the input has time steps, else the
  /// finite range of `array`'s mapped value (`component`, -1 for the
  /// magnitude) reduced over every rank of `controller` (null: this process alone; `array` may
  /// be null on a rank without data).
  bool ResolveRange(vtkDataArray* array, int component, vtkMultiProcessController* controller,
    double range[2], RangeSource& source, std::string& error) const;
  /// The core mapping for the range [lo, hi] (vtkMIDIMapping::ToCore).
  bool Configure(double lo, double hi, ScaleMapping& mapping, std::string& error) const;

private:
  MappingHolder(const MappingHolder&) = delete;
  MappingHolder& operator=(const MappingHolder&) = delete;
  bool ResolveRangeOf(vtkDataArray* array, int component, vtkMultiProcessController* controller,
    double range[2], RangeSource& source, std::string& error) const;

  vtkSmartPointer<vtkMIDIMapping> Mapping;
  TimeRangeSweep Sweep;
  mutable RangeSource LastSource = RangeSource::Data;
};

} // namespace adapter
} // namespace sonicvolume

#endif
