/**
 * @class   vtkWAVWriter
 * @brief   Writes an audio table (Ray Sonification output 0) as a WAV, FLAC or Ogg Vorbis file.
 *
 * Only audio tables are written: the table must carry the field data "SampleRate" (the Audio
 * outputs of Ray Sonification and Symmetry Probe do); any other table is refused with an error,
 * so a mode table does not become a "WAV" of a few dozen samples. Every float or double column
 * except "Time" is one channel, in column order. Format: from the file name's extension (Auto)
 * or WAV / FLAC / Ogg Vorbis; Encoding (WAV): 16-bit PCM or 32-bit IEEE float; FLAC is 16-bit;
 * Ogg Vorbis is lossy at VorbisQuality. Through libsndfile; WAVs of more than two channels get
 * the extensible header with no speaker positions. The file is written atomically (a
 * temporary file, then a rename).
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

  enum Formats
  {
    AUTO = 0, ///< from the extension: .wav, .flac, .ogg / .oga
    WAV = 1,
    FLAC = 2,
    OGG_VORBIS = 3
  };

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// PCM16 (default) or FLOAT32.
  vtkSetClampMacro(Encoding, int, PCM16, FLOAT32);
  vtkGetMacro(Encoding, int);

  /// AUTO (default: from the file name's extension), WAV, FLAC or OGG_VORBIS.
  vtkSetClampMacro(Format, int, AUTO, OGG_VORBIS);
  vtkGetMacro(Format, int);

  /// Ogg Vorbis quality, 0 (smallest) to 1 (best); default 0.9.
  vtkSetClampMacro(VorbisQuality, double, 0.0, 1.0);
  vtkGetMacro(VorbisQuality, double);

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
  int Format = AUTO;
  double VorbisQuality = 0.9;
};

#endif
