// SonicVolume audio: the byte writers shared by the WAV writer (WavFile.cxx) and the Standard
// MIDI File writer (MidiFileWriter.cxx). Private to Filters/Audio; not installed, not for
// callers (they include AudioFormats.h).
//
// Every multi-byte field is written byte by byte in the byte order its format prescribes
// (WAV: little-endian, SMF: big-endian); no struct is ever dumped to disk, so the output does
// not depend on the host's endianness, padding or float layout beyond IEEE-754 binary32.
#ifndef SonicVolume_AudioFormatsBytes_h
#define SonicVolume_AudioFormatsBytes_h

#include <cstdint>
#include <vector>

namespace sonicvolume
{
namespace audio_bytes
{

// ---- byte writing -------------------------------------------------------------------------

inline void PutU8(std::vector<unsigned char>& out, std::uint32_t v)
{
  out.push_back(static_cast<unsigned char>(v & 0xFFu));
}

inline void PutU16LE(std::vector<unsigned char>& out, std::uint32_t v)
{
  PutU8(out, v);
  PutU8(out, v >> 8);
}

inline void PutU32LE(std::vector<unsigned char>& out, std::uint32_t v)
{
  PutU8(out, v);
  PutU8(out, v >> 8);
  PutU8(out, v >> 16);
  PutU8(out, v >> 24);
}

inline void PutU16BE(std::vector<unsigned char>& out, std::uint32_t v)
{
  PutU8(out, v >> 8);
  PutU8(out, v);
}

inline void PutU32BE(std::vector<unsigned char>& out, std::uint32_t v)
{
  PutU8(out, v >> 24);
  PutU8(out, v >> 16);
  PutU8(out, v >> 8);
  PutU8(out, v);
}

inline void PutTag(std::vector<unsigned char>& out, const char tag[4])
{
  for (int i = 0; i < 4; ++i)
  {
    out.push_back(static_cast<unsigned char>(tag[i]));
  }
}

} // namespace audio_bytes
} // namespace sonicvolume

#endif
