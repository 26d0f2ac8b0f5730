#include "SonicQueryOutputs.h"

#include "SonicLargeArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <type_traits>

namespace sonicvolume
{
namespace adapter
{

vtkSmartPointer<vtkDataArray> WritePatternMatch(const PatternScanResults& results,
  const GridLineScan* grid, vtkIdType numTuples, KeptPatternMarks kept, std::string& error)
{
  if (results.found.size() >= static_cast<std::size_t>(VTK_INT_MAX))
  {
    error = std::to_string(results.found.size()) + " matches exceed the int range of PatternMatch.";
    return nullptr;
  }
  const vtkIdType count = static_cast<vtkIdType>(results.found.size());
  // The array is as large as the field, and its pages are what a query pays for, not the
  // matching: one byte per value up to 255 matches.
  const int markType = count <= VTK_UNSIGNED_CHAR_MAX ? VTK_UNSIGNED_CHAR
    : count <= VTK_UNSIGNED_SHORT_MAX                 ? VTK_UNSIGNED_SHORT
                                                      : VTK_INT;
  // The previous execution's array when only the filter holds it (the previous output let
  // go of it in ShallowCopy) and it fits: then only what it marked is cleared.
  vtkSmartPointer<vtkDataArray> marks = kept.array;
  const bool reuse = marks && marks->GetReferenceCount() == 2 && marks->GetDataType() == markType &&
    marks->GetNumberOfTuples() == numTuples && marks->GetNumberOfComponents() == 1;
  if (!reuse)
  {
    kept.array = nullptr;
    if (markType == VTK_UNSIGNED_CHAR)
    {
      marks = NewLargeArray<vtkUnsignedCharArray>("PatternMatch", numTuples, true);
    }
    else if (markType == VTK_UNSIGNED_SHORT)
    {
      marks = NewLargeArray<vtkUnsignedShortArray>("PatternMatch", numTuples, true);
    }
    else
    {
      marks = NewLargeArray<vtkIntArray>("PatternMatch", numTuples, true);
    }
  }
  if (!marks)
  {
    error = "cannot allocate PatternMatch for " + std::to_string(numTuples) + " values.";
    return nullptr;
  }
  // A new array starts zeroed (untouched pages); a reused one is cleared where it was marked,
  // or wholly when its marks were not recorded.
  const bool clearAll = reuse && kept.allDirty;
  kept.allDirty = !grid; // line scans do not record their runs
  MarkSummary summary;
  const auto writeMarks = [&](auto* mark) {
    using MarkT = std::remove_pointer_t<decltype(mark)>;
    if (clearAll)
    {
      vtkSMPTools::Fill(mark, mark + numTuples, MarkT(0));
    }
    else if (reuse)
    {
      for (const auto& run : kept.runs)
      {
        for (vtkIdType i = 0; i < run[2]; ++i)
        {
          mark[run[0] + i * run[1]] = 0;
        }
      }
    }
    kept.runs.clear();
    std::vector<MarkedRun> runs;
    summary = MarkMatches(results, grid, mark, numTuples, runs);
    kept.runs.reserve(runs.size());
    for (const MarkedRun& r : runs)
    {
      kept.runs.push_back({ r.first, r.stride, r.count });
    }
  };
  if (auto* bytes = vtkUnsignedCharArray::FastDownCast(marks))
  {
    writeMarks(bytes->GetPointer(0));
  }
  else if (auto* shorts = vtkUnsignedShortArray::FastDownCast(marks))
  {
    writeMarks(shorts->GetPointer(0));
  }
  else
  {
    writeMarks(vtkIntArray::FastDownCast(marks)->GetPointer(0));
  }
  marks->Modified(); // a reused array's cached range must not survive the new marks
  // Known without a pass: 0 wherever nothing matched, ids up to the largest one written.
  SetKnownRange(marks, summary.markedSamples < numTuples ? 0.0 : 1.0,
    static_cast<double>(summary.largestId));
  kept.array = marks;
  return marks;
}

void WriteMatchRecords(const PatternScanResults& results, std::size_t patternLength,
  bool runLengths, vtkTable* table, vtkPolyData* segments)
{
  // Allocated once and filled in parallel.
  const vtkIdType count = static_cast<vtkIdType>(results.found.size());
  const auto column = [count](auto* array, const char* name, int components) {
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(count);
  };
  vtkNew<vtkIntArray> idColumn;
  column(idColumn.Get(), "MatchId", 1);
  vtkNew<vtkIdTypeArray> rayColumn;
  column(rayColumn.Get(), "RayIndex", 1);
  vtkNew<vtkIdTypeArray> firstColumn;
  column(firstColumn.Get(), "FirstSample", 1);
  vtkNew<vtkIdTypeArray> lastColumn;
  column(lastColumn.Get(), "LastSample", 1);
  vtkNew<vtkDoubleArray> startColumn;
  column(startColumn.Get(), "Start", 3);
  vtkNew<vtkDoubleArray> endColumn;
  column(endColumn.Get(), "End", 3);
  vtkNew<vtkStringArray> keysColumn;
  keysColumn->SetName("Keys");
  keysColumn->SetNumberOfValues(count);
  vtkNew<vtkStringArray> notesColumn;
  notesColumn->SetName("Notes");
  notesColumn->SetNumberOfValues(count);
  vtkNew<vtkStringArray> lengthsColumn;
  lengthsColumn->SetName("RunLengths");
  lengthsColumn->SetNumberOfValues(runLengths ? count : 0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(2 * count);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(count + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(2 * count);
  vtkNew<vtkIntArray> segmentIds;
  column(segmentIds.Get(), "MatchId", 1);
  vtkNew<vtkIdTypeArray> segmentRays;
  column(segmentRays.Get(), "RayIndex", 1);
  double* pointData = static_cast<vtkDoubleArray*>(points->GetData())->GetPointer(0);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkStdString* keyText = keysColumn->GetPointer(0);
  vtkStdString* noteText = notesColumn->GetPointer(0);
  vtkStdString* lengthText = runLengths ? lengthsColumn->GetPointer(0) : nullptr;
  off[count] = 2 * count;
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    std::vector<int> keys(patternLength);
    for (vtkIdType n = begin; n < end; ++n)
    {
      const FoundMatch& f = results.found[static_cast<std::size_t>(n)];
      const int id = static_cast<int>(n) + 1;
      const int* k = results.KeysOf(f);
      keys.assign(k, k + patternLength);
      idColumn->SetValue(n, id);
      rayColumn->SetValue(n, f.ray);
      firstColumn->SetValue(n, f.firstSample);
      lastColumn->SetValue(n, f.lastSample);
      startColumn->SetTypedTuple(n, f.start);
      endColumn->SetTypedTuple(n, f.end);
      keyText[n] = KeysToString(keys); // distinct elements: no race
      noteText[n] = KeysToNoteNames(keys);
      if (runLengths)
      {
        const std::int64_t* l = results.LengthsOf(f);
        std::string text;
        for (std::size_t j = 0; j < patternLength; ++j)
        {
          text += (j > 0 ? " " : "") + std::to_string(l[j]);
        }
        lengthText[n] = text; // distinct elements: no race
      }
      std::copy(f.start, f.start + 3, pointData + 6 * n);
      std::copy(f.end, f.end + 3, pointData + 6 * n + 3);
      off[n] = 2 * n;
      conn[2 * n] = 2 * n;
      conn[2 * n + 1] = 2 * n + 1;
      segmentIds->SetValue(n, id);
      segmentRays->SetValue(n, f.ray);
    }
  });
  keysColumn->DataChanged();
  notesColumn->DataChanged();
  vtkNew<vtkCellArray> lineCells;
  lineCells->SetData(offsets, connectivity);

  table->AddColumn(idColumn);
  table->AddColumn(rayColumn);
  table->AddColumn(firstColumn);
  table->AddColumn(lastColumn);
  table->AddColumn(startColumn);
  table->AddColumn(endColumn);
  table->AddColumn(keysColumn);
  table->AddColumn(notesColumn);
  if (runLengths)
  {
    lengthsColumn->DataChanged();
    table->AddColumn(lengthsColumn);
  }

  segments->SetPoints(points);
  segments->SetLines(lineCells);
  segments->GetCellData()->AddArray(segmentIds);
  segments->GetCellData()->AddArray(segmentRays);
}

void WriteMatchedVoxels(const PatternScanResults& results, const double pad[3],
  const double bounds[6], vtkPolyData* boxes)
{
  const vtkIdType count = static_cast<vtkIdType>(results.found.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(8 * count);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(6 * count + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(24 * count);
  vtkNew<vtkIntArray> ids;
  ids->SetName("MatchId");
  ids->SetNumberOfTuples(6 * count);
  double* xyz = static_cast<vtkDoubleArray*>(points->GetData())->GetPointer(0);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  // The corners of a box, bit c of corner k choosing the high end of axis c, and its six faces
  // (outward: counter-clockwise seen from outside).
  static const int faces[6][4] = { { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 },
    { 2, 6, 7, 3 }, { 0, 2, 3, 1 }, { 4, 5, 7, 6 } };
  off[6 * count] = 24 * count;
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType n = begin; n < end; ++n)
    {
      const FoundMatch& f = results.found[static_cast<std::size_t>(n)];
      double lo[3], hi[3];
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::max(std::min(f.start[c], f.end[c]) - pad[c], bounds[2 * c]);
        hi[c] = std::min(std::max(f.start[c], f.end[c]) + pad[c], bounds[2 * c + 1]);
      }
      for (int k = 0; k < 8; ++k)
      {
        for (int c = 0; c < 3; ++c)
        {
          xyz[3 * (8 * n + k) + c] = (k >> c) & 1 ? hi[c] : lo[c];
        }
      }
      for (int q = 0; q < 6; ++q)
      {
        off[6 * n + q] = 24 * n + 4 * q;
        for (int v = 0; v < 4; ++v)
        {
          conn[24 * n + 4 * q + v] = 8 * n + faces[q][v];
        }
        ids->SetValue(6 * n + q, static_cast<int>(n) + 1);
      }
    }
  });
  vtkNew<vtkCellArray> quads;
  quads->SetData(offsets, connectivity);
  boxes->SetPoints(points);
  boxes->SetPolys(quads);
  boxes->GetCellData()->AddArray(ids);
}

void WritePatternRecord(const std::vector<int>& pattern, vtkIdType matches, vtkFieldData* fieldData)
{
  vtkNew<vtkIntArray> patternArray;
  patternArray->SetName("NotePattern_Keys");
  for (int k : pattern)
  {
    patternArray->InsertNextValue(k);
  }
  fieldData->AddArray(patternArray);
  vtkNew<vtkIdTypeArray> countArray;
  countArray->SetName("NotePattern_NumberOfMatches");
  countArray->InsertNextValue(matches);
  fieldData->AddArray(countArray);
}

} // namespace adapter
} // namespace sonicvolume
