# Core tests: GoogleTest against the plain C++ core, no VTK.
add_executable(SonicVolumeCoreTests
  TestAudioFormats.cxx
  TestModalSynth.cxx
  TestRayMarch.cxx
  TestScaleMapping.cxx)
target_link_libraries(SonicVolumeCoreTests PRIVATE SonicVolume::Core GTest::gtest_main)
gtest_discover_tests(SonicVolumeCoreTests TEST_PREFIX "Core.")

# The layering rule: Filters/Core must not include VTK. Core is compiled without any VTK
# include path, and this test also fails if a VTK header name appears in an #include there.
add_test(NAME Core.NoVTKIncludes
  COMMAND "${CMAKE_COMMAND}" -DCORE_DIR=${PROJECT_SOURCE_DIR}/Filters/Core
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckNoVTKIncludes.cmake")
