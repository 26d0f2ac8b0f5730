cmake_minimum_required(VERSION 3.16)
# C as well as C++: VTK's config asks for MPI's C component.
project(SonicVolume VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

find_package(ParaView 5.11 REQUIRED)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
option(BUILD_SHARED_LIBS "Build shared libraries" ON)

include(CTest)

# Sanitizers (bash setup.sh sanitize, in its own build folder): the core, the Filters module and
# their tests are compiled with AddressSanitizer and UndefinedBehaviorSanitizer, and any UB
# report aborts the test (-fno-sanitize-recover). ParaView's libraries stay uninstrumented, so
# the pvpython, GUI, fuzz and benchmark folders are not built and the plugin (Qt dock) is left
# out of `all`: only what GoogleTest drives runs sanitized (Testing/Sanitize).
option(SONICVOLUME_SANITIZE
  "Build the core, the Filters module and their tests with -fsanitize=address,undefined" OFF)
if (SONICVOLUME_SANITIZE)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "SONICVOLUME_SANITIZE needs GCC or Clang")
  endif ()
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

# Layer 1: plain C++17 libraries, no VTK: the core (pure computation), the audio libraries
# (file formats; playback through OpenAL) and the superconductor case study.
add_subdirectory(Filters/Core)
add_subdirectory(Filters/Audio)
add_subdirectory(Filters/Superconductor)

# Layers 2-4: the VTK module SonicVolume::Filters, its XML proxies and the plugin.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")

# Where the built plugin lands, for tests and the demo.
set(SONICVOLUME_PLUGIN_FILE
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/SonicVolume/SonicVolume.so")

# The pvpython helper package (legend, demo field).
install(DIRECTORY Plugin/Python/sonicvolume DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")

if (SONICVOLUME_SANITIZE AND TARGET SonicVolume)
  set_target_properties(SonicVolume PROPERTIES EXCLUDE_FROM_ALL ON)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
