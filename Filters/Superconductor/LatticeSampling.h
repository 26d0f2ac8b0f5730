// SonicVolume superconductor: the Vortex Lattice source's steps between its properties and its
// outputs, on a closed grid (the last row and column repeat the first period when the grid
// spans whole unit cells).
//
//  - PlanLatticeGrid: the 2D grid of the settings: whole unit cells (d x L1 each, PointsPerCell
//    intervals per side, plus the closing row and column) or given dimensions and spacing,
//    within the limit of 64 Mi points (with the layers).
//  - RelaxesOnTorus / GenerateSeed: the seed field on the closed grid, or on the torus without
//    its closing row and column when the TDGL relaxation uses magnetic periodic boundaries.
//  - SampleOnClosedGrid: psi and the supercurrent on the closed grid; from a torus the closing
//    column carries the twist of the wrapping link, psi(x + Lx, y) = U_wrap(y) psi(x, y).
//  - FluxQuanta, LayerSpacingOf, CountNonFinite, ModelName: the numbers the outputs record.
// Plain C++17, no VTK.
#ifndef SonicVolume_LatticeSampling_h
#define SonicVolume_LatticeSampling_h

#include "VortexLattice.h"

#include <cstddef>
#include <string>
#include <vector>

namespace sonicvolume
{
namespace vortex
{

/// The most points (x, y and layers) a lattice grid may have: 64 Mi.
constexpr double MaximumLatticePoints = 64.0 * 1024 * 1024;

struct LatticeGridRequest
{
  bool fitToUnitCells = true;
  // fitToUnitCells: the lattice (ResolveLattice) and the cells
  LatticeType type = LatticeType::Triangular;
  double b = 0.5;
  double customL1 = 0.0;
  double customShift = 0.0;
  double stretch = 1.0;
  double shear = 0.0;
  int unitCells[2] = { 6, 6 };
  int pointsPerCell[2] = { 24, 24 };
  // otherwise
  int dimensions[2] = { 128, 128 };
  double spacing[2] = { 0.2, 0.2 };
  int layers = 1; // counted as max(1, layers) against the limit
};

/// The grid's points per side and spacing (see the file comment). False with a message (without
/// the "Vortex Lattice: " prefix) for an invalid lattice, too few cells or points per cell, too
/// few dimensions, a non-positive spacing, or more than MaximumLatticePoints points.
bool PlanLatticeGrid(const LatticeGridRequest& request, int dims[2], double spacing[2], std::string& error);

/// The spacing of the layers: `requested` when positive, else the mean in-plane spacing.
double LayerSpacingOf(double requested, const double spacing[2]);

/// True when a relaxation of `steps` steps runs on the torus: periodic boundaries asked for,
/// the grid spans whole unit cells, and the model is the LLL.
bool RelaxesOnTorus(const LatticeParameters& params, int steps, bool periodicRequested, bool fitToUnitCells);

/// The seed: GenerateLattice on `grid`, or with `onTorus` GeneratePeriodicLattice on `grid`
/// without its closing row and column.
bool GenerateSeed(const LatticeParameters& params, const Grid2D& grid, bool onTorus,
  GeneratedLattice& lattice, std::string& error, const Progress& progress = nullptr);

/// psi and the supercurrent (jx, jy) on the closed grid, grid.Size() values each.
struct LatticePlane
{
  std::vector<Complex> psi;
  std::vector<double> jx;
  std::vector<double> jy;
};

/// The supercurrent of lattice.field and both on `grid` (see the file comment). Without
/// `onTorus` the field's psi is moved into the plane.
void SampleOnClosedGrid(GeneratedLattice& lattice, const Grid2D& grid, bool onTorus, LatticePlane& plane);

/// A piece of the closed grid without relaxation (a distributed source's piece, no global
/// solve): the points [piece[0], piece[1]] x [piece[2], piece[3]] of `grid` (inclusive), with
/// exactly the values SampleOnClosedGrid gives there for the whole grid. psi is generated on
/// the piece and one more point around it inside the grid (the supercurrent's centred
/// differences need its neighbours), then cut to the piece; `pieceGrid` is the piece (a
/// Window of `grid`). The lattice's truth and record are the whole grid's.
bool SamplePiece(const LatticeParameters& params, const Grid2D& grid, const int piece[4],
  GeneratedLattice& lattice, LatticePlane& plane, Grid2D& pieceGrid, std::string& error,
  const Progress& progress = nullptr);

/// The piece [piece[0], piece[1]] x [piece[2], piece[3]] of a plane on `grid` (a relaxed plane,
/// made whole because the relaxation couples every point); `pieceGrid` is that Window.
void CropPlane(LatticePlane& plane, const Grid2D& grid, const int piece[4], Grid2D& pieceGrid);

/// Values whose |psi|^2 is not finite.
std::size_t CountNonFinite(const std::vector<Complex>& psi);

/// Flux quanta through the grid's area: b (nx - 1) hx (ny - 1) hy / 2 pi.
double FluxQuanta(const Grid2D& grid, double b);

/// "LowestLandauLevel", "LowField/Pade" or "LowField/Clem".
const char* ModelName(LatticeModel model, CoreProfile profile);

} // namespace vortex
} // namespace sonicvolume

#endif
