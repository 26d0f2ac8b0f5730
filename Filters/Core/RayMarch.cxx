// SonicVolume core: ray marching into modal areas (see RayMarch.h).
//
// Design notes
//  - MarchExact works in index space: a point x maps to g = (x - origin) / spacing, so the
//    grid is the box [0, dims-1] on every axis and cell (i, j, k) is [i, i+1] x [j, j+1] x
//    [k, k+1]. The ray is g(t) = a + t b with t in [0, 1] along p1 -> p2.
//  - Cells are walked with the Amanatides-Woo 3D-DDA. The crossing parameter of each cell
//    face is recomputed from a and b (never accumulated), so long rays do not drift.
//  - Inside a cell the field is expanded in local coordinates (u, v, w) in [0, 1] and a local
//    ray parameter s in [0, 1] from the cell's entry to its exit. The coefficients of the cubic
//    in s are then of the size of the corner differences whatever the ray length or the
//    world coordinates, and the crossings keep full relative precision.
//  - The degree of each piece between crossings is mapping.Degree() of the field at the
//    piece's midpoint, so the half-open thresholds and the OutsideRange policy are honoured
//    exactly as ScaleMapping defines them.
//  - On abort (progress returned false) the areas found so far are returned; the last one
//    ends where the march stopped, and report.aborted is true.
#include "RayMarch.h"
#include "RayMarchDetail.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sonicvolume
{

namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();
constexpr std::int64_t ProgressInterval = 4096;

using raymarch_detail::AreaBuilder;
using raymarch_detail::AssignContinuousFrequencies;
using raymarch_detail::Evaluate;
using raymarch_detail::ValuePiece;

std::string FormatNumber(double x)
{
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

std::string FormatCount(double n)
{
  if (n < 9.0e18)
  {
    return std::to_string(static_cast<std::int64_t>(n));
  }
  std::ostringstream out;
  out.precision(3);
  out << n;
  return out.str();
}

} // namespace

std::vector<ModalArea> MarchExact(const RegularGrid& grid, const ScaleMapping& mapping,
  const double p1[3], const double p2[3], MarchReport& report, const ProgressCallback& progress)
{
  report = MarchReport{};
  std::vector<ModalArea> areas;
  if (!grid.value || mapping.NumberOfDegrees() < 1)
  {
    return areas;
  }

  double bounds[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    const double o = grid.origin[axis];
    const double s = grid.spacing[axis];
    const int n = grid.dims[axis];
    if (n < 1 || !std::isfinite(o) || (n > 1 && (!std::isfinite(s) || s == 0.0)))
    {
      return areas;
    }
    const double end = n > 1 ? o + (n - 1) * s : o;
    bounds[2 * axis] = std::min(o, end);
    bounds[2 * axis + 1] = std::max(o, end);
  }
  double t0 = 0.0;
  double t1 = 0.0;
  if (!ClipSegmentToBox(p1, p2, bounds, t0, t1))
  {
    return areas;
  }
  const double length = std::hypot(p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return areas;
  }
  report.hit = true;
  report.entry = t0 * length;
  report.exit = t1 * length;

  // Index space: g(t) = a + t b.
  double a[3];
  double b[3];
  int cell[3];
  int direction[3];
  int lastCell[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    const int n = grid.dims[axis];
    if (n == 1)
    {
      // Flat axis: the clip guarantees the ray lies in the plane of the data.
      a[axis] = 0.0;
      b[axis] = 0.0;
      cell[axis] = 0;
      direction[axis] = 0;
      lastCell[axis] = 0;
      continue;
    }
    const double s = grid.spacing[axis];
    a[axis] = (p1[axis] - grid.origin[axis]) / s;
    b[axis] = (p2[axis] - p1[axis]) / s;
    direction[axis] = b[axis] > 0.0 ? 1 : (b[axis] < 0.0 ? -1 : 0);
    lastCell[axis] = n - 2;
    const double g = std::fma(t0, b[axis], a[axis]);
    const double start = std::floor(g);
    cell[axis] = start < 0.0 ? 0 : (start > lastCell[axis] ? lastCell[axis] : static_cast<int>(start));
  }

  // The distinct thresholds, ascending.
  std::vector<double> thresholds;
  const int degrees = mapping.NumberOfDegrees();
  thresholds.reserve(static_cast<std::size_t>(degrees) + 1);
  for (int n = 0; n <= degrees; ++n)
  {
    const double threshold = mapping.Threshold(n);
    if (thresholds.empty() || threshold > thresholds.back())
    {
      thresholds.push_back(threshold);
    }
  }

  AreaBuilder builder(areas);
  const Note nonFinite = mapping.Map(std::numeric_limits<double>::quiet_NaN());
  const bool continuous = mapping.IsContinuous();
  std::vector<ValuePiece> valuePieces;
  std::vector<double> crossings;
  std::vector<double> roots;
  const double span = t1 - t0;
  double tCurrent = t0;
  double tReached = t0;

  while (true)
  {
    // The face where the ray leaves the current cell.
    double tNext = t1;
    int exitAxis = -1;
    for (int axis = 0; axis < 3; ++axis)
    {
      if (direction[axis] == 0)
      {
        continue;
      }
      const double face = direction[axis] > 0 ? cell[axis] + 1.0 : static_cast<double>(cell[axis]);
      const double tFace = (face - a[axis]) / b[axis];
      if (tFace < tNext)
      {
        tNext = tFace;
        exitAxis = axis;
      }
    }
    const double tA = tCurrent;
    const double tB = std::max(tNext, tCurrent);

    if (tB > tA)
    {
      ++report.cellsVisited;
      const double dt = tB - tA;
      // Corner values c[di][dj][dk]; a flat axis repeats its single layer.
      double c[2][2][2];
      bool finite = true;
      double cmin = Infinity;
      double cmax = -Infinity;
      for (int di = 0; di < 2; ++di)
      {
        for (int dj = 0; dj < 2; ++dj)
        {
          for (int dk = 0; dk < 2; ++dk)
          {
            const int i = cell[0] + (grid.dims[0] > 1 ? di : 0);
            const int j = cell[1] + (grid.dims[1] > 1 ? dj : 0);
            const int kk = cell[2] + (grid.dims[2] > 1 ? dk : 0);
            const double value = grid.value(i, j, kk);
            c[di][dj][dk] = value;
            if (!std::isfinite(value))
            {
              finite = false;
            }
            cmin = std::min(cmin, value);
            cmax = std::max(cmax, value);
          }
        }
      }

      if (!finite)
      {
        ++report.nonFiniteCells;
        builder.Begin(tA * length, nonFinite);
        if (continuous)
        {
          const double value = mapping.EffectiveValue(std::numeric_limits<double>::quiet_NaN());
          valuePieces.push_back(ValuePiece{ tA * length, tB * length, value * (dt * length) });
        }
      }
      else
      {
        // Local coordinates at the cell entry and their change over the cell.
        double u0[3];
        double du[3];
        for (int axis = 0; axis < 3; ++axis)
        {
          if (grid.dims[axis] == 1)
          {
            u0[axis] = 0.0;
            du[axis] = 0.0;
          }
          else
          {
            u0[axis] = std::fma(tA, b[axis], a[axis]) - cell[axis];
            du[axis] = b[axis] * dt;
          }
        }
        double p[4];
        raymarch_detail::TrilinearAlongSegment(c, u0, du, p);

        crossings.clear();
        auto first = std::lower_bound(thresholds.begin(), thresholds.end(), cmin);
        for (auto it = first; it != thresholds.end() && *it <= cmax; ++it)
        {
          CubicRootsInInterval(p[3], p[2], p[1], p[0], *it, 0.0, 1.0, roots);
          crossings.insert(crossings.end(), roots.begin(), roots.end());
        }
        std::sort(crossings.begin(), crossings.end());

        double sA = 0.0;
        const std::size_t pieces = crossings.size() + 1;
        for (std::size_t piece = 0; piece < pieces; ++piece)
        {
          const double sB = piece < crossings.size() ? crossings[piece] : 1.0;
          if (sB > sA)
          {
            const double middle = Evaluate(p, 0.5 * (sA + sB));
            const Note note = mapping.Map(middle);
            const double t = std::min(tB, tA + sA * dt);
            builder.Begin(t * length, note);
            if (continuous)
            {
              // In range: the exact integral of the cubic; outside: the policy's value.
              const double scale = dt * length;
              double integral;
              if (middle >= mapping.Parameters().rangeMin && middle <= mapping.Parameters().rangeMax)
              {
                integral = raymarch_detail::IntegrateCubic(p, sA, sB) * scale;
              }
              else
              {
                integral = mapping.EffectiveValue(middle) * (sB - sA) * scale;
              }
              valuePieces.push_back(ValuePiece{ t * length, std::min(tB, tA + sB * dt) * length, integral });
            }
            sA = sB;
          }
        }
      }
      tReached = tB;

      if (progress && report.cellsVisited % ProgressInterval == 0)
      {
        if (!progress(span > 0.0 ? (tB - t0) / span : 1.0))
        {
          report.aborted = true;
          break;
        }
      }
    }

    if (exitAxis < 0)
    {
      break; // reached t1
    }
    cell[exitAxis] += direction[exitAxis];
    if (cell[exitAxis] < 0 || cell[exitAxis] > lastCell[exitAxis])
    {
      break; // left the grid
    }
    tCurrent = tB;
  }

  if (areas.empty())
  {
    // Only possible when every cell interval rounded to zero length (a ray that grazes the
    // box for a few ulps): give it the value of the nearest cell's first corner.
    for (int axis = 0; axis < 3; ++axis)
    {
      cell[axis] = std::min(std::max(cell[axis], 0), lastCell[axis]);
    }
    builder.Begin(report.entry, mapping.Map(grid.value(cell[0], cell[1], cell[2])));
  }
  builder.Finish(report.aborted ? tReached * length : report.exit);
  if (continuous)
  {
    AssignContinuousFrequencies(areas, valuePieces, mapping);
  }
  return areas;
}

std::vector<ModalArea> MarchFixedStep(const std::function<double(double)>& sample,
  const ScaleMapping& mapping, double entry, double exit, double step, std::int64_t maxSamples,
  MarchReport& report, std::string& error, const ProgressCallback& progress)
{
  report = MarchReport{};
  error.clear();
  std::vector<ModalArea> areas;
  if (!sample)
  {
    error = "no sampling function was given to the fixed-step march";
    return areas;
  }
  if (mapping.NumberOfDegrees() < 1)
  {
    error = "the scale mapping is not configured";
    return areas;
  }
  if (!(step > 0.0) || !std::isfinite(step))
  {
    error = "the fixed step must be a positive finite distance, got " + FormatNumber(step);
    return areas;
  }
  if (!std::isfinite(entry) || !std::isfinite(exit))
  {
    error = "the ray's entry and exit distances must be finite";
    return areas;
  }
  if (!(exit > entry))
  {
    return areas; // the ray does not cross the data
  }
  const double length = exit - entry;
  const double needed = std::max(1.0, std::ceil(length / step));
  if (!(needed <= static_cast<double>(maxSamples)))
  {
    error = "the fixed step " + FormatNumber(step) + " would need " + FormatCount(needed) +
      " samples, more than the limit " + std::to_string(maxSamples) + "; use a larger step";
    return areas;
  }
  const std::int64_t samples = static_cast<std::int64_t>(needed);
  report.hit = true;
  report.entry = entry;
  report.exit = exit;

  AreaBuilder builder(areas);
  double previous = entry;
  const bool continuous = mapping.IsContinuous();
  std::vector<ValuePiece> valuePieces;
  for (std::int64_t k = 0; k < samples; ++k)
  {
    double distance = entry + (static_cast<double>(k) + 0.5) * step;
    distance = std::min(distance, exit);
    const double value = sample(distance);
    if (!std::isfinite(value))
    {
      ++report.nonFiniteCells;
    }
    const Note note = mapping.Map(value);
    const double pieceStart = k == 0 ? entry : 0.5 * (previous + distance);
    builder.Begin(pieceStart, note);
    if (continuous)
    {
      // Each sample stands for the stretch between the midpoints to its neighbours.
      if (!valuePieces.empty())
      {
        valuePieces.back().integral *= pieceStart - valuePieces.back().start;
        valuePieces.back().end = pieceStart;
      }
      valuePieces.push_back(ValuePiece{ pieceStart, pieceStart, mapping.EffectiveValue(value) });
    }
    previous = distance;
    ++report.cellsVisited; // samples taken
    if (progress && (k + 1) % ProgressInterval == 0 && k + 1 < samples)
    {
      if (!progress(static_cast<double>(k + 1) / static_cast<double>(samples)))
      {
        report.aborted = true;
        break;
      }
    }
  }
  builder.Finish(report.aborted ? previous : exit);
  if (continuous && !valuePieces.empty())
  {
    const double last = report.aborted ? previous : exit;
    valuePieces.back().integral *= last - valuePieces.back().start;
    valuePieces.back().end = last;
    AssignContinuousFrequencies(areas, valuePieces, mapping);
  }
  return areas;
}

} // namespace sonicvolume
