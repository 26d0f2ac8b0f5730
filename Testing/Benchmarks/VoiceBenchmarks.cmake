# Voices along a ray (issue 16): a 3-voice ray against a 1-voice ray. Built, never a timed test.
add_executable(SonicVolumeVoiceBenchmarks BenchRayVoices.cxx)
target_link_libraries(SonicVolumeVoiceBenchmarks
  PRIVATE
    SonicVolume::Filters
    SonicVolume::Core
    VTK::CommonCore
    VTK::CommonDataModel
    benchmark::benchmark)
