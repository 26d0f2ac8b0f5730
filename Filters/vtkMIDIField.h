/**
 * @class   vtkMIDIField
 * @brief   Maps a scalar array to musical pitches: the auditory transfer function.
 *
 * The paper's section 3.4.1: each value f becomes a scale degree n = floor((f - f_min)/dd),
 * dd = (f_max - f_min)/N, N = degrees per octave * Octaves; the degree becomes a MIDI key by
 * the scale's interval pattern from the tonic, and the key a frequency by equal temperament.
 * f = f_max maps to the top degree N-1 (every degree has the same width). The settings live
 * in a vtkMIDIMapping (GetMapping()), shared with the other SonicVolume filters.
 *
 * Output: the input, plus MIDIKey (signed char: 0-127, -1 for Silent; made the active
 * scalars) on the same association as the chosen array, and field data arrays MIDI_* that
 * record the mapping (scale, steps, tonic, octaves, range, A4, policy, thresholds, the keys
 * and their note names) for downstream filters and the legend. ScaleDegree (signed char, -1
 * for Silent) and Frequency (double, Hz) are computed only when asked for
 * (ComputeScaleDegree, ComputeFrequency): one byte per value of fresh output instead of 16,
 * and the MIDI_* tables give the degree and frequency of every key anyway.
 *
 * Fast by construction: the range is VTK's cached range of the array (no pass over unchanged
 * data), the mapping runs on every core (see SonicLargeArrays.h), float and double arrays are
 * mapped without conversion by sonicvolume::BulkMapper, and the output arrays are reused on
 * re-execution or allocated on huge pages.
 *
 * Values outside the range or not finite follow the mapping's OutsideRange: Tonic (the
 * paper's choice), Clamp, or Silent (degree -1, key -1, frequency 0).
 */
#ifndef vtkMIDIField_h
#define vtkMIDIField_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <memory> // for std::unique_ptr

class vtkDataArray;
class vtkDoubleArray;
class vtkMIDIMapping;
class vtkSignedCharArray;
namespace sonicvolume
{
class ScaleMapping;
namespace adapter
{
class MappingHolder;
}
}

class SONICVOLUMEFILTERS_EXPORT vtkMIDIField : public vtkDataSetAlgorithm
{
public:
  static vtkMIDIField* New();
  vtkTypeMacro(vtkMIDIField, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mapping settings (scale, octaves, tonic, range, policy, component). Never null: a
  /// default mapping (C major, two octaves from C4, the data's range) is created.
  void SetMapping(vtkMIDIMapping* mapping);
  vtkMIDIMapping* GetMapping();
  ///@}

  /// "key;name;..." of the current mapping's notes, for the legend (forwards to the mapping).
  const char* GetLegendAnnotations();

  ///@{
  /// Also write ScaleDegree (signed char, 0..N-1, -1 for Silent). Default off.
  vtkSetMacro(ComputeScaleDegree, bool);
  vtkGetMacro(ComputeScaleDegree, bool);
  vtkBooleanMacro(ComputeScaleDegree, bool);
  ///@}

  ///@{
  /// Also write Frequency (double, Hz; the continuous pitch when the mapping has it; 0 for
  /// Silent). Default off.
  vtkSetMacro(ComputeFrequency, bool);
  vtkGetMacro(ComputeFrequency, bool);
  vtkBooleanMacro(ComputeFrequency, bool);
  ///@}

  /// The range used by the last execution (the data's or the custom one).
  vtkGetVector2Macro(MappedRange, double);

  /// Includes the mapping's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkMIDIField();
  ~vtkMIDIField() override;

  // With the mapping's RangeOverTime: asks for each time step in turn (SonicTimeRangeSweep.h).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMIDIField(const vtkMIDIField&) = delete;
  void operator=(const vtkMIDIField&) = delete;

  // RequestData's steps: one visit of the sweep over the time steps (true: return at once),
  // the component, range and core mapping of `scalars` (errors and
  // warnings reported), and the output arrays the scene asked for.
  bool SweepTimeSteps(vtkInformation* request, vtkInformationVector** inputVector);
  bool ConfigureMapping(vtkDataArray* scalars, int& component, sonicvolume::ScaleMapping& mapping);
  bool AllocateOutputs(vtkIdType numTuples, vtkSignedCharArray*& keys,
    vtkSignedCharArray*& degrees, vtkDoubleArray*& hz);

  // The mapping, held as in every mapped filter (SonicMappingHolder.h).
  std::unique_ptr<sonicvolume::adapter::MappingHolder> Mapping;
  double MappedRange[2] = { 0.0, 0.0 };
  bool ComputeScaleDegree = false;
  bool ComputeFrequency = false;
  // The last executions' output arrays, reused while no one else holds them (two of each:
  // see sonicvolume::adapter::KeptArrays).
  vtkSmartPointer<vtkSignedCharArray> Degrees[2];
  vtkSmartPointer<vtkSignedCharArray> Keys[2];
  vtkSmartPointer<vtkDoubleArray> Hz[2];
};

#endif
