#include "SonicMappingHolder.h"

#include "SonicFieldAccess.h"
#include "SonicScanParallel.h"
#include "ScaleMapping.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkIntArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkMIDIMapping.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sonicvolume
{
namespace adapter
{

bool SelectComponent(vtkMIDIMapping* settings, vtkDataArray* array, int& component,
  std::string& error)
{
  const int numComps = array->GetNumberOfComponents();
  component = -1;
  if (numComps == 1)
  {
    component = 0;
  }
  else if (settings->GetVectorMode() == vtkMIDIMapping::COMPONENT)
  {
    component = settings->GetComponent();
    if (component < 0 || component >= numComps)
    {
      error = "Component " + std::to_string(component) + " does not exist; '" +
        std::string(array->GetName() ? array->GetName() : "") + "' has " +
        std::to_string(numComps) + " components";
      return false;
    }
  }
  return true;
}

namespace
{
// The MIDI_* arrays record the mapping for scripts and downstream filters; they are no field
// to colour by. ParaView's array lists (the colour menu, array choices) leave out arrays whose
// information has vtkAbstractArray::GUI_HIDE (vtkSMArrayListDomain's default key), and data
// information and Python still see them.
void AddHidden(vtkFieldData* fd, vtkAbstractArray* a)
{
  a->GetInformation()->Set(vtkAbstractArray::GUI_HIDE(), 1);
  fd->AddArray(a);
}

template <typename T, typename ArrayT>
void AddValue(vtkFieldData* fd, const char* name, const T& value)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->InsertNextValue(value);
  AddHidden(fd, a);
}
} // namespace

void RecordMapping(const ScaleMapping& mapping, const char* sourceArray, int component,
  vtkFieldData* fd)
{
  const MappingParameters& p = mapping.Parameters();
  AddValue<std::string, vtkStringArray>(fd, "MIDI_Scale", ScaleName(p.scale));
  AddValue<std::string, vtkStringArray>(fd, "MIDI_OutsideRange", OutsideRangeName(p.outside));
  AddValue<std::string, vtkStringArray>(fd, "MIDI_SourceArray", sourceArray ? sourceArray : "");
  AddValue<int, vtkIntArray>(fd, "MIDI_TonicKey", p.tonicKey);
  AddValue<int, vtkIntArray>(fd, "MIDI_Octaves", p.octaves);
  AddValue<int, vtkIntArray>(fd, "MIDI_Component", component);
  AddValue<double, vtkDoubleArray>(fd, "MIDI_A4Frequency", p.a4Hz);
  if (p.continuousPitch)
  {
    AddValue<int, vtkIntArray>(fd, "MIDI_ContinuousPitch", 1);
  }
  if (p.topNote == TopNote::ClosingOctave)
  {
    AddValue<int, vtkIntArray>(fd, "MIDI_ClosingOctave", 1); // the last degree is f_max alone
  }
  vtkNew<vtkDoubleArray> range;
  range->SetName("MIDI_Range");
  range->InsertNextValue(p.rangeMin);
  range->InsertNextValue(p.rangeMax);
  AddHidden(fd, range);
  vtkNew<vtkIntArray> steps;
  steps->SetName("MIDI_ScaleSteps");
  for (int s : mapping.Steps())
  {
    steps->InsertNextValue(s);
  }
  AddHidden(fd, steps);
  vtkNew<vtkIntArray> keys;
  keys->SetName("MIDI_Keys");
  vtkNew<vtkStringArray> names;
  names->SetName("MIDI_NoteNames");
  vtkNew<vtkDoubleArray> thresholds;
  thresholds->SetName("MIDI_Thresholds");
  for (int n = 0; n < mapping.NumberOfDegrees(); ++n)
  {
    keys->InsertNextValue(mapping.Keys()[n]);
    names->InsertNextValue(KeyName(mapping.Keys()[n]));
    thresholds->InsertNextValue(mapping.Threshold(n));
  }
  thresholds->InsertNextValue(mapping.Threshold(mapping.NumberOfDegrees()));
  AddHidden(fd, keys);
  AddHidden(fd, names);
  AddHidden(fd, thresholds);
}

MappingHolder::MappingHolder()
  : Mapping(vtkSmartPointer<vtkMIDIMapping>::New())
{
}

MappingHolder::~MappingHolder() = default;

bool MappingHolder::Set(vtkMIDIMapping* mapping)
{
  if (!mapping || mapping == this->Mapping)
  {
    return false;
  }
  this->Mapping = mapping;
  return true;
}

vtkMIDIMapping* MappingHolder::Get() const
{
  return this->Mapping;
}

const char* MappingHolder::LegendAnnotations() const
{
  return this->Mapping->GetLegendAnnotations();
}

vtkMTimeType MappingHolder::MTime(vtkMTimeType own) const
{
  return std::max(own, this->Mapping->GetMTime());
}

bool MappingHolder::WantsAllTimeSteps() const
{
  return !this->Mapping->GetUseCustomRange() && this->Mapping->GetRangeOverTime();
}

void MappingHolder::RequestTimeSteps(
  vtkAlgorithm* self, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (this->WantsAllTimeSteps() && inInfo && outInfo)
  {
    this->Sweep.RequestUpdateExtent(inInfo, outInfo,
      TimeRangeSweep::SelectionKey(
        self, this->Mapping->GetVectorMode(), this->Mapping->GetComponent()));
  }
}

bool MappingHolder::SweepTimeSteps(vtkAlgorithm* self, const char* filterName,
  vtkInformation* request, vtkDataArray* array, int component,
  vtkMultiProcessController* controller)
{
  if (!this->WantsAllTimeSteps())
  {
    return false;
  }
  if (request && this->Sweep.Collect(request, array, component, controller, self))
  {
    return true;
  }
  if (!this->Sweep.HasTimeSteps())
  {
    vtkWarningWithObjectMacro(self, << filterName
                                    << ": Range Over All Time Steps is on, but the input has "
                                       "no time steps; the current data's range is used.");
  }
  return false;
}

void MappingHolder::RecordRangeSource(vtkFieldData* fieldData) const
{
  static const char* const names[] = { "Custom", "Data", "AllTimeSteps", "NoFiniteValue" };
  AddValue<std::string, vtkStringArray>(
    fieldData, "MIDI_RangeSource", names[static_cast<int>(this->LastSource)]);
}

bool MappingHolder::ResolveRange(vtkDataArray* array, int component,
  vtkMultiProcessController* controller, double range[2], RangeSource& source,
  std::string& error) const
{
  const bool resolved = this->ResolveRangeOf(array, component, controller, range, source, error);
  this->LastSource = source;
  return resolved;
}

bool MappingHolder::ResolveRangeOf(vtkDataArray* array, int component,
  vtkMultiProcessController* controller, double range[2], RangeSource& source,
  std::string& error) const
{
  if (this->Mapping->GetUseCustomRange())
  {
    this->Mapping->GetCustomRange(range);
    source = RangeSource::Custom;
    if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[1] > range[0]))
    {
      std::ostringstream message;
      message << "the custom range must satisfy min < max with finite values; got [" << range[0]
              << ", " << range[1] << "]";
      error = message.str();
      return false;
    }
    return true;
  }
  const bool allSteps = this->WantsAllTimeSteps() && this->Sweep.Range(range);
  if (!allSteps)
  {
    range[0] = std::numeric_limits<double>::infinity();
    range[1] = -std::numeric_limits<double>::infinity();
    if (array)
    {
      FiniteRange(array, component, range);
    }
    ReduceIntervals(controller, range, 1);
  }
  if (!(range[0] <= range[1]))
  {
    range[0] = range[1] = 0.0;
    source = RangeSource::NoFiniteValue;
    return true;
  }
  source = allSteps ? RangeSource::AllTimeSteps : RangeSource::Data;
  return true;
}

bool MappingHolder::Configure(double lo, double hi, ScaleMapping& mapping, std::string& error) const
{
  return this->Mapping->ToCore(lo, hi, mapping, error);
}

} // namespace adapter
} // namespace sonicvolume
