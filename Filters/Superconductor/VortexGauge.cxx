// SonicVolume superconductor: gauges and link variables (Gauge::LinkX, LinkY,
// SetLinksFromGauge, the periodic Landau links of a torus, GaugeTransform) and the
// gauge-covariant supercurrent; see VortexLattice.h.
#include "VortexLattice.h"
#include "VortexLatticeDetail.h"

#include <algorithm>
#include <cmath>

namespace sonicvolume
{
namespace vortex
{

namespace
{
using lattice_detail::Num;
using lattice_detail::TwoPi;
} // namespace

double Gauge::LinkX(double x, double y, double hx) const
{
  (void)x;
  switch (this->type)
  {
    case GaugeType::Symmetric:
      // A_x = -(b/2)(y - y0): -int A_x dx = (b/2)(y - y0) hx
      return 0.5 * this->b * (y - this->y0) * hx;
    case GaugeType::Landau:
    case GaugeType::None:
      break;
  }
  return 0.0;
}

double Gauge::LinkY(double x, double y, double hy) const
{
  (void)y;
  switch (this->type)
  {
    case GaugeType::Landau:
      return -this->b * (x - this->x0) * hy;
    case GaugeType::Symmetric:
      return -0.5 * this->b * (x - this->x0) * hy;
    case GaugeType::None:
      break;
  }
  return 0.0;
}

void SetLinksFromGauge(ComplexField& field, const Gauge& gauge)
{
  const Grid2D& g = field.grid;
  field.periodic = false;
  if (gauge.type == GaugeType::None || gauge.b == 0.0)
  {
    field.ux.clear();
    field.uy.clear();
    return;
  }
  field.ux.assign(g.Size(), Complex(1.0, 0.0));
  field.uy.assign(g.Size(), Complex(1.0, 0.0));
  for (int j = 0; j < g.ny; ++j)
  {
    for (int i = 0; i < g.nx; ++i)
    {
      const std::size_t k = g.Index(i, j);
      field.ux[k] = std::polar(1.0, gauge.LinkX(g.X(i), g.Y(j), g.spacing[0]));
      field.uy[k] = std::polar(1.0, gauge.LinkY(g.X(i), g.Y(j), g.spacing[1]));
    }
  }
}

void Supercurrent(const ComplexField& field, std::vector<double>& jx, std::vector<double>& jy)
{
  const Grid2D& g = field.grid;
  jx.assign(g.Size(), 0.0);
  jy.assign(g.Size(), 0.0);
  if (g.nx < 2 || g.ny < 2)
  {
    return;
  }
  const double hx = g.spacing[0], hy = g.spacing[1];
  for (int j = 0; j < g.ny; ++j)
  {
    for (int i = 0; i < g.nx; ++i)
    {
      const std::size_t k = g.Index(i, j);
      const Complex c = std::conj(field.psi[k]);
      // x: forward and backward transported neighbours.
      const bool hasRight = field.periodic || i + 1 < g.nx;
      const bool hasLeft = field.periodic || i > 0;
      const int ir = (i + 1) % g.nx, il = (i + g.nx - 1) % g.nx;
      const Complex right = hasRight ? field.UX(k) * field.psi[g.Index(ir, j)] : field.psi[k];
      const Complex left = hasLeft ? std::conj(field.UX(g.Index(il, j))) * field.psi[g.Index(il, j)] : field.psi[k];
      const double wx = (hasRight && hasLeft) ? 2.0 * hx : hx;
      jx[k] = std::imag(c * (right - left)) / wx;
      const bool hasUp = field.periodic || j + 1 < g.ny;
      const bool hasDown = field.periodic || j > 0;
      const int ju = (j + 1) % g.ny, jd = (j + g.ny - 1) % g.ny;
      const Complex up = hasUp ? field.UY(k) * field.psi[g.Index(i, ju)] : field.psi[k];
      const Complex down = hasDown ? std::conj(field.UY(g.Index(i, jd))) * field.psi[g.Index(i, jd)] : field.psi[k];
      const double wy = (hasUp && hasDown) ? 2.0 * hy : hy;
      jy[k] = std::imag(c * (up - down)) / wy;
    }
  }
}

bool MakePeriodicLandauLinks(ComplexField& field, double b, double x0, double wrapPhase,
  std::string& error)
{
  const Grid2D& g = field.grid;
  const double Lx = g.nx * g.spacing[0], Ly = g.ny * g.spacing[1];
  const double flux = b * Lx * Ly / TwoPi;
  if (!(std::fabs(flux - std::round(flux)) < 1e-6 * std::max(1.0, flux)) || !std::isfinite(flux))
  {
    error = "magnetic periodic boundaries need a whole number of flux quanta b Lx Ly / 2 pi in "
            "the box; got " + Num(flux);
    return false;
  }
  field.ux.assign(g.Size(), Complex(1.0, 0.0));
  field.uy.assign(g.Size(), Complex(1.0, 0.0));
  for (int j = 0; j < g.ny; ++j)
  {
    for (int i = 0; i < g.nx; ++i)
    {
      const std::size_t k = g.Index(i, j);
      field.uy[k] = std::polar(1.0, -b * (g.X(i) - x0) * g.spacing[1]);
    }
    // The twist: psi(x + Lx, y) = exp(i (b Lx y + w)) psi(x, y).
    field.ux[g.Index(g.nx - 1, j)] = std::polar(1.0, b * Lx * (j * g.spacing[1]) + wrapPhase);
  }
  field.periodic = true;
  return true;
}

void GaugeTransform(ComplexField& field, const std::vector<double>& chi)
{
  const Grid2D& g = field.grid;
  if (field.ux.empty())
  {
    field.ux.assign(g.Size(), Complex(1.0, 0.0));
  }
  if (field.uy.empty())
  {
    field.uy.assign(g.Size(), Complex(1.0, 0.0));
  }
  for (int j = 0; j < g.ny; ++j)
  {
    for (int i = 0; i < g.nx; ++i)
    {
      const std::size_t k = g.Index(i, j);
      const int ir = (i + 1) % g.nx, ju = (j + 1) % g.ny;
      if (field.periodic || i + 1 < g.nx)
      {
        field.ux[k] *= std::polar(1.0, chi[k] - chi[g.Index(ir, j)]);
      }
      if (field.periodic || j + 1 < g.ny)
      {
        field.uy[k] *= std::polar(1.0, chi[k] - chi[g.Index(i, ju)]);
      }
    }
  }
  for (std::size_t k = 0; k < g.Size(); ++k)
  {
    field.psi[k] *= std::polar(1.0, chi[k]);
  }
}

} // namespace vortex
} // namespace sonicvolume
