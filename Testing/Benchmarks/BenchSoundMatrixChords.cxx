// SonicVolumeChordBenchmarks: the sound matrix played as chords (issue 16) against the Ray
// Sonification update that made the matrix.
//
// A benchmark, not a test: it asserts nothing about time.
//   SonicVolumeChordBenchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Field: f = sin(0.05 x) cos(0.031 y) on a 128^3 unit grid (float), 16 parallel exact
// rays along x, swept over y, 256 matrix columns, 5 s of audio (the defaults).
// Cases:
//   RaySonification/16x256      the Ray Sonification update (Point1 moved by 1e-9): 16 exact
//                               marches, modes, 5 s of ray 0's audio, the 16 x 256 matrix
//   Chords/16x256/Held          Sound Matrix Chords on that matrix, default properties (held
//                               notes, all rays): frames, notes, 5 s of mixed audio, 3 tables
//   Chords/16x256/ReStruck      the same with HoldNotes off (one mode per voice per column)
//   ChordFrames/16x256          the core alone, frames and held notes (no synthesis)
//     counters: notes = modes synthesised, frames = columns
#include "SoundMatrixChords.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRaySonification.h"
#include "vtkSoundMatrixChords.h"
#include "vtkTable.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace
{
constexpr int N = 128;
constexpr int Rays = 16;
constexpr int Columns = 256;

vtkImageData* Field()
{
  static vtkNew<vtkImageData> image;
  if (image->GetNumberOfPoints() == 0)
  {
    image->SetDimensions(N, N, N);
    vtkNew<vtkFloatArray> f;
    f->SetName("f");
    f->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i)
          f->SetValue(i + N * (j + static_cast<vtkIdType>(N) * k),
            static_cast<float>(std::sin(0.05 * i) * std::cos(0.031 * j)));
    image->GetPointData()->SetScalars(f);
  }
  return image;
}

// Ray Sonification with 16 rays across the field's middle slice, updated once.
struct Scan
{
  vtkNew<vtkRaySonification> Ray;
  Scan()
  {
    this->Ray->SetInputData(Field());
    this->Ray->SetPoint1(0.0, 0.0, N / 2.0);
    this->Ray->SetPoint2(N - 1.0, 0.0, N / 2.0);
    this->Ray->SetNumberOfRays(Rays);
    this->Ray->SetSweepVector(0.0, N - 1.0, 0.0);
    this->Ray->SetMatrixColumns(Columns);
    this->Ray->Update();
  }
};

void BM_RaySonification(benchmark::State& state)
{
  Scan scan;
  int toggle = 0;
  for (auto _ : state)
  {
    scan.Ray->SetPoint1(1e-9 * (++toggle % 2), 0.0, N / 2.0);
    scan.Ray->Update();
  }
}

void BM_Chords(benchmark::State& state)
{
  Scan scan;
  vtkNew<vtkSoundMatrixChords> chords;
  chords->SetInputConnection(scan.Ray->GetOutputPort(3));
  chords->SetHoldNotes(state.range(0) != 0);
  for (auto _ : state)
  {
    chords->Modified();
    chords->Update();
  }
  state.counters["notes"] = static_cast<double>(
    vtkTable::SafeDownCast(chords->GetOutputDataObject(2))->GetNumberOfRows());
}

void BM_ChordFrames(benchmark::State& state)
{
  Scan scan;
  auto* matrix = vtkImageData::SafeDownCast(scan.Ray->GetOutputDataObject(3));
  auto* keys = matrix->GetPointData()->GetArray("MIDIKey");
  sonicvolume::KeyMatrix m;
  m.rays = Rays;
  m.columns = Columns;
  for (vtkIdType i = 0; i < keys->GetNumberOfTuples(); ++i)
    m.keys.push_back(static_cast<int>(keys->GetTuple1(i)));
  std::vector<sonicvolume::ChordFrame> frames;
  std::string error;
  std::size_t notes = 0;
  for (auto _ : state)
  {
    sonicvolume::BuildChordFrames(m, sonicvolume::ChordSettings(), frames, error);
    notes = sonicvolume::ChordNotes(frames, true).size();
    benchmark::DoNotOptimize(notes);
  }
  state.counters["notes"] = static_cast<double>(notes);
  state.counters["frames"] = static_cast<double>(frames.size());
}
} // namespace

BENCHMARK(BM_RaySonification)->Name("RaySonification/16x256")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Chords)->Name("Chords/16x256/Held")->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Chords)->Name("Chords/16x256/ReStruck")->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ChordFrames)->Name("ChordFrames/16x256")->Unit(benchmark::kMicrosecond)->UseRealTime();

BENCHMARK_MAIN();
