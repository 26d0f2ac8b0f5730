// Private to the SonicVolume::Filters module: the VTK outputs of the Temporal Sonification
// filter: the sequence's audio table and the per-step table (vtkTemporalSonification.h).
#ifndef SonicTemporalOutputs_h
#define SonicTemporalOutputs_h

#include "TemporalChange.h"

#include <string>
#include <vector>

class vtkTable;

namespace sonicvolume
{
namespace adapter
{

/// One row of the steps table.
struct StepRow
{
  int step = 0;
  double time = 0.0;
  double sequenceOnset = 0.0;
  std::string notes;
  int modes = 0;
  StepChange fromPrevious;
  StepChange fromReference;
  bool alarm = false;
};

/// The audio table, as Ray Sonification's output 0 in mono: Time (double, n / rate), Mono
/// (float) and field data SampleRate. False, with the table emptied, when the memory cannot be
/// had.
bool WriteSequenceAudio(vtkTable* audio, const std::vector<float>& samples, double sampleRate);

/// The steps table: Step, Time, SequenceOnset, Notes, NumberOfModes, MaxCentsFromPrevious,
/// AddedFromPrevious, RemovedFromPrevious, MaxOnsetShiftFromPrevious, the same four
/// ...FromReference, Alarm.
void WriteStepTable(vtkTable* table, const std::vector<StepRow>& rows);

/// "%.17g" times of the alarmed rows, separated by spaces ("" when none).
std::string AlarmTimesText(const std::vector<StepRow>& rows);

} // namespace adapter
} // namespace sonicvolume

#endif
