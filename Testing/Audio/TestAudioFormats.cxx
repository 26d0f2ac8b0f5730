// Core file-format tests: WAV and Standard MIDI File bytes checked field by field by parsers
// written here (independent of the writers), WAV round trips, reader errors on corrupt
// files, and the atomic-replacement guarantees. Plain C++17 and GoogleTest; no VTK.
// Independent tools (sox, ffprobe, mido) check the files again in check_exported_files.py.
#include "AudioFormats.h"
#include "ScaleMapping.h"

#include "TempFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

using namespace sonicvolume;
namespace fs = std::filesystem;

// Internals of AudioFormats.cxx, not in the public header.
namespace sonicvolume
{
namespace detail
{
bool CheckWavLimits(std::uint64_t frames, std::uint64_t channels, std::int64_t sampleRate,
  WavEncoding encoding, std::string& error);
bool AppendVlq(std::vector<unsigned char>& out, std::uint32_t value);
}
}

namespace
{

using Bytes = std::vector<unsigned char>;

Bytes ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& path, const Bytes& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::uint32_t LE16(const Bytes& b, std::size_t at)
{
  return b.at(at) | (b.at(at + 1) << 8);
}

std::uint32_t LE32(const Bytes& b, std::size_t at)
{
  return static_cast<std::uint32_t>(b.at(at)) | (static_cast<std::uint32_t>(b.at(at + 1)) << 8) |
    (static_cast<std::uint32_t>(b.at(at + 2)) << 16) |
    (static_cast<std::uint32_t>(b.at(at + 3)) << 24);
}

std::uint32_t BE16(const Bytes& b, std::size_t at)
{
  return (b.at(at) << 8) | b.at(at + 1);
}

std::uint32_t BE32(const Bytes& b, std::size_t at)
{
  return (static_cast<std::uint32_t>(b.at(at)) << 24) |
    (static_cast<std::uint32_t>(b.at(at + 1)) << 16) |
    (static_cast<std::uint32_t>(b.at(at + 2)) << 8) | static_cast<std::uint32_t>(b.at(at + 3));
}

std::string Tag(const Bytes& b, std::size_t at)
{
  return std::string(reinterpret_cast<const char*>(b.data()) + at, 4);
}

void PutLE16(Bytes& b, std::uint32_t v)
{
  b.push_back(v & 0xFF);
  b.push_back((v >> 8) & 0xFF);
}

void PutLE32(Bytes& b, std::uint32_t v)
{
  for (int i = 0; i < 4; ++i)
    b.push_back((v >> (8 * i)) & 0xFF);
}

void PutTag(Bytes& b, const char* t)
{
  b.insert(b.end(), t, t + 4);
}

void SetLE32(Bytes& b, std::size_t at, std::uint32_t v)
{
  for (int i = 0; i < 4; ++i)
    b.at(at + i) = (v >> (8 * i)) & 0xFF;
}

std::uint32_t FloatBits(float x)
{
  std::uint32_t u;
  std::memcpy(&u, &x, 4);
  return u;
}

// A fresh directory per test (ctest runs the tests as separate processes, maybe in parallel).
class AudioFormatsTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Dir = MakeTempFolder("sv-formats");
    ASSERT_FALSE(this->Dir.empty());
  }
  void TearDown() override { RemoveTempFolder(this->Dir); }
  std::string Path(const std::string& name) const { return (fs::path(this->Dir) / name).string(); }
  std::set<std::string> Listing(const std::string& dir) const
  {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
      names.insert(e.path().filename().string());
    return names;
  }
  std::string Dir;
};

// ---- a tiny SMF parser, independent of the writer ------------------------------------------

struct MidiEvent
{
  std::uint64_t tick;
  unsigned status; // 0xFF for meta
  unsigned metaType;
  Bytes data;
  Bytes raw; // the delta-time bytes, as written
};

std::uint32_t ReadVlq(const Bytes& b, std::size_t& pos, Bytes* raw = nullptr)
{
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
  {
    const unsigned char c = b.at(pos++);
    if (raw)
      raw->push_back(c);
    v = (v << 7) | (c & 0x7F);
    if (!(c & 0x80))
      return v;
  }
  ADD_FAILURE() << "VLQ longer than 4 bytes at " << pos;
  return v;
}

std::vector<MidiEvent> ParseTrack(const Bytes& b, std::size_t begin, std::size_t end)
{
  std::vector<MidiEvent> events;
  std::uint64_t tick = 0;
  std::size_t pos = begin;
  while (pos < end)
  {
    MidiEvent e;
    tick += ReadVlq(b, pos, &e.raw);
    e.tick = tick;
    e.status = b.at(pos++);
    e.metaType = 0;
    EXPECT_GE(e.status, 0x80u) << "running status is not expected";
    if (e.status == 0xFF)
    {
      e.metaType = b.at(pos++);
      const std::uint32_t len = ReadVlq(b, pos);
      e.data.assign(b.begin() + pos, b.begin() + pos + len);
      pos += len;
    }
    else
    {
      const unsigned high = e.status & 0xF0;
      const int n = (high == 0xC0 || high == 0xD0) ? 1 : 2;
      e.data.assign(b.begin() + pos, b.begin() + pos + n);
      pos += n;
    }
    events.push_back(e);
  }
  EXPECT_EQ(pos, end);
  return events;
}

// Checks MThd and MTrk framing and returns the track's events.
std::vector<MidiEvent> ParseSmf(const Bytes& b, unsigned expectDivision)
{
  EXPECT_GE(b.size(), 22u);
  if (b.size() < 22)
    return {};
  EXPECT_EQ(Tag(b, 0), "MThd");
  EXPECT_EQ(BE32(b, 4), 6u);
  EXPECT_EQ(BE16(b, 8), 0u);  // format 0
  EXPECT_EQ(BE16(b, 10), 1u); // one track
  EXPECT_EQ(BE16(b, 12), expectDivision);
  EXPECT_EQ(Tag(b, 14), "MTrk");
  EXPECT_EQ(BE32(b, 18), b.size() - 22) << "track length must equal the bytes that follow";
  return ParseTrack(b, 22, b.size());
}

struct NoteEvent
{
  std::uint64_t tick;
  bool on;
  int key, velocity;
};

// Only the note events, checking the channel.
std::vector<NoteEvent> Notes(const std::vector<MidiEvent>& events, unsigned channel)
{
  std::vector<NoteEvent> notes;
  for (const auto& e : events)
  {
    const unsigned high = e.status & 0xF0;
    if (e.status != 0xFF && (high == 0x80 || high == 0x90))
    {
      EXPECT_EQ(e.status & 0x0F, channel);
      notes.push_back({ e.tick, high == 0x90, e.data[0], e.data[1] });
    }
  }
  return notes;
}

Mode MakeMode(double onset, double duration, int key, double amplitude)
{
  Mode m;
  m.onset = onset;
  m.duration = duration;
  m.key = key;
  m.amplitude = amplitude;
  return m;
}

} // namespace

// ================================ WAV =======================================================

TEST_F(AudioFormatsTest, WavPcm16TinyFileByteExact)
{
  // Two channels, three frames. PCM16 = clamp(round(x * 32767)), half away from zero.
  const std::vector<std::vector<float>> ch = { { 0.0f, 0.5f, -1.0f }, { 1.0f, -0.25f, 2.0f } };
  std::string error;
  ASSERT_TRUE(WriteWav(Path("t.wav"), ch, 8000, WavEncoding::PCM16, error)) << error;
  const Bytes b = ReadBytes(Path("t.wav"));
  ASSERT_EQ(b.size(), 44u + 3 * 2 * 2);
  EXPECT_EQ(Tag(b, 0), "RIFF");
  EXPECT_EQ(LE32(b, 4), b.size() - 8);
  EXPECT_EQ(Tag(b, 8), "WAVE");
  EXPECT_EQ(Tag(b, 12), "fmt ");
  EXPECT_EQ(LE32(b, 16), 16u);
  EXPECT_EQ(LE16(b, 20), 1u);         // WAVE_FORMAT_PCM
  EXPECT_EQ(LE16(b, 22), 2u);         // channels
  EXPECT_EQ(LE32(b, 24), 8000u);      // sample rate
  EXPECT_EQ(LE32(b, 28), 8000u * 4);  // byte rate
  EXPECT_EQ(LE16(b, 32), 4u);         // block align
  EXPECT_EQ(LE16(b, 34), 16u);        // bits per sample
  EXPECT_EQ(Tag(b, 36), "data");
  EXPECT_EQ(LE32(b, 40), 12u);
  // Interleaved L R L R L R as signed 16-bit little-endian.
  const std::int16_t expected[6] = { 0, 32767, 16384, -8192, -32767, 32767 };
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(static_cast<std::int16_t>(LE16(b, 44 + 2 * i)), expected[i]) << "sample " << i;
  }
}

TEST_F(AudioFormatsTest, WavFloat32TinyFileByteExact)
{
  // libsndfile's float layout: fmt 16 (no cbSize), fact, and a PAD chunk where it keeps room
  // for a PEAK chunk (turned off: it holds a time stamp), then data.
  const std::vector<std::vector<float>> ch = { { 1.0f, -0.5f } };
  std::string error;
  ASSERT_TRUE(WriteWav(Path("f.wav"), ch, 44100, WavEncoding::Float32, error)) << error;
  const Bytes b = ReadBytes(Path("f.wav"));
  // RIFF(12) + fmt(8+16) + fact(8+4) + PAD(8+16 for one channel) + data(8) + 2 samples * 4.
  ASSERT_EQ(b.size(), 12u + 24 + 12 + 24 + 8 + 8);
  EXPECT_EQ(Tag(b, 0), "RIFF");
  EXPECT_EQ(LE32(b, 4), b.size() - 8);
  EXPECT_EQ(Tag(b, 8), "WAVE");
  EXPECT_EQ(Tag(b, 12), "fmt ");
  EXPECT_EQ(LE32(b, 16), 16u);
  EXPECT_EQ(LE16(b, 20), 3u);          // WAVE_FORMAT_IEEE_FLOAT
  EXPECT_EQ(LE16(b, 22), 1u);
  EXPECT_EQ(LE32(b, 24), 44100u);
  EXPECT_EQ(LE32(b, 28), 44100u * 4);
  EXPECT_EQ(LE16(b, 32), 4u);
  EXPECT_EQ(LE16(b, 34), 32u);
  EXPECT_EQ(Tag(b, 36), "fact");
  EXPECT_EQ(LE32(b, 40), 4u);
  EXPECT_EQ(LE32(b, 44), 2u);          // frames per channel
  EXPECT_EQ(Tag(b, 48), "PAD ");
  EXPECT_EQ(LE32(b, 52), 16u);
  EXPECT_EQ(Tag(b, 72), "data");
  EXPECT_EQ(LE32(b, 76), 8u);
  // IEEE-754 binary32 little-endian: 1.0 = 3F800000, -0.5 = BF000000.
  const Bytes samples(b.begin() + 80, b.end());
  EXPECT_EQ(samples, (Bytes{ 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xBF }));
}

TEST_F(AudioFormatsTest, WavPcm16RoundingAndClamping)
{
  // x * 32767: 0.51/32767 -> 1; 0.49/32767 -> 0; -1.51/32767 -> -2; +-0.5 -> +-16383.5, an
  // exact tie in double, rounds half away from zero to +-16384; -1 -> -32767;
  // -1.00002 -> -32767.66 -> -32768; -3 -> clamped to -32768; 1.2 -> clamped to 32767.
  const std::vector<float> in = { 0.51f / 32767, 0.49f / 32767, -1.51f / 32767, 0.5f, -0.5f,
    -1.0f, -1.00002f, -3.0f, 1.2f };
  const std::vector<std::int16_t> expected = { 1, 0, -2, 16384, -16384, -32767, -32768, -32768,
    32767 };
  std::string error;
  ASSERT_TRUE(WriteWav(Path("q.wav"), { in }, 48000, WavEncoding::PCM16, error)) << error;
  const Bytes b = ReadBytes(Path("q.wav"));
  ASSERT_EQ(b.size(), 44 + 2 * in.size());
  for (std::size_t i = 0; i < in.size(); ++i)
  {
    EXPECT_EQ(static_cast<std::int16_t>(LE16(b, 44 + 2 * i)), expected[i]) << "sample " << i;
  }
}

TEST_F(AudioFormatsTest, WavPcm16RoundTripWithinHalfAStep)
{
  // Tolerance: half a quantisation step, 0.5 / 32767, plus float rounding of the read value.
  const double tolerance = 0.5 / 32767 + 1e-7;
  std::vector<std::vector<float>> ch(3);
  for (int n = 0; n < 1000; ++n)
  {
    ch[0].push_back(static_cast<float>(std::sin(n * 0.0123)));
    ch[1].push_back(static_cast<float>(-1.0 + 2.0 * n / 999.0)); // covers -1 and 1 exactly
    ch[2].push_back(static_cast<float>(0.001 * std::cos(n * 0.7)));
  }
  std::string error;
  ASSERT_TRUE(WriteWav(Path("r.wav"), ch, 22050, WavEncoding::PCM16, error)) << error;
  std::vector<std::vector<float>> back;
  int rate = 0;
  WavEncoding enc = WavEncoding::Float32;
  ASSERT_TRUE(ReadWav(Path("r.wav"), back, rate, enc, error)) << error;
  EXPECT_EQ(rate, 22050);
  EXPECT_EQ(enc, WavEncoding::PCM16);
  ASSERT_EQ(back.size(), 3u);
  for (int c = 0; c < 3; ++c)
  {
    ASSERT_EQ(back[c].size(), 1000u);
    for (int n = 0; n < 1000; ++n)
    {
      ASSERT_NEAR(back[c][n], ch[c][n], tolerance) << "channel " << c << " sample " << n;
    }
  }
  EXPECT_EQ(back[1][0], -1.0f);
  EXPECT_EQ(back[1][999], 1.0f);
}

TEST_F(AudioFormatsTest, WavFloat32RoundTripBitExact)
{
  const std::vector<float> special = { 0.0f, -0.0f, 1.0f, -1.0f, 0.1f, 3.5f, -1234.5f,
    std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest(),
    std::numeric_limits<float>::min(), std::numeric_limits<float>::denorm_min(), 1e-30f };
  std::vector<std::vector<float>> ch = { special, special };
  std::reverse(ch[1].begin(), ch[1].end());
  std::string error;
  ASSERT_TRUE(WriteWav(Path("r.wav"), ch, 96000, WavEncoding::Float32, error)) << error;
  std::vector<std::vector<float>> back;
  int rate = 0;
  WavEncoding enc = WavEncoding::PCM16;
  ASSERT_TRUE(ReadWav(Path("r.wav"), back, rate, enc, error)) << error;
  EXPECT_EQ(rate, 96000);
  EXPECT_EQ(enc, WavEncoding::Float32);
  ASSERT_EQ(back.size(), 2u);
  for (int c = 0; c < 2; ++c)
  {
    ASSERT_EQ(back[c].size(), special.size());
    for (std::size_t n = 0; n < special.size(); ++n)
    {
      EXPECT_EQ(FloatBits(back[c][n]), FloatBits(ch[c][n])) << "channel " << c << " sample " << n;
    }
  }
}

TEST_F(AudioFormatsTest, WavZeroFramesIsValid)
{
  std::string error;
  ASSERT_TRUE(WriteWav(Path("e.wav"), { {}, {} }, 48000, WavEncoding::Float32, error)) << error;
  std::vector<std::vector<float>> back;
  int rate = 0;
  WavEncoding enc;
  ASSERT_TRUE(ReadWav(Path("e.wav"), back, rate, enc, error)) << error;
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[0].empty());
  EXPECT_TRUE(back[1].empty());
}

// Issue 27: an empty audio table saved as FLAC gave a 0-byte file that libsndfile, sox and
// ffprobe reject (libsndfile's FLAC encoder starts with the first samples). Every container
// now writes a valid empty stream: FLAC's "fLaC" marker and STREAMINFO block, read back here
// as no samples at the rate and channel count written (sox and ffprobe read them too:
// Audio.FormatsReadBack). Negative control: without SFC_UPDATE_HEADER_NOW the FLAC files are
// 0 bytes and the read fails.
TEST_F(AudioFormatsTest, EmptyFlacAndOggFilesAreValid)
{
  struct Empty
  {
    const char* name;
    AudioContainer container;
    WavEncoding encoding;
    std::size_t channels;
    int rate;
  };
  for (const Empty& e : { Empty{ "e1.flac", AudioContainer::Flac, WavEncoding::PCM16, 1, 48000 },
         Empty{ "e2.flac", AudioContainer::Flac, WavEncoding::PCM16, 2, 44100 },
         Empty{ "e1.ogg", AudioContainer::OggVorbis, WavEncoding::Float32, 1, 48000 },
         Empty{ "e3.wav", AudioContainer::Wav, WavEncoding::PCM16, 3, 48000 } })
  {
    AudioFileSettings settings;
    settings.container = e.container;
    settings.encoding = e.encoding;
    std::string error;
    ASSERT_TRUE(WriteAudioFile(Path(e.name), std::vector<std::vector<float>>(e.channels), e.rate,
      settings, error)) << e.name << ": " << error;
    const Bytes bytes = ReadBytes(Path(e.name));
    ASSERT_GE(bytes.size(), 4u) << e.name << " is empty";
    if (e.container == AudioContainer::Flac)
    {
      EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "fLaC") << e.name;
    }
    std::vector<std::vector<float>> back;
    int rate = 0;
    AudioFileInfo info;
    ASSERT_TRUE(ReadAudioFile(Path(e.name), back, rate, info, error)) << e.name << ": " << error;
    EXPECT_EQ(rate, e.rate) << e.name;
    EXPECT_EQ(info.container, e.container) << e.name;
    ASSERT_EQ(back.size(), e.channels) << e.name;
    for (const auto& channel : back)
    {
      EXPECT_TRUE(channel.empty()) << e.name;
    }
  }
}

TEST_F(AudioFormatsTest, WavWriteRejectsInvalidInput)
{
  std::string error;
  EXPECT_FALSE(WriteWav(Path("a.wav"), {}, 48000, WavEncoding::PCM16, error));
  EXPECT_NE(error.find("no channels"), std::string::npos) << error;
  EXPECT_FALSE(WriteWav(Path("a.wav"), { { 0.f, 0.f }, { 0.f } }, 48000, WavEncoding::PCM16, error));
  EXPECT_NE(error.find("unequal lengths"), std::string::npos) << error;
  EXPECT_FALSE(WriteWav(Path("a.wav"), { { 0.f } }, 0, WavEncoding::PCM16, error));
  EXPECT_NE(error.find("sample rate"), std::string::npos) << error;
  EXPECT_FALSE(WriteWav(Path("a.wav"), { { 0.f } }, -44100, WavEncoding::Float32, error));
  EXPECT_NE(error.find("sample rate"), std::string::npos) << error;

  // Non-finite samples are a bug upstream: rejected, naming the first bad channel and index.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(WriteWav(Path("a.wav"), { { 0.f, 0.f, 0.f }, { 0.f, 0.f, nan } }, 48000,
    WavEncoding::PCM16, error));
  EXPECT_NE(error.find("channel 1 at index 2"), std::string::npos) << error;
  EXPECT_FALSE(WriteWav(Path("a.wav"), { { 0.f, std::numeric_limits<float>::infinity() } }, 48000,
    WavEncoding::Float32, error));
  EXPECT_NE(error.find("channel 0 at index 1"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(Path("a.wav")));
  EXPECT_TRUE(this->Listing(this->Dir).empty());
}

TEST_F(AudioFormatsTest, WavSizeLimits)
{
  std::string error;
  // The bound counts the largest header libsndfile writes: 4 + 48 + 12 + (16 + 8 per
  // channel) + 8 bytes, 96 for mono; PCM16 mono has 2-byte frames.
  EXPECT_TRUE(detail::CheckWavLimits((0xFFFFFFFFull - 96) / 2, 1, 48000, WavEncoding::PCM16, error))
    << error;
  EXPECT_FALSE(
    detail::CheckWavLimits((0xFFFFFFFFull - 96) / 2 + 1, 1, 48000, WavEncoding::PCM16, error));
  EXPECT_NE(error.find("4 GiB"), std::string::npos) << error;
  // Float32 stereo: header 104 bytes; 8-byte frames.
  EXPECT_TRUE(detail::CheckWavLimits((0xFFFFFFFFull - 104) / 8, 2, 48000, WavEncoding::Float32, error))
    << error;
  EXPECT_FALSE(
    detail::CheckWavLimits((0xFFFFFFFFull - 104) / 8 + 1, 2, 48000, WavEncoding::Float32, error));
  EXPECT_NE(error.find("4 GiB"), std::string::npos) << error;
  // 20 minutes at 48 kHz mono float (the synthesiser's default bound) fits easily.
  EXPECT_TRUE(detail::CheckWavLimits(48000ull * 60 * 20, 1, 48000, WavEncoding::Float32, error));
  // The 16-bit block-align and 32-bit byte-rate fields.
  EXPECT_FALSE(detail::CheckWavLimits(1, 40000, 48000, WavEncoding::PCM16, error));
  EXPECT_NE(error.find("block-align"), std::string::npos) << error;
  EXPECT_FALSE(detail::CheckWavLimits(1, 16000, 2000000000, WavEncoding::Float32, error));
  EXPECT_NE(error.find("byte-rate"), std::string::npos) << error;
  EXPECT_FALSE(detail::CheckWavLimits(1, 0, 48000, WavEncoding::Float32, error));
}

// ---- ReadWav on damaged files -------------------------------------------------------------

class ReadWavErrors : public AudioFormatsTest
{
protected:
  void SetUp() override
  {
    AudioFormatsTest::SetUp();
    std::string error;
    std::vector<float> s(100);
    for (int i = 0; i < 100; ++i)
      s[i] = static_cast<float>(std::sin(i * 0.1));
    ASSERT_TRUE(WriteWav(Path("good.wav"), { s }, 48000, WavEncoding::PCM16, error)) << error;
    this->Good = ReadBytes(Path("good.wav"));
    ASSERT_EQ(this->Good.size(), 244u);
  }
  // Writes `bytes` and expects ReadWav to fail with a message containing `expect`.
  void ExpectFailure(const Bytes& bytes, const std::string& expect)
  {
    WriteBytes(Path("bad.wav"), bytes);
    std::vector<std::vector<float>> ch = { { 42.f } };
    int rate = 7;
    WavEncoding enc = WavEncoding::Float32;
    std::string error;
    EXPECT_FALSE(ReadWav(Path("bad.wav"), ch, rate, enc, error));
    EXPECT_NE(error.find(expect), std::string::npos) << "message: " << error;
    EXPECT_NE(error.find("bad.wav"), std::string::npos) << "message names the file: " << error;
    // Outputs untouched on failure.
    EXPECT_EQ(rate, 7);
    ASSERT_EQ(ch.size(), 1u);
    EXPECT_EQ(ch[0][0], 42.f);
  }
  Bytes Good;
};

// Since issue 13 the bytes are parsed by libsndfile: these tests pin down what SonicVolume
// relies on (a message naming the file, outputs untouched, our own sample-format check), and
// where libsndfile is lenient (sizes that disagree with the file) that it reads the whole
// frames present rather than past the end.

// Found by the old hand-written reader's fuzz target: a RIFF size below the 4-byte form tag
// made its chunk loop read past the buffer. libsndfile ignores the RIFF size, as players do,
// and reads the file's 100 samples.
TEST_F(ReadWavErrors, RiffSizeSmallerThanItsOwnHeader)
{
  std::vector<std::vector<float>> good;
  int rate = 0;
  WavEncoding enc;
  std::string error;
  ASSERT_TRUE(ReadWav(Path("good.wav"), good, rate, enc, error)) << error;
  for (unsigned char size : { 0, 3 })
  {
    Bytes b = this->Good;
    b[4] = size;
    b[5] = b[6] = b[7] = 0;
    WriteBytes(Path("odd.wav"), b);
    std::vector<std::vector<float>> ch;
    ASSERT_TRUE(ReadWav(Path("odd.wav"), ch, rate, enc, error)) << error;
    EXPECT_EQ(ch, good);
  }
}

TEST_F(ReadWavErrors, MissingFile)
{
  std::vector<std::vector<float>> ch;
  int rate;
  WavEncoding enc;
  std::string error;
  EXPECT_FALSE(ReadWav(Path("nope.wav"), ch, rate, enc, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

TEST_F(ReadWavErrors, TruncatedHeader)
{
  ExpectFailure(Bytes(this->Good.begin(), this->Good.begin() + 8), "Format not recognised");
  ExpectFailure(Bytes(), "Format not recognised");
  // The fmt chunk cut after 4 of its 16 bytes: no data chunk follows.
  Bytes cut(this->Good.begin(), this->Good.begin() + 24);
  SetLE32(cut, 4, 16);
  ExpectFailure(cut, "No 'data' chunk");
}

TEST_F(ReadWavErrors, NotAWav)
{
  Bytes b = this->Good;
  std::memcpy(b.data() + 8, "AVI ", 4);
  ExpectFailure(b, "Format not recognised");
  ExpectFailure(Bytes(64, 0), "Format not recognised");
}

TEST_F(ReadWavErrors, DataChunkLongerThanFile)
{
  // A data size beyond the end, or a file cut mid-sample: the whole frames present, no more.
  for (const Bytes& b : { [this] { Bytes c = this->Good; SetLE32(c, 40, 100000); return c; }(),
         Bytes(this->Good.begin(), this->Good.begin() + 151) })
  {
    WriteBytes(Path("long.wav"), b);
    std::vector<std::vector<float>> ch;
    int rate = 0;
    WavEncoding enc;
    std::string error;
    ASSERT_TRUE(ReadWav(Path("long.wav"), ch, rate, enc, error)) << error;
    ASSERT_EQ(ch.size(), 1u);
    EXPECT_EQ(ch[0].size(), (b.size() - 44) / 2);
  }
}

TEST_F(ReadWavErrors, MissingOrUnsupportedChunks)
{
  // Only a data chunk.
  Bytes b;
  PutTag(b, "RIFF");
  PutLE32(b, 4 + 8 + 2);
  PutTag(b, "WAVE");
  PutTag(b, "data");
  PutLE32(b, 2);
  PutLE16(b, 0);
  ExpectFailure(b, "No 'data' chunk"); // libsndfile's words for a missing fmt before data
  // Only a fmt chunk.
  b.assign(this->Good.begin(), this->Good.begin() + 36);
  SetLE32(b, 4, 28);
  ExpectFailure(b, "No 'data' chunk");
  // 8-bit PCM and A-law: libsndfile reads them, this reader refuses them.
  b = this->Good;
  b[34] = 8;
  b[32] = 1;
  SetLE32(b, 28, 48000);
  ExpectFailure(b, "unsupported sample format");
  b = this->Good;
  b[20] = 6;
  ExpectFailure(b, "unsupported sample format");
}

TEST_F(AudioFormatsTest, ReadWavSkipsUnknownChunksWithPadding)
{
  // Hand-made: RIFF WAVE, LIST (3 bytes + pad), fmt (stereo PCM16), "junk" (1 byte + pad),
  // data (2 frames), then a trailing odd chunk without its pad byte at the end of the file.
  Bytes b;
  PutTag(b, "RIFF");
  PutLE32(b, 0); // fixed below
  PutTag(b, "WAVE");
  PutTag(b, "LIST");
  PutLE32(b, 3);
  b.insert(b.end(), { 'a', 'b', 'c', 0 });
  PutTag(b, "fmt ");
  PutLE32(b, 16);
  PutLE16(b, 1);
  PutLE16(b, 2);
  PutLE32(b, 11025);
  PutLE32(b, 11025 * 4);
  PutLE16(b, 4);
  PutLE16(b, 16);
  PutTag(b, "junk");
  PutLE32(b, 1);
  b.insert(b.end(), { 'x', 0 });
  PutTag(b, "data");
  PutLE32(b, 8);
  PutLE16(b, 32767);
  PutLE16(b, static_cast<std::uint16_t>(-32767));
  PutLE16(b, 0);
  PutLE16(b, static_cast<std::uint16_t>(-32768));
  PutTag(b, "note");
  PutLE32(b, 1);
  b.push_back('z');
  SetLE32(b, 4, static_cast<std::uint32_t>(b.size() - 8));
  WriteBytes(Path("hand.wav"), b);

  std::vector<std::vector<float>> ch;
  int rate = 0;
  WavEncoding enc = WavEncoding::Float32;
  std::string error;
  ASSERT_TRUE(ReadWav(Path("hand.wav"), ch, rate, enc, error)) << error;
  EXPECT_EQ(rate, 11025);
  EXPECT_EQ(enc, WavEncoding::PCM16);
  ASSERT_EQ(ch.size(), 2u);
  ASSERT_EQ(ch[0].size(), 2u);
  EXPECT_EQ(ch[0][0], 1.0f);
  EXPECT_EQ(ch[1][0], -1.0f);
  EXPECT_EQ(ch[0][1], 0.0f);
  EXPECT_FLOAT_EQ(ch[1][1], -32768.0f / 32767.0f);
}

TEST_F(AudioFormatsTest, ReadWavAcceptsExtensibleFloat)
{
  // WAVE_FORMAT_EXTENSIBLE with the IEEE-float sub-format GUID, as other tools write.
  Bytes b;
  PutTag(b, "RIFF");
  PutLE32(b, 0);
  PutTag(b, "WAVE");
  PutTag(b, "fmt ");
  PutLE32(b, 40);
  PutLE16(b, 0xFFFE);
  PutLE16(b, 1);
  PutLE32(b, 8000);
  PutLE32(b, 8000 * 4);
  PutLE16(b, 4);
  PutLE16(b, 32);
  PutLE16(b, 22);   // cbSize
  PutLE16(b, 32);   // valid bits
  PutLE32(b, 0x4);  // channel mask
  PutLE16(b, 3);    // sub-format: IEEE float
  b.insert(b.end(), { 0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80, 0x00, 0x00, 0xAA, 0x00, 0x38,
    0x9B, 0x71 });
  PutTag(b, "data");
  PutLE32(b, 4);
  PutLE32(b, FloatBits(0.25f));
  SetLE32(b, 4, static_cast<std::uint32_t>(b.size() - 8));
  WriteBytes(Path("ext.wav"), b);
  std::vector<std::vector<float>> ch;
  int rate = 0;
  WavEncoding enc = WavEncoding::PCM16;
  std::string error;
  ASSERT_TRUE(ReadWav(Path("ext.wav"), ch, rate, enc, error)) << error;
  EXPECT_EQ(enc, WavEncoding::Float32);
  ASSERT_EQ(ch.size(), 1u);
  ASSERT_EQ(ch[0].size(), 1u);
  EXPECT_EQ(ch[0][0], 0.25f);
}

// ================================ MIDI ======================================================

TEST(MidiVlq, EncodingTable)
{
  const struct
  {
    std::uint32_t value;
    Bytes bytes;
  } table[] = {
    { 0, { 0x00 } },
    { 0x40, { 0x40 } },
    { 127, { 0x7F } },
    { 128, { 0x81, 0x00 } },
    { 0x2000, { 0xC0, 0x00 } },
    { 16383, { 0xFF, 0x7F } },
    { 16384, { 0x81, 0x80, 0x00 } },
    { 0x1FFFFF, { 0xFF, 0xFF, 0x7F } },
    { 0x200000, { 0x81, 0x80, 0x80, 0x00 } },
    { 0x08000000, { 0xC0, 0x80, 0x80, 0x00 } },
    { 0x0FFFFFFF, { 0xFF, 0xFF, 0xFF, 0x7F } },
  };
  for (const auto& row : table)
  {
    Bytes out = { 0xAB };
    ASSERT_TRUE(detail::AppendVlq(out, row.value)) << row.value;
    Bytes expected = { 0xAB };
    expected.insert(expected.end(), row.bytes.begin(), row.bytes.end());
    EXPECT_EQ(out, expected) << "value " << row.value;
    std::size_t pos = 1;
    EXPECT_EQ(ReadVlq(out, pos), row.value);
    EXPECT_EQ(pos, out.size());
  }
  Bytes out;
  EXPECT_FALSE(detail::AppendVlq(out, 0x10000000));
  EXPECT_TRUE(out.empty());
}

TEST_F(AudioFormatsTest, MidiTinyFileByteExact)
{
  // 1000 ticks per quarter at 60 bpm: one tick is one millisecond, so the delta times are
  // 0, 127, 128, 16383 and 16384 ticks.
  MidiFileParameters p;
  p.ticksPerQuarter = 1000;
  p.tempoBpm = 60.0;
  p.channel = 3;
  p.program = 41;
  std::vector<Mode> modes = {
    MakeMode(0.0, 0.127, 60, 1.0),                   // on @0, off @127
    MakeMode(0.255, 16.383, 62, 0.5),                // on @255 (+128), off @16638 (+16383)
    MakeMode(0.255 + 16.383 + 16.384, 0.001, 64, 0.25), // on @33022 (+16384), off +1
  };
  std::string error;
  ASSERT_TRUE(WriteMidiFile(Path("t.mid"), modes, p, error)) << error;
  const Bytes b = ReadBytes(Path("t.mid"));
  const Bytes expected = {
    'M', 'T', 'h', 'd', 0, 0, 0, 6, 0, 0, 0, 1, 0x03, 0xE8,   // format 0, 1 track, 1000 tpq
    'M', 'T', 'r', 'k', 0, 0, 0, 42,                         // track length
    0x00, 0xFF, 0x51, 0x03, 0x0F, 0x42, 0x40,                // tempo 1,000,000 us/quarter
    0x00, 0xC3, 41,                                          // program change, channel 3
    0x00, 0x93, 60, 127,                                     // delta 0: note on, velocity 127
    0x7F, 0x83, 60, 64,                                      // delta 127: note off
    0x81, 0x00, 0x93, 62, 64,                                // delta 128: 127 * 0.5 = 63.5 -> 64
    0xFF, 0x7F, 0x83, 62, 64,                                // delta 16383
    0x81, 0x80, 0x00, 0x93, 64, 32,                          // delta 16384: 31.75 -> 32
    0x01, 0x83, 64, 64,                                      // delta 1
    0x00, 0xFF, 0x2F, 0x00,                                  // end of track
  };
  EXPECT_EQ(b, expected);

  // The same checks through the independent parser: framing, VLQ deltas, absolute ticks.
  const auto events = ParseSmf(b, 1000);
  ASSERT_EQ(events.size(), 9u);
  EXPECT_EQ(events[0].status, 0xFFu);
  EXPECT_EQ(events[0].metaType, 0x51u);
  EXPECT_EQ(events[0].data, (Bytes{ 0x0F, 0x42, 0x40 }));
  EXPECT_EQ(events[1].status, 0xC3u);
  EXPECT_EQ(events[1].data, (Bytes{ 41 }));
  const std::uint64_t ticks[] = { 0, 127, 255, 16638, 33022, 33023 };
  const Bytes deltas[] = { { 0x00 }, { 0x7F }, { 0x81, 0x00 }, { 0xFF, 0x7F },
    { 0x81, 0x80, 0x00 }, { 0x01 } };
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(events[2 + i].tick, ticks[i]) << i;
    EXPECT_EQ(events[2 + i].raw, deltas[i]) << i;
  }
  EXPECT_EQ(events[8].status, 0xFFu);
  EXPECT_EQ(events[8].metaType, 0x2Fu);
  EXPECT_TRUE(events[8].data.empty());
}

TEST_F(AudioFormatsTest, MidiTickFormulaAndDefaults)
{
  // Defaults: 960 ticks per quarter, 120 bpm -> 1920 ticks per second (500,000 us/quarter).
  MidiFileParameters p;
  std::vector<Mode> modes = { MakeMode(0.5, 0.25, 69, 2.0), MakeMode(1.0004, 0.1, 71, 1.0) };
  std::string error;
  ASSERT_TRUE(WriteMidiFile(Path("d.mid"), modes, p, error)) << error;
  const auto events = ParseSmf(ReadBytes(Path("d.mid")), 960);
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events[0].data, (Bytes{ 0x07, 0xA1, 0x20 })); // 500000
  EXPECT_EQ(events[1].status, 0xC0u);
  EXPECT_EQ(events[1].data, (Bytes{ 0 }));
  const auto notes = Notes(events, 0);
  ASSERT_EQ(notes.size(), 4u);
  // round(0.5 * 1920) = 960, round(0.75 * 1920) = 1440, round(1.0004 * 1920) = round(1920.768)
  // = 1921, round(1.1004 * 1920) = round(2112.768) = 2113.
  EXPECT_EQ(notes[0].tick, 960u);
  EXPECT_TRUE(notes[0].on);
  EXPECT_EQ(notes[0].velocity, 127);
  EXPECT_EQ(notes[1].tick, 1440u);
  EXPECT_FALSE(notes[1].on);
  EXPECT_EQ(notes[2].tick, 1921u);
  EXPECT_EQ(notes[2].velocity, 64); // round(127 * 1 / 2) = round(63.5) = 64
  EXPECT_EQ(notes[3].tick, 2113u);
}

TEST_F(AudioFormatsTest, MidiSkipsSilentModesAndGivesZeroDurationOneTick)
{
  MidiFileParameters p;
  p.ticksPerQuarter = 100;
  p.tempoBpm = 60.0; // 100 ticks per second
  std::vector<Mode> modes = {
    MakeMode(0.0, 0.5, SilentKey, 1.0), // silent: keeps its slot, makes no event
    MakeMode(0.5, 0.0, 60, 1.0),        // zero duration: on @50, off @51
    MakeMode(0.5, 0.5, SilentKey, 0.0),
    MakeMode(1.0, 0.004, 62, 1.0),      // rounds to zero length: on @100, off @101
  };
  std::string error;
  ASSERT_TRUE(WriteMidiFile(Path("s.mid"), modes, p, error)) << error;
  const auto notes = Notes(ParseSmf(ReadBytes(Path("s.mid")), 100), 0);
  ASSERT_EQ(notes.size(), 4u);
  EXPECT_TRUE(notes[0].on);
  EXPECT_EQ(notes[0].key, 60);
  EXPECT_EQ(notes[0].tick, 50u);
  EXPECT_FALSE(notes[1].on);
  EXPECT_EQ(notes[1].tick, 51u);
  EXPECT_EQ(notes[2].key, 62);
  EXPECT_EQ(notes[2].tick, 100u);
  EXPECT_EQ(notes[3].tick, 101u);

  // Only silent modes (or none): a valid file with tempo, program and end of track.
  ASSERT_TRUE(WriteMidiFile(Path("empty.mid"), { MakeMode(0, 1, SilentKey, 1) }, p, error)) << error;
  const auto events = ParseSmf(ReadBytes(Path("empty.mid")), 100);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[2].metaType, 0x2Fu);
  ASSERT_TRUE(WriteMidiFile(Path("none.mid"), {}, p, error)) << error;
  EXPECT_EQ(ParseSmf(ReadBytes(Path("none.mid")), 100).size(), 3u);
}

TEST_F(AudioFormatsTest, MidiOffsBeforeOnsAndSameKeyOverlap)
{
  MidiFileParameters p;
  p.ticksPerQuarter = 10;
  p.tempoBpm = 60.0; // 10 ticks per second
  std::vector<Mode> modes = {
    MakeMode(0.0, 1.0, 60, 1.0), // 0-10
    MakeMode(1.0, 1.0, 60, 1.0), // 10-20: same key, back to back: off @10 before on @10
    MakeMode(1.5, 1.0, 60, 1.0), // 15-25: overlaps the previous 60: that one is cut at 15
    MakeMode(0.0, 2.0, 64, 1.0), // 0-20 on another key: not affected
    MakeMode(3.0, 1.0, 67, 1.0), // 30-40
    MakeMode(3.0, 0.5, 67, 0.5), // 30-35, same key and onset: merged into 30-40
  };
  std::string error;
  ASSERT_TRUE(WriteMidiFile(Path("o.mid"), modes, p, error)) << error;
  const auto notes = Notes(ParseSmf(ReadBytes(Path("o.mid")), 10), 0);
  const std::vector<NoteEvent> expected = {
    { 0, true, 60, 127 },
    { 0, true, 64, 127 },
    { 10, false, 60, 64 },
    { 10, true, 60, 127 },
    { 15, false, 60, 64 },
    { 15, true, 60, 127 },
    { 20, false, 64, 64 },
    { 25, false, 60, 64 },
    { 30, true, 67, 127 },
    { 40, false, 67, 64 },
  };
  ASSERT_EQ(notes.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    EXPECT_EQ(notes[i].tick, expected[i].tick) << i;
    EXPECT_EQ(notes[i].on, expected[i].on) << i;
    EXPECT_EQ(notes[i].key, expected[i].key) << i;
    EXPECT_EQ(notes[i].velocity, expected[i].velocity) << i;
  }
  // Per key, on and off strictly alternate: no note-off ever ends a later note-on early.
  for (int key : { 60, 64, 67 })
  {
    bool sounding = false;
    for (const auto& n : notes)
    {
      if (n.key != key)
        continue;
      EXPECT_NE(n.on, sounding) << "key " << key << " tick " << n.tick;
      sounding = n.on;
    }
    EXPECT_FALSE(sounding);
  }
}

TEST_F(AudioFormatsTest, MidiVelocityFormula)
{
  MidiFileParameters p;
  p.ticksPerQuarter = 10;
  p.tempoBpm = 60.0;
  p.minVelocity = 20.0;
  // velocity = clamp(round(127 * a / max), min, 127), max = 4.
  std::vector<Mode> modes = { MakeMode(0, 1, 60, 4.0), MakeMode(1, 1, 61, 2.0),
    MakeMode(2, 1, 62, 0.1), MakeMode(3, 1, 63, 0.0), MakeMode(4, 1, 64, 3.0) };
  std::string error;
  ASSERT_TRUE(WriteMidiFile(Path("v.mid"), modes, p, error)) << error;
  std::vector<int> velocities;
  for (const auto& n : Notes(ParseSmf(ReadBytes(Path("v.mid")), 10), 0))
    if (n.on)
      velocities.push_back(n.velocity);
  // 127, round(63.5) = 64, round(3.175) = 3 -> 20, 0 -> 20, round(95.25) = 95.
  EXPECT_EQ(velocities, (std::vector<int>{ 127, 64, 20, 20, 95 }));

  // All amplitudes zero: every note gets the minimum velocity (never 0, which is a note-off).
  p.minVelocity = 1.0;
  ASSERT_TRUE(WriteMidiFile(Path("z.mid"), { MakeMode(0, 1, 60, 0.0), MakeMode(1, 1, 62, 0.0) }, p,
    error)) << error;
  for (const auto& n : Notes(ParseSmf(ReadBytes(Path("z.mid")), 10), 0))
    if (n.on)
      EXPECT_EQ(n.velocity, 1);
}

TEST_F(AudioFormatsTest, MidiRejectsInvalidParameters)
{
  const std::vector<Mode> modes = { MakeMode(0, 1, 60, 1) };
  const auto expectFail = [&](MidiFileParameters p, const std::vector<Mode>& m,
                            const std::string& expect) {
    std::string error;
    EXPECT_FALSE(WriteMidiFile(Path("x.mid"), m, p, error)) << expect;
    EXPECT_NE(error.find(expect), std::string::npos) << "message: " << error;
  };
  MidiFileParameters p;
  p.channel = -1;
  expectFail(p, modes, "channel -1");
  p.channel = 16;
  expectFail(p, modes, "channel 16");
  p = MidiFileParameters();
  p.program = 128;
  expectFail(p, modes, "program 128");
  p.program = -1;
  expectFail(p, modes, "program -1");
  p = MidiFileParameters();
  p.ticksPerQuarter = 0;
  expectFail(p, modes, "ticks per quarter");
  p.ticksPerQuarter = 32768;
  expectFail(p, modes, "ticks per quarter");
  p = MidiFileParameters();
  p.tempoBpm = 0.0;
  expectFail(p, modes, "tempo");
  p.tempoBpm = -120.0;
  expectFail(p, modes, "tempo");
  p.tempoBpm = std::numeric_limits<double>::quiet_NaN();
  expectFail(p, modes, "tempo");
  p.tempoBpm = 1.0; // 60,000,000 us per quarter does not fit 24 bits
  expectFail(p, modes, "24-bit");
  p = MidiFileParameters();
  p.minVelocity = 0.0;
  expectFail(p, modes, "minimum velocity");
  p = MidiFileParameters();
  expectFail(p, { MakeMode(0, 1, 60, 1), MakeMode(1, 1, 128, 1) }, "mode 1 has key 128");
  expectFail(p, { MakeMode(0, 1, -2, 1) }, "key -2");
  expectFail(p, { MakeMode(-1, 1, 60, 1) }, "invalid time");
  expectFail(p, { MakeMode(0, -1, 60, 1) }, "invalid time");
  expectFail(p, { MakeMode(0, std::numeric_limits<double>::infinity(), 60, 1) }, "invalid time");
  expectFail(p, { MakeMode(0, 1, 60, std::numeric_limits<double>::quiet_NaN()) }, "amplitude");
  // A gap longer than the largest delta time (2^28 - 1 ticks = about 39 hours at 1920/s).
  expectFail(p, { MakeMode(200000.0, 1, 60, 1) }, "delta time");
  EXPECT_TRUE(this->Listing(this->Dir).empty());
}

// ================================ atomic writes =============================================

TEST_F(AudioFormatsTest, AtomicWriteCreatesAndReplaces)
{
  std::string error;
  const Bytes first = { 1, 2, 3 };
  const Bytes second = { 9, 8, 7, 6, 5 };
  ASSERT_TRUE(WriteFileAtomically(Path("f.bin"), first, error)) << error;
  EXPECT_EQ(ReadBytes(Path("f.bin")), first);
  ASSERT_TRUE(WriteFileAtomically(Path("f.bin"), second, error)) << error;
  EXPECT_EQ(ReadBytes(Path("f.bin")), second);
  ASSERT_TRUE(WriteFileAtomically(Path("empty.bin"), {}, error)) << error;
  EXPECT_EQ(fs::file_size(Path("empty.bin")), 0u);
  // No temporary file is left behind.
  EXPECT_EQ(this->Listing(this->Dir), (std::set<std::string>{ "f.bin", "empty.bin" }));
}

TEST_F(AudioFormatsTest, AtomicWriteFileModes)
{
  // A new file gets 0666 less the umask (not mkstemp's 0600); a replaced file keeps its mode.
  const mode_t mask = ::umask(022);
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(Path("new.bin"), { 1 }, error)) << error;
  struct stat st;
  ASSERT_EQ(::stat(Path("new.bin").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  ASSERT_EQ(::chmod(Path("new.bin").c_str(), 0640), 0);
  ASSERT_TRUE(WriteFileAtomically(Path("new.bin"), { 2 }, error)) << error;
  ASSERT_EQ(::stat(Path("new.bin").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  ::umask(mask);
}

TEST_F(AudioFormatsTest, AtomicWriteIntoMissingDirectoryFails)
{
  std::string error;
  const std::string path = Path("no/such/dir/out.wav");
  EXPECT_FALSE(WriteFileAtomically(path, { 1, 2 }, error));
  EXPECT_NE(error.find("cannot create a temporary file"), std::string::npos) << error;
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_TRUE(this->Listing(this->Dir).empty()) << "nothing may be created";

  // The writers pass the message on, with their own name.
  EXPECT_FALSE(WriteWav(path, { { 0.f } }, 48000, WavEncoding::PCM16, error));
  EXPECT_NE(error.find("WriteAudioFile(WAV"), std::string::npos) << error;
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
  EXPECT_FALSE(WriteMidiFile(path, {}, MidiFileParameters(), error));
  EXPECT_NE(error.find("WriteMidiFile"), std::string::npos) << error;
  EXPECT_TRUE(this->Listing(this->Dir).empty());

  EXPECT_FALSE(WriteFileAtomically("", { 1 }, error));
  EXPECT_FALSE(WriteFileAtomically(Path("dir/"), { 1 }, error));
  EXPECT_NE(error.find("names a directory"), std::string::npos) << error;
}

TEST_F(AudioFormatsTest, AtomicWriteThroughSymlinkWritesTheTarget)
{
  // A link (relative, absolute, a chain, dangling) stays a link; the file it names is written.
  std::string error;
  WriteBytes(Path("target.bin"), { 'o', 'l', 'd' });
  fs::create_symlink("target.bin", Path("relative.lnk"));
  fs::create_symlink(Path("relative.lnk"), Path("chain.lnk"));
  ASSERT_TRUE(WriteFileAtomically(Path("relative.lnk"), { 1 }, error)) << error;
  EXPECT_TRUE(fs::is_symlink(Path("relative.lnk")));
  EXPECT_EQ(ReadBytes(Path("target.bin")), (Bytes{ 1 }));
  ASSERT_TRUE(WriteFileAtomically(Path("chain.lnk"), { 2 }, error)) << error;
  EXPECT_TRUE(fs::is_symlink(Path("chain.lnk")));
  EXPECT_TRUE(fs::is_symlink(Path("relative.lnk")));
  EXPECT_EQ(ReadBytes(Path("target.bin")), (Bytes{ 2 }));
  fs::create_symlink("later.bin", Path("dangling.lnk"));
  ASSERT_TRUE(WriteFileAtomically(Path("dangling.lnk"), { 3 }, error)) << error;
  EXPECT_TRUE(fs::is_symlink(Path("dangling.lnk")));
  EXPECT_EQ(ReadBytes(Path("later.bin")), (Bytes{ 3 }));
  EXPECT_EQ(this->Listing(this->Dir),
    (std::set<std::string>{ "target.bin", "relative.lnk", "chain.lnk", "dangling.lnk", "later.bin" }));
}

TEST_F(AudioFormatsTest, AtomicWriteLongFileName)
{
  // 255 bytes is the longest file name; the temporary name must not add to it.
  std::string error;
  const std::string name = std::string(251, 'a') + ".wav";
  ASSERT_EQ(name.size(), 255u);
  ASSERT_TRUE(WriteWav(Path(name), { { 0.25f } }, 48000, WavEncoding::PCM16, error)) << error;
  EXPECT_TRUE(fs::is_regular_file(Path(name)));
  EXPECT_EQ(this->Listing(this->Dir), (std::set<std::string>{ name }));
}

TEST_F(AudioFormatsTest, AtomicWriteRenameFailureLeavesTargetAndNoTempFile)
{
  // The target is an existing (non-empty) directory: rename(2) of a file over it fails after
  // the temporary file has been written. The directory and its content stay, and the
  // temporary file is removed. (Root bypasses permission bits, so a read-only directory
  // cannot simulate the failure portably; this can.)
  fs::create_directory(Path("target"));
  WriteBytes(Path("target/keep.txt"), { 'k' });
  std::string error;
  EXPECT_FALSE(WriteFileAtomically(Path("target"), { 1, 2, 3 }, error));
  EXPECT_NE(error.find("cannot rename"), std::string::npos) << error;
  EXPECT_NE(error.find("left as it was"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_directory(Path("target")));
  EXPECT_EQ(ReadBytes(Path("target/keep.txt")), (Bytes{ 'k' }));
  EXPECT_EQ(this->Listing(this->Dir), (std::set<std::string>{ "target" }));

  EXPECT_FALSE(WriteWav(Path("target"), { { 0.5f } }, 48000, WavEncoding::Float32, error));
  EXPECT_FALSE(WriteMidiFile(Path("target"), { MakeMode(0, 1, 60, 1) }, MidiFileParameters(), error));
  EXPECT_EQ(this->Listing(this->Dir), (std::set<std::string>{ "target" }));
}

TEST_F(AudioFormatsTest, FailedWriteLeavesPreviousFileUnchanged)
{
  std::string error;
  ASSERT_TRUE(WriteWav(Path("a.wav"), { { 0.1f, 0.2f } }, 48000, WavEncoding::PCM16, error)) << error;
  ASSERT_TRUE(WriteMidiFile(Path("a.mid"), { MakeMode(0, 1, 60, 1) }, MidiFileParameters(), error))
    << error;
  const Bytes wav = ReadBytes(Path("a.wav"));
  const Bytes mid = ReadBytes(Path("a.mid"));
  EXPECT_FALSE(WriteWav(Path("a.wav"), { { std::nanf("") } }, 48000, WavEncoding::PCM16, error));
  MidiFileParameters bad;
  bad.channel = 99;
  EXPECT_FALSE(WriteMidiFile(Path("a.mid"), { MakeMode(0, 1, 61, 1) }, bad, error));
  EXPECT_EQ(ReadBytes(Path("a.wav")), wav);
  EXPECT_EQ(ReadBytes(Path("a.mid")), mid);
  EXPECT_EQ(this->Listing(this->Dir), (std::set<std::string>{ "a.wav", "a.mid" }));
}

TEST_F(AudioFormatsTest, AtomicWriteIntoReadOnlyDirectoryFails)
{
  if (::geteuid() == 0)
  {
    GTEST_SKIP() << "root bypasses directory permissions; covered by the rename-failure test";
  }
  fs::create_directory(Path("ro"));
  WriteBytes(Path("ro/out.bin"), { 'o', 'l', 'd' });
  ASSERT_EQ(::chmod(Path("ro").c_str(), 0555), 0);
  std::string error;
  EXPECT_FALSE(WriteFileAtomically(Path("ro/out.bin"), { 'n', 'e', 'w' }, error));
  EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
  EXPECT_EQ(ReadBytes(Path("ro/out.bin")), (Bytes{ 'o', 'l', 'd' }));
  EXPECT_EQ(this->Listing(Path("ro")), (std::set<std::string>{ "out.bin" }));
  ::chmod(Path("ro").c_str(), 0755);
}
