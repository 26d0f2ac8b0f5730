# Audio tests (Filters/Audio): file formats, SOFA HRTFs with the binaural renderer, and
# playback through OpenAL Soft. GoogleTest, no VTK.
foreach (name IN ITEMS AudioFormats MidiFileReader)
  add_executable(SonicVolumeAudioTest${name} Test${name}.cxx)
  target_link_libraries(SonicVolumeAudioTest${name} PRIVATE SonicVolume::Audio GTest::gtest_main)
  gtest_discover_tests(SonicVolumeAudioTest${name} TEST_PREFIX "Audio." DISCOVERY_TIMEOUT 60)
endforeach ()

# Exported files read back by independent tools: the helper writes known WAV and MIDI files
# with SonicVolume::Audio, the script checks them with soxi, ffprobe, sox and mido (installed
# by setup.sh; a missing tool fails the test rather than skipping it).
add_executable(SonicVolumeWriteSampleFiles WriteSampleFiles.cxx)
target_link_libraries(SonicVolumeWriteSampleFiles PRIVATE SonicVolume::Audio)
add_test(NAME Audio.ExportedFilesReadBack
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_exported_files.py"
          "$<TARGET_FILE:SonicVolumeWriteSampleFiles>" "${CMAKE_CURRENT_BINARY_DIR}/exported-files")
set_tests_properties(Audio.ExportedFilesReadBack PROPERTIES TIMEOUT 120)
# The libsndfile formats (issue 13): WAVE_FORMAT_EXTENSIBLE with channel mask 0 for 4 and 6
# channels, FLAC sample-exact, Ogg Vorbis within a stated tolerance, format-1 MIDI per ray.
add_test(NAME Audio.FormatsReadBack
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_audio_formats.py"
          "$<TARGET_FILE:SonicVolumeWriteSampleFiles>" "${CMAKE_CURRENT_BINARY_DIR}/format-files")
set_tests_properties(Audio.FormatsReadBack PROPERTIES TIMEOUT 120)

# Spatialisation (the core's Binaural renderer with SOFA files read here): the KEMAR file that
# libmysofa1 ships is the real-HRTF fixture; the click metric's spectra use FFTW directly.
add_executable(SonicVolumeAudioTestBinaural TestBinaural.cxx)
target_link_libraries(SonicVolumeAudioTestBinaural PRIVATE
  SonicVolume::Audio PkgConfig::SONIC_FFTW3 GTest::gtest_main)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/binaural-tmp")
target_compile_definitions(SonicVolumeAudioTestBinaural PRIVATE
  SONIC_DEFAULT_SOFA="/usr/share/libmysofa/default.sofa"
  SONIC_HANG_SOFA="${PROJECT_SOURCE_DIR}/Testing/Fuzz/reproducers/sofa-libmysofa-hang.sofa"
  SONIC_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/binaural-tmp")
gtest_discover_tests(SonicVolumeAudioTestBinaural TEST_PREFIX "Audio." DISCOVERY_TIMEOUT 60)

# Playback (AudioPlayer, OpenAL Soft): the loopback device renders into memory. Tests that
# need their own OpenAL configuration (read once per process) run AudioPlayerEnvCheck with
# their environment: no usable backend, and the wave-file backend (real time, 0.25 s).
# Built with SONICVOLUME_BUILD_PLAYBACK only (a server-only build has no player).
if (SONICVOLUME_BUILD_PLAYBACK)
  add_executable(SonicVolumeAudioTestAudioPlayer TestAudioPlayer.cxx)
  target_link_libraries(SonicVolumeAudioTestAudioPlayer PRIVATE SonicVolume::Playback GTest::gtest_main)
  gtest_discover_tests(SonicVolumeAudioTestAudioPlayer TEST_PREFIX "Audio." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "ALSOFT_CONF=/dev/null")
  # The live stream (issue 26): its mixer sample by sample, and the streaming mode on the
  # loopback device's sample clock.
  foreach (name IN ITEMS StreamMixer AudioStream)
    add_executable(SonicVolumeAudioTest${name} Test${name}.cxx)
    target_link_libraries(SonicVolumeAudioTest${name} PRIVATE SonicVolume::Playback GTest::gtest_main)
    gtest_discover_tests(SonicVolumeAudioTest${name} TEST_PREFIX "Audio." DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "ALSOFT_CONF=/dev/null")
  endforeach ()
  add_executable(SonicVolumeAudioPlayerEnvCheck AudioPlayerEnvCheck.cxx)
  target_link_libraries(SonicVolumeAudioPlayerEnvCheck PRIVATE SonicVolume::Playback)
  add_test(NAME Audio.PlayerNoDevice COMMAND SonicVolumeAudioPlayerEnvCheck nodevice)
  set_tests_properties(Audio.PlayerNoDevice PROPERTIES
    ENVIRONMENT "ALSOFT_CONF=/dev/null;ALSOFT_DRIVERS=sonicvolume-no-such-backend" TIMEOUT 30)
  set(_sonic_wave_dir "${CMAKE_CURRENT_BINARY_DIR}/wave-backend")
  file(MAKE_DIRECTORY "${_sonic_wave_dir}")
  file(WRITE "${_sonic_wave_dir}/alsoft.conf"
    "[general]\ndrivers=wave\nchannels=stereo\nsample-type=float32\nfrequency=48000\nhrtf=false\n"
    "[wave]\nfile=${_sonic_wave_dir}/out.wav\n")
  add_test(NAME Audio.PlayerWaveBackend
    COMMAND SonicVolumeAudioPlayerEnvCheck wave "${_sonic_wave_dir}/out.wav")
  set_tests_properties(Audio.PlayerWaveBackend PROPERTIES
    ENVIRONMENT "ALSOFT_CONF=${_sonic_wave_dir}/alsoft.conf" TIMEOUT 30)
endif ()
