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
    vtkErrorMacro("WAV writer: the input is not a table.");
    return;
  }
  if (this->FileName.empty())
  {
    vtkErrorMacro("WAV writer: no FileName.");
    return;
  }
  double rate = 48000.0;
  if (vtkDataArray* r = vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("SampleRate")))
  {
    rate = r->GetTuple1(0);
  }
  if (!(rate >= 1.0 && rate <= 9999999.0))
  {
    vtkErrorMacro("WAV writer: SampleRate " << rate
                                            << " Hz is outside the range this writer accepts, "
                                               "1 to 9999999 Hz (44100 or 48000 for ordinary players).");
    return;
  }
  if (rate != std::floor(rate))
  {
    vtkErrorMacro("WAV writer: SampleRate " << rate << " is not a whole number of Hz.");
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
    vtkErrorMacro("WAV writer: the table has no audio column (float columns other than Time). "
                  "Save output 0 of Ray Sonification.");
    return;
  }
  std::string error;
  if (!sonicvolume::WriteWav(this->FileName, channels, static_cast<int>(rate),
        this->Encoding == FLOAT32 ? sonicvolume::WavEncoding::Float32 : sonicvolume::WavEncoding::PCM16,
        error))
  {
    vtkErrorMacro("WAV writer: " << error);
  }
}

void vtkWAVWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Encoding: " << (this->Encoding == FLOAT32 ? "FLOAT32" : "PCM16") << "\n";
}
