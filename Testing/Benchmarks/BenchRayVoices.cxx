// SonicVolumeVoiceBenchmarks: the cost of voices along a ray (issue 16's goal: a 3-voice ray
// costs at most 2x a 1-voice ray on 256^3).
//
// A benchmark, not a test: it asserts nothing about time.
//   SonicVolumeVoiceBenchmarks --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
//
// Cases (Ray Sonification on a 256^3 float image of a smooth non-polynomial field, so the
// gradient and curvature voices change along the ray; an oblique diagonal ray, the exact march,
// 3 s of audio, the field voice with the data's own cached range):
//   Voices/<n>/Move   one move of Point1 and the update (march of every voice, modes, mixed
//                     synthesis): n = 1 the field alone; 3 the field, its gradient magnitude
//                     and its curvature along the ray. Counter modes = modes of all voices.
//   Voices/<n>/Audio  only an audio setting changed (a gain): modes and synthesis, no march.
//   March/<quantity>  the core alone: the range along the ray and the exact march of one
//                     voice through the same field (0 Field, 1 GradientMagnitude, 2 Curvature;
//                     the derived node values computed afresh each time), 14 degrees.
#include "RayMarch.h"
#include "RayVoices.h"
#include "ScaleMapping.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRaySonification.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <string>

namespace
{
constexpr int N = 256;
const double P1[3] = { 0.0, 0.3, 0.7 };
const double P2[3] = { N - 1.0, N - 1.3, N - 1.9 };

// f = sin(x / 17) cos(y / 23) + 0.5 sin(z / 11): smooth, a few periods across the volume.
vtkImageData* Waves()
{
  static vtkSmartPointer<vtkImageData> image = [] {
    auto im = vtkSmartPointer<vtkImageData>::New();
    im->SetDimensions(N, N, N);
    vtkNew<vtkFloatArray> f;
    f->SetName("f");
    f->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
    float* v = f->GetPointer(0);
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i)
          v[i + N * (j + static_cast<vtkIdType>(N) * k)] =
            static_cast<float>(std::sin(i / 17.0) * std::cos(j / 23.0) + 0.5 * std::sin(k / 11.0));
    im->GetPointData()->SetScalars(f);
    return im;
  }();
  return image;
}

void Configure(vtkRaySonification* ray, int voices)
{
  ray->SetInputData(Waves());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(P1[0], P1[1], P1[2]);
  ray->SetPoint2(P2[0], P2[1], P2[2]);
  ray->SetTimeMode(vtkRaySonification::TOTAL_DURATION);
  ray->SetTotalDuration(3.0);
  ray->SetNumberOfVoices(voices);
  ray->SetVoiceQuantity(vtkRaySonification::GRADIENT_MAGNITUDE, vtkRaySonification::CURVATURE,
    vtkRaySonification::FIELD);
  ray->Update(); // the first execution (the field's range), not timed
}

void Modes(benchmark::State& state, vtkRaySonification* ray)
{
  state.counters["modes"] = static_cast<double>(
    vtkTable::SafeDownCast(ray->GetOutputDataObject(2))->GetNumberOfRows());
}

void BM_VoicesMove(benchmark::State& state)
{
  vtkNew<vtkRaySonification> ray;
  Configure(ray, static_cast<int>(state.range(0)));
  double shift = 0.0;
  for (auto _ : state)
  {
    shift = shift > 0.5 ? 0.0 : shift + 0.013;
    ray->SetPoint1(P1[0] + shift, P1[1], P1[2]);
    ray->Update();
  }
  Modes(state, ray);
}

void BM_VoicesAudio(benchmark::State& state)
{
  vtkNew<vtkRaySonification> ray;
  Configure(ray, static_cast<int>(state.range(0)));
  double gain = 1.0;
  for (auto _ : state)
  {
    gain = gain > 0.9 ? 0.8 : 1.0;
    ray->SetVoiceGain(gain, 0.5, 0.5, 0.5);
    ray->Update();
  }
  Modes(state, ray);
}
void BM_MarchVoice(benchmark::State& state)
{
  const float* v = vtkFloatArray::SafeDownCast(Waves()->GetPointData()->GetScalars())->GetPointer(0);
  sonicvolume::RegularGrid field;
  field.dims[0] = field.dims[1] = field.dims[2] = N;
  field.value = [v](int i, int j, int k) {
    return static_cast<double>(v[i + N * (j + static_cast<vtkIdType>(N) * k)]);
  };
  const auto quantity = static_cast<sonicvolume::VoiceQuantity>(state.range(0));
  const double direction[3] = { P2[0] - P1[0], P2[1] - P1[1], P2[2] - P1[2] };
  std::size_t areas = 0;
  for (auto _ : state)
  {
    const sonicvolume::RegularGrid grid = sonicvolume::DerivedGrid(field, quantity, direction);
    double range[2] = { std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity() };
    sonicvolume::NodeRangeAlongSegment(grid, P1, P2, range);
    sonicvolume::MappingParameters p;
    p.rangeMin = range[0];
    p.rangeMax = range[1];
    sonicvolume::ScaleMapping mapping;
    std::string error;
    mapping.Configure(p, error);
    sonicvolume::MarchReport report;
    areas = sonicvolume::MarchExact(grid, mapping, P1, P2, report).size();
  }
  state.counters["areas"] = static_cast<double>(areas);
}
} // namespace

BENCHMARK(BM_MarchVoice)->Name("March")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_VoicesMove)->Name("Voices/Move")->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_VoicesAudio)->Name("Voices/Audio")->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
