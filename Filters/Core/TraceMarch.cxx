// SonicVolume core: the march over cell traces, the grid traces and the combination of pieces
// along a ray (see TraceMarch.h).
#include "TraceMarch.h"

#include "RayMarchDetail.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sonicvolume
{

namespace
{

using raymarch_detail::AreaBuilder;
using raymarch_detail::ValuePiece;

constexpr std::int64_t ProgressInterval = 4096;

std::vector<double> DistinctThresholds(const ScaleMapping& mapping)
{
  std::vector<double> thresholds;
  for (int n = 0; n <= mapping.NumberOfDegrees(); ++n)
  {
    const double threshold = mapping.Threshold(n);
    if (thresholds.empty() || threshold > thresholds.back())
    {
      thresholds.push_back(threshold);
    }
  }
  return thresholds;
}

// One piece of constant note [a, b] of a trace: the builder and, for continuous pitch, the
// integral of the policy's effective value over it.
void EmitPiece(const TraceSet& set, const CellTrace& trace, double a, double b,
  const ScaleMapping& mapping, AreaBuilder& builder, std::vector<ValuePiece>* pieces)
{
  const double middle = TraceValue(set, trace, 0.5 * (a + b));
  builder.Begin(a, mapping.Map(middle));
  if (pieces)
  {
    const MappingParameters& p = mapping.Parameters();
    const double integral = middle >= p.rangeMin && middle <= p.rangeMax
      ? TraceIntegral(set, trace, a, b)
      : mapping.EffectiveValue(middle) * (b - a);
    pieces->push_back(ValuePiece{ a, b, integral });
  }
}

// The pieces of one trace within [a, b].
void MarchTrace(TraceSet& set, const CellTrace& trace, double a, double b,
  const std::vector<double>& thresholds, const ScaleMapping& mapping, AreaBuilder& builder,
  std::vector<ValuePiece>* pieces, std::vector<double>& crossings, TraceMarchReport& report)
{
  if (trace.kind == TraceKind::Samples)
  {
    const auto* samples = set.samples.data() + trace.index;
    for (std::int32_t k = 0; k < trace.count; ++k)
    {
      const double lo = k == 0 ? trace.start : 0.5 * (samples[k - 1][0] + samples[k][0]);
      const double hi = k + 1 == trace.count ? trace.end : 0.5 * (samples[k][0] + samples[k + 1][0]);
      const double pa = std::max(a, lo), pb = std::min(b, hi);
      if (pb > pa)
      {
        EmitPiece(set, trace, pa, pb, mapping, builder, pieces);
      }
    }
    return;
  }
  crossings.clear();
  if (trace.low < trace.high)
  {
    auto first = std::lower_bound(thresholds.begin(), thresholds.end(), trace.low);
    for (auto it = first; it != thresholds.end() && *it <= trace.high; ++it)
    {
      TraceCrossings(set, trace, *it, crossings);
    }
    std::sort(crossings.begin(), crossings.end());
  }
  else if (!(trace.low == trace.high))
  {
    ++report.nonFiniteTraces;
  }
  report.crossings += static_cast<std::int64_t>(crossings.size());
  double sA = a;
  for (std::size_t i = 0; i <= crossings.size(); ++i)
  {
    const double sB = i < crossings.size() ? std::min(crossings[i], b) : b;
    if (sB > sA)
    {
      EmitPiece(set, trace, sA, sB, mapping, builder, pieces);
      sA = sB;
    }
  }
}

// The cell of an ascending (flip false) or descending coordinate list holding x, in 0..n-2.
int CellOf(const std::vector<double>& x, bool flip, double g)
{
  const int n = static_cast<int>(x.size());
  int i;
  if (!flip)
  {
    i = static_cast<int>(std::upper_bound(x.begin(), x.end(), g) - x.begin()) - 1;
  }
  else
  {
    i = static_cast<int>(std::upper_bound(x.rbegin(), x.rend(), g) - x.rbegin()) - 1;
    i = n - 2 - i;
  }
  return std::min(std::max(i, 0), n - 2);
}

} // namespace

void SortTraces(TraceSet& set)
{
  std::stable_sort(set.traces.begin(), set.traces.end(),
    [](const CellTrace& a, const CellTrace& b) { return a.start < b.start; });
  // A trace inside the stretch its predecessors cover is a duplicate (the ray along a face
  // shared by two cells): drop it.
  std::vector<CellTrace> kept;
  kept.reserve(set.traces.size());
  double covered = -std::numeric_limits<double>::infinity();
  for (const CellTrace& trace : set.traces)
  {
    if (trace.end > covered)
    {
      kept.push_back(trace);
      covered = trace.end;
    }
  }
  set.traces.swap(kept);
}

CoveredAreas MarchTraces(TraceSet& set, const ScaleMapping& mapping, double clipStart,
  double clipEnd, double gapTolerance, TraceMarchReport& report, const ProgressCallback& progress)
{
  report = TraceMarchReport{};
  CoveredAreas result;
  if (mapping.NumberOfDegrees() < 1)
  {
    return result;
  }
  SortTraces(set);
  const std::vector<double> thresholds = DistinctThresholds(mapping);
  std::vector<ValuePiece> pieces;
  std::vector<ValuePiece>* piecesOrNull = mapping.IsContinuous() ? &pieces : nullptr;
  std::vector<double> crossings;
  std::vector<ModalArea> run;
  AreaBuilder builder(run);
  double runEnd = -std::numeric_limits<double>::infinity();
  auto closeRun = [&]() {
    if (!run.empty())
    {
      builder.Finish(runEnd);
      result.areas.insert(result.areas.end(), run.begin(), run.end());
      run.clear();
    }
  };
  for (std::size_t t = 0; t < set.traces.size(); ++t)
  {
    const CellTrace& trace = set.traces[t];
    double a = std::max(trace.start, clipStart);
    const double b = std::min(trace.end, clipEnd);
    if (!run.empty())
    {
      if (a - runEnd > gapTolerance)
      {
        closeRun();
      }
      else
      {
        a = std::max(a, runEnd); // close a sliver gap, clip an overlap
      }
    }
    if (!(b - a > gapTolerance))
    {
      continue;
    }
    ++report.traces;
    MarchTrace(set, trace, a, b, thresholds, mapping, builder, piecesOrNull, crossings, report);
    runEnd = b;
    if (progress && report.traces % ProgressInterval == 0 &&
      !progress(static_cast<double>(t) / static_cast<double>(set.traces.size())))
    {
      report.aborted = true;
      break;
    }
  }
  closeRun();
  if (piecesOrNull)
  {
    raymarch_detail::AssignContinuousFrequencies(result.areas, pieces, mapping);
  }
  return result;
}

bool GridTraces(const AxisGrid& grid, const double p1[3], const double p2[3], TraceSet& set)
{
  if (!grid.value)
  {
    return false;
  }
  std::int64_t points[3], cells[3];
  bool flip[3];
  double bounds[6];
  for (int a = 0; a < 3; ++a)
  {
    const std::vector<double>& x = grid.x[a];
    const std::size_t n = x.size();
    if (n < 1)
    {
      return false;
    }
    flip[a] = n > 1 && x[1] < x[0];
    for (std::size_t i = 1; i < n; ++i)
    {
      if (!(flip[a] ? x[i] < x[i - 1] : x[i] > x[i - 1]))
      {
        return false;
      }
    }
    points[a] = static_cast<std::int64_t>(n);
    cells[a] = n > 1 ? points[a] - 1 : 1;
    bounds[2 * a] = std::min(x.front(), x.back());
    bounds[2 * a + 1] = std::max(x.front(), x.back());
  }
  double t0 = 0.0, t1 = 0.0;
  if (!ClipSegmentToBox(p1, p2, bounds, t0, t1))
  {
    return true;
  }
  const double length = std::hypot(p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]);
  double b[3];
  int cell[3], step[3];
  for (int a = 0; a < 3; ++a)
  {
    b[a] = p2[a] - p1[a];
    if (points[a] == 1)
    {
      cell[a] = 0;
      step[a] = 0;
      continue;
    }
    // Walking towards larger coordinates is towards larger indices unless the list descends.
    const int towardsLarger = b[a] > 0.0 ? 1 : (b[a] < 0.0 ? -1 : 0);
    step[a] = flip[a] ? -towardsLarger : towardsLarger;
    cell[a] = CellOf(grid.x[a], flip[a], p1[a] + t0 * b[a]);
  }
  double tCurrent = t0;
  while (true)
  {
    double tNext = t1;
    int exitAxis = -1;
    for (int a = 0; a < 3; ++a)
    {
      if (step[a] == 0)
      {
        continue;
      }
      const double face = grid.x[a][step[a] > 0 ? cell[a] + 1 : cell[a]];
      const double tFace = (face - p1[a]) / b[a];
      if (tFace < tNext)
      {
        tNext = tFace;
        exitAxis = a;
      }
    }
    const double tA = tCurrent, tB = std::max(tNext, tCurrent);
    if (tB > tA)
    {
      CellTrace trace;
      trace.start = tA * length;
      trace.end = tB * length;
      trace.cell = cell[0] + cells[0] * (cell[1] + cells[1] * cell[2]);
      if (grid.cellData)
      {
        trace.poly[0] = grid.value(trace.cell);
        trace.low = trace.high = trace.poly[0];
      }
      else
      {
        double c[2][2][2], u0[3] = { 0.0, 0.0, 0.0 }, du[3] = { 0.0, 0.0, 0.0 };
        bool finite = true;
        trace.low = std::numeric_limits<double>::infinity();
        trace.high = -trace.low;
        for (int corner = 0; corner < 8; ++corner)
        {
          std::int64_t id = 0, stride = 1;
          for (int a = 0; a < 3; ++a)
          {
            const int bit = (corner >> a) & 1;
            id += (cell[a] + (points[a] > 1 ? bit : 0)) * stride;
            stride *= points[a];
          }
          const double v = grid.value(id);
          c[corner & 1][(corner >> 1) & 1][(corner >> 2) & 1] = v;
          finite = finite && std::isfinite(v);
          trace.low = std::min(trace.low, v);
          trace.high = std::max(trace.high, v);
        }
        for (int a = 0; a < 3; ++a)
        {
          if (points[a] > 1)
          {
            const double x0 = grid.x[a][cell[a]], h = grid.x[a][cell[a] + 1] - x0;
            u0[a] = (p1[a] + tA * b[a] - x0) / h;
            du[a] = (tB - tA) * b[a] / h;
          }
        }
        raymarch_detail::TrilinearAlongSegment(c, u0, du, trace.poly);
        if (!finite)
        {
          trace.poly[0] = std::numeric_limits<double>::quiet_NaN();
          trace.poly[1] = trace.poly[2] = trace.poly[3] = 0.0;
          trace.low = trace.high = trace.poly[0];
        }
      }
      ++set.statistics.closedForm;
      set.traces.push_back(trace);
    }
    if (exitAxis < 0)
    {
      break;
    }
    cell[exitAxis] += step[exitAxis];
    if (cell[exitAxis] < 0 || cell[exitAxis] > points[exitAxis] - 2)
    {
      break;
    }
    tCurrent = tB;
  }
  return true;
}

bool CombineCoverage(const std::vector<CoveredAreas>& pieces, const Note& gapNote,
  double tolerance, std::vector<ModalArea>& areas, double& entry, double& exit)
{
  areas.clear();
  entry = std::numeric_limits<double>::infinity();
  exit = -entry;
  std::vector<double> points;
  for (const CoveredAreas& piece : pieces)
  {
    for (const ModalArea& area : piece.areas)
    {
      entry = std::min(entry, area.start);
      exit = std::max(exit, area.end);
      points.push_back(area.start);
      points.push_back(area.end);
    }
  }
  if (!(exit > entry))
  {
    return false;
  }
  auto append = [&areas](double start, double end, int degree, int key, double frequency) {
    if (!areas.empty() && areas.back().key == key && areas.back().degree == degree)
    {
      areas.back().end = end;
      return;
    }
    areas.push_back(ModalArea{ start, end, degree, key, frequency });
  };
  std::size_t nonEmpty = 0;
  const CoveredAreas* only = nullptr;
  for (const CoveredAreas& piece : pieces)
  {
    if (!piece.areas.empty())
    {
      ++nonEmpty;
      only = &piece;
    }
  }
  if (nonEmpty == 1)
  {
    // One piece: its areas as they are, the gaps filled (the serial march's path: an image or
    // a single dataset keeps its boundaries bit for bit).
    for (const ModalArea& area : only->areas)
    {
      if (!areas.empty())
      {
        if (area.start - areas.back().end > tolerance)
        {
          append(areas.back().end, area.start, gapNote.degree, gapNote.key, gapNote.frequency);
        }
        else
        {
          areas.back().end = area.start;
        }
      }
      append(area.start, area.end, area.degree, area.key, area.frequency);
    }
    return true;
  }
  // Several pieces: elementary stretches between all boundaries, each given to the piece of
  // the highest priority covering its middle (the earlier piece on a tie).
  std::sort(points.begin(), points.end());
  std::vector<double> cuts;
  for (double p : points)
  {
    if (cuts.empty() || p - cuts.back() > tolerance)
    {
      cuts.push_back(p);
    }
  }
  cuts.back() = std::max(cuts.back(), exit);
  std::vector<std::size_t> cursor(pieces.size(), 0);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
  {
    const double middle = 0.5 * (cuts[i] + cuts[i + 1]);
    const ModalArea* winner = nullptr;
    int best = std::numeric_limits<int>::lowest();
    for (std::size_t p = 0; p < pieces.size(); ++p)
    {
      const std::vector<ModalArea>& list = pieces[p].areas;
      std::size_t& c = cursor[p];
      while (c < list.size() && list[c].end <= middle)
      {
        ++c;
      }
      if (c < list.size() && list[c].start <= middle && pieces[p].priority > best)
      {
        best = pieces[p].priority;
        winner = &list[c];
      }
    }
    if (winner)
    {
      append(cuts[i], cuts[i + 1], winner->degree, winner->key, winner->frequency);
    }
    else
    {
      append(cuts[i], cuts[i + 1], gapNote.degree, gapNote.key, gapNote.frequency);
    }
  }
  return !areas.empty();
}

bool SampleTraces(const TraceSet& set, double d, double& value)
{
  const auto& traces = set.traces;
  auto it = std::upper_bound(traces.begin(), traces.end(), d,
    [](double x, const CellTrace& trace) { return x < trace.start; });
  if (it == traces.begin())
  {
    return false;
  }
  --it;
  if (d > it->end)
  {
    return false;
  }
  value = TraceValue(set, *it, d);
  return true;
}

double MeanTraceLength(const TraceSet& set, double clipStart, double clipEnd, std::int64_t& count)
{
  double sum = 0.0;
  count = 0;
  for (const CellTrace& trace : set.traces)
  {
    const double length = std::min(trace.end, clipEnd) - std::max(trace.start, clipStart);
    if (length > 0.0)
    {
      sum += length;
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

} // namespace sonicvolume
