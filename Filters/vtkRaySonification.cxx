#include "vtkRaySonification.h"

#include "ModalSynth.h"
#include "RayMarch.h"
#include "RayScan.h"
#include "ScaleMapping.h"
#include "SonicAllCoresScope.h"
#include "SonicFieldSampler.h"
#include "SonicLargeArrays.h"
#include "SonicFieldAccess.h"
#include "SonicFieldMarch.h"
#include "SonicMappingHolder.h"
#include "SonicRaySettings.h"
#include "SonicScanOutputs.h"
#include "SonicScanParallel.h"
#include "SonicTimbreFields.h"
#include "SonicVoices.h"

#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIDIMapping.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRaySonification);

namespace
{
using sonicvolume::ModalArea;
using sonicvolume::adapter::ParallelController;

// The limits the proxy's XML states (RaySonification.xml), enforced here too for scripts.
constexpr int MaximumRays = 4096;
constexpr int MaximumMatrixColumns = 65536;
} // namespace

struct vtkRaySonification::Internals
{
  sonicvolume::RayScan Scan;
  sonicvolume::adapter::FieldMarch Field; // kept: its cell locators outlive a ray move
  sonicvolume::adapter::MarchSettings March;
  sonicvolume::adapter::MarchNotes Step; // ray 0's march, recorded in the audio
  std::string ArrayName;
  sonicvolume::adapter::VoiceSettings Voices; // of the last march
  bool Valid = false;
};

vtkRaySonification::vtkRaySonification()
  : Mapping(new sonicvolume::adapter::MappingHolder)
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
  this->SetVoice2Array(nullptr);
  this->SetVoice3Array(nullptr);
  this->SetVoice4Array(nullptr);
}

bool vtkRaySonification::DataBounds(
  vtkDataObject* input, vtkInformationVector** inputVector, double bounds[6])
{
  return sonicvolume::adapter::WholeBounds(input, inputVector[0]->GetInformationObject(0), bounds);
}

void vtkRaySonification::SetMapping(vtkMIDIMapping* mapping)
{
  if (this->Mapping->Set(mapping))
  {
    this->MarchModified();
  }
}

vtkMIDIMapping* vtkRaySonification::GetMapping()
{
  return this->Mapping->Get();
}

const char* vtkRaySonification::GetLegendAnnotations()
{
  return this->Mapping->LegendAnnotations();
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
  vtkMTimeType t = this->Mapping->MTime(this->Superclass::GetMTime());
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
  // Composite inputs whole (not block by block through the executive): the march combines
  // their leaves along each ray (SonicFieldMarch.h).
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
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
  // The sound matrix: MatrixColumns x NumberOfRays, produced whole on the first rank, where
  // the modal areas are gathered. The other ranks' matrix stays empty, so its whole extent
  // there is empty too: a non-empty one would be requested from an output that never holds
  // it, and updating this port alone (ParaView updates each port, Show does) would re-run
  // RequestData, a collective call, on those ranks only and hang a distributed session.
  vtkMultiProcessController* controller = ParallelController();
  const bool gathersHere = !controller || controller->GetLocalProcessId() == 0;
  int extent[6] = { 0, std::max(1, this->MatrixColumns) - 1, 0,
    std::max(1, this->NumberOfRays) - 1, 0, 0 };
  if (!gathersHere)
  {
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    std::copy(empty, empty + 6, extent);
  }
  vtkInformation* matrixInfo = outputVector->GetInformationObject(3);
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
  // With the mapping's RangeOverTime: each time step in turn (SonicTimeRangeSweep.h).
  this->Mapping->RequestTimeSteps(
    this, inInfo, outputVector->GetInformationObject(std::max(0, fromPort)));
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
  if (!this->GetMapping()->GetUseCustomRange() || pieces > 1 ||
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
  int extent[6];
  if (!sonicvolume::CrossedSubExtent(this->Point1, this->Point2, this->SweepVector,
        std::max(1, this->NumberOfRays), whole, origin, spacing, extent))
  {
    return 1; // nothing crossed: the whole extent, and RequestData warns about the miss
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

bool vtkRaySonification::March(vtkDataObject* input, vtkInformationVector** inputVector)
{
  Internals& internal = *this->Internal;
  internal.Valid = false;
  vtkMultiProcessController* controller = ParallelController();

  // The array: the filter's choice on a dataset, looked up by name in every leaf of a
  // composite (SonicFieldMarch.h).
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* chosen = vtkDataSet::SafeDownCast(input)
    ? this->GetInputArrayToProcess(0, inputVector, association)
    : nullptr;
  std::string error, name;
  bool onPoints = true;
  vtkDataArray* array = nullptr;
  if (!sonicvolume::adapter::ChosenArray(this, input, chosen, association, name, onPoints, array, error))
  {
    vtkErrorMacro("Ray Sonification samples point or cell arrays only.");
    return false;
  }
  const bool localEmpty = sonicvolume::adapter::NumberOfPointsOf(input) == 0;
  if (!array && !(localEmpty && controller))
  {
    vtkErrorMacro("Ray Sonification: no scalar array to sonify. Choose a point or cell array "
                  "in 'Scalars'.");
    return false;
  }
  int component = 0;
  if (array && !sonicvolume::adapter::SelectComponent(this->GetMapping(), array, component, error))
  {
    vtkErrorMacro("Ray Sonification: " << error << ".");
    return false;
  }
  internal.ArrayName = name;
  internal.Field.Setup(input, name, onPoints, component, array);
  // The value range: custom, or the data's finite range over every leaf and piece (a
  // collective call in parallel).
  double range[2];
  using RangeSource = sonicvolume::adapter::MappingHolder::RangeSource;
  RangeSource source = RangeSource::Data;
  vtkSmartPointer<vtkDataArray> rangeArray = sonicvolume::adapter::LocalRangeArray(internal.Field);
  if (!this->Mapping->ResolveRange(array ? rangeArray.Get() : nullptr, 0, controller, range, source, error))
  {
    vtkErrorMacro("Ray Sonification: " << error << ".");
    return false;
  }
  if (source == RangeSource::NoFiniteValue)
  {
    vtkWarningMacro("Ray Sonification: '" << internal.ArrayName
                                          << "' has no finite value; the whole ray follows "
                                             "the OutsideRange policy.");
  }
  else if (source == RangeSource::AllTimeSteps)
  {
    sonicvolume::adapter::WarnAboutStepWithoutFiniteValue(
      this, input, internal.ArrayName, rangeArray, 0, controller, range);
  }
  sonicvolume::ScaleMapping mapping;
  if (!this->Mapping->Configure(range[0], range[1], mapping, error))
  {
    vtkErrorMacro("Ray Sonification: " << error << ".");
    return false;
  }
  internal.Scan.SetMapping(mapping);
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
  if (!(this->StepSize >= 0.0 && std::isfinite(this->StepSize)))
  {
    vtkErrorMacro("Ray Sonification: StepSize must be a positive length, or 0 for a quarter of "
                  "the cells' size along the ray; got " << this->StepSize << ".");
    return false;
  }
  sonicvolume::RayScan& scan = internal.Scan;
  if (!scan.SetParallelRays(this->Point1, this->Point2, this->SweepVector, this->NumberOfRays, error))
  {
    vtkErrorMacro("Ray Sonification: Point1 and Point2 must be distinct finite points.");
    return false;
  }
  // Every ray by the same march (SonicFieldMarch.h); its notes give the warnings once.
  internal.March.exact = this->MarchMethod == EXACT;
  internal.March.stepSize = this->StepSize;
  sonicvolume::adapter::MarchNotes notes, first;
  const int rays = this->NumberOfRays;
  for (int j = 0; j < rays; ++j)
  {
    auto progress = [this, j, rays](double done) {
      this->UpdateProgress(0.8 * (j + done) / rays);
      return !this->GetAbortExecute();
    };
    if (!internal.Field.March(scan.Rays()[j], mapping, internal.March, controller, notes, error, progress))
    {
      vtkErrorMacro("Ray Sonification: " << error << ".");
      return false;
    }
    if (j == 0)
    {
      first = notes; // the step of ray 0 is the one recorded
    }
    if (scan.Rays()[j].aborted)
    {
      return false;
    }
  }
  internal.Step = first;
  for (const std::string& warning : notes.Warnings())
  {
    vtkWarningMacro("Ray Sonification: " << warning << ".");
  }
  // Voices 2-4 along the same rays, by the same march (SonicVoices.h).
  if (!sonicvolume::adapter::MarchVoices(this, input, { array, onPoints, component, name },
        internal.March, controller, scan, internal.Voices))
  {
    return false;
  }
  ++this->NumberOfMarches;
  internal.Valid = true;
  return true;
}

int vtkRaySonification::GetNumberOfLocatorBuilds()
{
  return this->Internal->Field.NumberOfLocatorBuilds();
}

int vtkRaySonification::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const sonicvolume::adapter::AllCoresScope allCores;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkTable* audio = vtkTable::GetData(outputVector, 0);
  vtkPolyData* segments = vtkPolyData::GetData(outputVector, 1);
  vtkTable* modeTable = vtkTable::GetData(outputVector, 2);
  vtkImageData* matrix = vtkImageData::GetData(outputVector, 3);
  if (!input || !audio || !segments || !modeTable || !matrix)
  {
    vtkErrorMacro("Ray Sonification needs a vtkDataSet or composite dataset input.");
    return 0;
  }
  vtkMultiProcessController* controller = ParallelController();
  if (this->Mapping->WantsAllTimeSteps())
  {
    // A visit of the sweep over the time steps (true: more to come, return at once).
    vtkDataArray* array = vtkDataSet::SafeDownCast(input) ? this->GetInputArrayToProcess(0, inputVector) : nullptr;
    int component = 0;
    std::string ignored; // reported by March on the requested step
    if (array && !sonicvolume::adapter::SelectComponent(this->GetMapping(), array, component, ignored))
    {
      array = nullptr;
    }
    if (this->Mapping->SweepTimeSteps(this, "Ray Sonification", request, array, component, controller))
    {
      return 1;
    }
  }
  if (!sonicvolume::adapter::CheckSettings(this))
  {
    return 0;
  }
  if (sonicvolume::adapter::NumberOfPointsOf(input) == 0 && !controller)
  {
    vtkErrorMacro("Ray Sonification: the input is empty; there is nothing to sonify.");
    return 0;
  }

  // Re-march only when the data, the mapping or a march parameter changed.
  Internals& internal = *this->Internal;
  const bool needMarch = !internal.Valid || input->GetMTime() != this->LastInputMTime ||
    this->GetMapping()->GetMTime() > this->LastMarchTime ||
    this->MarchParametersTime > this->LastMarchTime ||
    sonicvolume::adapter::ReadVoiceSettings(this) != internal.Voices;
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

  // The sound of the marched rays: modes, mono audio per ray, spatialisation of ray 0.
  sonicvolume::TimeMapping time;
  sonicvolume::AmplitudeModel amplitude;
  sonicvolume::SynthParameters synth;
  if (!sonicvolume::adapter::ReadSoundSettings(this, time, amplitude, synth))
  {
    return 0;
  }
  sonicvolume::RayScan& scan = internal.Scan;
  std::string error;
  if (!sonicvolume::adapter::ApplyVoiceGains(this, scan))
  {
    return 0;
  }
  if (!scan.BuildModes(time, amplitude, error))
  {
    vtkErrorMacro("Ray Sonification: " << error << ".");
    return 0;
  }
  sonicvolume::adapter::WarnAboutSound(this, scan, synth.timbre, amplitude);
  const bool spatial = this->Spatialization != MONO;
  const double share = spatial ? 0.1 : 0.2; // the rest: spatialisation
  auto synthProgress = [this, share](double done) {
    this->UpdateProgress(0.8 + share * done);
    return !this->GetAbortExecute();
  };
  if (!scan.Synthesize(synth, this->AudioForEachRay, error, synthProgress))
  {
    vtkErrorMacro("Ray Sonification: " << error << ".");
    return 0;
  }
  sonicvolume::ScanSpatialSettings settings;
  auto spatialProgress = [this](double done) {
    this->UpdateProgress(0.9 + 0.1 * done);
    return !this->GetAbortExecute();
  };
  if (spatial &&
    (!sonicvolume::adapter::ReadSpatialSettings(this, bounds, settings, error) ||
      !scan.Spatialize(settings, synth, error, spatialProgress)))
  {
    scan.ReleaseAudio();
    vtkErrorMacro("Ray Sonification: " << error << ".");
    return 0;
  }

  // The outputs: audio, modal segments and modes, the sound matrix.
  std::string column;
  std::size_t length = 0;
  if (!sonicvolume::adapter::WriteScanAudio(
        audio, scan, this->SampleRate, spatial, this->AudioForEachRay, column, length))
  {
    vtkErrorMacro("Ray Sonification: not enough memory for the audio column "
      << column << " (" << length
      << " samples); use fewer rays, AudioForEachRay off, or a shorter scan.");
    return 0;
  }
  scan.ReleaseAudio();
  // The audio carries the mapping too, so what reads only the audio (the Spectrogram's note
  // lines, a saved table) knows the keys it was made of.
  sonicvolume::adapter::RecordMapping(
    scan.Mapping(), internal.ArrayName.c_str(), 0, audio->GetFieldData());
  this->Mapping->RecordRangeSource(audio->GetFieldData());
  sonicvolume::adapter::RecordMarch(internal.March, internal.Step, audio->GetFieldData());
  sonicvolume::adapter::WriteModalSegments(segments, modeTable, scan, internal.ArrayName.c_str());
  sonicvolume::adapter::RecordTimbre(synth.timbre, audio->GetFieldData());
  sonicvolume::adapter::RecordProgramColumn(synth.timbre, modeTable);
  const int columns = std::max(1, this->MatrixColumns);
  if (!sonicvolume::adapter::WriteSoundMatrix(
        matrix, scan, columns, this->SweepVector, internal.ArrayName.c_str()))
  {
    vtkErrorMacro("Ray Sonification: not enough memory for the sound matrix ("
      << columns << " x " << scan.Rays().size() << ").");
    return 0;
  }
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
  os << indent << "Timbre: " << this->Timbre << "\n";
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
  os << indent << "NumberOfVoices: " << this->NumberOfVoices << "\n";
  os << indent << "NumberOfMarches: " << this->NumberOfMarches << "\n";
  os << indent << "Mapping:\n";
  this->GetMapping()->PrintSelf(os, indent.GetNextIndent());
}
