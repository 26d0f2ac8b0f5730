#include "SonicQueryScan.h"

#include "SonicFieldAccess.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace
{
using sonicvolume::GridLineScan;
using sonicvolume::KeyRule;
using sonicvolume::adapter::QueryKeyOf;
using sonicvolume::ScanLineSet;

// Rays scanned together along the grid lines of image data, so that reading the samples of
// rays along Y or Z walks memory in whole cache lines (64 one-byte keys, 16 floats) rather
// than one value per line.
template <typename ValueT>
constexpr vtkIdType RayGroupOf()
{
  return sizeof(ValueT) >= 64 ? 1 : static_cast<vtkIdType>(64 / sizeof(ValueT));
}

// Per-thread work space: the core's collector of matches and the samples of one ray.
struct Scratch
{
  sonicvolume::RayMatchCollector Collector;
  std::vector<int> Keys;
  std::vector<std::int8_t> Bytes;
  std::vector<double> T;
  std::vector<std::int64_t> Marks;
  std::vector<double> Weights;
  vtkSmartPointer<vtkGenericCell> Cell;

  /// A block of n keys of type KeyT (int or one byte), kept between calls.
  template <typename KeyT>
  KeyT* Block(std::size_t n)
  {
    if constexpr (sizeof(KeyT) == 1)
    {
      this->Bytes.resize(n);
      return this->Bytes.data();
    }
    else
    {
      this->Keys.resize(n);
      return this->Keys.data();
    }
  }
};

// What every scan shares: how values become keys, the pattern, and the results.
struct ScanContext
{
  KeyRule Rule;
  const sonicvolume::PreparedPattern* Pattern = nullptr;
  // Called between batches with the fraction done; returns false to stop (abort).
  std::function<bool(double)> Progress;
  sonicvolume::PatternScanResults& Results;

  void Collect(vtkSMPThreadLocal<Scratch>& scratch)
  {
    for (Scratch& s : scratch)
    {
      this->Results.Collect(s.Collector);
    }
  }
};

// Runs body(begin, end) over [0, n) on vtkSMPTools threads, in the core's batches.
void RunBatched(vtkIdType n, double samples, ScanContext& context,
  const std::function<void(vtkIdType, vtkIdType)>& body)
{
  const auto runRange = [&body](std::int64_t begin, std::int64_t end) {
    vtkSMPTools::For(static_cast<vtkIdType>(begin), static_cast<vtkIdType>(end), body);
  };
  if (!sonicvolume::RunInBatches(n, samples, runRange, context.Progress))
  {
    context.Results.stopped = true;
  }
}

// ---- grid lines of image data ------------------------------------------------------------

// keys[r * ns + j] = the key of sample j of ray r, for `count` rays starting at tuple `base`,
// rays strideU apart, samples strideA apart. Everything arrives by value and the block is
// __restrict: one-byte stores may alias anything, and without both the compiler reloads the
// loop's bounds and pointers after every store.
template <typename TupleRangeT, typename KeyT>
void GatherGroup(const TupleRangeT& tuples, const KeyRule rule, const vtkIdType base,
  const vtkIdType strideA, const vtkIdType strideU, const vtkIdType ns, const vtkIdType count,
  KeyT* __restrict keys)
{
  for (vtkIdType j = 0; j < ns; ++j)
  {
    const vtkIdType id = base + j * strideA;
    KeyT* __restrict column = keys + j;
    for (vtkIdType r = 0; r < count; ++r)
    {
      column[r * ns] = static_cast<KeyT>(QueryKeyOf(tuples, id + r * strideU, rule));
    }
  }
}

struct AxisScanWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const GridLineScan& g, ScanContext& context)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    using ValueT = typename decltype(tuples)::ComponentType;
    constexpr vtkIdType RayGroup = RayGroupOf<ValueT>();
    const vtkIdType ns = g.dims[g.axis];
    const vtkIdType nu = g.dims[g.u];
    const vtkIdType nv = g.dims[g.v];
    const vtkIdType strideA = g.stride[g.axis];
    const vtkIdType strideU = g.stride[g.u];
    const vtkIdType groupsPerRow = (nu + RayGroup - 1) / RayGroup;
    const KeyRule rule = context.Rule;
    const sonicvolume::PreparedPattern& pattern = *context.Pattern;
    vtkSMPThreadLocal<Scratch> scratch;
    // Keys are gathered a group of rays at a time (a cache line of each row) into a per-thread
    // block, one ray after the other, then each ray is encoded and matched. One-byte keys when
    // every key fits (mapped values, or a one-byte key array such as MIDI Field's MIDIKey):
    // the block stays in L1 and run ends are found eight keys at a time.
    const bool byteKeys = !rule.existing || sizeof(ValueT) == 1;
    // One-byte keys stored contiguously (MIDI Field's MIDIKey): rays along X are read where
    // they lie, rays along Y or Z are transposed out 8 x 8 bytes at a time.
    const std::int8_t* rawBytes = nullptr;
    if constexpr (sizeof(ValueT) == 1 &&
      std::is_base_of<vtkAOSDataArrayTemplate<ValueT>, ArrayT>::value)
    {
      if (rule.existing && array->GetNumberOfComponents() == 1)
      {
        rawBytes = reinterpret_cast<const std::int8_t*>(array->GetPointer(0));
      }
    }
    const auto scan = [&](auto* keyType) {
      using KeyT = std::remove_pointer_t<decltype(keyType)>;
      RunBatched(groupsPerRow * nv, double(ns) * nu * nv, context,
        [&](vtkIdType begin, vtkIdType end) {
          Scratch& s = scratch.Local();
          KeyT* keys = s.Block<KeyT>(static_cast<std::size_t>(RayGroup * ns));
          for (vtkIdType group = begin; group < end; ++group)
          {
            const vtkIdType v = group / groupsPerRow;
            const vtkIdType u0 = (group % groupsPerRow) * RayGroup;
            const vtkIdType count = std::min<vtkIdType>(RayGroup, nu - u0);
            const vtkIdType base = g.Base(u0 + nu * v);
            const KeyT* rays = keys;
            vtkIdType rayStride = ns;
            if constexpr (sizeof(KeyT) == 1)
            {
              if (rawBytes && strideA == 1)
              {
                rays = rawBytes + base; // ray r at base + r * strideU, samples contiguous
                rayStride = strideU;
              }
              else if (rawBytes && strideU == 1)
              {
                sonicvolume::GatherRays(rawBytes + base, strideA, static_cast<std::size_t>(ns),
                  static_cast<std::size_t>(count), keys);
              }
              else
              {
                GatherGroup(tuples, rule, base, strideA, strideU, ns, count, keys);
              }
            }
            else
            {
              GatherGroup(tuples, rule, base, strideA, strideU, ns, count, keys);
            }
            for (vtkIdType r = 0; r < count; ++r)
            {
              s.Collector.MatchRay(
                pattern, rays + r * rayStride, static_cast<std::size_t>(ns), u0 + r + nu * v);
            }
          }
        });
    };
    if (byteKeys)
    {
      scan(static_cast<std::int8_t*>(nullptr));
    }
    else
    {
      scan(static_cast<int*>(nullptr));
    }
    context.Collect(scratch);
  }
};

// ---- parallel lines --------------------------------------------------------------------

struct ImageLineWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, vtkImageData* image, bool cells, bool trilinearPoints,
    const ScanLineSet& lines, ScanContext& context)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const KeyRule rule = context.Rule;
    const sonicvolume::PreparedPattern& pattern = *context.Pattern;
    const bool trilinear = trilinearPoints && !cells && !rule.existing;
    int extent[6];
    image->GetExtent(extent);
    sonicvolume::GridSampling grid;
    grid.cells = cells;
    for (int c = 0; c < 3; ++c)
    {
      grid.pointDims[c] = extent[2 * c + 1] - extent[2 * c] + 1;
    }
    const std::int64_t* pd = grid.pointDims;
    // The box in index space (structured coordinates relative to the extent's start).
    const double box[6] = { 0.0, double(pd[0] - 1), 0.0, double(pd[1] - 1), 0.0, double(pd[2] - 1) };
    const double ijk0[3] = { double(extent[0]), double(extent[2]), double(extent[4]) };
    const auto valueAt = [&](std::int64_t id) {
      return sonicvolume::adapter::ScalarOf(tuples, static_cast<vtkIdType>(id), rule.component);
    };
    vtkSMPThreadLocal<Scratch> scratch;
    RunBatched(lines.NumberOfLines(), lines.SamplesPerLine() * lines.NumberOfLines(), context,
      [&](vtkIdType begin, vtkIdType end) {
        Scratch& s = scratch.Local();
        for (vtkIdType line = begin; line < end; ++line)
        {
          double p0[3], p1[3], i0[3], i1[3], di[3];
          lines.Origin(line, p0);
          for (int c = 0; c < 3; ++c)
          {
            p1[c] = p0[c] + lines.dir[c];
          }
          // The line in index space (an affine map, so exact): i(t) = i0 + t di.
          image->TransformPhysicalPointToContinuousIndex(p0, i0);
          image->TransformPhysicalPointToContinuousIndex(p1, i1);
          for (int c = 0; c < 3; ++c)
          {
            i0[c] -= ijk0[c];
            di[c] = i1[c] - i0[c] - ijk0[c];
          }
          double t0 = 0.0;
          const std::size_t ns =
            sonicvolume::ClipScanLine(i0, di, box, lines.halfLength, lines.step, 1e-9, t0);
          if (ns == 0)
          {
            continue;
          }
          s.Keys.resize(ns);
          s.T.resize(ns);
          s.Marks.resize(ns);
          for (std::size_t k = 0; k < ns; ++k)
          {
            const double t = t0 + static_cast<double>(k) * lines.step;
            s.T[k] = t;
            const double x[3] = { i0[0] + t * di[0], i0[1] + t * di[1], i0[2] + t * di[2] };
            s.Marks[k] = grid.NearestId(x);
            s.Keys[k] = trilinear ? rule.FromValue(grid.Trilinear(x, valueAt))
                                  : QueryKeyOf(tuples, static_cast<vtkIdType>(s.Marks[k]), rule);
          }
          s.Collector.MatchLine(
            pattern, s.Keys.data(), ns, line, s.T.data(), p0, lines.dir, s.Marks.data());
        }
      });
    context.Collect(scratch);
  }
};

// Lines through any dataset, probed with a static cell locator.
void ProbeLines(vtkDataSet* data, vtkDataArray* array, bool cells, vtkStaticCellLocator* locator,
  const ScanLineSet& lines, ScanContext& context)
{
  double bounds[6];
  data->GetBounds(bounds);
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const int maxCell = std::max(8, data->GetMaxCellSize());
  const KeyRule rule = context.Rule;
  const sonicvolume::PreparedPattern& pattern = *context.Pattern;
  const auto valueOf = [&](vtkIdType id) {
    return sonicvolume::adapter::ValueOf(array, id, rule.component);
  };
  vtkSMPThreadLocal<Scratch> scratch;
  RunBatched(lines.NumberOfLines(), lines.SamplesPerLine() * lines.NumberOfLines(), context,
    [&](vtkIdType begin, vtkIdType end) {
      Scratch& s = scratch.Local();
      if (!s.Cell)
      {
        s.Cell = vtkSmartPointer<vtkGenericCell>::New();
        s.Weights.resize(static_cast<std::size_t>(maxCell));
      }
      for (vtkIdType line = begin; line < end; ++line)
      {
        double p0[3];
        lines.Origin(line, p0);
        // The exact box (a sample just outside the data would find no cell), or with a
        // little slack for lines that graze a face.
        double t0 = 0.0;
        const std::size_t ns = sonicvolume::ClipScanLine(
          p0, lines.dir, bounds, lines.halfLength, lines.step, 1e-9 * diag, t0);
        if (ns == 0)
        {
          continue;
        }
        s.Keys.resize(ns);
        s.T.resize(ns);
        s.Marks.resize(ns);
        for (std::size_t k = 0; k < ns; ++k)
        {
          const double t = t0 + static_cast<double>(k) * lines.step;
          s.T[k] = t;
          double x[3] = { p0[0] + t * lines.dir[0], p0[1] + t * lines.dir[1],
            p0[2] + t * lines.dir[2] };
          double pcoords[3];
          int subId = 0;
          const vtkIdType cell = locator->FindCell(x, 0.0, s.Cell, subId, pcoords, s.Weights.data());
          if (cell < 0)
          {
            s.Keys[k] = sonicvolume::SilentKey; // outside the data: no note
            s.Marks[k] = -1;
            continue;
          }
          if (cells)
          {
            s.Marks[k] = cell;
            s.Keys[k] = rule.FromValue(valueOf(cell));
            continue;
          }
          const vtkIdType n = s.Cell->GetNumberOfPoints();
          vtkIdType best = 0;
          double value = 0.0;
          for (vtkIdType i = 0; i < n; ++i)
          {
            if (s.Weights[i] > s.Weights[best])
            {
              best = i;
            }
            if (!rule.existing)
            {
              value += s.Weights[i] * valueOf(s.Cell->GetPointId(i));
            }
          }
          s.Marks[k] = s.Cell->GetPointId(best);
          s.Keys[k] = rule.FromValue(rule.existing ? valueOf(s.Marks[k]) : value);
        }
        s.Collector.MatchLine(
          pattern, s.Keys.data(), ns, line, s.T.data(), p0, lines.dir, s.Marks.data());
      }
    });
  context.Collect(scratch);
}


// World coordinates of sample `sample` of grid-line ray `ray` (a cell's centre for cell data).
void GridPoint(vtkImageData* image, const GridLineScan& grid, bool cells, std::int64_t ray,
  std::int64_t sample, double x[3])
{
  int extent[6];
  image->GetExtent(extent);
  std::int64_t idx[3];
  grid.SampleIndex(ray, sample, idx);
  double ijk[3];
  for (int c = 0; c < 3; ++c)
  {
    const bool flat = extent[2 * c + 1] == extent[2 * c];
    ijk[c] = extent[2 * c] + static_cast<double>(idx[c]) + (cells && !flat ? 0.5 : 0.0);
  }
  image->TransformContinuousIndexToPhysicalPoint(ijk, x);
}

} // namespace

namespace sonicvolume
{
namespace adapter
{

bool ScanForPattern(vtkDataSet* input, vtkDataArray* array, const QueryScanSettings& settings,
  const KeyRule& rule, const PreparedPattern& pattern, const std::function<bool(double)>& progress,
  GridLineScan& grid, bool& onGridLines, PatternScanResults& results, std::string& error)
{
  ScanContext context{ rule, &pattern, progress, results };
  const bool cells = settings.cells;
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  onGridLines = image && settings.axis >= 0;
  if (onGridLines)
  {
    int extent[6];
    image->GetExtent(extent);
    const std::int64_t points[3] = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
      extent[5] - extent[4] + 1 };
    grid = GridLineScan::Make(points, cells, settings.axis);
    results.numberOfRays = grid.NumberOfRays();
    AxisScanWorker worker;
    if (!vtkArrayDispatch::Dispatch::Execute(array, worker, grid, context))
    {
      worker(array, grid, context);
    }
    for (FoundMatch& f : results.found)
    {
      GridPoint(image, grid, cells, f.ray, f.firstSample, f.start);
      GridPoint(image, grid, cells, f.ray, f.lastSample, f.end);
    }
    return true;
  }
  double bounds[6];
  input->GetBounds(bounds);
  double automaticStep = 0.0, automaticSpacing = 0.0;
  if (image)
  {
    double spacing[3];
    image->GetSpacing(spacing);
    int dims[3];
    image->GetDimensions(dims);
    automaticStep = automaticSpacing = SmallestGridSpacing(spacing, dims);
  }
  else
  {
    // Other datasets: samples every quarter of the mean cell size, the rule of Ray
    // Sonification's fixed step; lines the mean point spacing apart.
    automaticStep = 0.25 * MeanCellSize(bounds, double(input->GetNumberOfCells()));
    automaticSpacing = MeanPointSpacing(bounds, double(input->GetNumberOfPoints()));
  }
  ScanLineSet lines;
  if (!PlanScanLines(settings.lines, bounds, automaticStep, automaticSpacing, lines, error))
  {
    return false;
  }
  results.numberOfRays = lines.NumberOfLines();
  results.lineStep = lines.step;
  results.lineSpacing = lines.spacing;
  if (image)
  {
    ImageLineWorker worker;
    if (!vtkArrayDispatch::Dispatch::Execute(array, worker, image, cells, settings.trilinear, lines, context))
    {
      worker(array, image, cells, settings.trilinear, lines, context);
    }
    return true;
  }
  if (input->GetNumberOfCells() == 0)
  {
    error = std::string("'") + input->GetClassName() +
      "' has points but no cells, so there is nothing to sample between them along a scan "
      "line. Give the points cells (e.g. Delaunay 3D, or Mask Points with Generate Vertices) "
      "or resample them to an image.";
    return false;
  }
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(input);
  locator->BuildLocator();
  // Warm-up from one thread, so the dataset's lazily built cell structures exist before
  // the threads ask for cells.
  vtkNew<vtkGenericCell> cell;
  input->GetCell(0, cell);
  ProbeLines(input, array, cells, locator, lines, context);
  return true;
}

} // namespace adapter
} // namespace sonicvolume
