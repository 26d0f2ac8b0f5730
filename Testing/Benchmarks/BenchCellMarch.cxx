// SonicVolumeCellMarchBenchmarks: the exact march through the cells of unstructured
// tetrahedra and curvilinear hexahedra against fixed steps of 1 to 1/64 cell through the same
// cells (run time against error), one ray through 1M tetrahedra, a ray move over 1M cells
// (no locator rebuild), and the locator's candidates against a face-to-face walk.
//
// A benchmark, not a test: it asserts nothing about time. Errors are reported as counters.
//   SonicVolumeCellMarchBenchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Meshes (built once): the unit cube, f = (x + y + z) / 3, which linear (tetrahedra) and
// iso-parametric (hexahedra) interpolation reproduce exactly, so the boundaries of its modal
// areas have closed forms; chromatic scale over 3 octaves (36 degrees over [0, 1]).
//   Tets:  56^3 cubes, each the 6 tetrahedra of the Kuhn triangulation: 1 053 696 tetrahedra,
//          interior points moved by up to 0.25 cell (vtkUnstructuredGrid);
//   Hexes: 100^3 curvilinear hexahedra, interior points moved by up to 0.25 cell
//          (vtkStructuredGrid): the iso-parametric path.
// The ray: a skewed diagonal. Error counter: max |D_i - D_i exact| in cells (the mean length
// of the cells along the ray).
// Cases:
//   Cells/<mesh>/Exact            locator query + exact cell traces + the trace march
//   Cells/<mesh>/FixedStep/<1/h>  the same query and traces, sampled every h cell
//   Filter/Tets/MoveExact, Filter/Tets/MoveFixedQuarter   vtkRaySonification, Point1 moved by a
//                                 fraction of a cell per iteration (counter locator_builds)
//   Filter/Tets/FirstUpdate       a new filter's first update: the locator build included
//   Walk/Tets                     a face-to-face walk through the same tetrahedra (neighbours
//                                 from the grid's links), the alternative to the locator
#include "CellTrace.h"
#include "ScaleMapping.h"
#include "SonicRayCells.h"
#include "TraceMarch.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMIDIMapping.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRaySonification.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStructuredGrid.h"
#include "vtkUnstructuredGrid.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace
{
using namespace sonicvolume;

const double P1[3] = { -0.05, 0.013, 0.031 };
const double P2[3] = { 1.05, 0.981, 0.957 };

double Length()
{
  return std::hypot(P2[0] - P1[0], P2[1] - P1[1], P2[2] - P1[2]);
}

double Field(const double* x)
{
  return (x[0] + x[1] + x[2]) / 3.0;
}

// The lattice points of n^3 cubes of the unit cube, interior points moved by up to `perturb`
// cells (deterministic).
vtkSmartPointer<vtkPoints> Lattice(int n, double perturb)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        double p[3] = { double(i) / n, double(j) / n, double(k) / n };
        if (i > 0 && j > 0 && k > 0 && i < n && j < n && k < n)
          for (double& c : p)
            c += perturb / n * u(rng);
        points->InsertNextPoint(p);
      }
  return points;
}

void AddField(vtkDataSet* data)
{
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  f->SetNumberOfTuples(data->GetNumberOfPoints());
  for (vtkIdType p = 0; p < data->GetNumberOfPoints(); ++p)
  {
    double x[3];
    data->GetPoint(p, x);
    f->SetValue(p, Field(x));
  }
  data->GetPointData()->SetScalars(f);
}

vtkUnstructuredGrid* Tets()
{
  static vtkSmartPointer<vtkUnstructuredGrid> grid = [] {
    const int n = 56;
    auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
    g->SetPoints(Lattice(n, 0.25));
    auto id = [n](int i, int j, int k) -> vtkIdType { return i + (n + 1) * (j + (n + 1) * k); };
    static const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
      { 2, 0, 1 }, { 2, 1, 0 } };
    g->AllocateExact(6 * n * n * n, 24 * n * n * n);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          for (const auto& perm : permutations)
          {
            int c[3] = { i, j, k };
            vtkIdType tet[4];
            tet[0] = id(c[0], c[1], c[2]);
            for (int s = 0; s < 3; ++s)
            {
              ++c[perm[s]];
              tet[s + 1] = id(c[0], c[1], c[2]);
            }
            g->InsertNextCell(VTK_TETRA, 4, tet);
          }
    AddField(g);
    return g;
  }();
  return grid;
}

vtkStructuredGrid* Hexes()
{
  static vtkSmartPointer<vtkStructuredGrid> grid = [] {
    auto g = vtkSmartPointer<vtkStructuredGrid>::New();
    g->SetDimensions(101, 101, 101);
    g->SetPoints(Lattice(100, 0.25));
    AddField(g);
    return g;
  }();
  return grid;
}

ScaleMapping Chromatic3()
{
  MappingParameters p;
  p.scale = Scale::Chromatic;
  p.octaves = 3;
  p.rangeMin = 0.0;
  p.rangeMax = 1.0;
  ScaleMapping m;
  std::string error;
  m.Configure(p, error);
  return m;
}

// Closed form: f(P(d)) = threshold.
double ExactDistance(double threshold)
{
  const double s1 = P1[0] + P1[1] + P1[2];
  const double ds = (P2[0] - P1[0]) + (P2[1] - P1[1]) + (P2[2] - P1[2]);
  return (3.0 * threshold - s1) / ds * Length();
}

double MaxError(const std::vector<ModalArea>& areas, const ScaleMapping& m)
{
  double worst = 0.0;
  for (std::size_t a = 1; a < areas.size(); ++a)
    worst = std::max(worst, std::abs(areas[a].start - ExactDistance(m.Threshold(areas[a].degree))));
  return worst;
}

adapter::CellRayTracer& TracerFor(vtkDataSet* data)
{
  static adapter::CellRayTracer tets, hexes;
  adapter::CellRayTracer& t = vtkUnstructuredGrid::SafeDownCast(data) ? tets : hexes;
  t.SetDataSet(data); // built once: unchanged data keeps its locator
  return t;
}

vtkDataSet* MeshOf(int mesh)
{
  return mesh == 0 ? static_cast<vtkDataSet*>(Tets()) : static_cast<vtkDataSet*>(Hexes());
}

void BM_CellsExact(benchmark::State& state)
{
  vtkDataSet* data = MeshOf(static_cast<int>(state.range(0)));
  adapter::CellRayTracer& tracer = TracerFor(data);
  vtkDataArray* f = data->GetPointData()->GetArray("f");
  const ScaleMapping mapping = Chromatic3();
  TraceSet set;
  std::vector<ModalArea> areas;
  double meanCell = 0.0;
  std::int64_t cells = 0;
  for (auto _ : state)
  {
    set.Clear();
    adapter::FallbackCells fallback;
    tracer.Trace(P1, P2, f, true, 0, set, fallback);
    TraceMarchReport report;
    std::vector<CoveredAreas> pieces(1, MarchTraces(set, mapping, 0.0, Length(), 1e-12 * Length(), report));
    double entry = 0.0, exit = 0.0;
    CombineCoverage(pieces, mapping.Map(std::nan("")), 1e-12 * Length(), areas, entry, exit);
    benchmark::DoNotOptimize(areas.data());
  }
  meanCell = MeanTraceLength(set, 0.0, Length(), cells);
  state.counters["max_err_cells"] = MaxError(areas, mapping) / meanCell;
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["areas"] = static_cast<double>(areas.size());
}

void BM_CellsFixedStep(benchmark::State& state)
{
  vtkDataSet* data = MeshOf(static_cast<int>(state.range(0)));
  adapter::CellRayTracer& tracer = TracerFor(data);
  vtkDataArray* f = data->GetPointData()->GetArray("f");
  const ScaleMapping mapping = Chromatic3();
  const double fraction = 1.0 / static_cast<double>(state.range(1));
  TraceSet set;
  std::vector<ModalArea> areas;
  double meanCell = 0.0;
  MarchReport report;
  for (auto _ : state)
  {
    set.Clear();
    adapter::FallbackCells fallback;
    tracer.Trace(P1, P2, f, true, 0, set, fallback);
    SortTraces(set);
    std::int64_t count = 0;
    meanCell = MeanTraceLength(set, 0.0, Length(), count);
    const double entry = std::max(0.0, set.traces.front().start);
    const double exit = std::min(Length(), set.traces.back().end);
    std::string error;
    auto sample = [&set](double d) {
      double v = std::nan("");
      SampleTraces(set, d, v);
      return v;
    };
    areas = MarchFixedStep(sample, mapping, entry, exit, fraction * meanCell, 1 << 26, report, error);
    benchmark::DoNotOptimize(areas.data());
  }
  state.counters["max_err_cells"] = MaxError(areas, mapping) / meanCell;
  state.counters["samples"] = static_cast<double>(report.cellsVisited);
  state.counters["areas"] = static_cast<double>(areas.size());
}

void SetUpFilter(vtkRaySonification* ray, vtkDataSet* data)
{
  ray->SetInputData(data);
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->GetMapping()->SetScale(vtkMIDIMapping::CHROMATIC);
  ray->GetMapping()->SetOctaves(3);
  ray->GetMapping()->SetUseCustomRange(true);
  ray->GetMapping()->SetCustomRange(0.0, 1.0);
  ray->SetPoint1(P1[0], P1[1], P1[2]);
  ray->SetPoint2(P2[0], P2[1], P2[2]);
  ray->SetTotalDuration(0.01); // the march dominates
}

void BM_FilterMove(benchmark::State& state)
{
  vtkNew<vtkRaySonification> ray;
  SetUpFilter(ray, Tets());
  if (state.range(0) == 1)
  {
    ray->SetMarchMethod(vtkRaySonification::FIXED_STEP); // StepSize 0: a quarter of a cell
  }
  ray->Update();
  int iteration = 0;
  for (auto _ : state)
  {
    ray->SetPoint1(P1[0] + 1e-4 * (++iteration % 16), P1[1], P1[2]);
    ray->Update();
  }
  state.counters["locator_builds"] = ray->GetNumberOfLocatorBuilds();
  state.counters["marches"] = ray->GetNumberOfMarches();
}

void BM_FilterFirstUpdate(benchmark::State& state)
{
  for (auto _ : state)
  {
    vtkNew<vtkRaySonification> ray;
    SetUpFilter(ray, Tets());
    ray->Update();
    state.counters["locator_builds"] = ray->GetNumberOfLocatorBuilds();
  }
}

// A face-to-face walk through the tetrahedra: the entry cell by one locator search, then the
// neighbour across the exit face (vtkUnstructuredGrid's links), as a walk-based march would.
void BM_Walk(benchmark::State& state)
{
  vtkUnstructuredGrid* grid = Tets();
  grid->BuildLinks();
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(grid);
  locator->BuildLocator();
  const RayLine line = MakeRayLine(P1, P2);
  std::int64_t visited = 0;
  vtkNew<vtkIdList> points, face, neighbours;
  vtkNew<vtkGenericCell> cell;
  for (auto _ : state)
  {
    visited = 0;
    // The entry point, just inside the cube.
    double d = 0.05 * Length() / 1.1 + 1e-9;
    double x[3], pcoords[3], weights[4];
    for (int a = 0; a < 3; ++a)
      x[a] = line.origin[a] + d * line.direction[a];
    int subId = 0;
    vtkIdType current = locator->FindCell(x, 0.0, cell, subId, pcoords, weights);
    while (current >= 0 && visited < 100000)
    {
      ++visited;
      grid->GetCellPoints(current, points);
      CellNodes nodes;
      nodes.shape = CellShape::Tetra;
      for (int i = 0; i < 4; ++i)
        grid->GetPoint(points->GetId(i), nodes.x[i]);
      TraceSet set;
      TraceCell(nodes, line, current, set);
      if (set.traces.empty())
        break;
      // The exit face: the vertex whose barycentric coordinate vanishes at the exit.
      const double exitD = set.traces.back().end;
      double y[3];
      for (int a = 0; a < 3; ++a)
        y[a] = line.origin[a] + (exitD + 1e-9) * line.direction[a];
      double closest[3], dist2 = 0.0;
      grid->GetCell(current, cell);
      cell->EvaluatePosition(y, closest, subId, pcoords, dist2, weights);
      int drop = static_cast<int>(std::min_element(weights, weights + 4) - weights);
      face->Reset();
      for (int i = 0; i < 4; ++i)
        if (i != drop)
          face->InsertNextId(points->GetId(i));
      grid->GetCellNeighbors(current, face, neighbours);
      current = neighbours->GetNumberOfIds() > 0 ? neighbours->GetId(0) : -1;
    }
    benchmark::DoNotOptimize(visited);
  }
  state.counters["cells_visited"] = static_cast<double>(visited);
}

void BM_Candidates(benchmark::State& state)
{
  vtkUnstructuredGrid* grid = Tets();
  TracerFor(grid);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(grid);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  double a[3] = { P1[0], P1[1], P1[2] }, b[3] = { P2[0], P2[1], P2[2] };
  for (auto _ : state)
  {
    locator->FindCellsAlongLine(a, b, 1e-9 * std::sqrt(3.0), ids);
    benchmark::DoNotOptimize(ids->GetNumberOfIds());
  }
  state.counters["candidates"] = static_cast<double>(ids->GetNumberOfIds());
}
} // namespace

BENCHMARK(BM_CellsExact)->Name("Cells/Tets/Exact")->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CellsExact)->Name("Cells/Hexes/Exact")->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CellsFixedStep)
  ->Name("Cells/Tets/FixedStep")
  ->ArgsProduct({ { 0 }, { 1, 2, 4, 8, 16, 32, 64 } })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CellsFixedStep)
  ->Name("Cells/Hexes/FixedStep")
  ->ArgsProduct({ { 1 }, { 1, 2, 4, 8, 16, 32, 64 } })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FilterMove)->Name("Filter/Tets/MoveExact")->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FilterMove)->Name("Filter/Tets/MoveFixedQuarter")->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FilterFirstUpdate)->Name("Filter/Tets/FirstUpdate")->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Candidates)->Name("Locator/Tets/FindCellsAlongLine")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Walk)->Name("Walk/Tets")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
