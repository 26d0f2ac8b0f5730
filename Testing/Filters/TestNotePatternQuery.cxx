// VTK-level tests of vtkNotePatternQuery: patterns planted in synthetic fields are found
// exactly where planted and only there, in every scan direction (grid lines along X, Y, Z,
// arbitrary lines through image data, probe lines through an unstructured grid), in every
// match mode, with the minimum run length; PatternMatch marks exactly the planted voxels; and
// bad input gives a clear error or warning.
//
// The mapping used throughout is chromatic, four octaves from key 48 over the custom range
// [0, 48]: degree n covers [n, n + 1), so the value key - 48 + 0.5 maps to `key` with half a
// degree of margin on either side (no rounding question). The background key is
// 50 + (i + j + k) mod 3: along any axis or diagonal its runs are one sample long with
// intervals +1 +1 -2 (or +2 -1 -1), keys far below the pattern C4 E4 G4 = 60 64 67
// (intervals +4 +3), so no mode used here (tolerance <= 2) finds the pattern in it.
#include "vtkMIDIField.h"
#include "vtkMIDIMapping.h"
#include "vtkNotePatternQuery.h"

#include "vtkAppendFilter.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSignedCharArray.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkThreshold.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include "SonicMessageLog.h"

#include <set>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
constexpr int Tonic = 48;
const std::vector<int> Triad = { 60, 64, 67 };

float ValueOfKey(int key)
{
  return static_cast<float>(key - Tonic) + 0.5f;
}


// Keys on a grid of samples (points, or cells when the image is built with cell data), with
// the planted samples remembered.
struct Grid
{
  int N[3];
  std::vector<int> Keys;
  std::map<vtkIdType, int> Planted; // sample id -> index of the plant (0, 1, ...)
  int Plants = 0;

  Grid(int nx, int ny, int nz)
    : N{ nx, ny, nz }
  {
    Keys.resize(static_cast<std::size_t>(nx) * ny * nz);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          Keys[Id(i, j, k)] = 50 + (i + j + k) % 3;
  }
  vtkIdType Id(int i, int j, int k) const
  {
    return i + static_cast<vtkIdType>(N[0]) * (j + static_cast<vtkIdType>(N[1]) * k);
  }
  // Plants `seq` from (i, j, k) on, one sample per key, stepping by (di, dj, dk).
  std::vector<vtkIdType> Plant(int i, int j, int k, int di, int dj, int dk, const std::vector<int>& seq)
  {
    std::vector<vtkIdType> ids;
    for (std::size_t s = 0; s < seq.size(); ++s)
    {
      const vtkIdType id = Id(i + di * int(s), j + dj * int(s), k + dk * int(s));
      Keys[id] = seq[s];
      Planted[id] = Plants;
      ids.push_back(id);
    }
    ++Plants;
    return ids;
  }
  std::vector<vtkIdType> PlantAlong(int axis, int i, int j, int k, const std::vector<int>& seq)
  {
    return Plant(i, j, k, axis == 0, axis == 1, axis == 2, seq);
  }
};

// Image data with the grid's keys as values "f" (float, mapped) and keys "MIDIKey" (int), on
// points or cells. Extent starts at (-1, 0, 2), origin (1, 2, 3), so ids and world
// coordinates are not trivially the same.
vtkSmartPointer<vtkImageData> MakeImage(const Grid& g, bool cells = false,
  const double spacing[3] = nullptr, bool shifted = true)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  const int e0[3] = { shifted ? -1 : 0, 0, shifted ? 2 : 0 };
  const int add = cells ? 1 : 0;
  image->SetExtent(e0[0], e0[0] + g.N[0] - 1 + add, e0[1], e0[1] + g.N[1] - 1 + add, e0[2],
    e0[2] + g.N[2] - 1 + add);
  if (shifted)
  {
    image->SetOrigin(1.0, 2.0, 3.0);
  }
  const double one[3] = { 1.0, 1.0, 1.0 };
  image->SetSpacing(spacing ? spacing : one);
  vtkNew<vtkFloatArray> f;
  f->SetName("f");
  vtkNew<vtkIntArray> keys;
  keys->SetName("MIDIKey");
  for (int k : g.Keys)
  {
    f->InsertNextValue(ValueOfKey(k));
    keys->InsertNextValue(k);
  }
  vtkDataSetAttributes* attributes = cells ? static_cast<vtkDataSetAttributes*>(image->GetCellData())
                                           : static_cast<vtkDataSetAttributes*>(image->GetPointData());
  attributes->AddArray(f);
  attributes->AddArray(keys);
  return image;
}

struct Query
{
  vtkNew<vtkNotePatternQuery> Filter;
  vtkNew<SonicMessageLog> Log;
  Query()
  {
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Log);
    this->Filter->AddObserver(vtkCommand::WarningEvent, this->Log);
    vtkMIDIMapping* m = this->Filter->GetMapping();
    m->SetScale(vtkMIDIMapping::CHROMATIC);
    m->SetOctaves(4);
    m->SetTonicKey(Tonic);
    m->SetUseCustomRange(true);
    m->SetCustomRange(0.0, 48.0);
  }
  // Runs the query; the association of the array follows `cells`.
  void Run(vtkDataObject* input, const char* array = "f", bool cells = false)
  {
    this->Log->Errors.clear();
    this->Log->Warnings.clear();
    this->Filter->SetInputData(input);
    this->Filter->Modified(); // re-execute even if nothing changed (e.g. a file vanished)
    this->Filter->SetInputArrayToProcess(0, 0, 0,
      cells ? vtkDataObject::FIELD_ASSOCIATION_CELLS : vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
    this->Filter->Update();
  }
  vtkDataSet* Output() { return vtkDataSet::SafeDownCast(this->Filter->GetOutputDataObject(0)); }
  vtkTable* Table() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(1)); }
  vtkPolyData* Segments() { return vtkPolyData::SafeDownCast(this->Filter->GetOutputDataObject(2)); }
  vtkPolyData* Voxels() { return vtkPolyData::SafeDownCast(this->Filter->GetOutputDataObject(3)); }
  std::vector<int> Marks(bool cells = false)
  {
    vtkDataSetAttributes* a = cells ? static_cast<vtkDataSetAttributes*>(this->Output()->GetCellData())
                                    : static_cast<vtkDataSetAttributes*>(this->Output()->GetPointData());
    // The smallest unsigned type that holds the largest match id (or int).
    vtkDataArray* m = a->GetArray("PatternMatch");
    std::vector<int> out;
    EXPECT_NE(m, nullptr) << "no PatternMatch array";
    if (m)
    {
      const vtkIdType n = this->Matches();
      const int expected = n <= VTK_UNSIGNED_CHAR_MAX ? VTK_UNSIGNED_CHAR
        : n <= VTK_UNSIGNED_SHORT_MAX                 ? VTK_UNSIGNED_SHORT
                                                      : VTK_INT;
      EXPECT_EQ(m->GetDataType(), expected) << "PatternMatch type for " << n << " matches";
      // The filter hands PatternMatch's range to VTK's cache: it must be the scanned one.
      vtkSmartPointer<vtkDataArray> fresh = vtk::TakeSmartPointer(m->NewInstance());
      fresh->DeepCopy(m);
      double cached[2], scanned[2];
      m->GetRange(cached, 0);
      fresh->GetRange(scanned, 0);
      EXPECT_EQ(cached[0], scanned[0]) << "cached PatternMatch minimum";
      EXPECT_EQ(cached[1], scanned[1]) << "cached PatternMatch maximum";
    }
    for (vtkIdType i = 0; m && i < m->GetNumberOfTuples(); ++i)
      out.push_back(static_cast<int>(m->GetTuple1(i)));
    return out;
  }
  vtkIdType Matches() { return this->Table() ? this->Table()->GetNumberOfRows() : -1; }
  std::string Cell(const char* column, vtkIdType row)
  {
    return this->Table()->GetValueByName(row, column).ToString();
  }
  vtkIdType IdCell(const char* column, vtkIdType row)
  {
    return this->Table()->GetValueByName(row, column).ToTypeInt64();
  }
  void Point(const char* column, vtkIdType row, double x[3])
  {
    vtkDoubleArray::SafeDownCast(this->Table()->GetColumnByName(column))->GetTypedTuple(row, x);
  }
};

// PatternMatch is `id` on exactly the given samples and 0 elsewhere.
::testing::AssertionResult MarksAre(const std::vector<int>& marks, const std::map<vtkIdType, int>& expected)
{
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(marks.size()); ++i)
  {
    const auto it = expected.find(i);
    const int want = it == expected.end() ? 0 : it->second;
    if (marks[i] != want)
    {
      return ::testing::AssertionFailure() << "PatternMatch[" << i << "] = " << marks[i] << ", expected " << want;
    }
  }
  return ::testing::AssertionSuccess();
}

std::map<vtkIdType, int> WithId(const std::vector<vtkIdType>& ids, int id)
{
  std::map<vtkIdType, int> m;
  for (vtkIdType i : ids)
    m[i] = id;
  return m;
}

// World coordinates of sample (i, j, k) of MakeImage(shifted) with the given spacing.
void WorldOf(int i, int j, int k, const double spacing[3], bool cells, double x[3])
{
  const double h = cells ? 0.5 : 0.0;
  x[0] = 1.0 + (i - 1 + h) * spacing[0];
  x[1] = 2.0 + (j + 0 + h) * spacing[1];
  x[2] = 3.0 + (k + 2 + h) * spacing[2];
}

void ExpectNear3(const double a[3], const double b[3], const char* what)
{
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(a[c], b[c], 1e-9) << what << " component " << c;
}

const double Spacing[3] = { 0.5, 1.0, 2.0 };
} // namespace

TEST(NotePatternQuery, GridLinesFindThePlantExactlyInEachAxis)
{
  // A run-length pattern: C4 twice, E4 three times, G4 once; six voxels, three runs.
  const std::vector<int> seq = { 60, 60, 64, 64, 64, 67 };
  for (int axis = 0; axis < 3; ++axis)
  {
    Grid g(9, 8, 7);
    const int at[3] = { axis == 0 ? 1 : 2, axis == 1 ? 1 : 3, axis == 2 ? 0 : 4 };
    const auto planted = g.PlantAlong(axis, at[0], at[1], at[2], seq);
    auto image = MakeImage(g, false, Spacing);
    for (int scan = 0; scan < 3; ++scan)
    {
      Query q;
      q.Filter->SetScanDirection(scan);
      q.Run(image);
      ASSERT_TRUE(q.Log->Errors.empty()) << q.Log->All();
      if (scan != axis)
      {
        // Scans across the plant see one planted key per ray: no match anywhere.
        EXPECT_EQ(q.Matches(), 0) << "axis " << axis << " scan " << scan;
        EXPECT_TRUE(MarksAre(q.Marks(), {}));
        continue;
      }
      ASSERT_EQ(q.Matches(), 1) << "axis " << axis;
      EXPECT_EQ(q.Filter->GetNumberOfMatches(), 1);
      // Ray index: the first of the two other axes runs fastest.
      const int u = axis == 0 ? 1 : 0;
      const int v = axis == 2 ? 1 : 2;
      EXPECT_EQ(q.IdCell("RayIndex", 0), at[u] + g.N[u] * at[v]);
      EXPECT_EQ(q.IdCell("MatchId", 0), 1);
      EXPECT_EQ(q.IdCell("FirstSample", 0), at[axis]);
      EXPECT_EQ(q.IdCell("LastSample", 0), at[axis] + 5);
      EXPECT_EQ(q.Cell("Keys", 0), "60 64 67");
      EXPECT_EQ(q.Cell("Notes", 0), "C4 E4 G4");
      double start[3], end[3], want[3];
      q.Point("Start", 0, start);
      q.Point("End", 0, end);
      WorldOf(at[0], at[1], at[2], Spacing, false, want);
      ExpectNear3(start, want, "Start");
      WorldOf(at[0] + 5 * (axis == 0), at[1] + 5 * (axis == 1), at[2] + 5 * (axis == 2), Spacing, false, want);
      ExpectNear3(end, want, "End");
      EXPECT_TRUE(MarksAre(q.Marks(), WithId(planted, 1)));
      // The segment output: one line from Start to End.
      vtkPolyData* seg = q.Segments();
      ASSERT_EQ(seg->GetNumberOfLines(), 1);
      double p[3];
      seg->GetPoint(0, p);
      ExpectNear3(p, start, "segment start");
      seg->GetPoint(1, p);
      ExpectNear3(p, end, "segment end");
      EXPECT_EQ(vtkIntArray::SafeDownCast(seg->GetCellData()->GetArray("MatchId"))->GetValue(0), 1);
      // Highlighted by default, the input's arrays kept.
      EXPECT_STREQ(q.Output()->GetPointData()->GetScalars()->GetName(), "PatternMatch");
      EXPECT_NE(q.Output()->GetPointData()->GetArray("f"), nullptr);
      EXPECT_EQ(vtkIntArray::SafeDownCast(q.Output()->GetFieldData()->GetArray("NotePattern_Keys"))->GetValue(2), 67);
    }
  }
}

TEST(NotePatternQuery, MatchModesFindExactlyTheirPlants)
{
  // Four rays along Y, each with one plant; the ground truth per mode worked out by hand
  // (intervals of the pattern: +4 +3).
  Grid g(6, 9, 5);
  const auto exact = g.PlantAlong(1, 0, 2, 0, { 60, 64, 67 });      // the pattern itself
  const auto transposed = g.PlantAlong(1, 2, 1, 1, { 62, 66, 69 }); // +2: intervals +4 +3
  const auto nearby = g.PlantAlong(1, 4, 3, 2, { 61, 63, 67 });     // notes within 1; intervals +2 +4
  const auto decoy = g.PlantAlong(1, 1, 5, 4, { 60, 64, 69 });      // last note 2 off; +4 +5
  auto image = MakeImage(g);
  struct Case
  {
    int mode, tolerance;
    std::vector<const std::vector<vtkIdType>*> found;
  };
  const std::vector<Case> cases = {
    { vtkNotePatternQuery::EXACT, 0, { &exact } },
    { vtkNotePatternQuery::EXACT, 1, { &exact, &nearby } },
    { vtkNotePatternQuery::EXACT, 2, { &exact, &transposed, &nearby, &decoy } },
    { vtkNotePatternQuery::TRANSPOSED, 0, { &exact, &transposed } },
    { vtkNotePatternQuery::TRANSPOSED, 1, { &exact, &transposed } },
    { vtkNotePatternQuery::TRANSPOSED, 2, { &exact, &transposed, &nearby, &decoy } },
  };
  for (const Case& c : cases)
  {
    Query q;
    q.Filter->SetMatchMode(c.mode);
    q.Filter->SetTolerance(c.tolerance);
    q.Run(image);
    ASSERT_TRUE(q.Log->Errors.empty()) << q.Log->All();
    ASSERT_EQ(q.Matches(), static_cast<vtkIdType>(c.found.size()))
      << "mode " << c.mode << " tolerance " << c.tolerance;
    // Ids follow the ray index (x fastest, then z): exact (ray 0) < transposed (ray 8) <
    // nearby (ray 16) < decoy (ray 25), so the k-th found plant has id k + 1.
    std::map<vtkIdType, int> expected;
    for (std::size_t k = 0; k < c.found.size(); ++k)
      for (vtkIdType id : *c.found[k])
        expected[id] = static_cast<int>(k) + 1;
    EXPECT_TRUE(MarksAre(q.Marks(), expected)) << "mode " << c.mode << " tolerance " << c.tolerance;
  }
  // The matched keys are the data's, not the pattern's.
  Query q;
  q.Filter->SetMatchMode(vtkNotePatternQuery::TRANSPOSED);
  q.Run(image);
  ASSERT_EQ(q.Matches(), 2);
  EXPECT_EQ(q.Cell("Keys", 1), "62 66 69");
  EXPECT_EQ(q.Cell("Notes", 1), "D4 F#4 A4");
}

TEST(NotePatternQuery, MinimumRunLengthIgnoresFlickers)
{
  Grid g(5, 12, 4);
  // A one-voxel flicker (65) and a one-voxel E4 inside the pattern: without the minimum run
  // length the runs are 60 64 65 64 67 and the triad is not there.
  const auto flickered = g.PlantAlong(1, 1, 2, 1, { 60, 60, 64, 65, 64, 64, 67, 67 });
  // A flicker before the pattern: runs 60 65 60 64 67, the triad from the third run on.
  const auto late = g.PlantAlong(1, 3, 1, 2, { 60, 60, 65, 60, 60, 64, 64, 67, 67 });
  auto image = MakeImage(g);
  {
    Query q;
    q.Run(image);
    ASSERT_EQ(q.Matches(), 1);
    EXPECT_EQ(q.IdCell("FirstSample", 0), 1 + 3); // the second run of 60
    EXPECT_EQ(q.IdCell("LastSample", 0), 1 + 8);
    EXPECT_TRUE(MarksAre(q.Marks(), WithId({ late.begin() + 3, late.end() }, 1)));
  }
  {
    Query q;
    q.Filter->SetMinimumRunLength(2);
    q.Run(image);
    // Every background run is one voxel long and dropped too; the flickers are dropped and
    // the 60s around the first one merge. Both matches cover all of their planted voxels,
    // the dropped flickers included.
    ASSERT_EQ(q.Matches(), 2) << q.Log->All();
    EXPECT_EQ(q.IdCell("FirstSample", 0), 2);
    EXPECT_EQ(q.IdCell("LastSample", 0), 2 + 7);
    EXPECT_EQ(q.Cell("Keys", 0), "60 64 67");
    EXPECT_EQ(q.IdCell("FirstSample", 1), 1);
    EXPECT_EQ(q.IdCell("LastSample", 1), 1 + 8);
    std::map<vtkIdType, int> expected = WithId(flickered, 1);
    for (vtkIdType id : late)
      expected[id] = 2;
    EXPECT_TRUE(MarksAre(q.Marks(), expected));
  }
  {
    Query q;
    q.Filter->SetMinimumRunLength(3); // now 60 60 and 64 64 are flickers too
    q.Run(image);
    EXPECT_EQ(q.Matches(), 0);
    EXPECT_TRUE(q.Log->HasWarning("no ray has more than"));
  }
}

TEST(NotePatternQuery, OverlappingMatchesKeepTheLowestId)
{
  Grid g(3, 9, 3);
  const auto ids = g.PlantAlong(1, 1, 2, 1, { 60, 62, 60, 62, 60 });
  Query q;
  q.Filter->SetPattern("60 62 60");
  q.Run(MakeImage(g));
  ASSERT_EQ(q.Matches(), 2);
  EXPECT_EQ(q.IdCell("FirstSample", 0), 2);
  EXPECT_EQ(q.IdCell("FirstSample", 1), 4);
  std::map<vtkIdType, int> expected = { { ids[0], 1 }, { ids[1], 1 }, { ids[2], 1 }, { ids[3], 2 }, { ids[4], 2 } };
  EXPECT_TRUE(MarksAre(q.Marks(), expected));
}

// A new pattern on the same field reuses the PatternMatch array (no one else holds it) and
// clears only what the previous pattern marked: nothing of the previous marks may survive,
// and the array must be a new one whenever an earlier output still holds the old.
TEST(NotePatternQuery, ReusedPatternMatchKeepsNoStaleMarks)
{
  Grid g(4, 9, 3);
  const auto first = g.PlantAlong(1, 1, 2, 1, { 60, 62, 64 });
  const auto second = g.PlantAlong(1, 2, 2, 2, { 65, 67, 69 });
  auto image = MakeImage(g);
  Query q;
  q.Filter->SetPattern("60 62 64");
  q.Run(image);
  ASSERT_EQ(q.Matches(), 1);
  EXPECT_TRUE(MarksAre(q.Marks(), WithId(first, 1)));
  vtkDataArray* before = q.Output()->GetPointData()->GetArray("PatternMatch");

  q.Filter->SetPattern("65 67 69");
  q.Run(image);
  ASSERT_EQ(q.Matches(), 1);
  EXPECT_EQ(q.Output()->GetPointData()->GetArray("PatternMatch"), before) << "not reused";
  EXPECT_TRUE(MarksAre(q.Marks(), WithId(second, 1)));

  // An earlier output kept by someone: the next execution must not write into its array.
  vtkSmartPointer<vtkDataArray> kept = q.Output()->GetPointData()->GetArray("PatternMatch");
  q.Filter->SetPattern("60 62 64");
  q.Run(image);
  EXPECT_NE(q.Output()->GetPointData()->GetArray("PatternMatch"), kept.Get());
  EXPECT_TRUE(MarksAre(q.Marks(), WithId(first, 1)));
  std::vector<int> keptValues;
  for (vtkIdType i = 0; i < kept->GetNumberOfTuples(); ++i)
    keptValues.push_back(static_cast<int>(kept->GetTuple1(i)));
  EXPECT_TRUE(MarksAre(keptValues, WithId(second, 1))) << "the kept output was changed";

  q.Filter->SetPattern("72 74 76"); // no match: all zero, with the first plant cleared
  q.Run(image);
  EXPECT_EQ(q.Matches(), 0);
  EXPECT_TRUE(MarksAre(q.Marks(), {}));
}

TEST(NotePatternQuery, ArbitraryAlongYEqualsTheGridLineScan)
{
  // Lines along (0, 1, 0) with the grid's spacing as Ray Spacing and Step Size run through
  // the grid lines and hit every grid point: the same matches and highlights as the Y scan,
  // with nearest and with trilinear sampling (at grid points the interpolant is the value).
  const double spacing[3] = { 0.5, 0.75, 0.5 };
  Grid g(7, 10, 6);
  g.PlantAlong(1, 2, 1, 3, { 60, 60, 64, 67, 67, 67 });
  g.PlantAlong(1, 5, 4, 0, { 60, 64, 64, 67 });
  g.PlantAlong(1, 0, 3, 5, { 62, 66, 69 }); // transposed only
  auto image = MakeImage(g, false, spacing);
  Query axis;
  axis.Run(image);
  ASSERT_EQ(axis.Matches(), 2);
  const std::vector<int> axisMarks = axis.Marks();
  for (int interpolation : { vtkNotePatternQuery::NEAREST, vtkNotePatternQuery::TRILINEAR })
  {
    Query line;
    line.Filter->SetScanDirection(vtkNotePatternQuery::ARBITRARY);
    line.Filter->SetDirection(0.0, 2.0, 0.0); // the length does not matter
    line.Filter->SetStepSize(0.75);
    line.Filter->SetRaySpacing(0.5);
    line.Filter->SetInterpolation(interpolation);
    line.Run(image);
    ASSERT_TRUE(line.Log->Errors.empty()) << line.Log->All();
    EXPECT_EQ(line.Filter->GetNumberOfRays(), 7 * 6);
    ASSERT_EQ(line.Matches(), 2) << "interpolation " << interpolation;
    EXPECT_EQ(line.Marks(), axisMarks) << "interpolation " << interpolation;
    // Same segments (the line scan orders its rays differently: compare as sets).
    std::set<std::vector<long>> a, b;
    for (vtkIdType r = 0; r < 2; ++r)
    {
      double s[3], e[3];
      axis.Point("Start", r, s);
      axis.Point("End", r, e);
      a.insert({ std::lround(s[0] * 1e6), std::lround(s[1] * 1e6), std::lround(s[2] * 1e6),
        std::lround(e[0] * 1e6), std::lround(e[1] * 1e6), std::lround(e[2] * 1e6) });
      line.Point("Start", r, s);
      line.Point("End", r, e);
      b.insert({ std::lround(s[0] * 1e6), std::lround(s[1] * 1e6), std::lround(s[2] * 1e6),
        std::lround(e[0] * 1e6), std::lround(e[1] * 1e6), std::lround(e[2] * 1e6) });
    }
    EXPECT_EQ(a, b);
  }
}

TEST(NotePatternQuery, DiagonalLinesFindADiagonalPlant)
{
  // A 2-D image; the plant runs along the diagonal (1, 1, 0). Lines along it, 1/sqrt(2) apart,
  // pass through every grid point; a step of sqrt(2) goes from grid point to grid point.
  Grid g(11, 9, 1);
  const auto planted = g.Plant(2, 1, 0, 1, 1, 0, { 60, 60, 64, 64, 64, 67 });
  auto image = MakeImage(g, false, nullptr, false);
  for (int interpolation : { vtkNotePatternQuery::NEAREST, vtkNotePatternQuery::TRILINEAR })
  {
    Query q;
    q.Filter->SetScanDirection(vtkNotePatternQuery::ARBITRARY);
    q.Filter->SetDirection(1.0, 1.0, 0.0);
    q.Filter->SetStepSize(std::sqrt(2.0));
    q.Filter->SetRaySpacing(std::sqrt(0.5));
    q.Filter->SetInterpolation(interpolation);
    q.Run(image);
    ASSERT_TRUE(q.Log->Errors.empty()) << q.Log->All();
    ASSERT_EQ(q.Matches(), 1) << "interpolation " << interpolation;
    double start[3], end[3];
    q.Point("Start", 0, start);
    q.Point("End", 0, end);
    const double s0[3] = { 2, 1, 0 }, e0[3] = { 7, 6, 0 };
    ExpectNear3(start, s0, "Start");
    ExpectNear3(end, e0, "End");
    EXPECT_EQ(q.Cell("Keys", 0), "60 64 67");
    EXPECT_TRUE(MarksAre(q.Marks(), WithId(planted, 1)));
    // The default step and spacing (the grid spacing, 1) sample the same line more finely:
    // still exactly one match, within a step of the ends.
  }
  // Rays run from low to high along Direction: reversed, the plant reads G4 E4 C4.
  Query reversed;
  reversed.Filter->SetScanDirection(vtkNotePatternQuery::ARBITRARY);
  reversed.Filter->SetDirection(-1.0, -1.0, 0.0);
  reversed.Filter->SetStepSize(std::sqrt(2.0));
  reversed.Filter->SetRaySpacing(std::sqrt(0.5));
  reversed.Run(image);
  EXPECT_EQ(reversed.Matches(), 0);
  reversed.Filter->SetPattern("G4 E4 C4");
  reversed.Run(image);
  ASSERT_EQ(reversed.Matches(), 1);
  EXPECT_TRUE(MarksAre(reversed.Marks(), WithId(planted, 1)));
}

TEST(NotePatternQuery, ProbeLinesThroughAnUnstructuredGridAgreeWithTheImage)
{
  const double spacing[3] = { 0.5, 0.5, 0.5 };
  Grid g(6, 9, 5);
  const auto a = g.PlantAlong(1, 1, 1, 1, { 60, 60, 64, 67 });
  const auto b = g.PlantAlong(2, 4, 6, 0, { 60, 64, 64, 67, 67 });
  auto image = MakeImage(g, false, spacing);
  vtkNew<vtkAppendFilter> toGrid;
  toGrid->SetInputData(image);
  toGrid->Update();
  vtkUnstructuredGrid* grid = toGrid->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), image->GetNumberOfPoints());
  for (int scan : { vtkNotePatternQuery::Y, vtkNotePatternQuery::Z })
  {
    const auto& plant = scan == vtkNotePatternQuery::Y ? a : b;
    Query q;
    q.Filter->SetScanDirection(scan);
    // Lines through the grid lines, a step per grid spacing: every sample is a grid point,
    // where the interpolant is the point's value.
    q.Filter->SetStepSize(0.5);
    q.Filter->SetRaySpacing(0.5);
    q.Run(grid);
    ASSERT_TRUE(q.Log->Errors.empty()) << q.Log->All();
    ASSERT_EQ(q.Matches(), 1) << "scan " << scan;
    EXPECT_TRUE(MarksAre(q.Marks(), WithId(plant, 1))) << "scan " << scan;
    Query ref;
    ref.Filter->SetScanDirection(scan);
    ref.Run(image);
    ASSERT_EQ(ref.Matches(), 1);
    double s[3], t[3];
    q.Point("Start", 0, s);
    ref.Point("Start", 0, t);
    ExpectNear3(s, t, "Start");
    q.Point("End", 0, s);
    ref.Point("End", 0, t);
    ExpectNear3(s, t, "End");
  }
  // The automatic step, the mean point spacing (20 / 270)^(1/3) = 0.42, is not a divisor of
  // the grid spacing: interpolated values between a planted key and its neighbour map to
  // keys in between, but the existing keys (each sample takes its nearest point's key) keep
  // the runs, and a step below the spacing visits every point: one match, every planted
  // point highlighted.
  Query automatic;
  automatic.Filter->SetRaySpacing(0.5);
  automatic.Run(grid, "MIDIKey");
  ASSERT_EQ(automatic.Matches(), 1);
  EXPECT_TRUE(MarksAre(automatic.Marks(), WithId(a, 1)));
}

// Output 3, the matched voxels the dock shows, against what it replaces: a threshold of
// PatternMatch > 0 (any point of a cell, for point data). For one match the box must have the
// threshold's bounds exactly (both are sums of the same grid coordinates), along every axis,
// for point and cell data, with the plant in the middle and against the data's edge (the box
// is clipped where the cells end), and be one box: six quads.
TEST(NotePatternQuery, MatchedVoxelsAreWhatAThresholdOfPatternMatchKeeps)
{
  const std::vector<int> seq = { 60, 64, 64, 67 };
  for (bool cells : { false, true })
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      for (bool edge : { false, true })
      {
        Grid g(9, 8, 7);
        int at[3] = { 3, 2, 2 };
        at[axis] = 1;
        if (edge)
        {
          at[(axis + 1) % 3] = 0; // against the low side of another axis
        }
        g.PlantAlong(axis, at[0], at[1], at[2], seq);
        auto image = MakeImage(g, cells, Spacing);
        Query q;
        q.Filter->SetScanDirection(axis);
        q.Run(image, "f", cells);
        ASSERT_TRUE(q.Log->Errors.empty()) << q.Log->All();
        ASSERT_EQ(q.Matches(), 1);
        vtkNew<vtkThreshold> threshold;
        threshold->SetInputData(q.Output());
        threshold->SetInputArrayToProcess(0, 0, 0,
          cells ? vtkDataObject::FIELD_ASSOCIATION_CELLS : vtkDataObject::FIELD_ASSOCIATION_POINTS,
          "PatternMatch");
        threshold->SetThresholdFunction(vtkThreshold::THRESHOLD_UPPER);
        threshold->SetUpperThreshold(0.5);
        threshold->SetAllScalars(false);
        threshold->Update();
        ASSERT_GT(threshold->GetOutput()->GetNumberOfCells(), 0);
        double want[6], got[6];
        threshold->GetOutput()->GetBounds(want);
        vtkPolyData* voxels = q.Voxels();
        ASSERT_NE(voxels, nullptr);
        EXPECT_EQ(voxels->GetNumberOfPolys(), 6);
        EXPECT_EQ(vtkIntArray::SafeDownCast(voxels->GetCellData()->GetArray("MatchId"))->GetValue(5), 1);
        voxels->GetBounds(got);
        for (int c = 0; c < 6; ++c)
        {
          EXPECT_NEAR(got[c], want[c], 1e-12)
            << (cells ? "cells" : "points") << " axis " << axis << (edge ? " edge" : "") << " bound " << c;
        }
      }
    }
  }
}

TEST(NotePatternQuery, CellDataAlongZ)
{
  Grid g(4, 5, 8); // cells
  const auto planted = g.PlantAlong(2, 2, 3, 1, { 60, 64, 64, 67 });
  auto image = MakeImage(g, true, Spacing);
  Query q;
  q.Filter->SetScanDirection(vtkNotePatternQuery::Z);
  q.Run(image, "f", true);
  ASSERT_TRUE(q.Log->Errors.empty()) << q.Log->All();
  ASSERT_EQ(q.Matches(), 1);
  EXPECT_TRUE(MarksAre(q.Marks(true), WithId(planted, 1)));
  EXPECT_EQ(q.Output()->GetPointData()->GetArray("PatternMatch"), nullptr);
  double start[3], want[3];
  q.Point("Start", 0, start);
  WorldOf(2, 3, 1, Spacing, true, want); // the cell centre
  ExpectNear3(start, want, "Start");
}

TEST(NotePatternQuery, ExistingKeysAndMIDIFieldKeys)
{
  Grid g(5, 8, 4);
  const auto planted = g.PlantAlong(1, 2, 1, 3, { 60, 64, 67 });
  auto image = MakeImage(g);
  // Auto: the int MIDIKey array is used as keys, with no mapping (no MIDI_* record).
  Query q;
  q.Run(image, "MIDIKey");
  ASSERT_EQ(q.Matches(), 1);
  EXPECT_TRUE(MarksAre(q.Marks(), WithId(planted, 1)));
  EXPECT_EQ(q.Output()->GetFieldData()->GetArray("MIDI_Scale"), nullptr);
  // The mapping differs completely from the keys (major scale over the data's range), yet
  // existing keys ignore it; Map Scalars on the same array then maps it and finds nothing.
  q.Filter->GetMapping()->SetScale(vtkMIDIMapping::MAJOR);
  q.Filter->GetMapping()->SetUseCustomRange(false);
  q.Run(image, "MIDIKey");
  EXPECT_EQ(q.Matches(), 1);
  q.Filter->SetKeySource(vtkNotePatternQuery::MAP_SCALARS);
  q.Run(image, "MIDIKey");
  EXPECT_EQ(q.Matches(), 0);

  // Existing Keys on a float array: rounded, with a warning.
  Query f;
  f.Filter->SetKeySource(vtkNotePatternQuery::EXISTING_KEYS);
  vtkNew<vtkFloatArray> keysf;
  keysf->SetName("keysf");
  for (int k : g.Keys)
    keysf->InsertNextValue(static_cast<float>(k) + 0.25f);
  image->GetPointData()->AddArray(keysf);
  f.Run(image, "keysf");
  EXPECT_EQ(f.Matches(), 1);
  EXPECT_TRUE(f.Log->HasWarning("is not an integer array"));

  // MIDI Field with the same mapping upstream, then the query on its MIDIKey.
  vtkNew<vtkMIDIField> midi;
  Query mapped; // its mapping: chromatic from 48 over [0, 48], shared with MIDI Field
  midi->SetMapping(mapped.Filter->GetMapping());
  vtkNew<vtkImageData> onlyF;
  onlyF->CopyStructure(image);
  onlyF->GetPointData()->AddArray(image->GetPointData()->GetArray("f"));
  midi->SetInputData(onlyF);
  midi->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  midi->Update();
  mapped.Filter->SetInputConnection(midi->GetOutputPort());
  mapped.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MIDIKey");
  mapped.Filter->Update();
  ASSERT_EQ(mapped.Matches(), 1);
  EXPECT_TRUE(MarksAre(mapped.Marks(), WithId(planted, 1)));
  // MIDI Field's MIDIKey is 1 byte (vtkSignedCharArray); Auto still takes it as the keys: a
  // query whose own mapping differs completely (major over the data's range) finds the triad.
  EXPECT_NE(vtkSignedCharArray::SafeDownCast(midi->GetOutput()->GetPointData()->GetArray("MIDIKey")), nullptr);
  Query other;
  other.Filter->GetMapping()->SetScale(vtkMIDIMapping::MAJOR);
  other.Filter->GetMapping()->SetUseCustomRange(false);
  other.Filter->SetInputConnection(midi->GetOutputPort());
  other.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MIDIKey");
  other.Filter->Update();
  ASSERT_EQ(other.Matches(), 1);
  EXPECT_TRUE(MarksAre(other.Marks(), WithId(planted, 1)));
}

TEST(NotePatternQuery, SilentValuesBreakAMatch)
{
  Grid g(3, 8, 3);
  g.PlantAlong(1, 1, 1, 1, { 60, 64, 64, 64, 67 });
  auto image = MakeImage(g);
  // The value of the middle E4 moved outside the custom range: Silent makes it no note.
  vtkFloatArray* f = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("f"));
  const vtkIdType id = g.Id(1, 3, 1);
  f->SetValue(id, -5.0f);
  Query q;
  q.Filter->GetMapping()->SetOutsideRange(vtkMIDIMapping::SILENT);
  q.Run(image);
  EXPECT_EQ(q.Matches(), 0); // runs 60 | 64 | no note | 64 | 67
  q.Filter->SetPattern("E4 G4");
  q.Run(image);
  ASSERT_EQ(q.Matches(), 1);
  EXPECT_EQ(q.IdCell("FirstSample", 0), 4);
  // Tonic policy: the value becomes key 48, still no triad.
  q.Filter->GetMapping()->SetOutsideRange(vtkMIDIMapping::TONIC);
  q.Filter->SetPattern("C4 E4 G4");
  q.Run(image);
  EXPECT_EQ(q.Matches(), 0);
  q.Filter->SetPattern("C4 E4 C3 E4 G4"); // C3 = 48, the tonic
  q.Run(image);
  EXPECT_EQ(q.Matches(), 1);
}

TEST(NotePatternQuery, PatternFromAMIDIFile)
{
  Grid g(4, 8, 3);
  const auto planted = g.PlantAlong(1, 2, 1, 1, { 60, 64, 67 });
  auto image = MakeImage(g);
  // A format-0 file with running status and a velocity-0 note-off: keys 60 64 67.
  const unsigned char bytes[] = { 'M', 'T', 'h', 'd', 0, 0, 0, 6, 0, 0, 0, 1, 0, 96, 'M', 'T',
    'r', 'k', 0, 0, 0, 20, 0x00, 0x90, 60, 100, 0x60, 60, 0, 0x00, 64, 90, 0x60, 67, 80, 0x00,
    0xFF, 0x2F, 0x00, 0x00, 0x00, 0x00 };
  char path[] = "/tmp/sv-pattern-XXXXXX.mid";
  const int fd = ::mkstemps(path, 4);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, bytes, sizeof(bytes)), static_cast<ssize_t>(sizeof(bytes)));
  ::close(fd);
  Query q;
  q.Filter->SetPatternSource(vtkNotePatternQuery::MIDI_FILE);
  q.Filter->SetPatternFile(path);
  q.Run(image);
  ::unlink(path);
  ASSERT_TRUE(q.Log->Errors.empty()) << q.Log->All();
  EXPECT_STREQ(q.Filter->GetPatternKeys(), "60 64 67");
  ASSERT_EQ(q.Matches(), 1);
  EXPECT_TRUE(MarksAre(q.Marks(), WithId(planted, 1)));
  // The file is gone now: a clear error naming it.
  q.Run(image);
  EXPECT_TRUE(q.Log->HasError(std::string("cannot open the MIDI file '") + path + "'")) << q.Log->All();
  q.Filter->SetPatternFile("");
  q.Run(image);
  EXPECT_TRUE(q.Log->HasError("no Pattern File is set"));
}

TEST(NotePatternQuery, BadInputGivesClearMessages)
{
  Grid g(4, 6, 3);
  auto image = MakeImage(g);
  Query q;
  q.Filter->SetPattern("C4 H4 G4");
  q.Run(image);
  EXPECT_TRUE(q.Log->HasError("unknown note 'H4' at token 2")) << q.Log->All();
  q.Filter->SetPattern(" , ");
  q.Run(image);
  EXPECT_TRUE(q.Log->HasError("the pattern is empty")) << q.Log->All();
  q.Filter->SetPattern("C4 200");
  q.Run(image);
  EXPECT_TRUE(q.Log->HasError("MIDI key 200 at token 2")) << q.Log->All();

  // More notes than any ray has runs (6 samples per Y ray): no match, and a warning saying so.
  q.Filter->SetPattern("50 51 52 50 51 52 50");
  q.Run(image);
  EXPECT_TRUE(q.Log->Errors.empty()) << q.Log->All();
  EXPECT_EQ(q.Matches(), 0);
  EXPECT_TRUE(q.Log->HasWarning("the pattern has 7 notes but no ray has more than 6 runs")) << q.Log->All();
  // Negative control: a pattern that fits is found (the background's own notes).
  q.Filter->SetPattern("50 51 52 50 51 52");
  q.Run(image);
  EXPECT_GT(q.Matches(), 0);
  EXPECT_FALSE(q.Log->HasWarning("no ray has more than"));

  // Repeated notes are merged, with a warning, and the match is found.
  Grid h(3, 7, 3);
  const auto planted = h.PlantAlong(1, 1, 2, 1, { 60, 64, 67 });
  q.Filter->SetPattern("C4 C4 E4 G4 G4");
  q.Run(MakeImage(h));
  EXPECT_TRUE(q.Log->HasWarning("repeated notes were merged: searching for C4 E4 G4")) << q.Log->All();
  EXPECT_EQ(q.Matches(), 1);
  q.Filter->SetPattern("C4");
  q.Filter->SetMatchMode(vtkNotePatternQuery::TRANSPOSED);
  q.Run(image);
  EXPECT_TRUE(q.Log->HasWarning("matches every run"));
  q.Filter->SetMatchMode(vtkNotePatternQuery::EXACT);
  q.Filter->SetPattern("C4 E4 G4");

  q.Filter->SetScanDirection(vtkNotePatternQuery::ARBITRARY);
  q.Filter->SetDirection(0, 0, 0);
  q.Run(image);
  EXPECT_TRUE(q.Log->HasError("Direction must be a non-zero finite vector")) << q.Log->All();
  q.Filter->SetDirection(1, 0, 0);
  q.Filter->SetStepSize(1e-9);
  q.Run(image);
  EXPECT_TRUE(q.Log->HasError("increase Step Size or Ray Spacing")) << q.Log->All();
  q.Filter->SetStepSize(0);
  q.Filter->SetScanDirection(vtkNotePatternQuery::Y);

  q.Run(image, "nothing");
  EXPECT_TRUE(q.Log->HasError("no array to search")) << q.Log->All();
  vtkNew<vtkDoubleArray> vec;
  vec->SetName("vec");
  vec->SetNumberOfComponents(3);
  vec->SetNumberOfTuples(image->GetNumberOfPoints());
  vec->FillValue(1.0);
  image->GetPointData()->AddArray(vec);
  q.Filter->SetKeySource(vtkNotePatternQuery::EXISTING_KEYS);
  q.Run(image, "vec");
  EXPECT_TRUE(q.Log->HasError("existing keys need a one-component array")) << q.Log->All();
  q.Filter->SetKeySource(vtkNotePatternQuery::AUTO);
  q.Filter->GetMapping()->SetVectorMode(vtkMIDIMapping::COMPONENT);
  q.Filter->GetMapping()->SetComponent(5);
  q.Run(image, "vec");
  EXPECT_TRUE(q.Log->HasError("Component 5 does not exist")) << q.Log->All();

  vtkNew<vtkImageData> empty;
  Query e; // a fresh pipeline: the last one's update extent does not fit an empty image
  e.Run(empty);
  EXPECT_TRUE(e.Log->HasWarning("the input is empty")) << e.Log->All();
}

TEST(NotePatternQuery, AbortStopsCleanly)
{
  // Large enough (4.3 M samples) to be scanned in batches with progress in between.
  Grid g(130, 256, 130);
  auto image = MakeImage(g);
  Query q;
  struct Abort : vtkCommand
  {
    static Abort* New() { return new Abort; }
    int Calls = 0;
    void Execute(vtkObject* caller, unsigned long, void*) override
    {
      ++this->Calls;
      vtkAlgorithm::SafeDownCast(caller)->SetAbortExecute(1);
    }
  };
  vtkNew<Abort> abort;
  q.Filter->AddObserver(vtkCommand::ProgressEvent, abort);
  q.Run(image);
  EXPECT_GE(abort->Calls, 1);
  EXPECT_TRUE(q.Log->HasWarning("aborted")) << q.Log->All();
}

// Issue 11: the limits the XML states hold in C++ too (Minimum Run Length 1..64).
TEST(NotePatternQuery, MinimumRunLengthIsClampedToTheXMLRange)
{
  vtkNew<vtkNotePatternQuery> q;
  q->SetMinimumRunLength(1000);
  EXPECT_EQ(q->GetMinimumRunLength(), 64);
  q->SetMinimumRunLength(-5);
  EXPECT_EQ(q->GetMinimumRunLength(), 1);
}
