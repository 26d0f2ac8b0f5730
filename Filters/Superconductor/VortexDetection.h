// SonicVolume superconductor: finding vortices in a superconductor's order parameter and measuring the
// lattice they form; the scan guidance of the paper (section 4.2, Fig. 7) that suggests ROIs
// and pairs of rays for the symmetry probe.
//
//  - Winding numbers: for each plaquette (i, j)-(i+1, j)-(i+1, j+1)-(i, j+1), counter-clockwise,
//    the link phases gamma = arg(conj(psi_a) U_ab psi_b) in (-pi, pi] sum to
//    2 pi k - Phi_p, Phi_p = -arg(U_01 U_12 U_23 U_30) the flux through the plaquette, so
//    k = (sum gamma + Phi_p) / 2 pi is an integer to round-off and gauge-invariant.
//  - Sub-cell position: the four corner values are parallel-transported to corner 0 (the
//    diagonal corner by the mean of its two paths), which makes them gauge-covariant up to one
//    common phase; the zero of their complex bilinear interpolant P(u, v) is the intersection
//    of the zero lines of Re P and Im P, found from a quadratic.
//  - Fallback without a phase: strict local minima of |psi|^2 below a fraction of its mean,
//    positioned by a parabola through the 3 x 3 neighbourhood (winding unknown, 0).
//  - Lattice: given bonds (e.g. a Delaunay triangulation, made in the VTK layer), the
//    coordination, the bond-orientational order psi_6 = (1/n) sum exp(6 i theta), the
//    nearest-neighbour distance, and a boundary flag for vortices whose neighbourhood the
//    data's edge cuts.
//  - Guidance: for each interior vortex i and each of its nearest-neighbour bonds i -> j, the
//    pair of rays (A) along the bond (core, saddle, core) or across it (through the saddle,
//    perpendicular), and (B) A rotated about vortex i by the lattice's symmetry angle (60
//    degrees for a triangular lattice, 90 for a square one). On an undistorted lattice A and B
//    cross equal fields; a distortion makes them differ.
// Plain C++17, no VTK.
#ifndef SonicVolume_VortexDetection_h
#define SonicVolume_VortexDetection_h

#include "VortexLattice.h"

#include <complex>
#include <cstdint>
#include <string>
#include <vector>

namespace sonicvolume
{
namespace vortex
{

struct DetectedVortex
{
  double x = 0.0;
  double y = 0.0;
  int winding = 0;    // +1 vortex, -1 antivortex; 0 when found from |psi| minima
  int cellI = 0;      // plaquette (or grid point, for minima)
  int cellJ = 0;
  bool resolved = true; // false: no zero of the bilinear interpolant in the cell (cell centre used)
};

struct DetectionReport
{
  std::int64_t plaquettes = 0;
  int totalWinding = 0;
  int vortices = 0;     // cells with k > 0 (counted with multiplicity k)
  int antivortices = 0; // cells with k < 0
  int unresolved = 0;
  double worstIntegerError = 0.0; // max |k - round(k)| seen (round-off)
  bool fromMinima = false;
  bool aborted = false;
};

/// Vortices from winding numbers; one entry per plaquette with k != 0 (|k| > 1 gives one
/// entry with that winding). Includes the wrapping plaquettes of a periodic field. False with
/// a message for an inconsistent field (sizes, fewer than 2 x 2 points).
bool DetectVortices(const ComplexField& field, std::vector<DetectedVortex>& vortices,
  DetectionReport& report, std::string& error, const Progress& progress = nullptr);

/// Vortices as strict local minima of |psi|^2 (3 x 3, interior points) below
/// `threshold` * mean(|psi|^2); sub-cell by a parabola per axis.
bool DetectMinima(const Grid2D& grid, const std::vector<double>& psi2, double threshold,
  std::vector<DetectedVortex>& vortices, DetectionReport& report, std::string& error);

/// The zero (u, v) in [0, 1]^2 of P(u, v) = p00 (1-u)(1-v) + p10 u (1-v) + p01 (1-u) v + p11 u v.
/// False when it has no zero there (a zero up to 2% of the cell outside still counts, clamped
/// onto the cell; otherwise the nearest candidate is returned clamped).
bool BilinearZero(Complex p00, Complex p10, Complex p01, Complex p11, double& u, double& v);

struct Bond
{
  int a = 0;
  int b = 0;
};

struct LatticeAnalysis
{
  std::vector<int> coordination;         // bonds per vortex
  std::vector<int> nearestCount;         // bonds within 1.15 x the vortex's shortest bond
  std::vector<Complex> psi6;             // per vortex
  std::vector<double> nearestDistance;   // per vortex (0 without bonds)
  std::vector<char> boundary;            // 1: the edge is within BoundaryMargin x the NN distance
  std::vector<std::vector<int>> neighbours;
  double medianNearestDistance = 0.0;
  double meanBondLength = 0.0;
  Complex meanPsi6 = Complex(0.0, 0.0);  // over interior vortices
  double meanAbsPsi6 = 0.0;              // over interior vortices
  int interiorCount = 0;
  double symmetryAngle = 0.0;            // radians: 60 or 90 degrees (or 180), from nearestCount
};

/// Analyses a set of positions with given bonds. bounds = (xmin, xmax, ymin, ymax) of the data;
/// boundaryMargin in units of the median nearest-neighbour distance.
LatticeAnalysis AnalyseLattice(const std::vector<DetectedVortex>& vortices,
  const std::vector<Bond>& bonds, const double bounds[4], double boundaryMargin = 1.0);

struct ScanRay
{
  double p1[2] = { 0.0, 0.0 };
  double p2[2] = { 0.0, 0.0 };
};

struct RayPair
{
  ScanRay a;             // along / across the bond centre -> neighbour
  ScanRay b;             // a rotated about the centre vortex by `angle`
  int centre = -1;       // vortex the rotation is about
  int neighbour = -1;    // the bond's other vortex
  double angle = 0.0;    // radians
};

struct GuidanceOptions
{
  enum Kind
  {
    AlongBond = 0,  // core -> saddle -> core, extended by `extension` x bond length each side
    AcrossBond = 1  // through the saddle at the bond's midpoint, perpendicular, one bond long
  } kind = AlongBond;
  double extension = 0.25;
  double angle = 0.0;   // radians; 0: the analysis' symmetry angle
  int maximumPairs = 64;
  bool useCentre = false; // order the centres by distance from `centre` (else the data centre)
  double centre[2] = { 0.0, 0.0 };
};

/// Suggested pairs of scan rays (see the file comment), nearest the centre first; both rays of
/// a pair lie inside `bounds`. Only interior (non-boundary) vortices are rotation centres.
std::vector<RayPair> SuggestRayPairs(const std::vector<DetectedVortex>& vortices,
  const LatticeAnalysis& analysis, const double bounds[4], const GuidanceOptions& options);

/// Bonds between every pair closer than `cutoff` (brute force, for tests and small sets).
std::vector<Bond> BondsWithin(const std::vector<DetectedVortex>& vortices, double cutoff);

} // namespace vortex
} // namespace sonicvolume

#endif
