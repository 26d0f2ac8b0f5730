#include "vtkMIDIField.h"

#include "BulkMapping.h"
#include "ScaleMapping.h"
#include "SonicAllCoresScope.h"
#include "SonicLargeArrays.h"
#include "SonicFieldAccess.h"
#include "SonicMappingHolder.h"
#include "SonicScanParallel.h"

#include "vtkArrayDispatch.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIDIMapping.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSignedCharArray.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMIDIField);

namespace
{
using sonicvolume::adapter::ScalarOf;

// Values handed to one BulkMapper call: large enough to amortise the call, small enough for a
// conversion buffer that stays in cache.
constexpr vtkIdType Grain = 1 << 16;

// Maps tuples [begin, end) on every core into the targets, counting what the OutsideRange
// policy handled. Contiguous one-component float and double arrays are read in place; any
// other array (other types, several components, SOA layouts) is converted to double a grain
// at a time through its typed tuple range (no virtual call per value).
struct MapWorker
{
  const sonicvolume::BulkMapper* Mapper = nullptr;
  sonicvolume::BulkTargets Out;
  sonicvolume::BulkCounts Counts;

  sonicvolume::BulkTargets At(vtkIdType t) const
  {
    sonicvolume::BulkTargets o;
    o.keys = this->Out.keys ? this->Out.keys + t : nullptr;
    o.degrees = this->Out.degrees ? this->Out.degrees + t : nullptr;
    o.frequencies = this->Out.frequencies ? this->Out.frequencies + t : nullptr;
    return o;
  }

  template <typename ValueT>
  void Contiguous(const ValueT* values, vtkIdType begin, vtkIdType end)
  {
    vtkSMPThreadLocal<sonicvolume::BulkCounts> local;
    vtkSMPTools::For(begin, end, Grain, [&](vtkIdType b, vtkIdType e) {
      this->Mapper->Map(values + b, static_cast<std::size_t>(e - b), this->At(b), local.Local());
    });
    this->Gather(local);
  }

  template <typename ArrayT>
  void operator()(ArrayT* array, int component, vtkIdType begin, vtkIdType end)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    vtkSMPThreadLocal<sonicvolume::BulkCounts> local;
    vtkSMPThreadLocal<std::vector<double>> buffers;
    vtkSMPTools::For(begin, end, Grain, [&](vtkIdType b, vtkIdType e) {
      std::vector<double>& values = buffers.Local();
      values.resize(static_cast<std::size_t>(e - b));
      for (vtkIdType t = b; t < e; ++t)
      {
        values[static_cast<std::size_t>(t - b)] = ScalarOf(tuples, t, component);
      }
      this->Mapper->Map(values.data(), values.size(), this->At(b), local.Local());
    });
    this->Gather(local);
  }

  void Gather(vtkSMPThreadLocal<sonicvolume::BulkCounts>& local)
  {
    for (const sonicvolume::BulkCounts& c : local)
    {
      this->Counts.Merge(c);
    }
  }
};

// The contiguous values of a one-component float or double AOS array, else null.
template <typename ArrayT>
const typename ArrayT::ValueType* ContiguousValues(vtkDataArray* array, int component)
{
  ArrayT* typed = ArrayT::FastDownCast(array);
  return typed && component == 0 && array->GetNumberOfComponents() == 1 ? typed->GetPointer(0)
                                                                         : nullptr;
}

} // namespace

vtkMIDIField::vtkMIDIField()
  : Mapping(new sonicvolume::adapter::MappingHolder)
{
  // Default input array: the active point scalars.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkMIDIField::~vtkMIDIField() = default;

void vtkMIDIField::SetMapping(vtkMIDIMapping* mapping)
{
  if (this->Mapping->Set(mapping))
  {
    this->Modified();
  }
}

vtkMIDIMapping* vtkMIDIField::GetMapping()
{
  return this->Mapping->Get();
}

vtkMTimeType vtkMIDIField::GetMTime()
{
  return this->Mapping->MTime(this->Superclass::GetMTime());
}

const char* vtkMIDIField::GetLegendAnnotations()
{
  return this->Mapping->LegendAnnotations();
}

namespace
{
// Maps values [0, n) of `scalars` with `worker`, in chunks so that ParaView sees progress and
// can abort a long mapping. False when aborted (part of the outputs is then unwritten).
bool MapInChunks(vtkMIDIField* self, MapWorker& worker, vtkDataArray* scalars, int component)
{
  const vtkIdType numTuples = scalars->GetNumberOfTuples();
  const float* floats = ContiguousValues<vtkFloatArray>(scalars, component);
  const double* doubles = ContiguousValues<vtkDoubleArray>(scalars, component);
  const vtkIdType chunks = numTuples > (1 << 24) ? 10 : 1;
  for (vtkIdType c = 0; c < chunks; ++c)
  {
    const vtkIdType begin = numTuples * c / chunks;
    const vtkIdType end = numTuples * (c + 1) / chunks;
    if (floats)
    {
      worker.Contiguous(floats, begin, end);
    }
    else if (doubles)
    {
      worker.Contiguous(doubles, begin, end);
    }
    else if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker, component, begin, end))
    {
      worker(scalars, component, begin, end);
    }
    if (chunks > 1)
    {
      self->UpdateProgress(static_cast<double>(c + 1) / chunks);
    }
    if (self->GetAbortExecute())
    {
      return false;
    }
  }
  return true;
}

// Adds the written arrays to the output's point or cell data, MIDIKey active. The ranges of
// what was written go to VTK's range cache, so that ParaView's data information (gathered
// after every update) does not scan the outputs again; not after an abort, when part of the
// arrays was not written.
void AttachOutputs(vtkDataSetAttributes* attributes, vtkSignedCharArray* keys,
  vtkSignedCharArray* degrees, vtkDoubleArray* hz, const sonicvolume::BulkCounts& written,
  bool complete)
{
  const auto SetKnownRange = [complete](vtkDataArray* array, double lo, double hi) {
    if (complete)
    {
      sonicvolume::adapter::SetKnownRange(array, lo, hi);
    }
  };
  keys->Modified();
  SetKnownRange(keys, written.minKey, written.maxKey);
  if (degrees)
  {
    degrees->Modified();
    SetKnownRange(degrees, written.minDegree, written.maxDegree);
    attributes->AddArray(degrees);
  }
  if (hz)
  {
    hz->Modified();
    SetKnownRange(hz, written.minHz, written.maxHz);
    attributes->AddArray(hz);
  }
  attributes->AddArray(keys);
  // Colour by note by default. SetScalars() would replace the input's active scalars array;
  // SetActiveScalars keeps it and only moves the flag.
  attributes->SetActiveScalars("MIDIKey");
}
} // namespace

bool vtkMIDIField::SweepTimeSteps(vtkInformation* request, vtkInformationVector** inputVector)
{
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
  int component = -1;
  std::string ignored; // a missing component is reported when the requested step runs
  if (scalars && !sonicvolume::adapter::SelectComponent(this->GetMapping(), scalars, component, ignored))
  {
    scalars = nullptr;
  }
  return this->Mapping->SweepTimeSteps(this, "MIDI Field", request, scalars, component,
    sonicvolume::adapter::ParallelController());
}

bool vtkMIDIField::ConfigureMapping(
  vtkDataArray* scalars, int& component, sonicvolume::ScaleMapping& mapping)
{
  std::string error;
  if (!sonicvolume::adapter::SelectComponent(this->GetMapping(), scalars, component, error))
  {
    vtkErrorMacro("MIDI Field: " << error << ".");
    return false;
  }
  // The value range: the data's finite range, or the user's.
  double range[2];
  using RangeSource = sonicvolume::adapter::MappingHolder::RangeSource;
  RangeSource source = RangeSource::Data;
  // Distributed: the whole data's range (every piece maps as the serial run does).
  if (!this->Mapping->ResolveRange(
        scalars, component, sonicvolume::adapter::ParallelController(), range, source, error))
  {
    vtkErrorMacro("MIDI Field: " << error << ".");
    return false;
  }
  if (source == RangeSource::NoFiniteValue)
  {
    // Not one finite value: map them all by the policy around a nominal range.
    vtkWarningMacro("MIDI Field: '" << scalars->GetName()
                                    << "' has no finite value; every value follows the "
                                       "OutsideRange policy.");
  }
  else if (source == RangeSource::Data && range[0] == range[1])
  {
    vtkWarningMacro("MIDI Field: '" << scalars->GetName() << "' is constant (" << range[0]
                                    << "); every value maps to the tonic.");
  }
  if (!this->Mapping->Configure(range[0], range[1], mapping, error))
  {
    vtkErrorMacro("MIDI Field: " << error << ".");
    return false;
  }
  this->MappedRange[0] = range[0];
  this->MappedRange[1] = range[1];
  return true;
}

bool vtkMIDIField::AllocateOutputs(vtkIdType numTuples, vtkSignedCharArray*& keys,
  vtkSignedCharArray*& degrees, vtkDoubleArray*& hz)
{
  // Only what the scene asked for, each array one of the two kept from earlier executions
  // when no output holds it any more (see KeptArrays), else new on huge pages.
  using sonicvolume::adapter::ReuseOrNewLargeArray;
  keys = ReuseOrNewLargeArray(this->Keys, "MIDIKey", numTuples);
  degrees = this->ComputeScaleDegree
    ? ReuseOrNewLargeArray(this->Degrees, "ScaleDegree", numTuples)
    : nullptr;
  hz = this->ComputeFrequency ? ReuseOrNewLargeArray(this->Hz, "Frequency", numTuples) : nullptr;
  if (!keys || (this->ComputeScaleDegree && !degrees) || (this->ComputeFrequency && !hz))
  {
    vtkErrorMacro("MIDI Field: cannot allocate the output arrays for "
      << numTuples << " values; turn off Compute Scale Degree / Compute Frequency or use a "
                      "smaller field.");
    return false;
  }
  if (!this->ComputeScaleDegree)
  {
    this->Degrees[0] = this->Degrees[1] = nullptr;
  }
  if (!this->ComputeFrequency)
  {
    this->Hz[0] = this->Hz[1] = nullptr;
  }
  return true;
}

int vtkMIDIField::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Mapping->RequestTimeSteps(
    this, inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  return 1;
}

int vtkMIDIField::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const sonicvolume::adapter::AllCoresScope allCores;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("MIDI Field needs a vtkDataSet input.");
    return 0;
  }
  if (this->SweepTimeSteps(request, inputVector))
  {
    return 1; // a step of the sweep over the time steps; the requested one comes last
  }
  output->ShallowCopy(input);
  // A private field-data object: the input's must not receive our MIDI_* arrays.
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(input->GetFieldData());
  output->SetFieldData(fieldData);

  if (input->GetNumberOfPoints() == 0)
  {
    if (sonicvolume::adapter::ParallelController())
    {
      // An empty piece of a distributed run still takes part in the whole data's range.
      double range[2];
      sonicvolume::adapter::MappingHolder::RangeSource source;
      std::string ignored;
      this->Mapping->ResolveRange(
        nullptr, 0, sonicvolume::adapter::ParallelController(), range, source, ignored);
      return 1;
    }
    vtkWarningMacro("MIDI Field: the input is empty; nothing to map.");
    return 1;
  }

  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
  if (!scalars)
  {
    vtkErrorMacro("MIDI Field: no scalar array to map. Choose a point or cell array in "
                  "'Scalars'.");
    return 0;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkErrorMacro("MIDI Field maps point or cell arrays only; '"
      << (scalars->GetName() ? scalars->GetName() : "") << "' is neither.");
    return 0;
  }
  int component = -1;
  sonicvolume::ScaleMapping mapping;
  if (!this->ConfigureMapping(scalars, component, mapping))
  {
    return 0;
  }
  vtkSignedCharArray* keys = nullptr;
  vtkSignedCharArray* degrees = nullptr;
  vtkDoubleArray* hz = nullptr;
  if (!this->AllocateOutputs(scalars->GetNumberOfTuples(), keys, degrees, hz))
  {
    return 0;
  }

  const sonicvolume::BulkMapper mapper(mapping);
  MapWorker mapWorker;
  mapWorker.Mapper = &mapper;
  mapWorker.Out.keys = keys->GetPointer(0);
  mapWorker.Out.degrees = degrees ? degrees->GetPointer(0) : nullptr;
  mapWorker.Out.frequencies = hz ? hz->GetPointer(0) : nullptr;
  const bool complete = MapInChunks(this, mapWorker, scalars, component);
  const vtkIdType nonFinite = mapWorker.Counts.nonFinite;
  const vtkIdType outOfRange = mapWorker.Counts.notInRange - nonFinite;
  if (nonFinite > 0)
  {
    vtkWarningMacro("MIDI Field: " << nonFinite << " NaN or Inf value(s) in '"
                                   << scalars->GetName() << "' mapped by OutsideRange = "
                                   << sonicvolume::OutsideRangeName(mapping.Parameters().outside) << ".");
  }
  if (outOfRange > 0)
  {
    vtkDebugMacro(<< outOfRange << " value(s) outside the custom range.");
  }
  vtkDataSetAttributes* attributes = association == vtkDataObject::FIELD_ASSOCIATION_POINTS
    ? static_cast<vtkDataSetAttributes*>(output->GetPointData())
    : static_cast<vtkDataSetAttributes*>(output->GetCellData());
  AttachOutputs(attributes, keys, degrees, hz, mapWorker.Counts, complete);

  // The mapping record, read by downstream filters and the legend.
  sonicvolume::adapter::RecordMapping(mapping, scalars->GetName(), component, fieldData);
  this->Mapping->RecordRangeSource(fieldData);
  return 1;
}

void vtkMIDIField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeScaleDegree: " << this->ComputeScaleDegree << "\n";
  os << indent << "ComputeFrequency: " << this->ComputeFrequency << "\n";
  os << indent << "Mapping:\n";
  this->GetMapping()->PrintSelf(os, indent.GetNextIndent());
}
