# The ParaView plugin SonicVolume: the SonicVolume::Filters module and its proxies (what the
# server runs), the client-side AudioPlayer proxy (its class in the module SonicVolume::Player,
# with SONICVOLUME_BUILD_PLAYBACK), the "Sonification" dock (Qt, with SONICVOLUME_BUILD_GUI)
# that drives them, and the pvpython package sonicvolume, embedded in the plugin.
set(_sonic_gui_sources)
set(_sonic_gui_interfaces)
if (SONICVOLUME_BUILD_GUI)
  # The Qt that ParaView was built with: 5.13 and later export PARAVIEW_QT_MAJOR_VERSION (Qt 6
  # in Debian trixie); 5.11 predates it and is always Qt 5. (SONICVOLUME_QT_MAJOR_VERSION is
  # set at the top level.)
  find_package(Qt${SONICVOLUME_QT_MAJOR_VERSION} REQUIRED COMPONENTS Widgets Help)
  message(STATUS "SonicVolume: the dock builds with Qt "
    "${Qt${SONICVOLUME_QT_MAJOR_VERSION}Widgets_VERSION}")
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTOUIC ON) # the dock's and the panels' layouts, pq*.ui

  paraview_plugin_add_dock_window(
    CLASS_NAME pqSonificationDock
    DOCK_AREA Right
    INTERFACES dock_interfaces
    SOURCES dock_sources)

  # MIDIKey coloured in the GUI gets the piano legend (note colours, note names) without Python.
  paraview_plugin_add_auto_start(
    CLASS_NAME pqSonicKeyLegendBehavior
    INTERFACES legend_interfaces
    SOURCES legend_sources)

  # File choosers for file-name properties that are not the file a filter reads (HRTF File,
  # Pattern File): panel_widget="sonicvolume_file_chooser" in the XML.
  paraview_plugin_add_property_widget(
    KIND WIDGET
    TYPE "sonicvolume_file_chooser"
    CLASS_NAME pqSonicFileChooserPropertyWidget
    INTERFACES file_chooser_interfaces
    SOURCES file_chooser_sources)

  # The plugin's help where ParaView does not register it itself (Qt 6, see Documentation.cmake).
  paraview_plugin_add_auto_start(
    CLASS_NAME pqSonicHelpRegistration
    INTERFACES help_interfaces
    SOURCES help_sources)

  # Sonification > Save Animation With Sound...: runs sonicvolume.save_animation in ParaView's
  # Python (pqPythonManager), so only where ParaView has Python.
  set(video_interfaces)
  set(video_sources)
  set(_sonic_video_sources)
  if (TARGET ParaView::pqPython)
    paraview_plugin_add_auto_start(
      CLASS_NAME pqSaveAnimationWithSound
      STARTUP startup
      SHUTDOWN shutdown
      INTERFACES video_interfaces
      SOURCES video_sources)
    set(_sonic_video_sources pqSaveAnimationWithSound.cxx pqSaveAnimationWithSound.h)
  endif ()

  set(_sonic_gui_interfaces ${dock_interfaces} ${legend_interfaces} ${file_chooser_interfaces}
    ${help_interfaces} ${video_interfaces})
  set(_sonic_gui_sources
    ${help_sources}
    pqSonicHelpRegistration.cxx
    pqSonicHelpRegistration.h
    ${video_sources}
    ${_sonic_video_sources}
    ${dock_sources}
    ${legend_sources}
    ${file_chooser_sources}
    pqLiveSoundPanel.cxx
    pqLiveSoundPanel.h
    pqLiveSoundPanel.ui
    pqNoteQueryPanel.cxx
    pqNoteQueryPanel.h
    pqNoteQueryPanel.ui
    pqPianoKeyboardWidget.cxx
    pqPianoKeyboardWidget.h
    pqSonicFileChooserPropertyWidget.cxx
    pqSonicFileChooserPropertyWidget.h
    pqSonicKeyLegendBehavior.cxx
    pqSonicKeyLegendBehavior.h
    pqSonicParaViewCompat.cxx
    pqSonicParaViewCompat.h
    pqSonificationDock.cxx
    pqSonificationDock.h
    pqSonificationDock.ui
    pqSonificationDockChecks.cxx
    pqSonificationDockLayout.cxx
    pqSonificationLiveLine.cxx
    pqSonificationLiveLine.h
    pqSonificationMatchMarker.cxx
    pqSonificationMatchMarker.h
    pqSonificationMenu.cxx
    pqSonificationPointer.cxx
    pqSonificationPointer.h
    pqSonificationMenu.h
    pqSonificationPanelWidgets.cxx
    pqSonificationPanelWidgets.h
    pqSonificationRayActions.cxx
    pqSonificationRayActions.h
    pqSonificationRayMessages.cxx
    pqSonificationRayMessages.h
    pqSonificationScrollArea.h
    pqSonificationScrub.cxx
    pqSonificationScrub.h
    pqSonificationTransport.cxx
    pqSonificationTransport.h
    pqSymmetryPanel.cxx
    pqSymmetryPanel.h
    pqSymmetryPanel.ui
    pqTimeAlarmPanel.cxx
    pqTimeAlarmPanel.h
    pqTimeAlarmPanel.ui
    pqTransportPanel.cxx
    pqTransportPanel.h
    pqTransportPanel.ui)
endif ()

# The player's module (vtkSonicAudioPlayer, OpenAL) only where sound is played. Its proxy
# definition, XML/SonicPlayback.xml, is in every build: ParaView keeps proxy definitions on the
# server (a client's own plugin XML is ignored in a client-server session), so a client with
# the full plugin can create its client-only AudioPlayer only if the server's plugin, even a
# server-only one, defines it. The server never instantiates it (processes="client").
set(_sonic_player_modules)
set(_sonic_player_module_files)
set(SONICVOLUME_HAS_PLAYBACK_PY False)
if (SONICVOLUME_BUILD_PLAYBACK)
  set(_sonic_player_modules SonicVolume::Player)
  set(_sonic_player_module_files "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/Player/vtk.module")
  set(SONICVOLUME_HAS_PLAYBACK_PY True)
endif ()

# The filters' proxies: the shared MIDI mapping block (XML/MIDIMappingSubProxy.xml.in) is put
# into each filter that maps values to notes, so the mapping is written once. Continuous Pitch
# is exposed where the mapping sets the pitch: MIDI Field's Frequency and Ray Sonification's
# modes. Symmetry Probe has its own Continuous Pitch (default on: a mistuned unison needs a
# continuous pitch) that overrides the mapping's, and Note Pattern Query matches keys only.
set(_sonic_xml_in "${CMAKE_CURRENT_SOURCE_DIR}/../XML")
set(_sonic_xml_out "${CMAKE_CURRENT_BINARY_DIR}/xml")
file(READ "${_sonic_xml_in}/MIDIMappingSubProxy.xml.in" _sonic_mapping_block)
string(REGEX REPLACE "\n$" "" _sonic_mapping_block "${_sonic_mapping_block}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${_sonic_xml_in}/MIDIMappingSubProxy.xml.in")
set(_sonic_pitch_exposed "          <Property name=\"ContinuousPitch\"/>")
set(_sonic_pitch_own "          <!-- Continuous Pitch: the probe's own property, default on -->")
set(_sonic_pitch_none "          <!-- no Continuous Pitch: the query matches keys only -->")
set(_sonic_mapped_xml)
foreach (pair IN ITEMS MIDIField:exposed NotePatternQuery:none RaySonification:exposed
    SymmetryProbe:own TemporalSonification:exposed)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 pitch)
  set(SONICVOLUME_MAPPING_PITCH "${_sonic_pitch_${pitch}}")
  string(CONFIGURE "${_sonic_mapping_block}" SONICVOLUME_MAPPING_SUBPROXY @ONLY)
  configure_file("${_sonic_xml_in}/${name}.xml.in" "${_sonic_xml_out}/${name}.xml" @ONLY)
  list(APPEND _sonic_mapped_xml "${_sonic_xml_out}/${name}.xml")
endforeach ()

# The pvpython package, embedded (PYTHON_MODULES): once the plugin is loaded, `import
# sonicvolume` works with no sys.path edit (ParaView's import hook serves the modules). It is
# staged in the build folder with _build.py configured (project(VERSION), playback or not), and
# paraview_add_plugin names PYTHON_MODULES by their path relative to CMAKE_CURRENT_SOURCE_DIR
# (sonicvolume/audio.py -> sonicvolume.audio), so the staging folder, this directory's binary
# folder (CMake accepts it where the function sets directory properties), stands in for it
# during the call: restored right after, and the plugin's own include folder added back below.
set(_sonic_python_src "${CMAKE_CURRENT_SOURCE_DIR}/Python/sonicvolume")
set(_sonic_python_stage "${CMAKE_CURRENT_BINARY_DIR}")
file(GLOB _sonic_python_files RELATIVE "${_sonic_python_src}" CONFIGURE_DEPENDS
  "${_sonic_python_src}/*.py")
set(_sonic_python_modules sonicvolume/_build.py)
foreach (file IN LISTS _sonic_python_files)
  configure_file("${_sonic_python_src}/${file}" "${_sonic_python_stage}/sonicvolume/${file}"
    COPYONLY)
  list(APPEND _sonic_python_modules "sonicvolume/${file}")
endforeach ()
configure_file("${_sonic_python_src}/_build.py.in"
  "${_sonic_python_stage}/sonicvolume/_build.py" @ONLY)

set(_sonic_doc_xmls
  "${CMAKE_CURRENT_SOURCE_DIR}/../XML/MIDIMapping.xml"
  ${_sonic_mapped_xml}
  "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SonicWriters.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Spectrogram.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SoundMatrixChords.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VortexDetection.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VortexLattice.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SonicPlayback.xml")
include("${CMAKE_CURRENT_SOURCE_DIR}/Documentation.cmake")

set(_sonic_plugin_source_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set(CMAKE_CURRENT_SOURCE_DIR "${_sonic_python_stage}")
# REQUIRED_ON_SERVER and REQUIRED_ON_CLIENT: the filters run on the server, the dock and the
# player on the client, so a client-server session needs the plugin on both sides (ParaView's
# plugin manager reports a missing side; sonicvolume.load_plugin() loads both).
paraview_add_plugin(SonicVolume
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES SonicVolume::Filters SonicVolume::Domains ${_sonic_player_modules}
  UI_INTERFACES ${_sonic_gui_interfaces}
  SOURCES ${_sonic_gui_sources}
  MODULE_FILES "${_sonic_plugin_source_dir}/../Filters/vtk.module"
    "${_sonic_plugin_source_dir}/../XML/Domains/vtk.module" ${_sonic_player_module_files}
  ${_sonic_doc_plugin_args}
  UI_RESOURCES ${_sonic_doc_resources}
  PYTHON_MODULES ${_sonic_python_modules}
  SERVER_MANAGER_XML ${_sonic_doc_xmls})
set(CMAKE_CURRENT_SOURCE_DIR "${_sonic_plugin_source_dir}")

if (SONICVOLUME_BUILD_GUI)
  target_include_directories(SonicVolume PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

  # Hardware MIDI keyboards through RtMidi (ALSA), when its development package is present.
  find_package(PkgConfig QUIET)
  if (PkgConfig_FOUND)
    pkg_check_modules(SONIC_RTMIDI IMPORTED_TARGET rtmidi)
  endif ()
  if (SONIC_RTMIDI_FOUND)
    target_link_libraries(SonicVolume PRIVATE PkgConfig::SONIC_RTMIDI)
    target_compile_definitions(SonicVolume PRIVATE SONICVOLUME_HAVE_RTMIDI=1)
  else ()
    message(STATUS "RtMidi not found: the dock's MIDI keyboard input is disabled")
    target_compile_definitions(SonicVolume PRIVATE SONICVOLUME_HAVE_RTMIDI=0)
  endif ()

  target_link_libraries(SonicVolume
    PRIVATE
      ParaView::pqApplicationComponents
      ParaView::pqComponents
      ParaView::pqCore
      ParaView::RemotingServerManager
      ParaView::RemotingViews
      Qt${SONICVOLUME_QT_MAJOR_VERSION}::Widgets
      Qt${SONICVOLUME_QT_MAJOR_VERSION}::Help)
  if (TARGET ParaView::pqPython)
    target_link_libraries(SonicVolume PRIVATE ParaView::pqPython)
  endif ()
  # No SonicVolume core library: the dock plays, previews notes and names keys through the
  # proxies (the AudioPlayer of SonicVolume::Player, vtkMIDIMapping), as pvpython does.
endif ()
