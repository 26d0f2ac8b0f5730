# Core tests: GoogleTest against the plain C++ core, no VTK. One executable per test file,
# so each part of the core is tested (and can be built) alone.
foreach (name IN ITEMS ScaleMapping RayMarch ModalSynth AudioFormats)
  add_executable(SonicVolumeCoreTest${name} Test${name}.cxx)
  target_link_libraries(SonicVolumeCoreTest${name} PRIVATE SonicVolume::Core GTest::gtest_main)
  gtest_discover_tests(SonicVolumeCoreTest${name} TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
endforeach ()

# The layering rule: Filters/Core must not include VTK. Core is compiled without any VTK
# include path, and this test also fails if a VTK header name appears in an #include there.
add_test(NAME Core.NoVTKIncludes
  COMMAND "${CMAKE_COMMAND}" -DCORE_DIR=${PROJECT_SOURCE_DIR}/Filters/Core
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckNoVTKIncludes.cmake")
