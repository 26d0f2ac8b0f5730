// SonicVolume audio: the Standard MIDI File writer (WriteMidiFile, WriteMidiFileTracks in
// AudioFormats.h): the modes of one ray as a format-0 file, of several rays as a format-1 file
// (a tempo track, then one track per ray), big-endian fields written byte by byte. The file
// is replaced through WriteFileAtomically (AtomicFile.cxx). Plain C++17, no VTK.
//
// Hand-written rather than through a library: Debian's MIDI file library, libsmf 1.3 (2010,
// unmaintained upstream since), pulls in GLib, only saves to a path with fopen (no atomic
// replacement without a second temporary-name scheme) and would still need this file's note
// resolution (one sounding note per key, ties, minimum length); the writer here is ~300
// lines, fuzzed (Testing/Fuzz/FuzzMidiWriter.cxx) and read back by mido in the tests.
#include "AudioFormats.h"
#include "AudioFormatsBytes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sonicvolume
{

namespace
{

using audio_bytes::PutTag;
using audio_bytes::PutU16BE;
using audio_bytes::PutU32BE;
using audio_bytes::PutU8;

} // namespace

// ---- internals exposed for tests (not in the header) ---------------------------------------

namespace detail
{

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

// ---- Standard MIDI File -------------------------------------------------------------------

namespace
{

bool CheckParameters(const MidiFileParameters& params, const std::string& who, std::string& error)
{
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
  return true;
}

// Checks every sounding mode and returns the largest amplitude (velocities are relative to it).
bool CheckModes(const std::vector<Mode>& modes, const std::string& who, double& maxAmplitude,
  std::string& error)
{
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
  return true;
}

void AppendTempo(std::vector<unsigned char>& track, std::uint32_t usPerQuarter)
{
  detail::AppendVlq(track, 0);
  PutU8(track, 0xFF); // tempo meta event
  PutU8(track, 0x51);
  PutU8(track, 0x03);
  PutU8(track, usPerQuarter >> 16);
  PutU8(track, usPerQuarter >> 8);
  PutU8(track, usPerQuarter);
}

void AppendEndOfTrack(std::vector<unsigned char>& track)
{
  detail::AppendVlq(track, 0);
  PutU8(track, 0xFF);
  PutU8(track, 0x2F);
  PutU8(track, 0x00);
}

// Appends a program change and the note events of one ray's modes on `channel`.
bool AppendNotes(std::vector<unsigned char>& track, const std::vector<Mode>& modes,
  const MidiFileParameters& params, int channel, double ticksPerSecond, double maxAmplitude,
  const std::string& who, std::string& error)
{
  struct Note
  {
    std::int64_t on, off;
    int key, velocity;
    std::size_t index; // first mode index, for a deterministic order
  };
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

  // Explicit status bytes on every event (no running status).
  const auto status = [channel](unsigned high) { return high | static_cast<unsigned>(channel); };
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
  return true;
}

// The channel of ray r: params.channel for ray 0, then the next channels in turn (mod 16),
// skipping 9, General MIDI's percussion channel, on which a note would be a drum.
int RayChannel(int first, std::size_t ray)
{
  int channel = first;
  for (std::size_t r = 0; r < ray; ++r)
  {
    channel = (channel + 1) % 16;
    if (channel == 9)
    {
      channel = 10;
    }
  }
  return channel;
}

} // namespace

bool WriteMidiFileTracks(const std::string& path, const std::vector<std::vector<Mode>>& rays,
  const MidiFileParameters& params, std::string& error)
{
  const std::string who = "WriteMidiFile('" + path + "'): ";
  if (!CheckParameters(params, who, error))
  {
    return false;
  }
  if (rays.empty())
  {
    error = who + "no rays";
    return false;
  }
  if (rays.size() > 0xFFFEu)
  {
    error = who + std::to_string(rays.size()) + " rays do not fit the 16-bit track count";
    return false;
  }
  double maxAmplitude = 0.0;
  for (std::size_t r = 0; r < rays.size(); ++r)
  {
    const std::string rayWho = rays.size() == 1 ? who : who + "ray " + std::to_string(r) + ": ";
    if (!CheckModes(rays[r], rayWho, maxAmplitude, error))
    {
      return false;
    }
  }
  const auto usPerQuarter = static_cast<std::uint32_t>(std::lround(60.0e6 / params.tempoBpm));
  // Ticks per second from the tempo as written, so a reader converting ticks back with the
  // file's tempo gets the onsets; equals ticksPerQuarter * tempoBpm / 60 whenever 6e7 / bpm
  // is a whole number of microseconds (every common tempo).
  const double ticksPerSecond = params.ticksPerQuarter * 1.0e6 / usPerQuarter;

  // Format 0 (one ray): tempo and notes in one track. Format 1: a tempo track, then one named
  // track per ray.
  std::vector<std::vector<unsigned char>> tracks;
  if (rays.size() == 1)
  {
    tracks.emplace_back();
    AppendTempo(tracks.back(), usPerQuarter);
    if (!AppendNotes(tracks.back(), rays[0], params, params.channel, ticksPerSecond, maxAmplitude,
          who, error))
    {
      return false;
    }
    AppendEndOfTrack(tracks.back());
  }
  else
  {
    tracks.emplace_back();
    AppendTempo(tracks.back(), usPerQuarter);
    AppendEndOfTrack(tracks.back());
    for (std::size_t r = 0; r < rays.size(); ++r)
    {
      std::vector<unsigned char> track;
      const std::string name = "Ray " + std::to_string(r);
      detail::AppendVlq(track, 0);
      PutU8(track, 0xFF); // track name meta event
      PutU8(track, 0x03);
      detail::AppendVlq(track, static_cast<std::uint32_t>(name.size()));
      track.insert(track.end(), name.begin(), name.end());
      const std::string rayWho = who + "ray " + std::to_string(r) + ": ";
      if (!AppendNotes(track, rays[r], params, RayChannel(params.channel, r), ticksPerSecond,
            maxAmplitude, rayWho, error))
      {
        return false;
      }
      AppendEndOfTrack(track);
      tracks.push_back(std::move(track));
    }
  }

  std::size_t total = 14;
  for (const auto& track : tracks)
  {
    if (track.size() > 0xFFFFFFFFu)
    {
      error = who + "a track exceeds the 4 GiB limit of a MIDI chunk";
      return false;
    }
    total += 8 + track.size();
  }
  std::vector<unsigned char> bytes;
  bytes.reserve(total);
  PutTag(bytes, "MThd");
  PutU32BE(bytes, 6);
  PutU16BE(bytes, tracks.size() == 1 ? 0 : 1); // format
  PutU16BE(bytes, static_cast<std::uint32_t>(tracks.size()));
  PutU16BE(bytes, static_cast<std::uint32_t>(params.ticksPerQuarter));
  for (const auto& track : tracks)
  {
    PutTag(bytes, "MTrk");
    PutU32BE(bytes, static_cast<std::uint32_t>(track.size()));
    bytes.insert(bytes.end(), track.begin(), track.end());
  }

  std::string writeError;
  if (!WriteFileAtomically(path, bytes, writeError))
  {
    error = who + writeError;
    return false;
  }
  return true;
}

bool WriteMidiFile(const std::string& path, const std::vector<Mode>& modes,
  const MidiFileParameters& params, std::string& error)
{
  return WriteMidiFileTracks(path, { modes }, params, error);
}

} // namespace sonicvolume
