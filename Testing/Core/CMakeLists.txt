# Core tests: GoogleTest against the plain C++ core (Filters/Core), no VTK. One executable per
# test file, so each part of the core is tested (and can be built) alone.
foreach (name IN ITEMS ScaleMapping BulkMapping RayMarch ModalSynth NotePattern PatternScan
    RayScan ContinuousPitch Spectrogram PieceRuns TemporalChange RayVoices RunLengthQuery Timbre
    MultilinearRoots CellTrace TraceMarch)
  add_executable(SonicVolumeCoreTest${name} Test${name}.cxx)
  target_link_libraries(SonicVolumeCoreTest${name} PRIVATE SonicVolume::Core GTest::gtest_main)
  gtest_discover_tests(SonicVolumeCoreTest${name} TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
endforeach ()

# The sound matrix as chords (issue 16).
add_executable(SonicVolumeCoreTestSoundMatrixChords TestSoundMatrixChords.cxx)
target_link_libraries(SonicVolumeCoreTestSoundMatrixChords PRIVATE SonicVolume::Core GTest::gtest_main)
gtest_discover_tests(SonicVolumeCoreTestSoundMatrixChords TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)

# The layering rule: the plain C++ libraries must not include VTK. They are compiled without
# any VTK include path, and these tests also fail if a VTK header name appears in an #include
# in their folders.
foreach (library IN ITEMS Core Audio Superconductor)
  add_test(NAME ${library}.NoVTKIncludes
    COMMAND "${CMAKE_COMMAND}" -DCORE_DIR=${PROJECT_SOURCE_DIR}/Filters/${library}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckNoVTKIncludes.cmake")
endforeach ()
