// SonicVolume superconductor: Vortex Detection on one plane (VortexPlaneDetection.h).
#include "VortexPlaneDetection.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace sonicvolume
{
namespace vortex
{

Gauge RecordedGauge(double type, double b, double x0, double y0)
{
  Gauge gauge;
  const int t = static_cast<int>(type);
  gauge.type = static_cast<GaugeType>(t == 1 || t == 2 ? t : 0);
  gauge.b = b;
  gauge.x0 = x0;
  gauge.y0 = y0;
  return gauge;
}

std::vector<double> SquaredDensity(const OrderParameterPlane& plane)
{
  std::vector<double> psi2(plane.grid.Size());
  for (std::size_t k = 0; k < psi2.size(); ++k)
  {
    const double v = plane.density[k];
    psi2[k] = plane.densityIsSquared ? v : v * v;
  }
  return psi2;
}

void ComplexFieldOf(OrderParameterPlane& plane, ComplexField& field)
{
  field.grid = plane.grid;
  field.ux.clear();
  field.uy.clear();
  field.periodic = false;
  if (!plane.psi.empty())
  {
    field.psi.swap(plane.psi);
    plane.psi.clear();
  }
  else
  {
    field.psi.resize(plane.grid.Size());
    for (std::size_t k = 0; k < field.psi.size(); ++k)
    {
      const double v = plane.density[k];
      const double amplitude = plane.densityIsSquared ? std::sqrt(std::max(0.0, v)) : v;
      field.psi[k] = std::polar(amplitude, plane.phase[k]);
    }
  }
  for (Complex& value : field.psi)
  {
    if (!std::isfinite(value.real()) || !std::isfinite(value.imag()))
    {
      value = Complex(0.0, 0.0);
    }
  }
}

bool DetectInPlane(OrderParameterPlane& plane, const Gauge& gauge, double minimaThreshold,
  PlaneDetection& result, std::string& error, const Progress& progress)
{
  result = PlaneDetection();
  result.fromMinima = !plane.HasPhase();
  if (result.fromMinima)
  {
    if (plane.density.size() != plane.grid.Size())
    {
      error = "the density has " + std::to_string(plane.density.size()) + " values for a grid of " +
        std::to_string(plane.grid.Size());
      return false;
    }
    const std::vector<double> psi2 = SquaredDensity(plane);
    return DetectMinima(plane.grid, psi2, minimaThreshold, result.vortices, result.report, error);
  }
  if (plane.psi.empty() &&
    (plane.density.size() != plane.grid.Size() || plane.phase.size() != plane.grid.Size()))
  {
    error = "the density and the phase need " + std::to_string(plane.grid.Size()) + " values each";
    return false;
  }
  ComplexField field;
  ComplexFieldOf(plane, field);
  SetLinksFromGauge(field, gauge);
  return DetectVortices(field, result.vortices, result.report, error, progress);
}

std::vector<Bond> UniqueBonds(const std::vector<std::vector<int>>& polygons)
{
  std::set<std::pair<int, int>> edges;
  for (const std::vector<int>& ids : polygons)
  {
    const std::size_t n = ids.size();
    for (std::size_t e = 0; e < n; ++e)
    {
      int a = ids[e], b = ids[(e + 1) % n];
      if (a > b)
      {
        std::swap(a, b);
      }
      if (a != b)
      {
        edges.insert({ a, b });
      }
    }
  }
  std::vector<Bond> bonds;
  bonds.reserve(edges.size());
  for (const auto& e : edges)
  {
    bonds.push_back(Bond{ e.first, e.second });
  }
  return bonds;
}

void GridBounds(const Grid2D& grid, double bounds[4])
{
  bounds[0] = grid.X(0);
  bounds[1] = grid.X(grid.nx - 1);
  bounds[2] = grid.Y(0);
  bounds[3] = grid.Y(grid.ny - 1);
}

void RegionsOfInterest(const Grid2D& grid, const std::vector<DetectedVortex>& vortices,
  double radius, std::vector<unsigned char>& roi, std::vector<int>& vortexId)
{
  const int nx = grid.nx, ny = grid.ny;
  roi.assign(grid.Size(), 0);
  vortexId.assign(grid.Size(), -1);
  std::vector<double> best(grid.Size(), 1e300);
  if (radius > 0.0)
  {
    for (std::size_t v = 0; v < vortices.size(); ++v)
    {
      const int i0 = std::max(0, static_cast<int>(std::floor((vortices[v].x - radius - grid.origin[0]) / grid.spacing[0])));
      const int i1 = std::min(nx - 1, static_cast<int>(std::ceil((vortices[v].x + radius - grid.origin[0]) / grid.spacing[0])));
      const int j0 = std::max(0, static_cast<int>(std::floor((vortices[v].y - radius - grid.origin[1]) / grid.spacing[1])));
      const int j1 = std::min(ny - 1, static_cast<int>(std::ceil((vortices[v].y + radius - grid.origin[1]) / grid.spacing[1])));
      for (int j = j0; j <= j1; ++j)
      {
        for (int i = i0; i <= i1; ++i)
        {
          const double dx = grid.X(i) - vortices[v].x, dy = grid.Y(j) - vortices[v].y;
          const double r2 = dx * dx + dy * dy;
          const std::size_t k = grid.Index(i, j);
          if (r2 <= radius * radius && r2 < best[k])
          {
            best[k] = r2;
            roi[k] = 1;
            vortexId[k] = static_cast<int>(v);
          }
        }
      }
    }
  }
}

std::vector<double> BondLengths(const std::vector<DetectedVortex>& vortices, const std::vector<Bond>& bonds)
{
  std::vector<double> lengths;
  lengths.reserve(bonds.size());
  for (const Bond& b : bonds)
  {
    lengths.push_back(std::hypot(vortices[b.b].x - vortices[b.a].x, vortices[b.b].y - vortices[b.a].y));
  }
  return lengths;
}

void MeasureDetectedLattice(const Grid2D& grid, const std::vector<DetectedVortex>& vortices,
  const std::vector<Bond>& bonds, const LatticeMeasureSettings& settings, MeasuredLattice& result)
{
  double bounds[4];
  GridBounds(grid, bounds);
  result.analysis = AnalyseLattice(vortices, bonds, bounds, settings.boundaryMargin);
  const double radius = settings.roiRadius * result.analysis.medianNearestDistance;
  RegionsOfInterest(grid, vortices, radius, result.roi, result.roiVortex);
  result.pairs = SuggestRayPairs(vortices, result.analysis, bounds, settings.guidance);
  result.bondLengths = BondLengths(vortices, bonds);
}

} // namespace vortex
} // namespace sonicvolume
