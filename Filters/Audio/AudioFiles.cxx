// SonicVolume audio: audio files through libsndfile (WriteAudioFile, ReadAudioFile and the
// WAV shorthands in AudioFormats.h). Plain C++17; no VTK.
//
// Writing: the file is encoded by libsndfile into memory (its virtual I/O), then replaced
// through WriteFileAtomically (AtomicFile.cxx): a reader never sees a half-written file, a
// failed write leaves the old one in place, links and modes are kept as for the MIDI writer.
//
// WAV layouts (libsndfile's):
//   1-2 channels, PCM16: "RIFF" size "WAVE" | "fmt " 16: tag 1 ... | "data": the plain
//     header, byte for byte what SonicVolume's own writer wrote before libsndfile.
//   1-2 channels, Float32: "fmt " 16: tag 3 | "fact" | "PAD " (room libsndfile keeps for
//     a PEAK chunk, which is turned off) | "data".
//   3+ channels: WAVE_FORMAT_EXTENSIBLE ("fmt " 40, sub-format GUID PCM or IEEE float).
//     libsndfile writes Microsoft's default speaker masks for 4, 6 and 8 channels (quad,
//     5.1, 7.1) and offers no command for "no speakers" (its SFC_WAVEX_SET_AMBISONIC writes
//     mask 0 but changes the sub-format to Ambisonic B-format, which players decode as a
//     sound field). Rays are not speakers, so after libsndfile has encoded the file the
//     32-bit dwChannelMask field is set to 0 in the memory image, before anything reaches
//     the disk (PatchWavexChannelMask checks the layout it patches).
// PCM16 quantisation is done here, not by libsndfile (whose float-to-short conversion rounds
//   half to even and does not clamp unless asked): s = clamp(round(x * 32767), -32768,
//   32767), half away from zero; read back as x = s / 32767, within half a step of the input.
// Non-finite samples are rejected (the error names the channel and sample index): the
// synthesiser guarantees finite output, so a NaN or Inf means a bug upstream.
#include "AudioFormats.h"

#include <sndfile.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace sonicvolume
{

namespace
{

// ---- libsndfile virtual I/O over a growing byte vector -------------------------------------

struct MemoryFile
{
  std::vector<unsigned char> bytes;
  sf_count_t pos = 0;
};

sf_count_t MemLength(void* user)
{
  return static_cast<sf_count_t>(static_cast<MemoryFile*>(user)->bytes.size());
}

sf_count_t MemSeek(sf_count_t offset, int whence, void* user)
{
  auto* f = static_cast<MemoryFile*>(user);
  const sf_count_t base = whence == SEEK_CUR ? f->pos
    : whence == SEEK_END                     ? static_cast<sf_count_t>(f->bytes.size())
                                             : 0;
  if (base + offset < 0)
  {
    return -1;
  }
  f->pos = base + offset;
  return f->pos;
}

sf_count_t MemRead(void* out, sf_count_t count, void* user)
{
  auto* f = static_cast<MemoryFile*>(user);
  const sf_count_t size = static_cast<sf_count_t>(f->bytes.size());
  const sf_count_t n = std::max<sf_count_t>(0, std::min(count, size - f->pos));
  if (n > 0)
  {
    std::memcpy(out, f->bytes.data() + f->pos, static_cast<std::size_t>(n));
  }
  f->pos += n;
  return n;
}

sf_count_t MemWrite(const void* in, sf_count_t count, void* user)
{
  auto* f = static_cast<MemoryFile*>(user);
  const std::size_t end = static_cast<std::size_t>(f->pos + count);
  if (end > f->bytes.size())
  {
    f->bytes.resize(end); // a seek past the end leaves zeros, as a file would
  }
  std::memcpy(f->bytes.data() + f->pos, in, static_cast<std::size_t>(count));
  f->pos += count;
  return count;
}

sf_count_t MemTell(void* user)
{
  return static_cast<MemoryFile*>(user)->pos;
}

std::uint32_t LE16At(const std::vector<unsigned char>& b, std::size_t at)
{
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8);
}

// Sets WAVE_FORMAT_EXTENSIBLE's dwChannelMask to 0 ("no speaker positions"). The layout is
// checked, not assumed: "RIFF" ... "WAVE" "fmt " at 12, chunk size 40, tag 0xFFFE at 20,
// cbSize 22 at 36; the mask is the 32-bit field at 40.
bool PatchWavexChannelMask(std::vector<unsigned char>& b, std::string& error)
{
  if (b.size() < 44 || std::memcmp(b.data(), "RIFF", 4) != 0 ||
    std::memcmp(b.data() + 8, "WAVE", 4) != 0 || std::memcmp(b.data() + 12, "fmt ", 4) != 0 ||
    LE16At(b, 16) != 40 || LE16At(b, 20) != 0xFFFEu || LE16At(b, 36) != 22)
  {
    error = "libsndfile wrote an unexpected WAVE_FORMAT_EXTENSIBLE header; the channel mask "
            "was not set (nothing written)";
    return false;
  }
  std::fill(b.begin() + 40, b.begin() + 44, 0);
  return true;
}

std::string Hex(int v)
{
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%X", static_cast<unsigned>(v));
  return buf;
}

std::string Lower(std::string s)
{
  for (char& c : s)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

const char* ContainerName(AudioContainer c)
{
  switch (c)
  {
    case AudioContainer::Flac:
      return "FLAC";
    case AudioContainer::OggVorbis:
      return "Ogg Vorbis";
    default:
      return "WAV";
  }
}

} // namespace

// ---- internals exposed for tests (not in the header) ---------------------------------------

namespace detail
{

/// Checks a WAV's sizes against the format's 32-bit and 16-bit fields. Exposed so that the
/// 4 GiB limit can be tested without allocating 4 GiB. The header counted is the largest
/// libsndfile writes for these encodings: "WAVE" 4 + fmt (8 + 40) + fact 12 + PAD (8 + 8 +
/// 8 per channel, the PEAK room of float files) + data header 8.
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
  const std::uint64_t header = 4 + (8 + 40) + 12 + (16 + 8 * channels) + 8;
  if (frames > (limit - header) / blockAlign)
  {
    error = std::to_string(frames) + " frames of " + std::to_string(channels) +
      " channels exceed the 4 GiB size limit of a RIFF/WAV file";
    return false;
  }
  return true;
}

} // namespace detail

bool AudioContainerFromPath(const std::string& path, AudioContainer& container)
{
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return false;
  }
  const std::string ext = Lower(path.substr(dot + 1));
  if (ext == "wav")
    container = AudioContainer::Wav;
  else if (ext == "flac")
    container = AudioContainer::Flac;
  else if (ext == "ogg" || ext == "oga")
    container = AudioContainer::OggVorbis;
  else
    return false;
  return true;
}

// ---- writing ------------------------------------------------------------------------------

bool WriteAudioFile(const std::string& path, const std::vector<std::vector<float>>& channels,
  int sampleRate, const AudioFileSettings& settings, std::string& error)
{
  const std::string who =
    std::string("WriteAudioFile(") + ContainerName(settings.container) + ", '" + path + "'): ";
  const bool pcm = settings.encoding == WavEncoding::PCM16;
  if (!pcm && settings.encoding != WavEncoding::Float32)
  {
    error = who + "unknown encoding " + std::to_string(static_cast<int>(settings.encoding));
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
  if (sampleRate <= 0)
  {
    error = who + "non-positive sample rate " + std::to_string(sampleRate);
    return false;
  }
  int format = 0;
  switch (settings.container)
  {
    case AudioContainer::Wav:
    {
      std::string limitError;
      if (!detail::CheckWavLimits(frames, channels.size(), sampleRate, settings.encoding, limitError))
      {
        error = who + limitError;
        return false;
      }
      format = (channels.size() > 2 ? SF_FORMAT_WAVEX : SF_FORMAT_WAV) |
        (pcm ? SF_FORMAT_PCM_16 : SF_FORMAT_FLOAT);
      break;
    }
    case AudioContainer::Flac:
      if (!pcm)
      {
        error = who + "FLAC holds integer samples only; choose 16-bit PCM (or write a WAV for "
                      "32-bit float)";
        return false;
      }
      format = SF_FORMAT_FLAC | SF_FORMAT_PCM_16;
      break;
    case AudioContainer::OggVorbis:
      format = SF_FORMAT_OGG | SF_FORMAT_VORBIS;
      break;
    default:
      error = who + "unknown container " + std::to_string(static_cast<int>(settings.container));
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

  SF_INFO info{};
  info.samplerate = sampleRate;
  info.channels = static_cast<int>(std::min<std::size_t>(channels.size(), 1u << 30));
  info.format = format;
  if (!sf_format_check(&info))
  {
    error = who + "libsndfile cannot write " + std::to_string(channels.size()) + " channels at " +
      std::to_string(sampleRate) + " Hz in this format" +
      (settings.container == AudioContainer::Flac ? " (FLAC: at most 8 channels, 655350 Hz)" : "");
    return false;
  }
  MemoryFile memory;
  SF_VIRTUAL_IO io{ MemLength, MemSeek, MemRead, MemWrite, MemTell };
  SNDFILE* file = sf_open_virtual(&io, SFM_WRITE, &info, &memory);
  if (!file)
  {
    error = who + "libsndfile: " + sf_strerror(nullptr);
    return false;
  }
  // No PEAK chunk: it holds a time stamp, which would make equal audio give unequal files.
  sf_command(file, SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);
  if (frames == 0 && settings.container == AudioContainer::Flac)
  {
    // libsndfile's FLAC encoder starts with the first samples written: without any, sf_close
    // leaves 0 bytes, which no reader (libsndfile, sox, ffprobe) takes. Asking for the header
    // now makes it write the "fLaC" marker and a STREAMINFO block (0 samples, the MD5 of
    // nothing): a valid empty stream, as WAV and Ogg Vorbis write theirs anyway. (FLAC's
    // STREAMINFO has no way to say "0 samples" apart from "unknown": readers report the length
    // as 0 or as unknown, and decode no sample.)
    sf_command(file, SFC_UPDATE_HEADER_NOW, nullptr, 0);
  }
  if (settings.container == AudioContainer::OggVorbis)
  {
    double quality = std::min(1.0, std::max(0.0, settings.vorbisQuality));
    sf_command(file, SFC_SET_VBR_ENCODING_QUALITY, &quality, sizeof(quality));
  }

  // Interleave (and quantise) in blocks, so the copy is small whatever the length.
  const std::size_t nc = channels.size();
  const std::size_t block = 4096;
  std::vector<short> shorts(pcm && settings.container != AudioContainer::OggVorbis ? block * nc : 0);
  std::vector<float> floats(shorts.empty() ? block * nc : 0);
  bool ok = true;
  for (std::size_t start = 0; start < frames && ok; start += block)
  {
    const std::size_t count = std::min(block, frames - start);
    for (std::size_t n = 0; n < count; ++n)
    {
      for (std::size_t c = 0; c < nc; ++c)
      {
        const float x = channels[c][start + n];
        if (!shorts.empty())
        {
          const double s = std::round(static_cast<double>(x) * 32767.0);
          shorts[n * nc + c] = static_cast<short>(std::min(32767.0, std::max(-32768.0, s)));
        }
        else
        {
          floats[n * nc + c] = x;
        }
      }
    }
    const sf_count_t written = shorts.empty()
      ? sf_writef_float(file, floats.data(), static_cast<sf_count_t>(count))
      : sf_writef_short(file, shorts.data(), static_cast<sf_count_t>(count));
    ok = written == static_cast<sf_count_t>(count);
  }
  const std::string writeError = ok ? std::string() : sf_strerror(file);
  if (sf_close(file) != 0 || !ok)
  {
    error = who + "libsndfile could not encode the samples" +
      (writeError.empty() ? std::string() : ": " + writeError);
    return false;
  }
  if (memory.bytes.empty())
  {
    // Another libsndfile might not write an empty stream's header on request: refuse rather
    // than leave a 0-byte file no reader takes.
    error = who + "libsndfile wrote no bytes for " + std::to_string(frames) + " frames" +
      (frames == 0 ? " (an empty audio table); nothing written" : "; nothing written");
    return false;
  }
  if ((format & SF_FORMAT_TYPEMASK) == SF_FORMAT_WAVEX &&
    !PatchWavexChannelMask(memory.bytes, error))
  {
    error = who + error;
    return false;
  }
  std::string atomicError;
  if (!WriteFileAtomically(path, memory.bytes, atomicError))
  {
    error = who + atomicError;
    return false;
  }
  return true;
}

bool WriteWav(const std::string& path, const std::vector<std::vector<float>>& channels,
  int sampleRate, WavEncoding encoding, std::string& error)
{
  AudioFileSettings settings;
  settings.container = AudioContainer::Wav;
  settings.encoding = encoding;
  return WriteAudioFile(path, channels, sampleRate, settings, error);
}

// ---- reading ------------------------------------------------------------------------------

bool ReadAudioFile(const std::string& path, std::vector<std::vector<float>>& channels,
  int& sampleRate, AudioFileInfo& info, std::string& error)
{
  const std::string who = "ReadAudioFile('" + path + "'): ";
  SF_INFO sfinfo{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &sfinfo);
  if (!file)
  {
    error = who + "libsndfile cannot open it: " + sf_strerror(nullptr);
    return false;
  }
  const auto fail = [&](const std::string& what) {
    sf_close(file);
    error = who + what;
    return false;
  };
  AudioFileInfo found;
  const int container = sfinfo.format & SF_FORMAT_TYPEMASK;
  const int subtype = sfinfo.format & SF_FORMAT_SUBMASK;
  if (container == SF_FORMAT_WAV || container == SF_FORMAT_WAVEX)
    found.container = AudioContainer::Wav;
  else if (container == SF_FORMAT_FLAC)
    found.container = AudioContainer::Flac;
  else if (container == SF_FORMAT_OGG)
    found.container = AudioContainer::OggVorbis;
  else
    return fail("not a WAV, FLAC or Ogg file (libsndfile container " + Hex(container) + ")");
  if (subtype == SF_FORMAT_PCM_16)
    found.encoding = WavEncoding::PCM16;
  else if (subtype == SF_FORMAT_FLOAT || subtype == SF_FORMAT_VORBIS)
    found.encoding = WavEncoding::Float32;
  else
    return fail("unsupported sample format (libsndfile subtype " + Hex(subtype) + "); this reader takes 16-bit PCM, 32-bit float and Vorbis");
  if (sfinfo.channels < 1 || sfinfo.samplerate < 1)
  {
    return fail("no channels or no sample rate");
  }
  if (container == SF_FORMAT_WAVEX)
  {
    // libsndfile exposes the mask only as a channel map; read the field itself.
    unsigned char fmt[44] = {};
    if (std::FILE* raw = std::fopen(path.c_str(), "rb"))
    {
      if (std::fread(fmt, 1, 44, raw) == 44 && std::memcmp(fmt + 12, "fmt ", 4) == 0)
      {
        found.channelMask = static_cast<long>(fmt[40] | (fmt[41] << 8) | (fmt[42] << 16) |
          (static_cast<unsigned long>(fmt[43]) << 24));
      }
      std::fclose(raw);
    }
  }

  const std::size_t nc = static_cast<std::size_t>(sfinfo.channels);
  std::vector<std::vector<float>> out(nc);
  const std::size_t block = 4096;
  std::vector<short> shorts(found.encoding == WavEncoding::PCM16 ? block * nc : 0);
  std::vector<float> floats(shorts.empty() ? block * nc : 0);
  for (;;)
  {
    const sf_count_t got = shorts.empty()
      ? sf_readf_float(file, floats.data(), static_cast<sf_count_t>(block))
      : sf_readf_short(file, shorts.data(), static_cast<sf_count_t>(block));
    if (got <= 0)
    {
      break;
    }
    for (sf_count_t n = 0; n < got; ++n)
    {
      for (std::size_t c = 0; c < nc; ++c)
      {
        const std::size_t at = static_cast<std::size_t>(n) * nc + c;
        out[c].push_back(shorts.empty() ? floats[at] : static_cast<float>(shorts[at] / 32767.0));
      }
    }
  }
  if (sf_error(file) != SF_ERR_NO_ERROR)
  {
    return fail(std::string("libsndfile: ") + sf_strerror(file));
  }
  sf_close(file);
  channels.swap(out);
  sampleRate = sfinfo.samplerate;
  info = found;
  return true;
}

bool ReadWav(const std::string& path, std::vector<std::vector<float>>& channels, int& sampleRate,
  WavEncoding& encoding, std::string& error)
{
  std::vector<std::vector<float>> read;
  int rate = 0;
  AudioFileInfo info;
  if (!ReadAudioFile(path, read, rate, info, error))
  {
    return false;
  }
  if (info.container != AudioContainer::Wav)
  {
    error = "ReadWav('" + path + "'): a " + ContainerName(info.container) + " file, not a WAV";
    return false;
  }
  channels.swap(read);
  sampleRate = rate;
  encoding = info.encoding;
  return true;
}

} // namespace sonicvolume
