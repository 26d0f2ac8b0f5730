/**
 * @class   vtkMIDIFileWriter
 * @brief   Writes a mode table (Ray Sonification output 2) as a Standard MIDI File.
 *
 * One note per sounding mode: note on at Onset, off after Duration (seconds, exact at the
 * chosen tempo and resolution to one tick), velocity from Amplitude relative to the loudest
 * mode. Tracks = EVERY_RAY (default): one track per ray of the table (RayIndex column), a
 * format-1 file with a tempo track when there are several rays, format 0 for one; ONE_RAY:
 * ray RayIndex alone, format 0. Every track starts with a Program Change at time 0: the
 * input's instrument (the GMProgram column Ray Sonification writes from its Timbre, or field
 * data GMProgram) unless Program overrides it. Written atomically.
 */
#ifndef vtkMIDIFileWriter_h
#define vtkMIDIFileWriter_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkTable;

class SONICVOLUMEFILTERS_EXPORT vtkMIDIFileWriter : public vtkWriter
{
public:
  static vtkMIDIFileWriter* New();
  vtkTypeMacro(vtkMIDIFileWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  enum TrackModes
  {
    ONE_RAY = 0,
    EVERY_RAY = 1
  };

  /// EVERY_RAY (default): a track per ray; ONE_RAY: ray RayIndex only.
  vtkSetClampMacro(Tracks, int, ONE_RAY, EVERY_RAY);
  vtkGetMacro(Tracks, int);

  /// Which ray of a multi-ray mode table to write with Tracks = ONE_RAY (default 0).
  vtkSetMacro(RayIndex, int);
  vtkGetMacro(RayIndex, int);

  /// General MIDI program of every track, 0-based as in the file (0-127; 0 is GM's first,
  /// Acoustic Grand Piano), or -1 (default): the input's, from its GMProgram column (the first
  /// written row's; a warning if the written rows disagree) or else its field data GMProgram,
  /// 0 when it has neither. Tempo: default 120 BPM.
  vtkSetMacro(Program, int); // -1..127, checked by WriteData: other values are an error
  vtkGetMacro(Program, int);
  vtkSetMacro(TempoBPM, double);
  vtkGetMacro(TempoBPM, double);

protected:
  vtkMIDIFileWriter() = default;
  ~vtkMIDIFileWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;
  /// Program, or for -1 the input's GMProgram (column value of the rows `rows`, else field
  /// data; 0 without one); false with an error when the recorded value is not a GM program.
  bool ResolveProgram(vtkTable* table, const std::vector<vtkIdType>& rows, int& program);

private:
  vtkMIDIFileWriter(const vtkMIDIFileWriter&) = delete;
  void operator=(const vtkMIDIFileWriter&) = delete;

  std::string FileName;
  int Tracks = EVERY_RAY;
  int RayIndex = 0;
  int Program = -1;
  double TempoBPM = 120.0;
};

#endif
