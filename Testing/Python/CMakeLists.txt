# pvpython tests: the plugin loaded into ParaView's Python, outputs checked through Fetch.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)

add_test(NAME Python.MIDIField
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_midi_field.py"
          "${SONICVOLUME_PLUGIN_FILE}")
set_tests_properties(Python.MIDIField PROPERTIES TIMEOUT 120)

add_test(NAME Python.RaySonification
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_ray_sonification.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/ray_output")
set_tests_properties(Python.RaySonification PROPERTIES TIMEOUT 120)

# Distributed: serial pvbatch against mpiexec -np 2 pvbatch with the data split across ranks.
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
find_program(MPIEXEC_PROGRAM NAMES mpiexec mpirun REQUIRED)
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Python.RaySonificationDistributed
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_ray_distributed.py"
          "${PVBATCH_EXECUTABLE}" "${MPIEXEC_PROGRAM}" "${SONICVOLUME_PLUGIN_FILE}"
          "${CMAKE_CURRENT_BINARY_DIR}/distributed")
set_tests_properties(Python.RaySonificationDistributed PROPERTIES TIMEOUT 600 RUN_SERIAL ON)

add_test(NAME Python.NotePatternQuery
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_note_pattern_query.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/note_pattern_output")
set_tests_properties(Python.NotePatternQuery PROPERTIES TIMEOUT 120)
