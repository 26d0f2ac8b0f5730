// SonicVolumeRayBenchmarks: ray marching run time against error, Ray Sonification against
// ParaView's Plot Over Line (vtkProbeLineFilter), synthesis speed, and the sound matrix.
//
// A benchmark, not a test: it asserts nothing about time. Errors are reported as counters.
//   SonicVolumeRayBenchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Cases:
//   March/Exact                 core MarchExact along the diagonal of a 256^3 analytic field
//   March/FixedStep/<1/h>       core MarchFixedStep with step h = 1, 1/2 ... 1/64 voxel, sampling
//                               the same trilinear interpolant (so the error is the step's alone)
//     counters: max_err_vox = max |D_i - D_i exact| in voxels against the closed-form
//     crossings of the field f = (x + y + z) / 3 (exactly trilinear), areas = modal areas
//   RaySonification/FixedStep/<n>  the filter on a 256^3 vtkImageData, n samples along the
//                               diagonal (audio kept to 10 ms so the march dominates)
//   ProbeLine/<n>               vtkProbeLineFilter (Plot Over Line) on the same line with the
//                               same number of samples: the ratio of the two is the comparison
//   Probe/<n>                   vtkProbeFilter on a vtkLineSource (the older Plot Over Line)
//   Synthesis/10s48k            core Synthesize: 10 s at 48 kHz of 200 modes; real-time factor
//                               counter rtf = 10 s / time
//   SoundMatrix/512             512 parallel exact rays through a 512^2 slice (the filter)
//   RaySonification/MoveDataRange  one move of Point1 and the update of 3 s of audio on the
//                               256^3 field with the data's own (cached) range
#include "ModalSynth.h"
#include "RayMarch.h"
#include "ScaleMapping.h"

#include "vtkDoubleArray.h"
#include "vtkDummyController.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLineSource.h"
#include "vtkMIDIMapping.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkProbeFilter.h"
#include "vtkProbeLineFilter.h"
#include "vtkRaySonification.h"
#include "vtkTable.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace
{
constexpr int N = 256;

// f = (x + y + z) / 3 on an N^3 unit grid: trilinear exactly, so crossings have closed forms.
// Stored as double: float rounding of (i + j + k) / 3 would make the field non-linear at the
// 1e-5 level and hide the exact march's accuracy.
const std::vector<double>& Ramp()
{
  static std::vector<double> values = [] {
    std::vector<double> v(static_cast<size_t>(N) * N * N);
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i)
          v[i + N * (j + static_cast<size_t>(N) * k)] = (i + j + k) / 3.0;
    return v;
  }();
  return values;
}

sonicvolume::ScaleMapping Chromatic3()
{
  sonicvolume::MappingParameters p;
  p.scale = sonicvolume::Scale::Chromatic;
  p.octaves = 3; // 36 degrees over [0, 255]
  p.rangeMin = 0.0;
  p.rangeMax = N - 1.0;
  sonicvolume::ScaleMapping m;
  std::string error;
  m.Configure(p, error);
  return m;
}

sonicvolume::RegularGrid Grid()
{
  sonicvolume::RegularGrid g;
  g.dims[0] = g.dims[1] = g.dims[2] = N;
  const double* v = Ramp().data();
  g.value = [v](int i, int j, int k) { return v[i + N * (j + static_cast<size_t>(N) * k)]; };
  return g;
}

// The ray: a slightly skewed diagonal, so it crosses cells in every direction.
const double P1[3] = { 0.0, 0.3, 0.7 };
const double P2[3] = { N - 1.0, N - 1.3, N - 1.9 };

double Length()
{
  return std::sqrt((P2[0] - P1[0]) * (P2[0] - P1[0]) + (P2[1] - P1[1]) * (P2[1] - P1[1]) +
    (P2[2] - P1[2]) * (P2[2] - P1[2]));
}

// Closed form: f(P(t)) = (P1x+P1y+P1z + t (dx+dy+dz)) / 3 = threshold.
double ExactDistance(double threshold)
{
  const double s1 = P1[0] + P1[1] + P1[2];
  const double ds = (P2[0] - P1[0]) + (P2[1] - P1[1]) + (P2[2] - P1[2]);
  return (3.0 * threshold - s1) / ds * Length();
}

double MaxError(const std::vector<sonicvolume::ModalArea>& areas, const sonicvolume::ScaleMapping& m)
{
  double worst = 0.0;
  for (size_t a = 1; a < areas.size(); ++a)
  {
    worst = std::max(worst, std::abs(areas[a].start - ExactDistance(m.Threshold(areas[a].degree))));
  }
  return worst;
}

double Trilinear(const sonicvolume::RegularGrid& g, const double x[3])
{
  int i[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    const double c = std::min(std::max(x[a], 0.0), N - 1.0);
    i[a] = std::min(static_cast<int>(c), N - 2);
    f[a] = c - i[a];
  }
  double v = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
    v += w * g.value(i[0] + di, i[1] + dj, i[2] + dk);
  }
  return v;
}

void BM_MarchExact(benchmark::State& state)
{
  const auto grid = Grid();
  const auto mapping = Chromatic3();
  std::vector<sonicvolume::ModalArea> areas;
  for (auto _ : state)
  {
    sonicvolume::MarchReport report;
    areas = sonicvolume::MarchExact(grid, mapping, P1, P2, report);
    benchmark::DoNotOptimize(areas.data());
  }
  state.counters["areas"] = static_cast<double>(areas.size());
  state.counters["max_err_vox"] = MaxError(areas, mapping);
}

void BM_MarchFixedStep(benchmark::State& state)
{
  const auto grid = Grid();
  const auto mapping = Chromatic3();
  const double h = 1.0 / static_cast<double>(state.range(0));
  const double length = Length();
  auto sample = [&](double d) {
    double x[3];
    for (int a = 0; a < 3; ++a)
      x[a] = P1[a] + (P2[a] - P1[a]) * (d / length);
    return Trilinear(grid, x);
  };
  std::vector<sonicvolume::ModalArea> areas;
  for (auto _ : state)
  {
    sonicvolume::MarchReport report;
    std::string error;
    areas = sonicvolume::MarchFixedStep(sample, mapping, 0.0, length, h, 1LL << 40, report, error);
    benchmark::DoNotOptimize(areas.data());
  }
  state.counters["areas"] = static_cast<double>(areas.size());
  state.counters["samples"] = std::ceil(length / h);
  state.counters["max_err_vox"] = MaxError(areas, mapping);
}

vtkImageData* RampImage()
{
  static vtkNew<vtkImageData> image;
  if (image->GetNumberOfPoints() == 0)
  {
    image->SetDimensions(N, N, N);
    vtkNew<vtkDoubleArray> f;
    f->SetName("f");
    f->SetArray(const_cast<double*>(Ramp().data()), static_cast<vtkIdType>(Ramp().size()), 1);
    image->GetPointData()->SetScalars(f);
  }
  return image;
}

void BM_RaySonificationFixedStep(benchmark::State& state)
{
  const int samples = static_cast<int>(state.range(0));
  vtkNew<vtkRaySonification> ray;
  ray->SetInputData(RampImage());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(P1);
  ray->SetPoint2(P2);
  ray->SetMarchMethod(vtkRaySonification::FIXED_STEP);
  ray->SetStepSize(Length() / samples);
  ray->SetTotalDuration(0.01);
  ray->GetMapping()->SetScale(vtkMIDIMapping::CHROMATIC);
  ray->GetMapping()->SetOctaves(3);
  // The custom range is the data's: without it the filter scans all 16.7 M values for the
  // range, which Plot Over Line does not need either.
  ray->GetMapping()->SetUseCustomRange(true);
  ray->GetMapping()->SetCustomRange(0.0, N - 1.0);
  int toggle = 0;
  for (auto _ : state)
  {
    ray->SetPoint1(P1[0] + 1e-9 * (++toggle % 2), P1[1], P1[2]); // force a new march
    ray->Update();
  }
  state.counters["samples"] = samples;
}

// One ray move as the user makes it: the default exact march, the data's own range (no
// custom range: the range comes from the array's cached range, which a move must not
// recompute), 3 s of audio. Point1 moves by a fraction of a voxel each iteration.
void BM_RayMoveDataRange(benchmark::State& state)
{
  vtkNew<vtkRaySonification> ray;
  ray->SetInputData(RampImage());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(P1);
  ray->SetPoint2(P2);
  ray->SetTimeMode(vtkRaySonification::TOTAL_DURATION);
  ray->SetTotalDuration(3.0);
  ray->Update(); // the first execution (range included), not timed
  double shift = 0.0;
  for (auto _ : state)
  {
    shift = shift > 0.5 ? 0.0 : shift + 0.013;
    ray->SetPoint1(P1[0] + shift, P1[1], P1[2]);
    ray->Update();
  }
  state.counters["modes"] = static_cast<double>(
    vtkTable::SafeDownCast(ray->GetOutputDataObject(2))->GetNumberOfRows());
}

void BM_ProbeLine(benchmark::State& state)
{
  const int samples = static_cast<int>(state.range(0));
  vtkNew<vtkImageData> source;
  source->ShallowCopy(RampImage());
  vtkNew<vtkProbeLineFilter> probe;
  probe->SetInputData(source);
  probe->SetSamplingPattern(vtkProbeLineFilter::SAMPLE_LINE_UNIFORMLY);
  probe->SetLineResolution(samples - 1);
  vtkNew<vtkDummyController> controller; // the filter needs one, even serially
  probe->SetController(controller);
  vtkNew<vtkLineSource> line; // Plot Over Line's source
  line->SetPoint1(P1[0], P1[1], P1[2]);
  line->SetPoint2(P2[0], P2[1], P2[2]);
  probe->SetSourceConnection(line->GetOutputPort());
  int toggle = 0;
  for (auto _ : state)
  {
    line->SetPoint1(P1[0] + 1e-9 * (++toggle % 2), P1[1], P1[2]);
    probe->Update();
  }
  state.counters["samples"] = samples;
}

// The classic probe of older Plot Over Line: vtkProbeFilter over a vtkLineSource's points, which
// finds the image's cells analytically instead of building a locator.
void BM_Probe(benchmark::State& state)
{
  const int samples = static_cast<int>(state.range(0));
  vtkNew<vtkImageData> source;
  source->ShallowCopy(RampImage());
  vtkNew<vtkLineSource> line;
  line->SetPoint1(P1[0], P1[1], P1[2]);
  line->SetPoint2(P2[0], P2[1], P2[2]);
  line->SetResolution(samples - 1);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputConnection(line->GetOutputPort());
  probe->SetSourceData(source);
  int toggle = 0;
  for (auto _ : state)
  {
    line->SetPoint1(P1[0] + 1e-9 * (++toggle % 2), P1[1], P1[2]);
    probe->Update();
  }
  state.counters["samples"] = samples;
}

void BM_Synthesis(benchmark::State& state)
{
  std::vector<sonicvolume::Mode> modes(200);
  for (size_t i = 0; i < modes.size(); ++i)
  {
    modes[i].key = 60 + static_cast<int>(i % 24);
    modes[i].frequency = 440.0 * std::exp2((modes[i].key - 69) / 12.0);
    modes[i].onset = 0.05 * i;
    modes[i].duration = 0.05;
    modes[i].amplitude = 1.0;
  }
  sonicvolume::SynthParameters params;
  std::vector<float> samples;
  for (auto _ : state)
  {
    sonicvolume::SynthReport report;
    std::string error;
    sonicvolume::Synthesize(modes, 10.0, params, samples, report, error);
    benchmark::DoNotOptimize(samples.data());
  }
  state.counters["rtf"] = benchmark::Counter(10.0 * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_SoundMatrix(benchmark::State& state)
{
  const int n = 512;
  vtkNew<vtkImageData> slice;
  slice->SetDimensions(n, n, 1);
  vtkNew<vtkFloatArray> f;
  f->SetName("f");
  f->SetNumberOfTuples(static_cast<vtkIdType>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      f->SetValue(i + n * j, static_cast<float>(std::sin(0.05 * i) * std::cos(0.031 * j)));
  slice->GetPointData()->SetScalars(f);
  vtkNew<vtkRaySonification> ray;
  ray->SetInputData(slice);
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 0.0, 0.0);
  ray->SetPoint2(n - 1.0, 0.0, 0.0);
  ray->SetNumberOfRays(n);
  ray->SetSweepVector(0.0, n - 1.0, 0.0);
  ray->SetMatrixColumns(n);
  ray->SetTotalDuration(0.01);
  int toggle = 0;
  for (auto _ : state)
  {
    ray->SetPoint1(1e-9 * (++toggle % 2), 0.0, 0.0);
    ray->Update();
  }
  state.counters["rays"] = n;
}
} // namespace

BENCHMARK(BM_MarchExact)->Name("March/Exact")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MarchFixedStep)->Name("March/FixedStep")->RangeMultiplier(2)->Range(1, 64)
  ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RaySonificationFixedStep)->Name("RaySonification/FixedStep")->Arg(443)->Arg(7088)
  ->Unit(benchmark::kMillisecond)->UseRealTime();
// Plot Over Line rebuilds a cell locator over the 16.7 M cells on every execution: seconds per
// iteration, so one iteration per repetition.
BENCHMARK(BM_RayMoveDataRange)->Name("RaySonification/MoveDataRange")
  ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ProbeLine)->Name("ProbeLine")->Arg(443)->Arg(7088)->Iterations(1)
  ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Probe)->Name("Probe")->Arg(443)->Arg(7088)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Synthesis)->Name("Synthesis/10s48k")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SoundMatrix)->Name("SoundMatrix/512")->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
