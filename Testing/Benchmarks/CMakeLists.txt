# Benchmarks
include(AudioBenchmarks.cmake)
