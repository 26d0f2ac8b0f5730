// SonicVolumeVortexBenchmarks: the superconductor case study (issue 6).
//
// This is a benchmark, not a test: it asserts nothing about time. Run by hand:
//
//   SonicVolumeVortexBenchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Extra options (consumed before Google Benchmark parses the rest):
//   --sv_size=N     edge of the square field (default 1024: 1 Mi points, h = 0.1 xi, b = 0.5,
//                   about 830 vortices)
//   --sv_probe=N    edge of the probe's field (default 256)
//
// Cases (wall-clock time, UseRealTime):
//   Source/VortexLattice                 vtkVortexLatticeSource: the LLL field, phase, J (N^2)
//   Core/DetectVortices                  winding numbers + bilinear zeros on the N^2 field
//                                        (Landau-gauge links), one thread
//   Core/DetectMinima                    the fallback on |psi|^2 alone
//   Filter/VortexDetection               vtkVortexDetection: detection, vtkDelaunay2D, psi_6,
//                                        the ROI layer (copy of every array), 64 ray pairs
//   Probe/PairLatency/<seconds>          vtkSymmetryProbe, Modified() + Update(): two exact
//                                        marches, the area integrals, two syntheses at 48 kHz
//                                        of a pair lasting <seconds>, the comparisons
//   Probe/MarchAndCompareOnly            the same with 0.05 s of audio: the non-audio part
#include "vtkSymmetryProbe.h"
#include "vtkVortexDetection.h"
#include "vtkVortexLatticeSource.h"

#include "VortexDetection.h"
#include "VortexLattice.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{
int gSize = 1024;
int gProbeSize = 256;
namespace vx = sonicvolume::vortex;

bool TakeOption(int& argc, char** argv, const char* name, std::string& value)
{
  const std::string prefix = std::string("--sv_") + name + "=";
  for (int i = 1; i < argc; ++i)
  {
    if (std::strncmp(argv[i], prefix.c_str(), prefix.size()) == 0)
    {
      value = argv[i] + prefix.size();
      for (int j = i; j + 1 < argc; ++j)
      {
        argv[j] = argv[j + 1];
      }
      --argc;
      return true;
    }
  }
  return false;
}

void Configure(vtkVortexLatticeSource* source, int n)
{
  source->SetFitToUnitCells(false);
  source->SetDimensions(n, n);
  source->SetSpacing(0.1, 0.1);
  source->SetMagneticField(0.5);
  source->SetLatticeOffset(0.013, 0.021);
}

const vx::GeneratedLattice& CoreField()
{
  static vx::GeneratedLattice lattice;
  static bool made = false;
  if (!made)
  {
    vx::LatticeParameters p;
    p.b = 0.5;
    p.anchor[0] = 0.013;
    p.anchor[1] = 0.021;
    vx::Grid2D grid;
    grid.nx = grid.ny = gSize;
    grid.spacing[0] = grid.spacing[1] = 0.1;
    std::string error;
    if (!vx::GenerateLattice(p, grid, lattice, error))
    {
      std::cerr << error << "\n";
      std::exit(1);
    }
    made = true;
  }
  return lattice;
}

void SourceVortexLattice(benchmark::State& state)
{
  vtkNew<vtkVortexLatticeSource> source;
  Configure(source, gSize);
  for (auto _ : state)
  {
    source->Modified();
    source->Update();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(gSize) * gSize);
}

void CoreDetectVortices(benchmark::State& state)
{
  const vx::GeneratedLattice& lattice = CoreField();
  std::vector<vx::DetectedVortex> found;
  vx::DetectionReport report;
  std::string error;
  for (auto _ : state)
  {
    vx::DetectVortices(lattice.field, found, report, error);
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["vortices"] = static_cast<double>(found.size());
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(gSize) * gSize);
}

void CoreDetectMinima(benchmark::State& state)
{
  const vx::GeneratedLattice& lattice = CoreField();
  std::vector<double> psi2(lattice.field.psi.size());
  for (std::size_t k = 0; k < psi2.size(); ++k)
  {
    psi2[k] = std::norm(lattice.field.psi[k]);
  }
  std::vector<vx::DetectedVortex> found;
  vx::DetectionReport report;
  std::string error;
  for (auto _ : state)
  {
    vx::DetectMinima(lattice.field.grid, psi2, 0.25, found, report, error);
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["vortices"] = static_cast<double>(found.size());
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(gSize) * gSize);
}

void FilterVortexDetection(benchmark::State& state)
{
  vtkNew<vtkVortexLatticeSource> source;
  Configure(source, gSize);
  source->Update();
  vtkNew<vtkImageData> field;
  field->ShallowCopy(source->GetOutputDataObject(0));
  vtkNew<vtkVortexDetection> detection;
  detection->SetInputData(field);
  for (auto _ : state)
  {
    detection->Modified();
    detection->Update();
  }
  state.counters["vortices"] =
    static_cast<double>(vtkPolyData::SafeDownCast(detection->GetOutputDataObject(0))->GetNumberOfPoints());
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(gSize) * gSize);
}

void ProbePair(benchmark::State& state, double seconds)
{
  vtkNew<vtkVortexLatticeSource> source;
  Configure(source, gProbeSize);
  source->Update();
  vtkNew<vtkImageData> field;
  field->ShallowCopy(source->GetOutputDataObject(0));
  vtkNew<vtkSymmetryProbe> probe;
  probe->SetInputData(field);
  probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi2");
  // A suggested-style pair: from the vortex nearest the centre through a neighbour (extended
  // by a quarter bond each side), and its 60-degree image about that vortex.
  vtkPolyData* truth = vtkPolyData::SafeDownCast(source->GetOutputDataObject(1));
  const double mid = 0.5 * 0.1 * (gProbeSize - 1);
  double c[3] = { 0, 0, 0 }, n[3] = { 0, 0, 0 }, best = 1e300, second = 1e300;
  for (vtkIdType k = 0; k < truth->GetNumberOfPoints(); ++k)
  {
    double p[3];
    truth->GetPoint(k, p);
    const double r = std::hypot(p[0] - mid, p[1] - mid);
    if (r < best)
    {
      best = r;
      std::copy(p, p + 3, c);
    }
  }
  for (vtkIdType k = 0; k < truth->GetNumberOfPoints(); ++k)
  {
    double p[3];
    truth->GetPoint(k, p);
    const double r = std::hypot(p[0] - c[0], p[1] - c[1]);
    if (r > 1e-9 && r < second)
    {
      second = r;
      std::copy(p, p + 3, n);
    }
  }
  probe->SetPoint1(c[0] - 0.25 * (n[0] - c[0]), c[1] - 0.25 * (n[1] - c[1]), 0.0);
  probe->SetPoint2(n[0] + 0.25 * (n[0] - c[0]), n[1] + 0.25 * (n[1] - c[1]), 0.0);
  probe->SetRotationCentre(c[0], c[1], 0.0);
  probe->SetRotationAngle(60.0);
  probe->SetTotalDuration(seconds);
  probe->SetSampleRate(48000);
  for (auto _ : state)
  {
    probe->Modified();
    probe->Update();
  }
  state.counters["cents"] = probe->GetMaximumCents();
  state.counters["audio_s"] = seconds;
}

} // namespace

BENCHMARK(SourceVortexLattice)->Name("Source/VortexLattice")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(CoreDetectVortices)->Name("Core/DetectVortices")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(CoreDetectMinima)->Name("Core/DetectMinima")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(FilterVortexDetection)->Name("Filter/VortexDetection")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(ProbePair, 1s, 1.0)->Name("Probe/PairLatency/1s")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(ProbePair, 3s, 3.0)->Name("Probe/PairLatency/3s")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(ProbePair, short, 0.05)->Name("Probe/MarchAndCompareOnly")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  std::string value;
  if (TakeOption(argc, argv, "size", value))
  {
    gSize = std::atoi(value.c_str());
    if (gSize < 16)
    {
      std::cerr << "--sv_size must be at least 16\n";
      return 1;
    }
  }
  if (TakeOption(argc, argv, "probe", value))
  {
    gProbeSize = std::atoi(value.c_str());
    if (gProbeSize < 96)
    {
      std::cerr << "--sv_probe must be at least 96 (the rays need about 10 xi)\n";
      return 1;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::AddCustomContext("sv_field", std::to_string(gSize) + "^2, h = 0.1 xi, b = 0.5 (LLL)");
  benchmark::AddCustomContext("sv_probe_field", std::to_string(gProbeSize) + "^2, h = 0.1 xi");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
