// Private to the SonicVolume::Filters module: the VTK outputs of a scan (RayScan.h) for
// Ray Sonification and Symmetry Probe: audio tables, modal segments, mode tables, the sound
// matrix, and the symmetry probe's comparison tables.
#ifndef SonicScanOutputs_h
#define SonicScanOutputs_h

#include "ModalSynth.h"
#include "RayScan.h"
#include "ScaleMapping.h"
#include "SymmetryProbe.h"

#include <cstddef>
#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;
class vtkTable;

namespace sonicvolume
{
namespace adapter
{

/// Ray Sonification's output 0: Time and the channels (Mono = ray 0, or Left and Right when
/// `spatialised`; with `everyRay` also Ray0, Ray1, ...), field data ScanEntry, ScanExit,
/// ScanDuration, Spatialization and SampleRate. A ray's samples are given back once in the
/// table. False when a column's memory cannot be had: the scan's audio is released, the table
/// emptied, and `column` and `length` say what failed.
bool WriteScanAudio(vtkTable* audio, RayScan& scan, double sampleRate, bool spatialised,
  bool everyRay, std::string& column, std::size_t& length);

/// Ray Sonification's outputs 1 and 2: one line per mode with its cell data, and the mode list;
/// the mapping recorded in the segments' field data.
void WriteModalSegments(vtkPolyData* segments, vtkTable* modeTable, const RayScan& scan,
  const char* arrayName);

/// Ray Sonification's output 3: the sound matrix, `columns` x rays, point data MIDIKey. False
/// when its memory cannot be had.
bool WriteSoundMatrix(vtkImageData* matrix, const RayScan& scan, int columns,
  const double sweep[3], const char* arrayName);

/// Symmetry Probe's audio: undoes the per-channel limiting (gains of the two syntheses), then
/// limits the pair (or their mix, `mixed`) to peakLevel together: Left/Right or Mono. Ray A's
/// path goes into the field data as ScanEntry/ScanExit/ScanDuration (as Ray Sonification's),
/// so a player's cursor follows ray A. Throws std::bad_alloc when a column's memory cannot be
/// had.
void WriteProbeAudio(vtkTable* audio, std::vector<float>& left, std::vector<float>& right,
  double gainA, double gainB, bool mixed, double peakLevel, double sampleRate,
  const ScanRay& rayA, double durationA);

/// Symmetry Probe's outputs 1 and 2 (per time, `rows` rows over the audio's `total` seconds,
/// and per mode pair), with the summary and the mapping in their field data; the summary text
/// also goes into the audio's field data.
void WriteProbeComparison(vtkTable* perTime, vtkTable* perMode, vtkTable* audio,
  const std::vector<Mode>& soundA, const std::vector<Mode>& soundB,
  const std::vector<ModePairing>& soundPairs, const std::vector<ModePairing>& ownPairs,
  std::size_t ownModesA, const ProbeSummary& summary, const std::string& summaryText, int rows,
  double total, const ScaleMapping& mapping, const char* arrayName, int component);

/// Symmetry Probe's output 3: the two rays, cell data Member 0 and 1.
void WriteProbeRays(vtkPolyData* rays, const ScanRay& a, const ScanRay& b);

} // namespace adapter
} // namespace sonicvolume

#endif
