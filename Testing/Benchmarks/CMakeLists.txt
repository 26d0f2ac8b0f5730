# Benchmarks
include(MIDIFieldBenchmarks.cmake)
include(RayBenchmarks.cmake)
include(QueryBenchmarks.cmake)
include(AudioBenchmarks.cmake)
include(VortexBenchmarks.cmake)
include(ChordBenchmarks.cmake)
include(VoiceBenchmarks.cmake)
include(TimbreBenchmarks.cmake)
