# The bad-input suite (issue 11): one ctest per case of cases.py (Robustness.<name>, label
# robustness), each case in its own pvpython process judged from outside by run_case.py
# (exit status, expected VTK messages, audio finite and within full scale).
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cases.py")
execute_process(
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cases.py"
  OUTPUT_VARIABLE _sonic_robustness_cases
  OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE _sonic_robustness_result)
if (NOT _sonic_robustness_result EQUAL 0)
  message(FATAL_ERROR "Testing/Robustness/cases.py failed: ${_sonic_robustness_result}")
endif ()
foreach (case IN LISTS _sonic_robustness_cases)
  add_test(NAME Robustness.${case}
    COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/run_case.py"
            "${PVPYTHON_EXECUTABLE}" "${SONICVOLUME_PLUGIN_FILE}"
            "${PROJECT_SOURCE_DIR}/Plugin/Python" "${CMAKE_CURRENT_BINARY_DIR}/work" "${case}")
  set_tests_properties(Robustness.${case} PROPERTIES LABELS robustness TIMEOUT 150)
endforeach ()
