// Private to the SonicVolume::Filters module: how the sonifying filters (Ray Sonification,
// Symmetry Probe) record the instrument they synthesised with, so that a saved table, the
// MIDI writer (which reads GMProgram) and a script know it.
#ifndef SonicTimbreFields_h
#define SonicTimbreFields_h

class vtkFieldData;

namespace sonicvolume
{
struct Timbre;

namespace adapter
{

/// Field data Timbre (a string: the preset's name) and GMProgram (an int: the 0-based General
/// MIDI program), replacing earlier values of the same names.
void RecordTimbre(const Timbre& timbre, vtkFieldData* fieldData);

} // namespace adapter
} // namespace sonicvolume

#endif
