// Private to the SonicVolume::Filters module: the controller's part of the distributed Note
// Pattern Query (SonicQueryParallel.h): every rank's runs and match records gathered on rank 0
// in one call, and rank 0's matches back to every rank in one broadcast. Match records are
// flat: ray, first sample, last sample, then the pattern's matched keys.
#ifndef SonicQueryExchange_h
#define SonicQueryExchange_h

#include "PatternScan.h"

#include <cstdint>
#include <vector>

class vtkMultiProcessController;

namespace sonicvolume
{
namespace adapter
{

/// Every rank's runs (`mine`), the match records of the rays it held whole and its longest
/// ray's runs, appended on rank 0 in rank order (into all, allRecords; allMaxRuns the largest).
void GatherOnRoot(vtkMultiProcessController* controller, const PieceRuns& mine,
  const std::vector<std::int64_t>& records, std::int64_t maxRuns, PieceRuns& all,
  std::vector<std::int64_t>& allRecords, std::int64_t& allMaxRuns);

/// Appends the records of `found`'s matches to `packed`: ray, first and last sample, the
/// matched keys, and with runLengths the matched runs' lengths.
void PackMatches(const PatternScanResults& found, std::size_t patternLength, bool runLengths,
  std::vector<std::int64_t>& packed);

/// Records (`stride` values each) in ray order, then along the ray, each once (a ray two
/// pieces both hold whole is matched by both, identically).
void SortRecords(std::vector<std::int64_t>& packed, std::size_t stride);

/// Rank 0's records and longest ray's runs to every rank.
void BroadcastMatches(vtkMultiProcessController* controller, std::vector<std::int64_t>& packed, std::int64_t& maxRuns);

} // namespace adapter
} // namespace sonicvolume

#endif
