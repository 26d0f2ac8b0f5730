# VTK-level tests of the filters (GoogleTest linked with the SonicVolume::Filters module).
add_executable(SonicVolumeFilterTests
  TestMIDIField.cxx
  TestNotePatternQuery.cxx
  TestRaySonification.cxx
  TestTemporalSonification.cxx)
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

# Spatialisation on Ray Sonification and the client-side player (OpenAL loopback device; the
# player is the module SonicVolume::Player, built with SONICVOLUME_BUILD_PLAYBACK).
target_sources(SonicVolumeFilterTests PRIVATE TestRaySpatialization.cxx)
if (SONICVOLUME_BUILD_PLAYBACK)
  target_sources(SonicVolumeFilterTests PRIVATE TestSonicAudioPlayer.cxx)
  target_link_libraries(SonicVolumeFilterTests PRIVATE SonicVolume::Player)
endif ()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/spatialization-tmp")
target_compile_definitions(SonicVolumeFilterTests PRIVATE
  SONIC_FILTERS_TMP="${CMAKE_CURRENT_BINARY_DIR}/spatialization-tmp")

# Superconductor case study (issue 6): Vortex Lattice, Vortex Detection, Symmetry Probe.
target_sources(SonicVolumeFilterTests PRIVATE TestVortexFilters.cxx TestSymmetryProbeFilter.cxx)
