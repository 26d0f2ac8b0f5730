// Private to the SonicVolume::Filters module: the field of a VTK dataset seen along the scan
// rays of Note Pattern Query. The core (PatternScan) decides which rays, encodes and matches
// them; this reads the keys of their samples from the dataset's array (grid lines and
// trilinear or nearest samples of image data, a cell locator for any other dataset) and runs
// the rays on vtkSMPTools threads.
#ifndef SonicQueryScan_h
#define SonicQueryScan_h

#include "PatternScan.h"
#include "SonicFieldAccess.h" // ScalarOf

#include <functional>
#include <string>
#include <type_traits>

class vtkDataArray;
class vtkDataSet;

namespace sonicvolume
{
namespace adapter
{

/// The query key of tuple `id` of a tuple range: integer keys (MIDI Field's signed char
/// MIDIKey) taken as they are, with no round trip through double; other values mapped by
/// `rule`. Shared by the serial scan and the distributed one, which must agree key for key.
template <typename TupleRangeT>
inline int QueryKeyOf(const TupleRangeT& tuples, vtkIdType id, const KeyRule& rule)
{
  using ValueT = typename TupleRangeT::ComponentType;
  if constexpr (std::is_integral<ValueT>::value)
  {
    if (rule.existing)
    {
      return KeyRule::FromInteger(static_cast<ValueT>(tuples[id][rule.component]));
    }
  }
  return rule.FromValue(ScalarOf(tuples, id, rule.component));
}

/// How the query scans.
struct QueryScanSettings
{
  int axis = 1;            // 0, 1, 2: along the grid lines of image data; -1: lines along
                           // lines.direction (also used for axis scans of other datasets)
  ScanLineSettings lines;  // direction, step and spacing of line scans
  bool trilinear = true;   // line scans of image point data: interpolate, else nearest point
  bool cells = false;      // the array is cell data
};

/// Scans `array` of `input` for `pattern`, the array's values becoming keys by `rule`.
/// Grid-line scans (image data with an axis) set `grid`, `onGridLines` and the world
/// coordinates (Start, End) of each match's first and last samples: their grid points, or
/// cell centres. `progress` is asked between batches (false: stop; results.stopped).
/// Returns false with a sentence in `error` for a scan that cannot be made.
bool ScanForPattern(vtkDataSet* input, vtkDataArray* array, const QueryScanSettings& settings,
  const KeyRule& rule, const PreparedPattern& pattern, const std::function<bool(double)>& progress,
  GridLineScan& grid, bool& onGridLines, PatternScanResults& results, std::string& error);

} // namespace adapter
} // namespace sonicvolume

#endif
