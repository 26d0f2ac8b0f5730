#include "vtkWAVWriter.h"

#include "AudioFormats.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkWAVWriter);

int vtkWAVWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

void vtkWAVWriter::WriteData()
{
  vtkTable* table = vtkTable::SafeDownCast(this->GetInput());
  if (!table)
  {
    vtkErrorMacro("Audio writer: the input is not a table.");
    return;
  }
  if (this->FileName.empty())
  {
    vtkErrorMacro("Audio writer: no FileName.");
    return;
  }
  sonicvolume::AudioFileSettings settings;
  if (this->Format == AUTO)
  {
    if (!sonicvolume::AudioContainerFromPath(this->FileName, settings.container))
    {
      vtkErrorMacro("Audio writer: cannot tell the format from the file name '"
        << this->FileName << "' (.wav, .flac, .ogg or .oga); set Format. Nothing written.");
      return;
    }
  }
  else
  {
    settings.container = static_cast<sonicvolume::AudioContainer>(this->Format - WAV);
  }
  settings.encoding = this->Encoding == FLOAT32 ? sonicvolume::WavEncoding::Float32
                                                : sonicvolume::WavEncoding::PCM16;
  settings.vorbisQuality = this->VorbisQuality;

  // Only audio tables: the SampleRate field data says the rows are samples. A mode table, a
  // comparison table or a spreadsheet of numbers has none, and writing its float columns as
  // channels would make a "sound" of a few dozen samples.
  vtkDataArray* r = vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("SampleRate"));
  if (!r || r->GetNumberOfTuples() < 1 || r->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("Audio writer: the table is not an audio table (no SampleRate in its field "
                  "data). Save the Audio output (port 0) of Ray Sonification or Symmetry Probe. "
                  "Nothing written.");
    return;
  }
  const double rate = r->GetTuple1(0);
  if (!(rate >= 1.0 && rate <= 9999999.0))
  {
    vtkErrorMacro("Audio writer: SampleRate " << rate
                                            << " Hz is outside the range this writer accepts, "
                                               "1 to 9999999 Hz (44100 or 48000 for ordinary players).");
    return;
  }
  if (rate != std::floor(rate))
  {
    vtkErrorMacro("Audio writer: SampleRate " << rate << " is not a whole number of Hz.");
    return;
  }
  std::vector<std::vector<float>> channels;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    vtkDataArray* column = vtkDataArray::SafeDownCast(table->GetColumn(c));
    const char* name = table->GetColumnName(c);
    if (!column || column->GetNumberOfComponents() != 1 || (name && std::string(name) == "Time") ||
      !(column->GetDataType() == VTK_FLOAT || column->GetDataType() == VTK_DOUBLE))
    {
      continue;
    }
    std::vector<float> samples(static_cast<size_t>(column->GetNumberOfTuples()));
    for (vtkIdType n = 0; n < column->GetNumberOfTuples(); ++n)
    {
      samples[n] = static_cast<float>(column->GetTuple1(n));
    }
    channels.push_back(std::move(samples));
  }
  if (channels.empty())
  {
    vtkErrorMacro("Audio writer: the table has no audio column (float columns other than "
                  "Time). Save output 0 of Ray Sonification.");
    return;
  }
  std::string error;
  if (!sonicvolume::WriteAudioFile(this->FileName, channels, static_cast<int>(rate), settings, error))
  {
    vtkErrorMacro("Audio writer: " << error);
  }
}

void vtkWAVWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Encoding: " << (this->Encoding == FLOAT32 ? "FLOAT32" : "PCM16") << "\n";
  os << indent << "Format: " << this->Format << "\n";
  os << indent << "VorbisQuality: " << this->VorbisQuality << "\n";
}
