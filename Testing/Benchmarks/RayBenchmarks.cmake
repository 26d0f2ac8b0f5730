# Ray sonification benchmarks (issue: modal ray sonification). Built, never a timed test.
add_executable(SonicVolumeRayBenchmarks BenchRaySonification.cxx)
target_link_libraries(SonicVolumeRayBenchmarks
  PRIVATE
    SonicVolume::Filters
    SonicVolume::Core
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersParallelDIY2
    VTK::FiltersCore
    VTK::FiltersSources
    VTK::ParallelCore
    benchmark::benchmark)
