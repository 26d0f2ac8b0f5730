// SonicVolume audio: the note-on keys of Standard MIDI Files (MidiFileReader.h), for
// note-pattern queries played in from a .mid file.
#include "MidiFileReader.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace sonicvolume
{
namespace
{
std::string Hex(unsigned value)
{
  char buf[8];
  std::snprintf(buf, sizeof(buf), "0x%02X", value & 0xFFu);
  return buf;
}
} // namespace

namespace
{

std::uint32_t U32BE(const unsigned char* p)
{
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
    (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}

unsigned U16BE(const unsigned char* p)
{
  return (static_cast<unsigned>(p[0]) << 8) | static_cast<unsigned>(p[1]);
}

struct TimedKey
{
  std::uint64_t tick;
  int key;
};

// One MTrk chunk: data[0..size), which starts at byte `offset` of the file.
class TrackParser
{
public:
  TrackParser(const unsigned char* data, std::size_t size, std::size_t offset, unsigned track)
    : Data(data)
    , Size(size)
    , Offset(offset)
    , Track(track)
  {
  }

  bool Parse(std::vector<TimedKey>& notes, std::vector<MidiProgramChange>& programs,
    std::size_t& events, std::string& error)
  {
    std::uint64_t tick = 0;
    unsigned running = 0;
    while (this->Pos < this->Size)
    {
      std::uint32_t delta = 0;
      if (!this->Vlq(delta, "delta time", error))
      {
        return false;
      }
      tick += delta;
      if (this->Pos >= this->Size)
      {
        error = this->Where() + "ends after a delta time, without an event (truncated track)";
        return false;
      }
      const std::size_t eventPos = this->Pos;
      unsigned status = this->Data[this->Pos];
      if (status >= 0x80)
      {
        ++this->Pos;
        if (status < 0xF0)
        {
          running = status;
        }
      }
      else if (running == 0)
      {
        error = this->Where(eventPos) + "data byte " + Hex(status) +
          " without a running status (no channel message before it)";
        return false;
      }
      else
      {
        status = running;
      }
      ++events;

      if (status == 0xFF)
      {
        // Meta event: type, length, data. End of track stops the track; the standard
        // cancels running status after meta and sysex events.
        if (this->Pos >= this->Size)
        {
          error = this->Where(eventPos) + "meta event without a type (truncated track)";
          return false;
        }
        const unsigned type = this->Data[this->Pos++];
        std::uint32_t length = 0;
        if (!this->Vlq(length, "meta event length", error) || !this->Skip(length, "meta event", eventPos, error))
        {
          return false;
        }
        running = 0;
        if (type == 0x2F)
        {
          return true; // bytes after End of Track are not events
        }
      }
      else if (status == 0xF0 || status == 0xF7)
      {
        std::uint32_t length = 0;
        if (!this->Vlq(length, "sysex length", error) || !this->Skip(length, "sysex event", eventPos, error))
        {
          return false;
        }
        running = 0;
      }
      else if (status >= 0xF0)
      {
        error = this->Where(eventPos) + "status byte " + Hex(status) +
          " is not allowed in a MIDI file (only channel messages, sysex F0/F7 and meta FF)";
        return false;
      }
      else
      {
        const unsigned high = status & 0xF0;
        const std::size_t count = (high == 0xC0 || high == 0xD0) ? 1 : 2;
        if (this->Size - this->Pos < count)
        {
          error = this->Where(eventPos) + "channel message " + Hex(status) + " needs " +
            std::to_string(count) + " data byte(s), the track ends first (truncated track)";
          return false;
        }
        for (std::size_t b = 0; b < count; ++b)
        {
          if (this->Data[this->Pos + b] >= 0x80)
          {
            error = this->Where(this->Pos + b) + "data byte " + Hex(this->Data[this->Pos + b]) +
              " of channel message " + Hex(status) + " is >= 0x80 (corrupt file)";
            return false;
          }
        }
        if (high == 0x90 && this->Data[this->Pos + 1] > 0) // velocity 0 is a note-off
        {
          notes.push_back(TimedKey{ tick, this->Data[this->Pos] });
        }
        if (high == 0xC0)
        {
          programs.push_back(MidiProgramChange{ this->Track, status & 0x0Fu, tick, this->Data[this->Pos] });
        }
        this->Pos += count;
      }
    }
    return true; // a track without End of Track: accepted, its events are all read
  }

private:
  std::string Where(std::size_t pos) const
  {
    return "track " + std::to_string(this->Track + 1) + ", byte " +
      std::to_string(this->Offset + pos) + ": ";
  }
  std::string Where() const { return this->Where(this->Pos); }

  // A variable-length quantity: at most 4 bytes of 7 bits (0 .. 0x0FFFFFFF).
  bool Vlq(std::uint32_t& value, const char* what, std::string& error)
  {
    value = 0;
    const std::size_t start = this->Pos;
    for (int n = 0; n < 4; ++n)
    {
      if (this->Pos >= this->Size)
      {
        error = this->Where(start) + what + " runs past the end of the track (truncated track)";
        return false;
      }
      const unsigned b = this->Data[this->Pos++];
      value = (value << 7) | (b & 0x7F);
      if ((b & 0x80) == 0)
      {
        return true;
      }
    }
    error = this->Where(start) + "malformed variable-length " + what +
      " (more than 4 bytes; corrupt file)";
    return false;
  }

  bool Skip(std::uint32_t length, const char* what, std::size_t eventPos, std::string& error)
  {
    if (this->Size - this->Pos < length)
    {
      error = this->Where(eventPos) + what + " of " + std::to_string(length) + " bytes runs " +
        "past the end of the track (truncated track)";
      return false;
    }
    this->Pos += length;
    return true;
  }

  const unsigned char* Data;
  std::size_t Size;
  std::size_t Offset;
  unsigned Track;
  std::size_t Pos = 0;
};

} // namespace

bool ReadMidiNoteKeys(const unsigned char* bytes, std::size_t size, std::vector<int>& keys,
  std::string& error)
{
  std::vector<MidiProgramChange> programs;
  return ReadMidiNoteKeys(bytes, size, keys, programs, error);
}

bool ReadMidiNoteKeys(const unsigned char* bytes, std::size_t size, std::vector<int>& keys,
  std::vector<MidiProgramChange>& programs, std::string& error)
{
  keys.clear();
  programs.clear();
  if (size < 4 || std::memcmp(bytes, "MThd", 4) != 0)
  {
    if (size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "RMID", 4) == 0)
    {
      error = "a RIFF MIDI (.rmi) file is not supported; save it as a Standard MIDI File";
    }
    else
    {
      error = "not a Standard MIDI File: it does not start with 'MThd'";
    }
    return false;
  }
  if (size < 14)
  {
    error = "truncated MIDI file: " + std::to_string(size) + " bytes, a header needs 14";
    return false;
  }
  const std::uint32_t headerLength = U32BE(bytes + 4);
  if (headerLength < 6)
  {
    error = "corrupt MIDI header: length " + std::to_string(headerLength) + ", at least 6 expected";
    return false;
  }
  if (headerLength > size - 8)
  {
    error = "truncated MIDI file: the header announces " + std::to_string(headerLength) +
      " bytes, " + std::to_string(size - 8) + " remain";
    return false;
  }
  const unsigned format = U16BE(bytes + 8);
  const unsigned tracks = U16BE(bytes + 10);
  if (format > 2)
  {
    error = "unknown MIDI file format " + std::to_string(format) + " (0, 1 or 2 expected)";
    return false;
  }
  if (tracks == 0)
  {
    error = "the MIDI file has no track (the header announces 0)";
    return false;
  }

  std::vector<TimedKey> notes;
  std::size_t events = 0;
  std::size_t pos = 8 + static_cast<std::size_t>(headerLength);
  unsigned found = 0;
  while (found < tracks && pos < size)
  {
    if (size - pos < 8)
    {
      error = "truncated MIDI file: a chunk header at byte " + std::to_string(pos) +
        " needs 8 bytes, " + std::to_string(size - pos) + " remain";
      return false;
    }
    const std::uint32_t length = U32BE(bytes + pos + 4);
    if (length > size - pos - 8)
    {
      error = "truncated MIDI file: the chunk at byte " + std::to_string(pos) + " announces " +
        std::to_string(length) + " bytes, " + std::to_string(size - pos - 8) + " remain";
      return false;
    }
    if (std::memcmp(bytes + pos, "MTrk", 4) == 0)
    {
      std::vector<TimedKey> trackNotes;
      TrackParser parser(bytes + pos + 8, length, pos + 8, found);
      if (!parser.Parse(trackNotes, programs, events, error))
      {
        error = "corrupt MIDI file: " + error;
        return false;
      }
      if (format == 2)
      {
        // Independent sequences, one after the other: later tracks start after earlier ones.
        const std::uint64_t base = notes.empty() ? 0 : notes.back().tick;
        for (TimedKey& n : trackNotes)
        {
          n.tick += base;
        }
      }
      notes.insert(notes.end(), trackNotes.begin(), trackNotes.end());
      ++found;
    }
    // Any other chunk type is skipped, as the standard asks of readers.
    pos += 8 + static_cast<std::size_t>(length);
  }
  if (found < tracks)
  {
    error = "truncated MIDI file: the header announces " + std::to_string(tracks) +
      " track(s), the file holds " + std::to_string(found);
    return false;
  }
  if (notes.empty())
  {
    error = "the MIDI file has no note-on event (" + std::to_string(tracks) + " track(s), " +
      std::to_string(events) + " event(s)): nothing to search for";
    return false;
  }
  // Formats 0 and 1 share one time line: merge by tick; ties keep track order, then file
  // order (stable). Format 2 ticks were made monotonic above, so the sort keeps its order.
  std::stable_sort(notes.begin(), notes.end(),
    [](const TimedKey& a, const TimedKey& b) { return a.tick < b.tick; });
  keys.reserve(notes.size());
  for (const TimedKey& n : notes)
  {
    keys.push_back(n.key);
  }
  return true;
}

bool ReadMidiNoteKeys(const std::vector<unsigned char>& bytes, std::vector<int>& keys,
  std::string& error)
{
  return ReadMidiNoteKeys(bytes.data(), bytes.size(), keys, error);
}

bool ReadMidiFileNoteKeys(const std::string& path, std::vector<int>& keys, std::string& error)
{
  keys.clear();
  std::error_code status;
  if (std::filesystem::is_directory(path, status))
  {
    // A folder opens as a stream whose size reads as 2^63 - 1: say what it is instead.
    error = "'" + path + "' is a folder, not a MIDI file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open the MIDI file '" + path + "': " + std::strerror(errno);
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  const std::streamoff maxSize = std::streamoff(256) << 20;
  if (size < 0)
  {
    error = "cannot read the MIDI file '" + path + "'";
    return false;
  }
  if (size > maxSize)
  {
    error = "the MIDI file '" + path + "' is " + std::to_string(size) +
      " bytes; a pattern file is at most 256 MiB";
    return false;
  }
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
  {
    error = "cannot read the MIDI file '" + path + "'";
    return false;
  }
  if (!ReadMidiNoteKeys(bytes, keys, error))
  {
    error = "'" + path + "': " + error;
    return false;
  }
  return true;
}

} // namespace sonicvolume
