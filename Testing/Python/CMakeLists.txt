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

# Issue 16: the sound matrix as chords through the proxies (the README's example), WAV and MIDI.
add_test(NAME Python.SoundMatrixChords
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_sound_matrix_chords.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/chords_output")
set_tests_properties(Python.SoundMatrixChords PROPERTIES TIMEOUT 120)

# Issue 17: the Paper preset (sonicvolume.apply_paper_preset) through the pipeline and a state file.
add_test(NAME Python.PaperPreset
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_paper_preset.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${PROJECT_SOURCE_DIR}/Plugin/Python"
          "${CMAKE_CURRENT_BINARY_DIR}/paper_preset_output")
set_tests_properties(Python.PaperPreset PROPERTIES TIMEOUT 120)

# Issue 12: the Properties panels as ParaView 5.11 reads the XML (default rows per filter,
# documentation, the Sample Rate control, no filter taken for a reader), from the loaded
# proxies; the generated XML is the plugin's build folder Plugin/xml.
add_test(NAME Python.PropertyPanels
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_property_panels.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${PROJECT_SOURCE_DIR}/XML"
          "${PROJECT_BINARY_DIR}/Plugin/xml")
set_tests_properties(Python.PropertyPanels PROPERTIES TIMEOUT 120)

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

# Playback from pvpython (sonicvolume.play, listen_from_camera): through OpenAL's wave-file
# backend (real time, 0.3 s, compared bit for bit), with no usable backend, and under pvbatch.
set(_sonic_play_dir "${CMAKE_CURRENT_BINARY_DIR}/playback")
file(MAKE_DIRECTORY "${_sonic_play_dir}")
file(WRITE "${_sonic_play_dir}/alsoft-wave.conf"
  "[general]\ndrivers=wave\nchannels=stereo\nsample-type=float32\nfrequency=48000\nhrtf=false\n"
  "[wave]\nfile=${_sonic_play_dir}/played.wav\n")
foreach (mode IN ITEMS wave nodevice)
  add_test(NAME Python.AudioPlayback.${mode}
    COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_audio_playback.py"
            "${SONICVOLUME_PLUGIN_FILE}" "${PROJECT_SOURCE_DIR}/Plugin/Python" "${_sonic_play_dir}" ${mode})
endforeach ()
set_tests_properties(Python.AudioPlayback.wave PROPERTIES TIMEOUT 120
  ENVIRONMENT "ALSOFT_CONF=${_sonic_play_dir}/alsoft-wave.conf")
set_tests_properties(Python.AudioPlayback.nodevice PROPERTIES TIMEOUT 120
  ENVIRONMENT "ALSOFT_CONF=/dev/null;ALSOFT_DRIVERS=sonicvolume-no-such-backend")
add_test(NAME Python.AudioPlayback.batch
  COMMAND "${PVBATCH_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_audio_playback.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${PROJECT_SOURCE_DIR}/Plugin/Python" "${_sonic_play_dir}" batch)
set_tests_properties(Python.AudioPlayback.batch PROPERTIES TIMEOUT 120
  ENVIRONMENT "ALSOFT_CONF=/dev/null")

# The note preview through the AudioPlayer proxy (PlayNotes, as the dock's piano plays it):
# OpenAL's wave-file backend, 0.6 s in real time, the spectral peak of each note checked.
file(WRITE "${_sonic_play_dir}/alsoft-notes.conf"
  "[general]\ndrivers=wave\nchannels=stereo\nsample-type=float32\nfrequency=48000\nhrtf=false\n"
  "[wave]\nfile=${_sonic_play_dir}/notes.wav\n")
add_test(NAME Python.PlayNotes
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_play_notes.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${PROJECT_SOURCE_DIR}/Plugin/Python" "${_sonic_play_dir}")
set_tests_properties(Python.PlayNotes PROPERTIES TIMEOUT 120
  ENVIRONMENT "ALSOFT_CONF=${_sonic_play_dir}/alsoft-notes.conf")

# Issue 26: headless scrubbing (sonicvolume.scrub) through OpenAL's loopback device: the
# streamed previews equal the offline renders of the same rays, crossfades aside; the chord
# preview sounds the ray's keys.
add_test(NAME Python.Scrub
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_scrub.py"
          "${SONICVOLUME_PLUGIN_FILE}")
set_tests_properties(Python.Scrub PROPERTIES TIMEOUT 180 ENVIRONMENT "ALSOFT_CONF=/dev/null")

# Superconductor case study (issue 6): Vortex Lattice, Vortex Detection and Symmetry Probe from
# pvpython, the pair as WAV, and the demo state Data/vortex_demo.pvsm.
add_test(NAME Python.Vortex
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_vortex.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/vortex_output")
set_tests_properties(Python.Vortex PROPERTIES TIMEOUT 300)
# Loading the state creates views: under Xvfb (Debian's VTK renders only through X), on a
# server of its own (Testing/run_with_xvfb.sh: Xvfb -displayfd, no shared display number).
find_program(SONICVOLUME_XVFB Xvfb REQUIRED)
add_test(NAME Python.VortexDemoState
  COMMAND "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh" "${SONICVOLUME_XVFB}"
          "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_vortex.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/vortex_output" "${PROJECT_SOURCE_DIR}/Data")
set_tests_properties(Python.VortexDemoState PROPERTIES TIMEOUT 300)

add_test(NAME Python.DockStateRoundTrip
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_dock_state.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/dock_state")
set_tests_properties(Python.DockStateRoundTrip PROPERTIES TIMEOUT 120)

# Issue 13: the audio writers (WAV with the extensible header, FLAC, Ogg Vorbis, only for
# audio tables), the MIDI writer's track per ray, and the Spectrogram filter.
# Under Xvfb: the last check shows the sound matrix in a render view.
add_test(NAME Python.AudioWriters
  COMMAND "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh" "${SONICVOLUME_XVFB}"
          "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_audio_writers.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/audio_writers_output")
set_tests_properties(Python.AudioWriters PROPERTIES TIMEOUT 120)

# Issue 14: the range over all time steps (RangeOverTime) on a drift series read from disk,
# through MIDI Field, Ray Sonification and a state file.
add_test(NAME Python.TimeRange
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_time_range.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/time_range")
set_tests_properties(Python.TimeRange PROPERTIES TIMEOUT 120)

# Issue 14: Temporal Sonification on ParaView's readers (a .vti file series and a .pvd written
# into the test's folder): the alarm's closed form, agreement with Ray Sonification per step.
# It renders a spreadsheet view at several animation times: under an X server of its own
# (run_with_xvfb.sh), and without MPI (--no-mpi: it is serial; in one CI run Open MPI's
# singleton start-up failed to spawn its daemon while GUI tests started and stopped Xvfb).
add_test(NAME Python.TemporalSonification
  COMMAND "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh" "${SONICVOLUME_XVFB}"
          "${PVPYTHON_EXECUTABLE}" --no-mpi --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_temporal_sonification.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/temporal_output")
set_tests_properties(Python.TemporalSonification PROPERTIES TIMEOUT 120)

# Issue 14: the temporal demo (Data/temporal_demo.py, run by `bash setup.sh demo`) into the test's
# folder: the shipped vortex series, the alarm at the generator's known first step and none before.
add_test(NAME Python.TemporalDemo
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${PROJECT_SOURCE_DIR}/Data/temporal_demo.py"
          "${CMAKE_CURRENT_BINARY_DIR}/temporal_demo" --plugin "${SONICVOLUME_PLUGIN_FILE}")
set_tests_properties(Python.TemporalDemo PROPERTIES TIMEOUT 120)
# Issue 16: the Timbre property from pvpython, the FFT of the audio, the MIDI Program Change.
add_test(NAME Python.Timbre
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_timbre.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/timbre_output")
set_tests_properties(Python.Timbre PROPERTIES TIMEOUT 120)

# Videos with sound (sonicvolume.save_animation): a ray as MP4 (H.264 + AAC) and as stereo WebM
# (VP9 + Vorbis), and a Temporal Sonification of Data/vortex_series.pvd, each checked with
# ffprobe and ffmpeg (Testing/Python/video_check.py: one video and one audio stream, durations
# within a frame, the decoded audio equal to the filter's within the codec's stated tolerance
# and unshifted; the series' picture changes exactly where its steps start to sound). It
# renders: under its own X server, serial (--no-mpi).
find_program(SONICVOLUME_FFMPEG ffmpeg)
find_program(SONICVOLUME_FFPROBE ffprobe)
if (SONICVOLUME_FFMPEG AND SONICVOLUME_FFPROBE)
  add_test(NAME Python.SaveAnimation
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh" "${SONICVOLUME_XVFB}"
            "${PVPYTHON_EXECUTABLE}" --no-mpi --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_save_animation.py"
            "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/save_animation"
            "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(Python.SaveAnimation PROPERTIES TIMEOUT 300)
else ()
  message(WARNING "ffmpeg/ffprobe not found: Python.SaveAnimation is not added")
endif ()

# The demos' three videos after the paper's Figs. 5-7 (Data/demo_videos.py, made by the demos
# that `bash setup.sh demo` runs), each checked right after it is written as
# Python.SaveAnimation checks its videos (SONICVOLUME_CHECK_VIDEOS).
if (SONICVOLUME_FFMPEG AND SONICVOLUME_FFPROBE)
  add_test(NAME Python.DemoVideos.Fig5
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh" "${SONICVOLUME_XVFB}"
            "${PVPYTHON_EXECUTABLE}" --no-mpi --dr "${PROJECT_SOURCE_DIR}/Data/demo.py"
            "${CMAKE_CURRENT_BINARY_DIR}/demo_videos" --plugin "${SONICVOLUME_PLUGIN_FILE}")
  add_test(NAME Python.DemoVideos.Fig6And7
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh" "${SONICVOLUME_XVFB}"
            "${PVPYTHON_EXECUTABLE}" --no-mpi --dr "${PROJECT_SOURCE_DIR}/Data/vortex_demo.py"
            "${CMAKE_CURRENT_BINARY_DIR}/demo_videos" --plugin "${SONICVOLUME_PLUGIN_FILE}" --no-state)
  set_tests_properties(Python.DemoVideos.Fig5 Python.DemoVideos.Fig6And7 PROPERTIES
    TIMEOUT 600 ENVIRONMENT "SONICVOLUME_CHECK_VIDEOS=1")
endif ()

# Issue 25: the exact march on every grid through the proxies (ParaView's own filters make the
# grids), the AMR source, the relative default step and old state files.
add_test(NAME Python.ExactMarch
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_exact_march.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/exact_march_output")
set_tests_properties(Python.ExactMarch PROPERTIES TIMEOUT 180)

# Issue 27: sonicvolume.apply_piano_legend on a reader of a saved MIDI Field output (the notes
# from its MIDI_Keys field data), on Slices, and a clear message for a source without notes.
add_test(NAME Python.PianoLegend
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_piano_legend.py"
          "${SONICVOLUME_PLUGIN_FILE}" "${PROJECT_SOURCE_DIR}/Plugin/Python"
          "${CMAKE_CURRENT_BINARY_DIR}/piano_legend_output")
set_tests_properties(Python.PianoLegend PROPERTIES TIMEOUT 120)
# Issue 27: the Filters menu offers Sound Matrix Chords only on a sound matrix (its Input's
# SonicSoundMatrixDomain, XML/Domains), as pqFiltersMenuReaction asks the domains.
add_test(NAME Python.SoundMatrixChordsInputDomain
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_chords_input_domain.py"
          "${SONICVOLUME_PLUGIN_FILE}")
set_tests_properties(Python.SoundMatrixChordsInputDomain PROPERTIES TIMEOUT 120)
# Issue 27: how outputs are shown by default, through the proxies the GUI's Apply uses (MIDI
# Field as a Slice, its MIDI_* arrays out of the colour menu, a Spectrogram from a line chart in
# a render view). Under Xvfb: it makes views.
add_test(NAME Python.DisplayDefaults
  COMMAND "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh" "${SONICVOLUME_XVFB}"
          "${PVPYTHON_EXECUTABLE}" --no-mpi --dr "${CMAKE_CURRENT_SOURCE_DIR}/test_display_defaults.py"
          "${SONICVOLUME_PLUGIN_FILE}")
set_tests_properties(Python.DisplayDefaults PROPERTIES TIMEOUT 120)
