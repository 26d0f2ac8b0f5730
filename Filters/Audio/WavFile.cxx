// SonicVolume audio: the WAV writer and reader (WriteWav, ReadWav in AudioFormats.h). Plain
// C++17; the file is replaced through WriteFileAtomically (AtomicFile.cxx). No VTK.
//
// Every multi-byte field is written byte by byte in the byte order its format prescribes
// (WAV: little-endian, SMF: big-endian); no struct is ever dumped to disk, so the output does
// not depend on the host's endianness, padding or float layout beyond IEEE-754 binary32.
//
// WAV layout written (RIFF/WAVE, plain WAVEFORMAT tags, any channel count, interleaved):
//   PCM16:   "RIFF" size "WAVE" | "fmt " 16: tag 1, channels, rate, byte rate, block align,
//            16 bits | "data" size samples
//   Float32: "RIFF" size "WAVE" | "fmt " 18: tag 3 (IEEE float), ..., 32 bits, cbSize 0 |
//            "fact" 4: frames per channel | "data" size samples
//   (the RIFF/WAVE specification asks non-PCM formats for the cbSize field and a fact chunk).
// PCM16 quantisation: s = clamp(round(x * 32767), -32768, 32767), round half away from zero.
//   So [-1, 1] maps symmetrically onto [-32767, 32767]; -32768 is only reached by x below
//   -1 - 0.5/32767. ReadWav inverts with x = s / 32767, so a write/read round trip of a value
//   in [-1, 1] is off by at most 0.5/32767 (half a step).
// Non-finite samples are rejected (the error names the channel and sample index): the
// synthesiser guarantees finite output, so a NaN or Inf means a bug upstream, and writing
// silence in its place would hide it.
#include "AudioFormats.h"
#include "AudioFormatsBytes.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

namespace sonicvolume
{

namespace
{

using audio_bytes::PutTag;
using audio_bytes::PutU16LE;
using audio_bytes::PutU32LE;
using audio_bytes::PutU8;

// ---- byte reading -------------------------------------------------------------------------

std::uint32_t GetU16LE(const unsigned char* p)
{
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8);
}

std::uint32_t GetU32LE(const unsigned char* p)
{
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
    (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

// A four-character code as text, non-printable bytes escaped, for error messages.
std::string TagText(const unsigned char* p)
{
  std::string s;
  for (int i = 0; i < 4; ++i)
  {
    const unsigned char c = p[i];
    if (c >= 0x20 && c < 0x7F)
    {
      s += static_cast<char>(c);
    }
    else
    {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02X", static_cast<unsigned>(c));
      s += buf;
    }
  }
  return s;
}

bool ReadWholeFile(const std::string& path, std::vector<unsigned char>& bytes, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open '" + path + "' for reading: " + std::strerror(errno);
    return false;
  }
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad())
  {
    error = "error while reading '" + path + "'";
    return false;
  }
  return true;
}

} // namespace

// ---- internals exposed for tests (not in the header) ---------------------------------------

namespace detail
{

/// Checks a WAV's sizes against the format's 32-bit and 16-bit fields. Exposed so that the
/// 4 GiB limit can be tested without allocating 4 GiB.
bool CheckWavLimits(std::uint64_t frames, std::uint64_t channels, std::int64_t sampleRate,
  WavEncoding encoding, std::string& error)
{
  const std::uint64_t bytesPerSample = encoding == WavEncoding::PCM16 ? 2 : 4;
  if (channels < 1)
  {
    error = "no channels";
    return false;
  }
  if (sampleRate <= 0)
  {
    error = "non-positive sample rate " + std::to_string(sampleRate);
    return false;
  }
  if (channels * bytesPerSample > 0xFFFFu)
  {
    error = std::to_string(channels) + " channels do not fit the 16-bit block-align field of a WAV";
    return false;
  }
  const std::uint64_t blockAlign = channels * bytesPerSample;
  if (static_cast<std::uint64_t>(sampleRate) * blockAlign > 0xFFFFFFFFu)
  {
    error = "sample rate " + std::to_string(sampleRate) + " with " + std::to_string(channels) +
      " channels overflows the 32-bit byte-rate field of a WAV";
    return false;
  }
  const std::uint64_t limit = 0xFFFFFFFFu;
  // RIFF size = "WAVE" + fmt chunk + (fact chunk) + data chunk header + data (+ pad byte).
  const std::uint64_t header =
    4 + (8 + (encoding == WavEncoding::PCM16 ? 16 : 18)) + (encoding == WavEncoding::PCM16 ? 0 : 12) + 8;
  if (frames > (limit - header) / blockAlign)
  {
    error = std::to_string(frames) + " frames of " + std::to_string(channels) +
      " channels exceed the 4 GiB size limit of a RIFF/WAV file";
    return false;
  }
  return true;
}

} // namespace detail

// ---- WAV ----------------------------------------------------------------------------------

bool WriteWav(const std::string& path, const std::vector<std::vector<float>>& channels,
  int sampleRate, WavEncoding encoding, std::string& error)
{
  const std::string who = "WriteWav('" + path + "'): ";
  if (encoding != WavEncoding::PCM16 && encoding != WavEncoding::Float32)
  {
    error = who + "unknown encoding " + std::to_string(static_cast<int>(encoding));
    return false;
  }
  if (channels.empty())
  {
    error = who + "no channels";
    return false;
  }
  const std::size_t frames = channels[0].size();
  for (std::size_t c = 1; c < channels.size(); ++c)
  {
    if (channels[c].size() != frames)
    {
      error = who + "channels have unequal lengths (channel 0 has " + std::to_string(frames) +
        " samples, channel " + std::to_string(c) + " has " + std::to_string(channels[c].size()) +
        ")";
      return false;
    }
  }
  std::string limitError;
  if (!detail::CheckWavLimits(frames, channels.size(), sampleRate, encoding, limitError))
  {
    error = who + limitError;
    return false;
  }
  for (std::size_t c = 0; c < channels.size(); ++c)
  {
    for (std::size_t n = 0; n < frames; ++n)
    {
      if (!std::isfinite(channels[c][n]))
      {
        error = who + "non-finite sample (" + std::to_string(channels[c][n]) + ") in channel " +
          std::to_string(c) + " at index " + std::to_string(n) +
          "; the synthesiser should only produce finite samples";
        return false;
      }
    }
  }

  const bool pcm = encoding == WavEncoding::PCM16;
  const std::uint32_t numChannels = static_cast<std::uint32_t>(channels.size());
  const std::uint32_t bytesPerSample = pcm ? 2 : 4;
  const std::uint32_t blockAlign = numChannels * bytesPerSample;
  const std::uint32_t byteRate = static_cast<std::uint32_t>(sampleRate) * blockAlign;
  const std::uint64_t dataSize = static_cast<std::uint64_t>(frames) * blockAlign;
  const std::uint32_t fmtSize = pcm ? 16 : 18;
  const std::uint64_t pad = dataSize & 1u; // always 0 for 2- and 4-byte samples; kept general
  const std::uint64_t riffSize = 4 + (8 + fmtSize) + (pcm ? 0 : 12) + 8 + dataSize + pad;

  std::vector<unsigned char> bytes;
  bytes.reserve(static_cast<std::size_t>(riffSize + 8));
  PutTag(bytes, "RIFF");
  PutU32LE(bytes, static_cast<std::uint32_t>(riffSize));
  PutTag(bytes, "WAVE");

  PutTag(bytes, "fmt ");
  PutU32LE(bytes, fmtSize);
  PutU16LE(bytes, pcm ? 1 : 3); // WAVE_FORMAT_PCM or WAVE_FORMAT_IEEE_FLOAT
  PutU16LE(bytes, numChannels);
  PutU32LE(bytes, static_cast<std::uint32_t>(sampleRate));
  PutU32LE(bytes, byteRate);
  PutU16LE(bytes, blockAlign);
  PutU16LE(bytes, bytesPerSample * 8);
  if (!pcm)
  {
    PutU16LE(bytes, 0); // cbSize: no extension

    PutTag(bytes, "fact");
    PutU32LE(bytes, 4);
    PutU32LE(bytes, static_cast<std::uint32_t>(frames)); // sample frames per channel
  }

  PutTag(bytes, "data");
  PutU32LE(bytes, static_cast<std::uint32_t>(dataSize));
  for (std::size_t n = 0; n < frames; ++n)
  {
    for (std::size_t c = 0; c < channels.size(); ++c)
    {
      const float x = channels[c][n];
      if (pcm)
      {
        double s = std::round(static_cast<double>(x) * 32767.0);
        s = std::min(32767.0, std::max(-32768.0, s));
        const auto v = static_cast<std::int16_t>(s);
        PutU16LE(bytes, static_cast<std::uint16_t>(v)); // two's complement bit pattern
      }
      else
      {
        static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559,
          "WAV float samples are IEEE-754 binary32");
        std::uint32_t bits;
        std::memcpy(&bits, &x, 4);
        PutU32LE(bytes, bits);
      }
    }
  }
  if (pad)
  {
    PutU8(bytes, 0);
  }

  std::string writeError;
  if (!WriteFileAtomically(path, bytes, writeError))
  {
    error = who + writeError;
    return false;
  }
  return true;
}

bool ReadWav(const std::string& path, std::vector<std::vector<float>>& channels, int& sampleRate,
  WavEncoding& encoding, std::string& error)
{
  const std::string who = "ReadWav('" + path + "'): ";
  std::vector<unsigned char> bytes;
  std::string readError;
  if (!ReadWholeFile(path, bytes, readError))
  {
    error = who + readError;
    return false;
  }
  const std::size_t fileSize = bytes.size();
  if (fileSize < 12)
  {
    error = who + "file too short for a RIFF/WAVE header (" + std::to_string(fileSize) +
      " bytes, need at least 12): truncated or not a WAV file";
    return false;
  }
  const unsigned char* b = bytes.data();
  if (std::memcmp(b, "RIFF", 4) != 0)
  {
    error = who + "not a RIFF file (magic '" + TagText(b) + "', expected 'RIFF')";
    return false;
  }
  if (std::memcmp(b + 8, "WAVE", 4) != 0)
  {
    error = who + "RIFF file of form '" + TagText(b + 8) + "', not 'WAVE'";
    return false;
  }
  const std::uint64_t riffEnd = 8 + static_cast<std::uint64_t>(GetU32LE(b + 4));
  if (riffEnd > fileSize)
  {
    error = who + "truncated file: the RIFF header declares " + std::to_string(riffEnd) +
      " bytes but the file has " + std::to_string(fileSize);
    return false;
  }
  if (riffEnd < 12)
  {
    error = who + "the RIFF header declares " + std::to_string(riffEnd) +
      " bytes, less than its own 12-byte header: corrupt file";
    return false;
  }
  const std::size_t end = static_cast<std::size_t>(riffEnd); // bytes after the RIFF are ignored

  bool haveFmt = false;
  bool haveData = false;
  std::uint32_t formatTag = 0, numChannels = 0, rate = 0, byteRate = 0, blockAlign = 0, bits = 0;
  std::size_t dataOffset = 0, dataSize = 0;
  std::size_t pos = 12;
  while (end - pos >= 8)
  {
    const unsigned char* chunk = b + pos;
    const std::uint64_t size = GetU32LE(chunk + 4);
    const std::size_t body = pos + 8;
    if (size > end - body)
    {
      error = who + "chunk '" + TagText(chunk) + "' at offset " + std::to_string(pos) +
        " declares " + std::to_string(size) + " bytes but only " + std::to_string(end - body) +
        " remain: truncated or corrupt file";
      return false;
    }
    if (std::memcmp(chunk, "fmt ", 4) == 0)
    {
      if (haveFmt)
      {
        error = who + "more than one 'fmt ' chunk";
        return false;
      }
      if (size < 16)
      {
        error = who + "'fmt ' chunk of " + std::to_string(size) + " bytes, need at least 16";
        return false;
      }
      const unsigned char* f = b + body;
      formatTag = GetU16LE(f);
      numChannels = GetU16LE(f + 2);
      rate = GetU32LE(f + 4);
      byteRate = GetU32LE(f + 8);
      blockAlign = GetU16LE(f + 12);
      bits = GetU16LE(f + 14);
      if (formatTag == 0xFFFEu) // WAVE_FORMAT_EXTENSIBLE: the real tag leads the sub-format GUID
      {
        static const unsigned char guidTail[14] = { 0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80,
          0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71 };
        if (size < 40 || GetU16LE(f + 16) < 22 || std::memcmp(f + 26, guidTail, 14) != 0)
        {
          error = who + "WAVE_FORMAT_EXTENSIBLE 'fmt ' chunk without a standard sub-format";
          return false;
        }
        formatTag = GetU16LE(f + 24);
      }
      haveFmt = true;
    }
    else if (std::memcmp(chunk, "data", 4) == 0)
    {
      if (haveData)
      {
        error = who + "more than one 'data' chunk";
        return false;
      }
      dataOffset = body;
      dataSize = static_cast<std::size_t>(size);
      haveData = true;
    }
    // Any other chunk (fact, LIST, cue, ...) is skipped. Chunks are padded to even sizes.
    pos = body + static_cast<std::size_t>(size);
    if ((size & 1u) != 0 && pos < end)
    {
      ++pos;
    }
  }
  if (!haveFmt)
  {
    error = who + "no 'fmt ' chunk";
    return false;
  }
  if (!haveData)
  {
    error = who + "no 'data' chunk";
    return false;
  }
  WavEncoding enc;
  if (formatTag == 1 && bits == 16)
  {
    enc = WavEncoding::PCM16;
  }
  else if (formatTag == 3 && bits == 32)
  {
    enc = WavEncoding::Float32;
  }
  else
  {
    error = who + "unsupported sample format (format tag " + std::to_string(formatTag) + ", " +
      std::to_string(bits) + " bits); ReadWav reads 16-bit PCM and 32-bit IEEE float";
    return false;
  }
  if (numChannels < 1)
  {
    error = who + "the 'fmt ' chunk declares 0 channels";
    return false;
  }
  if (rate < 1 || rate > static_cast<std::uint32_t>(std::numeric_limits<int>::max()))
  {
    error = who + "invalid sample rate " + std::to_string(rate);
    return false;
  }
  const std::uint32_t bytesPerSample = bits / 8;
  if (blockAlign != numChannels * bytesPerSample)
  {
    error = who + "corrupt 'fmt ' chunk: block align " + std::to_string(blockAlign) +
      " for " + std::to_string(numChannels) + " channels of " + std::to_string(bits) + " bits";
    return false;
  }
  if (static_cast<std::uint64_t>(byteRate) != static_cast<std::uint64_t>(rate) * blockAlign)
  {
    error = who + "corrupt 'fmt ' chunk: byte rate " + std::to_string(byteRate) +
      " is not sample rate x block align (" + std::to_string(rate) + " x " +
      std::to_string(blockAlign) + ")";
    return false;
  }
  if (dataSize % blockAlign != 0)
  {
    error = who + "'data' chunk of " + std::to_string(dataSize) +
      " bytes is not a whole number of " + std::to_string(blockAlign) + "-byte frames";
    return false;
  }

  const std::size_t frames = dataSize / blockAlign;
  std::vector<std::vector<float>> out(numChannels, std::vector<float>(frames));
  const unsigned char* d = b + dataOffset;
  for (std::size_t n = 0; n < frames; ++n)
  {
    for (std::uint32_t c = 0; c < numChannels; ++c)
    {
      if (enc == WavEncoding::PCM16)
      {
        const auto s = static_cast<std::int16_t>(static_cast<std::uint16_t>(GetU16LE(d)));
        out[c][n] = static_cast<float>(s / 32767.0);
        d += 2;
      }
      else
      {
        const std::uint32_t u = GetU32LE(d);
        float x;
        std::memcpy(&x, &u, 4);
        out[c][n] = x;
        d += 4;
      }
    }
  }
  channels.swap(out);
  sampleRate = static_cast<int>(rate);
  encoding = enc;
  return true;
}

} // namespace sonicvolume
