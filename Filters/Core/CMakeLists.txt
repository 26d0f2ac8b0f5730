# SonicVolume::Core: the plain C++17 science layer. It must never include VTK: it is built
# without any VTK include directory (so a VTK include fails to compile), and the
# Core.NoVTKIncludes test greps the sources as a second guard.
add_library(SonicVolumeCore STATIC
  AudioFormats.cxx
  AudioFormats.h
  ModalSynth.cxx
  ModalSynth.h
  NotePattern.cxx
  NotePattern.h
  RayMarch.cxx
  RayMarch.h
  ScaleMapping.cxx
  ScaleMapping.h)
add_library(SonicVolume::Core ALIAS SonicVolumeCore)
target_include_directories(SonicVolumeCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(SonicVolumeCore PUBLIC cxx_std_17)
set_target_properties(SonicVolumeCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(SonicVolumeCore PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
