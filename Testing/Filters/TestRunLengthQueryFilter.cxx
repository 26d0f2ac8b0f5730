// VTK-level tests of run-length (gradient) queries in vtkNotePatternQuery (issue 16): a field
// with a planted slow ramp (C4 D4 E4, each note held over 8 samples) and a planted fast one
// (the same notes, 2 samples each). A "slow" query (HeldAtLeast, or {6,} on each note) finds
// the slow ramp and not the fast one, a "fast" query the reverse, in every match mode, with
// the match positions, PatternMatch and the RunLengths column asserted; malformed bounds give
// the parser's message through the error macros and PatternError.
#include "vtkNotePatternQuery.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include "SonicMessageLog.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace
{
// 40 x 6 points, scanned along X: ray j is row j. Background 50, 51 alternating (one-sample
// runs of keys far below the pattern, so no mode or tolerance used here matches them).
constexpr int NX = 40, NY = 6;
constexpr int SlowRow = 1, SlowFirst = 4, SlowHeld = 8; // C4 D4 E4 over x = 4 .. 27
constexpr int FastRow = 3, FastFirst = 10, FastHeld = 2; // C4 D4 E4 over x = 10 .. 15
const int Ramp[3] = { 60, 62, 64 };

vtkSmartPointer<vtkImageData> RampField()
{
  std::vector<int> keys(NX * NY);
  for (int j = 0; j < NY; ++j)
  {
    for (int i = 0; i < NX; ++i)
    {
      keys[i + NX * j] = 50 + i % 2;
    }
  }
  for (int n = 0; n < 3; ++n)
  {
    for (int s = 0; s < SlowHeld; ++s)
    {
      keys[SlowFirst + n * SlowHeld + s + NX * SlowRow] = Ramp[n];
    }
    for (int s = 0; s < FastHeld; ++s)
    {
      keys[FastFirst + n * FastHeld + s + NX * FastRow] = Ramp[n];
    }
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(NX, NY, 1);
  vtkNew<vtkIntArray> array;
  array->SetName("MIDIKey");
  for (int k : keys)
  {
    array->InsertNextValue(k);
  }
  image->GetPointData()->AddArray(array);
  return image;
}

struct RampQuery
{
  vtkNew<vtkNotePatternQuery> Filter;
  vtkNew<SonicMessageLog> Log;
  vtkSmartPointer<vtkImageData> Field = RampField();
  RampQuery()
  {
    this->Log->Watch(this->Filter);
    this->Filter->SetInputData(this->Field);
    this->Filter->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MIDIKey");
    this->Filter->SetScanDirection(vtkNotePatternQuery::X);
  }
  vtkTable* Run(const char* pattern)
  {
    this->Log->Errors.clear();
    this->Log->Warnings.clear();
    this->Filter->SetPattern(pattern);
    this->Filter->Update();
    return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(1));
  }
  // (RayIndex, FirstSample, LastSample) of every match, in order.
  std::vector<std::vector<vtkIdType>> Matches(const char* pattern)
  {
    vtkTable* t = this->Run(pattern);
    std::vector<std::vector<vtkIdType>> out;
    for (vtkIdType r = 0; t && r < t->GetNumberOfRows(); ++r)
    {
      out.push_back({ t->GetValueByName(r, "RayIndex").ToTypeInt64(),
        t->GetValueByName(r, "FirstSample").ToTypeInt64(),
        t->GetValueByName(r, "LastSample").ToTypeInt64() });
    }
    return out;
  }
};

using Records = std::vector<std::vector<vtkIdType>>;
const Records Slow = { { SlowRow, SlowFirst, SlowFirst + 3 * SlowHeld - 1 } };
const Records Fast = { { FastRow, FastFirst, FastFirst + 3 * FastHeld - 1 } };
const Records Both = { Slow[0], Fast[0] }; // ray order: row 1 before row 3
} // namespace

TEST(RunLengthQuery, SlowQueryFindsTheSlowRampOnlyAndFastTheFastOnly)
{
  RampQuery q;
  // Control: without bounds the same notes are found on both rows.
  EXPECT_EQ(q.Matches("C4 D4 E4"), Both) << q.Log->All();
  // Per-note bounds; 6 lies between the fast (2) and slow (8) holds, 3 just above the fast.
  EXPECT_EQ(q.Matches("C4{6,} D4{6,} E4{6,}"), Slow) << q.Log->All();
  EXPECT_EQ(q.Matches("C4{,3} D4{,3} E4{,3}"), Fast) << q.Log->All();
  // The boundaries themselves: exactly the held length matches, one more or less does not.
  EXPECT_EQ(q.Matches("C4{8} D4{8} E4{8}"), Slow);
  EXPECT_EQ(q.Matches("C4{2} D4{2} E4{2}"), Fast);
  EXPECT_TRUE(q.Matches("C4{9,} D4 E4").empty());
  EXPECT_TRUE(q.Matches("C4 D4{3,7} E4").empty());
  // Filter-wide bounds for every note without its own.
  q.Filter->SetHeldAtLeast(6);
  EXPECT_EQ(q.Matches("C4 D4 E4"), Slow) << q.Log->All();
  EXPECT_EQ(q.Matches("C4 D4{,2} E4"), Records{}); // a note's own bound wins: D4 fast only
  q.Filter->SetHeldAtLeast(0);
  q.Filter->SetHeldAtMost(3);
  EXPECT_EQ(q.Matches("C4 D4 E4"), Fast) << q.Log->All();
  q.Filter->SetHeldAtMost(0);
  EXPECT_EQ(q.Matches("C4 D4 E4"), Both); // back to the defaults: no bound
}

TEST(RunLengthQuery, BoundsHoldInEveryMatchMode)
{
  RampQuery q;
  // Transposed: the same intervals (+2 +2) from another start key; tolerance (Shift-And).
  q.Filter->SetMatchMode(vtkNotePatternQuery::TRANSPOSED);
  EXPECT_EQ(q.Matches("G4{6,} A4{6,} B4{6,}"), Slow) << q.Log->All();
  EXPECT_EQ(q.Matches("G4{,3} A4{,3} B4{,3}"), Fast) << q.Log->All();
  // A one-note transposed pattern: any run at least 6 samples long, i.e. the slow notes.
  EXPECT_EQ(q.Matches("C4{6,}"), (Records{ { SlowRow, 4, 11 }, { SlowRow, 12, 19 }, { SlowRow, 20, 27 } }))
    << q.Log->All();
  q.Filter->SetTolerance(1);
  EXPECT_EQ(q.Matches("G4{6,} A#4{6,} C5{6,}"), Slow) << q.Log->All(); // intervals +3 +2 within 1
  q.Filter->SetMatchMode(vtkNotePatternQuery::EXACT);
  EXPECT_EQ(q.Matches("C#4{6,} D4{6,} D#4{6,}"), Slow) << q.Log->All(); // each within 1
  EXPECT_EQ(q.Matches("C#4{,3} D4{,3} D#4{,3}"), Fast) << q.Log->All();
}

TEST(RunLengthQuery, HighlightAndReportedRunLengths)
{
  RampQuery q;
  q.Filter->SetHeldAtLeast(6);
  vtkTable* t = q.Run("C4 D4 E4");
  ASSERT_EQ(t->GetNumberOfRows(), 1);
  // Default: the table keeps its columns (no RunLengths): default outputs are unchanged.
  EXPECT_EQ(t->GetColumnByName("RunLengths"), nullptr);
  EXPECT_EQ(t->GetNumberOfColumns(), 8);
  // PatternMatch: 1 on the slow ramp's 24 samples, 0 elsewhere (the fast ramp included).
  vtkDataArray* marks =
    vtkDataSet::SafeDownCast(q.Filter->GetOutputDataObject(0))->GetPointData()->GetArray("PatternMatch");
  ASSERT_NE(marks, nullptr);
  for (int j = 0; j < NY; ++j)
  {
    for (int i = 0; i < NX; ++i)
    {
      const bool slow = j == SlowRow && i >= SlowFirst && i < SlowFirst + 3 * SlowHeld;
      ASSERT_EQ(marks->GetTuple1(i + NX * j), slow ? 1.0 : 0.0) << "at " << i << ", " << j;
    }
  }
  EXPECT_STREQ(q.Filter->GetPatternNotes(), "C4{6,} D4{6,} E4{6,}");
  q.Filter->SetReportRunLengths(true);
  q.Filter->SetHeldAtLeast(0);
  t = q.Run("C4 D4 E4");
  ASSERT_EQ(t->GetNumberOfRows(), 2);
  EXPECT_EQ(t->GetValueByName(0, "RunLengths").ToString(), "8 8 8");
  EXPECT_EQ(t->GetValueByName(1, "RunLengths").ToString(), "2 2 2");
}

TEST(RunLengthQuery, LineScanSamplesAreSteps)
{
  // Arbitrary lines along +x with Step Size 0.5: a sample is a step, so a note held over 8
  // grid points lasts 16 samples (the nearest point of each step; existing keys are never
  // interpolated). {16} finds the slow ramp, {17,} nothing.
  RampQuery q;
  q.Filter->SetScanDirection(vtkNotePatternQuery::ARBITRARY);
  q.Filter->SetDirection(1.0, 0.0, 0.0);
  q.Filter->SetStepSize(0.5);
  q.Filter->SetReportRunLengths(true);
  vtkTable* t = q.Run("C4 D4{16} E4");
  ASSERT_EQ(t->GetNumberOfRows(), 1) << q.Log->All();
  EXPECT_EQ(t->GetValueByName(0, "RunLengths").ToString(), "16 16 16");
  double start[3];
  vtkDoubleArray::SafeDownCast(t->GetColumnByName("Start"))->GetTypedTuple(0, start);
  EXPECT_DOUBLE_EQ(start[1], SlowRow); // on the slow row
  EXPECT_DOUBLE_EQ(start[0], SlowFirst - 0.5); // the first step whose nearest point is x = 4
  EXPECT_EQ(q.Run("C4 D4{17,} E4")->GetNumberOfRows(), 0);
}

TEST(RunLengthQuery, MalformedBoundsGiveTheParserMessage)
{
  RampQuery q;
  q.Run("C4 D4{3,1} E4");
  EXPECT_TRUE(q.Log->HasError(
    "run-length bounds '{3,1}' of 'D4{3,1}' at token 2 (character 4): the minimum 3 exceeds the maximum 1"))
    << q.Log->All();
  // PatternError (the dock's information property) says the same without an execution.
  q.Filter->SetPattern("C4{x}");
  EXPECT_NE(std::string(q.Filter->GetPatternError()).find("the bound 'x' is not a number of samples"),
    std::string::npos)
    << q.Filter->GetPatternError();
  q.Filter->SetPattern("C4{-1}");
  EXPECT_NE(std::string(q.Filter->GetPatternError()).find("is negative"), std::string::npos);
  q.Filter->SetPattern("C4 D4 E4");
  EXPECT_STREQ(q.Filter->GetPatternError(), "");
  q.Filter->SetHeldAtLeast(9);
  q.Filter->SetHeldAtMost(4);
  EXPECT_NE(std::string(q.Filter->GetPatternError()).find("Held At Least (9) and Held At Most (4)"),
    std::string::npos)
    << q.Filter->GetPatternError();
  q.Run("C4 D4 E4");
  EXPECT_TRUE(q.Log->HasError("Held At Least (9)")) << q.Log->All();
}
