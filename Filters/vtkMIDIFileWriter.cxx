#include "vtkMIDIFileWriter.h"

#include "AudioFormats.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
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
  if (this->Program < -1 || this->Program > 127)
  {
    // A state file or script can set any integer; clamping would write another instrument.
    vtkErrorMacro("MIDI writer: Program must be in -1..127 (-1: the input's GMProgram; 0-127: a "
                  "General MIDI program, 0-based), got " << this->Program << ". Nothing written.");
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
  if (lastRay > 0xFFFD)
  {
    vtkErrorMacro("MIDI writer: ray index " << lastRay << " exceeds the 65534 tracks a MIDI file "
                                            << "can hold. Nothing written.");
    return;
  }
  if (this->Tracks == ONE_RAY && (this->RayIndex < 0 || this->RayIndex > lastRay))
  {
    vtkErrorMacro("MIDI writer: RayIndex " << this->RayIndex << " does not exist; the mode table "
                                           << "holds ray" << (lastRay > 0 ? "s 0.." : " ")
                                           << lastRay << ". Nothing written.");
    return;
  }
  // rays[r]: the modes of ray r (all of them with EVERY_RAY, ray RayIndex alone with ONE_RAY).
  std::vector<std::vector<sonicvolume::Mode>> rays(this->Tracks == EVERY_RAY ? lastRay + 1 : 1);
  std::vector<vtkIdType> written; // the rows that become notes' modes
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    const int rayOfRow = ray ? static_cast<int>(ray->GetTuple1(r)) : 0;
    if (rayOfRow < 0 || (this->Tracks == ONE_RAY && rayOfRow != this->RayIndex))
    {
      continue;
    }
    sonicvolume::Mode m;
    m.onset = onset->GetTuple1(r);
    m.duration = duration->GetTuple1(r);
    m.key = static_cast<int>(key->GetTuple1(r));
    m.amplitude = amplitude->GetTuple1(r);
    rays[this->Tracks == EVERY_RAY ? rayOfRow : 0].push_back(m);
    written.push_back(r);
  }
  sonicvolume::MidiFileParameters params;
  if (!this->ResolveProgram(table, written, params.program))
  {
    return;
  }
  params.tempoBpm = this->TempoBPM;
  std::string error;
  if (!sonicvolume::WriteMidiFileTracks(this->FileName, rays, params, error))
  {
    vtkErrorMacro("MIDI writer: " << error);
  }
}

bool vtkMIDIFileWriter::ResolveProgram(
  vtkTable* table, const std::vector<vtkIdType>& rows, int& program)
{
  program = this->Program;
  if (program >= 0)
  {
    return true; // the override
  }
  program = 0; // GM's default instrument when the input names none
  // The column (Ray Sonification's mode table), read at the written rows; else field data.
  vtkDataArray* column = vtkDataArray::SafeDownCast(table->GetColumnByName("GMProgram"));
  vtkDataArray* field = table->GetFieldData()
    ? vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("GMProgram"))
    : nullptr;
  double value = 0.0;
  if (column && !rows.empty())
  {
    value = column->GetTuple1(rows.front());
    for (vtkIdType r : rows)
    {
      if (column->GetTuple1(r) != value)
      {
        vtkWarningMacro("MIDI writer: the modes have different GMProgram values; every track "
                        "gets the first one, " << value << " (set Program to choose).");
        break;
      }
    }
  }
  else if (field && field->GetNumberOfTuples() >= 1)
  {
    value = field->GetTuple1(0);
  }
  else
  {
    return true;
  }
  if (!(value >= 0.0 && value <= 127.0) || value != static_cast<int>(value))
  {
    vtkErrorMacro("MIDI writer: the input's GMProgram " << value << " is not a General MIDI "
                  "program (0-127); set Program to override it. Nothing written.");
    return false;
  }
  program = static_cast<int>(value);
  return true;
}

void vtkMIDIFileWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Tracks: " << (this->Tracks == EVERY_RAY ? "EVERY_RAY" : "ONE_RAY") << "\n";
  os << indent << "RayIndex: " << this->RayIndex << "\n";
  os << indent << "Program: " << this->Program << "\n";
  os << indent << "TempoBPM: " << this->TempoBPM << "\n";
}
