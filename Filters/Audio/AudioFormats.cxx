// SonicVolume audio: WAV and Standard MIDI File writers, a WAV reader, and atomic file
// replacement. Plain C++17 plus POSIX (mkstemp, fsync, rename); no VTK.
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

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace sonicvolume
{

namespace
{

// ---- byte writing -------------------------------------------------------------------------

void PutU8(std::vector<unsigned char>& out, std::uint32_t v)
{
  out.push_back(static_cast<unsigned char>(v & 0xFFu));
}

void PutU16LE(std::vector<unsigned char>& out, std::uint32_t v)
{
  PutU8(out, v);
  PutU8(out, v >> 8);
}

void PutU32LE(std::vector<unsigned char>& out, std::uint32_t v)
{
  PutU8(out, v);
  PutU8(out, v >> 8);
  PutU8(out, v >> 16);
  PutU8(out, v >> 24);
}

void PutU16BE(std::vector<unsigned char>& out, std::uint32_t v)
{
  PutU8(out, v >> 8);
  PutU8(out, v);
}

void PutU32BE(std::vector<unsigned char>& out, std::uint32_t v)
{
  PutU8(out, v >> 24);
  PutU8(out, v >> 16);
  PutU8(out, v >> 8);
  PutU8(out, v);
}

void PutTag(std::vector<unsigned char>& out, const char tag[4])
{
  for (int i = 0; i < 4; ++i)
  {
    out.push_back(static_cast<unsigned char>(tag[i]));
  }
}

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

std::string ErrnoText(int err)
{
  return std::strerror(err);
}

// The process umask without changing it (umask(2) can only be read by setting it, which
// races with other threads creating files). Linux reports it in /proc/self/status.
mode_t CurrentUmask()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 6, "Umask:") == 0)
    {
      return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8) & 0777);
    }
  }
  return 022;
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

/// Appends a MIDI variable-length quantity (7 bits per byte, most significant first, the high
/// bit set on all but the last byte). Values above 0x0FFFFFFF (four bytes) are not allowed.
bool AppendVlq(std::vector<unsigned char>& out, std::uint32_t value)
{
  if (value > 0x0FFFFFFFu)
  {
    return false;
  }
  unsigned char buf[4];
  int n = 0;
  buf[n++] = static_cast<unsigned char>(value & 0x7Fu);
  while ((value >>= 7) != 0)
  {
    buf[n++] = static_cast<unsigned char>(0x80u | (value & 0x7Fu));
  }
  while (n > 0)
  {
    out.push_back(buf[--n]);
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

// ---- Standard MIDI File -------------------------------------------------------------------

bool WriteMidiFile(const std::string& path, const std::vector<Mode>& modes,
  const MidiFileParameters& params, std::string& error)
{
  const std::string who = "WriteMidiFile('" + path + "'): ";
  if (params.channel < 0 || params.channel > 15)
  {
    error = who + "channel " + std::to_string(params.channel) + " outside 0-15";
    return false;
  }
  if (params.program < 0 || params.program > 127)
  {
    error = who + "program " + std::to_string(params.program) + " outside 0-127";
    return false;
  }
  if (params.ticksPerQuarter < 1 || params.ticksPerQuarter > 0x7FFF)
  {
    // Bit 15 of the division field selects SMPTE timing, so 32767 is the largest value.
    error = who + "ticks per quarter note " + std::to_string(params.ticksPerQuarter) +
      " outside 1-32767";
    return false;
  }
  if (!std::isfinite(params.tempoBpm) || params.tempoBpm <= 0.0)
  {
    error = who + "tempo must be a positive number of beats per minute, got " +
      std::to_string(params.tempoBpm);
    return false;
  }
  const double usPerQuarterExact = 60.0e6 / params.tempoBpm;
  if (usPerQuarterExact < 0.5 || usPerQuarterExact >= 0xFFFFFF + 0.5)
  {
    error = who + "tempo " + std::to_string(params.tempoBpm) +
      " bpm does not fit the 24-bit microseconds-per-quarter field (about 3.58 to 6e7 bpm)";
    return false;
  }
  if (!(params.minVelocity >= 1.0 && params.minVelocity <= 127.0))
  {
    error = who + "minimum velocity " + std::to_string(params.minVelocity) +
      " outside 1-127 (a note-on with velocity 0 is a note-off)";
    return false;
  }
  const auto usPerQuarter = static_cast<std::uint32_t>(std::lround(usPerQuarterExact));
  // Ticks per second from the tempo as written, so a reader converting ticks back with the
  // file's tempo gets the onsets; equals ticksPerQuarter * tempoBpm / 60 whenever 6e7 / bpm
  // is a whole number of microseconds (every common tempo).
  const double ticksPerSecond = params.ticksPerQuarter * 1.0e6 / usPerQuarter;

  struct Note
  {
    std::int64_t on, off;
    int key, velocity;
    std::size_t index; // first mode index, for a deterministic order
  };
  double maxAmplitude = 0.0;
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const Mode& m = modes[i];
    if (m.key == SilentKey)
    {
      continue;
    }
    if (m.key < 0 || m.key > 127)
    {
      error = who + "mode " + std::to_string(i) + " has key " + std::to_string(m.key) +
        " outside 0-127";
      return false;
    }
    if (!std::isfinite(m.onset) || m.onset < 0.0 || !std::isfinite(m.duration) ||
      m.duration < 0.0)
    {
      error = who + "mode " + std::to_string(i) + " has an invalid time (onset " +
        std::to_string(m.onset) + " s, duration " + std::to_string(m.duration) +
        " s): both must be finite and non-negative";
      return false;
    }
    if (!std::isfinite(m.amplitude) || m.amplitude < 0.0)
    {
      error = who + "mode " + std::to_string(i) + " has amplitude " +
        std::to_string(m.amplitude) + ": must be finite and non-negative";
      return false;
    }
    maxAmplitude = std::max(maxAmplitude, m.amplitude);
  }

  // Absolute ticks may exceed one delta's range only through many events; bound them well
  // inside int64 and double precision.
  const double maxTick = 1.0e15;
  std::vector<std::vector<Note>> byKey(128);
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const Mode& m = modes[i];
    if (m.key == SilentKey)
    {
      continue;
    }
    const double onTick = std::round(m.onset * ticksPerSecond);
    const double offTick = std::round((m.onset + m.duration) * ticksPerSecond);
    if (!(offTick <= maxTick))
    {
      error = who + "mode " + std::to_string(i) + " ends too late for a MIDI file (" +
        std::to_string(m.onset + m.duration) + " s)";
      return false;
    }
    Note note;
    note.on = static_cast<std::int64_t>(onTick);
    note.off = std::max(static_cast<std::int64_t>(offTick), note.on + 1); // at least one tick
    // velocity = clamp(round(127 * amplitude / maxAmplitude), minVelocity, 127); with every
    // amplitude 0 the ratio counts as 0, so all notes get the minimum velocity.
    const double ratio = maxAmplitude > 0.0 ? m.amplitude / maxAmplitude : 0.0;
    double v = std::round(127.0 * ratio);
    v = std::min(127.0, std::max(params.minVelocity, v));
    note.velocity = std::min(127, std::max(1, static_cast<int>(std::lround(v))));
    note.key = m.key;
    note.index = i;
    byKey[static_cast<std::size_t>(m.key)].push_back(note);
  }

  // One key sounds at most once at a time: a receiver cannot tell which of two sounding notes
  // of the same key a note-off ends, so an overlapped note is cut where the next one of the
  // same key starts (its note-off then precedes the next note-on at that tick), and notes of
  // the same key starting on the same tick merge into one (the longer end, the louder
  // velocity).
  struct Event
  {
    std::int64_t tick;
    int kind; // 0 = note-off, 1 = note-on: at equal ticks offs come first
    std::size_t index;
    int key, velocity;
  };
  std::vector<Event> events;
  for (auto& notes : byKey)
  {
    if (notes.empty())
    {
      continue;
    }
    std::stable_sort(notes.begin(), notes.end(),
      [](const Note& a, const Note& c) { return a.on < c.on; });
    std::vector<Note> resolved;
    for (const Note& n : notes)
    {
      if (!resolved.empty() && resolved.back().on == n.on)
      {
        Note& prev = resolved.back();
        prev.off = std::max(prev.off, n.off);
        prev.velocity = std::max(prev.velocity, n.velocity);
        continue;
      }
      if (!resolved.empty() && resolved.back().off > n.on)
      {
        resolved.back().off = n.on;
      }
      resolved.push_back(n);
    }
    for (const Note& n : resolved)
    {
      events.push_back(Event{ n.on, 1, n.index, n.key, n.velocity });
      events.push_back(Event{ n.off, 0, n.index, n.key, 64 }); // release velocity 64: default
    }
  }
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& c) {
    if (a.tick != c.tick)
      return a.tick < c.tick;
    if (a.kind != c.kind)
      return a.kind < c.kind;
    if (a.index != c.index)
      return a.index < c.index;
    return a.key < c.key;
  });

  // The track: explicit status bytes on every event (no running status).
  std::vector<unsigned char> track;
  const auto status = [&](unsigned high) { return high | static_cast<unsigned>(params.channel); };
  detail::AppendVlq(track, 0);
  PutU8(track, 0xFF); // tempo meta event
  PutU8(track, 0x51);
  PutU8(track, 0x03);
  PutU8(track, usPerQuarter >> 16);
  PutU8(track, usPerQuarter >> 8);
  PutU8(track, usPerQuarter);
  detail::AppendVlq(track, 0);
  PutU8(track, status(0xC0)); // program change
  PutU8(track, static_cast<std::uint32_t>(params.program));
  std::int64_t last = 0;
  for (const Event& e : events)
  {
    const std::int64_t delta = e.tick - last;
    if (delta > 0x0FFFFFFF || !detail::AppendVlq(track, static_cast<std::uint32_t>(delta)))
    {
      error = who + "a gap of " + std::to_string(delta) + " ticks between events exceeds the " +
        "largest MIDI delta time (0x0FFFFFFF ticks)";
      return false;
    }
    last = e.tick;
    PutU8(track, status(e.kind == 1 ? 0x90 : 0x80));
    PutU8(track, static_cast<std::uint32_t>(e.key));
    PutU8(track, static_cast<std::uint32_t>(e.velocity));
  }
  detail::AppendVlq(track, 0);
  PutU8(track, 0xFF); // end of track
  PutU8(track, 0x2F);
  PutU8(track, 0x00);
  if (track.size() > 0xFFFFFFFFu)
  {
    error = who + "the track exceeds the 4 GiB limit of a MIDI chunk";
    return false;
  }

  std::vector<unsigned char> bytes;
  bytes.reserve(22 + track.size());
  PutTag(bytes, "MThd");
  PutU32BE(bytes, 6);
  PutU16BE(bytes, 0); // format 0
  PutU16BE(bytes, 1); // one track
  PutU16BE(bytes, static_cast<std::uint32_t>(params.ticksPerQuarter));
  PutTag(bytes, "MTrk");
  PutU32BE(bytes, static_cast<std::uint32_t>(track.size()));
  bytes.insert(bytes.end(), track.begin(), track.end());

  std::string writeError;
  if (!WriteFileAtomically(path, bytes, writeError))
  {
    error = who + writeError;
    return false;
  }
  return true;
}

// ---- atomic replacement -------------------------------------------------------------------

namespace
{
// The file a path finally names: symbolic links of the last component followed (relative
// targets against the link's folder), so that replacing the file keeps the links. A dangling
// link names the file it points to (which is then created).
std::string FollowLinks(const std::string& path)
{
  std::string p = path;
  for (int hop = 0; hop < 40; ++hop) // the kernel's own limit on nested links
  {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode))
    {
      return p;
    }
    std::vector<char> buffer(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 2);
    const ssize_t n = ::readlink(p.c_str(), buffer.data(), buffer.size() - 1);
    if (n <= 0)
    {
      return p;
    }
    std::string target(buffer.data(), static_cast<std::size_t>(n));
    const std::size_t slash = p.find_last_of('/');
    if (target[0] != '/' && slash != std::string::npos)
    {
      target = p.substr(0, slash + 1) + target;
    }
    p = target;
  }
  return p;
}
} // namespace

bool WriteFileAtomically(const std::string& requested, const std::vector<unsigned char>& bytes,
  std::string& error)
{
  if (requested.empty())
  {
    error = "empty output path";
    return false;
  }
  if (requested.back() == '/')
  {
    error = "output path '" + requested + "' names a directory, not a file";
    return false;
  }
  // Through a symbolic link: replace the file it points to, not the link.
  const std::string path = FollowLinks(requested);
  const std::size_t slash = path.find_last_of('/');
  const std::string dir =
    slash == std::string::npos ? std::string(".") : (slash == 0 ? std::string("/") : path.substr(0, slash));

  // A short temporary name in the same folder (the rename must not cross file systems): a
  // suffix on the file's own name would make names near the 255-byte limit fail.
  std::string tmp = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) +
    ".sonicvolume-XXXXXX";
  std::vector<char> name(tmp.begin(), tmp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
  {
    const int err = errno;
    error = "cannot create a temporary file in directory '" + dir + "' to write '" + path +
      "': " + ErrnoText(err);
    return false;
  }
  tmp.assign(name.data());
  const auto fail = [&](const std::string& what, int err, bool open) {
    if (open)
    {
      ::close(fd);
    }
    ::unlink(tmp.c_str());
    error = what + ": " + ErrnoText(err) + " (nothing written; '" + path + "' left as it was)";
    return false;
  };

  // mkstemp creates the file 0600; give it the mode an ordinary new file would get (0666 less
  // the umask), or keep the mode of the file it replaces.
  mode_t mode = 0666 & ~CurrentUmask();
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
  {
    mode = st.st_mode & 07777;
  }
  if (::fchmod(fd, mode) != 0)
  {
    return fail("cannot set the mode of temporary file '" + tmp + "'", errno, true);
  }

  const unsigned char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0)
  {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      return fail("cannot write temporary file '" + tmp + "'", errno, true);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0)
  {
    return fail("cannot flush temporary file '" + tmp + "' to disk", errno, true);
  }
  if (::close(fd) != 0)
  {
    return fail("cannot close temporary file '" + tmp + "'", errno, false);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0)
  {
    return fail("cannot rename temporary file '" + tmp + "' to '" + path + "'", errno, false);
  }
  // Make the rename itself durable; failure here does not undo a completed replacement.
  const int dirFd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dirFd >= 0)
  {
    ::fsync(dirFd);
    ::close(dirFd);
  }
  return true;
}

} // namespace sonicvolume
