# pvpython tests: the plugin loaded into ParaView's Python, outputs checked through Fetch.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)

add_test(NAME Python.MIDIField
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_midi_field.py"
          "${SONICVOLUME_PLUGIN_FILE}")
set_tests_properties(Python.MIDIField PROPERTIES TIMEOUT 120)
