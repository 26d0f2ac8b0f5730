# SONICVOLUME_SANITIZE=ON only (see the top-level CMakeLists.txt): an object library that every
# test executable links, so the sanitizers' options and the LeakSanitizer suppressions apply to
# any run of a test binary (ctest, gtest discovery at build time, or by hand) without setting
# ASAN_OPTIONS / LSAN_OPTIONS / UBSAN_OPTIONS. Options set in the environment still win.
add_library(SonicVolumeSanitizerDefaults OBJECT SanitizerDefaults.cxx)
target_compile_definitions(SonicVolumeSanitizerDefaults PRIVATE
  SONICVOLUME_LSAN_SUPPRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
