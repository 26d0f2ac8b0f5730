# The ParaView plugin SonicVolume: the SonicVolume::Filters module, its proxies, and the
# "Sonification" dock (Qt) that drives them.
find_package(Qt5 REQUIRED COMPONENTS Widgets)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTOUIC ON) # the panels' layouts, pq*Panel.ui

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
    SymmetryProbe:own)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 pitch)
  set(SONICVOLUME_MAPPING_PITCH "${_sonic_pitch_${pitch}}")
  string(CONFIGURE "${_sonic_mapping_block}" SONICVOLUME_MAPPING_SUBPROXY @ONLY)
  configure_file("${_sonic_xml_in}/${name}.xml.in" "${_sonic_xml_out}/${name}.xml" @ONLY)
  list(APPEND _sonic_mapped_xml "${_sonic_xml_out}/${name}.xml")
endforeach ()

paraview_add_plugin(SonicVolume
  VERSION "0.1"
  MODULES SonicVolume::Filters
  UI_INTERFACES ${dock_interfaces} ${legend_interfaces} ${file_chooser_interfaces}
  UI_FILES
    pqSonificationDock.ui
  SOURCES
    ${dock_sources}
    ${legend_sources}
    ${file_chooser_sources}
    pqNoteQueryPanel.cxx
    pqNoteQueryPanel.h
    pqNoteQueryPanel.ui
    pqPianoKeyboardWidget.cxx
    pqPianoKeyboardWidget.h
    pqSonificationDock.cxx
    pqSonificationDock.h
    pqSonificationLiveLine.cxx
    pqSonificationLiveLine.h
    pqSonificationMenu.cxx
    pqSonificationMenu.h
    pqSonificationRayActions.cxx
    pqSonificationRayActions.h
    pqSonificationRayMessages.cxx
    pqSonificationRayMessages.h
    pqSonificationScrollArea.h
    pqSonificationTransport.cxx
    pqSonificationTransport.h
    pqSonificationPanelWidgets.cxx
    pqSonificationPanelWidgets.h
    pqSonicFileChooserPropertyWidget.cxx
    pqSonicFileChooserPropertyWidget.h
    pqSonicKeyLegendBehavior.cxx
    pqSonicKeyLegendBehavior.h
    pqSymmetryPanel.cxx
    pqSymmetryPanel.h
    pqSymmetryPanel.ui
    pqTransportPanel.cxx
    pqTransportPanel.h
    pqTransportPanel.ui
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/MIDIMapping.xml"
    ${_sonic_mapped_xml}
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SonicWriters.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Spectrogram.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VortexDetection.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VortexLattice.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SonicPlayback.xml")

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
    Qt5::Widgets)
# No SonicVolume core library: the dock plays, previews notes and names keys through the
# SonicVolume::Filters module (the AudioPlayer proxy, vtkMIDIMapping), as pvpython does.
