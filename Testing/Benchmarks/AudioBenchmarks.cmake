# Binaural rendering benchmarks (issue 4): SonicVolume's renderer with the KEMAR HRIRs against
# OpenAL Soft's HRTF mixer on the loopback device, one run. Built, never a timed test; the
# results and the command are in README.md (Binaural rendering).
find_package(benchmark REQUIRED)
add_executable(SonicVolumeAudioBenchmarks BenchBinaural.cxx)
target_link_libraries(SonicVolumeAudioBenchmarks
  PRIVATE
    SonicVolume::Audio
    PkgConfig::SONIC_OPENAL
    benchmark::benchmark)

# Smoke test only: 0.2 s of audio, one iteration per case, so the executable is known to run.
add_test(NAME Benchmarks.SonicVolumeAudioBenchmarks.Smoke
  COMMAND SonicVolumeAudioBenchmarks --audio_seconds=0.2 --benchmark_min_time=0.001)
set_tests_properties(Benchmarks.SonicVolumeAudioBenchmarks.Smoke PROPERTIES
  LABELS "smoke" TIMEOUT 120)

# The real run (10 s of audio, 5 repetitions): not part of ALL and not a test.
add_custom_target(sonicvolume_audio_benchmarks
  COMMAND SonicVolumeAudioBenchmarks --benchmark_repetitions=5
          --benchmark_report_aggregates_only=false
  DEPENDS SonicVolumeAudioBenchmarks
  USES_TERMINAL
  COMMENT "Running the binaural rendering benchmarks (about a minute; use an idle machine)")
