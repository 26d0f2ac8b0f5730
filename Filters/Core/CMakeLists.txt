# SonicVolume::Core: the plain C++17 science layer. It must never include VTK: it is built
# without any VTK include directory (so a VTK include fails to compile), and the
# Core.NoVTKIncludes test greps the sources as a second guard.
add_library(SonicVolumeCore STATIC
  AudioFormats.cxx
  AudioFormats.h
  BulkMapping.cxx
  BulkMapping.h
  BulkMappingLookup.cxx
  BulkMappingLookup.h
  Binaural.cxx
  Binaural.h
  Hrtf.cxx
  Hrtf.h
  ModalSynth.cxx
  ModalSynth.h
  NotePattern.cxx
  NotePattern.h
  RayMarch.cxx
  RayMarch.h
  RayScan.cxx
  RayScan.h
  ScaleMapping.cxx
  ScaleMapping.h)
add_library(SonicVolume::Core ALIAS SonicVolumeCore)
target_include_directories(SonicVolumeCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(SonicVolumeCore PUBLIC cxx_std_17)
set_target_properties(SonicVolumeCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(SonicVolumeCore PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# HRTFs (libmysofa) and FFT convolution (FFTW3, double precision) for the binaural renderer.
# GLOBAL: the static library's link dependencies reach every consumer directory.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SONIC_FFTW3 REQUIRED IMPORTED_TARGET GLOBAL fftw3)
pkg_check_modules(SONIC_MYSOFA REQUIRED IMPORTED_TARGET GLOBAL libmysofa)
target_link_libraries(SonicVolumeCore PRIVATE PkgConfig::SONIC_FFTW3 PkgConfig::SONIC_MYSOFA)

# Superconductor case study (issue 6): vortex lattice models, TDGL relaxation, vortex detection,
# scan guidance and the symmetry probe's ray comparison.
target_sources(SonicVolumeCore PRIVATE
  SymmetryProbe.cxx
  SymmetryProbe.h
  VortexDetection.cxx
  VortexDetection.h
  VortexLattice.cxx
  VortexLattice.h)

# SonicVolume::Playback: the OpenAL Soft player (AudioPlayer), its own library so that only
# what plays sound links OpenAL. Plain C++17, no VTK, like the core.
find_package(Threads REQUIRED)
pkg_check_modules(SONIC_OPENAL REQUIRED IMPORTED_TARGET GLOBAL openal)
add_library(SonicVolumePlayback STATIC
  AudioPlayer.cxx
  AudioPlayer.h)
add_library(SonicVolume::Playback ALIAS SonicVolumePlayback)
target_include_directories(SonicVolumePlayback PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(SonicVolumePlayback PUBLIC cxx_std_17)
set_target_properties(SonicVolumePlayback PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(SonicVolumePlayback PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
target_link_libraries(SonicVolumePlayback PRIVATE PkgConfig::SONIC_OPENAL Threads::Threads)
