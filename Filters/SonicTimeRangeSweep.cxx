#include "SonicTimeRangeSweep.h"

#include "SonicFieldAccess.h"
#include "SonicScanParallel.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationExecutivePortKey.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace sonicvolume
{
namespace adapter
{

using SDDP = vtkStreamingDemandDrivenPipeline;

namespace
{
// Finite min and max of contiguous values in one pass. VTK's GetFiniteRange takes ~170 ms for
// 128^3 floats here (80 ns a value), the sweep's whole cost on a fresh array every step; this
// loop is a few ms, and min/max are exact either way (the same values, no arithmetic).
template <typename T>
bool ContiguousFiniteRange(const T* values, vtkIdType count, double range[2])
{
  T lo = std::numeric_limits<T>::max();
  T hi = std::numeric_limits<T>::lowest();
  bool any = false;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const T v = values[i];
    if (v - v == T(0)) // finite: NaN - NaN and Inf - Inf are NaN
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      any = true;
    }
  }
  range[0] = lo;
  range[1] = hi;
  return any;
}

// The finite range of the mapped value of `array`: the loop above for one-component float and
// double arrays, VTK's (cached) range for the rest.
bool StepRange(vtkDataArray* array, int component, double range[2])
{
  if (array->GetNumberOfComponents() == 1)
  {
    if (auto* floats = vtkFloatArray::FastDownCast(array))
    {
      return ContiguousFiniteRange(floats->GetPointer(0), floats->GetNumberOfTuples(), range);
    }
    if (auto* doubles = vtkDoubleArray::FastDownCast(array))
    {
      return ContiguousFiniteRange(doubles->GetPointer(0), doubles->GetNumberOfTuples(), range);
    }
  }
  return FiniteRange(array, component, range);
}
} // namespace

bool TimeRangeSweep::Key::operator==(const Key& other) const
{
  return this->producer == other.producer && this->producerPort == other.producerPort &&
    this->pipelineMTime == other.pipelineMTime && this->selection == other.selection &&
    this->steps == other.steps;
}

std::string TimeRangeSweep::SelectionKey(vtkAlgorithm* self, int vectorMode, int component)
{
  std::ostringstream key;
  vtkInformation* info = self->GetInputArrayInformation(0);
  if (info && info->Has(vtkDataObject::FIELD_NAME()))
  {
    key << "name:" << info->Get(vtkDataObject::FIELD_NAME());
  }
  else if (info && info->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE()))
  {
    key << "attribute:" << info->Get(vtkDataObject::FIELD_ATTRIBUTE_TYPE());
  }
  if (info && info->Has(vtkDataObject::FIELD_ASSOCIATION()))
  {
    key << ";association:" << info->Get(vtkDataObject::FIELD_ASSOCIATION());
  }
  key << ";mode:" << vectorMode << ";component:" << component;
  return key.str();
}

void TimeRangeSweep::RequestUpdateExtent(
  vtkInformation* inInfo, vtkInformation* outInfo, const std::string& selection)
{
  this->InputHasTimeSteps = inInfo->Has(SDDP::TIME_STEPS()) && inInfo->Length(SDDP::TIME_STEPS()) > 0;
  if (!this->InputHasTimeSteps)
  {
    this->CurrentValid = false;
    this->Sweeping = false;
    return;
  }
  Key key;
  vtkExecutive* producer = nullptr;
  vtkExecutive::PRODUCER()->Get(inInfo, producer, key.producerPort);
  key.producer = producer ? producer->GetAlgorithm() : nullptr;
  // The pipeline MTime (brought up to date at the start of every update) changes with any
  // modification upstream; time requests, including this sweep's, do not change it.
  if (auto* ddp = vtkDemandDrivenPipeline::SafeDownCast(producer))
  {
    key.pipelineMTime = ddp->GetPipelineMTime();
  }
  key.selection = selection;
  const double* steps = inInfo->Get(SDDP::TIME_STEPS());
  key.steps.assign(steps, steps + inInfo->Length(SDDP::TIME_STEPS()));

  const bool hasRealTime = outInfo->Has(SDDP::UPDATE_TIME_STEP());
  const double realTime = hasRealTime ? outInfo->Get(SDDP::UPDATE_TIME_STEP()) : 0.0;
  if (!(this->Sweeping && key == this->Pending))
  {
    if (this->CacheValid && key == this->Cached)
    {
      this->CurrentValid = true;
      return;
    }
    // Stale: visit every step, the requested one last so that its visit is also the run of
    // the filter on the requested data (no extra execution upstream).
    this->Sweeping = true;
    this->Pending = key;
    this->Order = key.steps;
    const auto requested = hasRealTime
      ? std::find(this->Order.begin(), this->Order.end(), realTime)
      : this->Order.end();
    this->ExtraRealRequest = requested == this->Order.end();
    if (!this->ExtraRealRequest)
    {
      std::rotate(requested, requested + 1, this->Order.end());
    }
    this->Next = 0;
    this->Accumulated[0] = std::numeric_limits<double>::infinity();
    this->Accumulated[1] = -std::numeric_limits<double>::infinity();
    this->CurrentValid = false;
  }
  if (this->Next < this->Order.size())
  {
    inInfo->Set(SDDP::UPDATE_TIME_STEP(), this->Order[this->Next]);
  }
  else if (hasRealTime)
  {
    inInfo->Set(SDDP::UPDATE_TIME_STEP(), realTime);
  }
  else
  {
    inInfo->Remove(SDDP::UPDATE_TIME_STEP()); // the request had no time: none upstream either
  }
}

bool TimeRangeSweep::Collect(vtkInformation* request, vtkDataArray* array, int component,
  vtkMultiProcessController* controller, vtkAlgorithm* self)
{
  if (!this->Sweeping)
  {
    return false;
  }
  if (this->Next < this->Order.size())
  {
    double range[2];
    if (array && StepRange(array, component, range))
    {
      this->Accumulated[0] = std::min(this->Accumulated[0], range[0]);
      this->Accumulated[1] = std::max(this->Accumulated[1], range[1]);
    }
    ++this->Next;
    self->UpdateProgress(static_cast<double>(this->Next) / (this->Order.size() + 1));
    if (this->Next < this->Order.size())
    {
      request->Set(SDDP::CONTINUE_EXECUTING(), 1);
      return true;
    }
    // Every step seen on this rank: one collective reduction, then the cache.
    ReduceIntervals(controller, this->Accumulated, 1);
    this->Cached = this->Pending;
    this->CachedRange[0] = this->Accumulated[0];
    this->CachedRange[1] = this->Accumulated[1];
    this->CacheValid = true;
    this->CurrentValid = true;
    ++this->Sweeps;
    if (this->ExtraRealRequest)
    {
      request->Set(SDDP::CONTINUE_EXECUTING(), 1);
      return true;
    }
  }
  // The requested time has arrived: the filter runs on it.
  this->Sweeping = false;
  request->Remove(SDDP::CONTINUE_EXECUTING());
  return false;
}

bool TimeRangeSweep::Range(double range[2]) const
{
  if (!this->CurrentValid)
  {
    return false;
  }
  range[0] = this->CachedRange[0];
  range[1] = this->CachedRange[1];
  return true;
}

} // namespace adapter
} // namespace sonicvolume
