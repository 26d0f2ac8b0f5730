#include "vtkSMSonicSoundMatrixDomain.h"

#include "vtkObjectFactory.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMInputProperty.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMUncheckedPropertyHelper.h"

vtkStandardNewMacro(vtkSMSonicSoundMatrixDomain);

bool vtkSMSonicSoundMatrixDomain::IsSoundMatrix(vtkPVDataInformation* info)
{
  if (!info || !info->DataSetTypeIsA("vtkImageData"))
  {
    return false;
  }
  vtkPVDataSetAttributesInformation* points = info->GetPointDataInformation();
  vtkPVArrayInformation* keys = points ? points->GetArrayInformation("MIDIKey") : nullptr;
  if (!keys || keys->GetNumberOfComponents() != 1)
  {
    return false;
  }
  // One point thick along z: a 2-D image of columns along x and rays along y (the filter
  // refuses a volume with an error, so the menu must not offer it there either).
  const int* extent = info->GetExtent();
  return extent && extent[5] == extent[4] && extent[1] >= extent[0] && extent[3] >= extent[2];
}

int vtkSMSonicSoundMatrixDomain::IsInDomain(vtkSMProperty* property)
{
  if (this->IsOptional)
  {
    return IN_DOMAIN;
  }
  if (!vtkSMInputProperty::SafeDownCast(property))
  {
    return NOT_IN_DOMAIN;
  }
  vtkSMUncheckedPropertyHelper helper(property);
  for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
  {
    vtkSMSourceProxy* source = vtkSMSourceProxy::SafeDownCast(helper.GetAsProxy(i));
    if (!source || !IsSoundMatrix(source->GetDataInformation(helper.GetOutputPort(i))))
    {
      return NOT_IN_DOMAIN;
    }
  }
  return IN_DOMAIN;
}

void vtkSMSonicSoundMatrixDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Accepts: 2-D image data with the one-component point array MIDIKey\n";
}
