# Benchmarks
include(AudioBenchmarks.cmake)
include(QueryBenchmarks.cmake)
