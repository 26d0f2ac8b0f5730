# Sound matrix chords (issue 16) against the Ray Sonification update that made the matrix.
# Built, never a timed test.
add_executable(SonicVolumeChordBenchmarks BenchSoundMatrixChords.cxx)
target_link_libraries(SonicVolumeChordBenchmarks
  PRIVATE
    SonicVolume::Filters
    SonicVolume::Core
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    benchmark::benchmark)
