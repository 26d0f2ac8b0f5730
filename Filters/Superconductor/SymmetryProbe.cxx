// SonicVolume superconductor: comparing two scan rays (see SymmetryProbe.h).
#include "SymmetryProbe.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sonicvolume
{

bool IntegrateAlongRay(const RegularGrid& grid, const double p1[3], const double p2[3],
  const std::vector<double>& breaks, std::vector<double>& integrals, std::vector<double>& covered,
  std::string& error, const ScaleMapping* effective)
{
  integrals.clear();
  covered.clear();
  if (!grid.value)
  {
    error = "the grid has no value function";
    return false;
  }
  if (breaks.size() < 2)
  {
    return true;
  }
  for (std::size_t k = 0; k < breaks.size(); ++k)
  {
    if (!std::isfinite(breaks[k]) || (k > 0 && breaks[k] < breaks[k - 1]))
    {
      error = "the interval ends along the ray must be finite and ascending";
      return false;
    }
  }
  integrals.assign(breaks.size() - 1, 0.0);
  covered.assign(breaks.size() - 1, 0.0);
  const double length = std::hypot(p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    error = "the ray must have two distinct finite end points";
    return false;
  }
  double bounds[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    const double o = grid.origin[axis], s = grid.spacing[axis];
    const int n = grid.dims[axis];
    if (n < 1 || !std::isfinite(o) || (n > 1 && (!std::isfinite(s) || s == 0.0)))
    {
      error = "the grid's geometry is invalid";
      return false;
    }
    const double end = n > 1 ? o + (n - 1) * s : o;
    bounds[2 * axis] = std::min(o, end);
    bounds[2 * axis + 1] = std::max(o, end);
  }
  double t0, t1;
  if (!ClipSegmentToBox(p1, p2, bounds, t0, t1))
  {
    return true; // the ray misses the grid: nothing is covered
  }
  double a[3], b[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    if (grid.dims[axis] == 1)
    {
      a[axis] = b[axis] = 0.0;
      continue;
    }
    a[axis] = (p1[axis] - grid.origin[axis]) / grid.spacing[axis];
    b[axis] = (p2[axis] - p1[axis]) / grid.spacing[axis];
  }
  // The ray parameters where the interpolant's formula changes: grid planes and the breaks.
  std::vector<double> ts{ t0, t1 };
  for (double d : breaks)
  {
    const double t = d / length;
    if (t > t0 && t < t1)
    {
      ts.push_back(t);
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    if (b[axis] == 0.0)
    {
      continue;
    }
    const double g0 = a[axis] + t0 * b[axis], g1 = a[axis] + t1 * b[axis];
    const double lo = std::min(g0, g1), hi = std::max(g0, g1);
    for (double k = std::ceil(lo); k <= hi; k += 1.0)
    {
      const double t = (k - a[axis]) / b[axis];
      if (t > t0 && t < t1)
      {
        ts.push_back(t);
      }
    }
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());

  const double gaussOffset = 0.5 / std::sqrt(3.0);
  auto valueAt = [&](double t, const int cell[3]) {
    double u[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      u[axis] = grid.dims[axis] == 1 ? 0.0 : std::min(1.0, std::max(0.0, a[axis] + t * b[axis] - cell[axis]));
    }
    double f = 0.0;
    for (int di = 0; di < 2; ++di)
    {
      const double wi = di ? u[0] : 1.0 - u[0];
      if (wi == 0.0)
      {
        continue;
      }
      for (int dj = 0; dj < 2; ++dj)
      {
        const double wj = dj ? u[1] : 1.0 - u[1];
        if (wj == 0.0)
        {
          continue;
        }
        for (int dk = 0; dk < 2; ++dk)
        {
          const double wk = dk ? u[2] : 1.0 - u[2];
          if (wk == 0.0)
          {
            continue;
          }
          const int i = cell[0] + (grid.dims[0] > 1 ? di : 0);
          const int j = cell[1] + (grid.dims[1] > 1 ? dj : 0);
          const int k = cell[2] + (grid.dims[2] > 1 ? dk : 0);
          f += wi * wj * wk * grid.value(i, j, k);
        }
      }
    }
    return effective ? effective->EffectiveValue(f) : f;
  };
  for (std::size_t p = 0; p + 1 < ts.size(); ++p)
  {
    const double ta = ts[p], tb = ts[p + 1];
    if (!(tb > ta))
    {
      continue;
    }
    const double tm = 0.5 * (ta + tb);
    const double dm = tm * length;
    if (dm < breaks.front() || dm > breaks.back())
    {
      continue;
    }
    const std::size_t interval = std::min<std::size_t>(breaks.size() - 2,
      static_cast<std::size_t>(std::upper_bound(breaks.begin(), breaks.end(), dm) - breaks.begin()) - 1);
    int cell[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const int n = grid.dims[axis];
      cell[axis] = n == 1 ? 0 : std::min(n - 2, std::max(0, static_cast<int>(std::floor(a[axis] + tm * b[axis]))));
    }
    const double half = 0.5 * (tb - ta) * length;
    for (double offset : { -gaussOffset, gaussOffset })
    {
      const double f = valueAt(tm + offset * (tb - ta), cell);
      if (std::isfinite(f))
      {
        integrals[interval] += half * f;
        covered[interval] += half;
      }
    }
  }
  return true;
}

std::vector<double> AreaMeans(const RegularGrid& grid, const double p1[3], const double p2[3],
  const std::vector<ModalArea>& areas, const ScaleMapping& mapping, std::string& error)
{
  std::vector<double> breaks;
  for (const ModalArea& area : areas)
  {
    if (breaks.empty())
    {
      breaks.push_back(area.start);
    }
    breaks.push_back(std::max(area.end, breaks.back()));
  }
  std::vector<double> integrals, covered;
  std::vector<double> means(areas.size(), std::numeric_limits<double>::quiet_NaN());
  if (!IntegrateAlongRay(grid, p1, p2, breaks, integrals, covered, error, &mapping))
  {
    return means;
  }
  for (std::size_t k = 0; k < areas.size() && k < integrals.size(); ++k)
  {
    if (covered[k] > 0.0)
    {
      means[k] = integrals[k] / covered[k];
    }
  }
  return means;
}

std::vector<Mode> CommonTimingModes(const std::vector<Mode>& modesA, const std::vector<double>& meansB,
  const ScaleMapping& mapping)
{
  std::vector<Mode> modes = modesA;
  for (std::size_t k = 0; k < modes.size(); ++k)
  {
    const double mean = k < meansB.size() ? meansB[k] : std::numeric_limits<double>::quiet_NaN();
    const Note note = mapping.Map(mean);
    modes[k].degree = note.degree;
    modes[k].key = note.key;
    modes[k].frequency = note.frequency;
  }
  return modes;
}

std::vector<ModePairing> CompareModes(const std::vector<Mode>& a, const std::vector<Mode>& b,
  ProbeSummary& summary, bool byIndex)
{
  summary = ProbeSummary{};
  std::vector<ModePairing> pairs;
  summary.sameKeys = a.size() == b.size();
  for (std::size_t k = 0; summary.sameKeys && k < a.size(); ++k)
  {
    summary.sameKeys = a[k].key == b[k].key;
  }
  std::vector<char> usedB(b.size(), 0);
  if (summary.sameKeys || byIndex)
  {
    for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    {
      ModePairing p;
      p.a = static_cast<int>(k);
      p.b = static_cast<int>(k);
      usedB[k] = 1;
      pairs.push_back(p);
    }
    for (std::size_t k = b.size(); k < a.size(); ++k)
    {
      ModePairing p;
      p.a = static_cast<int>(k);
      pairs.push_back(p);
    }
    for (std::size_t k = a.size(); k < b.size(); ++k)
    {
      ModePairing p;
      p.b = static_cast<int>(k);
      pairs.push_back(p);
    }
  }
  else
  {
    // Greedy in order: the next unused B mode of the same key with the nearest onset, no
    // further than the longer of the two durations.
    std::size_t from = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
      int best = -1;
      double bestShift = std::numeric_limits<double>::infinity();
      for (std::size_t j = from; j < b.size(); ++j)
      {
        if (usedB[j] || b[j].key != a[i].key)
        {
          continue;
        }
        const double shift = std::fabs(b[j].onset - a[i].onset);
        if (shift < bestShift && shift <= std::max(a[i].duration, b[j].duration))
        {
          bestShift = shift;
          best = static_cast<int>(j);
        }
      }
      ModePairing p;
      p.a = static_cast<int>(i);
      if (best >= 0)
      {
        p.b = best;
        usedB[best] = 1;
        from = static_cast<std::size_t>(best) + 1;
      }
      pairs.push_back(p);
    }
    for (std::size_t j = 0; j < b.size(); ++j)
    {
      if (!usedB[j])
      {
        ModePairing p;
        p.b = static_cast<int>(j);
        pairs.push_back(p);
      }
    }
  }
  double sumCents2 = 0.0;
  int sounding = 0;
  for (ModePairing& p : pairs)
  {
    if (p.a < 0 || p.b < 0)
    {
      (p.a < 0 ? summary.unpairedB : summary.unpairedA)++;
      continue;
    }
    ++summary.paired;
    const Mode& ma = a[p.a];
    const Mode& mb = b[p.b];
    p.onsetShift = mb.onset - ma.onset;
    summary.maxAbsOnsetShift = std::max(summary.maxAbsOnsetShift, std::fabs(p.onsetShift));
    p.bothSounding = ma.key != SilentKey && mb.key != SilentKey && ma.frequency > 0.0 && mb.frequency > 0.0;
    if (p.bothSounding)
    {
      p.cents = 1200.0 * std::log2(mb.frequency / ma.frequency);
      p.beat = std::fabs(ma.frequency - mb.frequency);
      summary.maxAbsCents = std::max(summary.maxAbsCents, std::fabs(p.cents));
      summary.maxBeat = std::max(summary.maxBeat, p.beat);
      sumCents2 += p.cents * p.cents;
      ++sounding;
    }
  }
  summary.rmsCents = sounding ? std::sqrt(sumCents2 / sounding) : 0.0;
  summary.text = SummaryText(summary);
  return pairs;
}

std::string SummaryText(const ProbeSummary& s)
{
  char buffer[320];
  const char* format = s.maxAbsCents < 10.0 ? "%.3f" : "%.1f";
  char cents[32];
  std::snprintf(cents, sizeof(cents), format, s.maxAbsCents);
  if (s.maxAbsCents >= AsymmetricCents)
  {
    // Past a quarter tone the two rays are heard as different notes, not a mistuned unison:
    // "symmetric within 1196 cents" would say the opposite of what is heard.
    std::snprintf(buffer, sizeof(buffer),
      "not symmetric: the rays differ by up to %s cents (%.1f semitones; rms %.3g cents, beats "
      "up to %.3g Hz, onsets within %.3g ms, %d paired notes%s)",
      cents, s.maxAbsCents / 100.0, s.rmsCents, s.maxBeat, 1e3 * s.maxAbsOnsetShift, s.paired,
      s.sameKeys ? ", same keys" : ", the note sequences differ");
    return buffer;
  }
  if (s.sameKeys)
  {
    std::snprintf(buffer, sizeof(buffer),
      "symmetric within %s cents (rms %.3g cents, beats up to %.3g Hz, onsets within %.3g ms, "
      "same %d notes)",
      cents, s.rmsCents, s.maxBeat, 1e3 * s.maxAbsOnsetShift, s.paired);
  }
  else
  {
    std::snprintf(buffer, sizeof(buffer),
      "symmetric within %s cents over %d paired notes (rms %.3g cents, beats up to %.3g Hz, "
      "onsets within %.3g ms); the note sequences differ (%d and %d unpaired)",
      cents, s.paired, s.rmsCents, s.maxBeat, 1e3 * s.maxAbsOnsetShift, s.unpairedA, s.unpairedB);
  }
  return buffer;
}

} // namespace sonicvolume
