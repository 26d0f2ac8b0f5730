// Private to the SonicVolume::Filters module: one time step of the Temporal Sonification filter,
// scanned as Ray Sonification scans its input (the same core RayScan, field views, range
// resolution and MPI gathers), so that each step's modes and audio equal Ray Sonification's on
// that step alone.
#ifndef SonicTemporalScan_h
#define SonicTemporalScan_h

#include "ModalSynth.h"
#include "RayScan.h"
#include "SonicMappingHolder.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkMultiProcessController;

namespace sonicvolume
{
namespace adapter
{

/// The value range one step maps (the one place the temporal filter resolves it, so that a
/// range over all time steps can replace it): the mapping's custom range, else the step's own
/// finite data range over every rank, exactly as Ray Sonification resolves it.
bool ResolveStepRange(const MappingHolder& mapping, vtkDataArray* array, int component,
  vtkMultiProcessController* controller, double range[2], MappingHolder::RangeSource& source,
  std::string& error);

/// What the filter scans each step with.
struct StepScanSettings
{
  double point1[3] = { 0.0, 0.0, 0.0 };
  double point2[3] = { 1.0, 0.0, 0.0 };
  bool exactRequested = true; // MarchMethod EXACT (image point data; else the fixed step)
  double stepSize = 0.1;
  TimeMapping time;
  AmplitudeModel amplitude;
  SynthParameters synth;
};

/// Ray Sonification's default sound (amplitude: absorption 0.05 per world unit from the data
/// entry; synthesis: non-overlapping envelope, -1 dBFS limit) for a scan of `seconds` at
/// `sampleRate`, bounded by Ray Sonification's default MaximumDuration (1200 s).
StepScanSettings DefaultStepSettings(double seconds, double sampleRate);

/// One step's result: its modes and mono audio (on the rank that gathers, rank 0, or the only
/// process), and what to warn about.
struct StepSound
{
  std::vector<Mode> modes;
  std::vector<float> audio;
  bool hit = false;
  std::vector<std::string> warnings;
};

/// Scans `input` (this rank's piece; `array` the chosen array of `association`, null on a rank
/// without it) along the ray: range, mapping, exact or fixed-step march, gathers in parallel,
/// then on the gathering rank the modes and the audio. False with `error`; `aborted` when the
/// progress callback stopped it. A collective call under MPI.
bool ScanStep(vtkDataSet* input, vtkDataArray* array, int association, const MappingHolder& mapping,
  const StepScanSettings& settings, vtkMultiProcessController* controller, StepSound& sound,
  bool& aborted, std::string& error, const ProgressCallback& progress);

} // namespace adapter
} // namespace sonicvolume

#endif
