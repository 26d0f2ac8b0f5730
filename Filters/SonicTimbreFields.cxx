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
