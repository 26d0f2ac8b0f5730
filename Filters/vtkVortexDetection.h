/**
 * @class   vtkVortexDetection
 * @brief   Finds the vortices of a superconductor's order parameter, the lattice they form,
 *          ROIs around them and the scan rays that probe its symmetry.
 *
 * Paper section 4.2 and Fig. 7 ("potential ROIs and scanning directions can be identified
 * automatically"). The core is sonicvolume::vortex (Filters/Core/VortexDetection.h).
 *
 * Input: vtkImageData point data on a 2D grid, or one z layer (Slice) of a 3D one. Input
 * array 0 is the order parameter psi as two components (Re, Im) (default "psi"); without it,
 * array 1 is the density |psi|^2 (|psi| with DensityIsSquared off; default "psi2") and array 2
 * the phase (default "phase"). Vortices come from plaquette winding numbers of the link phases
 * arg(conj(psi_i) U_ij psi_j), exact integers, with sub-cell positions from the zero of the
 * bilinear interpolant (Re and Im zero lines); the link variables follow the gauge recorded by
 * the Vortex Lattice source (GaugeMode AUTO) or the one given. Without a phase the minima of
 * |psi|^2 below MinimaThreshold x its mean are used, with a warning (winding 0).
 *
 * Neighbours: a Delaunay triangulation (vtkDelaunay2D) of the vortices. A vortex closer to the
 * data's edge than BoundaryMargin nearest-neighbour distances is a boundary vortex.
 *
 * Outputs:
 *  0  vortices, vtkPolyData vertices: Winding, Coordination (Delaunay neighbours),
 *     NearestNeighbours (bonds within 1.15 x the shortest), Psi6 (Re, Im), Psi6Magnitude,
 *     NearestNeighbourDistance, Boundary, VortexId; field data NumberOfVortices, TotalWinding,
 *     MeanNearestNeighbourDistance, MeanPsi6Magnitude, SymmetryAngle (degrees),
 *     DetectionMethod ("winding" or "minima").
 *  1  the ROI: the analysed layer as 2D image data with its point arrays, plus ROI (1 within
 *     ROIRadius nearest-neighbour distances of a vortex) and VortexId (the nearest vortex there,
 *     else -1).
 *  2  suggested scan rays, vtkPolyData lines in pairs: cell data PairId, Member (0: ray A along
 *     or across the bond centre -> neighbour, through the saddle between them; 1: ray B, ray A
 *     rotated about the centre vortex by the lattice's symmetry angle), CentreVortex,
 *     NeighbourVortex, Angle (degrees). On an undistorted lattice A and B cross equal fields;
 *     feed them to Symmetry Probe.
 *  3  the Delaunay bonds, vtkPolyData lines with cell data Length.
 */
#ifndef vtkVortexDetection_h
#define vtkVortexDetection_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

class vtkDataArray;

class SONICVOLUMEFILTERS_EXPORT vtkVortexDetection : public vtkAlgorithm
{
public:
  static vtkVortexDetection* New();
  vtkTypeMacro(vtkVortexDetection, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum GaugeModes
  {
    AUTO = 0,      // the gauge in the input's field data (VortexGaugeType, ...), else NONE
    NONE = 1,      // plain phase differences
    LANDAU = 2,    // A = (0, b (x - x0))
    SYMMETRIC = 3  // A = (b/2)(-(y - y0), x - x0)
  };
  enum RayKinds
  {
    ALONG_BOND = 0,
    ACROSS_BOND = 1
  };

  enum InputForms
  {
    AUTO_FORM = 0,     // psi (Re, Im) if given, else density with a phase, else density alone
    COMPLEX = 1,       // array 0, two components
    DENSITY_PHASE = 2, // arrays 1 and 2
    DENSITY_ONLY = 3   // array 1: the minima of |psi|^2
  };

  ///@{
  /// Which input arrays carry the order parameter (default AUTO_FORM).
  vtkSetClampMacro(InputForm, int, AUTO_FORM, DENSITY_ONLY);
  vtkGetMacro(InputForm, int);
  ///@}

  /// Sets the input dataset directly (without a pipeline connection).
  void SetInputData(vtkDataObject* input) { this->SetInputDataInternal(0, input); }

  ///@{
  /// The z layer of a 3D image to analyse; -1 (default) is the middle one.
  vtkSetMacro(Slice, int);
  vtkGetMacro(Slice, int);
  ///@}

  ///@{
  /// A one-component array 0 is |psi|^2 (default) or |psi| (off).
  vtkSetMacro(DensityIsSquared, bool);
  vtkGetMacro(DensityIsSquared, bool);
  vtkBooleanMacro(DensityIsSquared, bool);
  ///@}

  ///@{
  /// The gauge the phase refers to (default AUTO), with MagneticField b and GaugeOrigin (x0, y0)
  /// for LANDAU and SYMMETRIC.
  vtkSetClampMacro(GaugeMode, int, AUTO, SYMMETRIC);
  vtkGetMacro(GaugeMode, int);
  vtkSetMacro(MagneticField, double);
  vtkGetMacro(MagneticField, double);
  vtkSetVector2Macro(GaugeOrigin, double);
  vtkGetVector2Macro(GaugeOrigin, double);
  ///@}

  ///@{
  /// Minima fallback: minima of |psi|^2 below this fraction of its mean (default 0.25).
  vtkSetMacro(MinimaThreshold, double);
  vtkGetMacro(MinimaThreshold, double);
  ///@}

  ///@{
  /// ROI radius around each vortex in nearest-neighbour distances (default 0.35);
  /// BoundaryMargin in the same unit (default 1).
  vtkSetMacro(ROIRadius, double);
  vtkGetMacro(ROIRadius, double);
  vtkSetMacro(BoundaryMargin, double);
  vtkGetMacro(BoundaryMargin, double);
  ///@}

  ///@{
  /// Scan guidance: ALONG_BOND (default; from RayExtension bond lengths before the centre
  /// vortex to as far past the neighbour) or ACROSS_BOND (through the bond's midpoint,
  /// perpendicular, one bond long); SymmetryAngle in degrees (0: 60 or 90 from the lattice);
  /// at most MaximumNumberOfPairs pairs, centres nearest GuidanceCentre (with
  /// UseGuidanceCentre) or the data's centre first.
  vtkSetClampMacro(RayKind, int, ALONG_BOND, ACROSS_BOND);
  vtkGetMacro(RayKind, int);
  vtkSetMacro(RayExtension, double);
  vtkGetMacro(RayExtension, double);
  vtkSetMacro(SymmetryAngle, double);
  vtkGetMacro(SymmetryAngle, double);
  vtkSetMacro(MaximumNumberOfPairs, int);
  vtkGetMacro(MaximumNumberOfPairs, int);
  vtkSetMacro(UseGuidanceCentre, bool);
  vtkGetMacro(UseGuidanceCentre, bool);
  vtkBooleanMacro(UseGuidanceCentre, bool);
  vtkSetVector2Macro(GuidanceCentre, double);
  vtkGetVector2Macro(GuidanceCentre, double);
  ///@}

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkVortexDetection();
  ~vtkVortexDetection() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

private:
  vtkVortexDetection(const vtkVortexDetection&) = delete;
  void operator=(const vtkVortexDetection&) = delete;

  // The input arrays of the order parameter (InputForm): psi (Re, Im), or the density with the
  // phase or without one (nullptr). False with an error when none fits.
  bool ChooseOrderParameter(vtkInformationVector** inputVector, vtkDataArray*& psi,
    vtkDataArray*& density, vtkDataArray*& phase);

  int InputForm = AUTO_FORM;
  int Slice = -1;
  bool DensityIsSquared = true;
  int GaugeMode = AUTO;
  double MagneticField = 0.0;
  double GaugeOrigin[2] = { 0.0, 0.0 };
  double MinimaThreshold = 0.25;
  double ROIRadius = 0.35;
  double BoundaryMargin = 1.0;
  int RayKind = ALONG_BOND;
  double RayExtension = 0.25;
  double SymmetryAngle = 0.0;
  int MaximumNumberOfPairs = 64;
  bool UseGuidanceCentre = false;
  double GuidanceCentre[2] = { 0.0, 0.0 };
};

#endif
