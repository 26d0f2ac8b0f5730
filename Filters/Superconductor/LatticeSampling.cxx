// SonicVolume superconductor: the Vortex Lattice source's steps (LatticeSampling.h).
#include "LatticeSampling.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace sonicvolume
{
namespace vortex
{

bool PlanLatticeGrid(const LatticeGridRequest& request, int dims[2], double spacing[2], std::string& error)
{
  if (request.fitToUnitCells)
  {
    LatticeGeometry g;
    if (!ResolveLattice(request.type, request.b, request.customL1, request.customShift, request.stretch,
          request.shear, g, error))
    {
      return false;
    }
    if (request.unitCells[0] < 1 || request.unitCells[1] < 1 || request.pointsPerCell[0] < 2 ||
      request.pointsPerCell[1] < 2)
    {
      std::ostringstream message;
      message << "UnitCells must be at least 1 x 1 and PointsPerCell at least 2 x 2; got "
              << request.unitCells[0] << " x " << request.unitCells[1] << " and "
              << request.pointsPerCell[0] << " x " << request.pointsPerCell[1];
      error = message.str();
      return false;
    }
    const double nx = static_cast<double>(request.unitCells[0]) * request.pointsPerCell[0] + 1;
    const double ny = static_cast<double>(request.unitCells[1]) * request.pointsPerCell[1] + 1;
    if (nx * ny * std::max(1, request.layers) > MaximumLatticePoints)
    {
      std::ostringstream message;
      message << nx << " x " << ny << " x " << request.layers
              << " points is more than the limit of 64 Mi points";
      error = message.str();
      return false;
    }
    dims[0] = static_cast<int>(nx);
    dims[1] = static_cast<int>(ny);
    spacing[0] = g.d / request.pointsPerCell[0];
    spacing[1] = g.L1 / request.pointsPerCell[1];
    return true;
  }
  if (request.dimensions[0] < 2 || request.dimensions[1] < 2 || !(request.spacing[0] > 0.0) ||
    !(request.spacing[1] > 0.0) || !std::isfinite(request.spacing[0]) || !std::isfinite(request.spacing[1]))
  {
    std::ostringstream message;
    message << "Dimensions must be at least 2 x 2 and Spacing positive; got " << request.dimensions[0]
            << " x " << request.dimensions[1] << " and " << request.spacing[0] << ", "
            << request.spacing[1];
    error = message.str();
    return false;
  }
  if (static_cast<double>(request.dimensions[0]) * request.dimensions[1] * std::max(1, request.layers) >
    MaximumLatticePoints)
  {
    error = "the grid is larger than the limit of 64 Mi points";
    return false;
  }
  dims[0] = request.dimensions[0];
  dims[1] = request.dimensions[1];
  spacing[0] = request.spacing[0];
  spacing[1] = request.spacing[1];
  return true;
}

double LayerSpacingOf(double requested, const double spacing[2])
{
  return requested > 0.0 ? requested : 0.5 * (spacing[0] + spacing[1]);
}

bool RelaxesOnTorus(const LatticeParameters& params, int steps, bool periodicRequested, bool fitToUnitCells)
{
  const bool relax = steps > 0;
  return relax && periodicRequested && fitToUnitCells && params.model == LatticeModel::LowestLandauLevel;
}

bool GenerateSeed(const LatticeParameters& params, const Grid2D& grid, bool onTorus,
  GeneratedLattice& lattice, std::string& error, const Progress& progress)
{
  if (onTorus)
  {
    Grid2D t = grid;
    t.nx -= 1;
    t.ny -= 1;
    return GeneratePeriodicLattice(params, t, lattice, error, progress);
  }
  return GenerateLattice(params, grid, lattice, error, progress);
}

void SampleOnClosedGrid(GeneratedLattice& lattice, const Grid2D& grid, bool onTorus, LatticePlane& plane)
{
  std::vector<double>& jx = plane.jx;
  std::vector<double>& jy = plane.jy;
  Supercurrent(lattice.field, jx, jy);
  std::vector<Complex>& psi = plane.psi;
  if (onTorus)
  {
    const Grid2D& t = lattice.field.grid;
    psi.resize(grid.Size());
    std::vector<double> cx(grid.Size()), cy(grid.Size());
    for (int j = 0; j < grid.ny; ++j)
    {
      for (int i = 0; i < grid.nx; ++i)
      {
        const int it = i % t.nx, jt = j % t.ny;
        const std::size_t kt = t.Index(it, jt);
        Complex value = lattice.field.psi[kt];
        if (i == t.nx)
        {
          // psi(x + Lx, y) = U_wrap(y) psi(x, y): the link that wraps round in x.
          value *= lattice.field.ux[t.Index(t.nx - 1, jt)];
        }
        psi[grid.Index(i, j)] = value;
        cx[grid.Index(i, j)] = jx[kt];
        cy[grid.Index(i, j)] = jy[kt];
      }
    }
    jx.swap(cx);
    jy.swap(cy);
  }
  else
  {
    psi.swap(lattice.field.psi);
  }
}

void CropPlane(LatticePlane& plane, const Grid2D& grid, const int piece[4], Grid2D& pieceGrid)
{
  pieceGrid = grid.Window(piece[0], piece[2], piece[1] - piece[0] + 1, piece[3] - piece[2] + 1);
  if (pieceGrid.nx == grid.nx && pieceGrid.ny == grid.ny)
  {
    return;
  }
  LatticePlane cut;
  cut.psi.resize(pieceGrid.Size());
  cut.jx.resize(pieceGrid.Size());
  cut.jy.resize(pieceGrid.Size());
  for (int j = 0; j < pieceGrid.ny; ++j)
  {
    for (int i = 0; i < pieceGrid.nx; ++i)
    {
      const std::size_t from = grid.Index(i + piece[0], j + piece[2]);
      const std::size_t to = pieceGrid.Index(i, j);
      cut.psi[to] = plane.psi[from];
      cut.jx[to] = plane.jx[from];
      cut.jy[to] = plane.jy[from];
    }
  }
  plane = std::move(cut);
}

bool SamplePiece(const LatticeParameters& params, const Grid2D& grid, const int piece[4],
  GeneratedLattice& lattice, LatticePlane& plane, Grid2D& pieceGrid, std::string& error,
  const Progress& progress)
{
  const int i0 = std::max(0, piece[0] - 1), i1 = std::min(grid.nx - 1, piece[1] + 1);
  const int j0 = std::max(0, piece[2] - 1), j1 = std::min(grid.ny - 1, piece[3] + 1);
  const Grid2D halo = grid.Window(i0, j0, i1 - i0 + 1, j1 - j0 + 1);
  const bool whole = halo.nx == grid.nx && halo.ny == grid.ny;
  if (!GenerateLattice(params, grid, lattice, error, progress, whole ? nullptr : &halo))
  {
    return false;
  }
  SampleOnClosedGrid(lattice, lattice.field.grid, false, plane);
  const int inHalo[4] = { piece[0] - i0, piece[1] - i0, piece[2] - j0, piece[3] - j0 };
  CropPlane(plane, lattice.field.grid, inHalo, pieceGrid);
  return true;
}

std::size_t CountNonFinite(const std::vector<Complex>& psi)
{
  std::size_t nonFinite = 0;
  for (const Complex& v : psi)
  {
    if (!std::isfinite(std::norm(v)))
    {
      ++nonFinite;
    }
  }
  return nonFinite;
}

double FluxQuanta(const Grid2D& grid, double b)
{
  const double area = (grid.nx - 1) * grid.spacing[0] * (grid.ny - 1) * grid.spacing[1];
  return b * area / (2.0 * 3.14159265358979323846);
}

const char* ModelName(LatticeModel model, CoreProfile profile)
{
  return model == LatticeModel::LowField ? (profile == CoreProfile::Clem ? "LowField/Clem" : "LowField/Pade")
                                         : "LowestLandauLevel";
}

} // namespace vortex
} // namespace sonicvolume
