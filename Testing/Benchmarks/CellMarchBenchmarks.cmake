# The exact march through unstructured and curvilinear cells (issue 25): time against error,
# one ray through 1M tetrahedra, a ray move without a locator rebuild, locator against a walk.
# Built, never a timed test. It drives the Filters module's cell walker (SonicRayCells.h, a
# private header of Filters/) directly.
add_executable(SonicVolumeCellMarchBenchmarks BenchCellMarch.cxx)
target_include_directories(SonicVolumeCellMarchBenchmarks PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_link_libraries(SonicVolumeCellMarchBenchmarks
  PRIVATE
    SonicVolume::Filters
    SonicVolume::Core
    VTK::CommonCore
    VTK::CommonDataModel
    benchmark::benchmark)
