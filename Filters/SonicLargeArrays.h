// Private to the SonicVolume::Filters module: output arrays for whole fields, allocated so that
// filling them does not fault page by page.
//
// Why: on these VMs the first touch of a fresh 4 KiB page costs about 11 us, so a 256^3 output
// paid more in page faults than in mapping. Large arrays are 2 MiB-aligned with transparent
// huge pages advised (512x fewer faults), and a filter keeps its last output arrays to reuse
// them while no one else holds them (no allocation at all on re-execution).
#ifndef SonicLargeArrays_h
#define SonicLargeArrays_h

#include "vtkAOSDataArrayTemplate.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstddef>
#include <new>

class vtkDataArray;

namespace sonicvolume
{
namespace adapter
{

/// `bytes` of uninitialised memory to be released with free(): 2 MiB-aligned with huge pages
/// advised from 4 MiB up, plain malloc below. Null when the memory cannot be had.
void* AllocateLarge(std::size_t bytes);

/// `bytes` of zeroed memory to be released with free(): calloc, whose large blocks are fresh
/// mappings the kernel zeroes on first touch (no pass writing zeros), with huge pages advised
/// on their aligned interior. Null when the memory cannot be had.
void* AllocateLargeZeroed(std::size_t bytes);

/// A one-component AOS array of `tuples` values named `name` on memory from AllocateLarge,
/// freed by the array itself. Null (nothing allocated) when the memory cannot be had.
/// With `zeroed`, every value starts at 0 (AllocateLargeZeroed).
template <typename ArrayT>
vtkSmartPointer<ArrayT> NewLargeArray(const char* name, vtkIdType tuples, bool zeroed = false)
{
  using ValueT = typename ArrayT::ValueType;
  const std::size_t count = static_cast<std::size_t>(tuples > 0 ? tuples : 0);
  const std::size_t bytes = (count > 0 ? count : 1) * sizeof(ValueT);
  void* memory = zeroed ? AllocateLargeZeroed(bytes) : AllocateLarge(bytes);
  if (!memory)
  {
    return nullptr;
  }
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetArray(static_cast<ValueT*>(memory), tuples, 0, ArrayT::VTK_DATA_ARRAY_FREE);
  return array;
}

/// Two arrays a filter keeps between executions. Two, because ParaView keeps the previous
/// output alive until the new one replaces it (its post-filter behind every output port holds
/// a shallow copy): the array of the execution before that is free again, so alternating
/// between two never allocates, faults or zeroes fresh memory on re-execution.
template <typename ArrayT>
using KeptArrays = vtkSmartPointer<ArrayT>[2];

/// A kept array that can be written again for `tuples` values (only the holder references
/// it, so no output still shows it, and the size matches), else a new large array, which
/// replaces a kept one that is not free. Null when the memory cannot be had.
template <typename ArrayT>
ArrayT* ReuseOrNewLargeArray(KeptArrays<ArrayT>& kept, const char* name, vtkIdType tuples)
{
  for (vtkSmartPointer<ArrayT>& a : kept)
  {
    if (a && a->GetReferenceCount() == 1 && a->GetNumberOfTuples() == tuples &&
      a->GetNumberOfComponents() == 1)
    {
      return a;
    }
  }
  // Replace an empty slot, else one no output holds any more (of another size), else the
  // older one (the caller's outputs still hold it; only this reference is dropped).
  vtkSmartPointer<ArrayT>& slot = !kept[0] ? kept[0]
    : !kept[1]                              ? kept[1]
    : kept[0]->GetReferenceCount() == 1     ? kept[0]
                                            : kept[1];
  slot = NewLargeArray<ArrayT>(name, tuples);
  return slot;
}

/// Hands the range [lo, hi] of a one-component array that was just filled (and Modified())
/// to VTK's range cache, as GetRange and GetFiniteRange would store it: ParaView gathers the
/// range of every output array after each update (its data information), and VTK 9.2 needs
/// ~22 ns per value for a signed char range, more than the filter spent writing it. Does
/// nothing when lo > hi (an empty array) or the array has several components.
void SetKnownRange(vtkDataArray* array, double lo, double hi);

/// requestData() with a failed allocation (std::bad_alloc from a growing vector) turned into
/// a VTK error of `filter`, named `label`, and 0: never an abort of the user's ParaView. For
/// the ProcessRequest of every filter that allocates by request size.
template <typename RequestDataT>
int ReportingOutOfMemory(vtkObject* filter, const char* label, RequestDataT&& requestData)
{
  try
  {
    return requestData();
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorWithObjectMacro(filter, << label << ": not enough memory for this request (an "
                                    << "allocation failed); reduce its size.");
    return 0;
  }
}

} // namespace adapter
} // namespace sonicvolume

#endif
