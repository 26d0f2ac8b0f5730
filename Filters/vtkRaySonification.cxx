#include "vtkRaySonification.h"

#include "Binaural.h"
#include "SofaHrtf.h"
#include "ModalSynth.h"
#include "RayMarch.h"
#include "ScaleMapping.h"
#include "SonicAllCoresScope.h"
#include "SonicLargeArrays.h"
#include "SonicFieldAccess.h"
#include "SonicMappingHolder.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIDIMapping.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <new>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRaySonification);

namespace
{
using sonicvolume::ModalArea;

// The limits the proxy's XML states (RaySonification.xml), enforced here too for scripts.
constexpr int MaximumRays = 4096;
constexpr int MaximumMatrixColumns = 65536;

// Sets the size of a fresh array; false when the memory could not be had.
bool Allocate(vtkDataArray* array, vtkIdType tuples)
{
  return sonicvolume::adapter::AllocateTuples(array, tuples);
}

// One marched ray: its end points and its modal areas (distances from its Point1).
struct MarchedRay
{
  double P1[3];
  double P2[3];
  double Length = 0.0;
  bool Hit = false;
  double Entry = 0.0;
  double Exit = 0.0;
  std::vector<ModalArea> Areas;
};

double Distance(const double a[3], const double b[3])
{
  return std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
    (b[2] - a[2]) * (b[2] - a[2]));
}

// Samples a dataset's array at world positions: the dataset's own cell interpolation for point
// data, the containing cell's value for cell data. vtkImageData finds its cells analytically;
// other datasets go through a static cell locator.
class FieldSampler
{
public:
  FieldSampler(vtkDataSet* data, vtkDataArray* array, bool pointData, int component)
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

  // The value at x, or false when x is outside every cell of this dataset.
  bool Sample(const double x[3], double& value)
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
      value = sonicvolume::adapter::ValueOf(this->Array, cellId, this->Component);
      return true;
    }
    this->Data->GetCellPoints(cellId, this->Ids);
    value = 0.0;
    for (vtkIdType i = 0; i < this->Ids->GetNumberOfIds(); ++i)
    {
      value += this->Weights[i] *
        sonicvolume::adapter::ValueOf(this->Array, this->Ids->GetId(i), this->Component);
    }
    return true;
  }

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


// Sorts areas gathered from several pieces and joins neighbours of the same key.
void MergeAreas(std::vector<ModalArea>& areas, double tolerance)
{
  std::sort(areas.begin(), areas.end(),
    [](const ModalArea& a, const ModalArea& b) { return a.start < b.start; });
  std::vector<ModalArea> merged;
  for (const ModalArea& a : areas)
  {
    if (!merged.empty() && merged.back().key == a.key && merged.back().degree == a.degree &&
      a.start - merged.back().end <= tolerance)
    {
      merged.back().end = std::max(merged.back().end, a.end);
    }
    else
    {
      merged.push_back(a);
    }
  }
  areas.swap(merged);
}

vtkMultiProcessController* ParallelController()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return (c && c->GetNumberOfProcesses() > 1) ? c : nullptr;
}

// The spatialisation settings of the filter, gathered for SpatializeRay.
struct SpatialSettings
{
  int mode = 0; // vtkRaySonification::Spatializations
  std::string hrtfFile;
  bool automatic = true;
  double position[3], forward[3], up[3];
  double referenceDistance = 0.0;
  double sampleRate = 48000.0;
};

// Renders ray 0's mono audio as the source moving along the scan (linearly from the entry
// point at t = 0 to the exit point at `duration`) for the listener, then normalises the pair.
bool SpatializeRay(const MarchedRay& ray, double duration, const double bounds[6],
  const SpatialSettings& settings, const sonicvolume::SynthParameters& synth,
  const std::vector<float>& mono, std::vector<float>& left, std::vector<float>& right,
  std::string& description, std::string& error, const sonicvolume::ProgressCallback& progress)
{
  double entry[3], exit[3], middle[3];
  const double d0 = ray.Hit ? ray.Entry : 0.0, d1 = ray.Hit ? ray.Exit : ray.Length;
  for (int a = 0; a < 3; ++a)
  {
    const double dir = (ray.P2[a] - ray.P1[a]) / ray.Length;
    entry[a] = ray.P1[a] + dir * d0;
    exit[a] = ray.P1[a] + dir * d1;
    middle[a] = 0.5 * (entry[a] + exit[a]);
  }
  sonicvolume::Trajectory path;
  path.times = { 0.0, duration };
  path.points = { { entry[0], entry[1], entry[2] }, { exit[0], exit[1], exit[2] } };

  sonicvolume::Listener listener;
  if (settings.automatic)
  {
    // ParaView's default camera: looking down -z at the centre, +y up, at the distance that
    // fits the bounding sphere in the 30 degree view angle (vtkRenderer::ResetCamera).
    double radius = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      listener.position[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
      radius += 0.25 * (bounds[2 * a + 1] - bounds[2 * a]) * (bounds[2 * a + 1] - bounds[2 * a]);
    }
    radius = std::sqrt(radius);
    listener.position[2] += radius > 0.0 ? radius / std::sin(vtkMath::RadiansFromDegrees(15.0)) : 1.0;
    const double forward[3] = { 0.0, 0.0, -1.0 }, up[3] = { 0.0, 1.0, 0.0 };
    std::copy(forward, forward + 3, listener.forward);
    std::copy(up, up + 3, listener.up);
  }
  else
  {
    std::copy(settings.position, settings.position + 3, listener.position);
    std::copy(settings.forward, settings.forward + 3, listener.forward);
    std::copy(settings.up, settings.up + 3, listener.up);
  }

  sonicvolume::SpatialParameters params;
  params.mode = settings.mode == vtkRaySonification::HRTF ? sonicvolume::SpatialMode::Hrtf
                                                          : sonicvolume::SpatialMode::StereoPan;
  params.sampleRate = settings.sampleRate;
  params.referenceDistance = settings.referenceDistance > 0.0
    ? settings.referenceDistance
    : std::sqrt(vtkMath::Distance2BetweenPoints(listener.position, middle));
  description = params.mode == sonicvolume::SpatialMode::Hrtf ? "" : "constant-power pan";
  if (params.mode == sonicvolume::SpatialMode::Hrtf)
  {
    params.hrtf = sonicvolume::OpenSofaHrtf(settings.hrtfFile, settings.sampleRate, error);
    if (!params.hrtf)
    {
      error += " (choose another HRTF File, or Spatialization Stereo Pan or Mono)";
      return false;
    }
    description = params.hrtf->Description();
  }
  sonicvolume::SpatialReport report;
  if (!sonicvolume::Spatialize(mono, path, listener, params, left, right, report, error, progress))
  {
    return false;
  }
  sonicvolume::NormalizeChannels({ &left, &right }, synth.normalization, synth.peakLevel);
  return true;
}
} // namespace

struct vtkRaySonification::Internals
{
  std::vector<MarchedRay> Rays;
  sonicvolume::ScaleMapping Mapping;
  std::string ArrayName;
  bool Valid = false;
};

vtkRaySonification::vtkRaySonification()
  : Mapping(vtkSmartPointer<vtkMIDIMapping>::New())
  , Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(4);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->MarchParametersTime.Modified();
  this->SetHRTFFile("/usr/share/libmysofa/default.sofa");
}

vtkRaySonification::~vtkRaySonification()
{
  this->SetHRTFFile(nullptr);
}

bool vtkRaySonification::DataBounds(
  vtkDataSet* input, vtkInformationVector** inputVector, double bounds[6])
{
  // The whole data's bounds: from the whole extent for image data (the request may have
  // cropped the input to the rays' sub-extent), else the input's, reduced over the ranks.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (vtkImageData::SafeDownCast(input) && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int whole[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    vtkImageData* image = vtkImageData::SafeDownCast(input);
    // The eight corners of the whole extent through the image's index-to-physical transform
    // (its direction matrix included).
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::numeric_limits<double>::infinity();
      bounds[2 * a + 1] = -std::numeric_limits<double>::infinity();
    }
    for (int corner = 0; corner < 8; ++corner)
    {
      double x[3];
      image->TransformIndexToPhysicalPoint(whole[(corner & 1) ? 1 : 0], whole[(corner & 2) ? 3 : 2],
        whole[(corner & 4) ? 5 : 4], x);
      for (int a = 0; a < 3; ++a)
      {
        bounds[2 * a] = std::min(bounds[2 * a], x[a]);
        bounds[2 * a + 1] = std::max(bounds[2 * a + 1], x[a]);
      }
    }
  }
  else
  {
    input->GetBounds(bounds);
    if (!vtkMath::AreBoundsInitialized(bounds))
    {
      for (int a = 0; a < 3; ++a)
      {
        bounds[2 * a] = std::numeric_limits<double>::infinity();
        bounds[2 * a + 1] = -std::numeric_limits<double>::infinity();
      }
    }
  }
  if (vtkMultiProcessController* controller = ParallelController())
  {
    double local[6], global[6];
    for (int a = 0; a < 3; ++a)
    {
      local[2 * a] = bounds[2 * a];
      local[2 * a + 1] = -bounds[2 * a + 1];
    }
    controller->AllReduce(local, global, 6, vtkCommunicator::MIN_OP);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = global[2 * a];
      bounds[2 * a + 1] = -global[2 * a + 1];
    }
  }
  return vtkMath::AreBoundsInitialized(bounds) && std::isfinite(bounds[0]);
}

void vtkRaySonification::SetMapping(vtkMIDIMapping* mapping)
{
  if (mapping && mapping != this->Mapping)
  {
    this->Mapping = mapping;
    this->MarchModified();
  }
}

vtkMIDIMapping* vtkRaySonification::GetMapping()
{
  return this->Mapping;
}

const char* vtkRaySonification::GetLegendAnnotations()
{
  return this->Mapping->GetLegendAnnotations();
}

void vtkRaySonification::SetScalarOpacityFunction(vtkPiecewiseFunction* function)
{
  if (function != this->ScalarOpacityFunction)
  {
    this->ScalarOpacityFunction = function;
    this->Modified();
  }
}

vtkPiecewiseFunction* vtkRaySonification::GetScalarOpacityFunction()
{
  return this->ScalarOpacityFunction;
}

vtkMTimeType vtkRaySonification::GetMTime()
{
  vtkMTimeType t = std::max(this->Superclass::GetMTime(), this->Mapping->GetMTime());
  if (this->ScalarOpacityFunction)
  {
    t = std::max(t, this->ScalarOpacityFunction->GetMTime());
  }
  return t;
}

void vtkRaySonification::MarchModified()
{
  this->MarchParametersTime.Modified();
  this->Modified();
}

// Setters of the march parameters also stamp MarchParametersTime, so RequestData can tell a
// change that needs a new march from one that only needs new audio.
#define SONIC_MARCH_SET3(name)                                                                     \
  void vtkRaySonification::Set##name(double x, double y, double z)                                \
  {                                                                                                \
    if (this->name[0] != x || this->name[1] != y || this->name[2] != z)                           \
    {                                                                                              \
      this->name[0] = x;                                                                           \
      this->name[1] = y;                                                                           \
      this->name[2] = z;                                                                           \
      this->MarchModified();                                                                       \
    }                                                                                              \
  }
#define SONIC_MARCH_SET(name, type)                                                                \
  void vtkRaySonification::Set##name(type value)                                                   \
  {                                                                                                \
    if (this->name != value)                                                                       \
    {                                                                                              \
      this->name = value;                                                                          \
      this->MarchModified();                                                                       \
    }                                                                                              \
  }
SONIC_MARCH_SET3(Point1)
SONIC_MARCH_SET3(Point2)
SONIC_MARCH_SET3(SweepVector)
SONIC_MARCH_SET(MarchMethod, int)
SONIC_MARCH_SET(StepSize, double)
SONIC_MARCH_SET(NumberOfRays, int)
SONIC_MARCH_SET(MatrixColumns, int)
#undef SONIC_MARCH_SET
#undef SONIC_MARCH_SET3

int vtkRaySonification::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkRaySonification::FillOutputPortInformation(int port, vtkInformation* info)
{
  static const char* const types[4] = { "vtkTable", "vtkPolyData", "vtkTable", "vtkImageData" };
  info->Set(vtkDataObject::DATA_TYPE_NAME(), types[port]);
  return 1;
}

vtkTypeBool vtkRaySonification::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(request, inputVector, outputVector);
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    return this->RequestUpdateExtent(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return sonicvolume::adapter::ReportingOutOfMemory(this, "Ray Sonification",
      [&] { return this->RequestData(request, inputVector, outputVector); });
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkRaySonification::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The sound matrix: MatrixColumns x NumberOfRays, produced whole.
  vtkInformation* matrixInfo = outputVector->GetInformationObject(3);
  const int extent[6] = { 0, std::max(1, this->MatrixColumns) - 1, 0,
    std::max(1, this->NumberOfRays) - 1, 0, 0 };
  matrixInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  for (int port = 0; port < 4; ++port)
  {
    outputVector->GetInformationObject(port)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  }
  return 1;
}

int vtkRaySonification::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // A request for the sound matrix (output 3, an image of columns x rays) must not reach the
  // field as its update extent, which the executive's default would copy upstream. For that
  // port, ask for this piece's share of the field instead; requests from the other outputs
  // (tables, polydata) keep the executive's default piece-to-extent translation.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  const int fromPort = request->Has(vtkExecutive::FROM_OUTPUT_PORT())
    ? request->Get(vtkExecutive::FROM_OUTPUT_PORT())
    : 0;
  int pieces = inInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? inInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  if (!inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 1; // unstructured input: pieces only
  }
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  if (fromPort == 3)
  {
    int piece = 0, ghosts = 0;
    pieces = 1;
    vtkInformation* outInfo = outputVector->GetInformationObject(3);
    if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
    {
      piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
      pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
      ghosts = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
    }
    vtkNew<vtkExtentTranslator> translator;
    int pieceExtent[6];
    translator->PieceToExtentThreadSafe(piece, pieces, ghosts, whole, pieceExtent,
      vtkExtentTranslator::BLOCK_MODE, 0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), piece);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), pieces);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), pieceExtent, 6);
  }
  // ...or, with a custom range and a single piece, only the sub-extent the rays cross (with
  // the data's own range the whole extent must be read to know that range).
  if (!this->Mapping->GetUseCustomRange() || pieces > 1 ||
    !inInfo->Has(vtkDataObject::SPACING()) || !inInfo->Has(vtkDataObject::ORIGIN()))
  {
    return 1;
  }
  if (inInfo->Has(vtkDataObject::DIRECTION()))
  {
    // An oriented image: the sub-extent below assumes axis-aligned axes, so read it whole.
    const double* direction = inInfo->Get(vtkDataObject::DIRECTION());
    for (int e = 0; e < 9; ++e)
    {
      if (direction[e] != (e % 4 == 0 ? 1.0 : 0.0))
      {
        return 1;
      }
    }
  }
  double origin[3], spacing[3];
  inInfo->Get(vtkDataObject::ORIGIN(), origin);
  inInfo->Get(vtkDataObject::SPACING(), spacing);
  double bounds[6];
  for (int a = 0; a < 3; ++a)
  {
    const double lo = origin[a] + whole[2 * a] * spacing[a];
    const double hi = origin[a] + whole[2 * a + 1] * spacing[a];
    bounds[2 * a] = std::min(lo, hi);
    bounds[2 * a + 1] = std::max(lo, hi);
  }
  int extent[6] = { VTK_INT_MAX, VTK_INT_MIN, VTK_INT_MAX, VTK_INT_MIN, VTK_INT_MAX, VTK_INT_MIN };
  bool any = false;
  const int rays = std::max(1, this->NumberOfRays);
  for (int j = 0; j < rays; ++j)
  {
    const double f = rays > 1 ? static_cast<double>(j) / (rays - 1) : 0.0;
    double p1[3], p2[3];
    for (int a = 0; a < 3; ++a)
    {
      p1[a] = this->Point1[a] + f * this->SweepVector[a];
      p2[a] = this->Point2[a] + f * this->SweepVector[a];
    }
    double t0, t1;
    if (!sonicvolume::ClipSegmentToBox(p1, p2, bounds, t0, t1))
    {
      continue;
    }
    any = true;
    for (int a = 0; a < 3; ++a)
    {
      if (spacing[a] == 0.0)
      {
        extent[2 * a] = whole[2 * a];
        extent[2 * a + 1] = whole[2 * a + 1];
        continue;
      }
      const double i0 = (p1[a] + t0 * (p2[a] - p1[a]) - origin[a]) / spacing[a];
      const double i1 = (p1[a] + t1 * (p2[a] - p1[a]) - origin[a]) / spacing[a];
      // One point of margin each side: the cells on the ray need all their corners.
      extent[2 * a] = std::min(extent[2 * a], static_cast<int>(std::floor(std::min(i0, i1))) - 1);
      extent[2 * a + 1] =
        std::max(extent[2 * a + 1], static_cast<int>(std::ceil(std::max(i0, i1))) + 1);
    }
  }
  if (!any)
  {
    return 1; // nothing crossed: the whole extent, and RequestData warns about the miss
  }
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = std::max(extent[2 * a], whole[2 * a]);
    extent[2 * a + 1] = std::min(extent[2 * a + 1], whole[2 * a + 1]);
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

bool vtkRaySonification::March(vtkDataSet* input, vtkInformationVector** inputVector)
{
  Internals& internal = *this->Internal;
  internal.Valid = false;
  internal.Rays.clear();
  vtkMultiProcessController* controller = ParallelController();

  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
  const bool localEmpty = input->GetNumberOfPoints() == 0;
  if (!array && !(localEmpty && controller))
  {
    vtkErrorMacro("Ray Sonification: no scalar array to sonify. Choose a point or cell array "
                  "in 'Scalars'.");
    return false;
  }
  if (array && association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkErrorMacro("Ray Sonification samples point or cell arrays only.");
    return false;
  }
  std::string error;
  int component = 0;
  if (array && !sonicvolume::adapter::SelectComponent(this->Mapping, array, component, error))
  {
    vtkErrorMacro("Ray Sonification: " << error << ".");
    return false;
  }
  internal.ArrayName = array && array->GetName() ? array->GetName() : "";

  // The value range: custom, or the data's finite range over every piece.
  double range[2] = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  if (this->Mapping->GetUseCustomRange())
  {
    this->Mapping->GetCustomRange(range);
    if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[1] > range[0]))
    {
      vtkErrorMacro("Ray Sonification: the custom range must satisfy min < max with finite "
                    "values; got ["
        << range[0] << ", " << range[1] << "].");
      return false;
    }
  }
  else
  {
    if (array)
    {
      sonicvolume::adapter::FiniteRange(array, component, range);
    }
    if (controller)
    {
      double local[2] = { range[0], -range[1] }, global[2];
      controller->AllReduce(local, global, 2, vtkCommunicator::MIN_OP);
      range[0] = global[0];
      range[1] = -global[1];
    }
    if (!(range[0] <= range[1]))
    {
      vtkWarningMacro("Ray Sonification: '" << internal.ArrayName
                                            << "' has no finite value; the whole ray follows "
                                               "the OutsideRange policy.");
      range[0] = range[1] = 0.0;
    }
  }
  if (!this->Mapping->ToCore(range[0], range[1], internal.Mapping, error))
  {
    vtkErrorMacro("Ray Sonification: " << error << ".");
    return false;
  }
  if (this->NumberOfRays < 1 || this->NumberOfRays > MaximumRays)
  {
    vtkErrorMacro("Ray Sonification: NumberOfRays must be in 1.." << MaximumRays << ", got "
                                                                 << this->NumberOfRays << ".");
    return false;
  }
  if (this->MatrixColumns < 1 || this->MatrixColumns > MaximumMatrixColumns)
  {
    vtkErrorMacro("Ray Sonification: MatrixColumns must be in 1.." << MaximumMatrixColumns
                                                                  << ", got " << this->MatrixColumns
                                                                  << ".");
    return false;
  }
  if (this->MarchMethod == FIXED_STEP && !(this->StepSize > 0.0 && std::isfinite(this->StepSize)))
  {
    vtkErrorMacro("Ray Sonification: StepSize must be a positive length, got " << this->StepSize);
    return false;
  }

  vtkImageData* image = vtkImageData::SafeDownCast(input);
  const bool exact = this->MarchMethod == EXACT && image &&
    association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  if (this->MarchMethod == EXACT && !exact && array)
  {
    vtkWarningMacro("Ray Sonification: exact crossings need image point data; marching "
                    "this input at the fixed StepSize of "
      << this->StepSize << " instead (boundaries within half a step).");
  }
  std::unique_ptr<FieldSampler> sampler;
  if (!exact && array && !localEmpty)
  {
    sampler.reset(new FieldSampler(
      input, array, association == vtkDataObject::FIELD_ASSOCIATION_POINTS, component));
  }
  double bounds[6];
  input->GetBounds(bounds);

  const int rays = this->NumberOfRays;
  internal.Rays.resize(rays);
  const std::int64_t maxSamples = static_cast<std::int64_t>(1) << 31;
  for (int j = 0; j < rays; ++j)
  {
    MarchedRay& ray = internal.Rays[j];
    const double f = rays > 1 ? static_cast<double>(j) / (rays - 1) : 0.0;
    for (int a = 0; a < 3; ++a)
    {
      ray.P1[a] = this->Point1[a] + f * this->SweepVector[a];
      ray.P2[a] = this->Point2[a] + f * this->SweepVector[a];
    }
    ray.Length = Distance(ray.P1, ray.P2);
    if (!(ray.Length > 0.0) || !std::isfinite(ray.Length))
    {
      vtkErrorMacro("Ray Sonification: Point1 and Point2 must be distinct finite points.");
      return false;
    }
    auto progress = [this, j, rays](double done) {
      this->UpdateProgress(0.8 * (j + done) / rays);
      return !this->GetAbortExecute();
    };

    sonicvolume::MarchReport report;
    if (exact && !localEmpty)
    {
      ray.Areas = sonicvolume::adapter::MarchImage(image,
        sonicvolume::adapter::GridOf(image, array, component), internal.Mapping, ray.P1, ray.P2, report, progress);
    }
    else if (!exact)
    {
      // Entry and exit over every piece, so that all ranks sample the same distances.
      double t0 = 0.0, t1 = 0.0;
      const bool localHit = !localEmpty && sonicvolume::ClipSegmentToBox(ray.P1, ray.P2, bounds, t0, t1);
      double span[2] = { localHit ? t0 * ray.Length : std::numeric_limits<double>::infinity(),
        localHit ? -t1 * ray.Length : std::numeric_limits<double>::infinity() };
      if (controller)
      {
        double global[2];
        controller->AllReduce(span, global, 2, vtkCommunicator::MIN_OP);
        span[0] = global[0];
        span[1] = global[1];
      }
      const double entry = span[0], exit = -span[1];
      if (entry < exit)
      {
        // Record the samples this piece can give, then (in parallel) let rank 0 combine them.
        std::vector<double> values;
        std::vector<char> valid;
        auto local = [&](double distance) {
          double x[3], v = std::numeric_limits<double>::quiet_NaN();
          for (int a = 0; a < 3; ++a)
          {
            x[a] = ray.P1[a] + (ray.P2[a] - ray.P1[a]) * (distance / ray.Length);
          }
          const bool ok = sampler && sampler->Sample(x, v);
          values.push_back(ok ? v : std::numeric_limits<double>::quiet_NaN());
          valid.push_back(ok ? 1 : 0);
          return values.back();
        };
        ray.Areas = sonicvolume::MarchFixedStep(local, internal.Mapping, entry, exit,
          this->StepSize, maxSamples, report, error, progress);
        if (!error.empty())
        {
          vtkErrorMacro("Ray Sonification: " << error << ".");
          return false;
        }
        if (controller)
        {
          vtkNew<vtkDoubleArray> send, recv;
          send->SetNumberOfComponents(2);
          for (size_t k = 0; k < values.size(); ++k)
          {
            send->InsertNextTuple2(valid[k] ? values[k] : 0.0, valid[k]);
          }
          controller->Gather(send, recv, 0);
          if (controller->GetLocalProcessId() == 0)
          {
            const vtkIdType n = static_cast<vtkIdType>(values.size());
            for (vtkIdType k = 0; k < n; ++k)
            {
              for (int r = 0; r < controller->GetNumberOfProcesses(); ++r)
              {
                if (recv->GetComponent(r * n + k, 1) > 0.5)
                {
                  values[k] = recv->GetComponent(r * n + k, 0);
                  break;
                }
              }
            }
            size_t next = 0;
            auto replay = [&](double) { return values[next++]; };
            ray.Areas = sonicvolume::MarchFixedStep(replay, internal.Mapping, entry, exit,
              this->StepSize, maxSamples, report, error, nullptr);
          }
        }
        report.hit = true;
        report.entry = entry;
        report.exit = exit;
      }
    }
    if (report.aborted)
    {
      return false;
    }
    ray.Hit = report.hit;
    ray.Entry = report.entry;
    ray.Exit = report.exit;

    if (controller && exact)
    {
      // Gather every piece's areas on rank 0 and join them across piece boundaries.
      vtkNew<vtkDoubleArray> send, recv;
      send->SetNumberOfComponents(5);
      for (const ModalArea& a : ray.Areas)
      {
        const double t[5] = { a.start, a.end, double(a.degree), double(a.key), a.frequency };
        send->InsertNextTuple(t);
      }
      controller->GatherV(send, recv, 0);
      double span[2] = { ray.Hit ? ray.Entry : std::numeric_limits<double>::infinity(),
        ray.Hit ? -ray.Exit : std::numeric_limits<double>::infinity() };
      double global[2];
      controller->AllReduce(span, global, 2, vtkCommunicator::MIN_OP);
      ray.Hit = global[0] < -global[1];
      ray.Entry = global[0];
      ray.Exit = -global[1];
      ray.Areas.clear();
      if (controller->GetLocalProcessId() == 0)
      {
        for (vtkIdType t = 0; t < recv->GetNumberOfTuples(); ++t)
        {
          ModalArea a;
          a.start = recv->GetComponent(t, 0);
          a.end = recv->GetComponent(t, 1);
          a.degree = static_cast<int>(recv->GetComponent(t, 2));
          a.key = static_cast<int>(recv->GetComponent(t, 3));
          a.frequency = recv->GetComponent(t, 4);
          ray.Areas.push_back(a);
        }
        MergeAreas(ray.Areas, 1e-9 * ray.Length);
      }
    }
  }
  ++this->NumberOfMarches;
  internal.Valid = true;
  return true;
}

int vtkRaySonification::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const sonicvolume::adapter::AllCoresScope allCores;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkTable* audio = vtkTable::GetData(outputVector, 0);
  vtkPolyData* segments = vtkPolyData::GetData(outputVector, 1);
  vtkTable* modeTable = vtkTable::GetData(outputVector, 2);
  vtkImageData* matrix = vtkImageData::GetData(outputVector, 3);
  if (!input || !audio || !segments || !modeTable || !matrix)
  {
    vtkErrorMacro("Ray Sonification needs a vtkDataSet input.");
    return 0;
  }
  vtkMultiProcessController* controller = ParallelController();
  if (input->GetNumberOfPoints() == 0 && !controller)
  {
    vtkErrorMacro("Ray Sonification: the input is empty; there is nothing to sonify.");
    return 0;
  }

  // Re-march only when the data, the mapping or a march parameter changed.
  Internals& internal = *this->Internal;
  const bool needMarch = !internal.Valid || input->GetMTime() != this->LastInputMTime ||
    this->Mapping->GetMTime() > this->LastMarchTime ||
    this->MarchParametersTime > this->LastMarchTime;
  if (needMarch)
  {
    if (!this->March(input, inputVector))
    {
      return 0;
    }
    this->LastInputMTime = input->GetMTime();
    this->LastMarchTime.Modified();
  }
  // The automatic listener needs the whole data's bounds (a collective call in parallel).
  double bounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  if (this->Spatialization != MONO && this->ListenerMode == AUTOMATIC &&
    !this->DataBounds(input, inputVector, bounds))
  {
    vtkErrorMacro("Ray Sonification: the data has no bounds to place the automatic listener; "
                  "set Listener Mode to Explicit.");
    return 0;
  }
  if (controller && controller->GetLocalProcessId() != 0)
  {
    return 1; // rank 0 holds the gathered result; the other ranks' outputs stay empty
  }

  // Audio settings -> core parameters.
  sonicvolume::TimeMapping time;
  time.mode = this->TimeMode == SCAN_SPEED ? sonicvolume::TimeMapping::ScanSpeed
                                           : sonicvolume::TimeMapping::TotalDuration;
  time.speed = this->ScanSpeed;
  time.totalDuration = this->TotalDuration;
  sonicvolume::AmplitudeModel amplitude;
  amplitude.mode = this->AmplitudeMode == COMPOSITING ? sonicvolume::AmplitudeModel::Compositing
                                                      : sonicvolume::AmplitudeModel::Absorption;
  amplitude.initialAmplitude = this->InitialAmplitude;
  amplitude.absorption = this->Absorption;
  amplitude.origin = this->AbsorptionOrigin == RAY_START ? sonicvolume::AmplitudeModel::RayStart
                                                         : sonicvolume::AmplitudeModel::DataEntry;
  if (this->AmplitudeMode == COMPOSITING)
  {
    if (!this->ScalarOpacityFunction || this->ScalarOpacityFunction->GetSize() == 0)
    {
      vtkErrorMacro("Ray Sonification: Compositing needs a ScalarOpacityFunction with points.");
      return 0;
    }
    for (int i = 0; i < this->ScalarOpacityFunction->GetSize(); ++i)
    {
      double node[4];
      this->ScalarOpacityFunction->GetNodeValue(i, node);
      amplitude.opacity.x.push_back(node[0]);
      amplitude.opacity.alpha.push_back(node[1]);
    }
    amplitude.opacity.unitDistance = this->OpacityUnitDistance;
  }
  sonicvolume::SynthParameters synth;
  synth.sampleRate = this->SampleRate;
  synth.envelope = this->Envelope == PAPER ? sonicvolume::SynthParameters::Paper
    : (this->Envelope == EXPONENTIAL_IN_TIME ? sonicvolume::SynthParameters::ExponentialInTime
                                             : sonicvolume::SynthParameters::NonOverlapping);
  synth.decayLevel = this->DecayLevel;
  synth.attack = this->Attack;
  synth.release = this->Release;
  synth.normalization = this->Normalization == PEAK ? sonicvolume::SynthParameters::Peak
                                                    : sonicvolume::SynthParameters::Limit;
  synth.peakLevel = this->PeakLevel;
  if (!(this->MaximumDuration > 0.0) || !(this->SampleRate > 0.0))
  {
    vtkErrorMacro("Ray Sonification: SampleRate and MaximumDuration must be positive.");
    return 0;
  }
  synth.maxSamples = static_cast<std::int64_t>(std::ceil(this->MaximumDuration * this->SampleRate));

  // Modes of every ray.
  std::vector<std::vector<sonicvolume::Mode>> modes(internal.Rays.size());
  std::vector<double> durations(internal.Rays.size(), 0.0);
  std::string error;
  for (size_t j = 0; j < internal.Rays.size(); ++j)
  {
    const MarchedRay& ray = internal.Rays[j];
    if (!ray.Hit)
    {
      // Silence as long as the scan would last.
      durations[j] = this->TimeMode == SCAN_SPEED ? ray.Length / this->ScanSpeed : this->TotalDuration;
      if (!(durations[j] > 0.0) || !std::isfinite(durations[j]))
      {
        vtkErrorMacro("Ray Sonification: ScanSpeed and TotalDuration must be positive.");
        return 0;
      }
      continue;
    }
    if (!sonicvolume::BuildModes(
          ray.Areas, internal.Mapping, ray.Entry, ray.Exit, time, amplitude, modes[j], error))
    {
      vtkErrorMacro("Ray Sonification: " << error << ".");
      return 0;
    }
    durations[j] = this->TimeMode == SCAN_SPEED ? (ray.Exit - ray.Entry) / this->ScanSpeed
                                                : this->TotalDuration;
  }
  {
    // Modes at or above the Nyquist frequency would alias to a wrong pitch: the synthesiser
    // leaves them out. Say so, instead of silent audio without a word.
    sonicvolume::NyquistCount nyquist;
    for (const auto& rayModes : modes)
    {
      sonicvolume::CountAboveNyquist(rayModes, this->SampleRate, nyquist);
    }
    const std::string message = sonicvolume::NyquistMessage(nyquist, this->SampleRate);
    if (!message.empty())
    {
      vtkWarningMacro("Ray Sonification: " << message
                                           << ". Lower A4Frequency or the keys, or raise SampleRate.");
    }
  }
  if (!internal.Rays[0].Hit)
  {
    vtkWarningMacro("Ray Sonification: the ray from (" << this->Point1[0] << ", " << this->Point1[1]
                                                       << ", " << this->Point1[2] << ") to ("
                                                       << this->Point2[0] << ", " << this->Point2[1]
                                                       << ", " << this->Point2[2]
                                                       << ") misses the data; the audio is silent.");
  }

  // Output 0: the audio.
  std::vector<std::vector<float>> channels;
  const size_t audioRays = this->AudioForEachRay ? internal.Rays.size() : 1;
  for (size_t j = 0; j < audioRays; ++j)
  {
    std::vector<float> samples;
    sonicvolume::SynthReport report;
    const double share = this->Spatialization != MONO ? 0.1 : 0.2; // the rest: spatialisation
    auto progress = [this, j, audioRays, share](double done) {
      this->UpdateProgress(0.8 + share * (j + done) / audioRays);
      return !this->GetAbortExecute();
    };
    if (!sonicvolume::Synthesize(modes[j], durations[j], synth, samples, report, error, progress))
    {
      std::vector<std::vector<float>>().swap(channels); // the message needs memory too
      vtkErrorMacro("Ray Sonification: " << error << ".");
      return 0;
    }
    channels.push_back(std::move(samples));
  }
  // Spatialisation of ray 0 (an audio setting: the march is reused).
  std::vector<float> left, right;
  std::string spatialDescription = "mono";
  if (this->Spatialization != MONO)
  {
    SpatialSettings settings;
    settings.mode = this->Spatialization;
    settings.hrtfFile = this->HRTFFile ? this->HRTFFile : "";
    settings.automatic = this->ListenerMode == AUTOMATIC;
    std::copy(this->ListenerPosition, this->ListenerPosition + 3, settings.position);
    std::copy(this->ListenerForward, this->ListenerForward + 3, settings.forward);
    std::copy(this->ListenerUp, this->ListenerUp + 3, settings.up);
    settings.referenceDistance = this->ReferenceDistance;
    settings.sampleRate = this->SampleRate;
    auto progress = [this](double done) {
      this->UpdateProgress(0.9 + 0.1 * done);
      return !this->GetAbortExecute();
    };
    if (!SpatializeRay(internal.Rays[0], durations[0], bounds, settings, synth, channels[0], left,
          right, spatialDescription, error, progress))
    {
      vtkErrorMacro("Ray Sonification: " << error << ".");
      return 0;
    }
  }
  size_t length = 0;
  for (const auto& c : channels)
  {
    length = std::max(length, c.size());
  }
  const auto outOfMemory = [&](const std::string& what) {
    // Give the memory back first: the message itself needs some.
    std::vector<std::vector<float>>().swap(channels);
    std::vector<float>().swap(left);
    std::vector<float>().swap(right);
    audio->Initialize();
    vtkErrorMacro("Ray Sonification: not enough memory for the audio column " << what << " ("
                                                                             << length
                                                                             << " samples); use fewer rays, AudioForEachRay off, "
                                                                                "or a shorter scan.");
    return 0;
  };
  vtkNew<vtkDoubleArray> timeColumn;
  timeColumn->SetName("Time");
  if (!Allocate(timeColumn, static_cast<vtkIdType>(length)))
  {
    return outOfMemory("Time");
  }
  for (size_t n = 0; n < length; ++n)
  {
    timeColumn->SetValue(static_cast<vtkIdType>(n), static_cast<double>(n) / this->SampleRate);
  }
  audio->AddColumn(timeColumn);
  auto addColumn = [audio, length](const char* name, const std::vector<float>& source) {
    vtkNew<vtkFloatArray> column;
    column->SetName(name);
    if (!Allocate(column, static_cast<vtkIdType>(length)))
    {
      return false;
    }
    for (size_t n = 0; n < length; ++n)
    {
      column->SetValue(static_cast<vtkIdType>(n), n < source.size() ? source[n] : 0.0f);
    }
    audio->AddColumn(column);
    return true;
  };
  for (size_t j = 0; j < channels.size() + (this->AudioForEachRay ? 1 : 0); ++j)
  {
    // Mono is ray 0 (Left and Right when spatialised); with AudioForEachRay, Ray0, Ray1, ...
    // (mono) follow.
    if (j == 0 && this->Spatialization != MONO)
    {
      if (!addColumn("Left", left) || !addColumn("Right", right))
      {
        return outOfMemory("Left/Right");
      }
    }
    else
    {
      const std::string name = j == 0 ? "Mono" : "Ray" + std::to_string(j - 1);
      if (!addColumn(name.c_str(), channels[j == 0 ? 0 : j - 1]))
      {
        return outOfMemory(name);
      }
      // The samples are in the table now: give the vector's memory back for the next column.
      if (j > 0)
      {
        std::vector<float>().swap(channels[j - 1]);
      }
    }
    if (!this->AudioForEachRay)
    {
      break;
    }
  }
  {
    // Where the sound source is: linear from ScanEntry (t = 0) to ScanExit (t = ScanDuration).
    const MarchedRay& ray = internal.Rays[0];
    const double d0 = ray.Hit ? ray.Entry : 0.0, d1 = ray.Hit ? ray.Exit : ray.Length;
    vtkNew<vtkDoubleArray> entryPoint, exitPoint, scanDuration;
    entryPoint->SetName("ScanEntry");
    exitPoint->SetName("ScanExit");
    entryPoint->SetNumberOfComponents(3);
    exitPoint->SetNumberOfComponents(3);
    double a[3], b[3];
    for (int c = 0; c < 3; ++c)
    {
      const double dir = (ray.P2[c] - ray.P1[c]) / ray.Length;
      a[c] = ray.P1[c] + dir * d0;
      b[c] = ray.P1[c] + dir * d1;
    }
    entryPoint->InsertNextTuple(a);
    exitPoint->InsertNextTuple(b);
    scanDuration->SetName("ScanDuration");
    scanDuration->InsertNextValue(durations[0]);
    vtkNew<vtkStringArray> spatial;
    spatial->SetName("Spatialization");
    spatial->InsertNextValue(spatialDescription);
    for (vtkAbstractArray* array : { static_cast<vtkAbstractArray*>(entryPoint.Get()),
           static_cast<vtkAbstractArray*>(exitPoint.Get()),
           static_cast<vtkAbstractArray*>(scanDuration.Get()),
           static_cast<vtkAbstractArray*>(spatial.Get()) })
    {
      audio->GetFieldData()->AddArray(array);
    }
  }
  vtkNew<vtkDoubleArray> rate;
  rate->SetName("SampleRate");
  rate->InsertNextValue(this->SampleRate);
  audio->GetFieldData()->AddArray(rate);

  // Outputs 1 and 2: the modal segments and the mode list.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  struct Column
  {
    const char* name;
    vtkSmartPointer<vtkDataArray> cells, table;
  };
  auto makeInt = [](const char* name) {
    auto a = vtkSmartPointer<vtkIntArray>::New();
    a->SetName(name);
    return vtkSmartPointer<vtkDataArray>(a);
  };
  auto makeDouble = [](const char* name) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    return vtkSmartPointer<vtkDataArray>(a);
  };
  vtkSmartPointer<vtkDataArray> cellKey = makeInt("MIDIKey"), cellDegree = makeInt("ScaleDegree"),
                                cellRay = makeInt("RayIndex"), cellHz = makeDouble("Frequency"),
                                cellOnset = makeDouble("Onset"), cellDur = makeDouble("Duration"),
                                cellAmp = makeDouble("Amplitude");
  vtkSmartPointer<vtkDataArray> tRay = makeInt("RayIndex"), tDist = makeDouble("Distance"),
                                tLen = makeDouble("Length"), tOnset = makeDouble("Onset"),
                                tDur = makeDouble("Duration"), tDegree = makeInt("ScaleDegree"),
                                tKey = makeInt("MIDIKey"), tHz = makeDouble("Frequency"),
                                tAmp = makeDouble("Amplitude");
  vtkNew<vtkStringArray> tNote;
  tNote->SetName("Note");
  for (size_t j = 0; j < internal.Rays.size(); ++j)
  {
    const MarchedRay& ray = internal.Rays[j];
    for (const sonicvolume::Mode& m : modes[j])
    {
      double a[3], b[3];
      for (int c = 0; c < 3; ++c)
      {
        const double dir = (ray.P2[c] - ray.P1[c]) / ray.Length;
        a[c] = ray.P1[c] + dir * m.distance;
        b[c] = ray.P1[c] + dir * (m.distance + m.length);
      }
      const vtkIdType ids[2] = { points->InsertNextPoint(a), points->InsertNextPoint(b) };
      lines->InsertNextCell(2, ids);
      cellKey->InsertNextTuple1(m.key);
      cellDegree->InsertNextTuple1(m.degree);
      cellRay->InsertNextTuple1(static_cast<double>(j));
      cellHz->InsertNextTuple1(m.frequency);
      cellOnset->InsertNextTuple1(m.onset);
      cellDur->InsertNextTuple1(m.duration);
      cellAmp->InsertNextTuple1(m.amplitude);
      tRay->InsertNextTuple1(static_cast<double>(j));
      tDist->InsertNextTuple1(m.distance);
      tLen->InsertNextTuple1(m.length);
      tOnset->InsertNextTuple1(m.onset);
      tDur->InsertNextTuple1(m.duration);
      tDegree->InsertNextTuple1(m.degree);
      tKey->InsertNextTuple1(m.key);
      tHz->InsertNextTuple1(m.frequency);
      tAmp->InsertNextTuple1(m.amplitude);
      tNote->InsertNextValue(sonicvolume::KeyName(m.key));
    }
  }
  segments->SetPoints(points);
  segments->SetLines(lines);
  for (vtkDataArray* a : { cellKey.Get(), cellDegree.Get(), cellHz.Get(), cellOnset.Get(),
         cellDur.Get(), cellAmp.Get(), cellRay.Get() })
  {
    segments->GetCellData()->AddArray(a);
  }
  segments->GetCellData()->SetActiveScalars("MIDIKey");
  sonicvolume::adapter::RecordMapping(
    internal.Mapping, internal.ArrayName.c_str(), 0, segments->GetFieldData());
  for (vtkAbstractArray* a : { static_cast<vtkAbstractArray*>(tRay.Get()), static_cast<vtkAbstractArray*>(tDist.Get()),
         static_cast<vtkAbstractArray*>(tLen.Get()), static_cast<vtkAbstractArray*>(tOnset.Get()),
         static_cast<vtkAbstractArray*>(tDur.Get()), static_cast<vtkAbstractArray*>(tDegree.Get()),
         static_cast<vtkAbstractArray*>(tKey.Get()), static_cast<vtkAbstractArray*>(tHz.Get()),
         static_cast<vtkAbstractArray*>(tAmp.Get()), static_cast<vtkAbstractArray*>(tNote.Get()) })
  {
    modeTable->AddColumn(a);
  }

  // Output 3: the sound matrix, one row per ray, one column per time step.
  const int columns = std::max(1, this->MatrixColumns);
  const int rows = static_cast<int>(internal.Rays.size());
  matrix->SetExtent(0, columns - 1, 0, rows - 1, 0, 0);
  const double rowSpacing =
    rows > 1 ? std::sqrt(this->SweepVector[0] * this->SweepVector[0] +
                 this->SweepVector[1] * this->SweepVector[1] +
                 this->SweepVector[2] * this->SweepVector[2]) / (rows - 1)
             : 1.0;
  matrix->SetSpacing(internal.Rays[0].Length / columns, rowSpacing > 0 ? rowSpacing : 1.0, 1.0);
  matrix->SetOrigin(0.5 * internal.Rays[0].Length / columns, 0.0, 0.0);
  vtkNew<vtkIntArray> matrixKeys;
  matrixKeys->SetName("MIDIKey");
  if (!Allocate(matrixKeys, static_cast<vtkIdType>(columns) * rows))
  {
    vtkErrorMacro("Ray Sonification: not enough memory for the sound matrix (" << columns << " x "
                                                                              << rows << ").");
    return 0;
  }
  for (int j = 0; j < rows; ++j)
  {
    const MarchedRay& ray = internal.Rays[j];
    size_t area = 0;
    for (int c = 0; c < columns; ++c)
    {
      const double d = (c + 0.5) / columns * ray.Length;
      while (area < ray.Areas.size() && ray.Areas[area].end <= d)
      {
        ++area;
      }
      const bool inside = area < ray.Areas.size() && ray.Areas[area].start <= d;
      matrixKeys->SetValue(static_cast<vtkIdType>(j) * columns + c,
        inside ? ray.Areas[area].key : sonicvolume::SilentKey);
    }
  }
  matrix->GetPointData()->SetScalars(matrixKeys);
  sonicvolume::adapter::RecordMapping(
    internal.Mapping, internal.ArrayName.c_str(), 0, matrix->GetFieldData());
  return 1;
}

void vtkRaySonification::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Point1: " << this->Point1[0] << " " << this->Point1[1] << " " << this->Point1[2] << "\n";
  os << indent << "Point2: " << this->Point2[0] << " " << this->Point2[1] << " " << this->Point2[2] << "\n";
  os << indent << "MarchMethod: " << this->MarchMethod << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "NumberOfRays: " << this->NumberOfRays << "\n";
  os << indent << "TimeMode: " << this->TimeMode << "\n";
  os << indent << "TotalDuration: " << this->TotalDuration << "\n";
  os << indent << "ScanSpeed: " << this->ScanSpeed << "\n";
  os << indent << "SampleRate: " << this->SampleRate << "\n";
  os << indent << "AmplitudeMode: " << this->AmplitudeMode << "\n";
  os << indent << "Envelope: " << this->Envelope << "\n";
  os << indent << "AbsorptionOrigin: " << this->AbsorptionOrigin << "\n";
  os << indent << "Spatialization: " << this->Spatialization << "\n";
  os << indent << "HRTFFile: " << (this->HRTFFile ? this->HRTFFile : "(none)") << "\n";
  os << indent << "ListenerMode: " << this->ListenerMode << "\n";
  os << indent << "ListenerPosition: " << this->ListenerPosition[0] << " " << this->ListenerPosition[1] << " " << this->ListenerPosition[2] << "\n";
  os << indent << "ListenerForward: " << this->ListenerForward[0] << " " << this->ListenerForward[1] << " " << this->ListenerForward[2] << "\n";
  os << indent << "ListenerUp: " << this->ListenerUp[0] << " " << this->ListenerUp[1] << " " << this->ListenerUp[2] << "\n";
  os << indent << "ReferenceDistance: " << this->ReferenceDistance << "\n";
  os << indent << "NumberOfMarches: " << this->NumberOfMarches << "\n";
  os << indent << "Mapping:\n";
  this->Mapping->PrintSelf(os, indent.GetNextIndent());
}
