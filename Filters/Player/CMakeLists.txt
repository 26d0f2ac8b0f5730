# The VTK module SonicVolume::Player: the client-side player of audio tables
# (vtkSonicAudioPlayer, the AudioPlayer proxy of XML/SonicPlayback.xml) over OpenAL Soft
# (SonicVolume::Playback). Built only with SONICVOLUME_BUILD_PLAYBACK: it is the one part of
# the plugin that needs an audio device library, and it runs where the listener is (the client),
# so a server-only build leaves it out and SonicVolume::Filters links no OpenAL.
vtk_module_add_module(SonicVolume::Player
  CLASSES vtkSonicAudioPlayer
  SOURCES vtkSonicAudioPlayerStream.cxx
  PRIVATE_HEADERS vtkSonicAudioPlayerInternals.h)

# Private, as in SonicVolume::Filters: the plain libraries' headers stay out of the module's
# interface. The core synthesises PlayNotes' keys and the stream's chords and notes; the audio
# library writes the test capture ($SONICVOLUME_AUDIO_CAPTURE) as a WAV file.
vtk_module_link(SonicVolume::Player PRIVATE SonicVolume::Core SonicVolume::Audio SonicVolume::Playback)
