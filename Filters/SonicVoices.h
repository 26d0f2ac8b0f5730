// Private to the SonicVolume::Filters module: voices 2-4 of Ray Sonification (issue 16). The
// filter keeps its field voice (voice 1, the Mapping subproxy); these voices say other
// quantities along the same rays with their own scale, tonic, octaves, range and gain:
// the field again, its gradient magnitude or its curvature along the ray (RayVoices.h, closed
// forms on image point data, computed only at the nodes of the crossed cells), or another
// point array. This file turns the filter's voice properties into the core scan's extra
// voices (RayScan::ExtraVoices), marches them, and records them in the outputs.
#ifndef SonicVoices_h
#define SonicVoices_h

#include "RayScan.h"

#include <string>

class vtkDataArray;
class vtkDataObject;
class vtkDataSet;
class vtkFieldData;
class vtkMultiProcessController;
class vtkRaySonification;

namespace sonicvolume
{
namespace adapter
{
struct MarchSettings;

/// The march inputs of voices 2-4 as the filter's properties give them (the gains are not
/// here: they only change the modes, not the march). Index v is voice v + 2.
struct VoiceSettings
{
  int count = 0; // NumberOfVoices - 1
  int quantity[3] = { 0, 0, 0 };
  std::string array[3];
  int component[3] = { 0, 0, 0 };
  int scale[3] = { 0, 0, 0 };
  int tonic[3] = { 0, 0, 0 };
  int octaves[3] = { 0, 0, 0 };
  int useCustomRange[3] = { 0, 0, 0 };
  double customRange[6] = { 0, 0, 0, 0, 0, 0 };
  bool operator==(const VoiceSettings& other) const;
  bool operator!=(const VoiceSettings& other) const { return !(*this == other); }
};

/// The filter's voice properties (only the first NumberOfVoices - 1 voices count).
VoiceSettings ReadVoiceSettings(vtkRaySonification* filter);

/// The field voice's gain and each extra voice's onto `scan` (an audio setting: no re-march).
/// False, with a vtkErrorMacro, for a negative or non-finite gain.
bool ApplyVoiceGains(vtkRaySonification* filter, RayScan& scan);

/// The field the filter marched: its array (null on an empty piece), point or cell data, the
/// mapped component and the array's name.
struct ScannedField
{
  vtkDataArray* array = nullptr;
  bool onPoints = true;
  int component = 0;
  std::string name;
};

/// Sets up voices 2.. of `scan` from the filter's properties (their settings go to `used`, so
/// the filter can tell when they change) after the filter marched the rays with the field
/// voice's mapping, and marches them along every ray by the field's march (`march`: exact on
/// every input, or the fixed step; SonicFieldMarch.h); the derived quantities on image point
/// data exactly (their node values are a trilinear field). Each
/// voice's range is its custom range or, by default, the finite range of its values along the
/// rays (see NodeRangeAlongSegment; a range narrower than rounding counts as constant).
/// Gradient magnitude and curvature need image point data: on other inputs a warning names
/// ParaView's Gradient filter and the voice stays silent. Under MPI (`controller` set) more
/// than one voice is an error message, and the scan goes on with the field voice alone (true).
/// False after a vtkErrorMacro.
bool MarchVoices(vtkRaySonification* filter, vtkDataObject* input, const ScannedField& field,
  const MarchSettings& march, vtkMultiProcessController* controller, RayScan& scan,
  VoiceSettings& used);

/// Each extra voice's mapping and gain in `fieldData` as Voice<n>_MIDI_* arrays (RecordMapping's
/// names with the prefix), Voice<n>_Quantity (its label) and Voice<n>_Gain; nothing for one
/// voice (WriteModalSegments calls it for the rays and the modes).
void RecordVoices(const RayScan& scan, vtkFieldData* fieldData);

} // namespace adapter
} // namespace sonicvolume

#endif
