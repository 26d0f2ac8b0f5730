// SonicVolume superconductor: Vortex Detection on one plane of an order parameter, from the
// arrays an adapter reads to the vortices, their lattice, the ROI around them and the scan-ray
// pairs (paper section 4.2, Fig. 7). The steps of VortexDetection.h in the order the filter
// runs them; only the Delaunay triangulation of the vortices (the bonds) is left to the caller.
//
//  1. OrderParameterPlane: psi as (Re, Im), or a density (|psi|^2, or |psi|) with or without
//     a phase, on a Grid2D.
//  2. DetectInPlane: with a phase, psi = |psi| e^{i phase} (non-finite values -> 0), the links
//     of the gauge, and plaquette winding numbers (DetectVortices); without one, the minima of
//     |psi|^2 (DetectMinima, winding 0).
//  3. UniqueBonds: the edges of the caller's triangulation, each once, (a < b) sorted.
//  4. MeasureDetectedLattice: AnalyseLattice over the data's bounds, the ROI (grid points within
//     roiRadius nearest-neighbour distances of a vortex, with the nearest one), SuggestRayPairs
//     and the bond lengths.
// Plain C++17, no VTK.
#ifndef SonicVolume_VortexPlaneDetection_h
#define SonicVolume_VortexPlaneDetection_h

#include "VortexDetection.h"
#include "VortexLattice.h"

#include <string>
#include <vector>

namespace sonicvolume
{
namespace vortex
{

/// One plane of the order parameter as an adapter reads it.
struct OrderParameterPlane
{
  Grid2D grid;
  std::vector<Complex> psi;     // (Re, Im): grid.Size() values; empty when a density is given
  std::vector<double> density;  // without psi: |psi|^2 (densityIsSquared) or |psi|
  std::vector<double> phase;    // with the density: its phase, or empty (no phase: minima)
  bool densityIsSquared = true;

  /// Winding numbers need psi or a phase; without either the vortices are minima of |psi|^2.
  bool HasPhase() const { return !this->psi.empty() || !this->phase.empty(); }
};

/// The gauge recorded in a field's metadata (the Vortex Lattice source's VortexGaugeType,
/// VortexGaugeB, VortexGaugeOrigin): a type other than 1 (Landau) or 2 (symmetric) is None.
Gauge RecordedGauge(double type, double b, double x0, double y0);

/// |psi|^2 of the plane's density (squared when it is |psi|).
std::vector<double> SquaredDensity(const OrderParameterPlane& plane);

/// The plane as a complex field without links: psi as given (moved out of the plane), else
/// |psi| e^{i phase} with |psi| = sqrt(max(0, density)) for a squared density; non-finite
/// values become 0.
void ComplexFieldOf(OrderParameterPlane& plane, ComplexField& field);

struct PlaneDetection
{
  std::vector<DetectedVortex> vortices;
  DetectionReport report;
  bool fromMinima = false; // no phase: minima of |psi|^2, winding 0
};

/// Step 2 (see the file comment). `gauge` gives the links when there is a phase;
/// `minimaThreshold` is the minima's fraction of the mean |psi|^2. Consumes plane.psi. False
/// with the core's message; an abort (progress returned false) is result.report.aborted.
bool DetectInPlane(OrderParameterPlane& plane, const Gauge& gauge, double minimaThreshold,
  PlaneDetection& result, std::string& error, const Progress& progress = nullptr);

/// The edges of polygons given by vertex indices (e.g. a triangulation), each once as (a < b),
/// sorted by (a, b); degenerate edges (a == b) are dropped.
std::vector<Bond> UniqueBonds(const std::vector<std::vector<int>>& polygons);

/// The data's bounds (xmin, xmax, ymin, ymax): the first and last grid points.
void GridBounds(const Grid2D& grid, double bounds[4]);

/// ROI of step 4: for every grid point within `radius` of a vortex, roi = 1 and vortexId = the
/// nearest such vortex (the first on ties); elsewhere 0 and -1. No ROI for radius <= 0.
void RegionsOfInterest(const Grid2D& grid, const std::vector<DetectedVortex>& vortices,
  double radius, std::vector<unsigned char>& roi, std::vector<int>& vortexId);

/// Length of every bond.
std::vector<double> BondLengths(const std::vector<DetectedVortex>& vortices, const std::vector<Bond>& bonds);

struct LatticeMeasureSettings
{
  double boundaryMargin = 1.0; // in median nearest-neighbour distances
  double roiRadius = 0.35;     // in median nearest-neighbour distances
  GuidanceOptions guidance;
};

struct MeasuredLattice
{
  LatticeAnalysis analysis;
  std::vector<unsigned char> roi; // per grid point
  std::vector<int> roiVortex;     // per grid point
  std::vector<RayPair> pairs;
  std::vector<double> bondLengths;
};

/// Step 4 (see the file comment) on the plane's grid.
void MeasureDetectedLattice(const Grid2D& grid, const std::vector<DetectedVortex>& vortices,
  const std::vector<Bond>& bonds, const LatticeMeasureSettings& settings, MeasuredLattice& result);

} // namespace vortex
} // namespace sonicvolume

#endif
