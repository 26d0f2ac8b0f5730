// Private to the SonicVolume::Filters module: the finite range of a filter's input array over
// ALL the input's time steps (issue 14, "one mapping across time"), the way
// vtkTemporalStatistics visits them: the filter's RequestUpdateExtent asks for one time step
// after the other (UPDATE_TIME_STEP), its RequestData adds that step's range and sets
// CONTINUE_EXECUTING until every step was seen, and the last visit is the time the filter was
// asked for, so the filter then runs on that step as usual. The range is cached, keyed on what
// makes it stale (the input's producer and its pipeline MTime, the array selection, the mapped
// component, the time steps): changing the animation time or the mapping's scale does not
// sweep again. In parallel every rank sweeps its piece and the ranges are reduced once, at the
// end of the sweep (a collective call on every rank).
#ifndef SonicTimeRangeSweep_h
#define SonicTimeRangeSweep_h

#include "vtkType.h"

#include <cstddef>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkInformation;
class vtkMultiProcessController;

namespace sonicvolume
{
namespace adapter
{

class TimeRangeSweep
{
public:
  /// What the cached range depends on, besides the input's time steps.
  struct Key
  {
    const void* producer = nullptr;
    int producerPort = -1;
    vtkMTimeType pipelineMTime = 0;
    std::string selection; // the array selection and the mapped component
    std::vector<double> steps;
    bool operator==(const Key& other) const;
  };

  /// From the filter's RequestUpdateExtent: starts a sweep when the cached range is stale
  /// (sets the input's UPDATE_TIME_STEP to the next step to visit) and, after the last step,
  /// gives the input back the time the output asked for. `selection` names the array and the
  /// component (see SelectionKey). Nothing happens for an input without TIME_STEPS
  /// (HasTimeSteps() is then false).
  void RequestUpdateExtent(vtkInformation* inInfo, vtkInformation* outInfo,
    const std::string& selection);

  /// From the filter's RequestData, before anything else: during a sweep, adds `array`'s
  /// finite range (`component`, -1 for the magnitude; null on a rank without the array) and
  /// returns true when the filter must return 1 at once because more steps are to be visited
  /// (CONTINUE_EXECUTING is then set on `request`). False when the filter runs as usual: no
  /// sweep, or the sweep has just ended on the requested time. Reports progress on `self`.
  bool Collect(vtkInformation* request, vtkDataArray* array, int component,
    vtkMultiProcessController* controller, vtkAlgorithm* self);

  /// The range over all steps for the current input (false: none, e.g. no time steps).
  bool Range(double range[2]) const;
  /// Whether a sweep is under way (started by RequestUpdateExtent, ended by Collect).
  bool InProgress() const { return this->Sweeping; }
  /// Whether the input had TIME_STEPS at the last RequestUpdateExtent.
  bool HasTimeSteps() const { return this->InputHasTimeSteps; }
  /// How many sweeps ran (each one visits every step once); for tests and benchmarks.
  int NumberOfSweeps() const { return this->Sweeps; }

  /// The array selection of `self`'s input array 0 (name or attribute type, association) and
  /// the mapped component setting, as a key.
  static std::string SelectionKey(vtkAlgorithm* self, int vectorMode, int component);

private:
  Key Cached;
  bool CacheValid = false;
  double CachedRange[2] = { 0.0, 0.0 };
  bool CurrentValid = false; // the cache matches the input of the running update

  bool Sweeping = false;
  Key Pending;
  std::vector<double> Order; // the steps to visit, the requested one (if it is a step) last
  std::size_t Next = 0;
  bool ExtraRealRequest = false; // the requested time is not a step: one more visit for it
  double Accumulated[2] = { 0.0, 0.0 };
  bool InputHasTimeSteps = false;
  int Sweeps = 0;
};

} // namespace adapter
} // namespace sonicvolume

#endif
