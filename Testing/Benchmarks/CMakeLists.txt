# Benchmarks
include(MIDIFieldBenchmarks.cmake)
include(AudioBenchmarks.cmake)
include(QueryBenchmarks.cmake)
