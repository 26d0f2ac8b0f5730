# GUI: the real ParaView client (not pvpython) under Xvfb. It loads the SonicVolume plugin,
# plays the recorded script MIDIFieldFromMenu.xml (Wavelet from Sources > Alphabetical, MIDI
# Field from Filters > Sonification, Apply, surface coloured by MIDIKey) and compares the
# active render view, captured at ParaView's fixed test size of 300x300, with the committed
# baseline. The client exits non-zero if an event cannot be played (e.g. the menu entry is
# missing because the plugin did not load) or if the image differs.
#
# To regenerate the baseline: move Baseline/MIDIFieldFromMenu.png away, run
# `ctest -R GUI`; the client then writes the captured view to
# <build>/Testing/Temporary/MIDIFieldFromMenu.png. Look at it before committing it.
# Each client gets its own X server from Testing/run_with_xvfb.sh (Xvfb -displayfd).
find_program(SONICVOLUME_XVFB Xvfb)
if (NOT SONICVOLUME_XVFB)
  message(WARNING "Xvfb not found: the GUI tests are not added.")
  return ()
endif ()
set(_sonicvolume_with_xvfb "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh" "${SONICVOLUME_XVFB}")
if (NOT TARGET ParaView::paraview)
  message(WARNING "ParaView::paraview (the Qt client) not found: GUI test not added.")
  return ()
endif ()

get_filename_component(_sonicvolume_plugin_dir "${SONICVOLUME_PLUGIN_FILE}" DIRECTORY)
set(_sonicvolume_gui_test_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")

# Time limit of each GUI test: a client takes about 5 s on an idle machine, but 48-58 s was
# measured for GUI.MIDIFieldFromMenu on this 2-core machine at a load of about 8 (ctest under
# nice -n 19 beside other builds), and a limit of 60 s then failed every GUI test of a full
# ctest -j2 run. 180 s still stops a hung client; a missing widget stops it after 5 s anyway
# (TIMEOUT_AFTER_MATCH below).
set(_sonicvolume_gui_timeout 180)
file(MAKE_DIRECTORY "${_sonicvolume_gui_test_dir}")

# Threshold: ParaView's image metric (vtkImageDifference: per-pixel tolerance, 2-pixel shift
# allowed, then summed) gave 0 for every rerun on this machine, 127.6 when the view shows only
# the Wavelet (surface coloured by RTData, i.e. MIDI Field not applied) and 130.7 for MIDI
# Field with its default range instead of the scripted custom range.
# 10 (a little stricter than ParaView's default 12) leaves room for small rasterisation or
# font differences of another Mesa/FreeType while staying an order of magnitude below the
# "filter not applied" error. Do not raise it to make a failing run pass: regenerate the
# baseline instead, after checking the new image.
set(MIDIFieldFromMenu_THRESHOLD 10)

# One recorded GUI test: the client plays Testing/GUI/<name>.xml and compares its render view
# with Baseline/<name>.png.
function (sonicvolume_add_gui_test name threshold)
  add_test(NAME GUI.${name}
    COMMAND ${_sonicvolume_with_xvfb}
      "$<TARGET_FILE:ParaView::paraview>"
        --dr
        --enable-bt
        "--plugin-search-paths=${_sonicvolume_plugin_dir}"
        --plugins=SonicVolume
        "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/${name}.xml"
        "--test-baseline=${CMAKE_CURRENT_SOURCE_DIR}/Baseline/${name}.png"
        "--test-threshold=${threshold}"
        "--test-directory=${_sonicvolume_gui_test_dir}"
        "--data-directory=${CMAKE_CURRENT_SOURCE_DIR}/Data"
        --exit)
  set_tests_properties(GUI.${name} PROPERTIES
    LABELS "GUI"
    TIMEOUT ${_sonicvolume_gui_timeout}
    # QtTesting reports a missing widget and may then wait forever; stop 5 s after that.
    TIMEOUT_AFTER_MATCH "5;Couldn't find object"
    ${ARGN})
endfunction ()

sonicvolume_add_gui_test(MIDIFieldFromMenu ${MIDIFieldFromMenu_THRESHOLD})

# The piano legend of MIDIKey (Plugin/pqSonicKeyLegendBehavior) follows the filter's notes: the
# same view after switching Scale to Major Pentatonic shows 10 note names. Same threshold
# reasoning; the negative control (the behaviour not watching data updates) is in the commit.
sonicvolume_add_gui_test(MIDIFieldLegendFollowsScale 10)

# The Sonification dock: New Ray creates a Ray Sonification on the active Wavelet (one click)
# and "X" snaps it to the x axis through the focal point. The view shows the ray's line widget
# and its modal segments along x; a ray left on the default diagonal (not moved) or no ray at
# all differ from the baseline by far more than the threshold (see the negative controls in
# the commit message). Same threshold reasoning as above.
sonicvolume_add_gui_test(DockCreatesAndMovesRay 10)

# The dock's note-pattern query: a typed "C5 E5 G5" on Data/planted.vti (made by
# Data/make_planted.py: the pattern planted along y in two columns only) must highlight exactly
# those columns. Same threshold reasoning as above.
sonicvolume_add_gui_test(DockQueryHighlightsPattern 10)

# Playback from the dock through OpenAL Soft's wave-file backend (this machine has no sound
# card): the dock's Play must send the ray's audio to OpenAL; check_played_wave.py then compares
# the file OpenAL wrote with the ray's audio computed again in pvpython. Three steps, as ctest
# fixtures: remove an old file, play, check.
set(_sonicvolume_played_wave "${_sonicvolume_gui_test_dir}/DockPlaysThroughOpenAL.wav")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/alsoft-wave.conf"
  "[general]\ndrivers=wave\n[wave]\nfile=${_sonicvolume_played_wave}\n")
add_test(NAME GUI.DockPlaysThroughOpenAL.Clean
  COMMAND "${CMAKE_COMMAND}" -E rm -f "${_sonicvolume_played_wave}")
set_tests_properties(GUI.DockPlaysThroughOpenAL.Clean PROPERTIES FIXTURES_SETUP sonicvolume_play_clean)
add_test(NAME GUI.DockPlaysThroughOpenAL
  COMMAND ${_sonicvolume_with_xvfb}
    "$<TARGET_FILE:ParaView::paraview>"
      --dr
      --enable-bt
      "--plugin-search-paths=${_sonicvolume_plugin_dir}"
      --plugins=SonicVolume
      "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/DockPlaysThroughOpenAL.xml"
      --exit)
set_tests_properties(GUI.DockPlaysThroughOpenAL PROPERTIES
  LABELS "GUI"
  ENVIRONMENT "ALSOFT_CONF=${CMAKE_CURRENT_BINARY_DIR}/alsoft-wave.conf"
  TIMEOUT ${_sonicvolume_gui_timeout}
  TIMEOUT_AFTER_MATCH "5;Couldn't find object"
 
  FIXTURES_REQUIRED sonicvolume_play_clean
  FIXTURES_SETUP sonicvolume_played)
find_program(PVPYTHON_FOR_GUI_CHECK pvpython REQUIRED)
add_test(NAME GUI.DockPlaysThroughOpenAL.Check
  COMMAND "${PVPYTHON_FOR_GUI_CHECK}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_played_wave.py"
    "${SONICVOLUME_PLUGIN_FILE}" "${_sonicvolume_played_wave}"
    "${CMAKE_CURRENT_BINARY_DIR}/played_check")
set_tests_properties(GUI.DockPlaysThroughOpenAL.Check PROPERTIES
  LABELS "GUI"
  TIMEOUT ${_sonicvolume_gui_timeout}
  FIXTURES_REQUIRED sonicvolume_played)

# The note preview from the dock: a click on the piano legend plays the key through the
# AudioPlayer proxy's PlayNotes (the one way to play); OpenAL's wave-file backend records it and
# check_previewed_note.py finds its spectral peak at a key of the legend. Same fixture steps.
set(_sonicvolume_previewed_wave "${_sonicvolume_gui_test_dir}/DockPreviewsPianoKey.wav")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/alsoft-preview.conf"
  "[general]\ndrivers=wave\n[wave]\nfile=${_sonicvolume_previewed_wave}\n")
add_test(NAME GUI.DockPreviewsPianoKey.Clean
  COMMAND "${CMAKE_COMMAND}" -E rm -f "${_sonicvolume_previewed_wave}")
set_tests_properties(GUI.DockPreviewsPianoKey.Clean PROPERTIES FIXTURES_SETUP sonicvolume_preview_clean)
add_test(NAME GUI.DockPreviewsPianoKey
  COMMAND ${_sonicvolume_with_xvfb}
    "$<TARGET_FILE:ParaView::paraview>" --dr --enable-bt
      "--plugin-search-paths=${_sonicvolume_plugin_dir}" --plugins=SonicVolume
      "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/DockPreviewsPianoKey.xml" --exit)
set_tests_properties(GUI.DockPreviewsPianoKey PROPERTIES
  LABELS "GUI"
  ENVIRONMENT "ALSOFT_CONF=${CMAKE_CURRENT_BINARY_DIR}/alsoft-preview.conf"
  TIMEOUT ${_sonicvolume_gui_timeout}
  TIMEOUT_AFTER_MATCH "5;Couldn't find object"
  FIXTURES_REQUIRED sonicvolume_preview_clean
  FIXTURES_SETUP sonicvolume_previewed)
add_test(NAME GUI.DockPreviewsPianoKey.Check
  COMMAND "${PVPYTHON_FOR_GUI_CHECK}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_previewed_note.py"
    "${_sonicvolume_previewed_wave}")
set_tests_properties(GUI.DockPreviewsPianoKey.Check PROPERTIES
  LABELS "GUI"
  TIMEOUT ${_sonicvolume_gui_timeout}
  FIXTURES_REQUIRED sonicvolume_previewed)

# State files: part 1 makes a ray in the dock, snaps it to z and saves the state; part 2 starts a
# new client with --state on that file and compares its view (the restored ray along z) with the
# baseline, after selecting the ray in the dock's list.
add_test(NAME GUI.DockStateRoundTrip.Save
  COMMAND ${_sonicvolume_with_xvfb}
    "$<TARGET_FILE:ParaView::paraview>" --dr --enable-bt
      "--plugin-search-paths=${_sonicvolume_plugin_dir}" --plugins=SonicVolume
      "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/DockStateSave.xml"
      "--test-directory=${_sonicvolume_gui_test_dir}" --exit)
set_tests_properties(GUI.DockStateRoundTrip.Save PROPERTIES
  LABELS "GUI" TIMEOUT ${_sonicvolume_gui_timeout} TIMEOUT_AFTER_MATCH "5;Couldn't find object"
  FIXTURES_SETUP sonicvolume_state_saved)
add_test(NAME GUI.DockStateRoundTrip
  COMMAND ${_sonicvolume_with_xvfb}
    "$<TARGET_FILE:ParaView::paraview>" --dr --enable-bt
      "--plugin-search-paths=${_sonicvolume_plugin_dir}" --plugins=SonicVolume
      "--state=${_sonicvolume_gui_test_dir}/DockStateRoundTrip.pvsm"
      "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/DockStateLoad.xml"
      "--test-baseline=${CMAKE_CURRENT_SOURCE_DIR}/Baseline/DockStateRoundTrip.png"
      --test-threshold=10
      "--test-directory=${_sonicvolume_gui_test_dir}" --exit)
set_tests_properties(GUI.DockStateRoundTrip PROPERTIES
  LABELS "GUI" TIMEOUT ${_sonicvolume_gui_timeout} TIMEOUT_AFTER_MATCH "5;Couldn't find object"
  FIXTURES_REQUIRED sonicvolume_state_saved)
