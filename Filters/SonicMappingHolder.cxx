#include "SonicMappingHolder.h"

#include "SonicMappingAdapter.h"

#include "vtkCommunicator.h"
#include "vtkMIDIMapping.h"
#include "vtkMultiProcessController.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sonicvolume
{
namespace adapter
{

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

const char* MappingHolder::LegendAnnotations() const
{
  return this->Mapping->GetLegendAnnotations();
}

vtkMTimeType MappingHolder::MTime(vtkMTimeType own) const
{
  return std::max(own, this->Mapping->GetMTime());
}

bool MappingHolder::ResolveRange(vtkDataArray* array, int component,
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
  range[0] = std::numeric_limits<double>::infinity();
  range[1] = -std::numeric_limits<double>::infinity();
  if (array)
  {
    FiniteRange(array, component, range);
  }
  if (controller)
  {
    // min of the minima and of the negated maxima: one collective call for both ends.
    double local[2] = { range[0], -range[1] }, global[2];
    controller->AllReduce(local, global, 2, vtkCommunicator::MIN_OP);
    range[0] = global[0];
    range[1] = -global[1];
  }
  if (!(range[0] <= range[1]))
  {
    range[0] = range[1] = 0.0;
    source = RangeSource::NoFiniteValue;
    return true;
  }
  source = RangeSource::Data;
  return true;
}

bool MappingHolder::Configure(double lo, double hi, ScaleMapping& mapping, std::string& error) const
{
  return adapter::Configure(this->Mapping, lo, hi, mapping, error);
}

} // namespace adapter
} // namespace sonicvolume
