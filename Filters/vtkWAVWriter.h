/**
 * @class   vtkWAVWriter
 * @brief   Writes an audio table (Ray Sonification output 0) as a WAV file.
 *
 * Every float or double column except "Time" is one channel, in column order; the sample rate
 * comes from the table's field data "SampleRate" (48000 when absent). Encoding: 16-bit PCM or
 * 32-bit IEEE float. The file is written atomically (a temporary file, then a rename).
 */
#ifndef vtkWAVWriter_h
#define vtkWAVWriter_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class SONICVOLUMEFILTERS_EXPORT vtkWAVWriter : public vtkWriter
{
public:
  static vtkWAVWriter* New();
  vtkTypeMacro(vtkWAVWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Encodings
  {
    PCM16 = 0,
    FLOAT32 = 1
  };

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// PCM16 (default) or FLOAT32.
  vtkSetClampMacro(Encoding, int, PCM16, FLOAT32);
  vtkGetMacro(Encoding, int);

protected:
  vtkWAVWriter() = default;
  ~vtkWAVWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkWAVWriter(const vtkWAVWriter&) = delete;
  void operator=(const vtkWAVWriter&) = delete;

  std::string FileName;
  int Encoding = PCM16;
};

#endif
