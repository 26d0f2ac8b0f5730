// Private to the SonicVolume::Filters module: how the sonifying filters (Ray Sonification,
// Symmetry Probe, Sound Matrix Chords, Temporal Sonification) check their Timbre property and
// record the instrument they synthesised with, so that a saved table, the MIDI writer (which
// reads GMProgram) and a script know it.
//
// Ray Sonification's mode table gets a GMProgram column, not field data: the audio writers
// are kept off File > Save Data for that table by its having no field data at all (their
// InputArrayDomain cannot ask for SampleRate by name; Python.AudioWriters checks it).
#ifndef SonicTimbreFields_h
#define SonicTimbreFields_h

#include <string>

class vtkFieldData;
class vtkTable;

namespace sonicvolume
{
struct Timbre;

namespace adapter
{

/// Empty when `timbre` is one of the presets (0..NumberOfTimbrePresets - 1), else the error
/// naming the property, the value and the presets: "Timbre must be in 0..3 (0 Sine, ...),
/// got 99". State files and scripts can set values the XML's enumeration does not offer;
/// they are refused, not clamped to the nearest preset.
std::string TimbreError(int timbre);

/// Field data Timbre (a string: the preset's name) and GMProgram (an int: the 0-based General
/// MIDI program), replacing earlier values of the same names.
void RecordTimbre(const Timbre& timbre, vtkFieldData* fieldData);

/// A GMProgram column (int, the 0-based General MIDI program of each mode) on a mode table,
/// replacing an earlier one.
void RecordProgramColumn(const Timbre& timbre, vtkTable* modes);

} // namespace adapter
} // namespace sonicvolume

#endif
