#include "SonicScanParallel.h"

#include "vtkCommunicator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sonicvolume
{
namespace adapter
{

vtkMultiProcessController* ParallelController()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return (c && c->GetNumberOfProcesses() > 1) ? c : nullptr;
}

void ReduceIntervals(vtkMultiProcessController* controller, double* intervals, int count)
{
  if (!controller)
  {
    return;
  }
  std::vector<double> local(2 * static_cast<std::size_t>(count)), global(local.size());
  for (int i = 0; i < count; ++i)
  {
    local[2 * i] = intervals[2 * i];
    local[2 * i + 1] = -intervals[2 * i + 1];
  }
  controller->AllReduce(local.data(), global.data(), static_cast<vtkIdType>(local.size()),
    vtkCommunicator::MIN_OP);
  for (int i = 0; i < count; ++i)
  {
    intervals[2 * i] = global[2 * i];
    intervals[2 * i + 1] = -global[2 * i + 1];
  }
}

bool WholeBounds(vtkDataObject* input, vtkInformation* inInfo, double bounds[6])
{
  // The whole data's bounds: from the whole extent for image data (the request may have
  // cropped the input to the rays' sub-extent), else the input's, reduced over the ranks.
  if (vtkImageData::SafeDownCast(input) && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int whole[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    vtkImageData* image = vtkImageData::SafeDownCast(input);
    // The eight corners of the whole extent through the image's index-to-physical transform
    // (its direction matrix included).
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::numeric_limits<double>::infinity();
      bounds[2 * a + 1] = -std::numeric_limits<double>::infinity();
    }
    for (int corner = 0; corner < 8; ++corner)
    {
      double x[3];
      image->TransformIndexToPhysicalPoint(whole[(corner & 1) ? 1 : 0], whole[(corner & 2) ? 3 : 2],
        whole[(corner & 4) ? 5 : 4], x);
      for (int a = 0; a < 3; ++a)
      {
        bounds[2 * a] = std::min(bounds[2 * a], x[a]);
        bounds[2 * a + 1] = std::max(bounds[2 * a + 1], x[a]);
      }
    }
  }
  else
  {
    if (auto* data = vtkDataSet::SafeDownCast(input))
    {
      data->GetBounds(bounds);
    }
    else if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
    {
      composite->GetBounds(bounds);
    }
    else
    {
      vtkMath::UninitializeBounds(bounds);
    }
    if (!vtkMath::AreBoundsInitialized(bounds))
    {
      for (int a = 0; a < 3; ++a)
      {
        bounds[2 * a] = std::numeric_limits<double>::infinity();
        bounds[2 * a + 1] = -std::numeric_limits<double>::infinity();
      }
    }
  }
  ReduceIntervals(ParallelController(), bounds, 3);
  return vtkMath::AreBoundsInitialized(bounds) && std::isfinite(bounds[0]);
}

} // namespace adapter
} // namespace sonicvolume
