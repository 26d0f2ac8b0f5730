// SonicVolume superconductor: the TDGL relaxation (TDGLStep, RelaxTDGL) and the field
// averages it reports (FieldAverages); see VortexLattice.h.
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
} // namespace

double TDGLStep(ComplexField& field, double dt, std::vector<Complex>& scratch)
{
  const Grid2D& g = field.grid;
  const double ix2 = 1.0 / (g.spacing[0] * g.spacing[0]);
  const double iy2 = 1.0 / (g.spacing[1] * g.spacing[1]);
  scratch.resize(g.Size());
  const std::vector<Complex>& psi = field.psi;
  double maxChange = 0.0;
  for (int j = 0; j < g.ny; ++j)
  {
    const bool up = field.periodic || j + 1 < g.ny;
    const bool down = field.periodic || j > 0;
    const int ju = (j + 1) % g.ny, jd = (j + g.ny - 1) % g.ny;
    for (int i = 0; i < g.nx; ++i)
    {
      const std::size_t k = g.Index(i, j);
      const Complex p = psi[k];
      Complex lap(0.0, 0.0);
      if (field.periodic || i + 1 < g.nx)
      {
        lap += (field.UX(k) * psi[g.Index((i + 1) % g.nx, j)] - p) * ix2;
      }
      if (field.periodic || i > 0)
      {
        const std::size_t kl = g.Index((i + g.nx - 1) % g.nx, j);
        lap += (std::conj(field.UX(kl)) * psi[kl] - p) * ix2;
      }
      if (up)
      {
        lap += (field.UY(k) * psi[g.Index(i, ju)] - p) * iy2;
      }
      if (down)
      {
        const std::size_t kd = g.Index(i, jd);
        lap += (std::conj(field.UY(kd)) * psi[kd] - p) * iy2;
      }
      const Complex rate = lap + (1.0 - std::norm(p)) * p;
      maxChange = std::max(maxChange, std::abs(rate));
      scratch[k] = p + dt * rate;
    }
  }
  field.psi.swap(scratch);
  return maxChange;
}

bool RelaxTDGL(ComplexField& field, const TDGLParameters& params, TDGLReport& report,
  std::string& error, const Progress& progress)
{
  report = TDGLReport{};
  const Grid2D& g = field.grid;
  if (g.nx < 2 || g.ny < 2 || field.psi.size() != g.Size())
  {
    error = "the TDGL relaxation needs psi on a grid of at least 2 x 2 points";
    return false;
  }
  if (params.steps < 0)
  {
    error = "the number of TDGL steps must not be negative, got " + std::to_string(params.steps);
    return false;
  }
  if (!std::isfinite(params.dt) || params.dt < 0.0)
  {
    error = "the TDGL time step must be positive (or 0 for the default), got " + Num(params.dt);
    return false;
  }
  report.dtLimit = 1.0 / (2.0 / (g.spacing[0] * g.spacing[0]) + 2.0 / (g.spacing[1] * g.spacing[1]));
  report.dt = params.dt == 0.0 ? 0.9 * report.dtLimit : params.dt;
  if (report.dt > report.dtLimit)
  {
    report.dt = report.dtLimit;
    report.clamped = true;
  }
  std::vector<Complex> scratch;
  for (int step = 0; step < params.steps; ++step)
  {
    report.lastChange = TDGLStep(field, report.dt, scratch);
    ++report.stepsDone;
    if (!std::isfinite(report.lastChange))
    {
      error = "the TDGL relaxation diverged at step " + std::to_string(step);
      return false;
    }
    if (progress && (step & 15) == 0 && !progress(static_cast<double>(step) / params.steps))
    {
      report.aborted = true;
      break;
    }
  }
  double m4 = 0.0, mx = 0.0;
  FieldAverages(field, false, report.meanPsi2, m4, mx);
  return true;
}

void FieldAverages(const ComplexField& field, bool periodicAverage, double& mean2, double& mean4,
  double& max2)
{
  const Grid2D& g = field.grid;
  const int nx = periodicAverage ? g.nx - 1 : g.nx;
  const int ny = periodicAverage ? g.ny - 1 : g.ny;
  double s2 = 0.0, s4 = 0.0;
  max2 = 0.0;
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const double f = std::norm(field.psi[g.Index(i, j)]);
      s2 += f;
      s4 += f * f;
      max2 = std::max(max2, f);
    }
  }
  const double n = static_cast<double>(nx) * ny;
  mean2 = n > 0 ? s2 / n : 0.0;
  mean4 = n > 0 ? s4 / n : 0.0;
}

} // namespace vortex
} // namespace sonicvolume
