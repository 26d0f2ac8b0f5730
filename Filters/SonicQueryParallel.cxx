#include "SonicQueryParallel.h"

#include "SonicFieldAccess.h"
#include "SonicQueryExchange.h"
#include "SonicScanParallel.h"

#include "vtkArrayDispatch.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

namespace
{
using sonicvolume::GridLineScan;
using sonicvolume::KeyRule;
using sonicvolume::adapter::QueryKeyOf;
using sonicvolume::PieceRuns;
using sonicvolume::ScanLineSet;
using sonicvolume::UnknownKey;

// Where an image piece lies in the whole extent. Samples are points, or cells for cell data
// (at least one per axis, as GridLineScan counts them); indices are whole-grid indices.
struct ImagePiece
{
  int whole[6] = { 0, 0, 0, 0, 0, 0 };
  bool cells = false;
  std::int64_t wholePoints[3] = { 1, 1, 1 };
  std::int64_t points[3] = { 1, 1, 1 };
  std::int64_t wholeSamples[3] = { 1, 1, 1 };
  std::int64_t samples[3] = { 1, 1, 1 };
  std::int64_t offset[3] = { 0, 0, 0 }; // the whole index of this piece's first point or cell

  ImagePiece(vtkImageData* image, const int wholeExtent[6], bool cellData)
    : cells(cellData)
  {
    int extent[6];
    image->GetExtent(extent);
    for (int c = 0; c < 3; ++c)
    {
      this->whole[2 * c] = wholeExtent[2 * c];
      this->whole[2 * c + 1] = wholeExtent[2 * c + 1];
      this->wholePoints[c] = wholeExtent[2 * c + 1] - wholeExtent[2 * c] + 1;
      this->points[c] = std::max(0, extent[2 * c + 1] - extent[2 * c] + 1);
      this->wholeSamples[c] = cells ? std::max<std::int64_t>(1, this->wholePoints[c] - 1) : this->wholePoints[c];
      this->samples[c] = cells ? std::max<std::int64_t>(1, this->points[c] - 1) : this->points[c];
      this->offset[c] = extent[2 * c] - wholeExtent[2 * c];
    }
  }

  // This piece's id of whole index ijk in a grid of `dims` per axis, -1 when it lies elsewhere.
  vtkIdType Local(const std::int64_t ijk[3], const std::int64_t dims[3]) const
  {
    vtkIdType id = 0, stride = 1;
    for (int c = 0; c < 3; ++c)
    {
      const std::int64_t l = ijk[c] - this->offset[c];
      if (l < 0 || l >= dims[c])
      {
        return -1;
      }
      id += l * stride;
      stride *= dims[c];
    }
    return id;
  }
  vtkIdType LocalSample(const std::int64_t ijk[3]) const { return this->Local(ijk, this->samples); }
  // A whole-grid id (numbered over `wholeDims`) as this piece's id over `dims`.
  vtkIdType LocalOf(std::int64_t id, const std::int64_t wholeDims[3], const std::int64_t dims[3]) const
  {
    const std::int64_t ijk[3] = { id % wholeDims[0], (id / wholeDims[0]) % wholeDims[1],
      id / (wholeDims[0] * wholeDims[1]) };
    return this->Local(ijk, dims);
  }
};

// The whole scan, the same on every rank.
struct WholeScan
{
  vtkImageData* image = nullptr; // image data (its index-to-world transform), else null
  bool onGridLines = false;
  GridLineScan grid;  // onGridLines: the whole extent's grid lines
  ScanLineSet lines;  // otherwise
  double bounds[6] = { 0, 0, 0, 0, 0, 0 }; // line scans of other datasets: the whole bounds
  double slack = 0.0;

  std::int64_t NumberOfRays() const
  {
    return this->onGridLines ? this->grid.NumberOfRays() : this->lines.NumberOfLines();
  }
};

// A line of a line scan in the space it is clipped in (whole index space for an image, world
// otherwise): the serial scan's arithmetic (SonicQueryScan.cxx) on the whole data.
struct Line
{
  double p0[3] = { 0, 0, 0 }; // world
  double i0[3] = { 0, 0, 0 };
  double di[3] = { 0, 0, 0 };
  double t0 = 0.0;
  std::size_t count = 0;

  Line(const WholeScan& scan, const ImagePiece* piece, std::int64_t line)
  {
    const ScanLineSet& lines = scan.lines;
    lines.Origin(line, this->p0);
    if (piece)
    {
      double p1[3], i1[3];
      for (int c = 0; c < 3; ++c)
      {
        p1[c] = this->p0[c] + lines.dir[c];
      }
      scan.image->TransformPhysicalPointToContinuousIndex(this->p0, this->i0);
      scan.image->TransformPhysicalPointToContinuousIndex(p1, i1);
      double box[6];
      for (int c = 0; c < 3; ++c)
      {
        const double start = piece->whole[2 * c];
        this->i0[c] -= start;
        this->di[c] = i1[c] - this->i0[c] - start;
        box[2 * c] = 0.0;
        box[2 * c + 1] = double(piece->wholePoints[c] - 1);
      }
      this->count = sonicvolume::ClipScanLine(this->i0, this->di, box, lines.halfLength, lines.step, 1e-9, this->t0);
      return;
    }
    this->count = sonicvolume::ClipScanLine(
      this->p0, lines.dir, scan.bounds, lines.halfLength, lines.step, scan.slack, this->t0);
  }
};

// Keys and marks of one image sample x (whole index space), as the serial ImageLineWorker
// takes them, but only where this piece holds what the value needs: the nearest point (or the
// containing cell) and, interpolated, every corner of the cell with a non-zero weight. Each
// cell lies wholly in some piece, so some piece gives every sample its serial value.
template <typename TupleRangeT>
void SampleImage(const TupleRangeT& tuples, const ImagePiece& piece,
  const sonicvolume::GridSampling& whole, const KeyRule& rule, bool trilinear, const double x[3],
  int& key, std::int64_t& mark)
{
  mark = piece.LocalOf(whole.NearestId(x), piece.wholeSamples, piece.samples);
  if (!trilinear)
  {
    key = mark < 0 ? UnknownKey : QueryKeyOf(tuples, static_cast<vtkIdType>(mark), rule);
    return;
  }
  bool held = true;
  const double value = whole.Trilinear(x, [&](std::int64_t id) {
    const vtkIdType local = piece.LocalOf(id, piece.wholePoints, piece.points);
    if (local < 0)
    {
      held = false;
      return 0.0;
    }
    return sonicvolume::adapter::ScalarOf(tuples, local, rule.component);
  });
  key = held ? rule.FromValue(value) : UnknownKey;
}

// A probe of any dataset at x, as the serial ProbeLines does; a sample in no cell of this
// piece is unknown here (serially: no note, which the join gives when no piece holds it).
struct Prober
{
  vtkStaticCellLocator* Locator = nullptr;
  vtkDataArray* Array = nullptr;
  bool Cells = false;
  vtkNew<vtkGenericCell> Cell;
  std::vector<double> Weights;

  void Sample(const double xIn[3], const KeyRule& rule, int& key, std::int64_t& mark)
  {
    double x[3] = { xIn[0], xIn[1], xIn[2] };
    double pcoords[3];
    int subId = 0;
    const vtkIdType cell = this->Locator->FindCell(x, 0.0, this->Cell, subId, pcoords, this->Weights.data());
    if (cell < 0)
    {
      key = UnknownKey;
      mark = -1;
      return;
    }
    const auto valueOf = [&](vtkIdType id) {
      return sonicvolume::adapter::ValueOf(this->Array, id, rule.component);
    };
    if (this->Cells)
    {
      mark = cell;
      key = rule.FromValue(valueOf(cell));
      return;
    }
    const vtkIdType n = this->Cell->GetNumberOfPoints();
    vtkIdType best = 0;
    double value = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (this->Weights[i] > this->Weights[best])
      {
        best = i;
      }
      if (!rule.existing)
      {
        value += this->Weights[i] * valueOf(this->Cell->GetPointId(i));
      }
    }
    mark = this->Cell->GetPointId(best);
    key = rule.FromValue(rule.existing ? valueOf(mark) : value);
  }
};

// This piece's plain runs of the whole scan's rays.
struct PieceSampler
{
  const WholeScan& Scan;
  const ImagePiece* Piece; // image data, else null
  const KeyRule Rule;
  const sonicvolume::PreparedPattern& Pattern;
  bool Trilinear = false;
  vtkSMPThreadLocal<PieceRuns> Runs;
  vtkSMPThreadLocal<sonicvolume::RayMatchCollector> Whole;

  // A ray this piece holds whole is matched here, as serially (only its matches travel); a
  // part of a ray goes to rank 0 as runs. `samples`: the ray's samples in the whole scan.
  void Take(PieceRuns& runs, std::int64_t ray, std::int64_t first, const std::vector<int>& keys,
    std::int64_t samples)
  {
    if (keys.empty())
    {
      return;
    }
    if (first == 0 && static_cast<std::int64_t>(keys.size()) == samples &&
      std::find(keys.begin(), keys.end(), UnknownKey) == keys.end())
    {
      this->Whole.Local().MatchRay(this->Pattern, keys.data(), keys.size(), ray);
      runs.complete.push_back(ray);
      return;
    }
    runs.Add(ray, first, keys.data(), keys.size());
  }

  // Grid lines: this piece's part of each whole grid line.
  template <typename ArrayT>
  void GridLines(ArrayT* array)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const ImagePiece& piece = *this->Piece;
    const GridLineScan& whole = this->Scan.grid;
    const GridLineScan local = GridLineScan::Make(piece.points, piece.cells, whole.axis);
    const std::int64_t ns = local.dims[local.axis];
    const std::int64_t nu = local.dims[local.u];
    vtkSMPTools::For(0, static_cast<vtkIdType>(local.NumberOfRays()), [&](vtkIdType begin, vtkIdType end) {
      PieceRuns& runs = this->Runs.Local();
      std::vector<int> keys(static_cast<std::size_t>(ns));
      for (vtkIdType r = begin; r < end; ++r)
      {
        const std::int64_t base = local.Base(r);
        for (std::int64_t j = 0; j < ns; ++j)
        {
          const auto id = static_cast<vtkIdType>(base + j * local.stride[local.axis]);
          keys[j] = QueryKeyOf(tuples, id, this->Rule);
        }
        const std::int64_t ray = (r % nu + piece.offset[whole.u]) +
          whole.dims[whole.u] * (r / nu + piece.offset[whole.v]);
        this->Take(runs, ray, piece.offset[whole.axis], keys, whole.dims[whole.axis]);
      }
    });
  }

  // Lines through image data.
  template <typename ArrayT>
  void ImageLines(ArrayT* array)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const ImagePiece& piece = *this->Piece;
    sonicvolume::GridSampling whole;
    whole.cells = piece.cells;
    std::copy(piece.wholePoints, piece.wholePoints + 3, whole.pointDims);
    const bool trilinear = this->Trilinear && !piece.cells && !this->Rule.existing;
    const double step = this->Scan.lines.step;
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Scan.lines.NumberOfLines()), [&](vtkIdType begin, vtkIdType end) {
      PieceRuns& runs = this->Runs.Local();
      std::vector<int> keys;
      for (vtkIdType line = begin; line < end; ++line)
      {
        const Line l(this->Scan, &piece, line);
        keys.resize(l.count);
        for (std::size_t k = 0; k < l.count; ++k)
        {
          const double t = l.t0 + static_cast<double>(k) * step;
          const double x[3] = { l.i0[0] + t * l.di[0], l.i0[1] + t * l.di[1], l.i0[2] + t * l.di[2] };
          std::int64_t mark = 0;
          SampleImage(tuples, piece, whole, this->Rule, trilinear, x, keys[k], mark);
        }
        this->Take(runs, line, 0, keys, static_cast<std::int64_t>(l.count));
      }
    });
  }

  // Lines through any other dataset: one thread (each probe needs its own cell and weights).
  void ProbeLines(Prober& prober)
  {
    const double step = this->Scan.lines.step;
    const double* dir = this->Scan.lines.dir;
    PieceRuns& runs = this->Runs.Local();
    std::vector<int> keys;
    for (std::int64_t line = 0; line < this->Scan.lines.NumberOfLines(); ++line)
    {
      const Line l(this->Scan, nullptr, line);
      keys.resize(l.count);
      for (std::size_t k = 0; k < l.count; ++k)
      {
        const double t = l.t0 + static_cast<double>(k) * step;
        const double x[3] = { l.p0[0] + t * dir[0], l.p0[1] + t * dir[1], l.p0[2] + t * dir[2] };
        std::int64_t mark = 0;
        prober.Sample(x, this->Rule, keys[k], mark);
      }
      this->Take(runs, line, 0, keys, static_cast<std::int64_t>(l.count));
    }
  }
};

struct GridLinesWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, PieceSampler& sampler) { sampler.GridLines(array); }
};
struct ImageLinesWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, PieceSampler& sampler) { sampler.ImageLines(array); }
};

// The whole data's points, for the automatic step of other datasets: points marked as
// duplicates of another piece's (vtkGhostType) are counted once.
double WholePointCount(vtkMultiProcessController* controller, vtkDataSet* input)
{
  double count = static_cast<double>(input->GetNumberOfPoints());
  if (auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
        input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName())))
  {
    for (vtkIdType i = 0; i < ghosts->GetNumberOfTuples(); ++i)
    {
      if (ghosts->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT)
      {
        count -= 1.0;
      }
    }
  }
  double total = 0.0;
  controller->AllReduce(&count, &total, 1, vtkCommunicator::SUM_OP);
  return total;
}

// The whole data's cells, ghost cells marked as duplicates of another piece's counted once.
double WholeCellCount(vtkMultiProcessController* controller, vtkDataSet* input)
{
  double count = static_cast<double>(input->GetNumberOfCells());
  if (vtkUnsignedCharArray* ghosts = input->GetCellGhostArray())
  {
    for (vtkIdType i = 0; i < ghosts->GetNumberOfTuples(); ++i)
    {
      if (ghosts->GetValue(i) & vtkDataSetAttributes::DUPLICATECELL)
      {
        count -= 1.0;
      }
    }
  }
  double total = 0.0;
  controller->AllReduce(&count, &total, 1, vtkCommunicator::SUM_OP);
  return total;
}

// The whole extent: from the pipeline, else the union of the pieces'.
void WholeExtentOf(vtkImageData* image, vtkInformation* inInfo, int whole[6])
{
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    return;
  }
  int extent[6];
  image->GetExtent(extent);
  double intervals[6];
  for (int i = 0; i < 6; ++i)
  {
    intervals[i] = extent[i];
  }
  sonicvolume::adapter::ReduceIntervals(sonicvolume::adapter::ParallelController(), intervals, 3);
  for (int i = 0; i < 6; ++i)
  {
    whole[i] = static_cast<int>(intervals[i]);
  }
}

} // namespace

namespace sonicvolume
{
namespace adapter
{

bool ScanForPatternDistributed(vtkMultiProcessController* controller, vtkDataSet* input,
  vtkInformation* inInfo, vtkDataArray* array, const QueryScanSettings& settings,
  const KeyRule& rule, const PreparedPattern& pattern, PatternScanResults& results,
  std::string& error)
{
  const bool cells = settings.cells;
  const bool hasValues = array && array->GetNumberOfTuples() > 0;
  WholeScan scan;
  scan.image = vtkImageData::SafeDownCast(input);
  std::unique_ptr<ImagePiece> piece;
  if (scan.image)
  {
    int whole[6];
    WholeExtentOf(scan.image, inInfo, whole);
    piece.reset(new ImagePiece(scan.image, whole, cells));
  }
  scan.onGridLines = scan.image && settings.axis >= 0;
  if (scan.onGridLines)
  {
    scan.grid = GridLineScan::Make(piece->wholePoints, cells, settings.axis);
  }
  else
  {
    double automatic = 0.0, automaticSpacing = 0.0;
    if (scan.image)
    {
      // The serial scan's bounds and step: those of the whole image.
      vtkNew<vtkImageData> whole;
      whole->SetExtent(piece->whole);
      whole->SetOrigin(scan.image->GetOrigin());
      whole->SetSpacing(scan.image->GetSpacing());
      whole->SetDirectionMatrix(scan.image->GetDirectionMatrix());
      whole->GetBounds(scan.bounds);
      const int dims[3] = { static_cast<int>(piece->wholePoints[0]),
        static_cast<int>(piece->wholePoints[1]), static_cast<int>(piece->wholePoints[2]) };
      automatic = automaticSpacing = SmallestGridSpacing(scan.image->GetSpacing(), dims);
    }
    else
    {
      if (!WholeBounds(input, inInfo, scan.bounds))
      {
        error = "no piece has points to scan.";
        return false;
      }
      // As the serial scan: a quarter of the mean cell size along, the point spacing across.
      automatic = 0.25 * MeanCellSize(scan.bounds, WholeCellCount(controller, input));
      automaticSpacing = MeanPointSpacing(scan.bounds, WholePointCount(controller, input));
      const double* b = scan.bounds;
      scan.slack = 1e-9 *
        std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
    }
    if (!PlanScanLines(settings.lines, scan.bounds, automatic, automaticSpacing, scan.lines, error))
    {
      return false; // the same whole data on every rank: the same answer
    }
    results.lineStep = scan.lines.step;
    results.lineSpacing = scan.lines.spacing;
  }
  // A piece with points but no cells cannot be probed: every rank stops, or none.
  int failed = !scan.image && hasValues && input->GetNumberOfCells() == 0 ? 1 : 0;
  int anyFailed = 0;
  controller->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
  if (anyFailed)
  {
    error = "a piece has points but no cells, so there is nothing to sample between them along "
            "a scan line. Give the points cells (e.g. Delaunay 3D) or resample them to an image.";
    return false;
  }

  // ---- this piece's runs
  PieceSampler sampler{ scan, piece.get(), rule, pattern };
  sampler.Trilinear = settings.trilinear;
  vtkNew<vtkStaticCellLocator> locator;
  Prober prober;
  if (hasValues && scan.image)
  {
    if (scan.onGridLines)
    {
      GridLinesWorker worker;
      if (!vtkArrayDispatch::Dispatch::Execute(array, worker, sampler))
      {
        worker(array, sampler);
      }
    }
    else
    {
      ImageLinesWorker worker;
      if (!vtkArrayDispatch::Dispatch::Execute(array, worker, sampler))
      {
        worker(array, sampler);
      }
    }
  }
  else if (hasValues)
  {
    locator->SetDataSet(input);
    locator->BuildLocator();
    prober.Locator = locator;
    prober.Array = array;
    prober.Cells = cells;
    prober.Weights.resize(static_cast<std::size_t>(std::max(8, input->GetMaxCellSize())));
    sampler.ProbeLines(prober);
  }
  PieceRuns mine;
  for (PieceRuns& r : sampler.Runs)
  {
    mine.Append(r);
  }
  PatternScanResults whole; // the rays this piece held whole
  for (RayMatchCollector& c : sampler.Whole)
  {
    whole.Collect(c);
  }
  const std::size_t m = pattern.matcher.Pattern().size();
  const bool lengths = pattern.recordRunLengths;
  const std::size_t stride = 3 + (lengths ? 2 : 1) * m;
  std::vector<std::int64_t> wholePacked;
  PackMatches(whole, m, lengths, wholePacked);

  // ---- on rank 0: the parts of rays joined and matched, with every piece's whole rays
  PieceRuns all;
  std::vector<std::int64_t> packed;
  std::int64_t maxRuns = 0;
  GatherOnRoot(controller, mine, wholePacked, whole.maxRuns, all, packed, maxRuns);
  if (controller->GetLocalProcessId() == 0)
  {
    const auto samplesOf = [&](std::int64_t ray) -> std::int64_t {
      if (scan.onGridLines)
      {
        return scan.grid.SamplesPerRay();
      }
      return static_cast<std::int64_t>(Line(scan, piece.get(), ray).count);
    };
    PatternScanResults joined;
    MatchPieceRuns(pattern, all, scan.NumberOfRays(), samplesOf, joined);
    maxRuns = std::max(maxRuns, joined.maxRuns);
    PackMatches(joined, m, lengths, packed);
    SortRecords(packed, stride);
  }
  BroadcastMatches(controller, packed, maxRuns);

  // ---- every rank: the matches' positions and this piece's samples to highlight
  results = PatternScanResults();
  results.numberOfRays = scan.NumberOfRays();
  results.maxRuns = maxRuns;
  RayMatchCollector collector;
  MatchPool& pool = collector.pool;
  sonicvolume::GridSampling wholeSampling;
  if (piece)
  {
    wholeSampling.cells = cells;
    std::copy(piece->wholePoints, piece->wholePoints + 3, wholeSampling.pointDims);
  }
  const auto gridPoint = [&](std::int64_t ray, std::int64_t sample, double x[3]) {
    std::int64_t idx[3];
    scan.grid.SampleIndex(ray, sample, idx);
    double ijk[3];
    for (int c = 0; c < 3; ++c)
    {
      const bool flat = piece->whole[2 * c + 1] == piece->whole[2 * c];
      ijk[c] = piece->whole[2 * c] + static_cast<double>(idx[c]) + (cells && !flat ? 0.5 : 0.0);
    }
    scan.image->TransformContinuousIndexToPhysicalPoint(ijk, x);
  };
  for (std::size_t n = 0; n < packed.size() / stride; ++n)
  {
    const std::int64_t* p = packed.data() + n * stride;
    FoundMatch f;
    f.ray = p[0];
    f.firstSample = p[1];
    f.lastSample = p[2];
    f.keyOffset = pool.keys.size();
    for (std::size_t k = 0; k < m; ++k)
    {
      pool.keys.push_back(static_cast<int>(p[3 + k]));
    }
    if (lengths)
    {
      pool.lengths.insert(pool.lengths.end(), p + 3 + m, p + 3 + 2 * m);
    }
    f.markOffset = pool.marks.size();
    if (scan.onGridLines)
    {
      gridPoint(f.ray, f.firstSample, f.start);
      gridPoint(f.ray, f.lastSample, f.end);
      for (std::int64_t s = f.firstSample; s <= f.lastSample; ++s)
      {
        std::int64_t ijk[3];
        scan.grid.SampleIndex(f.ray, s, ijk);
        pool.marks.push_back(hasValues ? piece->LocalSample(ijk) : -1);
      }
    }
    else
    {
      const Line l(scan, piece.get(), f.ray);
      const double* dir = scan.lines.dir;
      for (int c = 0; c < 3; ++c)
      {
        f.start[c] = l.p0[c] + (l.t0 + static_cast<double>(f.firstSample) * scan.lines.step) * dir[c];
        f.end[c] = l.p0[c] + (l.t0 + static_cast<double>(f.lastSample) * scan.lines.step) * dir[c];
      }
      for (std::int64_t s = f.firstSample; s <= f.lastSample; ++s)
      {
        const double t = l.t0 + static_cast<double>(s) * scan.lines.step;
        std::int64_t mark = -1;
        if (hasValues && piece)
        {
          const double x[3] = { l.i0[0] + t * l.di[0], l.i0[1] + t * l.di[1], l.i0[2] + t * l.di[2] };
          mark = piece->LocalOf(wholeSampling.NearestId(x), piece->wholeSamples, piece->samples);
        }
        else if (hasValues)
        {
          const double x[3] = { l.p0[0] + t * dir[0], l.p0[1] + t * dir[1], l.p0[2] + t * dir[2] };
          int key = 0;
          prober.Sample(x, rule, key, mark);
        }
        pool.marks.push_back(mark);
      }
    }
    collector.found.push_back(f);
  }
  const std::int64_t wholeMaxRuns = results.maxRuns;
  results.Collect(collector);
  results.maxRuns = wholeMaxRuns;
  return true;
}

} // namespace adapter
} // namespace sonicvolume
