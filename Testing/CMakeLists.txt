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
add_subdirectory(Fuzz)
add_subdirectory(Python)
add_subdirectory(MPI)
add_subdirectory(Robustness)
add_subdirectory(GUI)
add_subdirectory(Benchmarks)
