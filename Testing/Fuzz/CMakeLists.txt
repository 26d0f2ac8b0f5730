# libFuzzer targets for the plain C++ core. The project is compiled with GCC, which has no
# libFuzzer, so each fuzzer is built by invoking clang++ directly on the core sources it
# needs: only when clang++ is found and can link a trivial fuzzer (the runtime is Debian's
# libclang-rt-14-dev, installed by setup.sh). Without it the targets and tests are skipped
# with a message.
#
#   FuzzNotePattern   pattern parser, .mid reader, run-length encoding and matchers
#   FuzzMapping       ScaleMapping (Configure, Degree, Map, thresholds, continuous pitch) and
#                     BulkMapper == ScaleMapping::Map, with extreme ranges and values
#   FuzzWavReader     ReadWav (libsndfile) on arbitrary files, and the WriteWav/ReadWav round
#                     trip through SonicVolume's libsndfile wrapper (virtual I/O, WAVEX mask)
#   FuzzMidiWriter    WriteMidiFile from random modes, read back with ReadMidiFileNoteKeys
#   FuzzSofa          OpenSofaHrtf (libmysofa) on arbitrary files, then GetFilter
#
# Under ctest (label fuzz) each runs in a bounded smoke mode from its seed corpus (a fixed
# number of runs or seconds, whichever comes first); a crash, sanitizer report or broken
# invariant fails the test. New inputs go to a work folder in the build tree; the committed
# seeds are only read. Long runs by hand, e.g. for hours (README.md in this folder):
#   build/Testing/Fuzz/FuzzMapping -max_total_time=14400 -jobs=2 WORK Testing/Fuzz/corpus-mapping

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
  # The plain C++ libraries' folders: SOURCES are given relative to Filters/.
  set(plain "${PROJECT_SOURCE_DIR}/Filters")
  set(plain_includes -I "${plain}/Core" -I "${plain}/Audio" -I "${plain}/Superconductor")
  set(fuzz_work_root "${CMAKE_CURRENT_BINARY_DIR}/fuzz-work")

  # sonicvolume_add_fuzzer(NAME <name> SOURCES <Core/... or Audio/... .cxx...> [LIBS <-l...>] CORPUS <folder>
  #   [TEST_NAME <ctest name>] [ARGS <extra libFuzzer options>] [FRESH])
  # builds Fuzz<name> from Fuzz<name>.cxx and those library sources, and adds the ctest pair
  # Fuzz.<TEST_NAME>.Prepare (work folders; FRESH: the work corpus emptied first, so every
  # smoke run starts from the committed seeds alone) and Fuzz.<TEST_NAME>.Smoke (the bounded
  # run). Smoke runs use a fixed -seed, so a fresh checkout mutates the same inputs each time
  # and a failure reproduces.
  function (sonicvolume_add_fuzzer)
    cmake_parse_arguments(F "FRESH" "NAME;CORPUS;TEST_NAME" "SOURCES;LIBS;ARGS" ${ARGN})
    if (NOT F_TEST_NAME)
      set(F_TEST_NAME "${F_NAME}")
    endif ()
    set(fuzzer "${CMAKE_CURRENT_BINARY_DIR}/Fuzz${F_NAME}")
    set(sources "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz${F_NAME}.cxx")
    foreach (src IN LISTS F_SOURCES)
      list(APPEND sources "${plain}/${src}")
    endforeach ()
    file(GLOB core_headers "${plain}/Core/*.h" "${plain}/Audio/*.h")
    add_custom_command(
      OUTPUT "${fuzzer}"
      COMMAND "${SONICVOLUME_CLANGXX}" ${fuzz_flags} ${plain_includes} -I "${CMAKE_CURRENT_SOURCE_DIR}"
              ${sources} ${F_LIBS} -o "${fuzzer}"
      DEPENDS ${sources} ${core_headers} "${CMAKE_CURRENT_SOURCE_DIR}/FuzzTempFile.h"
      COMMENT "Building the libFuzzer target Fuzz${F_NAME} with clang++"
      VERBATIM)
    add_custom_target(SonicVolumeFuzz${F_NAME} ALL DEPENDS "${fuzzer}")

    set(work "${fuzz_work_root}/${F_NAME}")
    if (F_FRESH)
      add_test(NAME Fuzz.${F_TEST_NAME}.Prepare
        COMMAND sh -c "rm -rf \"$0/corpus\" && mkdir -p \"$0/corpus\" \"$0/artifacts\"" "${work}")
    else ()
      add_test(NAME Fuzz.${F_TEST_NAME}.Prepare
        COMMAND "${CMAKE_COMMAND}" -E make_directory "${work}/corpus" "${work}/artifacts")
    endif ()
    set_tests_properties(Fuzz.${F_TEST_NAME}.Prepare PROPERTIES FIXTURES_SETUP fuzz_${F_NAME})
    add_test(NAME Fuzz.${F_TEST_NAME}.Smoke
      COMMAND "${fuzzer}" -seed=1 -timeout=10 -rss_limit_mb=2048 -artifact_prefix=${work}/artifacts/
              -print_final_stats=1 ${F_ARGS} "${work}/corpus" "${F_CORPUS}")
    set_tests_properties(Fuzz.${F_TEST_NAME}.Smoke PROPERTIES
      FIXTURES_REQUIRED fuzz_${F_NAME}
      TIMEOUT 120
      LABELS "fuzz")
  endfunction ()

  # The note-pattern target keeps its test names and its flat seed folder corpus/.
  sonicvolume_add_fuzzer(NAME NotePattern TEST_NAME NotePattern
    SOURCES Core/NotePattern.cxx Core/NotePatternMatch.cxx Core/NotePatternRuns.cxx
            Core/ScaleMapping.cxx Audio/MidiFileReader.cxx
    CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus"
    ARGS -runs=20000 -max_total_time=30 -max_len=4096
         -dict=${CMAKE_CURRENT_SOURCE_DIR}/NotePattern.dict)
  sonicvolume_add_fuzzer(NAME Mapping
    SOURCES Core/BulkMapping.cxx Core/BulkMappingLookup.cxx Core/ScaleMapping.cxx
    CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus-mapping"
    ARGS -runs=20000 -max_total_time=20 -max_len=2048)
  # libsndfile (Debian's, not instrumented) parses the files now: a fault inside it shows as
  # a SEGV with libsndfile in the stack, not an ASan report. The wrapper around it is ours
  # and instrumented: the read, the in-memory virtual I/O, the quantisation round trip.
  sonicvolume_add_fuzzer(NAME WavReader
    SOURCES Audio/AudioFiles.cxx Audio/AtomicFile.cxx
    LIBS -lsndfile
    CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus-wav"
    ARGS -runs=20000 -max_total_time=20 -max_len=8192
         -dict=${CMAKE_CURRENT_SOURCE_DIR}/Wav.dict)
  sonicvolume_add_fuzzer(NAME MidiWriter
    SOURCES Audio/AtomicFile.cxx Audio/MidiFileWriter.cxx Audio/MidiFileReader.cxx Core/NotePattern.cxx Core/NotePatternMatch.cxx
            Core/NotePatternRuns.cxx Core/ScaleMapping.cxx
    CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus-midiwriter"
    ARGS -runs=5000 -max_total_time=20 -max_len=4096)
  # libmysofa parses the whole HDF5 file on every run (tens of milliseconds even for the 18 KB
  # seeds), so fewer runs. FRESH: libmysofa 1.3.1 itself hangs on some malformed files
  # (reproducers/sofa-libmysofa-hang.sofa, see README.md), which a long run finds; the smoke
  # run starts from the seeds alone each time, so its inputs stay the ones checked here.
  sonicvolume_add_fuzzer(NAME Sofa FRESH
    SOURCES Core/Hrtf.cxx Audio/SofaHrtf.cxx
    LIBS -lmysofa
    CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus-sofa"
    ARGS -runs=300 -max_total_time=20 -max_len=65536)
endif ()
