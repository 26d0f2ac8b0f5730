# The audio libraries: what reads and writes files and what plays sound, over the core's
# samples and modes. Plain C++17, no VTK, like the core.
find_package(PkgConfig REQUIRED)

# SonicVolume::Audio: file formats. Audio files (WAV, FLAC, Ogg Vorbis) read and written
# through libsndfile, the Standard MIDI File writer, declared in AudioFormats.h (AudioFiles,
# MidiFileWriter, the atomic replacement both use in AtomicFile, the MIDI byte writers in the
# private AudioFormatsBytes.h), the .mid reader for queries (MidiFileReader), measured HRTFs
# from SOFA files through libmysofa (SofaHrtf).
pkg_check_modules(SONIC_MYSOFA REQUIRED IMPORTED_TARGET GLOBAL libmysofa)
pkg_check_modules(SONIC_SNDFILE REQUIRED IMPORTED_TARGET GLOBAL sndfile)
add_library(SonicVolumeAudio STATIC
  AtomicFile.cxx
  AudioFiles.cxx
  AudioFormats.h
  AudioFormatsBytes.h
  MidiFileWriter.cxx
  MidiFileReader.cxx
  MidiFileReader.h
  SofaHrtf.cxx
  SofaHrtf.h)
add_library(SonicVolume::Audio ALIAS SonicVolumeAudio)
target_include_directories(SonicVolumeAudio PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(SonicVolumeAudio PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(SonicVolumeAudio PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
target_link_libraries(SonicVolumeAudio PUBLIC SonicVolume::Core PRIVATE PkgConfig::SONIC_MYSOFA
  PkgConfig::SONIC_SNDFILE)

# SonicVolume::Playback: the OpenAL Soft player (AudioPlayer), its own library so that only
# what plays sound links OpenAL (the VTK module SonicVolume::Player, on the client). Not built
# without SONICVOLUME_BUILD_PLAYBACK: a server-only build needs no OpenAL. The table player is
# AudioPlayer.cxx, its low-latency stream AudioPlayerStream.cxx (their shared state in the
# private AudioPlayerDetail.h), the stream's crossfading mixer StreamMixer (no OpenAL).
if (SONICVOLUME_BUILD_PLAYBACK)
  find_package(Threads REQUIRED)
  pkg_check_modules(SONIC_OPENAL REQUIRED IMPORTED_TARGET GLOBAL openal)
  add_library(SonicVolumePlayback STATIC
    AudioPlayer.cxx
    AudioPlayer.h
    AudioPlayerDetail.h
    AudioPlayerStream.cxx
    StreamMixer.cxx
    StreamMixer.h)
  add_library(SonicVolume::Playback ALIAS SonicVolumePlayback)
  target_include_directories(SonicVolumePlayback PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_features(SonicVolumePlayback PUBLIC cxx_std_17)
  set_target_properties(SonicVolumePlayback PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(SonicVolumePlayback PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  target_link_libraries(SonicVolumePlayback PRIVATE PkgConfig::SONIC_OPENAL Threads::Threads)
endif ()
