// Private to the SonicVolume::Filters module: one time step of the Temporal Sonification filter,
// scanned as Ray Sonification scans its input (the same core RayScan, field views, range
// resolution and MPI gathers), so that each step's modes and audio equal Ray Sonification's on
// that step alone.
#ifndef SonicTemporalScan_h
#define SonicTemporalScan_h

#include "ModalSynth.h"
#include "RayScan.h"
#include "ScaleMapping.h"
#include "SonicMappingHolder.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkDataObject;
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
  bool exactRequested = true; // MarchMethod EXACT (every input), else the fixed step
  double stepSize = 0.0;       // the fixed step; 0: a quarter of the cells' size along the ray
  TimeMapping time;
  AmplitudeModel amplitude;
  SynthParameters synth;
};

/// Ray Sonification's default sound (amplitude: absorption 0.05 per world unit from the data
/// entry; synthesis: non-overlapping envelope, -1 dBFS limit) for a scan of `seconds` at
/// `sampleRate`, bounded by Ray Sonification's default MaximumDuration (1200 s).
StepScanSettings DefaultStepSettings(double seconds, double sampleRate);

/// One step's march, all its sound needs and nothing of its field: the ray (entry, exit, hit
/// and modal areas; gathered on rank 0 under MPI) and the scale it was mapped with. Kept per step
/// so that a change of the sound or the alarm re-sounds the steps without reading them again.
struct StepMarch
{
  ScanRay ray;
  ScaleMapping scale;
  std::vector<std::string> warnings; // of the march (range, exact fallback, NaN crossings)
};

/// One step's sound: its modes and mono audio (on the rank that gathers, rank 0, or the only
/// process), and what to warn about.
struct StepSound
{
  std::vector<Mode> modes;
  std::vector<float> audio;
  bool hit = false;
  std::vector<std::string> warnings;
};

/// Marches `input` (this rank's piece: a dataset or a composite; `array` the chosen array
/// `name` on points or cells, null on a rank without it) along the ray as Ray Sonification
/// marches (SonicFieldMarch.h): range, mapping, exact or fixed-step march, gathers in
/// parallel. False with `error`; `aborted` when the progress callback stopped it. A collective
/// call under MPI.
bool MarchStep(vtkDataObject* input, vtkDataArray* array, const std::string& name, bool onPoints,
  const MappingHolder& mapping, const StepScanSettings& settings,
  vtkMultiProcessController* controller, StepMarch& march, bool& aborted, std::string& error,
  const ProgressCallback& progress);

/// The modes and audio of a marched step with `settings`' time, amplitude and synthesis (on the
/// gathering rank only: the other ranks hold no gathered areas). False with `error`.
bool SoundStep(const StepMarch& march, const StepScanSettings& settings, StepSound& sound,
  std::string& error);

} // namespace adapter
} // namespace sonicvolume

#endif
