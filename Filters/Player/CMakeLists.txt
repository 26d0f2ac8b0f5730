# The VTK module SonicVolume::Player: the client-side player of audio tables
# (vtkSonicAudioPlayer, the AudioPlayer proxy of XML/SonicPlayback.xml) over OpenAL Soft
# (SonicVolume::Playback). Built only with SONICVOLUME_BUILD_PLAYBACK: it is the one part of
# the plugin that needs an audio device library, and it runs where the listener is (the client),
# so a server-only build leaves it out and SonicVolume::Filters links no OpenAL.
vtk_module_add_module(SonicVolume::Player
  CLASSES vtkSonicAudioPlayer)

# Private, as in SonicVolume::Filters: the plain libraries' headers stay out of the module's
# interface. The core synthesises PlayNotes' keys.
vtk_module_link(SonicVolume::Player PRIVATE SonicVolume::Core SonicVolume::Playback)
