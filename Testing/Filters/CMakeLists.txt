# VTK-level tests of the filters (GoogleTest linked with the SonicVolume::Filters module).
add_executable(SonicVolumeFilterTests
  TestMIDIField.cxx
  TestNotePatternQuery.cxx
  TestRaySonification.cxx)
target_link_libraries(SonicVolumeFilterTests PRIVATE
  SonicVolume::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::CommonMath
  VTK::FiltersGeneral
  VTK::ImagingCore
  GTest::gtest_main)
gtest_discover_tests(SonicVolumeFilterTests TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 30)
