// Private to the SonicVolume::Filters module: the distributed (MPI) side of a scan (RayScan.h)
// under pvbatch: the whole data's bounds over every rank, and the gathers of each piece's
// samples or modal areas on rank 0 between the march and the sound.
#ifndef SonicScanParallel_h
#define SonicScanParallel_h

#include "RayScan.h"

#include <cstddef>
#include <string>

class vtkDataSet;
class vtkInformation;
class vtkMultiProcessController;

namespace sonicvolume
{
namespace adapter
{
class FieldSampler;

/// The global controller when more than one process runs, else null.
vtkMultiProcessController* ParallelController();

/// Each interval [lo, hi] of `intervals` (lo0, hi0, lo1, hi1, ...) becomes the smallest lo and
/// the largest hi over every rank of `controller`, in one collective call (the minimum of the
/// lows and of the negated highs). Nothing happens without a controller. An empty interval is
/// [+inf, -inf].
void ReduceIntervals(vtkMultiProcessController* controller, double* intervals, int count);

/// The whole data's bounds: from the whole extent in `inInfo` for image data (the request may
/// have cropped the input to the rays' sub-extent), else the input's, reduced over the ranks
/// (a collective call in parallel). False when there are none.
bool WholeBounds(vtkDataSet* input, vtkInformation* inInfo, double bounds[6]);

/// Fixed-step march of ray j of `scan` through `sampler` (null: this piece has no values).
/// Entry and exit over every piece, so that all ranks sample the same distances; in parallel,
/// each piece records the samples it can give and rank 0 combines them and marches the
/// combined samples again. False with a message.
bool MarchFixedStepRay(RayScan& scan, std::size_t j, FieldSampler* sampler,
  const double bounds[6], bool localEmpty, double step, vtkMultiProcessController* controller,
  std::string& error, const ProgressCallback& progress);

/// Gathers every piece's exact areas of a ray on rank 0 and joins them across piece boundaries
/// (MergeAreas); entry and exit over every piece on all ranks.
void GatherExactAreas(vtkMultiProcessController* controller, ScanRay& ray);

} // namespace adapter
} // namespace sonicvolume

#endif
