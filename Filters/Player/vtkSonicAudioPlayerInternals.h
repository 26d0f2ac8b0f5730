// Private to vtkSonicAudioPlayer (vtkSonicAudioPlayer.cxx: the table player and the note
// previews; vtkSonicAudioPlayerStream.cxx: the live stream). Not installed.
#ifndef vtkSonicAudioPlayerInternals_h
#define vtkSonicAudioPlayerInternals_h

#include "vtkSonicAudioPlayer.h"

#include "AudioPlayer.h"

#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <cstdint>
#include <string>
#include <vector>

struct vtkSonicAudioPlayer::Internals
{
  sonicvolume::AudioPlayer Player;
  vtkSmartPointer<vtkTable> Table; // what is loaded into the player
  vtkMTimeType TableTime = 0;
  double Rate = 0.0; // of the loaded audio (the loopback device's rate)
  sonicvolume::StreamSettings StreamStarted; // what the running stream was started with
  std::int64_t StrikeNotBefore = 0;           // of the note struck last
};

/// The channels of an audio table as Play reads them: Left and Right, else Mono (both
/// channels), else the first numeric column besides Time; `rate` from field data SampleRate
/// (48000 when it has none: `hasRate` false). False with a message when there is no column.
bool SonicAudioColumns(vtkTable* table, std::vector<float>& left, std::vector<float>& right,
  double& rate, std::string& channels, bool& hasRate, std::string& error);

#endif
