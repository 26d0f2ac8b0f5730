# The ParaView plugin SonicVolume: the SonicVolume::Filters module and its proxies.
paraview_add_plugin(SonicVolume
  VERSION "0.1"
  MODULES SonicVolume::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/MIDIMapping.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/MIDIField.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/RaySonification.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SonicWriters.xml")
