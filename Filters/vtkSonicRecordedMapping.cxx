#include "vtkSonicRecordedMapping.h"

#include "ScaleMapping.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkSonicRecordedMapping);

struct vtkSonicRecordedMapping::Internals
{
  sonicvolume::ScaleMapping Mapping;
  bool Valid = false;
};

vtkSonicRecordedMapping::vtkSonicRecordedMapping()
  : Internal(new Internals)
{
}

vtkSonicRecordedMapping::~vtkSonicRecordedMapping() = default;

namespace
{
vtkDataArray* Numbers(vtkFieldData* fd, const char* name, vtkIdType atLeast)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && a->GetNumberOfTuples() >= atLeast ? a : nullptr;
}
} // namespace

bool vtkSonicRecordedMapping::ReadFieldData(vtkFieldData* fd)
{
  this->Internal->Valid = false;
  this->Error.clear();
  if (!fd)
  {
    this->Error = "no field data";
    return false;
  }
  vtkDataArray* steps = Numbers(fd, "MIDI_ScaleSteps", 1);
  vtkDataArray* tonic = Numbers(fd, "MIDI_TonicKey", 1);
  vtkDataArray* octaves = Numbers(fd, "MIDI_Octaves", 1);
  vtkDataArray* range = Numbers(fd, "MIDI_Range", 2);
  vtkDataArray* a4 = Numbers(fd, "MIDI_A4Frequency", 1);
  auto* outside = vtkStringArray::SafeDownCast(fd->GetAbstractArray("MIDI_OutsideRange"));
  if (!steps || !tonic || !octaves || !range || !a4 || !outside || outside->GetNumberOfValues() < 1)
  {
    this->Error = "the field data holds no recorded mapping (MIDI_* arrays of a SonicVolume filter)";
    return false;
  }
  // The recorded steps are the scale's: a custom scale of them is the same mapping.
  sonicvolume::MappingParameters p;
  p.scale = sonicvolume::Scale::Custom;
  for (vtkIdType i = 0; i < steps->GetNumberOfTuples(); ++i)
  {
    p.customSteps.push_back(static_cast<int>(steps->GetTuple1(i)));
  }
  p.tonicKey = static_cast<int>(tonic->GetTuple1(0));
  p.octaves = static_cast<int>(octaves->GetTuple1(0));
  p.rangeMin = range->GetTuple1(0); // two tuples: min, max
  p.rangeMax = range->GetTuple1(1);
  p.a4Hz = a4->GetTuple1(0);
  const std::string policy = outside->GetValue(0);
  p.outside = policy == "Clamp" ? sonicvolume::OutsideRange::Clamp
    : policy == "Silent"        ? sonicvolume::OutsideRange::Silent
                                : sonicvolume::OutsideRange::Tonic;
  vtkDataArray* continuous = Numbers(fd, "MIDI_ContinuousPitch", 1);
  p.continuousPitch = continuous && continuous->GetTuple1(0) != 0.0;
  vtkDataArray* closing = Numbers(fd, "MIDI_ClosingOctave", 1);
  p.topNote = closing && closing->GetTuple1(0) != 0.0 ? sonicvolume::TopNote::ClosingOctave
                                                     : sonicvolume::TopNote::TopDegree;
  std::string error;
  if (!this->Internal->Mapping.Configure(p, error))
  {
    this->Error = "the recorded mapping is invalid: " + error;
    return false;
  }
  auto* source = vtkStringArray::SafeDownCast(fd->GetAbstractArray("MIDI_SourceArray"));
  this->SourceArray = source && source->GetNumberOfValues() > 0 ? source->GetValue(0) : "";
  vtkDataArray* component = Numbers(fd, "MIDI_Component", 1);
  this->Component = component ? static_cast<int>(component->GetTuple1(0)) : 0;
  this->Internal->Valid = true;
  return true;
}

bool vtkSonicRecordedMapping::IsValid() const
{
  return this->Internal->Valid;
}

int vtkSonicRecordedMapping::MapToKey(double value) const
{
  return this->Internal->Valid ? this->Internal->Mapping.Map(value).key : -1;
}

double vtkSonicRecordedMapping::MapToFrequency(double value) const
{
  return this->Internal->Valid ? this->Internal->Mapping.Map(value).frequency : 0.0;
}

double vtkSonicRecordedMapping::GetA4Frequency() const
{
  return this->Internal->Mapping.Parameters().a4Hz;
}

double vtkSonicRecordedMapping::ValueOf(vtkDataArray* array, vtkIdType i) const
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!array || i < 0 || i >= array->GetNumberOfTuples())
  {
    return nan;
  }
  const int n = array->GetNumberOfComponents();
  if (n == 1)
  {
    return array->GetComponent(i, 0);
  }
  if (this->Component >= 0)
  {
    return this->Component < n ? array->GetComponent(i, this->Component) : nan;
  }
  double sum = 0.0;
  for (int c = 0; c < n; ++c)
  {
    const double v = array->GetComponent(i, c);
    sum += v * v;
  }
  return std::sqrt(sum);
}

void vtkSonicRecordedMapping::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Valid: " << this->IsValid() << "\n";
  os << indent << "SourceArray: " << this->SourceArray << "\n";
  os << indent << "Component: " << this->Component << "\n";
  os << indent << "Error: " << this->Error << "\n";
}
