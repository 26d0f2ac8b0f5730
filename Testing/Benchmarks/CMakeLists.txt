# Benchmarks
include(MIDIFieldBenchmarks.cmake)
include(RayBenchmarks.cmake)
include(QueryBenchmarks.cmake)
include(AudioBenchmarks.cmake)
include(VortexBenchmarks.cmake)
include(ChordBenchmarks.cmake)
include(VoiceBenchmarks.cmake)
include(TimbreBenchmarks.cmake)
include(CellMarchBenchmarks.cmake)
if (SONICVOLUME_BUILD_GUI)
  # What a user waits for in the GUI (bench_gui_latency.py): the probe it preloads.
  add_subdirectory(GUILatency)
endif ()
