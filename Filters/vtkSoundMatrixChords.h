/**
 * @class   vtkSoundMatrixChords
 * @brief   Plays a sound matrix (Ray Sonification output 3) as chords: the parallel rays' notes
 *          at each time step sound together.
 *
 * The paper's future work (issue 16): "more complex mappings to music entities such as chords
 * that are based on several rays shooting". Input: vtkImageData of C columns x R rows (the sound
 * matrix of NumberOfRays > 1) with point data MIDIKey (-1 silent) and, ideally, the field data
 * MIDI_* of the mapping (MIDI_A4Frequency for the tuning, MIDI_Keys for the scale degrees).
 *
 * Frame c sounds the keys of the chosen rays (RaySelection ALL_RAYS, EVERY_KTH_RAY with
 * RayStride, or RAY_LIST with RayList) at column c: a key held by several rays sounds once, at
 * most VoiceLimit keys sound (VoicePriority: the first chosen rays, or an even spread across
 * them). With HoldNotes (default) a key kept by the same ray over consecutive columns is one
 * note lasting those columns, otherwise every frame strikes its chord anew. Every note has the
 * same amplitude NoteAmplitude (a doubled key is not louder); the notes are modes of the core
 * synthesiser (Filters/Core/SoundMatrixChords.h, ModalSynth.h) with Ray Sonification's
 * envelopes and normalisation. Time: TOTAL_DURATION (default, 5 s, Ray Sonification's default:
 * the chords keep time with the ray's own audio) or COLUMN_DURATION seconds per column.
 *
 * Outputs:
 *  0  audio, vtkTable: Time (double, s) and Mono (float); field data SampleRate, Timbre,
 *     GMProgram (and the input's MIDI_* arrays): what the audio writers, the player and Spectrogram take.
 *  1  the chords, vtkTable, one row per column: Column, Onset, Duration, NumberOfNotes,
 *     Keys ("60 64 67", ascending), Notes ("C4 E4 G4"), Rays (the ray each key comes from).
 *  2  the notes as modes, vtkTable in Ray Sonification's output-2 layout (RayIndex, Distance,
 *     Length, Onset, Duration, ScaleDegree, MIDIKey, Frequency, Amplitude, Note, GMProgram), so
 *     the MIDI File Writer exports the chords (a track per ray) with the Timbre's program.
 *
 * Errors: no MIDIKey point array, not a 2-D image, a bad ray choice (empty, a ray that does
 * not exist), a silent matrix or silent chosen rays, audio beyond MaximumDuration. A 1-row
 * matrix is a warning (one ray is a melody, not a chord) and still plays.
 */
#ifndef vtkSoundMatrixChords_h
#define vtkSoundMatrixChords_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

#include <string> // for std::string

class SONICVOLUMEFILTERS_EXPORT vtkSoundMatrixChords : public vtkAlgorithm
{
public:
  static vtkSoundMatrixChords* New();
  vtkTypeMacro(vtkSoundMatrixChords, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum TimeModes
  {
    COLUMN_DURATION = 0,
    TOTAL_DURATION = 1
  };
  enum RaySelections
  {
    ALL_RAYS = 0,
    EVERY_KTH_RAY = 1,
    RAY_LIST = 2
  };
  enum VoicePriorities
  {
    RAY_ORDER = 0,
    EVEN_SPREAD = 1
  };
  // The same values as vtkRaySonification's.
  enum Envelopes
  {
    EXPONENTIAL_IN_TIME = 0,
    NON_OVERLAPPING = 1,
    PAPER = 2
  };
  enum Normalizations
  {
    PEAK = 0,
    LIMIT = 1
  };

  /// Sets the input matrix directly (without a pipeline connection).
  void SetInputData(vtkDataObject* input) { this->SetInputDataInternal(0, input); }

  ///@{
  /// TOTAL_DURATION (default): the C columns last TotalDuration seconds (default 5);
  /// COLUMN_DURATION: each column lasts ColumnDuration seconds (default 0.25).
  vtkSetClampMacro(TimeMode, int, COLUMN_DURATION, TOTAL_DURATION);
  vtkGetMacro(TimeMode, int);
  vtkSetMacro(ColumnDuration, double);
  vtkGetMacro(ColumnDuration, double);
  vtkSetMacro(TotalDuration, double);
  vtkGetMacro(TotalDuration, double);
  ///@}

  ///@{
  /// Which rays sound: ALL_RAYS (default), EVERY_KTH_RAY (rays 0, k, 2k, ... with k =
  /// RayStride, default 2) or RAY_LIST (RayList, e.g. "0 3 5"; its order is the priority).
  vtkSetClampMacro(RaySelection, int, ALL_RAYS, RAY_LIST);
  vtkGetMacro(RaySelection, int);
  vtkSetMacro(RayStride, int);
  vtkGetMacro(RayStride, int);
  vtkSetStdStringFromCharMacro(RayList);
  vtkGetCharFromStdStringMacro(RayList);
  ///@}

  ///@{
  /// At most VoiceLimit distinct keys per frame (default 0: no limit). VoicePriority: RAY_ORDER
  /// (default; the first chosen rays) or EVEN_SPREAD (the outermost rays and an even spread
  /// between them).
  vtkSetMacro(VoiceLimit, int);
  vtkGetMacro(VoiceLimit, int);
  vtkSetClampMacro(VoicePriority, int, RAY_ORDER, EVEN_SPREAD);
  vtkGetMacro(VoicePriority, int);
  ///@}

  ///@{
  /// Hold a key kept by a ray over consecutive columns as one note (default on); off: every
  /// column re-strikes its chord.
  vtkSetMacro(HoldNotes, bool);
  vtkGetMacro(HoldNotes, bool);
  vtkBooleanMacro(HoldNotes, bool);
  ///@}

  ///@{
  /// Amplitude of every note (default 1, Ray Sonification's InitialAmplitude); the
  /// normalisation keeps the sum in range.
  vtkSetMacro(NoteAmplitude, double);
  vtkGetMacro(NoteAmplitude, double);
  ///@}

  ///@{
  /// As Ray Sonification's: SampleRate (default 48000), Envelope (default NON_OVERLAPPING),
  /// DecayLevel, Attack, Release, Normalization (default LIMIT), PeakLevel (default 0.891,
  /// -1 dBFS), MaximumDuration (seconds, default 1200).
  vtkSetMacro(SampleRate, double);
  vtkGetMacro(SampleRate, double);
  vtkSetClampMacro(Envelope, int, EXPONENTIAL_IN_TIME, PAPER);
  vtkGetMacro(Envelope, int);
  vtkSetMacro(DecayLevel, double);
  vtkGetMacro(DecayLevel, double);
  vtkSetMacro(Attack, double);
  vtkGetMacro(Attack, double);
  vtkSetMacro(Release, double);
  vtkGetMacro(Release, double);
  vtkSetClampMacro(Normalization, int, PEAK, LIMIT);
  vtkGetMacro(Normalization, int);
  vtkSetMacro(PeakLevel, double);
  vtkGetMacro(PeakLevel, double);
  vtkSetMacro(MaximumDuration, double);
  vtkGetMacro(MaximumDuration, double);
  ///@}

  ///@{
  /// The instrument every note sounds as, as in Ray Sonification (Filters/Core/Timbre.h): SINE
  /// (default), HARMONIC, BAR, BELL. Field data Timbre and GMProgram on output 0 and a
  /// GMProgram column on output 2 (what the MIDI File Writer writes) record it.
  enum Timbres
  {
    SINE = 0,
    HARMONIC = 1,
    BAR = 2,
    BELL = 3
  };
  vtkSetMacro(Timbre, int); // checked by RequestData: other values are an error
  vtkGetMacro(Timbre, int);
  ///@}

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkSoundMatrixChords();
  ~vtkSoundMatrixChords() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

private:
  vtkSoundMatrixChords(const vtkSoundMatrixChords&) = delete;
  void operator=(const vtkSoundMatrixChords&) = delete;

  int TimeMode = TOTAL_DURATION;
  double ColumnDuration = 0.25;
  double TotalDuration = 5.0;
  int RaySelection = ALL_RAYS;
  int RayStride = 2;
  std::string RayList;
  int VoiceLimit = 0;
  int VoicePriority = RAY_ORDER;
  bool HoldNotes = true;
  double NoteAmplitude = 1.0;
  double SampleRate = 48000.0;
  int Envelope = NON_OVERLAPPING;
  double DecayLevel = 1e-3;
  double Attack = 0.005;
  double Release = 0.005;
  int Normalization = LIMIT;
  double PeakLevel = 0.891;
  double MaximumDuration = 1200.0;
  int Timbre = SINE;
};

#endif
