# Core tests: GoogleTest against the plain C++ core, no VTK. One executable per test file,
# so each part of the core is tested (and can be built) alone.
foreach (name IN ITEMS ScaleMapping RayMarch ModalSynth AudioFormats NotePattern)
  add_executable(SonicVolumeCoreTest${name} Test${name}.cxx)
  target_link_libraries(SonicVolumeCoreTest${name} PRIVATE SonicVolume::Core GTest::gtest_main)
  gtest_discover_tests(SonicVolumeCoreTest${name} TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
endforeach ()

# The layering rule: Filters/Core must not include VTK. Core is compiled without any VTK
# include path, and this test also fails if a VTK header name appears in an #include there.
add_test(NAME Core.NoVTKIncludes
  COMMAND "${CMAKE_COMMAND}" -DCORE_DIR=${PROJECT_SOURCE_DIR}/Filters/Core
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckNoVTKIncludes.cmake")

# Exported files read back by independent tools: the helper writes known WAV and MIDI files
# with SonicVolume::Core, the script checks them with soxi, ffprobe, sox and mido (installed
# by setup.sh; a missing tool fails the test rather than skipping it).
add_executable(SonicVolumeWriteSampleFiles WriteSampleFiles.cxx)
target_link_libraries(SonicVolumeWriteSampleFiles PRIVATE SonicVolume::Core)
add_test(NAME Core.ExportedFilesReadBack
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_exported_files.py"
          "$<TARGET_FILE:SonicVolumeWriteSampleFiles>" "${CMAKE_CURRENT_BINARY_DIR}/exported-files")
set_tests_properties(Core.ExportedFilesReadBack PROPERTIES TIMEOUT 120)
