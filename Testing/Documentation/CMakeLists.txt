# The user's guide (Plugin/Documentation) and the plugin's pages in ParaView's help.
find_program(SONICVOLUME_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(PVPYTHON_FOR_GUIDE pvpython REQUIRED)
find_program(PVBATCH_FOR_GUIDE pvbatch REQUIRED)

# The help file the plugin embeds holds the guide and a page per proxy, every link of the
# guide resolves inside it, and no page names a work item (check_help_contents.py).
if (SONICVOLUME_HELP_QCH)
  add_test(NAME Help.Contents
    COMMAND "${SONICVOLUME_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/check_help_contents.py"
      "${SONICVOLUME_HELP_QCH}" "${PROJECT_SOURCE_DIR}/Plugin/Documentation"
      "${PROJECT_SOURCE_DIR}/XML" "${PROJECT_BINARY_DIR}/Plugin/xml")
  set_tests_properties(Help.Contents PROPERTIES LABELS "Documentation" TIMEOUT 60)
endif ()

# The guide's screenshots, taken from the real client by the scripts in Shots/ and checked
# (guide_screenshots.py: what each shows asserted by the script, not blank, and on the
# ParaView version that took the guide's pictures the same picture). Their data first: the
# demo lattice and the alarm series (make_shot_data.py), and the state the tutorial's batch
# job writes (Data/batch_sonify.py under pvbatch).
find_program(SONICVOLUME_XVFB_FOR_GUIDE Xvfb)
find_program(SONICVOLUME_FFMPEG_FOR_GUIDE ffmpeg)
if (NOT SONICVOLUME_XVFB_FOR_GUIDE OR NOT SONICVOLUME_FFMPEG_FOR_GUIDE OR NOT TARGET ParaView::paraview)
  message(WARNING "Xvfb, ffmpeg or the paraview client missing: Guide.Screenshots not added")
  return ()
endif ()
set(_sonic_shots "${CMAKE_CURRENT_BINARY_DIR}/screenshots")
get_filename_component(_sonic_plugin_dir "${SONICVOLUME_PLUGIN_FILE}" DIRECTORY)
add_test(NAME Guide.ShotData
  COMMAND "${PVPYTHON_FOR_GUIDE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/make_shot_data.py"
    "${PROJECT_SOURCE_DIR}" "${_sonic_shots}")
add_test(NAME Guide.BatchExample
  COMMAND "${PVBATCH_FOR_GUIDE}" "${PROJECT_SOURCE_DIR}/Data/batch_sonify.py" "${_sonic_shots}"
    --plugin "${SONICVOLUME_PLUGIN_FILE}")
set_tests_properties(Guide.ShotData Guide.BatchExample PROPERTIES
  LABELS "Documentation" TIMEOUT 120 FIXTURES_SETUP sonicvolume_guide_data)
add_test(NAME Guide.Screenshots
  COMMAND "${SONICVOLUME_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/guide_screenshots.py"
    "${PROJECT_SOURCE_DIR}" "${_sonic_plugin_dir}" "${_sonic_shots}"
    --help-row "${SONICVOLUME_HELP_ROW}")
set_tests_properties(Guide.Screenshots PROPERTIES
  LABELS "GUI;Documentation" TIMEOUT 1200 FIXTURES_REQUIRED sonicvolume_guide_data)
