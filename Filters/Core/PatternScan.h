// SonicVolume core: the orchestration of a musical query (paper section 3.4.3, Fig. 5).
// Plain C++17, no VTK.
//
//   settings -> PreparedPattern (keys, matcher, warnings)
//   scan geometry: grid lines of a regular grid (GridLineScan) or parallel lines along any
//                  direction covering a box (ScanLineSet, clipped with ClipLineToBox)
//   per ray: keys -> runs (RunLengthEncode) -> matches (NotePatternMatcher) -> FoundMatch
//            records, per thread (RayMatchCollector), gathered in PatternScanResults
//   outputs: match ids in ray order, the samples each match covers (MarkMatches)
//
// The VTK adapter (vtkNotePatternQuery) reads the keys of the field's samples and runs the
// rays on its threads; everything else is here.
#ifndef SonicVolume_PatternScan_h
#define SonicVolume_PatternScan_h

#include "NotePattern.h"
#include "ScaleMapping.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace sonicvolume
{

// ---------------------------------------------------------------------------------------------
// The pattern

/// What the pattern is and how it is matched (the query's properties).
struct PatternQuerySettings
{
  bool fromMidiFile = false; // the note-on keys of `file` rather than `text`
  std::string text;
  std::string file;
  // What the caller read from `file` (the core reads no files; Filters/Audio/MidiFileReader.h
  // does): its keys, or false and the reader's message.
  bool fileReadable = false;
  std::vector<int> fileKeys;
  std::string fileError;
  MatchMode mode = MatchMode::Exact;
  int tolerance = 0;        // semitones per note (exact) or per interval (transposed)
  int minimumRunLength = 1; // runs shorter than this many samples are dropped
  // Run-length bounds (samples) for every note without bounds of its own ("C4{5,}" in the
  // text); 0 = no bound. Lengths are those of the runs after minimumRunLength.
  int heldAtLeast = 0;
  int heldAtMost = 0;
  bool reportRunLengths = false; // record each matched run's length (FoundMatch, the pool)
};

/// A pattern ready to be searched for.
struct PreparedPattern
{
  std::vector<int> keys; // after merging repeated notes (tolerance 0)
  NotePatternMatcher matcher; // with the run-length bounds, if any
  std::size_t minRun = 1;
  bool recordRunLengths = false; // MatchPool::lengths is filled
  /// Whether matching needs each run's length (bounds or their report).
  bool NeedsRunLengths() const { return this->recordRunLengths || this->matcher.HasRunBounds(); }
};

/// "C4{5,} E4 G4{,2}": the notes with their bounds, as ParseNotePattern reads them.
std::string PatternWithBounds(const std::vector<int>& keys, const std::vector<RunBounds>& bounds);

/// Takes the keys (parsed text, or the keys read from the .mid file), merges repeated notes when the tolerance is 0 and configures the
/// matcher. Warnings (full sentences) are appended to `warnings`, also on failure; on failure
/// returns false with a full sentence in `error`.
bool PreparePattern(const PatternQuerySettings& settings, PreparedPattern& pattern,
  std::vector<std::string>& warnings, std::string& error);

/// The warning when no ray had as many runs as the pattern has notes (empty: none).
std::string TooFewRunsWarning(std::size_t patternNotes, std::int64_t maximumRunsPerRay);

// ---------------------------------------------------------------------------------------------
// Keys of samples

/// How a field value becomes a key: an existing key (rounded) or the mapping's key of its
/// degree. A value that maps to no note (or an existing key of no sensible size) is SilentKey.
struct KeyRule
{
  bool existing = false;
  int component = 0;
  const ScaleMapping* mapping = nullptr;
  const int* degreeKeys = nullptr; // mapping->Keys().data()

  int FromValue(double f) const
  {
    if (this->existing)
    {
      // Keys are integers; a value that is no number of a sensible size is no note.
      return (f > -1.0e6 && f < 1.0e6) ? static_cast<int>(std::lround(f)) : SilentKey;
    }
    const int d = this->mapping->Degree(f);
    return d < 0 ? SilentKey : this->degreeKeys[d];
  }

  /// An existing integer key without a detour through double: the same rule as FromValue.
  template <typename IntT>
  static int FromInteger(IntT v)
  {
    static_assert(std::is_integral<IntT>::value, "integer keys only");
    if constexpr (sizeof(IntT) == 1)
    {
      return static_cast<int>(v);
    }
    else
    {
      return (v > IntT(-1000000) || !std::is_signed<IntT>::value) && v < IntT(1000000)
        ? static_cast<int>(v)
        : SilentKey;
    }
  }
};

// ---------------------------------------------------------------------------------------------
// Scan geometry

/// Rays of one scan share these limits: beyond them the request is an error, not a hang.
constexpr double MaximumScanSamples = 2.0e9;
constexpr double MaximumScanLines = 1.0e8;

/// The grid lines of a regular grid along one axis: every line one ray, every grid point (or
/// cell, for cell data) one sample. Samples are numbered i + j dims[0] + k dims[0] dims[1].
/// Ray r has (index along u, index along v) = (r % dims[u], r / dims[u]); u is the faster of
/// the two other axes.
struct GridLineScan
{
  int axis = 1;
  int u = 0;
  int v = 2;
  std::int64_t dims[3] = { 1, 1, 1 };   // samples per axis
  std::int64_t stride[3] = { 1, 1, 1 }; // sample-id step per axis

  /// pointDims: grid points per axis; cells: sample the cells instead (at least one per axis).
  static GridLineScan Make(const std::int64_t pointDims[3], bool cells, int axis);

  std::int64_t NumberOfRays() const { return this->dims[this->u] * this->dims[this->v]; }
  std::int64_t SamplesPerRay() const { return this->dims[this->axis]; }
  /// The sample id of sample 0 of a ray; sample s is Base + s * stride[axis].
  std::int64_t Base(std::int64_t ray) const
  {
    return (ray % this->dims[this->u]) * this->stride[this->u] +
      (ray / this->dims[this->u]) * this->stride[this->v];
  }
  /// The (i, j, k) sample index of sample `sample` of ray `ray`.
  void SampleIndex(std::int64_t ray, std::int64_t sample, std::int64_t ijk[3]) const;
};

/// Parallel lines along `dir`, `spacing` apart, covering a box: line (iu, iv) is
/// center + ou(iu) u + ov(iv) v + t dir with |t| <= halfLength, line = iu + iv nu.
struct ScanLineSet
{
  double dir[3] = { 0, 0, 1 };
  double u[3] = { 1, 0, 0 };
  double v[3] = { 0, 1, 0 };
  double center[3] = { 0, 0, 0 };
  double spacing = 1.0;
  double step = 1.0;
  std::int64_t nu = 0;
  std::int64_t nv = 0;
  double halfLength = 0.0; // |t| <= halfLength covers the box

  std::int64_t NumberOfLines() const { return this->nu * this->nv; }
  /// An upper bound of the samples of one line.
  double SamplesPerLine() const { return 2.0 * this->halfLength / this->step + 1.0; }
  void Origin(std::int64_t line, double p[3]) const;
};

/// Lines at center + (i - (N-1)/2) spacing, N = floor(2 h / spacing) + 1 per side (h: the
/// half-extent of the box projected on u or v), so an axis-aligned scan of a grid hits its
/// grid lines. u is perpendicular to the direction, built from the axis least aligned with it;
/// v = dir x u. False when the direction is zero or not finite.
bool MakeScanLines(const double direction[3], const double bounds[6], double spacing,
  double step, ScanLineSet& lines);

/// What a line scan is asked for; StepSize or RaySpacing 0 means `automatic`.
struct ScanLineSettings
{
  double direction[3] = { 0, 1, 0 };
  double stepSize = 0.0;
  double raySpacing = 0.0;
};

/// MakeScanLines with the automatic step and spacing filled in, refused (false with a full
/// sentence in `error`) for a zero or non-finite direction or a scan beyond
/// MaximumScanLines / MaximumScanSamples.
bool PlanScanLines(const ScanLineSettings& settings, const double bounds[6], double automatic,
  ScanLineSet& lines, std::string& error);
/// The same with separate automatic values for the step along a line and the spacing between
/// lines (other datasets: a quarter of the mean cell size along, the mean point spacing across).
bool PlanScanLines(const ScanLineSettings& settings, const double bounds[6],
  double automaticStep, double automaticSpacing, ScanLineSet& lines, std::string& error);

/// The automatic step of a regular grid: its smallest spacing along an axis with more than one
/// point (1 for a single point).
double SmallestGridSpacing(const double spacing[3], const int dims[3]);

/// The automatic step of any dataset: (volume of the non-flat bounds / points)^(1 / their
/// dimension); 1 for a point, the largest extent when that is no positive number.
double MeanPointSpacing(const double bounds[6], double numberOfPoints);

/// The mean size of a dataset's cells, (volume of the non-flat bounds / cells)^(1 / their
/// dimension) (MeanPointSpacing's estimate with cells): the automatic step of line scans of
/// other datasets is a quarter of it, the rule of Ray Sonification's fixed step.
double MeanCellSize(const double bounds[6], double numberOfCells);

/// Where the line p + t d, |t| <= halfLength, crosses the box: exactly (ClipLineToBox), or,
/// for a line that only grazes a face, with `slack` added on each side. Returns the number of
/// samples t0 + s step, s = 0 .. floor((t1 - t0) / step), and t0; 0 when the line misses.
std::size_t ClipScanLine(const double p[3], const double d[3], const double bounds[6],
  double halfLength, double step, double slack, double& t0);

/// Sampling a regular grid in index space (x in 0 .. pointDims - 1 per axis).
struct GridSampling
{
  std::int64_t pointDims[3] = { 1, 1, 1 };
  bool cells = false;

  /// The nearest grid point, or the containing cell for cell data, clamped into the grid.
  std::int64_t NearestId(const double x[3]) const;

  /// The trilinear interpolant of the point values at x (flat axes are not interpolated);
  /// valueAt(point id) gives a point's value.
  template <typename ValueAt>
  double Trilinear(const double x[3], const ValueAt& valueAt) const
  {
    const std::int64_t* pd = this->pointDims;
    std::int64_t b[3];
    double f[3];
    for (int c = 0; c < 3; ++c)
    {
      if (pd[c] < 2)
      {
        b[c] = 0;
        f[c] = 0.0;
        continue;
      }
      b[c] = std::min(
        std::max<std::int64_t>(static_cast<std::int64_t>(std::floor(x[c])), 0), pd[c] - 2);
      f[c] = std::min(std::max(x[c] - double(b[c]), 0.0), 1.0);
    }
    double value = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      double w = 1.0;
      std::int64_t id = 0;
      std::int64_t st = 1;
      bool skip = false;
      for (int c = 0; c < 3; ++c)
      {
        const int bit = (corner >> c) & 1;
        if (bit && pd[c] < 2)
        {
          skip = true;
          break;
        }
        w *= bit ? f[c] : 1.0 - f[c];
        id += (b[c] + bit) * st;
        st *= pd[c];
      }
      if (!skip && w != 0.0)
      {
        value += w * valueAt(id);
      }
    }
    return value;
  }
};

// ---------------------------------------------------------------------------------------------
// Matching rays and gathering the matches

/// One match found on one ray. firstSample..lastSample are inclusive sample indices along the
/// ray. The matched run keys (as many as the pattern has notes) and, for line scans, the ids
/// to highlight (one per sample, -1 for none) live in the pool of the thread that found it:
/// a plain struct keeps millions of matches cheap to gather and sort.
struct FoundMatch
{
  std::int64_t ray = 0;
  std::int64_t firstSample = 0;
  std::int64_t lastSample = 0;
  double start[3] = { 0, 0, 0 }; // world coordinates of firstSample and lastSample
  double end[3] = { 0, 0, 0 };
  std::size_t keyOffset = 0;
  std::size_t markOffset = 0;
  int pool = 0;
};

struct MatchPool
{
  std::vector<int> keys;
  std::vector<std::int64_t> lengths; // the runs' lengths, at keyOffset too (recordRunLengths)
  std::vector<std::int64_t> marks;
};

/// The work space of one thread: encodes and matches rays, keeps what it found.
class RayMatchCollector
{
public:
  /// A grid-line ray: positions and marks are derived from the ray index later.
  void MatchRay(const PreparedPattern& pattern, const int* keys, std::size_t n, std::int64_t ray);
  void MatchRay(
    const PreparedPattern& pattern, const std::int8_t* keys, std::size_t n, std::int64_t ray);
  /// A scan line p0 + t dir: t[s] is the parameter of sample s, marks[s] the id to highlight.
  void MatchLine(const PreparedPattern& pattern, const int* keys, std::size_t n,
    std::int64_t line, const double* t, const double p0[3], const double dir[3],
    const std::int64_t* marks);
  /// A ray given as its plain runs (maximal runs of equal key covering all its samples, as
  /// CombinePieceRuns makes them): MinimumRunLength applied, then matched as MatchRay would
  /// match the keys they encode. Positions and marks are the caller's.
  void MatchRuns(const PreparedPattern& pattern, const std::vector<KeyRun>& plainRuns, std::int64_t ray);

  std::int64_t maxRuns = 0; // the most runs on one ray
  std::deque<FoundMatch> found; // a deque: growing never copies what was found
  MatchPool pool;

private:
  template <typename KeyT>
  void Match(const PreparedPattern& pattern, const KeyT* keys, std::size_t n, std::int64_t ray,
    const double* t, const double* p0, const double* dir, const std::int64_t* marks);
  // Matches this->Runs (encoded with the pattern's minimum run length).
  void MatchEncoded(const PreparedPattern& pattern, std::int64_t ray, const double* t,
    const double* p0, const double* dir, const std::int64_t* marks);

  std::vector<KeyRun> Runs;
  std::vector<int> RunKeys;
  std::vector<std::size_t> RunLengths; // filled when the pattern NeedsRunLengths
  std::vector<RunMatch> Matches;
};

/// The matches of a whole scan (of one piece).
struct PatternScanResults
{
  std::int64_t numberOfRays = 0;
  double lineStep = 0.0;    // line scans: the step along each line (0 for grid-line scans)
  double lineSpacing = 0.0; // and the spacing between lines
  std::int64_t maxRuns = 0;
  bool stopped = false;
  std::deque<FoundMatch> found; // in ray order after SortInOrder
  std::vector<MatchPool> pools; // FoundMatch::pool indexes these

  /// Takes over what a thread found (the collector is left empty).
  void Collect(RayMatchCollector& collector);
  /// Match ids follow the rays in order, then the position along the ray.
  void SortInOrder();
  const int* KeysOf(const FoundMatch& f) const { return this->pools[f.pool].keys.data() + f.keyOffset; }
  /// The matched runs' lengths; only when the pattern recorded them.
  const std::int64_t* LengthsOf(const FoundMatch& f) const
  {
    return this->pools[f.pool].lengths.data() + f.keyOffset;
  }
  const std::int64_t* MarksOf(const FoundMatch& f) const
  {
    return this->pools[f.pool].marks.data() + f.markOffset;
  }
};

/// Runs rays [0, n): in up to 10 batches (when `samples`, the scan's size, exceeds 2^22), each
/// handed to runRange(begin, end) (the caller's threads); after each batch progress(fraction
/// done) is asked whether to go on. Returns false when it said stop.
bool RunInBatches(std::int64_t n, double samples,
  const std::function<void(std::int64_t, std::int64_t)>& runRange,
  const std::function<bool(double)>& progress);

// ---------------------------------------------------------------------------------------------
// Distributed scans: each piece gives the samples it holds, as plain runs

/// A sample this piece cannot give (outside it): not a key, and not "no note" either, since
/// another piece may hold it. Only in int keys.
constexpr int UnknownKey = -2147483647 - 1;

/// MinimumRunLength on plain runs (maximal runs of equal key): the runs RunLengthEncode with
/// `minRun` gives for the keys they encode (short runs dropped, equal neighbours merged).
void FilterRuns(const std::vector<KeyRun>& plainRuns, std::size_t minRun, std::vector<KeyRun>& runs);

/// The plain runs of the samples one piece holds, in the whole scan's ray and sample numbers:
/// segments (ray, first sample, number of runs) and their runs (key, length), flat for the
/// controller's gather.
struct PieceRuns
{
  std::vector<std::int64_t> segments; // ray, first sample, runs: three per segment
  std::vector<std::int64_t> runs;     // key, length: two per run
  std::vector<std::int64_t> complete; // rays a piece held whole and matched itself

  /// Samples first .. first + n - 1 of `ray` have keys[0 .. n); UnknownKey samples are left
  /// out (they end a segment).
  template <typename KeyT>
  void Add(std::int64_t ray, std::int64_t first, const KeyT* keys, std::size_t n);
  /// Appends another piece's (or thread's) runs.
  void Append(const PieceRuns& other);
};

/// The pieces' runs of one whole scan (the PieceRuns of every piece, appended in piece order)
/// made into every ray's plain runs and matched (MatchRuns) into `results`, rays in order:
/// where pieces overlap (the points they share) the first piece given wins; samples no piece
/// holds are "no note" (outside the data, as in a serial scan). samplesOf(ray): the ray's
/// samples in the whole scan (0: the ray misses the data and is skipped, as serially). Linear
/// in the runs and rays, one thread. Rays listed in all.complete were matched by a piece
/// that held them whole: they are skipped (another piece's part of them would be incomplete).
void MatchPieceRuns(const PreparedPattern& pattern, const PieceRuns& all, std::int64_t numberOfRays,
  const std::function<std::int64_t(std::int64_t)>& samplesOf, PatternScanResults& results);

// ---------------------------------------------------------------------------------------------
// Highlighting the matches

/// Samples marked along one grid line: first id, stride, count.
struct MarkedRun
{
  std::int64_t first = 0;
  std::int64_t stride = 1;
  std::int64_t count = 0;
};

struct MarkSummary
{
  std::int64_t markedSamples = 0; // samples given an id
  std::int64_t largestId = 0;     // the largest id written
};

/// Writes the match id (1, 2, ... in the results' order) into marks[0 .. numberOfSamples) at
/// the samples each match covers; a sample keeps the first (lowest) id that reaches it and
/// samples already non-zero are left alone. Grid-line scans (grid non-null) mark along the
/// grid lines and append the runs marked to `runs`; line scans mark their recorded ids
/// (out-of-range ids skipped). MarkT: uint8_t, uint16_t or int.
template <typename MarkT>
MarkSummary MarkMatches(const PatternScanResults& results, const GridLineScan* grid,
  MarkT* marks, std::int64_t numberOfSamples, std::vector<MarkedRun>& runs);

} // namespace sonicvolume

#endif
