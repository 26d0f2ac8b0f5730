// Private to the SonicVolume::Filters module: how the filters view VTK data for the plain C++
// libraries: a mapped value of a tuple, image point data as the core's RegularGrid, finite
// ranges, whole-extent requests and output arrays allocated without aborting the process.
#ifndef SonicFieldAccess_h
#define SonicFieldAccess_h

#include "RayMarch.h"
#include "ScaleMapping.h"

#include "vtkType.h"

#include <cmath>

class vtkDataArray;
class vtkImageData;
class vtkInformation;

namespace sonicvolume
{
namespace adapter
{

/// The value of tuple t of a typed tuple range (vtk::DataArrayTupleRange) that is mapped:
/// one component, or the Euclidean magnitude when component < 0. Templated so that array
/// loops dispatched by vtkArrayDispatch make no virtual call per value.
template <typename TupleRangeT>
inline double ScalarOf(const TupleRangeT& tuples, vtkIdType t, int component)
{
  const auto tuple = tuples[t];
  if (component >= 0)
  {
    return static_cast<double>(tuple[component]);
  }
  double sum = 0.0;
  for (const auto v : tuple)
  {
    const double d = static_cast<double>(v);
    sum += d * d;
  }
  return std::sqrt(sum);
}

/// The value of tuple t that is mapped (one component or the magnitude), through the
/// generic vtkDataArray API: for the few values a ray needs, not for whole-array loops.
double ValueOf(vtkDataArray* array, vtkIdType t, int component);

/// A view of image point data as the core's RegularGrid, for the exact march (no copy of the
/// volume): direct reads for one-component float and double arrays, ValueOf otherwise.
RegularGrid GridOf(vtkImageData* image, vtkDataArray* array, int component);

/// Gives a fresh float, double or int array `tuples` tuples (of its number of components)
/// without VTK's own allocation, which aborts the process on failure in builds without NDEBUG
/// (Debian's): the memory comes from malloc and is handed over with SetArray. False, with the
/// array left empty, when the memory cannot be had. Other array types: SetNumberOfTuples.
bool AllocateTuples(vtkDataArray* array, vtkIdType tuples);

/// Asks an input (its pipeline information) for its whole extent, when it is structured:
/// for filters that need the whole field whatever the downstream request. In a distributed
/// run (outInfo given) only the first piece asks, and for the whole data as one piece (VTK's
/// executive takes piece r of n as satisfying a whole extent asked with it); the other pieces
/// keep their request: such a filter makes its result once, on piece 0 (IsFirstPiece).
void RequestWholeExtent(vtkInformation* inInfo, vtkInformation* outInfo = nullptr);

/// False for the pieces after the first of a distributed request on `outInfo`.
bool IsFirstPiece(vtkInformation* outInfo);

/// Finite [min, max] of the mapped value (one component, or the magnitude for -1). VTK's
/// cached range of the array: computed once per modification of the array, free after that.
/// Returns false when there is no finite value.
bool FiniteRange(vtkDataArray* array, int component, double range[2]);

} // namespace adapter
} // namespace sonicvolume

#endif
