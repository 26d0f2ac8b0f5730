// Private to the SonicVolume::Filters module: Note Pattern Query under MPI (pvbatch --mpi,
// pvserver on several ranks), finding what a serial query of the whole data finds.
//
// Why runs are exchanged rather than pieces requested along the scan: ParaView hands a filter
// whatever pieces its input has (a reader's partitioned unstructured files, a redistributed
// mesh), and an oblique scan crosses any split of an image; only structured data along an axis
// could be re-requested. So every piece samples the rays of the whole scan where it holds them,
// in the whole scan's ray and sample numbers (the whole extent of image data, the whole bounds
// of any dataset). A ray a piece holds whole is matched there, as serially; of a ray that
// crosses pieces each piece keeps its part as plain runs (a run per stretch of equal key, not a
// byte per sample), and rank 0 joins them across the piece borders and matches them: the same
// runs, hence the same matches, as the serial scan. The matches go back to every rank, which
// highlights its own samples.
#ifndef SonicQueryParallel_h
#define SonicQueryParallel_h

#include "PatternScan.h"
#include "SonicQueryScan.h"

#include <string>

class vtkDataArray;
class vtkDataSet;
class vtkInformation;
class vtkMultiProcessController;

namespace sonicvolume
{
namespace adapter
{

/// The distributed scan: a collective call of every rank of `controller`. `array` may be null
/// for a piece without points. `inInfo`: the input's pipeline information (the whole extent).
/// On return `results` holds the whole scan's matches on every rank, in ray order (ids are
/// positions), with the world coordinates of their first and last samples, and for each match
/// this piece's point or cell ids of its samples (-1 for a sample held elsewhere), so that
/// MarkMatches without a grid highlights this piece. The scan runs to its end (a stop asked by
/// `progress` would leave the other ranks waiting). False with a sentence in `error`, on every
/// rank alike, for a scan that cannot be made on some rank.
bool ScanForPatternDistributed(vtkMultiProcessController* controller, vtkDataSet* input,
  vtkInformation* inInfo, vtkDataArray* array, const QueryScanSettings& settings,
  const KeyRule& rule, const PreparedPattern& pattern, PatternScanResults& results,
  std::string& error);

} // namespace adapter
} // namespace sonicvolume

#endif
