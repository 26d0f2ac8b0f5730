// SonicVolume superconductor: model fields of a type-II superconductor's vortex lattice with known
// answers (paper section 4, the notes in ../shared/notes/vortex-models.md).
//
// Units: lengths in the coherence length xi, b = B / B_c2, one flux quantum = 2 pi, so a
// lattice cell holds one vortex when its area is 2 pi / b. The order parameter psi is complex;
// the gauge in which its phase is given is recorded (Gauge) so that every gauge-covariant
// quantity (link phases, supercurrent, winding numbers) can be formed from it.
//
// Models
//  - LowestLandauLevel (near B_c2): the Abrikosov solution for any lattice (L1, s), Landau
//    gauge A = (0, b X):
//        psi(X, Y) = sum_n C_n exp(i q n Y) exp(-b (X - n q / b)^2 / 2),
//        C_n = exp(i pi n^2 s / L1), q = 2 pi / L1,
//    zeros (the vortices) at X = (n + 1/2) d, Y = (m + 1/2) L1 - (n + 1/2) s, d = 2 pi/(b L1).
//    The lattice vectors are (0, L1) and (d, -s). Normalised so that
//    <|psi|^2> = (1 - b) / ((1 - 1/(2 kappa^2)) beta_A).
//  - LowField: a product of single-vortex core profiles f(r) e^{i phi} (Pade or Clem) over the
//    same lattice positions; |psi| -> 1 between the cores.
// Symmetry breaks with known truth: global shear and area-preserving stretch of the lattice
// (both models, exact: they give another (L1, s)), one vortex displaced by delta, random
// displacements sigma (seeded, reproducible), elliptical cores (LowField). A displaced zero of
// the LLL solution is moved exactly by the factor (z - z') / (z - z_k), z = x + i y, which keeps
// every other zero where it was; the factor is tapered to 1 (raised to a raised-cosine power
// of the distance) between R1 = max(a, 2|delta|) and R2 = 2 R1 from the vortex, so the defect
// is local, as in a screened lattice, rather than a 1/r change of |psi| everywhere.
//
// Relaxation: RelaxTDGL integrates dpsi/dt = D^2 psi + (1 - |psi|^2) psi (kappa -> infinity,
// fixed A) with link variables U_ij = exp(-i int_i^j A.dl) and explicit Euler, dt <= h^2/4
// (stability of the discrete Laplacian; a larger step is clamped with a warning).
// Plain C++17, no VTK.
#ifndef SonicVolume_VortexLattice_h
#define SonicVolume_VortexLattice_h

#include <complex>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sonicvolume
{
namespace vortex
{

using Complex = std::complex<double>;

/// Called now and then with the fraction done; return false to abort.
using Progress = std::function<bool(double)>;

/// A regular 2D grid: point (i, j) at origin + ((offset_x + i) hx, (offset_y + j) hy), x
/// fastest. A non-zero offset makes it a window of a larger grid (the same origin and spacing):
/// its points lie exactly where the larger grid's do (a piece of a distributed source).
struct Grid2D
{
  int nx = 0;
  int ny = 0;
  double origin[2] = { 0.0, 0.0 };
  double spacing[2] = { 1.0, 1.0 };
  int offset[2] = { 0, 0 };

  double X(int i) const { return this->origin[0] + (this->offset[0] + i) * this->spacing[0]; }
  double Y(int j) const { return this->origin[1] + (this->offset[1] + j) * this->spacing[1]; }
  /// The window [i0, i0 + nx) x [j0, j0 + ny) of this grid's points.
  Grid2D Window(int i0, int j0, int wnx, int wny) const
  {
    Grid2D w = *this;
    w.nx = wnx;
    w.ny = wny;
    w.offset[0] = this->offset[0] + i0;
    w.offset[1] = this->offset[1] + j0;
    return w;
  }
  std::size_t Index(int i, int j) const
  {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(this->nx) + static_cast<std::size_t>(i);
  }
  std::size_t Size() const { return static_cast<std::size_t>(this->nx) * static_cast<std::size_t>(this->ny); }
};

/// The vector potential the phase of psi refers to (uniform field b along z).
enum class GaugeType : int
{
  None = 0,     // A = 0: plain phase differences (e.g. a field from elsewhere)
  Landau = 1,   // A = (0, b (x - x0))
  Symmetric = 2 // A = (b/2) (-(y - y0), x - x0)
};

struct Gauge
{
  GaugeType type = GaugeType::None;
  double b = 0.0;
  double x0 = 0.0;
  double y0 = 0.0;
  /// Phase theta of the link variable U = exp(i theta) = exp(-i int A.dl) from (x, y) to
  /// (x + hx, y), and from (x, y) to (x, y + hy). Exact for these gauges (A_x does not depend
  /// on x, A_y not on y).
  double LinkX(double x, double y, double hx) const;
  double LinkY(double x, double y, double hy) const;
};

/// psi on a grid with its link variables. ux[Index(i, j)] links (i, j) -> (i + 1, j) and
/// uy[Index(i, j)] links (i, j) -> (i, j + 1); empty vectors mean U = 1. With `periodic`,
/// the links of the last column and row wrap around to column / row 0 (magnetic periodic
/// boundaries); otherwise they are unused.
struct ComplexField
{
  Grid2D grid;
  std::vector<Complex> psi;
  std::vector<Complex> ux;
  std::vector<Complex> uy;
  bool periodic = false;

  Complex UX(std::size_t index) const { return this->ux.empty() ? Complex(1.0, 0.0) : this->ux[index]; }
  Complex UY(std::size_t index) const { return this->uy.empty() ? Complex(1.0, 0.0) : this->uy[index]; }
};

/// Fills field.ux / field.uy from a gauge (non-periodic links; see MakePeriodicLandauLinks).
void SetLinksFromGauge(ComplexField& field, const Gauge& gauge);

enum class LatticeModel : int
{
  LowestLandauLevel = 0,
  LowField = 1
};

enum class LatticeType : int
{
  Triangular = 0, // L1 = sqrt(4 pi / (sqrt(3) b)), s = L1 / 2
  Square = 1,     // L1 = sqrt(2 pi / b), s = 0
  Custom = 2      // L1 and s given
};

enum class CoreProfile : int
{
  Pade = 0, // f^2 = r^2 (a1 + a2 r^2) / (1 + b1 r^2 + a2 r^4), a1 = 11/32, a2 = 11/384, b1 = 1/3
            // (since a1 > b1 it overshoots 1 beyond r = 9.8, by at most 4.5e-4 in f near r = 14)
  Clem = 1  // f = r / sqrt(r^2 + xi_v^2)
};

/// Lattice vectors (0, L1) and (d, -s); cell area L1 d = 2 pi / b (one flux quantum).
struct LatticeGeometry
{
  double L1 = 0.0;
  double s = 0.0;
  double d = 0.0;
  double b = 0.0;
  /// Nearest-neighbour distance (the shortest lattice vector).
  double NearestNeighbourDistance() const;
  double CellArea() const { return this->L1 * this->d; }
};

/// The geometry of a lattice type at field b, then the area-preserving stretch lambda
/// (x -> x / lambda, y -> lambda y) and the simple shear gamma (y -> y + gamma x):
/// L1' = lambda L1, d' = d / lambda, s' = lambda s - gamma d / lambda. False with a message for
/// non-finite or non-positive b, L1 or lambda, or a lattice so flat that d or L1 is below
/// 1e-6 of the other.
bool ResolveLattice(LatticeType type, double b, double customL1, double customS, double stretch,
  double shear, LatticeGeometry& geometry, std::string& error);

/// Single-vortex amplitude f(r) of a core profile (r in xi).
double CoreAmplitude(CoreProfile profile, double r, double clemXiV = 1.4142135623730951);

struct LatticeParameters
{
  LatticeModel model = LatticeModel::LowestLandauLevel;
  LatticeType type = LatticeType::Triangular;
  double b = 0.5;
  double customL1 = 0.0; // Custom type: the lattice vector (0, L1)
  double customS = 0.0;  // Custom type: the shift s of the second vector (d, -s)
  double stretch = 1.0;  // area-preserving stretch lambda
  double shear = 0.0;    // simple shear gamma: y -> y + gamma x
  double kappa = 0.0;    // GL parameter for the LLL amplitude; 0 means kappa -> infinity
  /// Vortex (n, m) sits at anchor + ((n + 1/2) d, (m + 1/2) L1 - (n + 1/2) s).
  double anchor[2] = { 0.0, 0.0 };

  // LowField
  CoreProfile profile = CoreProfile::Pade;
  double clemXiV = 1.4142135623730951; // Clem's variational core size (sqrt 2 for kappa -> inf)
  double coreEllipticity = 1.0;        // long / short axis of each core (area preserved)
  double coreAngle = 0.0;              // direction of the long axis, radians from x
  double cutoff = 1.5;                 // cores counted within cutoff lattice constants (smooth taper)

  // Symmetry breaks
  double displacement[2] = { 0.0, 0.0 }; // delta of one vortex (none when zero)
  bool displaceNearPoint = false;        // false: the vortex nearest the grid's centre
  double displacedPoint[2] = { 0.0, 0.0 }; // true: the (undisplaced) vortex nearest this point
  double randomSigma = 0.0;              // rms displacement per axis of every vortex
  std::uint64_t seed = 1;
};

/// One vortex of the ground truth.
struct TrueVortex
{
  double x = 0.0;
  double y = 0.0;
  int winding = 1;
  int n = 0; // lattice indices of the undisplaced position
  int m = 0;
  double dx = 0.0; // displacement from the lattice position
  double dy = 0.0;
};

struct GeneratedLattice
{
  ComplexField field; // psi with the links of `gauge`
  Gauge gauge;
  LatticeGeometry geometry;
  std::vector<TrueVortex> truth; // the vortices inside the grid's bounds
  double betaA = 0.0;            // <|psi|^4> / <|psi|^2>^2 of the undistorted lattice (LLL)
  double meanPsi2 = 0.0;         // the target <|psi|^2> of the undistorted lattice (LLL)
  std::vector<std::string> warnings;
};

/// Abrikosov ratio beta_A and max|psi|^2 / <|psi|^2> of the LLL lattice (L1, s) at field b,
/// averaged over one unit cell by the periodic trapezoid rule in lattice coordinates (samples
/// per side; exponentially convergent). Independent of any grid.
void LLLCellAverages(const LatticeGeometry& geometry, int samples, double& betaA, double& peakRatio,
  double& meanPsi2Raw);

/// Evaluates the raw LLL sum psi(X, Y) in the Landau gauge A = (0, b X), lattice anchor at 0.
Complex LLLValue(const LatticeGeometry& geometry, double X, double Y);

/// Generates the field on `grid`. False with a message for invalid parameters (degenerate
/// lattice, b outside (0, 1) for the LLL, kappa <= 1/sqrt(2), an empty grid...). Warnings
/// (e.g. a grid too coarse for the cores) go to result.warnings.
/// With `window` (a Window of `grid`) psi is evaluated on the window's points only: every
/// choice that depends on the grid (the gauge, the vortices and the displaced one, the truth)
/// is the whole grid's, and every point's value is computed as for the whole grid, so the
/// window holds exactly the whole grid's values there (result.field.grid is the window).
bool GenerateLattice(const LatticeParameters& params, const Grid2D& grid, GeneratedLattice& result,
  std::string& error, const Progress& progress = nullptr, const Grid2D* window = nullptr);

/// Supercurrent J = Im(conj(psi) D psi), D = grad - i A, by gauge-covariant central
/// differences (one-sided at open edges). jx, jy get grid.Size() values.
void Supercurrent(const ComplexField& field, std::vector<double>& jx, std::vector<double>& jy);

/// Magnetic periodic links on a grid of nx x ny points spanning Lx = nx hx by Ly = ny hy in the
/// Landau gauge A = (0, b (x - x0)): b Lx Ly / 2 pi must be a whole number (the flux count),
/// else false with a message. The links wrapping around in x carry the twist
/// psi(x + Lx, y) = exp(i (b Lx (y - y_origin) + wrapPhase)) psi(x, y); wrapPhase is a flat
/// connection (it changes no plaquette flux) chosen to match a seed. Sets field.periodic.
bool MakePeriodicLandauLinks(ComplexField& field, double b, double x0, double wrapPhase,
  std::string& error);

/// The LLL lattice on a torus: `torus` is nx x ny points without a repeated closing column or
/// row, spanning Lx = nx hx by Ly = ny hy, which must hold a whole number of flux quanta. The
/// field gets magnetic periodic links (the twist measured from the seed); the truth holds
/// the vortices in [x0, x0 + Lx) x [y0, y0 + Ly). A lattice that does not fit the box (its
/// |psi| is not periodic on it) gives a warning: the seed then has a seam.
bool GeneratePeriodicLattice(const LatticeParameters& params, const Grid2D& torus,
  GeneratedLattice& result, std::string& error, const Progress& progress = nullptr);

/// Gauge transform psi_i -> psi_i e^{i chi_i}, U_ij -> U_ij e^{i (chi_i - chi_j)}.
void GaugeTransform(ComplexField& field, const std::vector<double>& chi);

struct TDGLParameters
{
  int steps = 1000;
  double dt = 0.0; // 0: 0.9 of the stability limit
};

struct TDGLReport
{
  double dt = 0.0;         // the step used
  double dtLimit = 0.0;    // 1 / (2/hx^2 + 2/hy^2), = h^2/4 for a square grid
  bool clamped = false;    // the requested step exceeded the limit
  int stepsDone = 0;
  double meanPsi2 = 0.0;   // <|psi|^2> after the last step
  double lastChange = 0.0; // max |dpsi/dt| of the last step
  bool aborted = false;
};

/// One explicit Euler step of dpsi/dt = D^2 psi + (1 - |psi|^2) psi. Open edges use the
/// natural boundary n.D psi = 0 (the missing links are dropped). `scratch` is reused storage.
/// Returns max |dpsi/dt|.
double TDGLStep(ComplexField& field, double dt, std::vector<Complex>& scratch);

/// Relaxes field.psi. False with a message for a non-positive or non-finite step count or dt.
bool RelaxTDGL(ComplexField& field, const TDGLParameters& params, TDGLReport& report,
  std::string& error, const Progress& progress = nullptr);

/// sum over the field of |psi|^2 / N, and of |psi|^4 / N (for beta_A). With `periodicAverage`
/// the last column and row are left out (the grid then spans whole periods).
void FieldAverages(const ComplexField& field, bool periodicAverage, double& mean2, double& mean4,
  double& max2);

} // namespace vortex
} // namespace sonicvolume

#endif
