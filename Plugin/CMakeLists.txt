# The ParaView plugin SonicVolume: the SonicVolume::Filters module, its proxies, and the
# "Sonification" dock (Qt) that drives them.
find_package(Qt5 REQUIRED COMPONENTS Widgets)
set(CMAKE_AUTOMOC ON)

paraview_plugin_add_dock_window(
  CLASS_NAME pqSonificationDock
  DOCK_AREA Right
  INTERFACES dock_interfaces
  SOURCES dock_sources)

paraview_add_plugin(SonicVolume
  VERSION "0.1"
  MODULES SonicVolume::Filters
  UI_INTERFACES ${dock_interfaces}
  SOURCES
    ${dock_sources}
    pqNoteQueryPanel.cxx
    pqNoteQueryPanel.h
    pqPianoKeyboardWidget.cxx
    pqPianoKeyboardWidget.h
    pqSonificationDock.cxx
    pqSonificationDock.h
    pqSonificationTransport.cxx
    pqSonificationTransport.h
    pqSymmetryPanel.cxx
    pqSymmetryPanel.h
    pqTransportPanel.cxx
    pqTransportPanel.h
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/MIDIMapping.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/MIDIField.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/NotePatternQuery.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/RaySonification.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SonicWriters.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SymmetryProbe.xml"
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
