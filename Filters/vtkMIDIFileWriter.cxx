#include "vtkMIDIFileWriter.h"

#include "AudioFormats.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkMIDIFileWriter);

int vtkMIDIFileWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

void vtkMIDIFileWriter::WriteData()
{
  vtkTable* table = vtkTable::SafeDownCast(this->GetInput());
  if (!table || this->FileName.empty())
  {
    vtkErrorMacro("MIDI writer: needs a mode table input and a FileName.");
    return;
  }
  auto column = [table](const char* name) {
    return vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  };
  vtkDataArray* onset = column("Onset");
  vtkDataArray* duration = column("Duration");
  vtkDataArray* key = column("MIDIKey");
  vtkDataArray* amplitude = column("Amplitude");
  vtkDataArray* ray = column("RayIndex");
  if (!onset || !duration || !key || !amplitude)
  {
    vtkErrorMacro("MIDI writer: the table lacks Onset, Duration, MIDIKey or Amplitude. Save "
                  "output 2 (the modes) of Ray Sonification.");
    return;
  }
  // The rays the table holds: RayIndex must name one of them (a table without a RayIndex
  // column is one ray, 0). An empty table is a ray without modes: only ray 0 exists then.
  int lastRay = 0;
  if (ray)
  {
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      lastRay = std::max(lastRay, static_cast<int>(ray->GetTuple1(r)));
    }
  }
  if (this->RayIndex < 0 || this->RayIndex > lastRay)
  {
    vtkErrorMacro("MIDI writer: RayIndex " << this->RayIndex << " does not exist; the mode table "
                                           << "holds ray" << (lastRay > 0 ? "s 0.." : " ")
                                           << lastRay << ". Nothing written.");
    return;
  }
  std::vector<sonicvolume::Mode> modes;
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    if (ray && static_cast<int>(ray->GetTuple1(r)) != this->RayIndex)
    {
      continue;
    }
    sonicvolume::Mode m;
    m.onset = onset->GetTuple1(r);
    m.duration = duration->GetTuple1(r);
    m.key = static_cast<int>(key->GetTuple1(r));
    m.amplitude = amplitude->GetTuple1(r);
    modes.push_back(m);
  }
  sonicvolume::MidiFileParameters params;
  params.program = this->Program;
  params.tempoBpm = this->TempoBPM;
  std::string error;
  if (!sonicvolume::WriteMidiFile(this->FileName, modes, params, error))
  {
    vtkErrorMacro("MIDI writer: " << error);
  }
}

void vtkMIDIFileWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "RayIndex: " << this->RayIndex << "\n";
  os << indent << "Program: " << this->Program << "\n";
  os << indent << "TempoBPM: " << this->TempoBPM << "\n";
}
