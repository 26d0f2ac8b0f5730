#include "RayVoices.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <memory>
#include <vector>

namespace sonicvolume
{
namespace
{
// A finite-difference stencil along one axis at one node: value offsets and weights.
struct Stencil
{
  int count = 0;
  int offset[3] = { 0, 0, 0 };
  double weight[3] = { 0.0, 0.0, 0.0 };
};

// The first derivative at node i of an axis of `dims` points `h` apart, exact for quadratics
// (central inside, the three-point one-sided form at the ends; two points: their difference).
Stencil FirstStencil(int dims, int i, double h)
{
  Stencil s;
  if (dims < 2)
  {
    return s;
  }
  if (dims == 2)
  {
    s.count = 2;
    s.offset[0] = -i;
    s.offset[1] = 1 - i;
    s.weight[0] = -1.0 / h;
    s.weight[1] = 1.0 / h;
    return s;
  }
  const double w = 0.5 / h;
  if (i == 0 || i == dims - 1)
  {
    const int sign = i == 0 ? 1 : -1; // mirrored at the far end
    s.count = 3;
    for (int p = 0; p < 3; ++p)
    {
      s.offset[p] = sign * p;
    }
    s.weight[0] = -3.0 * w * sign;
    s.weight[1] = 4.0 * w * sign;
    s.weight[2] = -1.0 * w * sign;
    return s;
  }
  s.count = 2;
  s.offset[0] = -1;
  s.offset[1] = 1;
  s.weight[0] = -w;
  s.weight[1] = w;
  return s;
}

// The second derivative at node i: the three-point second difference centred on i, or on the
// nearest interior node at the ends (exact for quadratics, whose second derivative is constant).
Stencil SecondStencil(int dims, int i, double h)
{
  Stencil s;
  if (dims < 3)
  {
    return s;
  }
  const int centre = std::min(std::max(i, 1), dims - 2);
  const double w = 1.0 / (h * h);
  s.count = 3;
  for (int p = 0; p < 3; ++p)
  {
    s.offset[p] = centre - 1 + p - i;
  }
  s.weight[0] = w;
  s.weight[1] = -2.0 * w;
  s.weight[2] = w;
  return s;
}

double FieldAt(const RegularGrid& g, const int node[3], int axis, int offset)
{
  int n[3] = { node[0], node[1], node[2] };
  n[axis] += offset;
  return g.value(n[0], n[1], n[2]);
}

double Derivative(const RegularGrid& g, const int node[3], int a)
{
  const Stencil s = FirstStencil(g.dims[a], node[a], g.spacing[a]);
  double sum = 0.0;
  for (int p = 0; p < s.count; ++p)
  {
    sum += s.weight[p] * FieldAt(g, node, a, s.offset[p]);
  }
  return sum;
}

double SecondDerivative(const RegularGrid& g, const int node[3], int a, int b)
{
  double sum = 0.0;
  if (a == b)
  {
    const Stencil s = SecondStencil(g.dims[a], node[a], g.spacing[a]);
    for (int p = 0; p < s.count; ++p)
    {
      sum += s.weight[p] * FieldAt(g, node, a, s.offset[p]);
    }
    return sum;
  }
  // D_a (D_b f): the first difference along a of the first differences along b.
  const Stencil sa = FirstStencil(g.dims[a], node[a], g.spacing[a]);
  for (int p = 0; p < sa.count; ++p)
  {
    int shifted[3] = { node[0], node[1], node[2] };
    shifted[a] += sa.offset[p];
    sum += sa.weight[p] * Derivative(g, shifted, b);
  }
  return sum;
}

// The derived quantity at a node at least one point away from every face of a grid with 3 or
// more points along each axis (most nodes): the same central differences as the stencils,
// written out, reading only the points they need.
double InteriorDerivedAt(
  const RegularGrid& g, VoiceQuantity quantity, const double d[3], int i, int j, int k)
{
  const auto f = [&g, i, j, k](int di, int dj, int dk) { return g.value(i + di, j + dj, k + dk); };
  const double* h = g.spacing;
  if (quantity == VoiceQuantity::GradientMagnitude)
  {
    const double gx = (f(1, 0, 0) - f(-1, 0, 0)) * (0.5 / h[0]);
    const double gy = (f(0, 1, 0) - f(0, -1, 0)) * (0.5 / h[1]);
    const double gz = (f(0, 0, 1) - f(0, 0, -1)) * (0.5 / h[2]);
    return std::sqrt(gx * gx + gy * gy + gz * gz);
  }
  const double centre = f(0, 0, 0);
  const int unit[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  double sum = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      continue;
    }
    const int* ea = unit[a];
    const double haa = (f(ea[0], ea[1], ea[2]) - 2.0 * centre + f(-ea[0], -ea[1], -ea[2])) /
      (h[a] * h[a]);
    sum += d[a] * d[a] * haa;
    for (int b = a + 1; b < 3; ++b)
    {
      if (d[b] == 0.0)
      {
        continue;
      }
      const int* eb = unit[b];
      const double hab = (f(ea[0] + eb[0], ea[1] + eb[1], ea[2] + eb[2]) -
                           f(ea[0] - eb[0], ea[1] - eb[1], ea[2] - eb[2]) -
                           f(eb[0] - ea[0], eb[1] - ea[1], eb[2] - ea[2]) +
                           f(-ea[0] - eb[0], -ea[1] - eb[1], -ea[2] - eb[2])) /
        (4.0 * h[a] * h[b]);
      sum += 2.0 * d[a] * d[b] * hab;
    }
  }
  return sum;
}

// The derived quantity at one node.
double DerivedAt(const RegularGrid& g, VoiceQuantity quantity, const double d[3], int i, int j, int k)
{
  const int node[3] = { i, j, k };
  bool interior = true;
  for (int a = 0; a < 3; ++a)
  {
    interior = interior && g.dims[a] >= 3 && node[a] >= 1 && node[a] <= g.dims[a] - 2;
  }
  if (interior)
  {
    return InteriorDerivedAt(g, quantity, d, i, j, k);
  }
  if (quantity == VoiceQuantity::GradientMagnitude)
  {
    double sum = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double da = Derivative(g, node, a);
      sum += da * da;
    }
    return std::sqrt(sum);
  }
  // d.H.d, only the entries the direction needs (an axis-aligned ray reads 3 values).
  double sum = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      continue;
    }
    sum += d[a] * d[a] * SecondDerivative(g, node, a, a);
    for (int b = a + 1; b < 3; ++b)
    {
      if (d[b] != 0.0)
      {
        sum += 2.0 * d[a] * d[b] * SecondDerivative(g, node, a, b);
      }
    }
  }
  return sum;
}
} // namespace

const char* VoiceQuantityName(VoiceQuantity quantity)
{
  switch (quantity)
  {
    case VoiceQuantity::Field:
      return "Field";
    case VoiceQuantity::GradientMagnitude:
      return "GradientMagnitude";
    case VoiceQuantity::Curvature:
      return "Curvature";
    case VoiceQuantity::PointArray:
      return "PointArray";
  }
  return "unknown";
}

void NodeGradient(const RegularGrid& field, int i, int j, int k, double gradient[3])
{
  const int node[3] = { i, j, k };
  for (int a = 0; a < 3; ++a)
  {
    gradient[a] = Derivative(field, node, a);
  }
}

void NodeHessian(const RegularGrid& field, int i, int j, int k, double hessian[3][3])
{
  const int node[3] = { i, j, k };
  for (int a = 0; a < 3; ++a)
  {
    for (int b = a; b < 3; ++b)
    {
      hessian[a][b] = hessian[b][a] = SecondDerivative(field, node, a, b);
    }
  }
}

RegularGrid DerivedGrid(const RegularGrid& field, VoiceQuantity quantity, const double direction[3])
{
  if (quantity != VoiceQuantity::GradientMagnitude && quantity != VoiceQuantity::Curvature)
  {
    return field;
  }
  RegularGrid derived = field;
  const double norm = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
    direction[2] * direction[2]);
  std::array<double, 3> d = { 0.0, 0.0, 0.0 };
  for (int a = 0; a < 3; ++a)
  {
    d[a] = norm > 0.0 ? direction[a] / norm : 0.0;
  }
  // The march reads each corner of each crossed cell, and neighbouring cells share corners:
  // a small direct-mapped cache of node values (a curvature node costs up to 21 field reads).
  // The cells come in order along the ray, so the few nodes in use at a time stay cached; a
  // collision only recomputes a node (the values are a pure function of the node). Smaller
  // than a hash map's nodes and without an allocation per node.
  struct Slot
  {
    std::int64_t node = -1;
    double value = 0.0;
  };
  constexpr std::size_t Slots = 4096; // 64 KiB: heap memory that the next march reuses
  auto cache = std::make_shared<std::vector<Slot>>(Slots);
  const std::int64_t nx = field.dims[0], nxy = nx * field.dims[1];
  derived.value = [field, quantity, d, cache, nx, nxy](int i, int j, int k) {
    const std::int64_t node = i + nx * j + nxy * k;
    Slot& slot = (*cache)[static_cast<std::size_t>(node * 0x9E3779B97F4A7C15ull >> 52) % Slots];
    if (slot.node != node)
    {
      slot.value = DerivedAt(field, quantity, d.data(), i, j, k);
      slot.node = node;
    }
    return slot.value;
  };
  return derived;
}

bool ForEachCrossedCell(const RegularGrid& grid, const double q1[3], const double q2[3],
  const std::function<void(int, int, int)>& visit)
{
  double bounds[6];
  for (int a = 0; a < 3; ++a)
  {
    const double far = grid.origin[a] + (grid.dims[a] - 1) * grid.spacing[a];
    bounds[2 * a] = std::min(grid.origin[a], far);
    bounds[2 * a + 1] = std::max(grid.origin[a], far);
  }
  double t0 = 0.0, t1 = 0.0;
  if (!ClipSegmentToBox(q1, q2, bounds, t0, t1))
  {
    return false;
  }
  // Every parameter where the segment crosses a grid plane; between two of them it stays in
  // one cell, found from the midpoint.
  std::vector<double> ts = { t0, t1 };
  for (int a = 0; a < 3; ++a)
  {
    const double delta = q2[a] - q1[a];
    if (grid.dims[a] < 2 || delta == 0.0 || grid.spacing[a] == 0.0)
    {
      continue;
    }
    const double i0 = (q1[a] + t0 * delta - grid.origin[a]) / grid.spacing[a];
    const double i1 = (q1[a] + t1 * delta - grid.origin[a]) / grid.spacing[a];
    for (double n = std::ceil(std::min(i0, i1)); n <= std::floor(std::max(i0, i1)); n += 1.0)
    {
      const double t = (grid.origin[a] + n * grid.spacing[a] - q1[a]) / delta;
      if (t > t0 && t < t1)
      {
        ts.push_back(t);
      }
    }
  }
  std::sort(ts.begin(), ts.end());
  int last[3] = { -1, -1, -1 };
  for (std::size_t m = 0; m + 1 < ts.size(); ++m)
  {
    if (!(ts[m + 1] > ts[m]))
    {
      continue;
    }
    const double t = 0.5 * (ts[m] + ts[m + 1]);
    int cell[3];
    for (int a = 0; a < 3; ++a)
    {
      if (grid.dims[a] < 2 || grid.spacing[a] == 0.0)
      {
        cell[a] = 0;
        continue;
      }
      const double x = (q1[a] + t * (q2[a] - q1[a]) - grid.origin[a]) / grid.spacing[a];
      cell[a] = std::min(std::max(static_cast<int>(std::floor(x)), 0), grid.dims[a] - 2);
    }
    if (cell[0] != last[0] || cell[1] != last[1] || cell[2] != last[2])
    {
      visit(cell[0], cell[1], cell[2]);
      std::copy(cell, cell + 3, last);
    }
  }
  return true;
}

double MaxMagnitudeNearSegment(const RegularGrid& field, const double q1[3], const double q2[3])
{
  constexpr int Reach = 2; // how far the stencils read beyond a node
  double largest = 0.0;
  bool first = true;
  int previous[3] = { 0, 0, 0 };
  // Node n is in the box of cell c when c - Reach <= n <= c + 1 + Reach along every axis.
  const auto inBox = [](const int cell[3], int i, int j, int k) {
    const int n[3] = { i, j, k };
    for (int a = 0; a < 3; ++a)
    {
      if (n[a] < cell[a] - Reach || n[a] > cell[a] + 1 + Reach)
      {
        return false;
      }
    }
    return true;
  };
  ForEachCrossedCell(field, q1, q2, [&](int ci, int cj, int ck) {
    const int cell[3] = { ci, cj, ck };
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::max(0, cell[a] - Reach);
      hi[a] = std::min(field.dims[a] - 1, cell[a] + 1 + Reach);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
    {
      for (int j = lo[1]; j <= hi[1]; ++j)
      {
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
          if (!first && inBox(previous, i, j, k))
          {
            continue; // read for the previous cell: neighbouring boxes overlap
          }
          const double v = std::abs(field.value(i, j, k));
          if (std::isfinite(v))
          {
            largest = std::max(largest, v);
          }
        }
      }
    }
    std::copy(cell, cell + 3, previous);
    first = false;
  });
  return largest;
}

double DerivedRoundingBound(const RegularGrid& field, VoiceQuantity quantity,
  const double direction[3], double maxMagnitude, double valueEpsilon)
{
  const double eps = DBL_EPSILON;
  double inverse[3] = { 0.0, 0.0, 0.0 }; // 1 / h of the axes that have differences
  for (int a = 0; a < 3; ++a)
  {
    if (field.dims[a] >= 2 && field.spacing[a] != 0.0)
    {
      inverse[a] = 1.0 / std::abs(field.spacing[a]);
    }
  }
  if (quantity == VoiceQuantity::GradientMagnitude)
  {
    return (valueEpsilon + 6.0 * eps) * maxMagnitude * 4.0 * (inverse[0] + inverse[1] + inverse[2]);
  }
  if (quantity != VoiceQuantity::Curvature)
  {
    return 0.0;
  }
  const double norm = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
    direction[2] * direction[2]);
  if (!(norm > 0.0))
  {
    return 0.0;
  }
  double weights = 0.0; // sum over the Hessian entries d.H.d uses of |d_a d_b| sum |w|
  for (int a = 0; a < 3; ++a)
  {
    const double da = std::abs(direction[a]) / norm * inverse[a];
    for (int b = 0; b < 3; ++b)
    {
      const double db = std::abs(direction[b]) / norm * inverse[b];
      weights += (a == b ? 4.0 : 16.0) * da * db;
    }
  }
  return (valueEpsilon + 18.0 * eps) * maxMagnitude * weights;
}

bool NodeRangeAlongSegment(
  const RegularGrid& grid, const double q1[3], const double q2[3], double range[2])
{
  bool any = false;
  ForEachCrossedCell(grid, q1, q2, [&](int ci, int cj, int ck) {
    for (int corner = 0; corner < 8; ++corner)
    {
      // A flat axis repeats its single layer, as MarchExact reads it.
      const int i = ci + (grid.dims[0] > 1 ? (corner & 1) : 0);
      const int j = cj + (grid.dims[1] > 1 ? (corner >> 1 & 1) : 0);
      const int k = ck + (grid.dims[2] > 1 ? (corner >> 2 & 1) : 0);
      const double v = grid.value(i, j, k);
      if (std::isfinite(v))
      {
        range[0] = std::min(range[0], v);
        range[1] = std::max(range[1], v);
        any = true;
      }
    }
  });
  return any;
}

bool SampleRangeAlongRay(const std::function<double(double)>& sampleAt, double entry,
  double exit, double step, std::int64_t maxSamples, double range[2])
{
  if (!(step > 0.0) || !(exit > entry))
  {
    return false;
  }
  const double needed = std::max(1.0, std::ceil((exit - entry) / step));
  const std::int64_t samples =
    needed > static_cast<double>(maxSamples) ? maxSamples : static_cast<std::int64_t>(needed);
  bool any = false;
  for (std::int64_t k = 0; k < samples; ++k)
  {
    const double v = sampleAt(std::min(entry + (static_cast<double>(k) + 0.5) * step, exit));
    if (std::isfinite(v))
    {
      range[0] = std::min(range[0], v);
      range[1] = std::max(range[1], v);
      any = true;
    }
  }
  return any;
}

} // namespace sonicvolume
