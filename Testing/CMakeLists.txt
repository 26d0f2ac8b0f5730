# Tests mirror the layers: Core, Audio and Superconductor (GoogleTest, no VTK), Filters (VTK-level), Python (pvpython),
# GUI (the real ParaView client under Xvfb). Benchmarks build here but are not tests.
find_package(GTest REQUIRED)
include(GoogleTest)

if (SONICVOLUME_SANITIZE)
  # Only the GoogleTest layers, each executable with the sanitizers' default options and
  # suppressions compiled in (Sanitize/SanitizerDefaults.cxx).
  add_subdirectory(Sanitize)
  link_libraries(SonicVolumeSanitizerDefaults)
  add_subdirectory(Core)
  add_subdirectory(Audio)
  add_subdirectory(Superconductor)
  add_subdirectory(Filters)
  return ()
endif ()

add_subdirectory(Core)
add_subdirectory(Audio)
add_subdirectory(Superconductor)
add_subdirectory(Filters)
if (NOT SONICVOLUME_BUILD_PLAYBACK)
  # A server-only build (SONICVOLUME_BUILD_GUI=OFF): the layers above are what it has. The
  # pvpython, GUI and benchmark folders play sound through the client's player.
  return ()
endif ()
add_subdirectory(Fuzz)
add_subdirectory(Python)
add_subdirectory(MPI)
add_subdirectory(Robustness)
if (SONICVOLUME_BUILD_GUI)
  # The row of SonicVolume in ParaView's help contents: after ParaView's own manual where the
  # package ships it (<prefix>/share/doc/paraview/paraview.qch), else the first.
  get_filename_component(_sonic_paraview_prefix "${ParaView_DIR}/../../../.." ABSOLUTE)
  if (EXISTS "${_sonic_paraview_prefix}/share/doc/paraview/paraview.qch")
    set(SONICVOLUME_HELP_ROW 1)
  else ()
    set(SONICVOLUME_HELP_ROW 0)
  endif ()
  add_subdirectory(GUI)
  add_subdirectory(Documentation)
endif ()
add_subdirectory(Benchmarks)
# Deployment (issue 13): client-server sessions against a local pvserver (one rank and
# mpiexec -np 2), the installed tree, the version, the server-only build.
add_subdirectory(ClientServer)
add_subdirectory(Install)
