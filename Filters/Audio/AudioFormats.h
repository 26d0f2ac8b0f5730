// SonicVolume audio: file formats for the sonification. Plain C++17, no VTK.
//  - Audio files through libsndfile: WAV (16-bit PCM or 32-bit IEEE float; more than two
//    channels in WAVE_FORMAT_EXTENSIBLE with channel mask 0, "no speaker positions", so a
//    player does not send rays to surround speakers), FLAC (16-bit, lossless), Ogg Vorbis
//    (lossy, float input).
//  - Standard MIDI File: the mode sequence as note on/off events, format 0 (one ray) or
//    format 1 (one track per ray).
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

enum class AudioContainer
{
  Wav = 0,
  Flac = 1,
  OggVorbis = 2
};

/// The container a file name's extension names (.wav; .flac; .ogg or .oga, any case).
/// False when the extension is none of these.
bool AudioContainerFromPath(const std::string& path, AudioContainer& container);

struct AudioFileSettings
{
  AudioContainer container = AudioContainer::Wav;
  /// WAV: PCM16 or Float32. FLAC holds integers only: PCM16 (Float32 is an error, not a silent
  /// conversion). Ogg Vorbis codes floats lossily whatever this says.
  WavEncoding encoding = WavEncoding::PCM16;
  /// Ogg Vorbis quality, 0 (smallest) to 1 (best), libsndfile's VBR encoding quality.
  double vorbisQuality = 0.9;
};

/// channels[c][n]: sample n of channel c; all channels the same length. PCM16 rounds and
/// clamps to [-32768, 32767] (s = clamp(round(x * 32767)), half away from zero). The file is
/// encoded in memory by libsndfile, then replaced atomically (WriteFileAtomically). Returns
/// false with a message (unwritable path, no channels, unequal lengths, non-finite samples,
/// a rate or channel count the format cannot hold, more than 4 GiB of WAV data).
bool WriteAudioFile(const std::string& path, const std::vector<std::vector<float>>& channels,
  int sampleRate, const AudioFileSettings& settings, std::string& error);

/// WriteAudioFile with the WAV container.
bool WriteWav(const std::string& path, const std::vector<std::vector<float>>& channels,
  int sampleRate, WavEncoding encoding, std::string& error);

/// What ReadAudioFile found besides the samples.
struct AudioFileInfo
{
  AudioContainer container = AudioContainer::Wav;
  /// PCM16 for 16-bit integer files, Float32 for float and Vorbis files.
  WavEncoding encoding = WavEncoding::PCM16;
  /// WAVE_FORMAT_EXTENSIBLE's channel mask (WAV only; -1 for a plain header or another container).
  long channelMask = -1;
};

/// Reads a WAV, FLAC or Ogg Vorbis file through libsndfile: 16-bit integer samples as
/// s / 32767 (the inverse of the writer's quantisation), float samples as they are. Other
/// sample formats (8-, 24-, 32-bit integer, double, A-law...) are refused with a message.
/// On failure the outputs are untouched.
bool ReadAudioFile(const std::string& path, std::vector<std::vector<float>>& channels,
  int& sampleRate, AudioFileInfo& info, std::string& error);

/// ReadAudioFile restricted to WAV files, for tests and tools.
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

/// Writes one track per ray: with one ray the format-0 file of WriteMidiFile, with more a
/// format-1 file whose first track holds the tempo (a conductor track) and whose track r + 1
/// holds ray r's notes on MIDI channel (params.channel + r) mod 16 (percussion channel 9
/// skipped), each with its program change and a track name "Ray r". Velocities are relative
/// to the loudest mode of all rays, so rays keep their relative loudness.
bool WriteMidiFileTracks(const std::string& path, const std::vector<std::vector<Mode>>& rays,
  const MidiFileParameters& params, std::string& error);

/// Writes `bytes` to `path` atomically (temp file + rename). Shared by the writers.
bool WriteFileAtomically(const std::string& path, const std::vector<unsigned char>& bytes,
  std::string& error);

} // namespace sonicvolume

#endif
