// VTK-level tests of the march's plumbing (SonicFieldMarch.h, SonicRayCells.h) against VTK and
// closed forms:
//  - the core's corner order of each linear cell against VTK's own interpolation (a cell with
//    perturbed nodes, a point inside it by vtkCell::EvaluateLocation: the core's value there
//    equals the interpolation weights times the node values);
//  - multiblock and partitioned inputs (image and tetrahedra side by side): boundaries of
//    f = x exact across the block border;
//  - an overlapping AMR dataset whose finer level holds another field: the finer level sounds
//    where it covers the ray;
//  - a ray move over unchanged unstructured data builds no locator; a modified input does;
//  - a higher-order cell is sampled with a warning naming its type;
//  - the fixed step: by default a quarter of a cell, recorded in the audio; an explicit step
//    longer than a cell warns in cell units;
//  - Note Pattern Query on other datasets samples by the same rule and says so;
//  - Temporal Sonification marches a composite input as Ray Sonification does.
#include "vtkMIDIMapping.h"
#include "vtkNotePatternQuery.h"
#include "vtkRaySonification.h"
#include "vtkTemporalSonification.h"

#include "CellTrace.h"

#include "vtkAMRBox.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkCommand.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOverlappingAMR.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUniformGrid.h"
#include "vtkUnstructuredGrid.h"

#include "SonicMessageLog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <type_traits>
#include <vector>

namespace
{
template <typename Grid>
vtkSmartPointer<Grid> Box(const double origin[3], const int dims[3], double h,
  const std::function<double(const double*)>& f)
{
  // Along x spacing h; y and z span [0, 1] (or h for a single-spaced AMR level).
  auto grid = vtkSmartPointer<Grid>::New();
  grid->SetOrigin(origin[0], origin[1], origin[2]);
  grid->SetDimensions(dims[0], dims[1], dims[2]);
  const bool cube = dims[0] == dims[1] || std::is_same<Grid, vtkUniformGrid>::value;
  grid->SetSpacing(h, cube ? h : 1.0 / (dims[1] - 1), cube ? h : 1.0 / (dims[2] - 1));
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    values->SetValue(p, f(x));
  }
  grid->GetPointData()->SetScalars(values);
  return grid;
}

double X(const double* x)
{
  return x[0];
}

struct Ray
{
  vtkNew<vtkRaySonification> Filter;
  vtkNew<SonicMessageLog> Log;
  explicit Ray(vtkDataObject* input, double lo = 0.0, double hi = 1.0)
  {
    this->Filter->AddObserver(vtkCommand::WarningEvent, this->Log);
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Log);
    this->Filter->SetInputDataObject(input);
    this->Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
    this->Filter->GetMapping()->SetOctaves(2);
    this->Filter->GetMapping()->SetUseCustomRange(true);
    this->Filter->GetMapping()->SetCustomRange(lo, hi);
    this->Filter->SetPoint1(-0.5, 0.37, 0.61);
    this->Filter->SetPoint2(1.5, 0.37, 0.61);
    this->Filter->SetTotalDuration(0.5);
  }
  std::vector<double> Starts()
  {
    this->Filter->Update();
    vtkTable* modes = vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(2));
    vtkDataArray* d = vtkDataArray::SafeDownCast(modes->GetColumnByName("Distance"));
    std::vector<double> starts;
    for (vtkIdType i = 0; d && i < d->GetNumberOfTuples(); ++i)
    {
      starts.push_back(d->GetTuple1(i));
    }
    return starts;
  }
  vtkFieldData* AudioFields()
  {
    return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(0))->GetFieldData();
  }
};

// The boundaries of f = x along the ray above (entry 0.5): 0.5 + k / 14.
double RampError(const std::vector<double>& starts)
{
  if (starts.size() != 14u)
  {
    return INFINITY;
  }
  double worst = 0.0;
  for (int k = 1; k < 14; ++k)
  {
    worst = std::max(worst, std::fabs(starts[k] - (0.5 + k / 14.0)));
  }
  return worst;
}

// The cells of `data` as tetrahedra, f = x at their points (the filter's float points: f
// recomputed there, so it is exactly linear in the coordinates the cells have).
vtkSmartPointer<vtkDataSet> TetrahedraOf(vtkDataSet* data)
{
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(data);
  tets->Update();
  vtkSmartPointer<vtkDataSet> out = tets->GetOutput();
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(out->GetNumberOfPoints());
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    values->SetValue(p, out->GetPoint(p)[0]);
  }
  out->GetPointData()->SetScalars(values);
  return out;
}
} // namespace

TEST(ExactMarchBlocks, CoreCornerOrderMatchesVTKInterpolationForEveryLinearCell)
{
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int types[] = { VTK_TETRA, VTK_HEXAHEDRON, VTK_VOXEL, VTK_WEDGE, VTK_PYRAMID, VTK_QUAD,
    VTK_PIXEL, VTK_TRIANGLE };
  const sonicvolume::CellShape shapes[] = { sonicvolume::CellShape::Tetra,
    sonicvolume::CellShape::Hexahedron, sonicvolume::CellShape::Voxel,
    sonicvolume::CellShape::Wedge, sonicvolume::CellShape::Pyramid, sonicvolume::CellShape::Quad,
    sonicvolume::CellShape::Pixel, sonicvolume::CellShape::Triangle };
  for (int t = 0; t < 8; ++t)
  {
    vtkNew<vtkGenericCell> cell;
    cell->SetCellType(types[t]);
    const int n = cell->GetNumberOfPoints();
    const bool planar = cell->GetCellDimension() == 2;
    const bool axisAligned = types[t] == VTK_VOXEL || types[t] == VTK_PIXEL;
    double* pc = cell->GetParametricCoords();
    double worst = 0.0;
    for (int trial = 0; trial < 20; ++trial)
    {
      sonicvolume::CellNodes nodes;
      nodes.shape = shapes[t];
      std::vector<double> values(n);
      for (int i = 0; i < n; ++i)
      {
        double x[3] = { pc[3 * i], pc[3 * i + 1], planar ? 0.0 : pc[3 * i + 2] };
        for (int a = 0; a < 3 && !axisAligned; ++a)
        {
          x[a] += (planar && a == 2) ? 0.0 : 0.12 * u(rng);
        }
        cell->GetPoints()->SetPoint(i, x);
        cell->GetPointIds()->SetId(i, i);
        std::copy(x, x + 3, nodes.x[i]);
        values[i] = nodes.values[i] = u(rng);
      }
      // A point inside: parametric coordinates well within the cell.
      // (r + s + t < 1 for a tetrahedron, r + s < 1 for a wedge and a triangle)
      const double top = types[t] == VTK_TETRA ? 0.15 : 0.6;
      double pcoords[3] = { 0.1 + 0.3 * (1 + u(rng)) / 2, 0.1 + 0.3 * (1 + u(rng)) / 2,
        planar ? 0.0 : 0.1 + top * (1 + u(rng)) / 2 };
      double x[3], weights[8];
      int subId = 0;
      cell->EvaluateLocation(subId, pcoords, x, weights);
      double vtkValue = 0.0;
      for (int i = 0; i < n; ++i)
      {
        vtkValue += weights[i] * values[i];
      }
      // A ray through x (in the plane for 2D cells).
      const double dir[3] = { u(rng), u(rng), planar ? 0.0 : u(rng) };
      double p1[3], p2[3];
      for (int a = 0; a < 3; ++a)
      {
        p1[a] = x[a] - 2.0 * dir[a];
        p2[a] = x[a] + 2.0 * dir[a];
      }
      sonicvolume::TraceSet set;
      sonicvolume::TraceCell(nodes, sonicvolume::MakeRayLine(p1, p2), 0, set);
      const double d = 2.0 * std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
      bool found = false;
      for (const sonicvolume::CellTrace& trace : set.traces)
      {
        if (trace.start <= d && d <= trace.end)
        {
          worst = std::max(worst, std::fabs(sonicvolume::TraceValue(set, trace, d) - vtkValue));
          found = true;
        }
      }
      EXPECT_TRUE(found) << vtkCellTypes::GetClassNameFromTypeId(types[t]) << " trial " << trial;
    }
    const char* name = vtkCellTypes::GetClassNameFromTypeId(types[t]);
    std::printf("[ measured ] %s: max |core - VTK interpolation| %.3g\n", name, worst);
    // VTK's own weights are exact to rounding; the core inverts the map to 1e-13.
    EXPECT_LT(worst, 1e-11) << name;
  }
}

TEST(ExactMarchBlocks, MultiblockAndPartitionedInputsAreExactAcrossBlocks)
{
  // x in [0, 0.5] as an image, x in [0.5, 1] as tetrahedra: one field f = x over two blocks.
  const double left[3] = { 0.0, 0.0, 0.0 }, right[3] = { 0.5, 0.0, 0.0 };
  const int dims[3] = { 12, 5, 5 };
  auto a = Box<vtkImageData>(left, dims, 0.5 / 11, X);
  auto b = TetrahedraOf(Box<vtkImageData>(right, dims, 0.5 / 11, X));
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, a);
  blocks->SetBlock(1, b);
  Ray multiblock(blocks);
  const double error = RampError(multiblock.Starts());
  std::printf("[ measured ] multiblock (image + tetrahedra): max boundary error %.3g\n", error);
  EXPECT_LT(error, 1e-12);
  EXPECT_TRUE(multiblock.Log->All().empty()) << multiblock.Log->All();
  vtkNew<vtkPartitionedDataSet> partitions;
  partitions->SetPartition(0, b);
  partitions->SetPartition(1, a);
  Ray partitioned(partitions);
  EXPECT_LT(RampError(partitioned.Starts()), 1e-12);
}

TEST(ExactMarchBlocks, TheFinestAMRLevelSoundsWhereItCoversTheRay)
{
  // Level 0: f = x on [0, 1]^3 (h = 1/8). Level 1: f = x + 0.03 on [0.25, 0.75] x [0, 1]^2
  // (h = 1/16). Along the ray the field is x + 0.03 inside the fine box, x outside it.
  vtkNew<vtkOverlappingAMR> amr;
  const int blocksPerLevel[2] = { 1, 1 };
  amr->Initialize(2, blocksPerLevel);
  const double origin[3] = { 0.0, 0.0, 0.0 };
  amr->SetOrigin(origin);
  const double h0[3] = { 0.125, 0.125, 0.125 }, h1[3] = { 0.0625, 0.0625, 0.0625 };
  amr->SetSpacing(0, h0);
  amr->SetSpacing(1, h1);
  const int coarseDims[3] = { 9, 9, 9 }, fineDims[3] = { 9, 17, 17 };
  auto coarse = Box<vtkUniformGrid>(origin, coarseDims, 0.125, X);
  const double fineOrigin[3] = { 0.25, 0.0, 0.0 };
  auto fine = Box<vtkUniformGrid>(fineOrigin, fineDims, 0.0625,
    [](const double* x) { return x[0] + 0.03; });
  const int lo0[3] = { 0, 0, 0 }, hi0[3] = { 7, 7, 7 }, lo1[3] = { 4, 0, 0 }, hi1[3] = { 11, 15, 15 };
  amr->SetAMRBox(0, 0, vtkAMRBox(lo0, hi0));
  amr->SetAMRBox(1, 0, vtkAMRBox(lo1, hi1));
  amr->SetDataSet(0, 0, coarse);
  amr->SetDataSet(1, 0, fine);
  Ray ray(amr);
  const std::vector<double> starts = ray.Starts();
  // Expected: the degree of the field along x, walked analytically.
  auto degree = [](double x) {
    const double f = (x > 0.25 && x < 0.75) ? x + 0.03 : x;
    return std::min(13, static_cast<int>(std::floor(f * 14.0)));
  };
  std::vector<double> expected;
  for (int k = 1; k < 14; ++k)
  {
    for (double x : { k / 14.0, k / 14.0 - 0.03 })
    {
      const bool fineHere = x > 0.25 && x < 0.75;
      if ((x == k / 14.0) != fineHere && x > 0.0 && x < 1.0)
      {
        expected.push_back(x);
      }
    }
  }
  for (double x : { 0.25, 0.75 })
  {
    if (degree(x - 1e-9) != degree(x + 1e-9))
    {
      expected.push_back(x);
    }
  }
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(starts.size(), expected.size() + 1) << ray.Log->All();
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    worst = std::max(worst, std::fabs(starts[i + 1] - (0.5 + expected[i])));
  }
  std::printf("[ measured ] AMR, finest level where it covers: max boundary error %.3g\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(ExactMarchBlocks, ARayMoveDoesNotRebuildTheLocator)
{
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const int dims[3] = { 23, 5, 5 };
  auto tets = TetrahedraOf(Box<vtkImageData>(origin, dims, 1.0 / 22, X));
  Ray ray(tets);
  ray.Filter->Update();
  EXPECT_EQ(ray.Filter->GetNumberOfLocatorBuilds(), 1);
  ray.Filter->SetPoint1(-0.5, 0.2, 0.3);
  ray.Filter->SetPoint2(1.5, 0.25, 0.7);
  ray.Filter->Update();
  EXPECT_EQ(ray.Filter->GetNumberOfMarches(), 2);
  EXPECT_EQ(ray.Filter->GetNumberOfLocatorBuilds(), 1); // moved: the same locator
  tets->Modified();
  ray.Filter->Update();
  EXPECT_EQ(ray.Filter->GetNumberOfLocatorBuilds(), 2); // modified data: rebuilt
}

TEST(ExactMarchBlocks, HigherOrderCellsAreSampledWithAWarningNamingTheirType)
{
  // One quadratic tetrahedron (10 nodes, edge midpoints) holding f = x, which its quadratic
  // interpolation reproduces: sampled every quarter of its extent along the ray.
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  const double corners[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const int edges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
  for (const auto& c : corners)
  {
    points->InsertNextPoint(c);
  }
  for (const auto& e : edges)
  {
    points->InsertNextPoint(0.5 * (corners[e[0]][0] + corners[e[1]][0]),
      0.5 * (corners[e[0]][1] + corners[e[1]][1]), 0.5 * (corners[e[0]][2] + corners[e[1]][2]));
  }
  grid->SetPoints(points);
  const vtkIdType ids[10] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 };
  grid->InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids);
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  for (vtkIdType p = 0; p < 10; ++p)
  {
    f->InsertNextValue(points->GetPoint(p)[0]);
  }
  grid->GetPointData()->SetScalars(f);
  Ray ray(grid);
  ray.Filter->SetPoint1(-0.5, 0.1, 0.1);
  ray.Filter->SetPoint2(1.5, 0.1, 0.1);
  const std::vector<double> starts = ray.Starts();
  EXPECT_TRUE(ray.Log->HasWarning("vtkQuadraticTetra (1)")) << ray.Log->All();
  EXPECT_TRUE(ray.Log->HasWarning("sampled every quarter of its size along the ray (0.25 cell)"))
    << ray.Log->All();
  ASSERT_FALSE(starts.empty());
  EXPECT_NEAR(starts.front(), 0.5, 1e-9); // the entry found by bisection
}

TEST(ExactMarchBlocks, FixedStepDefaultsToAQuarterCellAndWarnsInCellUnits)
{
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const int dims[3] = { 23, 5, 5 };
  auto image = Box<vtkImageData>(origin, dims, 1.0 / 22, X);
  auto tets = TetrahedraOf(image);
  for (vtkDataSet* data : { static_cast<vtkDataSet*>(image), tets.Get() })
  {
    Ray ray(data);
    ray.Filter->SetMarchMethod(vtkRaySonification::FIXED_STEP);
    ray.Filter->Update();
    vtkFieldData* fields = ray.AudioFields();
    ASSERT_NE(fields->GetArray("MarchStepInCells"), nullptr);
    const double cells = fields->GetArray("MarchStepInCells")->GetTuple1(0);
    const double step = fields->GetArray("MarchStep")->GetTuple1(0);
    EXPECT_NEAR(cells, 0.25, 1e-12) << data->GetClassName();
    // Along x the image's cells are 1/22 long; the tetrahedra split them further.
    if (vtkImageData::SafeDownCast(data))
    {
      EXPECT_NEAR(step, 0.25 / 22.0, 1e-15);
    }
    EXPECT_TRUE(ray.Log->All().empty()) << ray.Log->All();
    ray.Filter->SetStepSize(0.1);
    ray.Filter->Update();
    if (vtkImageData::SafeDownCast(data))
    {
      EXPECT_TRUE(ray.Log->HasWarning("the fixed step 0.1 is 2.2 cells along the ray")) << ray.Log->All();
    }
  }
}

TEST(ExactMarchBlocks, NotePatternQuerySamplesOtherDatasetsByTheSameRuleAndSaysSo)
{
  // Tetrahedra of the unit cube (22 x 4 x 4 cubes, 5 or 6 tetrahedra each): the automatic
  // step is a quarter of the mean cell size (1 / cells)^(1/3).
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const int dims[3] = { 23, 5, 5 };
  auto tets = TetrahedraOf(Box<vtkImageData>(origin, dims, 1.0 / 22, X));
  vtkNew<vtkNotePatternQuery> query;
  query->SetInputData(tets);
  query->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  query->SetPattern("C4 D4 E4");
  query->SetScanDirection(vtkNotePatternQuery::X);
  query->Update();
  const double step = 0.25 * std::cbrt(1.0 / tets->GetNumberOfCells());
  const std::string info = query->GetSamplingInfo();
  char expected[64];
  std::snprintf(expected, sizeof(expected), "every %.4g along parallel lines", step);
  EXPECT_NE(info.find(expected), std::string::npos) << info << " (want " << expected << ")";
  EXPECT_NE(info.find("a quarter of the mean cell size"), std::string::npos) << info;
  EXPECT_NE(info.find("each cell's own interpolation"), std::string::npos) << info;
  auto* recorded = vtkStringArray::SafeDownCast(
    query->GetOutputDataObject(0)->GetFieldData()->GetAbstractArray("NotePattern_Sampling"));
  ASSERT_NE(recorded, nullptr);
  EXPECT_EQ(recorded->GetValue(0), info);
  EXPECT_GE(query->GetNumberOfMatches(), 1); // f = x climbs C4 D4 E4 along every line
}

TEST(ExactMarchBlocks, TemporalSonificationMarchesACompositeInputAsRaySonificationDoes)
{
  // The multiblock of image and tetrahedra above, without time steps: scanned once (with the
  // warning that says so); its one step has the 14 notes of f = x, as Ray Sonification hears.
  const double left[3] = { 0.0, 0.0, 0.0 }, right[3] = { 0.5, 0.0, 0.0 };
  const int dims[3] = { 12, 5, 5 };
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, Box<vtkImageData>(left, dims, 0.5 / 11, X));
  blocks->SetBlock(1, TetrahedraOf(Box<vtkImageData>(right, dims, 0.5 / 11, X)));
  vtkNew<vtkTemporalSonification> temporal;
  vtkNew<SonicMessageLog> log;
  temporal->AddObserver(vtkCommand::WarningEvent, log);
  temporal->AddObserver(vtkCommand::ErrorEvent, log);
  temporal->SetInputDataObject(blocks);
  temporal->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  temporal->GetMapping()->SetOctaves(2);
  temporal->GetMapping()->SetUseCustomRange(true);
  temporal->GetMapping()->SetCustomRange(0.0, 1.0);
  temporal->SetPoint1(-0.5, 0.37, 0.61);
  temporal->SetPoint2(1.5, 0.37, 0.61);
  temporal->Update();
  EXPECT_TRUE(log->Errors.empty()) << log->All();
  EXPECT_TRUE(log->HasWarning("no time steps")) << log->All();
  vtkTable* steps = vtkTable::SafeDownCast(temporal->GetOutputDataObject(1));
  ASSERT_EQ(steps->GetNumberOfRows(), 1);
  EXPECT_EQ(vtkDataArray::SafeDownCast(steps->GetColumnByName("NumberOfModes"))->GetTuple1(0), 14.0);
}
