/**
 * @class   vtkNotePatternQuery
 * @brief   Finds and highlights a note pattern in a field: the paper's musical queries.
 *
 * Paper section 3.4.3 and Fig. 5. Parallel scan rays cross the whole dataset; the keys along
 * each ray are run-length encoded (a modal area, a run of one key, counts once however long
 * it is) and the pattern is searched in the run keys. As in the paper only keys count:
 * velocities and durations of the pattern are ignored.
 *
 * Keys: by default (KeySource AUTO) an integer one-component array named "MIDIKey" (the
 * output of MIDI Field) is used as it is, and any other array is mapped to keys on the fly
 * with the shared vtkMIDIMapping (the same mapping as MIDI Field: scale, octaves, tonic, the
 * data's or a custom range, OutsideRange). MAP_SCALARS always maps; EXISTING_KEYS always
 * takes the array's values as keys (rounded to integers). A key outside 0..127 (the Silent
 * key -1) is "no note": it matches nothing and no match spans it.
 *
 * Pattern: text (PatternSource TEXT, the Pattern property: note names such as "C4 E4 G4",
 * "Bb3 D#4", or MIDI keys "60 64 67", mixed, separated by spaces, commas or semicolons) or
 * the note-on keys of a Standard MIDI File in time order (MIDI_FILE, PatternFile). With
 * Tolerance 0, repeated consecutive notes are merged (neighbouring runs never share a key,
 * so "C4 C4 E4" could never match) with a warning.
 *
 * Matching: EXACT keys or TRANSPOSED (the same intervals from any start key), each within
 * +-Tolerance semitones per note (exact) or per interval (transposed). MinimumRunLength > 1
 * ignores flickers: runs shorter than that many samples are dropped before matching and the
 * neighbours they separated merge when they share a key (see sonicvolume::RunLengthEncode).
 *
 * Run-length (gradient) queries, the paper's "smooth/fast gradient changes detection": a
 * pattern note may bound how many samples its run lasts, "C4{5,}" (at least 5), "C4{,2}" (at
 * most 2), "C4{3,8}", "C4{4}" (exactly 4); HeldAtLeast / HeldAtMost bound every note without
 * bounds of its own (0: none). A sample is a grid point (cell) of an X/Y/Z scan of image data
 * and one StepSize along a line scan; the length is that of the run as matched (after
 * MinimumRunLength, merged flickers included) and, distributed, of the run joined across
 * piece borders. The keys are matched as without bounds, then a match is kept when each of
 * its runs lasts within its note's bounds. ReportRunLengths adds the matched runs' lengths to
 * the match table.
 * All occurrences are found, overlapping ones included. Cost: linear in the number of
 * samples for the run-length encoding and the KMP match (tolerance 0); O(runs * ceil(m/64))
 * for the Shift-And match with a tolerance (m = pattern length). Rays run in parallel
 * (vtkSMPTools).
 *
 * Scans (ScanDirection):
 *  - X, Y (default, as in the paper's Fig. 5) or Z on vtkImageData: every grid line along the
 *    axis is a ray and every grid point (every cell, for cell data) one sample. Exact: no
 *    interpolation, no sample missed.
 *  - ARBITRARY on vtkImageData: parallel lines along Direction, RaySpacing apart, covering
 *    the data; samples every StepSize from where each line enters the grid. Point data is
 *    interpolated trilinearly (Interpolation TRILINEAR, then mapped) or taken from the
 *    nearest grid point (NEAREST; existing keys are always taken from the nearest point,
 *    since interpolated keys mean nothing); cell data from the containing cell.
 *  - any direction on other datasets: the same parallel lines, probed through a
 *    vtkStaticCellLocator (the dataset's own interpolation for point data, the containing
 *    cell for cell data; a sample outside every cell is "no note"). Accuracy: an area
 *    shorter than StepSize may be missed and a boundary is known to within StepSize.
 * With StepSize or RaySpacing 0 (default) they are chosen automatically: the smallest grid
 * spacing for image data; on other datasets the step is a quarter of the mean cell size
 * (bounds volume / cells)^(1/dim), the rule of Ray Sonification's fixed step, and the spacing
 * the mean point spacing (bounds volume / points)^(1/dim). SamplingInfo (and field data
 * NotePattern_Sampling) says what the last scan sampled.
 *
 * Outputs:
 *  0  the input plus an int array PatternMatch on the points (cells, for cell data): 0, or
 *     the id (1, 2, ...) of the match that covers it (the lowest id when matches overlap).
 *     A match covers the samples from the first sample of its first run to the last sample
 *     of its last run, the dropped flickers between them included. On line scans the
 *     highlighted point of a sample is its nearest grid point, or the point of its cell with
 *     the largest interpolation weight, or the cell for cell data. Field data:
 *     NotePattern_Keys (the pattern searched), NotePattern_NumberOfMatches, and the MIDI_*
 *     record of the mapping when the keys were mapped.
 *  1  the matches, vtkTable: MatchId, RayIndex, FirstSample, LastSample (sample indices
 *     along the ray), Start and End (3-vectors, world coordinates of those samples), Keys
 *     (the matched run keys, "60 64 67") and Notes ("C4 E4 G4"); with ReportRunLengths also
 *     RunLengths (the matched runs' lengths in samples, "3 12 3").
 *  2  the matched segments, vtkPolyData: one line from Start to End per match, cell data
 *     MatchId and RayIndex.
 *  3  the matched voxels, vtkPolyData: one box per match from Start to End grown by one grid
 *     spacing (half a spacing for cell data; one Step Size on other datasets), clipped to the
 *     data's bounds, cell data MatchId. For an X, Y or Z scan of image data that is the union
 *     of the cells touching the match's samples (what a threshold of PatternMatch keeps), made
 *     from the matches alone (the Sonification dock shows it: a threshold reads every cell).
 * Match ids follow the rays in order (ray index: the first of the two other axes runs
 * fastest), then the position along the ray.
 *
 * Messages: a pattern error (a malformed token with its position, an empty pattern, an
 * unreadable .mid file) is an error; a pattern with more notes than any ray has runs gives
 * no match and a warning.
 *
 * Distributed runs (a global controller with several processes): each rank samples the rays
 * of the whole scan (the whole extent of image data, the whole bounds of other datasets)
 * where its piece holds them; a ray held whole is matched there, the parts of a ray that
 * crosses pieces are kept as plain runs, which rank 0 joins across the piece borders and
 * matches; every rank gets the matches back (SonicQueryParallel.h
 * says why runs are exchanged rather than pieces requested along the scan). So a pattern that
 * straddles piece borders is found, and the matches, ids, counts and PatternMatch are those of
 * a serial run, for any piece layout and scan direction; outputs 1 to 3 are made on rank 0
 * (the other ranks' are empty), each rank marks its own piece. Caveats: on other datasets the
 * automatic step counts points a piece shares with another once only when vtkGhostType marks
 * them as duplicates, and a sample on a border may highlight another copy of a shared point
 * (the pieces' cells there may differ); a distributed scan does not stop on an abort.
 */
#ifndef vtkNotePatternQuery_h
#define vtkNotePatternQuery_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array>  // for std::array
#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkMIDIMapping;
namespace sonicvolume
{
namespace adapter
{
class MappingHolder;
}
}

class SONICVOLUMEFILTERS_EXPORT vtkNotePatternQuery : public vtkDataSetAlgorithm
{
public:
  static vtkNotePatternQuery* New();
  vtkTypeMacro(vtkNotePatternQuery, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum KeySources
  {
    AUTO = 0,
    MAP_SCALARS = 1,
    EXISTING_KEYS = 2
  };
  enum PatternSources
  {
    TEXT = 0,
    MIDI_FILE = 1
  };
  enum MatchModes
  {
    EXACT = 0,
    TRANSPOSED = 1
  };
  enum ScanDirections
  {
    X = 0,
    Y = 1,
    Z = 2,
    ARBITRARY = 3
  };
  enum Interpolations
  {
    NEAREST = 0,
    TRILINEAR = 1
  };

  ///@{
  /// The mapping settings, shared with MIDI Field (used when the keys are mapped). Never null.
  void SetMapping(vtkMIDIMapping* mapping);
  vtkMIDIMapping* GetMapping();
  ///@}

  ///@{
  /// AUTO (default): an integer one-component array named MIDIKey is used as keys, any other
  /// array is mapped. MAP_SCALARS: always map. EXISTING_KEYS: the array's values are keys.
  vtkSetClampMacro(KeySource, int, AUTO, EXISTING_KEYS);
  vtkGetMacro(KeySource, int);
  ///@}

  ///@{
  /// TEXT (default): the Pattern string. MIDI_FILE: the note-on keys of PatternFile.
  vtkSetClampMacro(PatternSource, int, TEXT, MIDI_FILE);
  vtkGetMacro(PatternSource, int);
  vtkSetStdStringFromCharMacro(Pattern);
  vtkGetCharFromStdStringMacro(Pattern);
  vtkSetStdStringFromCharMacro(PatternFile);
  vtkGetCharFromStdStringMacro(PatternFile);
  ///@}

  ///@{
  /// EXACT (default) or TRANSPOSED; Tolerance in semitones (0..127, default 0) per note or
  /// per interval; MinimumRunLength in samples (1..64, clamped as the XML states; default 1:
  /// every run counts).
  vtkSetClampMacro(MatchMode, int, EXACT, TRANSPOSED);
  vtkGetMacro(MatchMode, int);
  vtkSetClampMacro(Tolerance, int, 0, 127);
  vtkGetMacro(Tolerance, int);
  vtkSetClampMacro(MinimumRunLength, int, 1, 64); // the XML's range
  vtkGetMacro(MinimumRunLength, int);
  ///@}

  ///@{
  /// Run-length (gradient) queries: every pattern note without {..} bounds of its own must
  /// be held at least HeldAtLeast and at most HeldAtMost samples (0, the default: no bound).
  /// Not clamped: a negative value or HeldAtLeast above HeldAtMost is a pattern error.
  vtkSetMacro(HeldAtLeast, int);
  vtkGetMacro(HeldAtLeast, int);
  vtkSetMacro(HeldAtMost, int);
  vtkGetMacro(HeldAtMost, int);
  /// Adds the RunLengths column (each matched note's run length) to the match table.
  vtkSetMacro(ReportRunLengths, bool);
  vtkGetMacro(ReportRunLengths, bool);
  vtkBooleanMacro(ReportRunLengths, bool);
  ///@}

  ///@{
  /// X, Y (default) or Z grid lines, or ARBITRARY lines along Direction (default 0 1 0).
  vtkSetClampMacro(ScanDirection, int, X, ARBITRARY);
  vtkGetMacro(ScanDirection, int);
  vtkSetVector3Macro(Direction, double);
  vtkGetVector3Macro(Direction, double);
  ///@}

  ///@{
  /// Line scans: sample step and distance between neighbouring lines, in world units
  /// (0 = automatic, the default); Interpolation of point data on image data (TRILINEAR,
  /// default, or NEAREST).
  vtkSetClampMacro(StepSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(StepSize, double);
  vtkSetClampMacro(RaySpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(RaySpacing, double);
  vtkSetClampMacro(Interpolation, int, NEAREST, TRILINEAR);
  vtkGetMacro(Interpolation, int);
  ///@}

  /// Results of the last execution: matches, rays, the most runs on one ray, and the
  /// pattern searched ("60 64 67" and "C4 E4 G4", the latter with any run-length bounds,
  /// "C4 E4{5,} G4").
  vtkGetMacro(NumberOfMatches, vtkIdType);
  vtkGetMacro(NumberOfRays, vtkIdType);
  vtkGetMacro(MaximumRunsPerRay, vtkIdType);
  const char* GetPatternKeys() { return this->PatternKeys.c_str(); }
  const char* GetPatternNotes() { return this->PatternNotes.c_str(); }

  /// Why the current pattern properties cannot be searched ("unknown note 'H4' at token 2",
  /// an unreadable .mid, ...), the core parser's own message; empty when they can. Parsed on
  /// demand from the properties (cheap: the pattern only), so a GUI can show the error next
  /// to the pattern field in client-server too, through an information property.
  const char* GetPatternError();
  /// What the last scan sampled along its lines ("grid points along Y", or the step, the line
  /// spacing and how values are taken); field data NotePattern_Sampling holds it too.
  const char* GetSamplingInfo() { return this->SamplingInfo.c_str(); }

  /// Includes the mapping's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkNotePatternQuery();
  ~vtkNotePatternQuery() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // With the mapping's RangeOverTime: asks for each time step in turn (SonicTimeRangeSweep.h).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkNotePatternQuery(const vtkNotePatternQuery&) = delete;
  void operator=(const vtkNotePatternQuery&) = delete;

  // The mapping, held as in every mapped filter (SonicMappingHolder.h).
  std::unique_ptr<sonicvolume::adapter::MappingHolder> Mapping;
  int KeySource = AUTO;
  int PatternSource = TEXT;
  std::string Pattern = "C4 E4 G4";
  std::string PatternFile;
  int MatchMode = EXACT;
  int Tolerance = 0;
  int MinimumRunLength = 1;
  int HeldAtLeast = 0;
  int HeldAtMost = 0;
  bool ReportRunLengths = false;
  int ScanDirection = Y;
  double Direction[3] = { 0.0, 1.0, 0.0 };
  double StepSize = 0.0;
  double RaySpacing = 0.0;
  int Interpolation = TRILINEAR;

  vtkIdType NumberOfMatches = 0;
  vtkIdType NumberOfRays = 0;
  vtkIdType MaximumRunsPerRay = 0;
  std::string PatternKeys;
  std::string PatternNotes;
  std::string PatternError; // holds GetPatternError()'s text
  std::string SamplingInfo; // holds GetSamplingInfo()'s text

  // The last PatternMatch array, reused while no one else holds it (a new pattern on a large
  // field then pays no fresh memory), and the samples it marked, as runs (first id, stride,
  // count), so that only those are cleared; MarksAllDirty when they were not recorded.
  vtkSmartPointer<vtkDataArray> KeptMarks;
  std::vector<std::array<vtkIdType, 3>> MarkedRuns;
  bool MarksAllDirty = true;
};

#endif
