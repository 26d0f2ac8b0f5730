// VTK-level tests of Ray Sonification's exact march on every grid type a ParaView user loads,
// with the default settings, against closed forms (issue 25's "done means"):
//  - the issue's scenario: f = x on the unit cube with 23 x 5 x 5 points, Major, two octaves
//    from C4, range [0, 1], the ray along x from -0.5 to 1.5: 14 modes with their 13 inner
//    boundaries at x = k / 14, on image, rectilinear (uneven x), curvilinear (perturbed points),
//    tetrahedral and hexahedral data;
//  - an oblique ray through a general linear field f = a x + b y + c z + e (exact under linear
//    and trilinear interpolation, so its boundaries are where the ray meets the threshold planes);
//  - cell data: the boundaries are the faces between cells whose values map to other degrees.
// Negative controls: the old default (Fixed Step, 0.1 world units) fails each of these checks.
#include "vtkMIDIMapping.h"
#include "vtkRaySonification.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRectilinearGrid.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStructuredGrid.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include "SonicMessageLog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace
{
using Field3 = std::function<double(const double*)>;

// The issue's grid: nx x ny x nz points on the unit cube; x optionally uneven, interior points
// optionally moved (deterministically) by up to `perturb` cells.
struct Lattice
{
  int n[3] = { 23, 5, 5 };
  bool uneven = false;
  double perturb = 0.0;
  double X(int i) const
  {
    const double t = double(i) / (this->n[0] - 1);
    return this->uneven ? t + 0.3 * t * (1.0 - t) * std::sin(7.0 * t) : t;
  }
  void Point(int i, int j, int k, double p[3]) const
  {
    p[0] = this->X(i);
    p[1] = double(j) / (this->n[1] - 1);
    p[2] = double(k) / (this->n[2] - 1);
    const bool interior = i > 0 && j > 0 && k > 0 && i < n[0] - 1 && j < n[1] - 1 && k < n[2] - 1;
    if (interior && this->perturb > 0.0)
    {
      std::mt19937 rng(static_cast<unsigned>(i + 97 * j + 9973 * k));
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (int a = 0; a < 3; ++a)
      {
        p[a] += this->perturb * u(rng) / (this->n[a] - 1);
      }
    }
  }
};

vtkSmartPointer<vtkDoubleArray> PointValues(vtkDataSet* data, const Field3& f)
{
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetName("f");
  values->SetNumberOfTuples(data->GetNumberOfPoints());
  for (vtkIdType p = 0; p < data->GetNumberOfPoints(); ++p)
  {
    double x[3];
    data->GetPoint(p, x);
    values->SetValue(p, f(x));
  }
  return values;
}

// Values at the cells' centroids (cell data).
vtkSmartPointer<vtkDoubleArray> CellValues(vtkDataSet* data, const Field3& f)
{
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetName("f");
  values->SetNumberOfTuples(data->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    data->GetCellPoints(c, ids);
    double centre[3] = { 0, 0, 0 };
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      double x[3];
      data->GetPoint(ids->GetId(i), x);
      for (int a = 0; a < 3; ++a)
      {
        centre[a] += x[a] / ids->GetNumberOfIds();
      }
    }
    values->SetValue(c, f(centre));
  }
  return values;
}

vtkSmartPointer<vtkDataSet> Image(const Lattice& l)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(l.n);
  image->SetSpacing(1.0 / (l.n[0] - 1), 1.0 / (l.n[1] - 1), 1.0 / (l.n[2] - 1));
  return image;
}

vtkSmartPointer<vtkDataSet> Rectilinear(const Lattice& l)
{
  auto grid = vtkSmartPointer<vtkRectilinearGrid>::New();
  grid->SetDimensions(l.n);
  vtkNew<vtkDoubleArray> x, y, z;
  for (int i = 0; i < l.n[0]; ++i)
  {
    x->InsertNextValue(l.X(i));
  }
  for (int j = 0; j < l.n[1]; ++j)
  {
    y->InsertNextValue(double(j) / (l.n[1] - 1));
  }
  for (int k = 0; k < l.n[2]; ++k)
  {
    z->InsertNextValue(double(k) / (l.n[2] - 1));
  }
  grid->SetXCoordinates(x);
  grid->SetYCoordinates(y);
  grid->SetZCoordinates(z);
  return grid;
}

vtkSmartPointer<vtkPoints> LatticePoints(const Lattice& l)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k < l.n[2]; ++k)
  {
    for (int j = 0; j < l.n[1]; ++j)
    {
      for (int i = 0; i < l.n[0]; ++i)
      {
        double p[3];
        l.Point(i, j, k, p);
        points->InsertNextPoint(p);
      }
    }
  }
  return vtkSmartPointer<vtkPoints>(points.GetPointer());
}

vtkSmartPointer<vtkDataSet> Curvilinear(const Lattice& l)
{
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(l.n);
  grid->SetPoints(LatticePoints(l));
  return grid;
}

vtkSmartPointer<vtkDataSet> Hexahedra(const Lattice& l)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(LatticePoints(l));
  auto id = [&l](int i, int j, int k) -> vtkIdType { return i + l.n[0] * (j + l.n[1] * k); };
  for (int k = 0; k + 1 < l.n[2]; ++k)
  {
    for (int j = 0; j + 1 < l.n[1]; ++j)
    {
      for (int i = 0; i + 1 < l.n[0]; ++i)
      {
        const vtkIdType hex[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k),
          id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
          id(i, j + 1, k + 1) };
        grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
      }
    }
  }
  return grid;
}

vtkSmartPointer<vtkDataSet> Tetrahedra(const Lattice& l)
{
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(Hexahedra(l));
  tets->Update();
  return vtkSmartPointer<vtkDataSet>(tets->GetOutput());
}

struct Sonified
{
  std::vector<double> starts; // the modes' distances (the areas' starts)
  std::vector<double> keys;
  std::string warnings;
};

Sonified Sonify(vtkDataSet* data, bool cells, const double p1[3], const double p2[3], double lo,
  double hi, bool oldDefault = false)
{
  vtkNew<vtkRaySonification> filter;
  vtkNew<SonicMessageLog> log;
  filter->AddObserver(vtkCommand::WarningEvent, log);
  filter->AddObserver(vtkCommand::ErrorEvent, log);
  filter->SetInputData(data);
  filter->SetInputArrayToProcess(0, 0, 0,
    cells ? vtkDataObject::FIELD_ASSOCIATION_CELLS : vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  filter->GetMapping()->SetScale(vtkMIDIMapping::MAJOR);
  filter->GetMapping()->SetOctaves(2);
  filter->GetMapping()->SetUseCustomRange(true);
  filter->GetMapping()->SetCustomRange(lo, hi);
  filter->SetPoint1(p1[0], p1[1], p1[2]);
  filter->SetPoint2(p2[0], p2[1], p2[2]);
  filter->SetTotalDuration(0.5);
  if (oldDefault)
  {
    filter->SetMarchMethod(vtkRaySonification::FIXED_STEP);
    filter->SetStepSize(0.1);
  }
  filter->Update();
  Sonified run;
  vtkTable* modes = vtkTable::SafeDownCast(filter->GetOutputDataObject(2));
  vtkDataArray* distance = vtkDataArray::SafeDownCast(modes->GetColumnByName("Distance"));
  vtkDataArray* keys = vtkDataArray::SafeDownCast(modes->GetColumnByName("MIDIKey"));
  for (vtkIdType i = 0; distance && i < distance->GetNumberOfTuples(); ++i)
  {
    run.starts.push_back(distance->GetTuple1(i));
    run.keys.push_back(keys->GetTuple1(i));
  }
  run.warnings = log->All();
  return run;
}

// The largest boundary error of the modes against the expected boundaries (the first mode
// starts at the entry), or infinity when notes are lost or added.
double BoundaryError(const Sonified& run, const std::vector<double>& expected)
{
  if (run.starts.size() != expected.size() + 1)
  {
    return INFINITY;
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    worst = std::max(worst, std::fabs(run.starts[i + 1] - expected[i]));
  }
  return worst;
}

// Where the linear field crosses the 13 inner thresholds of [lo, hi] along p1 -> p2, within
// [entry, exit] of the ray.
std::vector<double> LinearBoundaries(const double g[4], const double p1[3], const double p2[3],
  double lo, double hi, double entry, double exit)
{
  const double length = std::hypot(p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]);
  double slope = 0.0, at0 = g[3];
  for (int a = 0; a < 3; ++a)
  {
    slope += g[a] * (p2[a] - p1[a]) / length;
    at0 += g[a] * p1[a];
  }
  std::vector<double> boundaries;
  for (int k = 1; k < 14; ++k)
  {
    const double d = (lo + k * (hi - lo) / 14.0 - at0) / slope;
    if (d > entry + 1e-9 && d < exit - 1e-9)
    {
      boundaries.push_back(d);
    }
  }
  std::sort(boundaries.begin(), boundaries.end());
  return boundaries;
}

struct Grid
{
  const char* name;
  std::function<vtkSmartPointer<vtkDataSet>(const Lattice&)> make;
  Lattice lattice;
};

std::vector<Grid> EveryGrid()
{
  Lattice regular, uneven, perturbed;
  uneven.uneven = true;
  perturbed.perturb = 0.3;
  return { { "image", Image, regular }, { "rectilinear (uneven x)", Rectilinear, uneven },
    { "curvilinear (perturbed points)", Curvilinear, perturbed },
    { "unstructured tetrahedra", Tetrahedra, perturbed },
    { "unstructured hexahedra", Hexahedra, perturbed } };
}
} // namespace

TEST(ExactMarch, IssueScenarioHasFourteenExactModesOnEveryGrid)
{
  const double p1[3] = { -0.5, 0.37, 0.61 }, p2[3] = { 1.5, 0.37, 0.61 };
  const double g[4] = { 1.0, 0.0, 0.0, 0.0 }; // f = x
  for (const Grid& grid : EveryGrid())
  {
    vtkSmartPointer<vtkDataSet> data = grid.make(grid.lattice);
    data->GetPointData()->SetScalars(PointValues(data, [](const double* x) { return x[0]; }));
    const Sonified run = Sonify(data, false, p1, p2, 0.0, 1.0);
    const std::vector<double> expected = LinearBoundaries(g, p1, p2, 0.0, 1.0, 0.5, 1.5);
    ASSERT_EQ(expected.size(), 13u);
    const double error = BoundaryError(run, expected) / 2.0;
    std::printf("[ measured ] %s: %zu modes, max boundary error %.3g of the ray\n", grid.name,
      run.starts.size(), error);
    EXPECT_EQ(run.starts.size(), 14u) << grid.name;
    EXPECT_LT(error, 1e-9) << grid.name; // the issue's goal, with the default settings
    EXPECT_TRUE(run.warnings.empty()) << grid.name << ": " << run.warnings;
    // Negative control: the old default (a fixed step of 0.1) loses notes here (10 modes, as
    // the issue measured) and fails the same check.
    const Sonified old = Sonify(data, false, p1, p2, 0.0, 1.0, true);
    EXPECT_GT(BoundaryError(old, expected) / 2.0, 1e-9) << grid.name;
    EXPECT_EQ(old.starts.size(), 10u) << grid.name;
  }
}

TEST(ExactMarch, ObliqueRayThroughALinearFieldIsExactOnEveryGrid)
{
  const double g[4] = { 0.8, 0.35, -0.2, 0.1 };
  auto f = [&g](const double* x) { return g[0] * x[0] + g[1] * x[1] + g[2] * x[2] + g[3]; };
  const double p1[3] = { -0.3, -0.2, 1.2 }, p2[3] = { 1.3, 1.1, -0.1 };
  const double length = std::hypot(1.6, 1.3, 1.3);
  for (const Grid& grid : EveryGrid())
  {
    vtkSmartPointer<vtkDataSet> data = grid.make(grid.lattice);
    data->GetPointData()->SetScalars(PointValues(data, f));
    const Sonified run = Sonify(data, false, p1, p2, -0.2, 1.25);
    // The ray enters and leaves the unit cube (the perturbation keeps its boundary).
    double t0 = 0.0, t1 = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      const double lo = (0.0 - p1[a]) / (p2[a] - p1[a]), hi = (1.0 - p1[a]) / (p2[a] - p1[a]);
      t0 = std::max(t0, std::min(lo, hi));
      t1 = std::min(t1, std::max(lo, hi));
    }
    const std::vector<double> expected =
      LinearBoundaries(g, p1, p2, -0.2, 1.25, t0 * length, t1 * length);
    ASSERT_GE(expected.size(), 8u);
    const double error = BoundaryError(run, expected) / length;
    std::printf("[ measured ] %s, oblique: max boundary error %.3g of the ray\n", grid.name, error);
    EXPECT_LT(error, 1e-9) << grid.name;
    const Sonified old = Sonify(data, false, p1, p2, -0.2, 1.25, true);
    EXPECT_GT(BoundaryError(old, expected) / length, 1e-9) << grid.name;
  }
}

TEST(ExactMarch, CellDataBoundariesAreTheFacesTheRayCrosses)
{
  // Image and rectilinear cell data along x: the degree changes exactly at the faces x_i
  // between cells whose centres map to different degrees.
  const double p1[3] = { -0.5, 0.37, 0.61 }, p2[3] = { 1.5, 0.37, 0.61 };
  for (int rectilinear = 0; rectilinear < 2; ++rectilinear)
  {
    Lattice l;
    l.uneven = rectilinear == 1;
    vtkSmartPointer<vtkDataSet> data = rectilinear ? Rectilinear(l) : Image(l);
    data->GetCellData()->SetScalars(CellValues(data, [](const double* x) { return x[0]; }));
    const Sonified run = Sonify(data, true, p1, p2, 0.0, 1.0);
    std::vector<double> expected;
    auto degree = [](double v) { return std::min(13, static_cast<int>(std::floor(v * 14.0))); };
    for (int i = 1; i + 1 < l.n[0]; ++i)
    {
      if (degree(0.5 * (l.X(i - 1) + l.X(i))) != degree(0.5 * (l.X(i) + l.X(i + 1))))
      {
        expected.push_back(0.5 + l.X(i));
      }
    }
    const double error = BoundaryError(run, expected);
    std::printf("[ measured ] %s cell data: %zu modes, max face error %.3g\n",
      rectilinear ? "rectilinear" : "image", run.starts.size(), error);
    EXPECT_LT(error, 1e-12);
    const Sonified old = Sonify(data, true, p1, p2, 0.0, 1.0, true); // negative control
    EXPECT_GT(BoundaryError(old, expected), 1e-9);
  }
  // Tetrahedra with a value per cell, an oblique ray: every boundary must lie on a face of the
  // cells on both sides of it, by VTK's own point location and interpolation weights (one
  // barycentric weight is zero on a face).
  Lattice l;
  l.perturb = 0.3;
  vtkSmartPointer<vtkDataSet> tets = Tetrahedra(l);
  tets->GetCellData()->SetScalars(CellValues(tets, [](const double* x) { return x[0] + 0.3 * x[1]; }));
  const double q1[3] = { -0.3, -0.2, 1.2 }, q2[3] = { 1.3, 1.1, -0.1 };
  const Sonified run = Sonify(tets, true, q1, q2, 0.0, 1.3);
  ASSERT_GT(run.starts.size(), 6u);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(tets);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  const double length = std::hypot(1.6, 1.3, 1.3);
  double worst = 0.0;
  for (std::size_t i = 1; i < run.starts.size(); ++i)
  {
    for (double side : { -1e-7, 1e-7 })
    {
      double x[3], pcoords[3], weights[4];
      int subId = 0;
      for (int a = 0; a < 3; ++a)
      {
        x[a] = q1[a] + (q2[a] - q1[a]) * (run.starts[i] + side) / length;
      }
      const vtkIdType id = locator->FindCell(x, 0.0, cell, subId, pcoords, weights);
      ASSERT_GE(id, 0);
      for (int a = 0; a < 3; ++a) // back onto the boundary itself, in that cell
      {
        x[a] = q1[a] + (q2[a] - q1[a]) * run.starts[i] / length;
      }
      double closest[3], dist2 = 0.0;
      cell->EvaluatePosition(x, closest, subId, pcoords, dist2, weights);
      worst = std::max(worst, std::fabs(*std::min_element(weights, weights + 4)));
    }
  }
  std::printf("[ measured ] tetrahedral cell data: largest smallest weight at a boundary %.3g\n", worst);
  EXPECT_LT(worst, 1e-9);
}
