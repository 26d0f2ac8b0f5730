#include "SonicTimbreFields.h"

#include "Timbre.h"

#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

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

} // namespace adapter
} // namespace sonicvolume
