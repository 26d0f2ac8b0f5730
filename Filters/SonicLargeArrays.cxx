#include "SonicLargeArrays.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"

#include <cstdint>
#include <cstdlib>

#include <sys/mman.h>

namespace sonicvolume
{
namespace adapter
{

void* AllocateLarge(std::size_t bytes)
{
  constexpr std::size_t hugePage = std::size_t(2) << 20;
  if (bytes < 2 * hugePage)
  {
    return std::malloc(bytes);
  }
  if (bytes > static_cast<std::size_t>(-1) - hugePage)
  {
    return nullptr;
  }
  // aligned_alloc needs a size that is a multiple of the alignment.
  const std::size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
  void* memory = std::aligned_alloc(hugePage, rounded);
#ifdef MADV_HUGEPAGE
  if (memory)
  {
    // Advice only: without transparent huge pages the memory is still good.
    madvise(memory, rounded, MADV_HUGEPAGE);
  }
#endif
  return memory;
}

void* AllocateLargeZeroed(std::size_t bytes)
{
  void* memory = std::calloc(bytes, 1);
#ifdef MADV_HUGEPAGE
  constexpr std::size_t hugePage = std::size_t(2) << 20;
  if (memory && bytes >= 2 * hugePage)
  {
    // The 2 MiB-aligned interior of the block: advice only, and only where it can apply.
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(memory) + hugePage - 1) / hugePage * hugePage;
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(memory) + bytes) / hugePage * hugePage;
    if (end > begin)
    {
      madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    }
  }
#endif
  return memory;
}

void SetKnownRange(vtkDataArray* array, double lo, double hi)
{
  if (!array || !(lo <= hi) || array->GetNumberOfComponents() != 1)
  {
    return;
  }
  const double range[2] = { lo, hi };
  // Set after the array's Modified(): VTK trusts a cached range whose information is newer
  // than the array.
  for (vtkInformationInformationVectorKey* key :
    { vtkAbstractArray::PER_COMPONENT(), vtkAbstractArray::PER_FINITE_COMPONENT() })
  {
    vtkNew<vtkInformationVector> perComponent;
    perComponent->SetNumberOfInformationObjects(1);
    perComponent->GetInformationObject(0)->Set(vtkDataArray::COMPONENT_RANGE(), range, 2);
    array->GetInformation()->Set(key, perComponent);
  }
}

} // namespace adapter
} // namespace sonicvolume
