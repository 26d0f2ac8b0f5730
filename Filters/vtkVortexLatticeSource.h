/**
 * @class   vtkVortexLatticeSource
 * @brief   Model fields of a type-II superconductor's vortex lattice with known answers.
 *
 * Paper section 4 (the superconductor case study). Lengths are in the coherence length xi,
 * the field b = B / B_c2, one flux quantum is 2 pi (a lattice cell of area 2 pi / b holds one
 * vortex). The models (sonicvolume::vortex in Filters/Core/VortexLattice.h):
 *  - LOWEST_LANDAU_LEVEL (near B_c2): the Abrikosov solution for any lattice (L1, s), with
 *    exactly known zeros; normalised to <|psi|^2> = (1 - b) / ((1 - 1/(2 kappa^2)) beta_A).
 *  - LOW_FIELD: a product of single-vortex core profiles (Pade or Clem) with the phase winding
 *    e^{i phi} of every vortex; |psi| -> 1 between the cores.
 * Controlled symmetry breaks with known ground truth: shear and area-preserving stretch of the
 * lattice, one vortex displaced by Displacement, random displacements RandomDisplacement
 * (seeded), elliptical cores (low field). Optionally the field is relaxed by a small TDGL
 * solver (kappa -> infinity, fixed A, link variables, explicit Euler with dt <= h^2/4).
 *
 * Output 0: vtkImageData, 2D (one layer) or extruded along z (NumberOfLayers), point data
 *   psi2 (|psi|^2, active scalars), phase (arg psi in (-pi, pi]), psi (Re, Im), J (the
 *   supercurrent Im(conj(psi) (grad - i A) psi), 3 components, z = 0) and JMagnitude. Field
 *   data records the gauge of the phase (VortexGaugeType 1 Landau A = (0, b (x - x0)), 2
 *   symmetric about (x0, y0); VortexGaugeB, VortexGaugeOrigin), the lattice (LatticeL1,
 *   LatticeShift, LatticeD, LatticeConstant, BetaA, FluxQuanta, NumberOfVortices) and the model.
 * Output 1: vtkPolyData, the true vortex positions (vertices) with point data Winding,
 *   Displacement (from the lattice position), LatticeIndex (n, m) and Exact (0 after a TDGL
 *   relaxation: the positions are then those of the seed, not of the relaxed field).
 *
 * Pieces (CAN_PRODUCE_SUB_EXTENT): only the UPDATE_EXTENT asked for is made, so under MPI each
 * rank generates its piece (plus one point around it for the supercurrent's centred
 * differences), with values identical to the same points of the whole grid: every choice that
 * depends on the grid (gauge, vortices, the displaced one) is the whole grid's. The TDGL
 * relaxation (RelaxationSteps > 0) couples every point of the plane, so then each rank relaxes
 * the whole plane and keeps its piece. The true vortices (output 1) come with piece 0 only.
 */
#ifndef vtkVortexLatticeSource_h
#define vtkVortexLatticeSource_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

class SONICVOLUMEFILTERS_EXPORT vtkVortexLatticeSource : public vtkAlgorithm
{
public:
  static vtkVortexLatticeSource* New();
  vtkTypeMacro(vtkVortexLatticeSource, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Models
  {
    LOWEST_LANDAU_LEVEL = 0,
    LOW_FIELD = 1
  };
  enum LatticeTypes
  {
    TRIANGULAR = 0,
    SQUARE = 1,
    CUSTOM = 2
  };
  enum CoreProfiles
  {
    PADE = 0,
    CLEM = 1
  };

  ///@{
  /// LOWEST_LANDAU_LEVEL (default) or LOW_FIELD.
  vtkSetClampMacro(Model, int, LOWEST_LANDAU_LEVEL, LOW_FIELD);
  vtkGetMacro(Model, int);
  ///@}

  ///@{
  /// TRIANGULAR (default), SQUARE, or CUSTOM with CustomL1 and CustomShift: the lattice
  /// vectors are (0, L1) and (d, -s), d = 2 pi / (b L1).
  vtkSetClampMacro(LatticeType, int, TRIANGULAR, CUSTOM);
  vtkGetMacro(LatticeType, int);
  vtkSetMacro(CustomL1, double);
  vtkGetMacro(CustomL1, double);
  vtkSetMacro(CustomShift, double);
  vtkGetMacro(CustomShift, double);
  ///@}

  ///@{
  /// The field b = B / B_c2 (default 0.5); 0 < b < 1 for the LLL. For the low-field model it
  /// sets the vortex density (one per 2 pi / b).
  vtkSetMacro(MagneticField, double);
  vtkGetMacro(MagneticField, double);
  ///@}

  ///@{
  /// Global distortions, exact in both models: area-preserving Stretch lambda (x -> x/lambda,
  /// y -> lambda y; default 1) then simple Shear gamma (y -> y + gamma x; default 0).
  vtkSetMacro(Stretch, double);
  vtkGetMacro(Stretch, double);
  vtkSetMacro(Shear, double);
  vtkGetMacro(Shear, double);
  ///@}

  ///@{
  /// Ginzburg-Landau parameter for the LLL amplitude; 0 (default) means kappa -> infinity.
  vtkSetMacro(Kappa, double);
  vtkGetMacro(Kappa, double);
  ///@}

  ///@{
  /// Low field: core profile PADE (default; within 0.0098 of the exact kappa -> infinity core)
  /// or CLEM r / sqrt(r^2 + xi_v^2) with ClemCoreSize xi_v (default sqrt 2); CoreEllipticity
  /// (long / short axis, area preserved; default 1) along CoreAngle degrees; each core counts
  /// within CoreCutoff lattice constants, tapered smoothly over one more.
  vtkSetClampMacro(CoreProfile, int, PADE, CLEM);
  vtkGetMacro(CoreProfile, int);
  vtkSetMacro(ClemCoreSize, double);
  vtkGetMacro(ClemCoreSize, double);
  vtkSetMacro(CoreEllipticity, double);
  vtkGetMacro(CoreEllipticity, double);
  vtkSetMacro(CoreAngle, double);
  vtkGetMacro(CoreAngle, double);
  vtkSetMacro(CoreCutoff, double);
  vtkGetMacro(CoreCutoff, double);
  ///@}

  ///@{
  /// One vortex displaced by Displacement (dx, dy) (default none): the one nearest the grid's
  /// centre, or with DisplaceNearPoint the one nearest DisplacedVortexPoint.
  vtkSetVector2Macro(Displacement, double);
  vtkGetVector2Macro(Displacement, double);
  vtkSetMacro(DisplaceNearPoint, bool);
  vtkGetMacro(DisplaceNearPoint, bool);
  vtkBooleanMacro(DisplaceNearPoint, bool);
  vtkSetVector2Macro(DisplacedVortexPoint, double);
  vtkGetVector2Macro(DisplacedVortexPoint, double);
  ///@}

  ///@{
  /// Random displacement of every vortex, normal with this rms per axis (default 0), seeded:
  /// a vortex moves the same way on any grid.
  vtkSetMacro(RandomDisplacement, double);
  vtkGetMacro(RandomDisplacement, double);
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Grid. With FitToUnitCells (default on) the grid spans UnitCells (cx, cy) rectangular
  /// cells d x L1 with PointsPerCell (px, py) intervals each (plus the closing row and column),
  /// so it holds cx cy vortices and whole periods. Otherwise Dimensions and Spacing.
  /// Origin is the lower-left corner; the lattice's anchor is Origin + LatticeOffset (vortex
  /// (n, m) at anchor + ((n + 1/2) d, (m + 1/2) L1 - (n + 1/2) s)).
  vtkSetMacro(FitToUnitCells, bool);
  vtkGetMacro(FitToUnitCells, bool);
  vtkBooleanMacro(FitToUnitCells, bool);
  vtkSetVector2Macro(UnitCells, int);
  vtkGetVector2Macro(UnitCells, int);
  vtkSetVector2Macro(PointsPerCell, int);
  vtkGetVector2Macro(PointsPerCell, int);
  vtkSetVector2Macro(Dimensions, int);
  vtkGetVector2Macro(Dimensions, int);
  vtkSetVector2Macro(Spacing, double);
  vtkGetVector2Macro(Spacing, double);
  vtkSetVector2Macro(Origin, double);
  vtkGetVector2Macro(Origin, double);
  vtkSetVector2Macro(LatticeOffset, double);
  vtkGetVector2Macro(LatticeOffset, double);
  ///@}

  ///@{
  /// Extrusion along z: NumberOfLayers copies (default 1: a 2D image) LayerSpacing apart
  /// (0: the mean in-plane spacing).
  vtkSetMacro(NumberOfLayers, int);
  vtkGetMacro(NumberOfLayers, int);
  vtkSetMacro(LayerSpacing, double);
  vtkGetMacro(LayerSpacing, double);
  ///@}

  ///@{
  /// TDGL relaxation: RelaxationSteps explicit Euler steps (default 0: the analytic field) of
  /// TimeStep (0: 0.9 h^2/4; larger than the limit 1/(2/hx^2 + 2/hy^2) is clamped with a
  /// warning). PeriodicRelaxation (default on; LLL with FitToUnitCells only) uses magnetic
  /// periodic boundaries on the unit cells, else the open boundary n.D psi = 0.
  vtkSetMacro(RelaxationSteps, int);
  vtkGetMacro(RelaxationSteps, int);
  vtkSetMacro(TimeStep, double);
  vtkGetMacro(TimeStep, double);
  vtkSetMacro(PeriodicRelaxation, bool);
  vtkGetMacro(PeriodicRelaxation, bool);
  vtkBooleanMacro(PeriodicRelaxation, bool);
  ///@}

  ///@{
  /// Arrays in double (default) or float precision (half the size on disk).
  vtkSetMacro(DoublePrecision, bool);
  vtkGetMacro(DoublePrecision, bool);
  vtkBooleanMacro(DoublePrecision, bool);
  ///@}

  /// Points of the plane generated by the last execution: the piece and the point around it
  /// (its neighbours for the current), or the whole plane when relaxing. 0 for an empty piece.
  vtkGetMacro(GeneratedPoints, vtkIdType);

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkVortexLatticeSource();
  ~vtkVortexLatticeSource() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

private:
  vtkVortexLatticeSource(const vtkVortexLatticeSource&) = delete;
  void operator=(const vtkVortexLatticeSource&) = delete;

  // The 2D grid of the current settings; false (with an error) when they are invalid.
  bool MakeGrid(int dims[2], double spacing[2], double origin[2], bool report);

  int Model = LOWEST_LANDAU_LEVEL;
  int LatticeType = TRIANGULAR;
  double CustomL1 = 3.0;
  double CustomShift = 0.0;
  double MagneticField = 0.5;
  double Stretch = 1.0;
  double Shear = 0.0;
  double Kappa = 0.0;
  int CoreProfile = PADE;
  double ClemCoreSize = 1.4142135623730951;
  double CoreEllipticity = 1.0;
  double CoreAngle = 0.0;
  double CoreCutoff = 1.5;
  double Displacement[2] = { 0.0, 0.0 };
  bool DisplaceNearPoint = false;
  double DisplacedVortexPoint[2] = { 0.0, 0.0 };
  double RandomDisplacement = 0.0;
  int RandomSeed = 1;
  bool FitToUnitCells = true;
  int UnitCells[2] = { 6, 6 };
  int PointsPerCell[2] = { 24, 24 };
  int Dimensions[2] = { 128, 128 };
  double Spacing[2] = { 0.2, 0.2 };
  double Origin[2] = { 0.0, 0.0 };
  double LatticeOffset[2] = { 0.0, 0.0 };
  int NumberOfLayers = 1;
  double LayerSpacing = 0.0;
  int RelaxationSteps = 0;
  double TimeStep = 0.0;
  bool PeriodicRelaxation = true;
  bool DoublePrecision = true;
  vtkIdType GeneratedPoints = 0;
};

#endif
