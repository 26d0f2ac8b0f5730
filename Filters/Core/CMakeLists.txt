# SonicVolume::Core: the plain C++17 science layer, pure computation without file or device
# I/O: mapping (ScaleMapping, BulkMapping), the ray march, modes and synthesis, the binaural
# renderer over any HrtfSource, note patterns. It must never include VTK: it is built without
# any VTK include directory (so a VTK include fails to compile), and the Core.NoVTKIncludes
# test greps the sources as a second guard. Filters/Core/README.md shows the data flow.
add_library(SonicVolumeCore STATIC
  BulkMapping.cxx
  BulkMapping.h
  BulkMappingLookup.cxx
  BulkMappingLookup.h
  Binaural.cxx
  Binaural.h
  Hrtf.cxx
  Hrtf.h
  ModalModes.cxx
  ModalSynth.cxx
  ModalSynth.h
  ModalSynthDetail.h
  ModalSynthVoices.cxx
  ModalSynthVoices.h
  NotePattern.cxx
  NotePattern.h
  NotePatternMatch.cxx
  NotePatternPrepare.cxx
  NotePatternRuns.cxx
  PatternScan.cxx
  PatternScan.h
  RayMarch.cxx
  RayMarch.h
  RayMarchAreas.cxx
  RayMarchClip.cxx
  RayMarchCubic.cxx
  RayMarchDetail.h
  RayScan.cxx
  RayScan.h
  RayVoices.cxx
  RayVoices.h
  ScaleMapping.cxx
  ScaleMapping.h
  Spectrogram.cxx
  Spectrogram.h
  TemporalChange.cxx
  TemporalChange.h
  Timbre.cxx
  Timbre.h)
# The sound matrix as chords (issue 16).
target_sources(SonicVolumeCore PRIVATE SoundMatrixChords.cxx SoundMatrixChords.h)
# Exact crossings through the cells of any linear type (issue 25).
target_sources(SonicVolumeCore PRIVATE CellTrace.cxx CellTrace.h CellTraceDetail.h
  CellTraceIso.cxx MultilinearRoots.cxx MultilinearRoots.h TraceMarch.cxx TraceMarch.h)
# The chord of a ray, a preview while it is dragged (issue 26).
target_sources(SonicVolumeCore PRIVATE RayChord.cxx RayChord.h)
add_library(SonicVolume::Core ALIAS SonicVolumeCore)
target_include_directories(SonicVolumeCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(SonicVolumeCore PUBLIC cxx_std_17)
set_target_properties(SonicVolumeCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(SonicVolumeCore PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# FFT convolution (FFTW3, double precision) for the binaural renderer and the spectrogram. GLOBAL: the static
# library's link dependencies reach every consumer directory.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SONIC_FFTW3 REQUIRED IMPORTED_TARGET GLOBAL fftw3)
target_link_libraries(SonicVolumeCore PRIVATE PkgConfig::SONIC_FFTW3)
