// Private to the SonicVolume::Filters module: views of a vtkDataSet's array as the core scan's
// fields (RayScan.h): a sampler at world points for the fixed-step march, and image point
// data as a GridField for the exact march.
#ifndef SonicFieldSampler_h
#define SonicFieldSampler_h

#include "RayScan.h"

#include "vtkNew.h"

#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkGenericCell;
class vtkIdList;
class vtkImageData;
class vtkStaticCellLocator;

namespace sonicvolume
{
namespace adapter
{

/// Samples a dataset's array at world positions: the dataset's own cell interpolation for point
/// data, the containing cell's value for cell data. vtkImageData finds its cells analytically;
/// other datasets go through a static cell locator.
class FieldSampler
{
public:
  FieldSampler(vtkDataSet* data, vtkDataArray* array, bool pointData, int component);
  ~FieldSampler();

  /// The value at x, or false when x is outside every cell of this dataset.
  bool Sample(const double x[3], double& value);

private:
  vtkDataSet* Data;
  vtkDataArray* Array;
  bool PointData;
  int Component;
  vtkNew<vtkStaticCellLocator> Locator;
  vtkNew<vtkGenericCell> Cell;
  vtkNew<vtkIdList> Ids;
  std::vector<double> Weights;
};

/// Image point data as the core's grid (GridOf, no copy), with the image's direction matrix
/// as the world-to-grid transform when it is not the identity: RayScan::MarchExact takes the
/// ray into the grid's axis-aligned frame with it and scales the distances back.
GridField ImageField(vtkImageData* image, vtkDataArray* array, int component);

} // namespace adapter
} // namespace sonicvolume

#endif
