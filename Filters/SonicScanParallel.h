// Private to the SonicVolume::Filters module: the distributed (MPI) side of a scan (RayScan.h)
// under pvbatch: the whole data's bounds over every rank and the reduction of intervals (the
// gathers of each piece's samples or modal areas are FieldMarch's, SonicFieldMarch.h).
#ifndef SonicScanParallel_h
#define SonicScanParallel_h

#include "RayScan.h"

#include <cstddef>
#include <string>

class vtkDataObject;
class vtkDataSet;
class vtkInformation;
class vtkMultiProcessController;

namespace sonicvolume
{
namespace adapter
{

/// The global controller when more than one process runs, else null.
vtkMultiProcessController* ParallelController();

/// Each interval [lo, hi] of `intervals` (lo0, hi0, lo1, hi1, ...) becomes the smallest lo and
/// the largest hi over every rank of `controller`, in one collective call (the minimum of the
/// lows and of the negated highs). Nothing happens without a controller. An empty interval is
/// [+inf, -inf].
void ReduceIntervals(vtkMultiProcessController* controller, double* intervals, int count);

/// The whole data's bounds: from the whole extent in `inInfo` for image data (the request may
/// have cropped the input to the rays' sub-extent), else the input's (every leaf of a
/// composite), reduced over the ranks (a collective call in parallel). False when there are
/// none.
bool WholeBounds(vtkDataObject* input, vtkInformation* inInfo, double bounds[6]);

} // namespace adapter
} // namespace sonicvolume

#endif
