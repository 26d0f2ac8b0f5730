/**
 * @class   vtkSonicRecordedMapping
 * @brief   The value -> note mapping a SonicVolume filter recorded in its output's field data.
 *
 * Every mapped filter (MIDI Field, Ray Sonification, ...) records the mapping it used as field
 * data MIDI_* (scale steps, tonic, octaves, range, A4, outside policy, top note, continuous
 * pitch, the source array and component). ReadFieldData rebuilds that very mapping, so a
 * client that holds only that small field data (the Sonification dock: the modal segments of
 * a ray) maps any value of the source array to the key the filter would give it: the dock's
 * "listen at the pointer" plays the note of the value under the pointer this way, the same
 * note the ray and the piano legend give it.
 */
#ifndef vtkSonicRecordedMapping_h
#define vtkSonicRecordedMapping_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkDataArray;
class vtkFieldData;

class SONICVOLUMEFILTERS_EXPORT vtkSonicRecordedMapping : public vtkObject
{
public:
  static vtkSonicRecordedMapping* New();
  vtkTypeMacro(vtkSonicRecordedMapping, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Rebuilds the mapping from MIDI_* field data. False (and GetError) when a record is
  /// missing or invalid; the mapping is then invalid.
  bool ReadFieldData(vtkFieldData* fieldData);
  bool IsValid() const;
  /// Why the last ReadFieldData failed ("" after a success).
  const char* GetError() const { return this->Error.c_str(); }

  /// The array the mapping maps (MIDI_SourceArray) and its component (-1: the magnitude).
  const char* GetSourceArray() const { return this->SourceArray.c_str(); }
  int GetComponent() const { return this->Component; }

  /// The key of a value (-1 for a silent one), and its frequency in Hz (the continuous pitch
  /// when the mapping has it; 0 for a silent value). -1 / 0 when the mapping is invalid.
  int MapToKey(double value) const;
  double MapToFrequency(double value) const;
  /// The value of tuple `i` of `array` as the mapping reads it: its component, or the
  /// magnitude of all components (NaN when the array lacks the component).
  double ValueOf(vtkDataArray* array, vtkIdType i) const;
  double GetA4Frequency() const;

protected:
  vtkSonicRecordedMapping();
  ~vtkSonicRecordedMapping() override;

private:
  vtkSonicRecordedMapping(const vtkSonicRecordedMapping&) = delete;
  void operator=(const vtkSonicRecordedMapping&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
  std::string Error;
  std::string SourceArray;
  int Component = 0;
};

#endif
