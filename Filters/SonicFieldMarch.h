// Private to the SonicVolume::Filters module: the one march every filter uses (Ray
// Sonification and its voices, Temporal Sonification, Symmetry Probe): a ray through any input
// a ParaView user loads, cut into modal areas with the core.
//
// What is exact where (Exact, the default):
//  - image point data: the trilinear interpolant's crossings, cell by cell (MarchExact);
//  - rectilinear grids and image cell data: the same per-cell cubic (or constant) through a
//    3D-DDA over the axis coordinates (GridTraces);
//  - any other dataset: the cells the ray crosses, found with a cached vtkStaticCellLocator
//    (SonicRayCells.h), each solved with its own interpolation (CellTrace.h); higher-order and
//    other cells the core cannot solve are sampled every quarter of their size along the ray;
//  - cell data everywhere: constant per cell, so the boundaries are the faces the ray crosses;
//  - composite inputs (multiblock, partitioned, AMR): every leaf as above; where leaves
//    overlap the one of highest priority wins (the finest AMR level covering the point).
// Fixed Step: samples every StepSize, or by default every quarter of the mean size of the cells
// along the ray, through the same cells and interpolation.
// Distributed: each rank marches its blocks; rank 0 combines the covered stretches of all
// ranks (CombineCoverage), so crossings straddling pieces equal the serial ones.
#ifndef SonicFieldMarch_h
#define SonicFieldMarch_h

#include "RayScan.h"
#include "ScaleMapping.h"
#include "SonicRayCells.h"
#include "TraceMarch.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataObject;
class vtkDataSet;
class vtkFieldData;
class vtkInformationVector;
class vtkMultiProcessController;

namespace sonicvolume
{
namespace adapter
{

/// How a ray is marched: the filters' MarchMethod and StepSize.
struct MarchSettings
{
  bool exact = true;
  /// Fixed Step: the step in world units; 0 (the default): a quarter of the mean size of the
  /// cells along the ray. Not used by the exact march.
  double stepSize = 0.0;
};

/// What marching met, for the filters' messages (this rank's blocks).
struct MarchNotes
{
  FallbackCells fallback;       // cells sampled every quarter of their size, by VTK class
  std::int64_t undecided = 0;   // cells where the field equals a threshold along the ray
  std::int64_t nonFinite = 0;   // cells (or samples) with NaN or infinite values on the ray
  bool fixedStep = false;       // the last ray was marched at a fixed step
  bool automaticStep = false;   // ... of a quarter of the cells' size
  double step = 0.0;            // that step in world units
  double stepInCells = 0.0;     // and in cells along the ray (0: no cells)
  /// Sentences for the filter's warnings, each naming what it concerns (empty: nothing to say).
  std::vector<std::string> Warnings() const;
};

/// The array a filter chose in 'Scalars' (GetInputArrayInformation 0): its name and whether it
/// is point data; for a dataset input `array` is the filter's own choice, for a composite one
/// the first leaf's array of that name. False with a sentence when there is none.
bool ChosenArray(vtkAlgorithm* self, vtkDataObject* input, vtkDataArray* datasetArray,
  int datasetAssociation, std::string& name, bool& onPoints, vtkDataArray*& array,
  std::string& error);

/// Points in a dataset or in every leaf of a composite.
vtkIdType NumberOfPointsOf(vtkDataObject* input);

/// Adds MarchMethod ("Exact" or "Fixed Step") and, for the fixed step, MarchStep (world units)
/// and MarchStepInCells (in cells along ray 0) to `fieldData`.
void RecordMarch(const MarchSettings& settings, const MarchNotes& notes, vtkFieldData* fieldData);

class FieldMarch;

/// The finite range of a FieldMarch's array over this rank's leaves as a two-value array, for
/// MappingHolder::ResolveRange (component 0); no value when there is none.
vtkSmartPointer<vtkDataArray> LocalRangeArray(const FieldMarch& march);

class FieldMarch
{
public:
  FieldMarch();
  ~FieldMarch();

  /// The data to march: a dataset, or every dataset leaf of a composite (the AMR level is the
  /// priority). `name` on points or cells chooses the array in each leaf; leaves without it
  /// are outside the data. Locators of datasets seen before and unchanged are kept.
  /// `datasetArray`, when given for a dataset input, is the array itself (it may have no name).
  void Setup(vtkDataObject* input, const std::string& name, bool onPoints, int component,
    vtkDataArray* datasetArray = nullptr);
  /// No leaf on this rank has the array (and points).
  bool Empty() const { return this->Blocks.empty(); }
  /// The finite range of the array over this rank's leaves (+inf, -inf when none).
  void LocalRange(double range[2]) const;
  /// One image leaf's grid (Symmetry Probe's exact area means), or null.
  const GridField* ImageGrid() const;
  /// The array of the first leaf that has it (its components), or null.
  vtkDataArray* FirstArray() const;

  /// Marches `ray` (its ends; sets areas, hit, entry, exit) with `mapping`. Under MPI
  /// (`controller`) a collective call: rank 0 holds the combined areas, every rank the entry
  /// and exit. False with `error` for an invalid step or too many samples; `ray.aborted`
  /// when the progress callback stopped it.
  bool March(ScanRay& ray, const ScaleMapping& mapping, const MarchSettings& settings,
    vtkMultiProcessController* controller, MarchNotes& notes, std::string& error,
    const ProgressCallback& progress = nullptr);

  /// The range of the array's node values in the cells `ray` crosses (the voices' default
  /// range). False when it crosses none.
  bool RangeAlong(const ScanRay& ray, double range[2]);

  /// Locator builds so far (kept across Setup calls on unchanged data).
  int NumberOfLocatorBuilds() const;

  struct Block;

private:
  FieldMarch(const FieldMarch&) = delete;
  FieldMarch& operator=(const FieldMarch&) = delete;
  bool MarchExactLocal(ScanRay& ray, const ScaleMapping& mapping, std::vector<CoveredAreas>& pieces,
    MarchNotes& notes, const ProgressCallback& progress);
  bool MarchFixedStep(ScanRay& ray, const ScaleMapping& mapping, const MarchSettings& settings,
    vtkMultiProcessController* controller, MarchNotes& notes, std::string& error,
    const ProgressCallback& progress);

  std::vector<std::unique_ptr<Block>> Blocks;
  std::map<vtkDataSet*, std::unique_ptr<CellRayTracer>> Tracers;
  int RetiredBuilds = 0; // builds of tracers dropped since
};

} // namespace adapter
} // namespace sonicvolume

#endif
