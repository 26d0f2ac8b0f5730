// SonicVolume core: the orchestration of a musical query. See PatternScan.h.
#include "PatternScan.h"

#include "RayMarch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace sonicvolume
{

// ---- scan geometry ---------------------------------------------------------------------------

GridLineScan GridLineScan::Make(const std::int64_t pointDims[3], bool cells, int axis)
{
  GridLineScan g;
  for (int c = 0; c < 3; ++c)
  {
    g.dims[c] = cells ? std::max<std::int64_t>(1, pointDims[c] - 1) : pointDims[c];
  }
  g.stride[0] = 1;
  g.stride[1] = g.dims[0];
  g.stride[2] = g.dims[0] * g.dims[1];
  g.axis = axis;
  g.u = axis == 0 ? 1 : 0;
  g.v = axis == 2 ? 1 : 2;
  return g;
}

void GridLineScan::SampleIndex(std::int64_t ray, std::int64_t sample, std::int64_t ijk[3]) const
{
  ijk[this->axis] = sample;
  ijk[this->u] = ray % this->dims[this->u];
  ijk[this->v] = ray / this->dims[this->u];
}

void ScanLineSet::Origin(std::int64_t line, double p[3]) const
{
  const double ou = (static_cast<double>(line % this->nu) - 0.5 * (this->nu - 1)) * this->spacing;
  const double ov = (static_cast<double>(line / this->nu) - 0.5 * (this->nv - 1)) * this->spacing;
  for (int c = 0; c < 3; ++c)
  {
    p[c] = this->center[c] + ou * this->u[c] + ov * this->v[c];
  }
}

namespace
{
void Normalize(double v[3])
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int c = 0; c < 3; ++c)
  {
    v[c] /= n;
  }
}
} // namespace

bool MakeScanLines(const double direction[3], const double bounds[6], double spacing,
  double step, ScanLineSet& lines)
{
  double d[3] = { direction[0], direction[1], direction[2] };
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(n > 0.0) || !std::isfinite(n))
  {
    return false;
  }
  Normalize(d);
  // u perpendicular to d, built from the axis least aligned with d; v = d x u.
  int least = 0;
  for (int c = 1; c < 3; ++c)
  {
    if (std::abs(d[c]) < std::abs(d[least]))
    {
      least = c;
    }
  }
  double a[3] = { 0, 0, 0 };
  a[least] = 1.0;
  double u[3] = { d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0] };
  Normalize(u);
  const double v[3] = { d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2],
    d[0] * u[1] - d[1] * u[0] };
  double center[3];
  for (int c = 0; c < 3; ++c)
  {
    lines.dir[c] = d[c];
    lines.u[c] = u[c];
    lines.v[c] = v[c];
    center[c] = 0.5 * (bounds[2 * c] + bounds[2 * c + 1]);
  }
  // The extents of the box projected on u and v (from the centre), and on d.
  double hu = 0, hv = 0, hd = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    double p[3];
    for (int c = 0; c < 3; ++c)
    {
      p[c] = bounds[2 * c + ((corner >> c) & 1)] - center[c];
    }
    hu = std::max(hu, std::abs(p[0] * u[0] + p[1] * u[1] + p[2] * u[2]));
    hv = std::max(hv, std::abs(p[0] * v[0] + p[1] * v[1] + p[2] * v[2]));
    hd = std::max(hd, std::abs(p[0] * d[0] + p[1] * d[1] + p[2] * d[2]));
  }
  lines.spacing = spacing;
  lines.step = step;
  // N = floor(2 hu / h) + 1 lines cover [-hu, hu] in steps of h, centred.
  lines.nu = static_cast<std::int64_t>(std::floor(2.0 * hu / spacing + 1e-9)) + 1;
  lines.nv = static_cast<std::int64_t>(std::floor(2.0 * hv / spacing + 1e-9)) + 1;
  lines.halfLength = hd * (1.0 + 1e-12) + 1e-300;
  for (int c = 0; c < 3; ++c)
  {
    lines.center[c] = center[c];
  }
  return true;
}

bool PlanScanLines(const ScanLineSettings& settings, const double bounds[6], double automatic,
  ScanLineSet& lines, std::string& error)
{
  return PlanScanLines(settings, bounds, automatic, automatic, lines, error);
}

bool PlanScanLines(const ScanLineSettings& settings, const double bounds[6],
  double automaticStep, double automaticSpacing, ScanLineSet& lines, std::string& error)
{
  const double step = settings.stepSize > 0.0 ? settings.stepSize : automaticStep;
  const double spacing = settings.raySpacing > 0.0 ? settings.raySpacing : automaticSpacing;
  const double* d = settings.direction;
  std::ostringstream os;
  if (!MakeScanLines(d, bounds, spacing, step, lines))
  {
    os << "the scan Direction must be a non-zero finite vector; got (" << d[0] << ", " << d[1]
       << ", " << d[2] << ").";
    error = os.str();
    return false;
  }
  const double rays = double(lines.nu) * double(lines.nv);
  const double samples = rays * (2.0 * lines.halfLength / step + 1.0);
  if (!(rays <= MaximumScanLines) || !(samples <= MaximumScanSamples))
  {
    os << "the scan would need " << rays << " lines and up to " << samples
       << " samples (Step Size " << step << ", Ray Spacing " << spacing
       << "); increase Step Size or Ray Spacing.";
    error = os.str();
    return false;
  }
  return true;
}

double SmallestGridSpacing(const double spacing[3], const int dims[3])
{
  double automatic = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 3; ++c)
  {
    if (dims[c] > 1 && spacing[c] != 0.0)
    {
      automatic = std::min(automatic, std::abs(spacing[c]));
    }
  }
  return std::isfinite(automatic) ? automatic : 1.0; // 1: a single point
}

double MeanPointSpacing(const double b[6], double numberOfPoints)
{
  double measure = 1.0;
  int dim = 0;
  double largest = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double l = b[2 * c + 1] - b[2 * c];
    largest = std::max(largest, l);
    if (l > 0.0)
    {
      measure *= l;
      ++dim;
    }
  }
  if (dim == 0)
  {
    return 1.0;
  }
  const double n = std::max<double>(2.0, numberOfPoints);
  const double h = std::pow(measure / n, 1.0 / dim);
  return (h > 0.0 && std::isfinite(h)) ? h : largest;
}

double MeanCellSize(const double bounds[6], double numberOfCells)
{
  return MeanPointSpacing(bounds, numberOfCells);
}

std::size_t ClipScanLine(const double p[3], const double d[3], const double bounds[6],
  double halfLength, double step, double slack, double& t0)
{
  double lo = -halfLength;
  double hi = halfLength;
  if (!ClipLineToBox(p, d, bounds, lo, hi))
  {
    const double wider[6] = { bounds[0] - slack, bounds[1] + slack, bounds[2] - slack,
      bounds[3] + slack, bounds[4] - slack, bounds[5] + slack };
    if (!ClipLineToBox(p, d, wider, lo, hi))
    {
      return 0;
    }
  }
  t0 = lo;
  return static_cast<std::size_t>(std::floor((hi - lo) / step + 1e-9)) + 1;
}

std::int64_t GridSampling::NearestId(const double x[3]) const
{
  std::int64_t nearest = 0;
  std::int64_t stride = 1;
  for (int c = 0; c < 3; ++c)
  {
    const std::int64_t dim =
      this->cells ? std::max<std::int64_t>(1, this->pointDims[c] - 1) : this->pointDims[c];
    std::int64_t n = this->cells
      ? static_cast<std::int64_t>(std::floor(x[c])) // the containing cell
      : static_cast<std::int64_t>(std::llround(x[c])); // the nearest point
    n = std::min(std::max<std::int64_t>(n, 0), dim - 1);
    nearest += n * stride;
    stride *= dim;
  }
  return nearest;
}

// ---- matching rays ---------------------------------------------------------------------------

template <typename KeyT>
void RayMatchCollector::Match(const PreparedPattern& pattern, const KeyT* keys, std::size_t n,
  std::int64_t ray, const double* t, const double* p0, const double* dir,
  const std::int64_t* marks)
{
  RunLengthEncode(keys, n, pattern.minRun, this->Runs);
  this->MatchEncoded(pattern, ray, t, p0, dir, marks);
}

void RayMatchCollector::MatchEncoded(const PreparedPattern& pattern, std::int64_t ray,
  const double* t, const double* p0, const double* dir, const std::int64_t* marks)
{
  this->maxRuns = std::max(this->maxRuns, static_cast<std::int64_t>(this->Runs.size()));
  if (this->Runs.size() < pattern.matcher.Pattern().size())
  {
    return;
  }
  this->RunKeys.resize(this->Runs.size());
  for (std::size_t r = 0; r < this->Runs.size(); ++r)
  {
    this->RunKeys[r] = this->Runs[r].key;
  }
  const bool lengths = pattern.NeedsRunLengths();
  if (lengths)
  {
    this->RunLengths.resize(this->Runs.size());
    for (std::size_t r = 0; r < this->Runs.size(); ++r)
    {
      this->RunLengths[r] = this->Runs[r].Length();
    }
  }
  this->Matches.clear();
  pattern.matcher.Find(this->RunKeys.data(), lengths ? this->RunLengths.data() : nullptr,
    this->RunKeys.size(), this->Matches);
  for (const RunMatch& m : this->Matches)
  {
    FoundMatch f;
    f.ray = ray;
    f.firstSample = static_cast<std::int64_t>(this->Runs[m.beginRun].begin);
    f.lastSample = static_cast<std::int64_t>(this->Runs[m.endRun - 1].end) - 1;
    f.keyOffset = this->pool.keys.size();
    this->pool.keys.insert(this->pool.keys.end(),
      this->RunKeys.begin() + static_cast<long>(m.beginRun),
      this->RunKeys.begin() + static_cast<long>(m.endRun));
    if (pattern.recordRunLengths)
    {
      this->pool.lengths.insert(this->pool.lengths.end(),
        this->RunLengths.begin() + static_cast<long>(m.beginRun),
        this->RunLengths.begin() + static_cast<long>(m.endRun));
    }
    if (t)
    {
      for (int c = 0; c < 3; ++c)
      {
        f.start[c] = p0[c] + t[f.firstSample] * dir[c];
        f.end[c] = p0[c] + t[f.lastSample] * dir[c];
      }
      f.markOffset = this->pool.marks.size();
      this->pool.marks.insert(
        this->pool.marks.end(), marks + f.firstSample, marks + f.lastSample + 1);
    }
    this->found.push_back(f);
  }
}

void RayMatchCollector::MatchRay(
  const PreparedPattern& pattern, const int* keys, std::size_t n, std::int64_t ray)
{
  this->Match(pattern, keys, n, ray, nullptr, nullptr, nullptr, nullptr);
}

void RayMatchCollector::MatchRay(
  const PreparedPattern& pattern, const std::int8_t* keys, std::size_t n, std::int64_t ray)
{
  this->Match(pattern, keys, n, ray, nullptr, nullptr, nullptr, nullptr);
}

void RayMatchCollector::MatchLine(const PreparedPattern& pattern, const int* keys, std::size_t n,
  std::int64_t line, const double* t, const double p0[3], const double dir[3],
  const std::int64_t* marks)
{
  this->Match(pattern, keys, n, line, t, p0, dir, marks);
}

void RayMatchCollector::MatchRuns(
  const PreparedPattern& pattern, const std::vector<KeyRun>& plainRuns, std::int64_t ray)
{
  FilterRuns(plainRuns, pattern.minRun, this->Runs);
  this->MatchEncoded(pattern, ray, nullptr, nullptr, nullptr, nullptr);
}

// ---- distributed scans -----------------------------------------------------------------------

void FilterRuns(const std::vector<KeyRun>& plainRuns, std::size_t minRun, std::vector<KeyRun>& runs)
{
  // RunLengthEncode's rule (NotePatternRuns.cxx) applied to runs already formed.
  runs.clear();
  for (const KeyRun& r : plainRuns)
  {
    if (r.Length() < minRun)
    {
      continue;
    }
    if (!runs.empty() && runs.back().key == r.key)
    {
      runs.back().end = r.end;
    }
    else
    {
      runs.push_back(r);
    }
  }
}

template <typename KeyT>
void PieceRuns::Add(std::int64_t ray, std::int64_t first, const KeyT* keys, std::size_t n)
{
  std::size_t segmentHead = 0; // index in `segments` of the open segment's run count
  bool open = false;
  std::size_t k = 0;
  while (k < n)
  {
    const int key = static_cast<int>(keys[k]);
    std::size_t end = k + 1;
    while (end < n && static_cast<int>(keys[end]) == key)
    {
      ++end;
    }
    if (key == UnknownKey)
    {
      open = false;
    }
    else
    {
      if (!open)
      {
        this->segments.insert(this->segments.end(), { ray, first + static_cast<std::int64_t>(k), 0 });
        segmentHead = this->segments.size() - 1;
        open = true;
      }
      this->runs.push_back(key);
      this->runs.push_back(static_cast<std::int64_t>(end - k));
      ++this->segments[segmentHead];
    }
    k = end;
  }
}

template void PieceRuns::Add<int>(std::int64_t, std::int64_t, const int*, std::size_t);
template void PieceRuns::Add<std::int8_t>(std::int64_t, std::int64_t, const std::int8_t*, std::size_t);

void PieceRuns::Append(const PieceRuns& other)
{
  this->segments.insert(this->segments.end(), other.segments.begin(), other.segments.end());
  this->runs.insert(this->runs.end(), other.runs.begin(), other.runs.end());
  this->complete.insert(this->complete.end(), other.complete.begin(), other.complete.end());
}

void MatchPieceRuns(const PreparedPattern& pattern, const PieceRuns& all, std::int64_t numberOfRays,
  const std::function<std::int64_t(std::int64_t)>& samplesOf, PatternScanResults& results)
{
  struct Segment
  {
    std::int64_t ray, first, run, count;
  };
  std::vector<Segment> segments(all.segments.size() / 3);
  std::int64_t run = 0;
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    segments[s] = { all.segments[3 * s], all.segments[3 * s + 1], run, all.segments[3 * s + 2] };
    run += segments[s].count;
  }
  // Stable: of segments starting at the same sample, the first piece's comes first.
  std::stable_sort(segments.begin(), segments.end(), [](const Segment& a, const Segment& b) {
    return a.ray != b.ray ? a.ray < b.ray : a.first < b.first;
  });
  RayMatchCollector collector;
  std::vector<KeyRun> plain;
  const auto append = [&plain](int key, std::int64_t begin, std::int64_t end) {
    if (!plain.empty() && plain.back().key == key)
    {
      plain.back().end = static_cast<std::size_t>(end); // one run across a piece border
    }
    else
    {
      plain.push_back(KeyRun{ key, static_cast<std::size_t>(begin), static_cast<std::size_t>(end) });
    }
  };
  std::vector<std::int64_t> complete = all.complete;
  std::sort(complete.begin(), complete.end());
  std::size_t next = 0, nextComplete = 0;
  for (std::int64_t ray = 0; ray < numberOfRays; ++ray)
  {
    while (nextComplete < complete.size() && complete[nextComplete] < ray)
    {
      ++nextComplete;
    }
    if (nextComplete < complete.size() && complete[nextComplete] == ray)
    {
      while (next < segments.size() && segments[next].ray == ray)
      {
        ++next; // matched whole by a piece: other pieces' parts are ignored
      }
      continue;
    }
    const std::int64_t n = samplesOf(ray);
    plain.clear();
    std::int64_t covered = 0; // samples [0, covered) are in `plain`
    for (; next < segments.size() && segments[next].ray == ray; ++next)
    {
      const Segment& seg = segments[next];
      std::int64_t begin = seg.first;
      for (std::int64_t r = seg.run; r < seg.run + seg.count; ++r)
      {
        const int key = static_cast<int>(all.runs[2 * r]);
        const std::int64_t end = std::min(begin + all.runs[2 * r + 1], n);
        const std::int64_t from = std::max(begin, covered);
        if (from < end)
        {
          if (from > covered)
          {
            append(SilentKey, covered, from); // held by no piece: outside the data
          }
          append(key, from, end);
          covered = end;
        }
        begin = end;
      }
    }
    if (n <= 0)
    {
      continue;
    }
    if (covered < n)
    {
      append(SilentKey, covered, n);
    }
    collector.MatchRuns(pattern, plain, ray);
  }
  results.numberOfRays = numberOfRays;
  results.Collect(collector);
}

void PatternScanResults::Collect(RayMatchCollector& collector)
{
  this->maxRuns = std::max(this->maxRuns, collector.maxRuns);
  const int index = static_cast<int>(this->pools.size());
  for (FoundMatch& f : collector.found)
  {
    f.pool = index;
  }
  if (this->found.empty())
  {
    this->found.swap(collector.found); // one thread (the Sequential backend): no copy
  }
  else
  {
    this->found.insert(this->found.end(), collector.found.begin(), collector.found.end());
  }
  this->pools.push_back(std::move(collector.pool));
  collector.found = std::deque<FoundMatch>();
  collector.pool = MatchPool();
}

void PatternScanResults::SortInOrder()
{
  // Each ray's matches have distinct first samples.
  const auto inOrder = [](const FoundMatch& a, const FoundMatch& b) {
    return a.ray != b.ray ? a.ray < b.ray : a.firstSample < b.firstSample;
  };
  if (!std::is_sorted(this->found.begin(), this->found.end(), inOrder)) // one thread: in order
  {
    std::sort(this->found.begin(), this->found.end(), inOrder);
  }
}

bool RunInBatches(std::int64_t n, double samples,
  const std::function<void(std::int64_t, std::int64_t)>& runRange,
  const std::function<bool(double)>& progress)
{
  const std::int64_t batches = samples > double(1 << 22) ? std::min<std::int64_t>(n, 10) : 1;
  for (std::int64_t b = 0; b < batches; ++b)
  {
    runRange(n * b / batches, n * (b + 1) / batches);
    if (progress && !progress(static_cast<double>(b + 1) / batches))
    {
      return false;
    }
  }
  return true;
}

// ---- highlighting ----------------------------------------------------------------------------

template <typename MarkT>
MarkSummary MarkMatches(const PatternScanResults& results, const GridLineScan* grid,
  MarkT* marks, std::int64_t numberOfSamples, std::vector<MarkedRun>& runs)
{
  MarkSummary summary;
  const auto markOnce = [&summary](MarkT& target, MarkT id) {
    if (!target)
    {
      target = id;
      ++summary.markedSamples;
      summary.largestId = static_cast<std::int64_t>(id);
    }
  };
  // Serial, in id order, so overlapping matches keep the lowest id.
  const std::int64_t count = static_cast<std::int64_t>(results.found.size());
  for (std::int64_t n = 0; n < count; ++n)
  {
    const FoundMatch& f = results.found[static_cast<std::size_t>(n)];
    const MarkT id = static_cast<MarkT>(n + 1);
    if (grid)
    {
      const std::int64_t base = grid->Base(f.ray);
      const std::int64_t stride = grid->stride[grid->axis];
      for (std::int64_t sample = f.firstSample; sample <= f.lastSample; ++sample)
      {
        markOnce(marks[base + sample * stride], id);
      }
      runs.push_back({ base + f.firstSample * stride, stride, f.lastSample - f.firstSample + 1 });
    }
    else
    {
      const std::int64_t* ids = results.MarksOf(f);
      for (std::int64_t sample = 0; sample <= f.lastSample - f.firstSample; ++sample)
      {
        const std::int64_t t = ids[sample];
        if (t >= 0 && t < numberOfSamples)
        {
          markOnce(marks[t], id);
        }
      }
    }
  }
  return summary;
}

template MarkSummary MarkMatches<std::uint8_t>(const PatternScanResults&, const GridLineScan*,
  std::uint8_t*, std::int64_t, std::vector<MarkedRun>&);
template MarkSummary MarkMatches<std::uint16_t>(const PatternScanResults&, const GridLineScan*,
  std::uint16_t*, std::int64_t, std::vector<MarkedRun>&);
template MarkSummary MarkMatches<int>(
  const PatternScanResults&, const GridLineScan*, int*, std::int64_t, std::vector<MarkedRun>&);

} // namespace sonicvolume
