#include "SonicScanParallel.h"

#include "SonicFieldSampler.h"

#include "vtkCommunicator.h"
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

bool WholeBounds(vtkDataSet* input, vtkInformation* inInfo, double bounds[6])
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
    input->GetBounds(bounds);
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

bool MarchFixedStepRay(RayScan& scan, std::size_t j, FieldSampler* sampler,
  const double bounds[6], bool localEmpty, double step, vtkMultiProcessController* controller,
  std::string& error, const ProgressCallback& progress)
{
  const double inf = std::numeric_limits<double>::infinity();
  double t0 = 0.0, t1 = 0.0;
  const bool localHit = !localEmpty && scan.SpanInBounds(j, bounds, t0, t1);
  double span[2] = { localHit ? t0 : inf, localHit ? t1 : -inf };
  ReduceIntervals(controller, span, 1);
  const double entry = span[0], exit = span[1];
  if (!(entry < exit))
  {
    return true; // a miss: the ray stays silent
  }
  const std::int64_t maxSamples = static_cast<std::int64_t>(1) << 31;
  std::vector<double> values;
  std::vector<char> valid;
  auto record = [&](const double x[3], double& v) {
    const bool ok = sampler && sampler->Sample(x, v);
    values.push_back(ok ? v : std::numeric_limits<double>::quiet_NaN());
    valid.push_back(ok ? 1 : 0);
    return ok;
  };
  const sonicvolume::ScanRay& ray = scan.Rays()[j];
  if (!scan.MarchFixedStep(j, sonicvolume::RayScan::AlongRay(ray, record), entry, exit, step,
        maxSamples, error, progress))
  {
    return false;
  }
  if (controller)
  {
    vtkNew<vtkDoubleArray> send, recv;
    send->SetNumberOfComponents(2);
    for (size_t k = 0; k < values.size(); ++k)
    {
      send->InsertNextTuple2(valid[k] ? values[k] : 0.0, valid[k]);
    }
    controller->Gather(send, recv, 0);
    if (controller->GetLocalProcessId() == 0)
    {
      const vtkIdType n = static_cast<vtkIdType>(values.size());
      for (vtkIdType k = 0; k < n; ++k)
      {
        for (int r = 0; r < controller->GetNumberOfProcesses(); ++r)
        {
          if (recv->GetComponent(r * n + k, 1) > 0.5)
          {
            values[k] = recv->GetComponent(r * n + k, 0);
            break;
          }
        }
      }
      size_t next = 0;
      auto replay = [&](double) { return values[next++]; };
      scan.MarchFixedStep(j, replay, entry, exit, step, maxSamples, error, nullptr);
    }
  }
  return true;
}

void GatherExactAreas(vtkMultiProcessController* controller, ScanRay& ray)
{
  vtkNew<vtkDoubleArray> send, recv;
  send->SetNumberOfComponents(5);
  for (const ModalArea& a : ray.areas)
  {
    const double t[5] = { a.start, a.end, double(a.degree), double(a.key), a.frequency };
    send->InsertNextTuple(t);
  }
  controller->GatherV(send, recv, 0);
  const double inf = std::numeric_limits<double>::infinity();
  double span[2] = { ray.hit ? ray.entry : inf, ray.hit ? ray.exit : -inf };
  ReduceIntervals(controller, span, 1);
  ray.hit = span[0] < span[1];
  ray.entry = span[0];
  ray.exit = span[1];
  ray.areas.clear();
  if (controller->GetLocalProcessId() == 0)
  {
    for (vtkIdType t = 0; t < recv->GetNumberOfTuples(); ++t)
    {
      ModalArea a;
      a.start = recv->GetComponent(t, 0);
      a.end = recv->GetComponent(t, 1);
      a.degree = static_cast<int>(recv->GetComponent(t, 2));
      a.key = static_cast<int>(recv->GetComponent(t, 3));
      a.frequency = recv->GetComponent(t, 4);
      ray.areas.push_back(a);
    }
    sonicvolume::MergeAreas(ray.areas, 1e-9 * ray.length);
  }
}

} // namespace adapter
} // namespace sonicvolume
