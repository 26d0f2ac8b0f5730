# VTK-level tests of the filters (GoogleTest linked with the SonicVolume::Filters module).
add_executable(SonicVolumeFilterTests
  TestMIDIField.cxx
  TestNotePatternQuery.cxx
  TestRunLengthQueryFilter.cxx
  TestRaySonification.cxx
  TestSonicRecordedMapping.cxx
  TestTemporalSonification.cxx)
target_link_libraries(SonicVolumeFilterTests PRIVATE
  SonicVolume::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::CommonMath
  VTK::FiltersCore
  VTK::FiltersGeneral
  VTK::ImagingCore
  GTest::gtest_main)
gtest_discover_tests(SonicVolumeFilterTests TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 30)

# Spatialisation on Ray Sonification and the client-side player (OpenAL loopback device; the
# player is the module SonicVolume::Player, built with SONICVOLUME_BUILD_PLAYBACK).
target_sources(SonicVolumeFilterTests PRIVATE TestRaySpatialization.cxx)
if (SONICVOLUME_BUILD_PLAYBACK)
  target_sources(SonicVolumeFilterTests PRIVATE TestSonicAudioPlayer.cxx TestSonicAudioPlayerStream.cxx)
  target_link_libraries(SonicVolumeFilterTests PRIVATE SonicVolume::Player)
endif ()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/spatialization-tmp")
target_compile_definitions(SonicVolumeFilterTests PRIVATE
  SONIC_FILTERS_TMP="${CMAKE_CURRENT_BINARY_DIR}/spatialization-tmp")

# Superconductor case study (issue 6): Vortex Lattice, Vortex Detection, Symmetry Probe.
target_sources(SonicVolumeFilterTests PRIVATE TestVortexFilters.cxx TestSymmetryProbeFilter.cxx)

# The sound matrix as chords (issue 16), on a real Ray Sonification matrix: its own executable,
# linked with the core (the FFTW spectrum helper) and the audio library (the MIDI reader).
add_executable(SonicVolumeChordFilterTests TestSoundMatrixChordsFilter.cxx)
target_link_libraries(SonicVolumeChordFilterTests PRIVATE
  SonicVolume::Filters
  SonicVolume::Core
  SonicVolume::Audio
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::IOCore
  GTest::gtest_main)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/chords-tmp")
target_compile_definitions(SonicVolumeChordFilterTests PRIVATE
  SONIC_CHORDS_TMP="${CMAKE_CURRENT_BINARY_DIR}/chords-tmp")
gtest_discover_tests(SonicVolumeChordFilterTests TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 30)
# Issue 14: the range over all time steps (Filters/SonicTimeRangeSweep.h).
target_sources(SonicVolumeFilterTests PRIVATE TestTimeRange.cxx)
# Voices along a ray (issue 16): the FFT check uses the Spectrogram core (FFTW).
target_sources(SonicVolumeFilterTests PRIVATE TestRaySonificationVoices.cxx)
target_link_libraries(SonicVolumeFilterTests PRIVATE SonicVolume::Core)
# Timbres (issue 16): the Timbre property of Ray Sonification and Symmetry Probe, the MIDI program.
target_sources(SonicVolumeFilterTests PRIVATE TestTimbreFilters.cxx)
# Exact crossings on every grid type (issue 25): the issue's scenario and closed forms on image,
# rectilinear, curvilinear, tetrahedral and hexahedral data, cell data, blocks, AMR, locators.
target_sources(SonicVolumeFilterTests PRIVATE TestExactMarch.cxx TestExactMarchBlocks.cxx)
target_link_libraries(SonicVolumeFilterTests PRIVATE VTK::FiltersCore)
