// Synthesis cost of each timbre (issue 16): Synthesize on a realistic mode list, a 5 s ray at
// 48 kHz with 100 modes (one every 50 ms, C major over two octaves, the default
// NonOverlapping envelope: each mode has decayed to 1e-3 by the next onset). Counter rtf =
// seconds of audio per second of computation (x real time); goal: Harmonic >= 500.
// A second list, Ringing (the ExponentialInTime envelope with dur = 0.05 s, so k = 0.05 /s),
// lets every mode ring to the end of the buffer (about 50 alive on average): the worst case.
// Core only (no VTK). Run: SonicVolumeTimbreBenchmarks --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include "ModalSynth.h"
#include "Timbre.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{

constexpr double Seconds = 5.0;
constexpr double Rate = 48000.0;

std::vector<sonicvolume::Mode> RayModes()
{
  const int scale[7] = { 0, 2, 4, 5, 7, 9, 11 };
  std::vector<sonicvolume::Mode> modes(100);
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    sonicvolume::Mode& m = modes[i];
    m.key = 60 + 12 * static_cast<int>((i / 7) % 2) + scale[i % 7];
    m.frequency = 440.0 * std::exp2((m.key - 69) / 12.0);
    m.onset = 0.05 * static_cast<double>(i);
    m.duration = 0.05;
    m.amplitude = std::exp(-0.05 * static_cast<double>(i) * 0.2); // absorption along the ray
  }
  return modes;
}

// Arguments: the timbre preset, and 0 = default envelope, 1 = ringing.
void BM_SynthesizeTimbre(benchmark::State& state)
{
  const std::vector<sonicvolume::Mode> modes = RayModes();
  sonicvolume::SynthParameters params;
  params.sampleRate = Rate;
  params.timbre = sonicvolume::MakeTimbre(static_cast<int>(state.range(0)));
  if (state.range(1) == 1)
  {
    params.envelope = sonicvolume::SynthParameters::ExponentialInTime;
  }
  std::vector<float> samples;
  sonicvolume::SynthReport report;
  for (auto _ : state)
  {
    std::string error;
    if (!sonicvolume::Synthesize(modes, Seconds, params, samples, report, error))
    {
      state.SkipWithError(error.c_str());
      break;
    }
    benchmark::DoNotOptimize(samples.data());
  }
  state.SetLabel(params.timbre.name + (state.range(1) == 1 ? " ringing" : " default"));
  state.counters["rtf"] =
    benchmark::Counter(Seconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["samples_per_s"] = benchmark::Counter(
    Seconds * Rate * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["partials"] = static_cast<double>(params.timbre.partials.size());
}
BENCHMARK(BM_SynthesizeTimbre)
  ->ArgsProduct({ { sonicvolume::Timbre::Sine, sonicvolume::Timbre::Harmonic,
                    sonicvolume::Timbre::Bar, sonicvolume::Timbre::Bell },
    { 0, 1 } })
  ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
