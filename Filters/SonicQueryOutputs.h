// Private to the SonicVolume::Filters module: the outputs of Note Pattern Query (the
// PatternMatch highlight array, the match table and segments, the field-data record) written
// from the core's PatternScanResults.
#ifndef SonicQueryOutputs_h
#define SonicQueryOutputs_h

#include "PatternScan.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkPolyData;
class vtkTable;

namespace sonicvolume
{
namespace adapter
{

/// The filter's kept PatternMatch array between executions, and the samples it marked as
/// runs (first id, stride, count) so that only those are cleared; allDirty when they were not
/// recorded (line scans).
struct KeptPatternMarks
{
  vtkSmartPointer<vtkDataArray>& array;
  std::vector<std::array<vtkIdType, 3>>& runs;
  bool& allDirty;
};

/// PatternMatch: the match id (1..count) of each of the `numTuples` values, 0 for none, in the
/// smallest unsigned type that holds the largest id (one byte up to 255 matches). The kept
/// array is reused when only the filter holds it and it fits (then only what it marked is
/// cleared); it becomes the kept array. grid: the grid lines of an axis scan, or null for a
/// line scan. Null with a message when the memory cannot be had.
vtkSmartPointer<vtkDataArray> WritePatternMatch(const PatternScanResults& results,
  const GridLineScan* grid, vtkIdType numTuples, KeptPatternMarks kept, std::string& error);

/// The match table (MatchId, RayIndex, FirstSample, LastSample, Start, End, Keys, Notes, and
/// with runLengths the RunLengths the results recorded) and the segments (one line Start ->
/// End per match, cell data MatchId and RayIndex).
void WriteMatchRecords(const PatternScanResults& results, std::size_t patternLength,
  bool runLengths, vtkTable* table, vtkPolyData* segments);

/// The matched voxels for showing the matches: per match one box (six quads, cell data MatchId)
/// from its Start - pad to its End + pad on each axis, clipped to `bounds`. With pad the grid
/// spacing, for a scan along X, Y or Z of image data, the box is the union of the cells that
/// touch the match's samples (what a threshold of PatternMatch > 0 keeps), made in time linear
/// in the matches instead of the cells of the whole field.
void WriteMatchedVoxels(const PatternScanResults& results, const double pad[3],
  const double bounds[6], vtkPolyData* boxes);

/// NotePattern_Keys and NotePattern_NumberOfMatches.
void WritePatternRecord(const std::vector<int>& pattern, vtkIdType matches, vtkFieldData* fieldData);

} // namespace adapter
} // namespace sonicvolume

#endif
