# Superconductor case study benchmarks (issue 6): vortex detection on a 1024^2 field (core and
# filter) and the latency of a Symmetry Probe pair. Built by the normal build so it keeps
# compiling; never a timed test. Results and the command line: README.md (vortex case study).
# Found here too, so this file stands alone (a repeated find_package is harmless).
find_package(benchmark REQUIRED)

add_executable(SonicVolumeVortexBenchmarks BenchVortex.cxx)
target_link_libraries(SonicVolumeVortexBenchmarks
  PRIVATE
    SonicVolume::Filters
    SonicVolume::Superconductor   # the core detection is timed alone too (Filters links it privately)
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    benchmark::benchmark)

# Smoke test only: a 128^2 field and one iteration per case, so the executable is known to run.
# It measures nothing and asserts nothing about time.
add_test(NAME Benchmarks.SonicVolumeVortexBenchmarks.Smoke
  COMMAND SonicVolumeVortexBenchmarks --sv_size=128 --sv_probe=96 --benchmark_min_time=0.001)
set_tests_properties(Benchmarks.SonicVolumeVortexBenchmarks.Smoke PROPERTIES
  LABELS "smoke"
  TIMEOUT 120)
