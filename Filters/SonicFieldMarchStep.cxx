// The fixed-step march of FieldMarch (SonicFieldMarch.h): samples every StepSize, or by
// default every quarter of the mean size of the cells along the ray, through the same cells
// and interpolation as the exact march; in parallel each rank samples what its leaves hold and
// rank 0 takes, per sample, the value of the highest priority.
#include "SonicFieldMarch.h"

#include "SonicFieldMarchBlock.h"
#include "SonicScanParallel.h"

#include "vtkCommunicator.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sonicvolume
{
namespace adapter
{
namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();
// The bound on the samples of one ray (as before: 2^31).
constexpr std::int64_t MaximumSamples = static_cast<std::int64_t>(1) << 31;

// Where the ray is inside an image leaf and how many of its cells it crosses there: the
// cells along a unit of length in the grid's frame are sum_a |u_a| / |spacing_a|.
bool ImageSpan(const FieldMarch::Block& block, const ScanRay& ray, double span[2], double& cells)
{
  vtkImageData* image = vtkImageData::SafeDownCast(block.data);
  double bounds[6];
  image->GetBounds(bounds);
  double t0 = 0.0, t1 = 0.0;
  if (!ClipSegmentToBox(ray.p1, ray.p2, bounds, t0, t1))
  {
    return false;
  }
  span[0] = t0 * ray.length;
  span[1] = t1 * ray.length;
  double q1[3], q2[3];
  std::copy(ray.p1, ray.p1 + 3, q1);
  std::copy(ray.p2, ray.p2 + 3, q2);
  if (block.grid.toGrid)
  {
    block.grid.toGrid(ray.p1, q1);
    block.grid.toGrid(ray.p2, q2);
  }
  double density = 0.0; // cells per unit of world length
  for (int a = 0; a < 3; ++a)
  {
    if (block.grid.grid.dims[a] > 1)
    {
      density += std::fabs(q2[a] - q1[a]) / std::fabs(block.grid.grid.spacing[a]);
    }
  }
  cells = density / ray.length * (span[1] - span[0]);
  return true;
}

} // namespace

bool FieldMarch::MarchFixedStep(ScanRay& ray, const ScaleMapping& mapping,
  const MarchSettings& settings, vtkMultiProcessController* controller, MarchNotes& notes,
  std::string& error, const ProgressCallback& progress)
{
  if (!(settings.stepSize >= 0.0) || !std::isfinite(settings.stepSize))
  {
    error = "StepSize must be a positive length, or 0 for a quarter of the cells' size along "
            "the ray";
    return false;
  }
  // Every leaf's stretch of the ray, and the cells there (length and count).
  double span[2] = { Infinity, -Infinity };
  double cells[2] = { 0.0, 0.0 };
  for (const auto& block : this->Blocks)
  {
    if (block->kind == Block::Kind::Image)
    {
      double s[2], count = 0.0;
      if (ImageSpan(*block, ray, s, count))
      {
        span[0] = std::min(span[0], s[0]);
        span[1] = std::max(span[1], s[1]);
        cells[0] += s[1] - s[0];
        cells[1] += count;
      }
      if (!block->sampler)
      {
        block->sampler.reset(new FieldSampler(block->data, block->array, true, block->component));
      }
      continue;
    }
    block->TraceRay(ray, notes.fallback);
    std::int64_t count = 0;
    const double mean = MeanTraceLength(block->traces, 0.0, ray.length, count);
    for (const CellTrace& trace : block->traces.traces)
    {
      span[0] = std::min(span[0], std::max(0.0, trace.start));
      span[1] = std::max(span[1], std::min(ray.length, trace.end));
    }
    cells[0] += mean * static_cast<double>(count);
    cells[1] += static_cast<double>(count);
  }
  ReduceIntervals(controller, span, 1);
  if (controller)
  {
    double total[2];
    controller->AllReduce(cells, total, 2, vtkCommunicator::SUM_OP);
    cells[0] = total[0];
    cells[1] = total[1];
  }
  const double entry = span[0], exit = span[1];
  if (!(entry < exit))
  {
    return true; // a miss: the ray stays silent
  }
  const double meanCell = cells[1] > 0.0 ? cells[0] / cells[1] : 0.0;
  double step = settings.stepSize;
  notes.automaticStep = !(step > 0.0);
  if (notes.automaticStep)
  {
    step = meanCell > 0.0 ? 0.25 * meanCell : 0.25 * (exit - entry);
  }
  notes.step = step;
  notes.stepInCells = meanCell > 0.0 ? step / meanCell : 0.0;

  // The sampler: the leaf of the highest priority with a value at the distance.
  std::vector<double> values;
  std::vector<double> validity; // 0: no value here; else 1 + the leaf's priority
  auto sample = [&](double d) {
    double best = std::numeric_limits<double>::quiet_NaN();
    double found = 0.0;
    double x[3]; // as RayScan::AlongRay computes it, so image samples stay bit for bit
    for (int a = 0; a < 3; ++a)
    {
      x[a] = ray.p1[a] + (ray.p2[a] - ray.p1[a]) * (d / ray.length);
    }
    for (const auto& block : this->Blocks)
    {
      if (found > 0.0 && block->priority + 1.0 <= found)
      {
        continue;
      }
      double v = 0.0;
      const bool ok = block->kind == Block::Kind::Image ? block->sampler->Sample(x, v)
                                                        : SampleTraces(block->traces, d, v);
      if (ok)
      {
        best = v;
        found = block->priority + 1.0;
      }
    }
    values.push_back(best);
    validity.push_back(found);
    return best;
  };
  MarchReport report;
  ray.areas = sonicvolume::MarchFixedStep(
    sample, mapping, entry, exit, step, MaximumSamples, report, error, progress);
  if (!error.empty())
  {
    return false;
  }
  notes.nonFinite += report.nonFiniteCells;
  ray.aborted = report.aborted;
  ray.hit = true;
  ray.entry = entry;
  ray.exit = exit;
  if (controller)
  {
    // Every rank took the same samples (same entry, exit and step): rank 0 keeps, per sample,
    // the value of the highest priority any rank has, and marches those samples again.
    vtkNew<vtkDoubleArray> send, recv;
    send->SetNumberOfComponents(2);
    for (std::size_t k = 0; k < values.size(); ++k)
    {
      send->InsertNextTuple2(validity[k] > 0.0 ? values[k] : 0.0, validity[k]);
    }
    controller->Gather(send, recv, 0);
    ray.areas.clear();
    if (controller->GetLocalProcessId() == 0)
    {
      const vtkIdType n = static_cast<vtkIdType>(values.size());
      for (vtkIdType k = 0; k < n; ++k)
      {
        double best = 0.0;
        for (int r = 0; r < controller->GetNumberOfProcesses(); ++r)
        {
          const double valid = recv->GetComponent(r * n + k, 1);
          if (valid > best)
          {
            best = valid;
            values[k] = recv->GetComponent(r * n + k, 0);
          }
        }
      }
      std::size_t next = 0;
      auto replay = [&](double) { return values[next++]; };
      MarchReport again;
      ray.areas = sonicvolume::MarchFixedStep(
        replay, mapping, entry, exit, step, MaximumSamples, again, error, nullptr);
    }
  }
  return true;
}

} // namespace adapter
} // namespace sonicvolume
