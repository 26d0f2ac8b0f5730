cmake_minimum_required(VERSION 3.16)
# C as well as C++: VTK's config asks for MPI's C component.
project(SonicVolume VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# A ParaView whose CMake config cannot work as installed, said plainly before find_package.
#
# Debian sid's paraview-dev (6.1) installs ParaView's CMake config, built against an external
# VTK, but no VTK CMake config (vtk-config.cmake) anywhere; ParaView's config then fails inside
# with CMake's generic "Could not find a package configuration file provided by VTK", which
# does not tell a user that the ParaView packaging itself is incomplete. ParaView 5.11 and 5.13
# from Debian bundle their VTK (its config in <paraview config>/vtk/) and pass this check.
function (sonicvolume_check_paraview_packaging)
  if (ParaView_DIR AND NOT ParaView_DIR MATCHES "NOTFOUND$")
    set(_candidates "${ParaView_DIR}/paraview-config.cmake")
  else ()
    set(_globs)
    foreach (_prefix IN LISTS CMAKE_PREFIX_PATH ITEMS /usr /usr/local)
      list(APPEND _globs "${_prefix}/lib/*/cmake/paraview-*/paraview-config.cmake"
        "${_prefix}/lib/cmake/paraview-*/paraview-config.cmake")
    endforeach ()
    file(GLOB _candidates ${_globs})
  endif ()
  foreach (_config IN LISTS _candidates)
    if (NOT EXISTS "${_config}")
      continue ()
    endif ()
    file(READ "${_config}" _text)
    get_filename_component(_dir "${_config}" DIRECTORY)
    if (NOT _text MATCHES "set\\(_paraview_use_external_vtk \"ON\"\\)" OR
        EXISTS "${_dir}/vtk/vtk-config.cmake")
      continue ()
    endif ()
    find_package(VTK CONFIG QUIET)
    if (NOT VTK_FOUND AND (NOT VTK_DIR OR VTK_DIR MATCHES "NOTFOUND$"))
      message(FATAL_ERROR "ParaView's CMake config was found in ${_dir}, but VTK's "
        "(vtk-config.cmake), which it needs, is nowhere: this ParaView's packaging is "
        "incomplete (Debian sid's paraview-dev 6.1 is; see README, \"Supported ParaView\"). "
        "Build against a ParaView that installs both, e.g. one you built yourself: "
        "-DParaView_DIR=<its lib/cmake/paraview-X.Y>, or give -DVTK_DIR=<its VTK's config>.")
    endif ()
  endforeach ()
endfunction ()

# ParaView 5.11 (Qt 5) to 5.13 (Qt 6); the version-dependent calls are in
# Plugin/pqSonicParaViewCompat.*. A ParaView of one's own or Kitware's SDK: -DParaView_DIR=...
sonicvolume_check_paraview_packaging()
find_package(ParaView 5.11 CONFIG REQUIRED)

# The Qt that ParaView's GUI uses: 5.13 and later export PARAVIEW_QT_MAJOR_VERSION; 5.11 is Qt 5.
if (DEFINED PARAVIEW_QT_MAJOR_VERSION)
  set(SONICVOLUME_QT_MAJOR_VERSION "${PARAVIEW_QT_MAJOR_VERSION}")
else ()
  set(SONICVOLUME_QT_MAJOR_VERSION 5)
endif ()
message(STATUS "SonicVolume: ParaView ${ParaView_VERSION}, Qt ${SONICVOLUME_QT_MAJOR_VERSION}")

# What gets built. A ParaView deployment runs the filters on the server (pvserver, any rank
# count) and the dock and playback on the client (paraview, pvpython), often from two builds:
# - SONICVOLUME_BUILD_GUI: the Sonification dock (Qt, ParaView's pq libraries, RtMidi). On by
#   default when ParaView has its Qt GUI (PARAVIEW_USE_QT); OFF (or a ParaView without Qt) gives
#   the server-only plugin: the filters and their proxies, no Qt, no OpenAL.
# - SONICVOLUME_BUILD_PLAYBACK: the client-side AudioPlayer proxy (module SonicVolume::Player,
#   OpenAL Soft), which pvpython's sonicvolume.play() and the dock play through. Follows
#   SONICVOLUME_BUILD_GUI by default; ON without the GUI suits a pvpython-only client.
if (PARAVIEW_USE_QT)
  set(_sonic_gui_default ON)
else ()
  set(_sonic_gui_default OFF)
endif ()
option(SONICVOLUME_BUILD_GUI "Build the Sonification dock (needs ParaView with Qt)"
  ${_sonic_gui_default})
if (SONICVOLUME_BUILD_GUI AND NOT PARAVIEW_USE_QT)
  message(FATAL_ERROR "SONICVOLUME_BUILD_GUI needs a ParaView built with Qt "
    "(PARAVIEW_USE_QT is ${PARAVIEW_USE_QT}); configure with -DSONICVOLUME_BUILD_GUI=OFF "
    "for the server-only plugin")
endif ()
option(SONICVOLUME_BUILD_PLAYBACK "Build the AudioPlayer proxy (client-side playback, OpenAL)"
  ${SONICVOLUME_BUILD_GUI})
if (SONICVOLUME_BUILD_GUI AND NOT SONICVOLUME_BUILD_PLAYBACK)
  message(FATAL_ERROR "SONICVOLUME_BUILD_GUI needs SONICVOLUME_BUILD_PLAYBACK: the dock plays "
    "through the AudioPlayer proxy")
endif ()
# Whether ParaView's GUI autoloads the installed plugin (auto_load in SonicVolume.plugins.xml).
option(SONICVOLUME_AUTOLOAD "Mark the plugin for autoloading in SonicVolume.plugins.xml" OFF)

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
# Installed as ParaView lays out its own plugins: <prefix>/lib/paraview-5.11/plugins/SonicVolume/
# (the plugin, its module libraries) beside SonicVolume.plugins.xml, which names it for
# PV_PLUGIN_CONFIG_FILE and the plugin manager; PV_PLUGIN_PATH=<prefix>/lib/paraview-5.11/plugins
# loads it at start-up. No headers and no CMake package: nothing builds against the plugin.
set(_sonic_autoload)
if (SONICVOLUME_AUTOLOAD)
  set(_sonic_autoload AUTOLOAD SonicVolume)
endif ()
paraview_plugin_build(
  PLUGINS ${plugins}
  ${_sonic_autoload}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME "SonicVolume.plugins.xml"
  INSTALL_HEADERS OFF)
# ParaView 5.11's vtk_module_wrap_client_server installs each module's ClientServer wrapper
# (lib/libSonicVolume<Module>CS.a, a static library already linked into the plugin) with no
# option to leave it out; nothing links it once installed, so the install removes it again.
set(_sonic_cs_wrappers SonicVolumeFiltersCS SonicVolumeDomainsCS)
if (SONICVOLUME_BUILD_PLAYBACK)
  list(APPEND _sonic_cs_wrappers SonicVolumePlayerCS)
endif ()
foreach (wrapper IN LISTS _sonic_cs_wrappers)
  install(CODE "file(REMOVE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/lib${wrapper}.a\")"
    COMPONENT development)
endforeach ()

# Where the built plugin lands, for tests and the demo. ParaView's layout names its version
# (lib/paraview-5.11/..., lib/paraview-5.13/...), so <build>/SonicVolume links to the plugin's
# folder: the README, the demo and the benchmarks name build/SonicVolume/SonicVolume.so on every
# ParaView.
set(SONICVOLUME_PLUGIN_SUBDIR
  "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
set(SONICVOLUME_PLUGIN_FILE
  "${CMAKE_BINARY_DIR}/${SONICVOLUME_PLUGIN_SUBDIR}/SonicVolume/SonicVolume.so")
file(CREATE_LINK "${SONICVOLUME_PLUGIN_SUBDIR}/SonicVolume" "${CMAKE_BINARY_DIR}/SonicVolume"
  SYMBOLIC)

if (SONICVOLUME_SANITIZE AND TARGET SonicVolume)
  set_target_properties(SonicVolume PROPERTIES EXCLUDE_FROM_ALL ON)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
