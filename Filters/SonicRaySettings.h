// Private to the SonicVolume::Filters module: Ray Sonification's properties read into the core
// scan's settings (time mapping, amplitude model, synthesis, spatialization), and the warnings
// it gives about the sound it made. Kept apart from vtkRaySonification.cxx so that the filter
// keeps to its pipeline passes (march, modes, audio) and stays under the size rule.
#ifndef SonicRaySettings_h
#define SonicRaySettings_h

#include "RayScan.h"

#include <string>

class vtkDataArray;
class vtkDataObject;
class vtkMultiProcessController;
class vtkRaySonification;

namespace sonicvolume
{
struct Timbre;

namespace adapter
{

/// The enumerated and counted properties a state file or a script can set past the XML's
/// domains (the setters do not clamp): Timbre (a preset) and NumberOfVoices (1..4). False, with
/// a vtkErrorMacro message naming the property, the value and the allowed range, for any other
/// value. Checked before the march, so a bad value costs nothing.
bool CheckSettings(vtkRaySonification* self);

/// With Range Over All Time Steps the mapping's range comes from every step, so a step whose
/// own array has no finite value gets no "no finite value" warning from the range; this one
/// says so (the step's time, the range used, what the whole ray then sounds by the
/// OutsideRange policy), as MIDI Field warns about that step's NaN values. `values` holds the
/// step's finite values on this piece (e.g. LocalRangeArray over every block: empty when there
/// are none), `name` the array's. A collective call in parallel (the finite range is reduced
/// over the pieces; null on a piece without it).
void WarnAboutStepWithoutFiniteValue(vtkRaySonification* self, vtkDataObject* input,
  const std::string& name, vtkDataArray* values, int component,
  vtkMultiProcessController* controller, const double range[2]);

/// The audio settings of the filter as the core's parameters (time mapping, amplitude model
/// incl. the compositing opacity, synthesis incl. the Timbre and the sample budget). False,
/// with a vtkErrorMacro message on the filter, when Compositing has no opacity points or
/// SampleRate / MaximumDuration are not positive.
bool ReadSoundSettings(vtkRaySonification* self, TimeMapping& time, AmplitudeModel& amplitude,
  SynthParameters& synth);

/// The spatial settings of the filter for data of these bounds; HRTF opens the filter's SOFA
/// file (cached by OpenSofaHrtf). False with the reason in error when the file cannot be used.
bool ReadSpatialSettings(vtkRaySonification* self, const double bounds[6],
  ScanSpatialSettings& settings, std::string& error);

/// Warnings (not errors: the audio is still made) when modes reach the Nyquist frequency of
/// the filter's SampleRate with this timbre (the synthesiser leaves them out), when ray 0
/// misses the data (silent audio), and when Absorption (`amplitude`, as the modes were built)
/// leaves every sounding mode of ray 0 inaudible: below -90 dB of InitialAmplitude (under a
/// 16-bit sample's resolution) with Normalization Limit, or flushed to exactly 0 with Peak
/// (which would otherwise scale a quiet buffer up). The warning says D, m, the level and what
/// to change.
void WarnAboutSound(vtkRaySonification* self, const RayScan& scan, const Timbre& timbre,
  const AmplitudeModel& amplitude);

} // namespace adapter
} // namespace sonicvolume

#endif
