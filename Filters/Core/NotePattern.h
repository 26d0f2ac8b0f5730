// SonicVolume core: musical queries (paper section 3.4.3, Fig. 5). Plain C++17, no VTK.
//
//   pattern text  ->  MIDI keys  ->  matched against the run-length encoded key sequence of a
//   scan ray (a modal area counts once however long it is). Keys from a .mid file come from
//   Filters/Audio/MidiFileReader.h.
//
// As in the paper only the key of each note counts: velocities and durations of the pattern
// are ignored. A pattern may also bound how long each matched run lasts ("C4{5,}": held at
// least 5 samples), the paper's "smooth/fast gradient changes detection".
//
// Keys of a ray outside 0..127 (the Silent key -1 of OutsideRange = Silent, a point that a
// probe line misses, a stray value of an existing key array) are "no note": they match no
// pattern note, and no match spans them.
#ifndef SonicVolume_NotePattern_h
#define SonicVolume_NotePattern_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sonicvolume
{

/// Whether a ray key is a note (0..127) rather than "no note".
inline bool IsNoteKey(int key)
{
  return key >= 0 && key <= 127;
}

// ---------------------------------------------------------------------------------------------
// Pattern text

/// MIDI key of one note name in scientific pitch notation: a letter A-G (either case), any
/// accidentals, then the octave (-1..9): "C4" = 60, "Bb3" = 58, "D#4" = 63, "Cb4" = 59,
/// "E#4" = 65, "C-1" = 0, "G9" = 127. Accidentals: '#' or U+266F (sharp), 'b' or U+266D
/// (flat), 'x' (double sharp), and their repetitions ("##", "bb", "#x", ...), at most 4
/// semitones either way. Returns false with a reason (no error position) for anything else,
/// including a key outside 0..127 ("G#9" = 128).
bool ParseNoteName(const std::string& token, int& key, std::string& reason);

/// How many samples one run matched by a pattern note may last: minimum .. maximum, both
/// inclusive. The default bounds nothing (every run of the note's key qualifies).
struct RunBounds
{
  static constexpr std::size_t NoMaximum = static_cast<std::size_t>(-1);
  std::size_t minimum = 1;
  std::size_t maximum = NoMaximum;

  bool Bounded() const { return this->minimum > 1 || this->maximum != NoMaximum; }
  bool Contains(std::size_t length) const
  {
    return length >= this->minimum && length <= this->maximum;
  }
  bool operator==(const RunBounds& o) const
  {
    return this->minimum == o.minimum && this->maximum == o.maximum;
  }
};

/// The largest bound a pattern may give (a scan has at most 2e9 samples, PatternScan.h).
constexpr std::size_t MaximumRunBound = 2000000000;

/// "{5,}", "{,2}", "{3,8}", "{4}"; empty for unbounded bounds.
std::string RunBoundsToString(const RunBounds& bounds);

/// Parses a note pattern: tokens separated by white space, commas or semicolons; each token is
/// a note name (see ParseNoteName) or a MIDI key number 0..127; both kinds may be mixed
/// ("C4 64, G4"). A token may end in run-length bounds in braces, in samples along the scan:
/// "C4{5,}" (at least 5), "C4{,2}" (at most 2), "C4{3,8}" (3 to 8), "C4{4}" (exactly 4);
/// commas and spaces inside the braces do not separate tokens. Returns false with a message
/// naming the token and its 1-based position:
///   "unknown note 'H4' at token 2 (character 4)"
///   "note 'C' at token 1 (character 1) has no octave: ..."
///   "MIDI key 200 at token 3 (character 7) is outside 0..127"
///   "run-length bounds '{3,1}' of 'C4{3,1}' at token 1 (character 1): ..."
///   "the pattern is empty: ..."
/// `keys` and `bounds` (one per key; unbounded for a note without braces) are cleared first.
bool ParseNotePattern(const std::string& text, std::vector<int>& keys,
  std::vector<RunBounds>& bounds, std::string& error);

/// The same for callers that take the keys only: bounds are checked, then not returned.
bool ParseNotePattern(const std::string& text, std::vector<int>& keys, std::string& error);

/// "60 64 67" and "C4 E4 G4" (KeyName of ScaleMapping.h; "-" for a key outside 0..127).
std::string KeysToString(const std::vector<int>& keys);
std::string KeysToNoteNames(const std::vector<int>& keys);

/// Merges consecutive repeated keys ("C4 C4 E4" -> "C4 E4"). Adjacent runs of a ray always
/// differ in key, so a repeated note could never match exactly or transposed; returns the
/// number of keys removed.
std::size_t CollapseRepeatedKeys(std::vector<int>& keys);

/// The same with the notes' run-length bounds (one per key, or empty for none): a merged note
/// lasts as long as the notes it replaces together, so its bounds are their sums ("C4{2,3}
/// C4{4}" -> "C4{6,7}"; an unbounded maximum stays unbounded), except that notes without
/// bounds merge into one note without bounds ("C4 C4" -> "C4", as without bounds).
std::size_t CollapseRepeatedKeys(std::vector<int>& keys, std::vector<RunBounds>& bounds);

// ---------------------------------------------------------------------------------------------
// Run-length encoding of a ray

/// One run of equal key along a ray: samples [begin, end).
struct KeyRun
{
  int key = 0;
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t Length() const { return this->end - this->begin; }
};

/// Run-length encodes keys[0..n). With minRun > 1, one-voxel flickers are ignored:
///   1. the plain runs of equal key are formed;
///   2. runs shorter than minRun samples are dropped;
///   3. neighbouring surviving runs of equal key are merged into one run that spans from the
///      first one's begin to the last one's end (the dropped samples between them included).
/// So "60 60 62 60 60" with minRun 2 is one run of 60 over all five samples, and
/// "60 60 62 64 64" is 60 over [0, 2) and 64 over [3, 5): the dropped sample belongs to no
/// run. Runs of "no note" keys are runs like any other (they are dropped when short, and a
/// surviving one separates matches). `runs` is cleared first. Linear in n.
void RunLengthEncode(const int* keys, std::size_t n, std::size_t minRun, std::vector<KeyRun>& runs);

/// Copies `rays` neighbouring rays of one-byte keys out of a grid into one block, ray after
/// ray: out[r * samples + j] = grid[r + j * sampleStride] (ray r is the r-th byte of each
/// row, sample j is row j). This is a transposition of a rays x samples block; it is done
/// 8 x 8 bytes at a time in registers, so each store writes eight samples of one ray instead
/// of one byte to each of eight rays (scattered one-byte stores dominated the query's time).
void GatherRays(const std::int8_t* grid, std::ptrdiff_t sampleStride, std::size_t samples,
  std::size_t rays, std::int8_t* out);

/// The same for one-byte keys (MIDI Field's MIDIKey, -1 for no note): the runs are equal to
/// those of the int keys of the same values. Ends of runs are found eight keys at a time.
void RunLengthEncode(
  const std::int8_t* keys, std::size_t n, std::size_t minRun, std::vector<KeyRun>& runs);

// ---------------------------------------------------------------------------------------------
// Matching over run keys

enum class MatchMode : int
{
  Exact = 0,     // run key i == pattern key i (within the tolerance)
  Transposed = 1 // the same intervals from any start key: run key i+1 - run key i ==
                 // pattern key i+1 - pattern key i (within the tolerance)
};

const char* MatchModeName(MatchMode mode);

/// One match: the runs [beginRun, endRun) of the encoded ray (endRun - beginRun = pattern
/// length).
struct RunMatch
{
  std::size_t beginRun = 0;
  std::size_t endRun = 0;
  bool operator==(const RunMatch& o) const
  {
    return this->beginRun == o.beginRun && this->endRun == o.endRun;
  }
};

/// A prepared pattern, matched against many rays. Configure once; Find is const and may run
/// on many threads at once.
///
/// Every occurrence is reported, overlapping ones included ("60 62 60" occurs twice in
/// "60 62 60 62 60"), in increasing beginRun. A match never contains a "no note" run.
///
/// Cost, for n runs and a pattern of m keys:
///  - tolerance 0 (exact or transposed): Knuth-Morris-Pratt, O(n + m). Transposed matching is
///    KMP over the interval (difference) sequences; a one-note transposed pattern matches
///    every note run.
///  - tolerance k > 0: per-note |key - pattern| <= k (exact) or per-interval
///    |interval - pattern interval| <= k (transposed). "Equal within k" is not transitive, so
///    KMP's failure function, which relies on transitivity of equality to shift the pattern,
///    would skip real matches. Instead bit-parallel Shift-And (Baeza-Yates and Gonnet): each
///    text symbol c has a precomputed mask of the pattern positions it is within k of, and
///    the state is a bit vector of the pattern prefixes that end at the current run. Exact
///    for any k; O(n * ceil(m / 64)) time, i.e. linear for patterns up to 64 notes, plus
///    O((span + 2k) * ceil(m / 64)) words of masks (span = the range of pattern keys or
///    intervals).
class NotePatternMatcher
{
public:
  /// Validates and precomputes. False with a message for an empty pattern, a pattern key
  /// outside 0..127, or a tolerance outside 0..127.
  bool Configure(const std::vector<int>& pattern, MatchMode mode, int tolerance, std::string& error);

  const std::vector<int>& Pattern() const { return this->Keys; }
  MatchMode Mode() const { return this->ModeValue; }
  int Tolerance() const { return this->Tol; }
  /// "KMP" or "Shift-And": the algorithm Find uses.
  const char* Algorithm() const { return this->UseShiftAnd ? "Shift-And" : "KMP"; }

  /// Run-length bounds, one per pattern key (after Configure, which clears them): a match
  /// then also needs run i to last within bounds[i]. False with a message when the count
  /// differs from the pattern's or a bound is empty (minimum above maximum, maximum 0).
  bool SetRunBounds(const std::vector<RunBounds>& bounds, std::string& error);
  /// Whether any note has bounds (then Find needs the run lengths).
  bool HasRunBounds() const { return !this->BoundsValue.empty(); }
  const std::vector<RunBounds>& Bounds() const { return this->BoundsValue; }

  /// Appends the matches in runKeys[0..n) (the keys of consecutive runs) to `matches`.
  /// runLengths[0..n): the runs' lengths in samples, tested against the run bounds when
  /// there are any (null: not tested). Matching stays that of the keys (KMP or Shift-And);
  /// each key match is then kept only when its runs last within the bounds, O(m) per key
  /// match.
  void Find(const int* runKeys, const std::size_t* runLengths, std::size_t n,
    std::vector<RunMatch>& matches) const;
  void Find(const int* runKeys, std::size_t n, std::vector<RunMatch>& matches) const
  {
    this->Find(runKeys, nullptr, n, matches);
  }
  void Find(const std::vector<int>& runKeys, std::vector<RunMatch>& matches) const
  {
    this->Find(runKeys.data(), nullptr, runKeys.size(), matches);
  }
  void Find(const std::vector<int>& runKeys, const std::vector<std::size_t>& runLengths,
    std::vector<RunMatch>& matches) const
  {
    this->Find(runKeys.data(), runLengths.data(), runKeys.size(), matches);
  }

private:
  void FindKeys(const int* keys, std::size_t n, std::vector<RunMatch>& matches) const;
  void FindKmp(const int* keys, std::size_t n, std::vector<RunMatch>& matches) const;
  void FindShiftAnd(const int* keys, std::size_t n, std::vector<RunMatch>& matches) const;

  std::vector<int> Keys;
  std::vector<RunBounds> BoundsValue; // one per key when any is bounded, else empty
  MatchMode ModeValue = MatchMode::Exact;
  int Tol = 0;
  bool Configured = false;
  bool UseShiftAnd = false;
  // The symbols matched: the pattern keys (exact) or its m-1 intervals (transposed).
  std::vector<int> Symbols;
  std::vector<std::size_t> Failure; // KMP failure function of Symbols
  // Shift-And: masks for text symbols MaskLow .. MaskLow + masks - 1, Words words each.
  std::vector<std::uint64_t> Masks;
  int MaskLow = 0;
  int MaskCount = 0;
  std::size_t Words = 0;
};

} // namespace sonicvolume

#endif
