/**
 * @class   vtkSymmetryProbe
 * @brief   Sonifies two scan rays that should see equal fields and plays them as a pair.
 *
 * Paper section 4.2, Fig. 6c/d: "we shoot two rays to the field areas that are supposed to be
 * equal. The small differences in the field symmetry will sound like a non-perfect unison."
 *
 * Rays: ray A is Point1 -> Point2; ray B is Point3 -> Point4 (TWO_RAYS), the mirror image of A
 * in the plane through MirrorOrigin with MirrorNormal (MIRROR), A rotated by RotationAngle
 * degrees about the axis RotationAxis through RotationCentre (ROTATION), or pair PairIndex of
 * the ray pairs on input 1 (FROM_PAIRS: Vortex Detection's suggested rays, Member 0 -> A,
 * 1 -> B).
 *
 * Both rays are mapped with the same vtkMIDIMapping (the value range of the whole input, or the
 * custom range) and marched exactly (image point data, trilinear). ContinuousPitch (default
 * on) makes a tiny field difference a tiny frequency difference. Timing COMMON (default): both
 * rays sound on ray A's modal areas (A's onsets and durations), ray B at the pitch of its own
 * mean value over each of A's intervals, so the pair is a unison detuned only by the field
 * difference (beats at |f_A - f_B|). Timing OWN: each ray on its own modal areas. Onset shifts
 * always come from each ray's own areas.
 *
 * Outputs:
 *  0  audio, vtkTable: Time and Left = ray A, Right = ray B (PlayMode PAIR), or Mono = (A + B)/2
 *     (MIXED: beats become audible as a slow swell); one gain for both channels; field data
 *     SampleRate and SymmetrySummary. File > Save Data as .wav writes 2 or 1 channels.
 *  1  per time (Resolution samples over the audio): Time, FrequencyA, FrequencyB, Cents
 *     (1200 log2(f_B / f_A), 0 where either is silent), BeatFrequency, KeyA, KeyB, BothSounding.
 *  2  per mode pair of what sounds: Pair, OnsetA, OnsetB, DurationA, DurationB, KeyA, KeyB,
 *     FrequencyA, FrequencyB, Cents, BeatFrequency, OnsetShift (onset of B's own area minus
 *     A's, seconds; NaN when unpaired); field data SymmetrySummary, MaximumCents, RmsCents,
 *     MaximumBeat, MaximumOnsetShift, SameNotes.
 *  3  the two rays, vtkPolyData lines with cell data Member (0 = A, 1 = B).
 * The summary "symmetric within X cents (...)" is also the information property Summary.
 */
#ifndef vtkSymmetryProbe_h
#define vtkSymmetryProbe_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkMIDIMapping;
namespace sonicvolume
{
namespace adapter
{
class MappingHolder;
}
}

class SONICVOLUMEFILTERS_EXPORT vtkSymmetryProbe : public vtkAlgorithm
{
public:
  static vtkSymmetryProbe* New();
  vtkTypeMacro(vtkSymmetryProbe, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum RayModes
  {
    TWO_RAYS = 0,
    MIRROR = 1,
    ROTATION = 2,
    FROM_PAIRS = 3
  };
  enum Timings
  {
    COMMON = 0,
    OWN = 1
  };
  enum PlayModes
  {
    PAIR = 0,
    MIXED = 1
  };
  enum TimeModes
  {
    SCAN_SPEED = 0,
    TOTAL_DURATION = 1
  };
  enum Envelopes
  {
    EXPONENTIAL_IN_TIME = 0, // exp(-dur_i (t - t_i)), seconds (formerly named Paper)
    NON_OVERLAPPING = 1,
    PAPER = 2 // the paper's exp(dur_i (D_i - d)), dur_i and d along the ray in world units
  };
  enum AbsorptionOrigins
  {
    DATA_ENTRY = 0, // D_i from where the ray enters the data
    RAY_START = 1   // D_i from Point1, as the paper
  };

  ///@{
  /// The mapping settings (shared with MIDI Field and Ray Sonification). Never null.
  void SetMapping(vtkMIDIMapping* mapping);
  vtkMIDIMapping* GetMapping();
  ///@}

  /// The field (input 0) and, for FROM_PAIRS, the ray pairs (input 1).
  void SetInputData(vtkDataObject* input) { this->SetInputDataInternal(0, input); }
  void SetPairsData(vtkDataObject* pairs) { this->SetInputDataInternal(1, pairs); }
  void SetPairsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /// "key;name;..." of the mapping's notes, for the piano legend.
  const char* GetLegendAnnotations();

  ///@{
  /// Continuous pitch for both rays (default on; overrides the mapping's own setting).
  vtkSetMacro(ContinuousPitch, bool);
  vtkGetMacro(ContinuousPitch, bool);
  vtkBooleanMacro(ContinuousPitch, bool);
  ///@}

  ///@{
  /// How ray B is given (default ROTATION).
  vtkSetClampMacro(RayMode, int, TWO_RAYS, FROM_PAIRS);
  vtkGetMacro(RayMode, int);
  vtkSetVector3Macro(Point1, double);
  vtkGetVector3Macro(Point1, double);
  vtkSetVector3Macro(Point2, double);
  vtkGetVector3Macro(Point2, double);
  vtkSetVector3Macro(Point3, double);
  vtkGetVector3Macro(Point3, double);
  vtkSetVector3Macro(Point4, double);
  vtkGetVector3Macro(Point4, double);
  vtkSetVector3Macro(MirrorOrigin, double);
  vtkGetVector3Macro(MirrorOrigin, double);
  vtkSetVector3Macro(MirrorNormal, double);
  vtkGetVector3Macro(MirrorNormal, double);
  vtkSetVector3Macro(RotationCentre, double);
  vtkGetVector3Macro(RotationCentre, double);
  vtkSetVector3Macro(RotationAxis, double);
  vtkGetVector3Macro(RotationAxis, double);
  vtkSetMacro(RotationAngle, double);
  vtkGetMacro(RotationAngle, double);
  vtkSetMacro(PairIndex, int);
  vtkGetMacro(PairIndex, int);
  ///@}

  ///@{
  /// COMMON (default) or OWN timing; PAIR (default, Left/Right) or MIXED play.
  vtkSetClampMacro(Timing, int, COMMON, OWN);
  vtkGetMacro(Timing, int);
  vtkSetClampMacro(PlayMode, int, PAIR, MIXED);
  vtkGetMacro(PlayMode, int);
  ///@}

  ///@{
  /// The audio, as in Ray Sonification: TOTAL_DURATION (default 3 s for ray A's part inside the
  /// data) or SCAN_SPEED; SampleRate (48000); absorption A_i = InitialAmplitude exp(-Absorption
  /// D_i, D_i from the entry or, AbsorptionOrigin RAY_START, from the ray's start);
  /// NON_OVERLAPPING (default, with DecayLevel), PAPER or EXPONENTIAL_IN_TIME envelope; Attack and Release
  /// ramps; PeakLevel the largest sample (0.891); MaximumDuration the memory bound (s).
  vtkSetClampMacro(TimeMode, int, SCAN_SPEED, TOTAL_DURATION);
  vtkGetMacro(TimeMode, int);
  vtkSetMacro(ScanSpeed, double);
  vtkGetMacro(ScanSpeed, double);
  vtkSetMacro(TotalDuration, double);
  vtkGetMacro(TotalDuration, double);
  vtkSetMacro(SampleRate, double);
  vtkGetMacro(SampleRate, double);
  vtkSetMacro(InitialAmplitude, double);
  vtkGetMacro(InitialAmplitude, double);
  vtkSetMacro(Absorption, double);
  vtkGetMacro(Absorption, double);
  vtkSetClampMacro(AbsorptionOrigin, int, DATA_ENTRY, RAY_START);
  vtkGetMacro(AbsorptionOrigin, int);
  vtkSetClampMacro(Envelope, int, EXPONENTIAL_IN_TIME, PAPER);
  vtkGetMacro(Envelope, int);
  vtkSetMacro(DecayLevel, double);
  vtkGetMacro(DecayLevel, double);
  vtkSetMacro(Attack, double);
  vtkGetMacro(Attack, double);
  vtkSetMacro(Release, double);
  vtkGetMacro(Release, double);
  vtkSetMacro(PeakLevel, double);
  vtkGetMacro(PeakLevel, double);
  vtkSetMacro(MaximumDuration, double);
  vtkGetMacro(MaximumDuration, double);
  ///@}

  ///@{
  /// The instrument both rays sound as, as in Ray Sonification (Filters/Core/Timbre.h): SINE
  /// (default), HARMONIC, BAR or BELL; every partial of B is detuned from A's by the same
  /// cents. Field data Timbre and GMProgram on outputs 0 and 2 record it.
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

  ///@{
  /// Rows of the per-time comparison (default 512).
  vtkSetMacro(Resolution, int);
  vtkGetMacro(Resolution, int);
  ///@}

  /// After an update: "symmetric within X cents (...)", and X.
  const char* GetSummary() { return this->Summary.c_str(); }
  vtkGetMacro(MaximumCents, double);
  /// After an update: the root-mean-square cents over the note pairs (grows with the asymmetry
  /// even where the maximum saturates).
  vtkGetMacro(RmsCents, double);

  vtkMTimeType GetMTime() override;
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkSymmetryProbe();
  ~vtkSymmetryProbe() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

private:
  vtkSymmetryProbe(const vtkSymmetryProbe&) = delete;
  void operator=(const vtkSymmetryProbe&) = delete;

  bool RayB(vtkInformationVector** inputVector, double a1[3], double a2[3], double b1[3], double b2[3]);

  // The mapping, held as in every mapped filter (SonicMappingHolder.h).
  std::unique_ptr<sonicvolume::adapter::MappingHolder> Mapping;
  bool ContinuousPitch = true;
  int RayMode = ROTATION;
  double Point1[3] = { 0.0, 0.0, 0.0 };
  double Point2[3] = { 1.0, 0.0, 0.0 };
  double Point3[3] = { 0.0, 1.0, 0.0 };
  double Point4[3] = { 1.0, 1.0, 0.0 };
  double MirrorOrigin[3] = { 0.0, 0.0, 0.0 };
  double MirrorNormal[3] = { 1.0, 0.0, 0.0 };
  double RotationCentre[3] = { 0.0, 0.0, 0.0 };
  double RotationAxis[3] = { 0.0, 0.0, 1.0 };
  double RotationAngle = 60.0;
  int PairIndex = 0;
  int Timing = COMMON;
  int PlayMode = PAIR;
  int TimeMode = TOTAL_DURATION;
  double ScanSpeed = 1.0;
  double TotalDuration = 3.0;
  double SampleRate = 48000.0;
  double InitialAmplitude = 1.0;
  double Absorption = 0.0;
  int AbsorptionOrigin = DATA_ENTRY;
  int Envelope = NON_OVERLAPPING;
  double DecayLevel = 1e-3;
  double Attack = 0.005;
  double Release = 0.005;
  double PeakLevel = 0.891;
  double MaximumDuration = 1200.0;
  int Timbre = SINE;
  int Resolution = 512;
  std::string Summary;
  double MaximumCents = 0.0;
  double RmsCents = 0.0;
};

#endif
