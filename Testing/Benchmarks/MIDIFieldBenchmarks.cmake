# MIDI Field benchmarks (issue: MIDI Field against memcpy and the Python Calculator). Built by
# the normal build so they keep compiling, but never registered as timed tests.
# run_benchmarks.sh (or the `sonicvolume_benchmarks` target) runs them; README.md holds the
# results and the command line.
find_package(benchmark REQUIRED)

add_executable(SonicVolumeBenchmarks BenchMIDIField.cxx)
target_link_libraries(SonicVolumeBenchmarks
  PRIVATE
    SonicVolume::Filters
    SonicVolume::Core   # the core loop is timed alone too (Filters links it privately)
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    benchmark::benchmark)

# Smoke test only: a 16^3 field, a few iterations per case, so the executable is known to run.
# It measures nothing and asserts nothing about time.
add_test(NAME Benchmarks.SonicVolumeBenchmarks.Smoke
  COMMAND SonicVolumeBenchmarks --sv_size=16 --benchmark_min_time=0.001)
set_tests_properties(Benchmarks.SonicVolumeBenchmarks.Smoke PROPERTIES
  LABELS "smoke"
  TIMEOUT 120)

# The real runs: not part of ALL and not a test. Writes results/ under this build directory.
add_custom_target(sonicvolume_benchmarks
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.sh"
    --bench "$<TARGET_FILE:SonicVolumeBenchmarks>"
    --plugin "${SONICVOLUME_PLUGIN_FILE}"
    --out "${CMAKE_CURRENT_BINARY_DIR}/results"
  DEPENDS SonicVolumeBenchmarks SonicVolume
  USES_TERMINAL
  COMMENT "Running the SonicVolume benchmarks (minutes; use an idle machine)")
