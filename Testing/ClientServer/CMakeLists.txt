# Client-server sessions on this machine (issue 13): a pvserver on a free local port, with one
# rank and with mpiexec -np 2, a pvpython client that loads the plugin on both sides
# (sonicvolume.load_plugin), sonifies a ray on the server, fetches the audio and plays it
# through OpenAL's loopback device and its wave-file backend; the audio is compared sample for
# sample with a builtin session's (run_client_server.py states the tolerances and why).
find_program(PVSERVER_EXECUTABLE pvserver REQUIRED)
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(MPIEXEC_PROGRAM NAMES mpiexec mpirun REQUIRED)
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

foreach (ranks IN ITEMS 1 2)
  add_test(NAME ClientServer.RayAudio.${ranks}Rank
    COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.py"
            "${PVSERVER_EXECUTABLE}" "${PVPYTHON_EXECUTABLE}" "${MPIEXEC_PROGRAM}"
            "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/ray_${ranks}" ${ranks})
  # The server's ranks and the client share the 2 cores: the 2-rank test runs alone.
  set_tests_properties(ClientServer.RayAudio.${ranks}Rank PROPERTIES
    LABELS "ClientServer" TIMEOUT 400 PROCESSORS ${ranks}
    ENVIRONMENT "PV_PLUGIN_PATH=;SONICVOLUME_PLUGIN=")
endforeach ()
set_tests_properties(ClientServer.RayAudio.2Rank PROPERTIES RUN_SERIAL ON)

# Negative control: the plugin on the client only. The server reports it missing, and
# load_plugin given a server path that does not exist raises an error naming the server.
add_test(NAME ClientServer.ClientOnlyFails
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.py"
          "${PVSERVER_EXECUTABLE}" "${PVPYTHON_EXECUTABLE}" "${MPIEXEC_PROGRAM}"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/client_only" 1 clientonly)
set_tests_properties(ClientServer.ClientOnlyFails PROPERTIES
  LABELS "ClientServer" TIMEOUT 300 ENVIRONMENT "PV_PLUGIN_PATH=;SONICVOLUME_PLUGIN=")

# Scrubbing against a pvserver (issue 26): Testing/Python/test_scrub.py as the client of a
# pvserver on a free local port (run_scrub_server.py): the previews are marched on the server
# and streamed on the client; the stream equals the offline renders outside the crossfades.
add_test(NAME ClientServer.Scrub
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/run_scrub_server.py"
          "${PVSERVER_EXECUTABLE}" "${PVPYTHON_EXECUTABLE}" "${SONICVOLUME_PLUGIN_FILE}"
          "${CMAKE_CURRENT_BINARY_DIR}/scrub")
set_tests_properties(ClientServer.Scrub PROPERTIES
  LABELS "ClientServer" TIMEOUT 400 ENVIRONMENT "PV_PLUGIN_PATH=;SONICVOLUME_PLUGIN=")
