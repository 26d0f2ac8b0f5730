// Private to the SonicVolume::Filters module: the VTK outputs of the superconductor case study
// for Vortex Lattice (the field and the true vortices, from LatticeSampling.h) and Vortex
// Detection (vortices, ROI, ray pairs and bonds, from VortexPlaneDetection.h), and the Delaunay
// bonds of the detected vortices (vtkDelaunay2D).
#ifndef SonicVortexOutputs_h
#define SonicVortexOutputs_h

#include "LatticeSampling.h"
#include "VortexDetection.h"
#include "VortexLattice.h"
#include "VortexPlaneDetection.h"

#include <vector>

class vtkFieldData;
class vtkImageData;
class vtkPolyData;

namespace sonicvolume
{
namespace adapter
{

/// Vortex Lattice's output 0: the plane extruded to `layers` layers dz apart, point data psi2
/// (active scalars), phase, psi (Re, Im), J (active vectors) and JMagnitude, double or float.
/// Throws std::bad_alloc when an array's memory cannot be had.
void WriteLatticeField(vtkImageData* image, const vortex::LatticePlane& plane,
  const vortex::Grid2D& grid, int layers, double dz, bool doublePrecision);

/// Vortex Lattice's field data: the gauge (VortexGaugeType, VortexGaugeB, VortexGaugeOrigin),
/// the lattice (LatticeL1, LatticeShift, LatticeD, LatticeConstant, MagneticField; BetaA and
/// MeanPsi2Target for the LLL), FluxQuanta, NumberOfVortices, VortexModel, RelaxationSteps.
void WriteLatticeRecord(vtkFieldData* fd, const vortex::GeneratedLattice& lattice,
  const vortex::LatticeParameters& params, const vortex::Grid2D& grid, int relaxationSteps);

/// Vortex Lattice's output 1: the true vortices (Winding, LatticeIndex, Exact, Displacement)
/// with the image's field data.
void WriteLatticeTruth(vtkPolyData* truth, const std::vector<vortex::TrueVortex>& vortices,
  bool exact, vtkFieldData* record);

/// Vortex Detection's output 0: the vortices at height z with their lattice measures and the
/// summary in field data (SymmetryAngle in degrees as given).
void WriteDetectedVortices(vtkPolyData* out, const std::vector<vortex::DetectedVortex>& vortices,
  const vortex::LatticeAnalysis& analysis, int totalWinding, bool fromMinima,
  double symmetryAngleDegrees, double z);

/// Vortex Detection's output 1: layer `layer` of the input (extent `extent`) with its point
/// arrays, ROI and VortexId, and the input's field data.
void WriteDetectionROI(vtkImageData* roiOut, vtkImageData* input, const int extent[6], int layer,
  const vortex::MeasuredLattice& measured);

/// Vortex Detection's output 2: the ray pairs as lines at height z (PairId, Member,
/// CentreVortex, NeighbourVortex, Angle in degrees).
void WriteRayPairs(vtkPolyData* rays, const std::vector<vortex::RayPair>& pairs, double z);

/// Vortex Detection's output 3: the bonds as lines at height z (Length).
void WriteBonds(vtkPolyData* out, const std::vector<vortex::DetectedVortex>& vortices,
  const std::vector<vortex::Bond>& bonds, const std::vector<double>& lengths, double z);

/// The bonds of a Delaunay triangulation (vtkDelaunay2D) of the vortices; none for fewer than 3.
std::vector<vortex::Bond> DelaunayBonds(const std::vector<vortex::DetectedVortex>& vortices);

} // namespace adapter
} // namespace sonicvolume

#endif
