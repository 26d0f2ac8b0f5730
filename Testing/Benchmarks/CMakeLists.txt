# Benchmarks
include(MIDIFieldBenchmarks.cmake)
include(RayBenchmarks.cmake)
include(QueryBenchmarks.cmake)
include(AudioBenchmarks.cmake)
include(VortexBenchmarks.cmake)
include(TimbreBenchmarks.cmake)
