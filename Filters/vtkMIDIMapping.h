/**
 * @class   vtkMIDIMapping
 * @brief   The settings of the auditory transfer function, shared by every SonicVolume filter.
 *
 * Value -> scale degree -> MIDI key -> Hz (paper section 3.4.1). MIDI Field, Ray Sonification
 * and the pattern queries all hold one of these (in ParaView as the "Mapping" sub-proxy whose
 * properties they expose), so a field sounds the same whichever filter maps it. The mapping
 * itself is computed by sonicvolume::ScaleMapping in Filters/Core.
 */
#ifndef vtkMIDIMapping_h
#define vtkMIDIMapping_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

#ifndef __VTK_WRAP__
namespace sonicvolume
{
class ScaleMapping;
}
#endif

class SONICVOLUMEFILTERS_EXPORT vtkMIDIMapping : public vtkObject
{
public:
  static vtkMIDIMapping* New();
  vtkTypeMacro(vtkMIDIMapping, vtkObject);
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
  enum TopNoteRule
  {
    TOP_DEGREE = 0,
    CLOSING_OCTAVE = 1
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
  /// With UseCustomRange off: take the finite range over ALL the input's time steps (swept
  /// once per input and cached, see SonicTimeRangeSweep.h), so that a value gives the same
  /// note at every step and a slow drift stays audible. Off (default): each step is mapped
  /// over its own range, as before. An input without time steps falls back to its current
  /// range with a warning. Ignored while UseCustomRange is on.
  vtkSetMacro(RangeOverTime, bool);
  vtkGetMacro(RangeOverTime, bool);
  vtkBooleanMacro(RangeOverTime, bool);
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

  ///@{
  /// Continuous pitch (default off): frequencies follow the value itself, not the degree's
  /// key: k(f) = K_0 + (K_{N-1} - K_0) (f - f_min) / (f_max - f_min), Hz = A4 2^((k - 69)/12),
  /// so a tiny field difference gives a tiny frequency difference (an audible beat between two
  /// rays). Degrees and keys stay quantised (the legend, the sound matrix, the timing of the
  /// modal areas); on rays each modal area sounds at the continuous pitch of its mean value.
  vtkSetMacro(ContinuousPitch, bool);
  vtkGetMacro(ContinuousPitch, bool);
  vtkBooleanMacro(ContinuousPitch, bool);
  ///@}

  ///@{
  /// Which note f = f_max gets. TOP_DEGREE (default): the top degree N-1, like the values just
  /// below it, so every degree covers an interval of the same width. CLOSING_OCTAVE: the
  /// paper's n = floor((f - f_min)/dd) = N, the note that closes the octave (C6 for two octaves
  /// from C4), reached by f = f_max alone: an extra degree, and Clamp sends values above the
  /// range to it. Every other value keeps its key.
  vtkSetClampMacro(TopNote, int, TOP_DEGREE, CLOSING_OCTAVE);
  vtkGetMacro(TopNote, int);
  ///@}

  /// "key;name;key;name;..." for every degree of the current settings, for a categorical
  /// colour legend (ParaView's Annotations). The keys do not depend on the data. Empty when
  /// the settings are invalid.
  const char* GetLegendAnnotations();

#ifndef __VTK_WRAP__
  /// The core mapping of these settings for the value range [lo, hi]: the one place where
  /// vtkMIDIMapping's settings become sonicvolume::MappingParameters. False with a message
  /// for invalid settings (malformed custom steps, keys past 127, ...). Not wrapped: the core
  /// type is C++ only.
  bool ToCore(double lo, double hi, sonicvolume::ScaleMapping& mapping, std::string& error);
#endif

  ///@{
  /// Key helpers for user interfaces (e.g. the Sonification dock's labels), so they need not
  /// link the core: the note name of a MIDI key in scientific pitch notation (60 -> "C4",
  /// 61 -> "C#4"; "-" outside 0..127) and its equal-temperament frequency in Hz,
  /// a4Frequency * 2^((key - 69) / 12).
  static std::string KeyName(int key);
  static double KeyToFrequency(double key, double a4Frequency = 440.0);
  ///@}

protected:
  vtkMIDIMapping() = default;
  ~vtkMIDIMapping() override = default;

private:
  vtkMIDIMapping(const vtkMIDIMapping&) = delete;
  void operator=(const vtkMIDIMapping&) = delete;

  int Scale = MAJOR;
  std::string CustomSteps = "2 2 1 2 2 2 1";
  int Octaves = 2;
  int TonicKey = 60;
  double A4Frequency = 440.0;
  bool UseCustomRange = false;
  double CustomRange[2] = { 0.0, 1.0 };
  bool RangeOverTime = false;
  int OutsideRange = TONIC;
  int VectorMode = MAGNITUDE;
  int Component = 0;
  bool ContinuousPitch = false;
  int TopNote = TOP_DEGREE;
  std::string LegendAnnotations;
};

#endif
