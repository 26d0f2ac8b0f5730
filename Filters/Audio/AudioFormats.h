// SonicVolume audio: file formats for the sonification. Plain C++17, no VTK.
//  - WAV (RIFF): 16-bit PCM or 32-bit IEEE float, any channel count, interleaved.
//  - Standard MIDI File (format 0): the mode sequence as note on/off events.
// Files are written atomically: to a temporary file in the same folder, then renamed, so a
// reader never sees a half-written file and a failed write leaves the old file in place.
#ifndef SonicVolume_AudioFormats_h
#define SonicVolume_AudioFormats_h

#include "ModalSynth.h"

#include <string>
#include <vector>

namespace sonicvolume
{

enum class WavEncoding
{
  PCM16 = 0,
  Float32 = 1
};

/// channels[c][n]: sample n of channel c; all channels the same length. PCM16 rounds and
/// clamps to [-32768, 32767]. Returns false with a message (unwritable path, no channels,
/// unequal lengths, non-positive rate, more than 4 GiB of data).
bool WriteWav(const std::string& path, const std::vector<std::vector<float>>& channels,
  int sampleRate, WavEncoding encoding, std::string& error);

/// Reads a WAV file written by WriteWav (PCM16 or float32) back, for tests and tools.
bool ReadWav(const std::string& path, std::vector<std::vector<float>>& channels, int& sampleRate,
  WavEncoding& encoding, std::string& error);

struct MidiFileParameters
{
  int ticksPerQuarter = 960;
  double tempoBpm = 120.0;   // with onsets in seconds, the tempo only sets the tick length
  int channel = 0;           // 0-15
  int program = 0;           // General MIDI program (0 = acoustic grand piano)
  double minVelocity = 1.0;  // velocity = clamp(round(127 * amplitude / maxAmplitude), min, 127)
};

/// Writes the modes as a format-0 Standard MIDI File: a tempo event, a program change, and
/// one note-on/note-off pair per sounding mode (silent modes are skipped), timed from onset
/// and duration. Returns false with a message on failure.
bool WriteMidiFile(const std::string& path, const std::vector<Mode>& modes,
  const MidiFileParameters& params, std::string& error);

/// Writes `bytes` to `path` atomically (temp file + rename). Shared by the writers.
bool WriteFileAtomically(const std::string& path, const std::vector<unsigned char>& bytes,
  std::string& error);

} // namespace sonicvolume

#endif
