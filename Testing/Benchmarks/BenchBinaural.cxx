// Binaural rendering benchmarks (issue 4): our renderer (Binaural.h: KEMAR HRIRs from
// libmysofa, 558 taps at 48 kHz, FFTW overlap-save, a crossfaded filter update per block)
// against OpenAL Soft's own HRTF mixer (its default-48000.mhr data set, 32-tap minimum-phase
// HRIRs with integer delays, direct time-domain convolution) rendering the same trajectory
// through the loopback device. Both: a 10 s mono source at 48 kHz moving past the listener
// on a straight line (from 10 m to the left-front, past 3 m in front, to 10 m to the
// right-front), the position updated every block.
//
// Reported: real-time factor (seconds of audio per second of computing: the "RTF" counter),
// and at the end, in one run, the ratio of the two. Usage:
//   SonicVolumeAudioBenchmarks [--audio_seconds=10] [google benchmark flags]
#include "Binaural.h"
#include "SofaHrtf.h"

#include <AL/al.h>
#include <AL/alc.h>
#include <AL/alext.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
// Google Benchmark 1.8 replaced Run::error_occurred (1.7, Debian bookworm) by Run::skipped
// (1.9, trixie); the overload that compiles against the installed version is the one chosen.
template <typename R>
auto RunFailed(const R& run, int) -> decltype(static_cast<bool>(run.skipped))
{
  return static_cast<bool>(run.skipped);
}
template <typename R>
bool RunFailed(const R& run, long)
{
  return run.error_occurred;
}

constexpr double Rate = 48000.0;
double AudioSeconds = 10.0;

std::vector<float> Signal()
{
  // A sum of decaying partials and a little noise: the content does not change the cost.
  const size_t n = static_cast<size_t>(AudioSeconds * Rate);
  std::vector<float> x(n);
  std::mt19937 gen(1);
  std::uniform_real_distribution<float> u(-0.05f, 0.05f);
  for (size_t i = 0; i < n; ++i)
  {
    const double t = i / Rate;
    x[i] = static_cast<float>(0.3 * std::sin(2 * M_PI * 440.0 * t) + 0.2 * std::sin(2 * M_PI * 660.0 * t)) + u(gen);
  }
  return x;
}

// The source at time t, in the listener's SOFA frame (+x front, +y left, +z up), metres.
void SourceAt(double t, double p[3])
{
  const double f = t / AudioSeconds;
  p[0] = 3.0;
  p[1] = 10.0 - 20.0 * f;
  p[2] = 0.0;
}

sonicvolume::Trajectory Path()
{
  sonicvolume::Trajectory path;
  for (int k = 0; k <= 100; ++k)
  {
    const double t = AudioSeconds * k / 100.0;
    double p[3];
    SourceAt(t, p);
    path.times.push_back(t);
    path.points.push_back({ p[0], p[1], p[2] });
  }
  return path;
}

void BM_SonicVolumeBinaural(benchmark::State& state)
{
  std::string error;
  auto kemar = sonicvolume::OpenSofaHrtf("/usr/share/libmysofa/default.sofa", Rate, error);
  if (!kemar)
  {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::vector<float> mono = Signal();
  const sonicvolume::Trajectory path = Path();
  sonicvolume::SpatialParameters p;
  p.mode = sonicvolume::SpatialMode::Hrtf;
  p.sampleRate = Rate;
  p.blockSize = static_cast<int>(state.range(0));
  p.crossfade = static_cast<int>(state.range(1)) ? p.blockSize : 0;
  p.referenceDistance = 3.0;
  p.hrtf = kemar;
  std::vector<float> left, right;
  sonicvolume::SpatialReport report;
  for (auto _ : state)
  {
    if (!sonicvolume::Spatialize(mono, path, sonicvolume::Listener(), p, left, right, report, error))
    {
      state.SkipWithError(error.c_str());
      return;
    }
    benchmark::DoNotOptimize(left.data());
    benchmark::DoNotOptimize(right.data());
  }
  state.counters["RTF"] = benchmark::Counter(AudioSeconds * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["taps"] = kemar->FilterLength();
  state.counters["filter_updates"] = static_cast<double>(report.filterUpdates);
}
BENCHMARK(BM_SonicVolumeBinaural)
  ->ArgNames({ "block", "crossfade" })
  ->Args({ 256, 1 })
  ->Args({ 64, 1 })
  ->Args({ 128, 1 })
  ->Args({ 512, 1 })
  ->Args({ 1024, 1 })
  ->Args({ 256, 0 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// OpenAL Soft's HRTF mixer through the loopback device: the same source, its position set
// every `block` frames (OpenAL interpolates its HRIRs and fades between them itself).
void BM_OpenALSoftHrtf(benchmark::State& state)
{
  const int block = static_cast<int>(state.range(0));
  auto openLoopback = reinterpret_cast<ALCdevice*(ALC_APIENTRY*)(const ALCchar*)>(
    alcGetProcAddress(nullptr, "alcLoopbackOpenDeviceSOFT"));
  auto render = reinterpret_cast<void(ALC_APIENTRY*)(ALCdevice*, ALCvoid*, ALCsizei)>(
    alcGetProcAddress(nullptr, "alcRenderSamplesSOFT"));
  ALCdevice* device = openLoopback ? openLoopback(nullptr) : nullptr;
  if (!device || !render)
  {
    state.SkipWithError("no OpenAL loopback device");
    return;
  }
  const ALCint attributes[] = { ALC_FORMAT_CHANNELS_SOFT, ALC_STEREO_SOFT, ALC_FORMAT_TYPE_SOFT,
    ALC_FLOAT_SOFT, ALC_FREQUENCY, static_cast<ALCint>(Rate), ALC_HRTF_SOFT, ALC_TRUE, 0 };
  ALCcontext* context = alcCreateContext(device, attributes);
  alcMakeContextCurrent(context);
  ALCint hrtfStatus = 0;
  alcGetIntegerv(device, ALC_HRTF_STATUS_SOFT, 1, &hrtfStatus);
  const ALCchar* hrtfName = alcGetString(device, ALC_HRTF_SPECIFIER_SOFT);
  if (hrtfStatus != ALC_HRTF_ENABLED_SOFT)
  {
    state.SkipWithError("OpenAL Soft did not enable its HRTF");
    alcMakeContextCurrent(nullptr);
    alcDestroyContext(context);
    alcCloseDevice(device);
    return;
  }
  state.SetLabel(hrtfName ? hrtfName : "");
  const std::vector<float> mono = Signal();
  ALuint buffer = 0, source = 0;
  alGenBuffers(1, &buffer);
  alBufferData(buffer, AL_FORMAT_MONO_FLOAT32, mono.data(),
    static_cast<ALsizei>(mono.size() * sizeof(float)), static_cast<ALsizei>(Rate));
  alGenSources(1, &source);
  alSourcei(source, AL_BUFFER, static_cast<ALint>(buffer));
  alSourcef(source, AL_REFERENCE_DISTANCE, 3.0f); // 1/r from 3 m, as ours
  alDistanceModel(AL_INVERSE_DISTANCE);
  std::vector<float> out(2 * static_cast<size_t>(block));
  const size_t frames = mono.size();
  for (auto _ : state)
  {
    alSourceRewind(source);
    alSourcePlay(source);
    for (size_t done = 0; done < frames; done += block)
    {
      // SOFA (+x front, +y left, +z up) -> OpenAL (+x right, +y up, -z front).
      double p[3];
      SourceAt((done + 0.5 * block) / Rate, p);
      alSource3f(source, AL_POSITION, static_cast<float>(-p[1]), static_cast<float>(p[2]),
        static_cast<float>(-p[0]));
      render(device, out.data(), block);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["RTF"] = benchmark::Counter(AudioSeconds * state.iterations(), benchmark::Counter::kIsRate);
  alDeleteSources(1, &source);
  alDeleteBuffers(1, &buffer);
  alcMakeContextCurrent(nullptr);
  alcDestroyContext(context);
  alcCloseDevice(device);
}
BENCHMARK(BM_OpenALSoftHrtf)->ArgName("block")->Arg(256)->Arg(64)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();

// Collects the wall and CPU time of each case (the median with --benchmark_repetitions) so
// the ratio can be printed after the table. Both renderers compute on the calling thread, so
// CPU time is the fairer measure on a loaded machine.
class RatioReporter : public benchmark::ConsoleReporter
{
public:
  RatioReporter()
    : ConsoleReporter(isatty(1) ? OO_Defaults : OO_Tabular) // no colour codes in files
  {
  }
  struct Times
  {
    double wall = 0.0, cpu = 0.0;
  };
  void ReportRuns(const std::vector<Run>& runs) override
  {
    for (const Run& r : runs)
    {
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (RunFailed(r, 0) || !(r.run_type == Run::RT_Iteration || median))
      {
        continue;
      }
      const std::string name = r.run_name.str();
      if (r.run_type == Run::RT_Iteration && this->HaveMedian.count(name))
      {
        continue;
      }
      const double unit = r.time_unit == benchmark::kMillisecond ? 1e3
        : r.time_unit == benchmark::kMicrosecond                  ? 1e6
                                                                  : 1e9;
      this->Seconds[name] = { r.GetAdjustedRealTime() / unit, r.GetAdjustedCPUTime() / unit };
      if (median)
      {
        this->HaveMedian[name] = true;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, Times> Seconds;
  std::map<std::string, bool> HaveMedian;
};
} // namespace

int main(int argc, char** argv)
{
  setenv("ALSOFT_CONF", "/dev/null", 1); // no user alsoft.conf changes OpenAL's mixer
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
  {
    if (std::strncmp(argv[i], "--audio_seconds=", 16) == 0)
    {
      AudioSeconds = std::atof(argv[i] + 16);
    }
    else
    {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nSide by side (%.1f s of audio at 48 kHz, position updated every 256 frames):\n", AudioSeconds);
  const auto ours = reporter.Seconds.find("BM_SonicVolumeBinaural/block:256/crossfade:1/real_time");
  const auto theirs = reporter.Seconds.find("BM_OpenALSoftHrtf/block:256/real_time");
  if (ours != reporter.Seconds.end() && theirs != reporter.Seconds.end())
  {
    const auto& a = ours->second;
    const auto& b = theirs->second;
    std::printf("  %-42s %10s %10s\n", "", "RTF (CPU)", "RTF (wall)");
    std::printf("  %-42s %10.1f %10.1f\n", "SonicVolume binaural (KEMAR, 558 taps)", AudioSeconds / a.cpu, AudioSeconds / a.wall);
    std::printf("  %-42s %10.1f %10.1f\n", "OpenAL Soft HRTF mixer (default-48000.mhr)", AudioSeconds / b.cpu, AudioSeconds / b.wall);
    std::printf("  %-42s %10.2f %10.2f\n", "time ratio SonicVolume / OpenAL Soft", a.cpu / b.cpu, a.wall / b.wall);
  }
  benchmark::Shutdown();
  return 0;
}
