// SonicVolume audio: reading the note-on keys of Standard MIDI Files, so that a note-pattern
// query can be played in from a .mid file (NotePattern.h parses typed patterns). Plain C++17,
// no VTK.
#ifndef SonicVolume_MidiFileReader_h
#define SonicVolume_MidiFileReader_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sonicvolume
{

/// The note-on keys of a Standard MIDI File, in order of time. Formats 0 and 1: the tracks'
/// notes merged by absolute tick (ties: lower track first, then file order); format 2 (each
/// track an independent sequence): track after track. A note-on with velocity 0 is a note-off
/// and is skipped. Handles variable-length quantities, running status (cancelled by meta and
/// sysex events, as the standard says), meta and sysex events (skipped), extra header bytes
/// and unknown chunk types (skipped). Returns false with a message for anything that is not
/// a well-formed file: no "MThd", a truncated chunk or event, a malformed variable-length
/// quantity, a data byte without a running status, a data byte >= 0x80, a status byte the
/// file format does not allow, fewer track chunks than the header announces, or no note-on
/// event at all.
bool ReadMidiNoteKeys(const unsigned char* bytes, std::size_t size, std::vector<int>& keys,
  std::string& error);
bool ReadMidiNoteKeys(const std::vector<unsigned char>& bytes, std::vector<int>& keys,
  std::string& error);

/// A Program Change event (status 0xC0 | channel): which instrument a channel plays from `tick`.
struct MidiProgramChange
{
  unsigned track = 0;     // 0-based index of the MTrk chunk
  unsigned channel = 0;   // 0-15
  std::uint64_t tick = 0; // absolute, in the track's own time line
  int program = 0;        // 0-127, 0-based as in the file (GM's list is 1-based)
};

/// ReadMidiNoteKeys, and the file's program changes in file order (track after track).
bool ReadMidiNoteKeys(const unsigned char* bytes, std::size_t size, std::vector<int>& keys,
  std::vector<MidiProgramChange>& programs, std::string& error);

/// ReadMidiNoteKeys on the contents of a file (at most 256 MiB).
bool ReadMidiFileNoteKeys(const std::string& path, std::vector<int>& keys, std::string& error);

} // namespace sonicvolume

#endif
