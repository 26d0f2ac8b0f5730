// SonicVolume core: the sound matrix played as chords (issue 16; the paper's future work, "more
// complex mappings to music entities such as chords that are based on several rays shooting").
//
//   key matrix (rays x columns) -> ray choice -> frames (one per column) -> notes -> modes
//
// Frame c holds the keys of the chosen rays at column c, each distinct key once, at most
// `voiceLimit` of them. A note is one key of one ray over consecutive frames (held) or over one
// frame (re-struck); a note becomes one Mode (ModalSynth.h) that Synthesize renders, so chords
// sound with the same modal model, envelopes and normalisation as a single ray.
// Plain C++17, no VTK.
#ifndef SonicVolume_SoundMatrixChords_h
#define SonicVolume_SoundMatrixChords_h

#include "ModalSynth.h"

#include <string>
#include <vector>

namespace sonicvolume
{

/// Keys of a sound matrix: keys[ray * columns + column], SilentKey (-1) where a ray is silent
/// (outside the data or a Silent value). The layout of Ray Sonification's output 3.
struct KeyMatrix
{
  int rays = 0;
  int columns = 0;
  std::vector<int> keys;
  int At(int ray, int column) const { return this->keys[static_cast<std::size_t>(ray) * this->columns + column]; }
};

/// Which rays of the matrix sound.
enum class RayChoice : int
{
  All = 0,      // every ray, in order 0, 1, ...
  EveryKth = 1, // rays 0, k, 2k, ... (k = stride)
  List = 2      // the rays of `rayList`, in the list's order (its order is the voice priority)
};

/// Which notes a frame keeps when it has more distinct keys than the voice limit.
enum class VoicePriority : int
{
  RayOrder = 0,  // the first chosen rays, in choice order (All: the lowest ray indices)
  EvenSpread = 1 // V of the n notes (in choice order) at indices round(i (n - 1) / (V - 1)),
                 // i = 0 .. V - 1: the outermost rays and an even spread between (V = 1: the
                 // first)
};

struct ChordSettings
{
  RayChoice choice = RayChoice::All;
  int stride = 2;           // for EveryKth, >= 1
  std::vector<int> rayList; // for List: ray indices, each 0 .. rays - 1; repeats count once
  int voiceLimit = 0;       // maximum notes in a frame; 0: no limit
  VoicePriority priority = VoicePriority::RayOrder;
  bool holdNotes = true;    // a key kept by the same ray over consecutive frames is one note
};

/// One sounding key of a frame and the ray it is taken from.
struct ChordVoice
{
  int ray = 0;
  int key = 0;
};

/// The chord at one column: its voices in ascending key order, each key once.
struct ChordFrame
{
  int column = 0;
  std::vector<ChordVoice> voices;
};

/// A note: `key` of `ray` over the frames firstColumn .. firstColumn + columns - 1.
struct ChordNote
{
  int ray = 0;
  int key = 0;
  int firstColumn = 0;
  int columns = 1;
};

/// Parses a ray list such as "0 3 5" or "0,3,5" (integers, separated by spaces or commas).
/// False with a message naming the offending token, or for an empty list.
bool ParseRayList(const std::string& text, std::vector<int>& rays, std::string& error);

/// The chosen rays, in priority order, each once. False with a message for a stride below 1, a
/// list ray outside 0 .. rays - 1, or an empty choice.
bool ChosenRays(const ChordSettings& settings, int rays, std::vector<int>& chosen, std::string& error);

/// One frame per column of the matrix. Duplicate keys in a frame sound once: the voice of the
/// first chosen ray holding the key is kept (so a doubled key is not louder, and it is that
/// ray's note that continues when held). Then the voice limit keeps `voiceLimit` voices as
/// `priority` says. False with a message for a malformed matrix or a bad choice
/// (ChosenRays).
bool BuildChordFrames(const KeyMatrix& matrix, const ChordSettings& settings,
  std::vector<ChordFrame>& frames, std::string& error);

/// The notes of the frames, ordered by first column, then ray. With `hold`, a voice (ray, key)
/// present in consecutive frames is one note over those frames; without, one note per voice
/// per frame (a re-struck chord at every column).
std::vector<ChordNote> ChordNotes(const std::vector<ChordFrame>& frames, bool hold);

/// How frames become time, pitch and loudness.
struct ChordTiming
{
  double columnSeconds = 0.25;  // every frame lasts this long; frame c starts at c * columnSeconds
  double columnDistance = 1.0;  // world units of ray per column (the matrix's x spacing): the
                                // modes' Distance and Length, and the Paper envelope's v
  double amplitude = 1.0;       // every note's A_i: notes are equally loud, a doubled key too
  double a4Hz = 440.0;          // equal temperament: a4 * 2^((key - 69) / 12)
};

/// One Mode per note: onset firstColumn * columnSeconds, duration columns * columnSeconds,
/// distance and length in columnDistance units, the equal-tempered frequency, the timing's
/// amplitude, and the degree of the key in `degreeKeys` (the mapping's key per degree, e.g.
/// MIDI_Keys), SilentDegree when absent. Same order as `notes`.
std::vector<Mode> ChordModes(
  const std::vector<ChordNote>& notes, const ChordTiming& timing, const std::vector<int>& degreeKeys);

/// How many frames have at least one voice.
int SoundingFrames(const std::vector<ChordFrame>& frames);

} // namespace sonicvolume

#endif
