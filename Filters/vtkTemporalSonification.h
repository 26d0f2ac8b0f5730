/**
 * @class   vtkTemporalSonification
 * @brief   Scans the same ray at every time step and plays the steps as one sequence, with a
 *          table of how much each step changed and an alarm on that change (issue 14).
 *
 * Each time step of the input is scanned along Point1 -> Point2 exactly as vtkRaySonification
 * scans it (the same march, SonicFieldMarch.h: exact on every input, or the fixed StepSize;
 * the value range resolved per step, custom or the step's own), with Ray Sonification's default
 * sound (absorption 0.05 per world unit, non-overlapping envelope, -1 dBFS limit) for a scan
 * lasting TotalDuration / steps - MarkerDuration seconds. So each step's modes and audio are
 * those of a Ray Sonification of that step alone with that TotalDuration (and its Timbre).
 *
 * The sequence (output 0): steps back to back, each in a slot of TotalDuration / steps seconds
 * that begins with a marker of MarkerDuration seconds: a soft tick, or for an alarmed step the
 * alarm earcon (TemporalChange.h: a fast high two-tone figure unlike any field mode), followed by
 * the step's scan. A vtkTable laid out as Ray Sonification's output 0: Time, Mono, field data
 * SampleRate, Timbre and GMProgram.
 *
 * The steps (output 1), one row per time step: Step, Time, SequenceOnset (where its slot, i.e.
 * its marker, starts in output 0), Notes, NumberOfModes, and against the previous step and the
 * reference step (ReferenceStep): MaxCents..., Added..., Removed..., MaxOnsetShift... (modes
 * matched by overlap along the ray, TemporalChange.h), and Alarm (0/1): the change against the
 * previous step (AlarmAgainst 0) or the reference step (1) exceeds AlarmThresholdCents (cents,
 * strictly; negative turns it off) or counts at least AlarmChangedModes changed modes (added,
 * removed or matched with another key; 0 turns it off). Step 0 has nothing before it: its
 * ...FromPrevious columns are 0.
 *
 * The time sweep is VTK's: RequestUpdateExtent asks the input for time step i, RequestData
 * scans it and sets CONTINUE_EXECUTING until the last step (as vtkTemporalStatistics). The
 * outputs are not temporal (no TIME_STEPS or TIME_RANGE): they cover every step, and VTK's
 * executive does not re-execute a filter without TIME_RANGE for a new time, so a new animation
 * time does not re-run the sweep; a change of the input or of a march parameter does.
 * Each step's march (its ray's modal areas, entry, exit, hit, and the scale) is kept after a
 * sweep, keyed by what it depends on (ray, MarchMethod, StepSize, array selection, mapping,
 * upstream pipeline MTime, time steps): when only sound or alarm settings changed,
 * RequestUpdateExtent starts no sweep and RequestData re-sounds the kept marches.
 * An input without time steps is scanned once, with a warning.
 *
 * Distributed (pvbatch under MPI): each rank marches its piece at each step and the modal areas
 * are gathered on rank 0 as Ray Sonification does; rank 0 holds the outputs.
 */
#ifndef vtkTemporalSonification_h
#define vtkTemporalSonification_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkMIDIMapping;
namespace sonicvolume
{
namespace adapter
{
class MappingHolder;
}
}

class SONICVOLUMEFILTERS_EXPORT vtkTemporalSonification : public vtkAlgorithm
{
public:
  static vtkTemporalSonification* New();
  vtkTypeMacro(vtkTemporalSonification, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MarchMethods
  {
    EXACT = 0,
    FIXED_STEP = 1
  };
  enum AlarmReferences
  {
    PREVIOUS_STEP = 0,
    REFERENCE_STEP = 1
  };

  ///@{
  /// The mapping settings, shared with MIDI Field and Ray Sonification. Never null.
  void SetMapping(vtkMIDIMapping* mapping);
  vtkMIDIMapping* GetMapping();
  ///@}

  /// Sets the input dataset directly (without a pipeline connection).
  void SetInputData(vtkDataObject* input) { this->SetInputDataInternal(0, input); }

  /// "key;name;..." of the current mapping's notes, for the legend (forwards to the mapping).
  const char* GetLegendAnnotations();

  ///@{
  /// The scan ray (world coordinates), the same at every time step.
  vtkSetVector3Macro(Point1, double);
  vtkGetVector3Macro(Point1, double);
  vtkSetVector3Macro(Point2, double);
  vtkGetVector3Macro(Point2, double);
  ///@}

  ///@{
  /// EXACT (default; every input) or FIXED_STEP with StepSize in world units (0, the default:
  /// a quarter of the cells' mean size along the ray).
  vtkSetClampMacro(MarchMethod, int, EXACT, FIXED_STEP);
  vtkGetMacro(MarchMethod, int);
  vtkSetMacro(StepSize, double);
  vtkGetMacro(StepSize, double);
  ///@}

  ///@{
  /// Length of the whole sequence in seconds (default 10): each step gets TotalDuration / steps,
  /// of which MarkerDuration (default 0.2 s; the earcon lasts 0.16 s) is its marker.
  vtkSetMacro(TotalDuration, double);
  vtkGetMacro(TotalDuration, double);
  vtkSetMacro(MarkerDuration, double);
  vtkGetMacro(MarkerDuration, double);
  ///@}

  ///@{
  /// Index of the reference step the ...FromReference columns compare with (default 0; clamped
  /// to the steps there are, with a warning).
  vtkSetMacro(ReferenceStep, int);
  vtkGetMacro(ReferenceStep, int);
  ///@}

  ///@{
  /// The alarm: AlarmThresholdCents (default 50; negative: off), AlarmChangedModes (default 1;
  /// 0: off), against the previous step (PREVIOUS_STEP, default) or the reference step. A
  /// non-finite threshold or a negative count is an error of RequestData, not a silent "off".
  vtkSetMacro(AlarmThresholdCents, double);
  vtkGetMacro(AlarmThresholdCents, double);
  vtkSetMacro(AlarmChangedModes, int);
  vtkGetMacro(AlarmChangedModes, int);
  vtkSetClampMacro(AlarmAgainst, int, PREVIOUS_STEP, REFERENCE_STEP);
  vtkGetMacro(AlarmAgainst, int);
  ///@}

  ///@{
  /// Output sample rate in Hz (default 48000).
  vtkSetMacro(SampleRate, double);
  vtkGetMacro(SampleRate, double);
  ///@}

  ///@{
  /// The instrument every step's modes sound as, as in Ray Sonification (Filters/Core/Timbre.h):
  /// SINE (default), HARMONIC, BAR, BELL. The markers and the alarm earcon stay sine, so they
  /// stay distinct from the field's notes. Field data Timbre and GMProgram on output 0 record it.
  /// Changing it re-sounds the steps' cached marches without reading the steps again.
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

  /// Space-separated %.17g times of the steps with Alarm 1 ("" when none), for the dock.
  const char* GetAlarmTimesText();

  /// How many complete sweeps over the time steps ran (a test hook: a new animation time, or a
  /// change of only the sound or alarm settings, must not start one).
  vtkGetMacro(NumberOfSweeps, int);

  vtkMTimeType GetMTime() override;

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkTemporalSonification();
  ~vtkTemporalSonification() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

private:
  vtkTemporalSonification(const vtkTemporalSonification&) = delete;
  void operator=(const vtkTemporalSonification&) = delete;

  bool ScanCurrentStep(vtkInformationVector** inputVector);
  bool PlanLayout();
  /// The outputs from the cached marches with the current sound and alarm settings.
  bool SoundMarches(vtkInformationVector* outputVector);
  bool FinishSweep(vtkInformationVector* outputVector);
  void StopSweep(vtkInformation* request);

  std::unique_ptr<sonicvolume::adapter::MappingHolder> Mapping;
  double Point1[3] = { 0.0, 0.0, 0.0 };
  double Point2[3] = { 1.0, 0.0, 0.0 };
  int MarchMethod = EXACT;
  double StepSize = 0.0;
  double TotalDuration = 10.0;
  double MarkerDuration = 0.2;
  int ReferenceStep = 0;
  double AlarmThresholdCents = 50.0;
  int AlarmChangedModes = 1;
  int AlarmAgainst = PREVIOUS_STEP;
  double SampleRate = 48000.0;
  int Timbre = SINE;
  int NumberOfSweeps = 0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
