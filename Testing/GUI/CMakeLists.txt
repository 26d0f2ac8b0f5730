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

# The baseline of a view: Baseline/<name>.png, drawn by ParaView 5.11, unless ParaView itself
# draws that view differently in the version built against: then Baseline/<X.Y>/<name>.png
# holds that version's picture (Baseline/README.md says which and why).
function (sonicvolume_gui_baseline name out)
  set(_versioned "${CMAKE_CURRENT_SOURCE_DIR}/Baseline/${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/${name}.png")
  if (EXISTS "${_versioned}")
    set(${out} "${_versioned}" PARENT_SCOPE)
  else ()
    set(${out} "${CMAKE_CURRENT_SOURCE_DIR}/Baseline/${name}.png" PARENT_SCOPE)
  endif ()
endfunction ()

# One recorded GUI test: the client plays Testing/GUI/<name>.xml and compares its render view
# with its baseline (above).
function (sonicvolume_add_gui_test name threshold)
  sonicvolume_gui_baseline(${name} _baseline)
  add_test(NAME GUI.${name}
    COMMAND ${_sonicvolume_with_xvfb}
      "$<TARGET_FILE:ParaView::paraview>"
        --dr
        --enable-bt
        "--plugin-search-paths=${_sonicvolume_plugin_dir}"
        --plugins=SonicVolume
        "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/${name}.xml"
        "--test-baseline=${_baseline}"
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
sonicvolume_gui_baseline(DockStateRoundTrip _state_baseline)
add_test(NAME GUI.DockStateRoundTrip
  COMMAND ${_sonicvolume_with_xvfb}
    "$<TARGET_FILE:ParaView::paraview>" --dr --enable-bt
      "--plugin-search-paths=${_sonicvolume_plugin_dir}" --plugins=SonicVolume
      "--state=${_sonicvolume_gui_test_dir}/DockStateRoundTrip.pvsm"
      "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/DockStateLoad.xml"
      "--test-baseline=${_state_baseline}"
      --test-threshold=10
      "--test-directory=${_sonicvolume_gui_test_dir}" --exit)
set_tests_properties(GUI.DockStateRoundTrip PROPERTIES
  LABELS "GUI" TIMEOUT ${_sonicvolume_gui_timeout} TIMEOUT_AFTER_MATCH "5;Couldn't find object"
  FIXTURES_REQUIRED sonicvolume_state_saved)

# Recorded GUI tests that assert facts through QtTesting checks (<pqcheck>) and compare no
# image: the client exits non-zero when a check fails.
function (sonicvolume_add_gui_check_test name)
  add_test(NAME GUI.${name}
    COMMAND ${_sonicvolume_with_xvfb}
      "$<TARGET_FILE:ParaView::paraview>" --dr --enable-bt
        "--plugin-search-paths=${_sonicvolume_plugin_dir}" --plugins=SonicVolume
        "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/${name}.xml"
        "--test-directory=${_sonicvolume_gui_test_dir}"
        "--data-directory=${CMAKE_CURRENT_SOURCE_DIR}/Data" --exit)
  set_tests_properties(GUI.${name} PROPERTIES
    LABELS "GUI" TIMEOUT ${_sonicvolume_gui_timeout} TIMEOUT_AFTER_MATCH "5;Couldn't find object"
    ${ARGN})
endfunction ()

# The dock at ParaView's default window size (1152x762 on the 1280x1024 Xvfb screen), with a
# ray and every section expanded: no control clipped, cut or beyond the dock's width (the
# dock's unreachableControls property, see pqSonificationDock.h).
sonicvolume_add_gui_check_test(DockSectionsReachable)

# One truth for the ray: a click on a ray in the Pipeline Browser selects it in the dock, and
# selecting a ray in the dock makes it the active source.
sonicvolume_add_gui_check_test(DockFollowsPipelineBrowser)

# Dragging a ray's line-widget handle applies the ray at once: no pending Apply, the view
# shows the segments along the dragged line (baseline), and check_dragged_ray.py finds the
# moved point in the saved state and the moved ray's sound in what was played. Fixture steps
# as for DockPlaysThroughOpenAL. Threshold as for the other dock views.
set(_sonicvolume_dragged_wave "${_sonicvolume_gui_test_dir}/DockDragMovesRay.wav")
set(_sonicvolume_dragged_state "${_sonicvolume_gui_test_dir}/DockDragMovesRay.pvsm")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/alsoft-drag.conf"
  "[general]\ndrivers=wave\n[wave]\nfile=${_sonicvolume_dragged_wave}\n")
add_test(NAME GUI.DockDragMovesRay.Clean
  COMMAND "${CMAKE_COMMAND}" -E rm -f "${_sonicvolume_dragged_wave}" "${_sonicvolume_dragged_state}")
set_tests_properties(GUI.DockDragMovesRay.Clean PROPERTIES FIXTURES_SETUP sonicvolume_drag_clean)
sonicvolume_add_gui_test(DockDragMovesRay 10
  ENVIRONMENT "ALSOFT_CONF=${CMAKE_CURRENT_BINARY_DIR}/alsoft-drag.conf"
  FIXTURES_REQUIRED sonicvolume_drag_clean
  FIXTURES_SETUP sonicvolume_dragged)
add_test(NAME GUI.DockDragMovesRay.Check
  COMMAND "${PVPYTHON_FOR_GUI_CHECK}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_dragged_ray.py"
    "${SONICVOLUME_PLUGIN_FILE}" "${_sonicvolume_dragged_state}" "${_sonicvolume_dragged_wave}"
    "${CMAKE_CURRENT_BINARY_DIR}/dragged_check")
set_tests_properties(GUI.DockDragMovesRay.Check PROPERTIES
  LABELS "GUI" TIMEOUT ${_sonicvolume_gui_timeout} FIXTURES_REQUIRED sonicvolume_dragged)

# Python trace of the dock's actions: Snap Z and Solo between Start Trace and Stop Trace, the
# trace saved to a file, then check_traced_actions.py looks for their property changes.
set(_sonicvolume_trace "${_sonicvolume_gui_test_dir}/DockActionsAreTraced.py")
add_test(NAME GUI.DockActionsAreTraced.Clean COMMAND "${CMAKE_COMMAND}" -E rm -f "${_sonicvolume_trace}")
set_tests_properties(GUI.DockActionsAreTraced.Clean PROPERTIES FIXTURES_SETUP sonicvolume_trace_clean)
sonicvolume_add_gui_check_test(DockActionsAreTraced)
# NoPygments: ParaView 5.13.2's script editor crashes on Python 3.13 when pygments is installed
# (NoPygments/pygments/__init__.py says why); the editor opens without highlighting instead.
set_tests_properties(GUI.DockActionsAreTraced PROPERTIES
  FIXTURES_REQUIRED sonicvolume_trace_clean FIXTURES_SETUP sonicvolume_traced
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/NoPygments")
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME GUI.DockActionsAreTraced.Check
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_traced_actions.py" "${_sonicvolume_trace}")
set_tests_properties(GUI.DockActionsAreTraced.Check PROPERTIES
  LABELS "GUI" TIMEOUT 30 FIXTURES_REQUIRED sonicvolume_traced)

# A ray's filter error shown in the dock's Rays status, and the status cleared when stale.
sonicvolume_add_gui_check_test(DockShowsRayError)

# The dock's query with a tolerance: "G4 A4 B4", Match Exact, Tolerance 1 on MIDI Field of the
# Wavelet must list 107 matches (the proxy's count for Exact with Tolerance 1, measured in
# pvpython; the old dock's "Tolerance" mode ran Transposed and listed 1013), checked on the
# dock's MatchCount label by a pqcheck event; the baseline shows the matched voxels (magenta)
# over the translucent field slice. Same threshold reasoning as above.
sonicvolume_add_gui_test(DockQueryTolerance 10)

# A pattern the filter cannot parse ("C4 H4 E4"): the dock shows the filter's own error under
# the pattern field (pqcheck of its text, the core parser's message) and no match count. No
# image: the assertion is the text.
sonicvolume_add_gui_check_test(DockQueryBadPattern)

# A malformed run-length bound ("E4{3,1}") shows the parser's message under the pattern field
# (pqcheck of its text) and no match count, as a malformed note does.
sonicvolume_add_gui_check_test(DockQueryBadBound)

# The cursor follows the animation time (optional, "Cursor follows animation time"): three Next
# Frame steps of the default scene (time 1/3 of 0..1) must put the cursor 1.67 s into the 5 s
# scan, checked on the Position label (pqcheck; 2 decimals, so a wrong frame, 1.11 or 2.22 s,
# fails).
sonicvolume_add_gui_check_test(DockCursorFollowsAnimationTime)

# Controls enabled only when they apply (pqcheck of "enabled"): the Symmetry panel per pair mode
# with one ray (Play pair needs two rays for "Another ray"), Other ray filled before any play,
# Pause and Stop disabled while nothing plays.
sonicvolume_add_gui_check_test(DockSymmetryControls)

# The dock's alarm list (the Time section): on Data/alarm_series.pvd (made by
# Data/make_alarm_series.py: four steps, the field on the ray changes at t = 30 only) a
# Temporal Sonification with its defaults lists the one alarm, "t = 30 (step 2)"; selecting it
# moves the animation to t = 30 (the Current Time toolbar) and Edit > Undo back to t = 10.
sonicvolume_add_gui_check_test(DockListsAlarms)

# Background mode: with "Sound while animating" on, two Next Frame steps on the same series
# play the ray's audio at t = 20, then the alarm cue and the ray's audio at t = 30 (the
# alarmed step); check_sounded_alarm.py finds the three, in that order, in what OpenAL's wave
# backend wrote. Fixture steps as for DockPlaysThroughOpenAL.
set(_sonicvolume_animated_wave "${_sonicvolume_gui_test_dir}/DockSoundsWhileAnimating.wav")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/alsoft-animated.conf"
  "[general]\ndrivers=wave\n[wave]\nfile=${_sonicvolume_animated_wave}\n")
add_test(NAME GUI.DockSoundsWhileAnimating.Clean
  COMMAND "${CMAKE_COMMAND}" -E rm -f "${_sonicvolume_animated_wave}")
set_tests_properties(GUI.DockSoundsWhileAnimating.Clean PROPERTIES
  FIXTURES_SETUP sonicvolume_animated_clean)
sonicvolume_add_gui_check_test(DockSoundsWhileAnimating
  ENVIRONMENT "ALSOFT_CONF=${CMAKE_CURRENT_BINARY_DIR}/alsoft-animated.conf"
  FIXTURES_REQUIRED sonicvolume_animated_clean
  FIXTURES_SETUP sonicvolume_animated)
add_test(NAME GUI.DockSoundsWhileAnimating.Check
  COMMAND "${PVPYTHON_FOR_GUI_CHECK}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_sounded_alarm.py"
    "${SONICVOLUME_PLUGIN_FILE}" "${_sonicvolume_animated_wave}"
    "${CMAKE_CURRENT_BINARY_DIR}/animated_check")
set_tests_properties(GUI.DockSoundsWhileAnimating.Check PROPERTIES
  LABELS "GUI" TIMEOUT ${_sonicvolume_gui_timeout} FIXTURES_REQUIRED sonicvolume_animated)

# The plugin's help is registered with ParaView's help: a ray's "?" opens the proxy's page (its
# title and qthelp URL), the Help window's contents list SonicVolume, and opening it shows the
# user's guide (pqchecks; Plugin/Documentation.cmake, Plugin/pqSonicHelpRegistration). The
# contents list ParaView's own manual first where the ParaView package ships it (Debian
# bookworm's 5.11 does, trixie's 5.13 does not), so SonicVolume's row is counted here
# (SONICVOLUME_HELP_ROW, also used by the guide's screenshot of the help).
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/HelpShowsPluginPages.xml.in"
  "${CMAKE_CURRENT_BINARY_DIR}/HelpShowsPluginPages.xml" @ONLY)
add_test(NAME GUI.HelpShowsPluginPages
  COMMAND ${_sonicvolume_with_xvfb}
    "$<TARGET_FILE:ParaView::paraview>" --dr --enable-bt
      "--plugin-search-paths=${_sonicvolume_plugin_dir}" --plugins=SonicVolume
      "--test-script=${CMAKE_CURRENT_BINARY_DIR}/HelpShowsPluginPages.xml" --exit)
set_tests_properties(GUI.HelpShowsPluginPages PROPERTIES
  LABELS "GUI" TIMEOUT ${_sonicvolume_gui_timeout} TIMEOUT_AFTER_MATCH "5;Couldn't find object")

# Sonification > Save Animation With Sound (Plugin/pqSaveAnimationWithSound): the menu action in
# the client writes the ray's video with sound; check_saved_video.py checks it with ffprobe and
# ffmpeg against the ray's audio recomputed in pvpython. Fixture steps as above.
set(_sonicvolume_saved_video "${_sonicvolume_gui_test_dir}/SaveAnimationWithSound.mp4")
add_test(NAME GUI.SaveAnimationWithSound.Clean COMMAND "${CMAKE_COMMAND}" -E rm -f "${_sonicvolume_saved_video}")
set_tests_properties(GUI.SaveAnimationWithSound.Clean PROPERTIES FIXTURES_SETUP sonicvolume_video_clean)
sonicvolume_add_gui_check_test(SaveAnimationWithSound
  FIXTURES_REQUIRED sonicvolume_video_clean FIXTURES_SETUP sonicvolume_video_saved)
add_test(NAME GUI.SaveAnimationWithSound.Check
  COMMAND "${PVPYTHON_FOR_GUI_CHECK}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_saved_video.py"
    "${SONICVOLUME_PLUGIN_FILE}" "${_sonicvolume_saved_video}")
set_tests_properties(GUI.SaveAnimationWithSound.Check PROPERTIES
  LABELS "GUI" TIMEOUT ${_sonicvolume_gui_timeout} FIXTURES_REQUIRED sonicvolume_video_saved)
# Stale results (issue 27): a query's matches are marked stale as soon as the pattern fields
# change, and leave the list and the view when a bad pattern is run (matchesInView reads the
# view's Pattern Matches representation); a good pattern shows them again.
sonicvolume_add_gui_check_test(DockQueryStaleMatches)

# Edit > Reset Session clears what the dock showed of the old session: the symmetry summary,
# the pattern and its error, the match count, the rays.
sonicvolume_add_gui_check_test(DockResetSessionClears ENVIRONMENT "DASHBOARD_TEST_FROM_CTEST=1")

# Choosing a match in the list (issue 27): marked (markedMatch, from the view's renderer), the
# other matches translucent, framed with half of the field around it (baseline). Same
# threshold reasoning as above; the old dock's close-up of solid magenta differs by far more.
sonicvolume_add_gui_test(DockQuerySelectsMatch 10)

# Other docks never squeeze the dock (issue 27): View > Output Messages at the default window
# size keeps the window at 1152 px and the dock at 320 px with every control reachable, and
# closing it leaves them so (pqcheck of the widths and unreachableControls).
sonicvolume_add_gui_check_test(DockKeepsWidthBesideOutputMessages)

# The piano legend shows the view's note colours from the start (issue 27): right after New Ray,
# before any Play, pianoMatchesLegend compares every key's colour with the view's MIDIKey
# lookup table.
sonicvolume_add_gui_check_test(DockPianoMatchesLegend)

# No key stays lit once nothing sounds (issue 27): a stepped mode heard to its end, and Play
# then Stop, leave the piano's soundingKey at -1. Needs a device: OpenAL's wave-file backend.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/alsoft-unlit.conf"
  "[general]\ndrivers=wave\n[wave]\nfile=${_sonicvolume_gui_test_dir}/DockPianoUnlitAfterPlay.wav\n")
sonicvolume_add_gui_check_test(DockPianoUnlitAfterPlay
  ENVIRONMENT "ALSOFT_CONF=${CMAKE_CURRENT_BINARY_DIR}/alsoft-unlit.conf")

# MIDI Field opens showing its notes (issue 27): a Slice of the 3-D Wavelet coloured by
# MIDIKey, the colour menu without the MIDI_* record arrays (pqchecks), the note legend in the
# baseline. Same threshold reasoning as above.
sonicvolume_add_gui_test(MIDIFieldOpensColoured 10)

# The no-audio-device message shows where Play was clicked (issue 27): under the Transport
# buttons, inside the visible part of the dock at the default window size (messagesInView).
sonicvolume_add_gui_check_test(DockNoDeviceMessageInView)

# A ray's Show Line survives selecting another source (issue 27): rayLineShown reads the
# Properties panel's line widget after the ray is selected again.
sonicvolume_add_gui_check_test(DockRayLineStaysShown)

# New Ray on a MIDI Field sonifies the mapped field (issue 27): selectedRayScalars is RTData.
sonicvolume_add_gui_check_test(DockRayOnMIDIFieldUsesField)

# The default ray is not hidden inside an opaque surface (issue 27): New Ray on a Wavelet
# shown as Surface makes the surface translucent (the representation's opacity, pqcheck).
sonicvolume_add_gui_check_test(DockRayVisibleInSurface)

# Sound while dragging (issue 26): a recorded drag of a ray's handle with "Sound while dragging"
# on, the player on the real-time loopback device (a sound card's clock without one), which
# writes what it played and its render log when the client exits; the state after one Undo. check_scrubbed_drag.py: the previews follow the drag, each sounds
# as the offline render of its ray times the gain, no crossfade clicks (the jump bound), and
# the drag is one undo step.
set(_sonicvolume_scrub_capture "${_sonicvolume_gui_test_dir}/DockScrubsWhileDragging.wav")
set(_sonicvolume_scrub_states "${_sonicvolume_gui_test_dir}/DockScrubsWhileDragging")
add_test(NAME GUI.DockScrubsWhileDragging.Clean
  COMMAND "${CMAKE_COMMAND}" -E rm -f "${_sonicvolume_scrub_capture}"
    "${_sonicvolume_scrub_capture}.renders.csv" "${_sonicvolume_scrub_states}.undo1.pvsm")
set_tests_properties(GUI.DockScrubsWhileDragging.Clean PROPERTIES FIXTURES_SETUP sonicvolume_scrub_clean)
sonicvolume_add_gui_check_test(DockScrubsWhileDragging
  FIXTURES_REQUIRED sonicvolume_scrub_clean
  FIXTURES_SETUP sonicvolume_scrubbed)
# Set apart: a list value cannot pass through the function's arguments.
set_tests_properties(GUI.DockScrubsWhileDragging PROPERTIES ENVIRONMENT
  "ALSOFT_CONF=/dev/null;SONICVOLUME_AUDIO_DEVICE=loopback-realtime;SONICVOLUME_AUDIO_CAPTURE=${_sonicvolume_scrub_capture}")
add_test(NAME GUI.DockScrubsWhileDragging.Check
  COMMAND "${PVPYTHON_FOR_GUI_CHECK}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_scrubbed_drag.py"
    "${SONICVOLUME_PLUGIN_FILE}" "${_sonicvolume_scrub_states}" "${_sonicvolume_scrub_capture}")
set_tests_properties(GUI.DockScrubsWhileDragging.Check PROPERTIES
  LABELS "GUI" TIMEOUT ${_sonicvolume_gui_timeout} FIXTURES_REQUIRED sonicvolume_scrubbed)

# Listening at the pointer (issue 26): hovers over a slice (and the surface) of Data/ramp.vti,
# f = x, with "Listen at the pointer" on, the player on the real-time loopback device;
# check_pointer_notes.py checks each struck note against the field and the closed-form mapping,
# that a key is not struck again while the pointer stays in it, the strike-rate bound, and the
# pitch of what was played.
set(_sonicvolume_pointer_capture "${_sonicvolume_gui_test_dir}/DockListensAtPointer.wav")
add_test(NAME GUI.DockListensAtPointer.Clean
  COMMAND "${CMAKE_COMMAND}" -E rm -f "${_sonicvolume_pointer_capture}"
    "${_sonicvolume_pointer_capture}.renders.csv")
set_tests_properties(GUI.DockListensAtPointer.Clean PROPERTIES FIXTURES_SETUP sonicvolume_pointer_clean)
sonicvolume_add_gui_check_test(DockListensAtPointer
  FIXTURES_REQUIRED sonicvolume_pointer_clean
  FIXTURES_SETUP sonicvolume_pointed)
# DASHBOARD_TEST_FROM_CTEST: ParaView skips its "are you sure?" prompt before volume rendering
# (which newer CTest versions set themselves, older ones not).
set_tests_properties(GUI.DockListensAtPointer PROPERTIES ENVIRONMENT
  "ALSOFT_CONF=/dev/null;DASHBOARD_TEST_FROM_CTEST=1;SONICVOLUME_AUDIO_DEVICE=loopback-realtime;SONICVOLUME_AUDIO_CAPTURE=${_sonicvolume_pointer_capture}")
add_test(NAME GUI.DockListensAtPointer.Check
  COMMAND "${PVPYTHON_FOR_GUI_CHECK}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_pointer_notes.py"
    "${_sonicvolume_pointer_capture}")
set_tests_properties(GUI.DockListensAtPointer.Check PROPERTIES
  LABELS "GUI" TIMEOUT 120 FIXTURES_REQUIRED sonicvolume_pointed)

# The two live-sound scripts again with the client connected to a pvserver on this machine
# (run_gui_against_pvserver.py): the hidden copy of the ray, the picking and the probes run on
# the server, the player on the client; the same checks.
find_program(PVSERVER_FOR_GUI pvserver REQUIRED)
# Their own test folder: the scripts save their states there ($PARAVIEW_TEST_ROOT).
set(_sonicvolume_server_test_dir "${_sonicvolume_gui_test_dir}/server")
file(MAKE_DIRECTORY "${_sonicvolume_server_test_dir}")
foreach (name IN ITEMS DockScrubsWhileDragging DockListensAtPointer)
  set(_capture "${_sonicvolume_server_test_dir}/${name}.wav")
  add_test(NAME GUI.${name}.Server.Clean
    COMMAND "${CMAKE_COMMAND}" -E rm -f "${_capture}" "${_capture}.renders.csv"
      "${_sonicvolume_server_test_dir}/${name}.undo1.pvsm")
  add_test(NAME GUI.${name}.Server
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_gui_against_pvserver.py"
      "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh" "${SONICVOLUME_XVFB}" "${PVSERVER_FOR_GUI}"
      "$<TARGET_FILE:ParaView::paraview>" "${_sonicvolume_plugin_dir}"
      "${CMAKE_CURRENT_SOURCE_DIR}/${name}.xml" "${CMAKE_CURRENT_SOURCE_DIR}/Data"
      "${_sonicvolume_server_test_dir}")
  set_tests_properties(GUI.${name}.Server.Clean PROPERTIES FIXTURES_SETUP sonicvolume_${name}_server_clean)
  set_tests_properties(GUI.${name}.Server PROPERTIES
    LABELS "GUI;ClientServer" TIMEOUT 300 TIMEOUT_AFTER_MATCH "5;Couldn't find object"
    ENVIRONMENT "ALSOFT_CONF=/dev/null;DASHBOARD_TEST_FROM_CTEST=1;SONICVOLUME_AUDIO_DEVICE=loopback-realtime;SONICVOLUME_AUDIO_CAPTURE=${_capture}"
    FIXTURES_REQUIRED sonicvolume_${name}_server_clean FIXTURES_SETUP sonicvolume_${name}_server)
endforeach ()
add_test(NAME GUI.DockScrubsWhileDragging.Server.Check
  COMMAND "${PVPYTHON_FOR_GUI_CHECK}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_scrubbed_drag.py"
    "${SONICVOLUME_PLUGIN_FILE}" "${_sonicvolume_server_test_dir}/DockScrubsWhileDragging"
    "${_sonicvolume_server_test_dir}/DockScrubsWhileDragging.wav")
add_test(NAME GUI.DockListensAtPointer.Server.Check
  COMMAND "${PVPYTHON_FOR_GUI_CHECK}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_pointer_notes.py"
    "${_sonicvolume_server_test_dir}/DockListensAtPointer.wav")
foreach (name IN ITEMS DockScrubsWhileDragging DockListensAtPointer)
  set_tests_properties(GUI.${name}.Server.Check PROPERTIES LABELS "GUI;ClientServer" TIMEOUT 180
    FIXTURES_REQUIRED sonicvolume_${name}_server)
endforeach ()
