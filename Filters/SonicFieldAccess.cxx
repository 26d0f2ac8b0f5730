#include "SonicFieldAccess.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace sonicvolume
{
namespace adapter
{

double ValueOf(vtkDataArray* array, vtkIdType t, int component)
{
  if (component >= 0)
  {
    return array->GetComponent(t, component);
  }
  double sum = 0.0;
  for (int c = 0; c < array->GetNumberOfComponents(); ++c)
  {
    const double v = array->GetComponent(t, c);
    sum += v * v;
  }
  return std::sqrt(sum);
}

namespace
{
template <typename ArrayT>
bool AllocateAOS(ArrayT* array, vtkIdType tuples)
{
  using ValueT = typename ArrayT::ValueType;
  const vtkIdType values = tuples * array->GetNumberOfComponents();
  if (tuples < 0 || values / std::max(1, array->GetNumberOfComponents()) != tuples ||
    static_cast<std::uint64_t>(values) > std::numeric_limits<std::size_t>::max() / sizeof(ValueT))
  {
    return false;
  }
  void* memory = std::malloc(std::max<std::size_t>(1, static_cast<std::size_t>(values) * sizeof(ValueT)));
  if (!memory)
  {
    return false;
  }
  array->SetArray(static_cast<ValueT*>(memory), values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return true;
}
} // namespace

bool AllocateTuples(vtkDataArray* array, vtkIdType tuples)
{
  if (auto* f = vtkFloatArray::SafeDownCast(array))
  {
    return AllocateAOS(f, tuples);
  }
  if (auto* d = vtkDoubleArray::SafeDownCast(array))
  {
    return AllocateAOS(d, tuples);
  }
  if (auto* i = vtkIntArray::SafeDownCast(array))
  {
    return AllocateAOS(i, tuples);
  }
  array->SetNumberOfTuples(tuples);
  return array->GetNumberOfTuples() == tuples;
}

bool IsFirstPiece(vtkInformation* outInfo)
{
  return !outInfo || !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) ||
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) == 0;
}

void RequestWholeExtent(vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (outInfo && inInfo)
  {
    if (!IsFirstPiece(outInfo))
    {
      return;
    }
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int whole[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
  }
}

RegularGrid GridOf(vtkImageData* image, vtkDataArray* array, int component)
{
  RegularGrid grid;
  int extent[6];
  image->GetExtent(extent);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    grid.dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    grid.spacing[a] = spacing[a];
    grid.origin[a] = origin[a] + extent[2 * a] * spacing[a];
  }
  const vtkIdType nx = grid.dims[0];
  const vtkIdType nxy = nx * grid.dims[1];
  // Fast paths for the common single-component float and double arrays.
  if (component == 0 && array->GetNumberOfComponents() == 1)
  {
    if (auto* f = vtkFloatArray::SafeDownCast(array))
    {
      const float* v = f->GetPointer(0);
      grid.value = [v, nx, nxy](int i, int j, int k) { return static_cast<double>(v[i + j * nx + k * nxy]); };
      return grid;
    }
    if (auto* d = vtkDoubleArray::SafeDownCast(array))
    {
      const double* v = d->GetPointer(0);
      grid.value = [v, nx, nxy](int i, int j, int k) { return v[i + j * nx + k * nxy]; };
      return grid;
    }
  }
  grid.value = [array, component, nx, nxy](int i, int j, int k) {
    return ValueOf(array, i + j * nx + k * nxy, component);
  };
  return grid;
}

bool FiniteRange(vtkDataArray* array, int component, double range[2])
{
  // VTK keeps the range in the array's information, keyed on the array's modification time:
  // a ray move, a new pattern or a new tonic on unchanged data reads no value again. VTK's
  // component -1 is the Euclidean magnitude, as ours.
  const int numComps = array->GetNumberOfComponents();
  array->GetFiniteRange(range, numComps == 1 ? 0 : component);
  return range[0] <= range[1]; // VTK leaves [max, lowest] when no value is finite
}

} // namespace adapter
} // namespace sonicvolume
