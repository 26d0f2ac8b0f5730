#include "SonicFieldSampler.h"

#include "SonicFieldAccess.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>

namespace sonicvolume
{
namespace adapter
{

FieldSampler::FieldSampler(vtkDataSet* data, vtkDataArray* array, bool pointData, int component)
  : Data(data)
  , Array(array)
  , PointData(pointData)
  , Component(component)
{
  this->Weights.resize(std::max(8, data->GetMaxCellSize()));
  if (!vtkImageData::SafeDownCast(data))
  {
    this->Locator->SetDataSet(data);
    this->Locator->BuildLocator();
  }
}

FieldSampler::~FieldSampler() = default;

bool FieldSampler::Sample(const double x[3], double& value)
{
  double pcoords[3];
  int subId = 0;
  double p[3] = { x[0], x[1], x[2] };
  vtkIdType cellId = -1;
  if (vtkImageData::SafeDownCast(this->Data))
  {
    cellId = this->Data->FindCell(p, nullptr, -1, 1e-12, subId, pcoords, this->Weights.data());
  }
  else
  {
    cellId = this->Locator->FindCell(p, 1e-12, this->Cell, subId, pcoords, this->Weights.data());
  }
  if (cellId < 0)
  {
    return false;
  }
  if (!this->PointData)
  {
    value = ValueOf(this->Array, cellId, this->Component);
    return true;
  }
  this->Data->GetCellPoints(cellId, this->Ids);
  value = 0.0;
  for (vtkIdType i = 0; i < this->Ids->GetNumberOfIds(); ++i)
  {
    value += this->Weights[i] * ValueOf(this->Array, this->Ids->GetId(i), this->Component);
  }
  return true;
}

GridField ImageField(vtkImageData* image, vtkDataArray* array, int component)
{
  GridField field;
  field.grid = GridOf(image, array, component);
  const double* d = image->GetDirectionMatrix()->GetData();
  bool identity = true;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      identity = identity && d[3 * r + c] == (r == c ? 1.0 : 0.0);
    }
  }
  if (!identity)
  {
    // The grid's frame: origin + index * spacing, the image without its rotation.
    field.toGrid = [image](const double world[3], double local[3]) {
      double origin[3], spacing[3];
      image->GetOrigin(origin);
      image->GetSpacing(spacing);
      image->TransformPhysicalPointToContinuousIndex(world, local);
      for (int a = 0; a < 3; ++a)
      {
        local[a] = origin[a] + local[a] * spacing[a];
      }
    };
  }
  return field;
}

} // namespace adapter
} // namespace sonicvolume
