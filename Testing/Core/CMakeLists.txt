# Core tests: GoogleTest against the plain C++ core, no VTK. One executable per test file,
# so each part of the core is tested (and can be built) alone.
foreach (name IN ITEMS ScaleMapping BulkMapping RayMarch ModalSynth AudioFormats NotePattern
    RayScan)
  add_executable(SonicVolumeCoreTest${name} Test${name}.cxx)
  target_link_libraries(SonicVolumeCoreTest${name} PRIVATE SonicVolume::Core GTest::gtest_main)
  gtest_discover_tests(SonicVolumeCoreTest${name} TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
endforeach ()

# The layering rule: Filters/Core must not include VTK. Core is compiled without any VTK
# include path, and this test also fails if a VTK header name appears in an #include there.
add_test(NAME Core.NoVTKIncludes
  COMMAND "${CMAKE_COMMAND}" -DCORE_DIR=${PROJECT_SOURCE_DIR}/Filters/Core
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckNoVTKIncludes.cmake")

# Exported files read back by independent tools: the helper writes known WAV and MIDI files
# with SonicVolume::Core, the script checks them with soxi, ffprobe, sox and mido (installed
# by setup.sh; a missing tool fails the test rather than skipping it).
add_executable(SonicVolumeWriteSampleFiles WriteSampleFiles.cxx)
target_link_libraries(SonicVolumeWriteSampleFiles PRIVATE SonicVolume::Core)
add_test(NAME Core.ExportedFilesReadBack
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_exported_files.py"
          "$<TARGET_FILE:SonicVolumeWriteSampleFiles>" "${CMAKE_CURRENT_BINARY_DIR}/exported-files")
set_tests_properties(Core.ExportedFilesReadBack PROPERTIES TIMEOUT 120)

# Spatialisation (Hrtf, Binaural): the KEMAR file that libmysofa1 ships is the real-HRTF
# fixture; the click metric's spectra use FFTW directly.
add_executable(SonicVolumeCoreTestBinaural TestBinaural.cxx)
target_link_libraries(SonicVolumeCoreTestBinaural PRIVATE
  SonicVolume::Core PkgConfig::SONIC_FFTW3 GTest::gtest_main)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/binaural-tmp")
target_compile_definitions(SonicVolumeCoreTestBinaural PRIVATE
  SONIC_DEFAULT_SOFA="/usr/share/libmysofa/default.sofa"
  SONIC_HANG_SOFA="${PROJECT_SOURCE_DIR}/Testing/Fuzz/reproducers/sofa-libmysofa-hang.sofa"
  SONIC_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/binaural-tmp")
gtest_discover_tests(SonicVolumeCoreTestBinaural TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)

# Superconductor case study (issue 6): lattice models, TDGL, detection, continuous pitch.
foreach (name IN ITEMS VortexLattice VortexDetection ContinuousPitch SymmetryProbe)
  add_executable(SonicVolumeCoreTest${name} Test${name}.cxx)
  target_link_libraries(SonicVolumeCoreTest${name} PRIVATE SonicVolume::Core GTest::gtest_main)
  gtest_discover_tests(SonicVolumeCoreTest${name} TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
endforeach ()

# Playback (AudioPlayer, OpenAL Soft): the loopback device renders into memory. Tests that
# need their own OpenAL configuration (read once per process) run AudioPlayerEnvCheck with
# their environment: no usable backend, and the wave-file backend (real time, 0.25 s).
add_executable(SonicVolumeCoreTestAudioPlayer TestAudioPlayer.cxx)
target_link_libraries(SonicVolumeCoreTestAudioPlayer PRIVATE SonicVolume::Playback GTest::gtest_main)
gtest_discover_tests(SonicVolumeCoreTestAudioPlayer TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "ALSOFT_CONF=/dev/null")
add_executable(SonicVolumeAudioPlayerEnvCheck AudioPlayerEnvCheck.cxx)
target_link_libraries(SonicVolumeAudioPlayerEnvCheck PRIVATE SonicVolume::Playback)
add_test(NAME Core.PlayerNoDevice COMMAND SonicVolumeAudioPlayerEnvCheck nodevice)
set_tests_properties(Core.PlayerNoDevice PROPERTIES
  ENVIRONMENT "ALSOFT_CONF=/dev/null;ALSOFT_DRIVERS=sonicvolume-no-such-backend" TIMEOUT 30)
set(_sonic_wave_dir "${CMAKE_CURRENT_BINARY_DIR}/wave-backend")
file(MAKE_DIRECTORY "${_sonic_wave_dir}")
file(WRITE "${_sonic_wave_dir}/alsoft.conf"
  "[general]\ndrivers=wave\nchannels=stereo\nsample-type=float32\nfrequency=48000\nhrtf=false\n"
  "[wave]\nfile=${_sonic_wave_dir}/out.wav\n")
add_test(NAME Core.PlayerWaveBackend
  COMMAND SonicVolumeAudioPlayerEnvCheck wave "${_sonic_wave_dir}/out.wav")
set_tests_properties(Core.PlayerWaveBackend PROPERTIES
  ENVIRONMENT "ALSOFT_CONF=${_sonic_wave_dir}/alsoft.conf" TIMEOUT 30)
