// SonicVolume core: clipping a segment or a line to an axis-aligned box (ClipSegmentToBox,
// ClipLineToBox, see RayMarch.h), for the ray march and the pattern scan lines.
#include "RayMarch.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sonicvolume
{

namespace
{

bool Finite3(const double p[3])
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

} // namespace

bool ClipSegmentToBox(const double p1[3], const double p2[3], const double bounds[6], double& t0,
  double& t1)
{
  if (!Finite3(p1) || !Finite3(p2))
  {
    return false;
  }
  if (p1[0] == p2[0] && p1[1] == p2[1] && p1[2] == p2[2])
  {
    return false; // a point, not a segment: at most one point in the box
  }
  const double direction[3] = { p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2] };
  double lo = 0.0;
  double hi = 1.0;
  if (!ClipLineToBox(p1, direction, bounds, lo, hi))
  {
    return false;
  }
  t0 = lo;
  t1 = hi;
  return true;
}

bool ClipLineToBox(const double origin[3], const double direction[3], const double bounds[6],
  double& t0, double& t1)
{
  double lo = t0;
  double hi = t1;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double bmin = bounds[2 * axis];
    const double bmax = bounds[2 * axis + 1];
    if (!(bmin <= bmax)) // inverted or NaN bounds
    {
      return false;
    }
    if (direction[axis] == 0.0)
    {
      // Parallel to this slab: inside it (faces included) or a miss.
      if (origin[axis] < bmin || origin[axis] > bmax)
      {
        return false;
      }
      continue;
    }
    double ta = (bmin - origin[axis]) / direction[axis];
    double tb = (bmax - origin[axis]) / direction[axis];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    lo = std::max(lo, ta);
    hi = std::min(hi, tb);
    if (!(lo < hi))
    {
      return false; // empty, or a single point
    }
  }
  t0 = lo;
  t1 = hi;
  return true;
}

} // namespace sonicvolume
