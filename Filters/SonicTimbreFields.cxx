#include "SonicTimbreFields.h"

#include "Timbre.h"

#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

namespace sonicvolume
{
namespace adapter
{

std::string TimbreError(int timbre)
{
  if (timbre >= 0 && timbre < NumberOfTimbrePresets)
  {
    return std::string();
  }
  // The names the properties panel shows (the XML's enumeration).
  static const char* const labels[NumberOfTimbrePresets] = { "Sine", "Harmonic (organ)",
    "Bar (glockenspiel)", "Bell" };
  std::string presets;
  for (int t = 0; t < NumberOfTimbrePresets; ++t)
  {
    presets += (t == 0 ? "" : ", ") + std::to_string(t) + " " + labels[t];
  }
  return "Timbre must be in 0.." + std::to_string(NumberOfTimbrePresets - 1) + " (" + presets +
    "), got " + std::to_string(timbre);
}

void RecordTimbre(const Timbre& timbre, vtkFieldData* fieldData)
{
  vtkNew<vtkStringArray> name;
  name->SetName("Timbre");
  name->InsertNextValue(timbre.name);
  vtkNew<vtkIntArray> program;
  program->SetName("GMProgram");
  program->InsertNextValue(timbre.gmProgram);
  fieldData->RemoveArray("Timbre");
  fieldData->RemoveArray("GMProgram");
  fieldData->AddArray(name);
  fieldData->AddArray(program);
}

void RecordProgramColumn(const Timbre& timbre, vtkTable* modes)
{
  vtkNew<vtkIntArray> program;
  program->SetName("GMProgram");
  program->SetNumberOfTuples(modes->GetNumberOfRows());
  program->FillValue(timbre.gmProgram);
  modes->RemoveColumnByName("GMProgram");
  modes->AddColumn(program);
}

} // namespace adapter
} // namespace sonicvolume
