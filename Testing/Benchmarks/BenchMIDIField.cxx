// SonicVolumeBenchmarks: the MIDI Field filter on an N^3 float32 field (N = 256 by default)
// against memcpy of the same bytes, in the same process and run.
//
// This is a benchmark, not a test: it asserts nothing about time. Run it through
// run_benchmarks.sh (medians of repetitions, JSON + Markdown summary), or by hand:
//
//   SonicVolumeBenchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Extra options (consumed before Google Benchmark parses the rest):
//   --sv_size=N           edge of the cubic field (default 256: 16.8 M voxels, 64 MiB of float)
//   --sv_smp_backend=B    vtkSMPTools::SetBackend(B), e.g. Sequential or STDThread. Without it
//                         VTK's own choice applies (VTK_SMP_BACKEND_IN_USE, else the build's
//                         default, which is Sequential in Debian's ParaView 5.11).
//   --sv_threads=T        vtkSMPTools::Initialize(T) (0 = the backend's default).
//
// Cases (every time is wall-clock, UseRealTime, because the filter may run vtkSMPTools threads;
// items = voxels, so items_per_second compares like with like):
//   Memcpy/Input/4          memcpy of the 4 B/voxel input (64 MiB) into a buffer faulted in
//                           before the loop.
//   Memcpy/FilterBytes/5    memcpy of 5 B/voxel (80 MiB): the bytes the filter reads (4 B
//                           float) plus writes (the 1 B MIDIKey; ScaleDegree and Frequency
//                           are off by default).
//   MemcpyFreshDst/*        the same copies into a buffer malloc'ed and freed every iteration,
//                           so each iteration pays the first-touch page faults, as the filter
//                           does for its freshly allocated output arrays.
//   FirstTouch/1            malloc 1 B/voxel (the filter's default output size), write one
//                           byte per 4 KiB page, free: the page-fault cost alone.
//   Core/Degree             sonicvolume::ScaleMapping::Degree over the raw float buffer, one
//                           thread, degrees into a pre-faulted int buffer: the core's cost.
//   Core/Map                ScaleMapping::Map (degree, key, Hz) into pre-faulted buffers, one
//                           thread: the filter's pass 2 without VTK, threads or allocation.
//   Core/BulkKeys           sonicvolume::BulkMapper (the filter's inner loop) writing keys only
//   Core/BulkKeysLadder     the same with the register lookup switched off (compare ladder)
//                           into a pre-faulted byte buffer, one thread: what Core/Map cost
//                           per value before, vectorised.
//   Core/FiniteRange        finite min/max over the raw buffer, one thread: what a range pass
//                           costs (the filter now takes VTK's cached range instead).
//   MIDIField/Update        vtkMIDIField::Modified() + Update() on the vtkImageData (the
//                           filter's whole RequestData, allocation included), default output:
//                           the 1 B/voxel MIDIKey only (ScaleDegree and Frequency off).
#include "vtkMIDIField.h"

#include "BulkMapping.h"
#include "ScaleMapping.h"

#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkSignedCharArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include "BenchOptions.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
int gSize = 256;

struct FreeDeleter
{
  void operator()(void* p) const { std::free(p); }
};
using Buffer = std::unique_ptr<char, FreeDeleter>;

// malloc + touch every byte, so no page fault is left for the timed loop.
Buffer FaultedBuffer(size_t bytes)
{
  Buffer b(static_cast<char*>(std::malloc(bytes)));
  if (!b)
  {
    std::cerr << "out of memory allocating " << bytes << " bytes\n";
    std::exit(1);
  }
  std::memset(b.get(), 1, bytes);
  return b;
}

// The field, shared by every case. f(i,j,k) = sin(2 pi u) * cos(2 pi v) * cos(pi w) with
// u = i/(N-1) etc., evaluated in double and rounded to float32; x varies fastest (VTK order).
// bench_python_calculator.py builds the identical field (same libm sin/cos on the 1-D factors,
// the same product order) and prints the same BitSum, so both programs map the same bytes.
struct Field
{
  vtkIdType Voxels = 0;
  std::vector<float> Values;
  double Range[2] = { 0.0, 0.0 };
  std::uint64_t BitSum = 0; // sum of the uint32 bit patterns, mod 2^64
  vtkNew<vtkImageData> Image;
};

const Field& GetField()
{
  static Field* field = nullptr;
  if (field)
  {
    return *field;
  }
  field = new Field;
  const int n = gSize;
  const double pi = 3.14159265358979323846;
  std::vector<double> sx(n), cy(n), cz(n);
  for (int i = 0; i < n; ++i)
  {
    const double u = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    sx[i] = std::sin(2.0 * pi * u);
    cy[i] = std::cos(2.0 * pi * u);
    cz[i] = std::cos(pi * u);
  }
  field->Voxels = static_cast<vtkIdType>(n) * n * n;
  field->Values.resize(field->Voxels);
  float* v = field->Values.data();
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        *v++ = static_cast<float>(sx[i] * cy[j] * cz[k]);
      }
    }
  }
  const auto mm = std::minmax_element(field->Values.begin(), field->Values.end());
  field->Range[0] = *mm.first;
  field->Range[1] = *mm.second;
  for (const float f : field->Values)
  {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    field->BitSum += bits;
  }

  field->Image->SetDimensions(n, n, n);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("Field");
  scalars->SetNumberOfTuples(field->Voxels);
  std::memcpy(scalars->GetPointer(0), field->Values.data(), field->Voxels * sizeof(float));
  field->Image->GetPointData()->SetScalars(scalars);
  return *field;
}

sonicvolume::ScaleMapping MajorTwoOctaves(const Field& field)
{
  sonicvolume::MappingParameters p; // Major, 2 octaves, tonic 60, Tonic policy: the defaults
  p.rangeMin = field.Range[0];
  p.rangeMax = field.Range[1];
  sonicvolume::ScaleMapping mapping;
  std::string error;
  if (!mapping.Configure(p, error))
  {
    std::cerr << "ScaleMapping::Configure failed: " << error << "\n";
    std::exit(1);
  }
  return mapping;
}

void SetVoxelCounters(benchmark::State& state, vtkIdType voxels)
{
  state.SetItemsProcessed(state.iterations() * voxels);
  state.counters["voxels"] = static_cast<double>(voxels);
}

// --- memcpy baselines -------------------------------------------------------------------------

void BM_Memcpy(benchmark::State& state)
{
  const vtkIdType voxels = GetField().Voxels;
  const size_t bytes = static_cast<size_t>(state.range(0)) * voxels;
  Buffer src = FaultedBuffer(bytes);
  Buffer dst = FaultedBuffer(bytes);
  for (auto _ : state)
  {
    std::memcpy(dst.get(), src.get(), bytes);
    benchmark::DoNotOptimize(dst.get());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(bytes));
  SetVoxelCounters(state, voxels);
}

void BM_MemcpyFreshDst(benchmark::State& state)
{
  const vtkIdType voxels = GetField().Voxels;
  const size_t bytes = static_cast<size_t>(state.range(0)) * voxels;
  Buffer src = FaultedBuffer(bytes);
  for (auto _ : state)
  {
    // Larger than glibc's mmap threshold: a fresh mapping every time, faulted in by memcpy.
    char* dst = static_cast<char*>(std::malloc(bytes));
    std::memcpy(dst, src.get(), bytes);
    benchmark::DoNotOptimize(dst);
    benchmark::ClobberMemory();
    std::free(dst);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(bytes));
  SetVoxelCounters(state, voxels);
}

void BM_FirstTouch(benchmark::State& state)
{
  const vtkIdType voxels = GetField().Voxels;
  const size_t bytes = static_cast<size_t>(state.range(0)) * voxels;
  for (auto _ : state)
  {
    char* p = static_cast<char*>(std::malloc(bytes));
    for (size_t off = 0; off < bytes; off += 4096)
    {
      p[off] = 1;
    }
    benchmark::DoNotOptimize(p);
    benchmark::ClobberMemory();
    std::free(p);
  }
  state.counters["pages"] = static_cast<double>((bytes + 4095) / 4096);
  SetVoxelCounters(state, voxels);
}

// --- the core alone, one thread -------------------------------------------------------------

void BM_CoreDegree(benchmark::State& state)
{
  const Field& field = GetField();
  const sonicvolume::ScaleMapping mapping = MajorTwoOctaves(field);
  std::vector<int> degrees(field.Voxels, 0);
  const float* f = field.Values.data();
  int* d = degrees.data();
  const vtkIdType n = field.Voxels;
  for (auto _ : state)
  {
    for (vtkIdType t = 0; t < n; ++t)
    {
      d[t] = mapping.Degree(f[t]);
    }
    benchmark::DoNotOptimize(d);
    benchmark::ClobberMemory();
  }
  SetVoxelCounters(state, field.Voxels);
}

void BM_CoreMap(benchmark::State& state)
{
  const Field& field = GetField();
  const sonicvolume::ScaleMapping mapping = MajorTwoOctaves(field);
  std::vector<int> degrees(field.Voxels, 0);
  std::vector<int> keys(field.Voxels, 0);
  std::vector<double> hz(field.Voxels, 0.0);
  const float* f = field.Values.data();
  int* d = degrees.data();
  int* k = keys.data();
  double* h = hz.data();
  const vtkIdType n = field.Voxels;
  for (auto _ : state)
  {
    for (vtkIdType t = 0; t < n; ++t)
    {
      const sonicvolume::Note note = mapping.Map(f[t]);
      d[t] = note.degree;
      k[t] = note.key;
      h[t] = note.frequency;
    }
    benchmark::DoNotOptimize(d);
    benchmark::DoNotOptimize(k);
    benchmark::DoNotOptimize(h);
    benchmark::ClobberMemory();
  }
  SetVoxelCounters(state, field.Voxels);
}

// Arg 1: the default path (the register lookup where the processor has AVX-512); arg 0: the
// compare ladder alone, the path before it and on other processors.
void BM_CoreBulkKeys(benchmark::State& state)
{
  const Field& field = GetField();
  const sonicvolume::ScaleMapping mapping = MajorTwoOctaves(field);
  sonicvolume::BulkMapper bulk(mapping);
  bulk.SetRegisterLookup(state.range(0) != 0);
  state.SetLabel(bulk.UsesRegisterLookup() ? "register lookup" : "compare ladder");
  std::vector<std::int8_t> keys(field.Voxels, 0);
  for (auto _ : state)
  {
    sonicvolume::BulkCounts counts;
    bulk.Map(field.Values.data(), static_cast<std::size_t>(field.Voxels),
      sonicvolume::BulkTargets{ keys.data(), nullptr, nullptr }, counts);
    benchmark::DoNotOptimize(keys.data());
    benchmark::ClobberMemory();
  }
  SetVoxelCounters(state, field.Voxels);
}

void BM_CoreFiniteRange(benchmark::State& state)
{
  const Field& field = GetField();
  const float* f = field.Values.data();
  const vtkIdType n = field.Voxels;
  for (auto _ : state)
  {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    for (vtkIdType t = 0; t < n; ++t)
    {
      const double v = static_cast<double>(f[t]);
      if (std::isfinite(v))
      {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    benchmark::DoNotOptimize(lo);
    benchmark::DoNotOptimize(hi);
  }
  SetVoxelCounters(state, field.Voxels);
}

// --- the filter -----------------------------------------------------------------------------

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
  // A sanity check, not a test of time: the output must hold the keys (1 byte each).
  vtkDataSet* out = filter->GetOutput();
  vtkSignedCharArray* keys = vtkSignedCharArray::SafeDownCast(out->GetPointData()->GetArray("MIDIKey"));
  if (!keys || keys->GetNumberOfTuples() != field.Voxels)
  {
    state.SkipWithError("vtkMIDIField produced no MIDIKey array of the input's size");
    return;
  }
  SetVoxelCounters(state, field.Voxels);
  state.counters["smp_threads"] = vtkSMPTools::GetEstimatedNumberOfThreads();
}

// Every case: wall-clock time (vtkSMPTools threads), milliseconds.
void Common(benchmark::internal::Benchmark* b)
{
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_Memcpy)->Name("Memcpy/Input")->Arg(4)->Apply(Common);
BENCHMARK(BM_Memcpy)->Name("Memcpy/FilterBytes")->Arg(5)->Apply(Common);
BENCHMARK(BM_MemcpyFreshDst)->Name("MemcpyFreshDst/Input")->Arg(4)->Apply(Common);
BENCHMARK(BM_MemcpyFreshDst)->Name("MemcpyFreshDst/FilterBytes")->Arg(5)->Apply(Common);
BENCHMARK(BM_FirstTouch)->Name("FirstTouch/Output")->Arg(1)->Apply(Common);
BENCHMARK(BM_CoreDegree)->Name("Core/Degree")->Apply(Common);
BENCHMARK(BM_CoreMap)->Name("Core/Map")->Apply(Common);
BENCHMARK(BM_CoreBulkKeys)->Name("Core/BulkKeys")->Arg(1)->Apply(Common);
BENCHMARK(BM_CoreBulkKeys)->Name("Core/BulkKeysLadder")->Arg(0)->Apply(Common);
BENCHMARK(BM_CoreFiniteRange)->Name("Core/FiniteRange")->Apply(Common);
BENCHMARK(BM_MIDIFieldUpdate)->Name("MIDIField/Update")->Apply(Common);

} // namespace

int main(int argc, char** argv)
{
  std::string value;
  if (sonicbench::TakeOption(argc, argv, "size", value))
  {
    gSize = std::atoi(value.c_str());
    if (gSize < 2)
    {
      std::cerr << "--sv_size must be at least 2\n";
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
  std::ostringstream range;
  range.precision(9);
  range << field.Range[0] << " " << field.Range[1];
  benchmark::AddCustomContext("sv_field", std::to_string(gSize) + "^3 float32");
  benchmark::AddCustomContext("sv_field_bitsum", std::to_string(field.BitSum));
  benchmark::AddCustomContext("sv_field_range", range.str());
  benchmark::AddCustomContext("vtk_smp_backend", vtkSMPTools::GetBackend());
  benchmark::AddCustomContext(
    "vtk_smp_threads", std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()));
  const char* env = std::getenv("VTK_SMP_BACKEND_IN_USE");
  benchmark::AddCustomContext("env_VTK_SMP_BACKEND_IN_USE", env ? env : "(unset)");

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
