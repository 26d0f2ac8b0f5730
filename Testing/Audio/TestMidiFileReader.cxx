// Audio tests of the Standard MIDI File reader (MidiFileReader): files from WriteMidiFile
// and bytes built by hand with running status, every corruption it reports. Plain C++17 and
// GoogleTest; no VTK.
#include "AudioFormats.h"
#include "MidiFileReader.h"
#include "NotePattern.h"

#include "TempFolder.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

using namespace sonicvolume;
namespace fs = std::filesystem;

namespace
{
bool Contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}
} // namespace

// ---------------------------------------------------------------------------------------------
// Standard MIDI Files

namespace
{
class MidiFiles : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Dir = MakeTempFolder("sv-pattern");
    ASSERT_FALSE(this->Dir.empty());
  }
  void TearDown() override { RemoveTempFolder(this->Dir); }
  fs::path Dir;
};

Mode MakeMode(int key, double onset, double duration)
{
  Mode m;
  m.key = key;
  m.onset = onset;
  m.duration = duration;
  m.amplitude = 1.0;
  return m;
}

void Put32(std::vector<unsigned char>& b, std::uint32_t v)
{
  for (int s = 24; s >= 0; s -= 8)
  {
    b.push_back(static_cast<unsigned char>(v >> s));
  }
}

void Put16(std::vector<unsigned char>& b, unsigned v)
{
  b.push_back(static_cast<unsigned char>(v >> 8));
  b.push_back(static_cast<unsigned char>(v));
}

std::vector<unsigned char> Header(unsigned format, unsigned tracks, std::uint32_t length = 6)
{
  std::vector<unsigned char> b = { 'M', 'T', 'h', 'd' };
  Put32(b, length);
  Put16(b, format);
  Put16(b, tracks);
  Put16(b, 96);
  for (std::uint32_t i = 6; i < length; ++i)
  {
    b.push_back(0xAB); // extra header bytes a reader must skip
  }
  return b;
}

void AddChunk(std::vector<unsigned char>& file, const char* tag, const std::vector<unsigned char>& data)
{
  file.insert(file.end(), tag, tag + 4);
  Put32(file, static_cast<std::uint32_t>(data.size()));
  file.insert(file.end(), data.begin(), data.end());
}

std::vector<unsigned char> SingleTrack(const std::vector<unsigned char>& track)
{
  std::vector<unsigned char> file = Header(0, 1);
  AddChunk(file, "MTrk", track);
  return file;
}

std::string ReadError(const std::vector<unsigned char>& bytes)
{
  std::vector<int> keys = { 7 };
  std::string error;
  EXPECT_FALSE(ReadMidiNoteKeys(bytes, keys, error));
  EXPECT_TRUE(keys.empty());
  EXPECT_FALSE(error.empty());
  return error;
}

// Running status throughout: note-ons and a velocity-0 note-off share one status byte; a
// meta and a sysex event in between cancel the running status, so the next channel message
// carries its status again. Delta times of one and two bytes.
const std::vector<unsigned char> RunningStatusTrack = {
  0x00, 0x90, 0x3C, 0x40,             // t=0    note on C4 (status 0x90)
  0x60, 0x3E, 0x40,                   // t=96   note on D4, running status
  0x00, 0x3C, 0x00,                   // t=96   note on C4 velocity 0 = note off (skipped)
  0x81, 0x00, 0x40, 0x50,             // t=224  note on E4 (delta 128 as a two-byte VLQ)
  0x00, 0xFF, 0x01, 0x02, 'h', 'i',   //        text meta event, cancels running status
  0x00, 0xF0, 0x03, 0x7E, 0x7F, 0xF7, //        sysex event
  0x10, 0x80, 0x40, 0x40,             //        note off E4 (explicit status 0x80)
  0x00, 0xB0, 0x07, 0x64,             //        control change: not a note
  0x00, 0xC0, 0x05,                   //        program change: one data byte
  0x00, 0x90, 0x43, 0x50,             //        note on G4
  0x05, 0x48, 0x01,                   //        note on C5, running status
  0x00, 0xFF, 0x2F, 0x00,             // end of track
  0x00, 0x90, 0x30, 0x40,             // after End of Track: not an event of the track
};
} // namespace

TEST_F(MidiFiles, ReadsWhatWriteMidiFileWrites)
{
  // Modes as the ray sonification makes them; the silent one is not written. Two modes with
  // the same onset (a chord) keep their order (WriteMidiFile orders ties by mode index).
  const std::vector<Mode> modes = { MakeMode(60, 0.0, 0.5), MakeMode(SilentKey, 0.5, 0.25),
    MakeMode(64, 0.75, 0.5), MakeMode(67, 1.25, 0.25), MakeMode(72, 1.25, 0.25),
    MakeMode(60, 1.5, 1.0), MakeMode(55, 2.5, 0.1) };
  const std::string path = (this->Dir / "pattern.mid").string();
  std::string error;
  ASSERT_TRUE(WriteMidiFile(path, modes, MidiFileParameters(), error)) << error;
  std::vector<int> keys;
  ASSERT_TRUE(ReadMidiFileNoteKeys(path, keys, error)) << error;
  EXPECT_EQ(keys, (std::vector<int>{ 60, 64, 67, 72, 60, 55 }));
}

TEST_F(MidiFiles, FileErrorsNameThePath)
{
  std::vector<int> keys;
  std::string error;
  const std::string missing = (this->Dir / "missing.mid").string();
  EXPECT_FALSE(ReadMidiFileNoteKeys(missing, keys, error));
  EXPECT_TRUE(Contains(error, "cannot open the MIDI file '" + missing + "'")) << error;
  const std::string text = (this->Dir / "notes.txt").string();
  {
    std::FILE* f = std::fopen(text.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("C4 E4 G4", f);
    std::fclose(f);
  }
  EXPECT_FALSE(ReadMidiFileNoteKeys(text, keys, error));
  EXPECT_TRUE(Contains(error, text) && Contains(error, "does not start with 'MThd'")) << error;
}

TEST(MidiBytes, RunningStatusMetaSysexAndVelocityZero)
{
  std::vector<int> keys;
  std::string error;
  ASSERT_TRUE(ReadMidiNoteKeys(SingleTrack(RunningStatusTrack), keys, error)) << error;
  EXPECT_EQ(keys, (std::vector<int>{ 60, 62, 64, 67, 72 }));
}

TEST(MidiBytes, ProgramChangesAreReported)
{
  // The track above holds one program change (5 on channel 0) after t = 224 + 16 ticks.
  std::vector<int> keys;
  std::vector<MidiProgramChange> programs;
  std::string error;
  ASSERT_TRUE(ReadMidiNoteKeys(SingleTrack(RunningStatusTrack).data(),
    SingleTrack(RunningStatusTrack).size(), keys, programs, error)) << error;
  ASSERT_EQ(programs.size(), 1u);
  EXPECT_EQ(programs[0].track, 0u);
  EXPECT_EQ(programs[0].channel, 0u);
  EXPECT_EQ(programs[0].tick, 240u);
  EXPECT_EQ(programs[0].program, 5);
  EXPECT_EQ(keys, (std::vector<int>{ 60, 62, 64, 67, 72 })); // the keys as without programs
}

TEST_F(MidiFiles, ProgramRoundTripsThroughWriteMidiFileTracks)
{
  // Three rays: a format-1 file, a conductor track, then one track per ray on channels 0, 1,
  // 2, each starting with the program change (0-based 14, GM's 15th: Tubular Bells).
  const std::vector<std::vector<Mode>> rays = { { MakeMode(60, 0.0, 0.5) },
    { MakeMode(64, 0.25, 0.5) }, { MakeMode(67, 0.5, 0.5) } };
  MidiFileParameters params;
  params.program = 14;
  const std::string path = (this->Dir / "bells.mid").string();
  std::string error;
  ASSERT_TRUE(WriteMidiFileTracks(path, rays, params, error)) << error;
  std::vector<unsigned char> bytes;
  {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    int c;
    while ((c = std::fgetc(f)) != EOF)
    {
      bytes.push_back(static_cast<unsigned char>(c));
    }
    std::fclose(f);
  }
  std::vector<int> keys;
  std::vector<MidiProgramChange> programs;
  ASSERT_TRUE(ReadMidiNoteKeys(bytes.data(), bytes.size(), keys, programs, error)) << error;
  ASSERT_EQ(programs.size(), 3u);
  for (unsigned r = 0; r < 3; ++r)
  {
    EXPECT_EQ(programs[r].track, r + 1) << r; // track 0 is the conductor track
    EXPECT_EQ(programs[r].channel, r) << r;
    EXPECT_EQ(programs[r].tick, 0u) << r;
    EXPECT_EQ(programs[r].program, 14) << r;
  }
  // The bytes themselves: each ray's track (after its name meta event) holds delta 0, status
  // 0xC0 | channel, program 0x0E, exactly once.
  for (unsigned channel = 0; channel < 3; ++channel)
  {
    const unsigned char event[3] = { 0x00, static_cast<unsigned char>(0xC0 | channel), 0x0E };
    std::size_t hits = 0;
    for (std::size_t i = 0; i + 3 <= bytes.size(); ++i)
    {
      hits += std::memcmp(bytes.data() + i, event, 3) == 0 ? 1 : 0;
    }
    EXPECT_EQ(hits, 1u) << "channel " << channel;
  }
}

TEST(MidiBytes, Format1MergesTracksByTime)
{
  std::vector<unsigned char> file = Header(1, 3);
  AddChunk(file, "MTrk", { 0x00, 0xFF, 0x51, 0x03, 0x07, 0xA1, 0x20, 0x00, 0xFF, 0x2F, 0x00 });
  // Track 2: C4 at 0, E4 at 100. Track 3: G4 at 50, B4 at 100 (ties go to the lower track).
  AddChunk(file, "MTrk", { 0x00, 0x90, 60, 64, 0x64, 0x90, 64, 64, 0x00, 0xFF, 0x2F, 0x00 });
  AddChunk(file, "XFIH", { 1, 2, 3 }); // an unknown chunk between tracks is skipped
  AddChunk(file, "MTrk", { 0x32, 0x91, 67, 64, 0x32, 71, 64, 0x00, 0xFF, 0x2F, 0x00 });
  std::vector<int> keys;
  std::string error;
  ASSERT_TRUE(ReadMidiNoteKeys(file, keys, error)) << error;
  EXPECT_EQ(keys, (std::vector<int>{ 60, 67, 64, 71 }));
}

TEST(MidiBytes, Format2PlaysTracksOneAfterTheOther)
{
  std::vector<unsigned char> file = Header(2, 2);
  AddChunk(file, "MTrk", { 0x00, 0x90, 60, 64, 0x7F, 0x90, 64, 64 }); // no End of Track: fine
  AddChunk(file, "MTrk", { 0x00, 0x90, 50, 64, 0x01, 0x90, 52, 64, 0x00, 0xFF, 0x2F, 0x00 });
  std::vector<int> keys;
  std::string error;
  ASSERT_TRUE(ReadMidiNoteKeys(file, keys, error)) << error;
  EXPECT_EQ(keys, (std::vector<int>{ 60, 64, 50, 52 }));
}

TEST(MidiBytes, LongerHeaderIsSkipped)
{
  std::vector<unsigned char> file = Header(0, 1, 10);
  AddChunk(file, "MTrk", { 0x00, 0x90, 61, 64 });
  std::vector<int> keys;
  std::string error;
  ASSERT_TRUE(ReadMidiNoteKeys(file, keys, error)) << error;
  EXPECT_EQ(keys, (std::vector<int>{ 61 }));
}

TEST(MidiBytes, EveryCorruptionHasAClearError)
{
  EXPECT_TRUE(Contains(ReadError({}), "does not start with 'MThd'"));
  EXPECT_TRUE(Contains(ReadError({ 'R', 'I', 'F', 'F', 0, 0, 0, 0, 'R', 'M', 'I', 'D' }), "RIFF MIDI"));
  EXPECT_TRUE(Contains(ReadError({ 'M', 'T', 'h', 'd', 0, 0, 0, 6, 0, 0 }), "a header needs 14"));
  {
    std::vector<unsigned char> f = Header(0, 1);
    f[7] = 5;
    EXPECT_TRUE(Contains(ReadError(f), "corrupt MIDI header: length 5"));
    f[7] = 200;
    EXPECT_TRUE(Contains(ReadError(f), "the header announces 200 bytes"));
  }
  EXPECT_TRUE(Contains(ReadError(Header(3, 1)), "unknown MIDI file format 3"));
  EXPECT_TRUE(Contains(ReadError(Header(1, 0)), "has no track"));
  {
    std::vector<unsigned char> f = Header(1, 2);
    AddChunk(f, "MTrk", { 0x00, 0x90, 60, 64 });
    EXPECT_TRUE(Contains(ReadError(f), "announces 2 track(s), the file holds 1"));
  }
  {
    std::vector<unsigned char> f = SingleTrack({ 0x00, 0x90, 60, 64 });
    f.resize(f.size() - 2); // the chunk announces 4 bytes, 2 remain
    EXPECT_TRUE(Contains(ReadError(f), "announces 4 bytes, 2 remain"));
    std::vector<unsigned char> g = Header(0, 1);
    g.insert(g.end(), { 'M', 'T', 'r' });
    EXPECT_TRUE(Contains(ReadError(g), "a chunk header at byte 14 needs 8 bytes"));
  }
  // Track-level corruption; byte offsets count from the start of the file (the track data
  // starts at byte 22).
  const struct
  {
    std::vector<unsigned char> track;
    const char* message;
  } cases[] = {
    { { 0x00, 0x3C, 0x40 }, "track 1, byte 23: data byte 0x3C without a running status" },
    { { 0x00, 0x90, 0x3C, 0x40, 0x00, 0xFF, 0x01, 0x00, 0x00, 0x3E, 0x40 },
      "byte 31: data byte 0x3E without a running status" }, // the meta event cancelled it
    { { 0x80, 0x80, 0x80, 0x80, 0x00 }, "malformed variable-length delta time" },
    { { 0x81 }, "delta time runs past the end of the track" },
    { { 0x00 }, "ends after a delta time, without an event" },
    { { 0x00, 0x90, 0x3C }, "needs 2 data byte(s), the track ends first" },
    { { 0x00, 0xC0 }, "needs 1 data byte(s)" },
    { { 0x00, 0x90, 0x3C, 0x90 }, "data byte 0x90 of channel message 0x90 is >= 0x80" },
    { { 0x00, 0xF2, 0x00, 0x00 }, "status byte 0xF2 is not allowed" },
    { { 0x00, 0xFF }, "meta event without a type" },
    { { 0x00, 0xFF, 0x01, 0x05, 'a' }, "meta event of 5 bytes runs past the end" },
    { { 0x00, 0xFF, 0x01, 0xFF, 0xFF, 0xFF, 0xFF, 0x7F }, "malformed variable-length meta event length" },
    { { 0x00, 0xF0, 0x09, 0x01 }, "sysex event of 9 bytes runs past the end" },
    { { 0x00, 0xFF, 0x2F, 0x00 }, "no note-on event" },
    { { 0x00, 0x90, 0x3C, 0x00, 0x00, 0x80, 0x3C, 0x40 }, "no note-on event" }, // velocity 0 only
  };
  for (const auto& c : cases)
  {
    const std::string e = ReadError(SingleTrack(c.track));
    EXPECT_TRUE(Contains(e, c.message)) << "expected '" << c.message << "' in: " << e;
  }
}

TEST(MidiBytes, EveryTruncationIsReportedAsTruncated)
{
  // Every proper prefix of a valid file cut inside a chunk: the chunk length no longer fits.
  const std::vector<unsigned char> file = SingleTrack(RunningStatusTrack);
  for (std::size_t n = 0; n < file.size(); ++n)
  {
    const std::vector<unsigned char> prefix(file.begin(), file.begin() + static_cast<long>(n));
    const std::string e = ReadError(prefix);
    if (n >= 4)
    {
      EXPECT_TRUE(Contains(e, "truncated")) << n << ": " << e;
    }
  }
}

TEST(MidiBytes, CorruptBytesNeverCrash)
{
  // Every byte of a valid file replaced by each of a few values: the reader either succeeds
  // with keys 0..127 or fails with a message (the fuzzer explores far more; this runs in
  // every build).
  const std::vector<unsigned char> file = SingleTrack(RunningStatusTrack);
  int failures = 0;
  for (std::size_t i = 0; i < file.size(); ++i)
  {
    for (unsigned char v : { 0x00, 0x2F, 0x7F, 0x80, 0x90, 0xF0, 0xFF })
    {
      std::vector<unsigned char> bad = file;
      bad[i] = v;
      std::vector<int> keys;
      std::string error;
      if (ReadMidiNoteKeys(bad, keys, error))
      {
        EXPECT_FALSE(keys.empty());
        for (int k : keys)
        {
          EXPECT_TRUE(IsNoteKey(k)) << k;
        }
      }
      else
      {
        EXPECT_FALSE(error.empty());
        ++failures;
      }
    }
  }
  EXPECT_GT(failures, 0); // the corruption is detected at least sometimes (a negative control)
}

// Issue 11: a folder given as the pattern file was reported as a 9223372036854775807-byte file.
TEST(ReadMidiFileNoteKeys, AFolderIsNamedAsAFolder)
{
  const std::string folder = ::testing::TempDir();
  std::vector<int> keys = { 1 };
  std::string error;
  EXPECT_FALSE(ReadMidiFileNoteKeys(folder, keys, error));
  EXPECT_NE(error.find("is a folder, not a MIDI file"), std::string::npos) << error;
  EXPECT_EQ(error.find("9223372036854775807"), std::string::npos) << error;
  EXPECT_TRUE(keys.empty());
}
