# Note Pattern Query benchmarks (issue 5): the query against MIDI Field on the same 256^3
# field, rays along Y. Built by the normal build so it keeps compiling; never a timed test.
# Results and the command line: README.md (Note Pattern Query).
# Found here too, so this file stands alone (a repeated find_package is harmless).
find_package(benchmark REQUIRED)

add_executable(SonicVolumeQueryBenchmarks BenchNotePattern.cxx)
target_link_libraries(SonicVolumeQueryBenchmarks
  PRIVATE
    SonicVolume::Filters
    SonicVolume::Core   # the core's matcher is timed alone too (Filters links it privately)
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    benchmark::benchmark)

# Smoke test only: a 16^3 field, a few iterations per case, so the executable is known to
# run. It measures nothing and asserts nothing about time.
add_test(NAME Benchmarks.SonicVolumeQueryBenchmarks.Smoke
  COMMAND SonicVolumeQueryBenchmarks --sv_size=16 --benchmark_min_time=0.001)
set_tests_properties(Benchmarks.SonicVolumeQueryBenchmarks.Smoke PROPERTIES
  LABELS "smoke"
  TIMEOUT 120)
