# libFuzzer target for the NotePattern core (parser, .mid reader, matchers). The project is
# compiled with GCC, which has no libFuzzer, so the fuzzer is built by invoking clang++
# directly on the core sources it needs: only when clang++ is found and can link a trivial
# fuzzer (the runtime is Debian's libclang-rt-14-dev, installed by setup.sh). Without it the
# target and its test are skipped with a message.
#
# Under ctest it runs in a bounded smoke mode (at most 20000 runs or 30 s, from the seed
# corpus in corpus/); a crash, sanitizer report or broken invariant fails the test. Longer
# runs by hand:  build/Testing/Fuzz/FuzzNotePattern -max_total_time=600 WORKDIR corpus/
find_program(SONICVOLUME_CLANGXX NAMES clang++ clang++-14 clang++-15 clang++-16)

set(fuzz_flags -std=c++17 -O1 -g -fno-omit-frame-pointer
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
set(fuzz_ok FALSE)
if (SONICVOLUME_CLANGXX)
  set(check_source "${CMAKE_CURRENT_BINARY_DIR}/fuzz_check.cxx")
  file(WRITE "${check_source}"
    "#include <cstddef>\n#include <cstdint>\n"
    "extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(
    COMMAND "${SONICVOLUME_CLANGXX}" ${fuzz_flags} "${check_source}"
            -o "${CMAKE_CURRENT_BINARY_DIR}/fuzz_check"
    RESULT_VARIABLE check_result OUTPUT_QUIET ERROR_VARIABLE check_error)
  if (check_result EQUAL 0)
    set(fuzz_ok TRUE)
  else ()
    message(STATUS "SonicVolume: ${SONICVOLUME_CLANGXX} cannot build a libFuzzer target "
                   "(install libclang-rt-14-dev); the fuzz test is skipped. ${check_error}")
  endif ()
else ()
  message(STATUS "SonicVolume: no clang++; the libFuzzer target and its test are skipped")
endif ()

if (fuzz_ok)
  set(core "${PROJECT_SOURCE_DIR}/Filters/Core")
  set(fuzz_sources
    "${CMAKE_CURRENT_SOURCE_DIR}/FuzzNotePattern.cxx"
    "${core}/NotePattern.cxx"
    "${core}/ScaleMapping.cxx")
  set(fuzzer "${CMAKE_CURRENT_BINARY_DIR}/FuzzNotePattern")
  add_custom_command(
    OUTPUT "${fuzzer}"
    COMMAND "${SONICVOLUME_CLANGXX}" ${fuzz_flags} -I "${core}" ${fuzz_sources} -o "${fuzzer}"
    DEPENDS ${fuzz_sources} "${core}/NotePattern.h" "${core}/ScaleMapping.h"
    COMMENT "Building the libFuzzer target FuzzNotePattern with clang++"
    VERBATIM)
  add_custom_target(SonicVolumeFuzzNotePattern ALL DEPENDS "${fuzzer}")

  # New inputs go to the first corpus folder (in the build tree); the committed seeds are
  # only read. Crash reproducers land in the build tree too.
  set(work "${CMAKE_CURRENT_BINARY_DIR}/fuzz-work")
  add_test(NAME Fuzz.NotePattern.Prepare
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${work}/corpus" "${work}/artifacts")
  set_tests_properties(Fuzz.NotePattern.Prepare PROPERTIES FIXTURES_SETUP fuzz_note_pattern)
  add_test(NAME Fuzz.NotePattern.Smoke
    COMMAND "${fuzzer}" -runs=20000 -max_total_time=30 -timeout=10 -rss_limit_mb=2048
            -max_len=4096 -dict=${CMAKE_CURRENT_SOURCE_DIR}/NotePattern.dict
            -artifact_prefix=${work}/artifacts/ -print_final_stats=1
            "${work}/corpus" "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
  set_tests_properties(Fuzz.NotePattern.Smoke PROPERTIES
    FIXTURES_REQUIRED fuzz_note_pattern
    TIMEOUT 120
    LABELS "fuzz")
endif ()
