/**
 * @class   vtkMIDIField
 * @brief   Maps a scalar array to musical pitches: the auditory transfer function.
 *
 * The paper's section 3.4.1: each value f becomes a scale degree n = floor((f - f_min)/dd),
 * dd = (f_max - f_min)/N, N = degrees per octave * Octaves; the degree becomes a MIDI key by
 * the scale's interval pattern from TonicKey, and the key a frequency by equal temperament.
 * f = f_max maps to the top degree N-1 (every degree has the same width).
 *
 * Output: the input, plus arrays ScaleDegree (int), MIDIKey (int, made the active scalars)
 * and Frequency (double, Hz) on the same association as the chosen array, and field data
 * arrays MIDI_* that record the mapping (scale, steps, tonic, octaves, range, A4, policy, the
 * keys and their note names) for downstream filters and the legend.
 *
 * Values outside the range or not finite follow OutsideRange: Tonic (the paper's choice),
 * Clamp, or Silent (degree -1, key -1, frequency 0).
 *
 * The mapping itself lives in sonicvolume::ScaleMapping (Filters/Core), shared with the ray
 * sonification so both hear the same notes.
 */
#ifndef vtkMIDIField_h
#define vtkMIDIField_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

#include <string> // for std::string

class SONICVOLUMEFILTERS_EXPORT vtkMIDIField : public vtkDataSetAlgorithm
{
public:
  static vtkMIDIField* New();
  vtkTypeMacro(vtkMIDIField, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ScaleType
  {
    MAJOR = 0,
    NATURAL_MINOR,
    HARMONIC_MINOR,
    MAJOR_PENTATONIC,
    MINOR_PENTATONIC,
    CHROMATIC,
    WHOLE_TONE,
    CUSTOM
  };
  enum OutsideRangePolicy
  {
    TONIC = 0,
    CLAMP,
    SILENT
  };
  enum VectorModeType
  {
    MAGNITUDE = 0,
    COMPONENT
  };

  ///@{
  /// Musical scale of the degrees (default MAJOR, the paper's TTSTTTS).
  vtkSetClampMacro(Scale, int, MAJOR, CUSTOM);
  vtkGetMacro(Scale, int);
  ///@}

  ///@{
  /// Semitone steps of the CUSTOM scale, e.g. "2 2 1 2 2 2 1".
  vtkSetStdStringFromCharMacro(CustomSteps);
  vtkGetCharFromStdStringMacro(CustomSteps);
  ///@}

  ///@{
  /// Number of octaves the value range spans (default 2). Any count whose keys stay within
  /// MIDI 0-127 is accepted; more is an error.
  vtkSetMacro(Octaves, int);
  vtkGetMacro(Octaves, int);
  ///@}

  ///@{
  /// MIDI key of degree 0, the tonic (default 60 = C4).
  vtkSetMacro(TonicKey, int);
  vtkGetMacro(TonicKey, int);
  ///@}

  ///@{
  /// Frequency of A4 (MIDI 69) in Hz for equal temperament (default 440).
  vtkSetMacro(A4Frequency, double);
  vtkGetMacro(A4Frequency, double);
  ///@}

  ///@{
  /// Use CustomRange instead of the finite range of the data (default off).
  vtkSetMacro(UseCustomRange, bool);
  vtkGetMacro(UseCustomRange, bool);
  vtkBooleanMacro(UseCustomRange, bool);
  vtkSetVector2Macro(CustomRange, double);
  vtkGetVector2Macro(CustomRange, double);
  ///@}

  ///@{
  /// What values outside the range, NaN and Inf become (default TONIC).
  vtkSetClampMacro(OutsideRange, int, TONIC, SILENT);
  vtkGetMacro(OutsideRange, int);
  ///@}

  ///@{
  /// For arrays with several components: map the MAGNITUDE (default) or one COMPONENT.
  vtkSetClampMacro(VectorMode, int, MAGNITUDE, COMPONENT);
  vtkGetMacro(VectorMode, int);
  vtkSetMacro(Component, int);
  vtkGetMacro(Component, int);
  ///@}

  /// The range used by the last execution (the data's or the custom one).
  vtkGetVector2Macro(MappedRange, double);

  /// "key;name;key;name;..." for every degree of the current settings, for a categorical
  /// colour legend (ParaView's Annotations). Empty when the settings are invalid.
  const char* GetLegendAnnotations();

protected:
  vtkMIDIField();
  ~vtkMIDIField() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMIDIField(const vtkMIDIField&) = delete;
  void operator=(const vtkMIDIField&) = delete;

  int Scale = MAJOR;
  std::string CustomSteps = "2 2 1 2 2 2 1";
  int Octaves = 2;
  int TonicKey = 60;
  double A4Frequency = 440.0;
  bool UseCustomRange = false;
  double CustomRange[2] = { 0.0, 1.0 };
  int OutsideRange = TONIC;
  int VectorMode = MAGNITUDE;
  int Component = 0;
  double MappedRange[2] = { 0.0, 0.0 };
  std::string LegendAnnotations;
};

#endif
