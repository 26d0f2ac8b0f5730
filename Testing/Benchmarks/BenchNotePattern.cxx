// SonicVolumeQueryBenchmarks: Note Pattern Query against MIDI Field on the same N^3 float32
// field (N = 256 by default), all rays along Y, in the same process and run. The issue's
// goal: the query at most 2x the time of MIDI Field.
//
// This is a benchmark, not a test: it asserts nothing about time. Run by hand:
//
//   SonicVolumeQueryBenchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Extra options (consumed before Google Benchmark parses the rest):
//   --sv_size=N           edge of the cubic field (default 256: 16.8 M voxels, 64 MiB of float)
//   --sv_smp_backend=B    vtkSMPTools::SetBackend(B), e.g. Sequential or STDThread (without it
//                         VTK's choice applies: VTK_SMP_BACKEND_IN_USE, else Sequential in
//                         Debian's ParaView 5.11)
//   --sv_threads=T        vtkSMPTools::Initialize(T) (0 = the backend's default)
//
// The field: f = sin(0.07 x) cos(0.05 y) + 0.5 sin(0.11 z + 0.03 y) on integer grid
// coordinates: smooth, so the rays along Y have runs of many lengths (C major, two octaves
// from C4, over the data's range: MIDI Field's defaults). The pattern is the first three run
// keys of the central ray, so it occurs at least once.
//
// Cases (wall-clock time, UseRealTime; items = voxels):
//   MIDIField/Update                      vtkMIDIField: Modified() + Update() (range pass,
//                                         mapping, the default output: 1 B/voxel MIDIKey)
//   NotePatternQuery/Y/Exact              the query, keys mapped on the fly, KMP
//   NotePatternQuery/Y/TransposedTol1     transposed with tolerance 1 (Shift-And)
//   NotePatternQuery/Y/ExactMinRun2       exact with MinimumRunLength 2
//   NotePatternQuery/Y/ExactHeldAtMostN   exact with HeldAtMost = N: a run-length query whose
//                                         bound keeps every match (the length test's own cost)
//   NotePatternQuery/Y/ExactHeldAtLeast4  exact with HeldAtLeast 4 (a slow-gradient query)
//   NotePatternQuery/Y/ExistingKeys       exact on a precomputed int MIDIKey array (no mapping)
//   NotePatternQuery/X/Exact, Z/Exact     the other axes (contiguous rays, and stride nx*ny)
//   Core/RunLengthKmpAlongY               the core's RLE + KMP over precomputed keys, rays
//                                         along Y copied to a contiguous buffer, one thread
//   Core/RunLengthKmpAlongYHeldAtMostN    the same with every note bounded (at most N samples:
//                                         every match kept), lengths gathered and tested
#include "vtkMIDIField.h"
#include "vtkNotePatternQuery.h"

#include "NotePattern.h"
#include "ScaleMapping.h"

#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSignedCharArray.h"
#include "vtkSmartPointer.h"

#include "BenchOptions.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace
{
int gSize = 256;

struct Field
{
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkImageData> KeyImage; // the same grid with an int MIDIKey array
  std::vector<int> Keys;                   // C major, two octaves, over the data's range
  std::vector<int> Pattern;
  vtkIdType Voxels = 0;
};

const Field& GetField()
{
  static Field field = [] {
    Field f;
    const int n = gSize;
    f.Voxels = static_cast<vtkIdType>(n) * n * n;
    f.Image = vtkSmartPointer<vtkImageData>::New();
    f.Image->SetDimensions(n, n, n);
    vtkNew<vtkFloatArray> values;
    values->SetName("f");
    values->SetNumberOfTuples(f.Voxels);
    float* v = values->GetPointer(0);
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
        {
          const float value = static_cast<float>(
            std::sin(0.07 * x) * std::cos(0.05 * y) + 0.5 * std::sin(0.11 * z + 0.03 * y));
          v[x + static_cast<vtkIdType>(n) * (y + static_cast<vtkIdType>(n) * z)] = value;
          lo = std::min(lo, double(value));
          hi = std::max(hi, double(value));
        }
    f.Image->GetPointData()->SetScalars(values);

    sonicvolume::MappingParameters p; // C major, two octaves from C4
    p.rangeMin = lo;
    p.rangeMax = hi;
    sonicvolume::ScaleMapping mapping;
    std::string error;
    if (!mapping.Configure(p, error))
    {
      std::cerr << error << "\n";
      std::exit(1);
    }
    f.Keys.resize(static_cast<std::size_t>(f.Voxels));
    vtkNew<vtkIntArray> keys;
    keys->SetName("MIDIKey");
    keys->SetNumberOfTuples(f.Voxels);
    for (vtkIdType t = 0; t < f.Voxels; ++t)
    {
      f.Keys[t] = mapping.Map(v[t]).key;
      keys->SetValue(t, f.Keys[t]);
    }
    f.KeyImage = vtkSmartPointer<vtkImageData>::New();
    f.KeyImage->SetDimensions(n, n, n);
    f.KeyImage->GetPointData()->SetScalars(keys);

    // The pattern: the first three run keys of the central ray along Y.
    std::vector<int> ray(n);
    for (int y = 0; y < n; ++y)
      ray[y] = f.Keys[n / 2 + static_cast<vtkIdType>(n) * (y + static_cast<vtkIdType>(n) * (n / 2))];
    std::vector<sonicvolume::KeyRun> runs;
    sonicvolume::RunLengthEncode(ray.data(), ray.size(), 1, runs);
    for (std::size_t r = 0; r < runs.size() && f.Pattern.size() < 3; ++r)
      f.Pattern.push_back(runs[r].key);
    return f;
  }();
  return field;
}

void SetVoxelCounters(benchmark::State& state, vtkIdType voxels)
{
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(voxels));
  state.counters["voxels"] = static_cast<double>(voxels);
}

void BM_MIDIFieldUpdate(benchmark::State& state)
{
  const Field& field = GetField();
  vtkNew<vtkMIDIField> filter;
  filter->SetInputData(field.Image);
  filter->Update(); // first execution outside the timing (pipeline set-up)
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
    benchmark::ClobberMemory();
  }
  vtkSignedCharArray* keys =
    vtkSignedCharArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("MIDIKey"));
  if (!keys || keys->GetNumberOfTuples() != field.Voxels)
  {
    state.SkipWithError("vtkMIDIField produced no MIDIKey array of the input's size");
    return;
  }
  SetVoxelCounters(state, field.Voxels);
  state.counters["smp_threads"] = vtkSMPTools::GetEstimatedNumberOfThreads();
}

enum Variant
{
  EXACT = 0,
  TRANSPOSED_TOL1 = 1,
  EXACT_MINRUN2 = 2,
  EXISTING_KEYS = 3,
  EXACT_HELD_ALL = 4, // HeldAtMost = N: every note bounded, every match kept (the test's cost)
  EXACT_HELD_SLOW = 5 // HeldAtLeast 4: a slow-gradient query (drops the short-run matches)
};

void BM_QueryUpdate(benchmark::State& state)
{
  const Field& field = GetField();
  const int axis = static_cast<int>(state.range(0));
  const int variant = static_cast<int>(state.range(1));
  vtkNew<vtkNotePatternQuery> filter;
  filter->SetInputData(variant == EXISTING_KEYS ? field.KeyImage : field.Image);
  filter->SetPattern(sonicvolume::KeysToString(field.Pattern).c_str());
  filter->SetScanDirection(axis);
  if (variant == TRANSPOSED_TOL1)
  {
    filter->SetMatchMode(vtkNotePatternQuery::TRANSPOSED);
    filter->SetTolerance(1);
  }
  if (variant == EXACT_MINRUN2)
  {
    filter->SetMinimumRunLength(2);
  }
  if (variant == EXACT_HELD_ALL)
  {
    filter->SetHeldAtMost(gSize);
  }
  if (variant == EXACT_HELD_SLOW)
  {
    filter->SetHeldAtLeast(4);
  }
  filter->Update();
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
    benchmark::ClobberMemory();
  }
  vtkDataSet* out = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  vtkDataArray* marks = out->GetPointData()->GetArray("PatternMatch");
  // A slow query may drop every match of the pattern; the others find it at least once.
  const vtkIdType least = variant == EXACT_HELD_SLOW ? 0 : 1;
  if (!marks || marks->GetNumberOfTuples() != field.Voxels || filter->GetNumberOfMatches() < least)
  {
    state.SkipWithError("vtkNotePatternQuery gave no PatternMatch array or no match");
    return;
  }
  SetVoxelCounters(state, field.Voxels);
  state.counters["matches"] = static_cast<double>(filter->GetNumberOfMatches());
  state.counters["max_runs_per_ray"] = static_cast<double>(filter->GetMaximumRunsPerRay());
  state.counters["smp_threads"] = vtkSMPTools::GetEstimatedNumberOfThreads();
  state.SetLabel(sonicvolume::KeysToNoteNames(field.Pattern));
}

void BM_CoreRunLengthKmp(benchmark::State& state)
{
  const Field& field = GetField();
  const vtkIdType n = gSize;
  sonicvolume::NotePatternMatcher matcher;
  std::string error;
  matcher.Configure(field.Pattern, sonicvolume::MatchMode::Exact, 0, error);
  // Bounded: every note at most N samples (keeps every match), so the run lengths are
  // gathered and every key match tested: the cost a run-length query adds to the same scan.
  const bool bounded = state.range(0) != 0;
  sonicvolume::RunBounds atMostN;
  atMostN.maximum = static_cast<std::size_t>(n);
  if (bounded)
  {
    matcher.SetRunBounds(std::vector<sonicvolume::RunBounds>(field.Pattern.size(), atMostN), error);
  }
  std::vector<int> ray(static_cast<std::size_t>(n));
  std::vector<sonicvolume::KeyRun> runs;
  std::vector<int> runKeys;
  std::vector<std::size_t> runLengths;
  std::vector<sonicvolume::RunMatch> matches;
  std::size_t found = 0;
  for (auto _ : state)
  {
    found = 0;
    for (vtkIdType z = 0; z < n; ++z)
      for (vtkIdType x = 0; x < n; ++x)
      {
        for (vtkIdType y = 0; y < n; ++y)
          ray[y] = field.Keys[x + n * (y + n * z)];
        sonicvolume::RunLengthEncode(ray.data(), ray.size(), 1, runs);
        runKeys.resize(runs.size());
        for (std::size_t r = 0; r < runs.size(); ++r)
          runKeys[r] = runs[r].key;
        matches.clear();
        if (bounded)
        {
          runLengths.resize(runs.size());
          for (std::size_t r = 0; r < runs.size(); ++r)
            runLengths[r] = runs[r].Length();
          matcher.Find(runKeys, runLengths, matches);
        }
        else
        {
          matcher.Find(runKeys, matches);
        }
        found += matches.size();
      }
    benchmark::DoNotOptimize(found);
  }
  SetVoxelCounters(state, field.Voxels);
  state.counters["matches"] = static_cast<double>(found);
}

void Common(benchmark::internal::Benchmark* b)
{
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_MIDIFieldUpdate)->Name("MIDIField/Update")->Apply(Common);
BENCHMARK(BM_QueryUpdate)->Name("NotePatternQuery/Y/Exact")->Args({ 1, EXACT })->Apply(Common);
BENCHMARK(BM_QueryUpdate)->Name("NotePatternQuery/Y/TransposedTol1")->Args({ 1, TRANSPOSED_TOL1 })->Apply(Common);
BENCHMARK(BM_QueryUpdate)->Name("NotePatternQuery/Y/ExactMinRun2")->Args({ 1, EXACT_MINRUN2 })->Apply(Common);
BENCHMARK(BM_QueryUpdate)->Name("NotePatternQuery/Y/ExactHeldAtMostN")->Args({ 1, EXACT_HELD_ALL })->Apply(Common);
BENCHMARK(BM_QueryUpdate)->Name("NotePatternQuery/Y/ExactHeldAtLeast4")->Args({ 1, EXACT_HELD_SLOW })->Apply(Common);
BENCHMARK(BM_QueryUpdate)->Name("NotePatternQuery/Y/ExistingKeys")->Args({ 1, EXISTING_KEYS })->Apply(Common);
BENCHMARK(BM_QueryUpdate)->Name("NotePatternQuery/X/Exact")->Args({ 0, EXACT })->Apply(Common);
BENCHMARK(BM_QueryUpdate)->Name("NotePatternQuery/Z/Exact")->Args({ 2, EXACT })->Apply(Common);
BENCHMARK(BM_CoreRunLengthKmp)->Name("Core/RunLengthKmpAlongY")->Arg(0)->Apply(Common);
BENCHMARK(BM_CoreRunLengthKmp)->Name("Core/RunLengthKmpAlongYHeldAtMostN")->Arg(1)->Apply(Common);

} // namespace

int main(int argc, char** argv)
{
  std::string value;
  if (sonicbench::TakeOption(argc, argv, "size", value))
  {
    gSize = std::atoi(value.c_str());
    if (gSize < 4)
    {
      std::cerr << "--sv_size must be at least 4\n";
      return 1;
    }
  }
  if (!sonicbench::TakeSMPOptions(argc, argv))
  {
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  const Field& field = GetField();
  benchmark::AddCustomContext("sv_field", std::to_string(gSize) + "^3 float32");
  benchmark::AddCustomContext("sv_pattern", sonicvolume::KeysToNoteNames(field.Pattern));
  benchmark::AddCustomContext("vtk_smp_backend", vtkSMPTools::GetBackend());
  benchmark::AddCustomContext(
    "vtk_smp_threads", std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()));
  const char* env = std::getenv("VTK_SMP_BACKEND_IN_USE");
  benchmark::AddCustomContext("env_VTK_SMP_BACKEND_IN_USE", env ? env : "(unset)");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
