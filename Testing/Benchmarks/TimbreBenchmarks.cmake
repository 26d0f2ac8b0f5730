# Timbre synthesis benchmarks (issue 16): Synthesize per timbre preset. Built, never a timed test.
add_executable(SonicVolumeTimbreBenchmarks BenchTimbre.cxx)
target_link_libraries(SonicVolumeTimbreBenchmarks PRIVATE SonicVolume::Core benchmark::benchmark)
