#include "vtkMIDIField.h"

#include "ScaleMapping.h"
#include "SonicMappingAdapter.h"

#include "vtkArrayDispatch.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIDIMapping.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkMIDIField);

namespace
{
using sonicvolume::adapter::ScalarOf;

// Pass 2: value -> degree, key, Hz for tuples [begin, end), counting the values the policy
// handled (non-finite, out of range) so the filter can warn once instead of per value.
struct MapWorker
{
  const sonicvolume::ScaleMapping* Mapping = nullptr;
  int* Degrees = nullptr;
  int* Keys = nullptr;
  double* Frequencies = nullptr;
  vtkIdType NonFinite = 0;
  vtkIdType OutOfRange = 0;

  template <typename ArrayT>
  void operator()(ArrayT* array, int component, vtkIdType begin, vtkIdType end)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const sonicvolume::ScaleMapping& mapping = *this->Mapping;
    const double lo = mapping.Parameters().rangeMin;
    const double hi = mapping.Parameters().rangeMax;
    struct Counts
    {
      vtkIdType NonFinite = 0;
      vtkIdType OutOfRange = 0;
    };
    vtkSMPThreadLocal<Counts> local;
    int* degrees = this->Degrees;
    int* keys = this->Keys;
    double* hz = this->Frequencies;
    vtkSMPTools::For(begin, end, [&](vtkIdType b, vtkIdType e) {
      Counts& c = local.Local();
      for (vtkIdType t = b; t < e; ++t)
      {
        const double f = ScalarOf(tuples, t, component);
        const sonicvolume::Note note = mapping.Map(f);
        degrees[t] = note.degree;
        keys[t] = note.key;
        hz[t] = note.frequency;
        if (!(f >= lo && f <= hi))
        {
          if (std::isfinite(f))
          {
            ++c.OutOfRange;
          }
          else
          {
            ++c.NonFinite;
          }
        }
      }
    });
    for (const Counts& c : local)
    {
      this->NonFinite += c.NonFinite;
      this->OutOfRange += c.OutOfRange;
    }
  }
};

} // namespace

vtkMIDIField::vtkMIDIField()
  : Mapping(vtkSmartPointer<vtkMIDIMapping>::New())
{
  // Default input array: the active point scalars.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkMIDIField::~vtkMIDIField() = default;

void vtkMIDIField::SetMapping(vtkMIDIMapping* mapping)
{
  if (mapping && mapping != this->Mapping)
  {
    this->Mapping = mapping;
    this->Modified();
  }
}

vtkMIDIMapping* vtkMIDIField::GetMapping()
{
  return this->Mapping;
}

vtkMTimeType vtkMIDIField::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Mapping->GetMTime());
}

const char* vtkMIDIField::GetLegendAnnotations()
{
  return this->Mapping->GetLegendAnnotations();
}

int vtkMIDIField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("MIDI Field needs a vtkDataSet input.");
    return 0;
  }
  output->ShallowCopy(input);
  // A private field-data object: the input's must not receive our MIDI_* arrays.
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(input->GetFieldData());
  output->SetFieldData(fieldData);

  if (input->GetNumberOfPoints() == 0)
  {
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
    std::string error;
  int component = -1;
  if (!sonicvolume::adapter::SelectComponent(this->Mapping, scalars, component, error))
  {
    vtkErrorMacro("MIDI Field: " << error << ".");
    return 0;
  }

  // The value range: the data's finite range, or the user's.
  double range[2];
  if (this->Mapping->GetUseCustomRange())
  {
    this->Mapping->GetCustomRange(range);
    if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[1] > range[0]))
    {
      vtkErrorMacro("MIDI Field: the custom range must satisfy min < max with finite values; got ["
        << range[0] << ", " << range[1] << "].");
      return 0;
    }
  }
  else
  {
    if (!sonicvolume::adapter::FiniteRange(scalars, component, range))
    {
      // Not one finite value: map them all by the policy around a nominal range.
      vtkWarningMacro("MIDI Field: '" << scalars->GetName()
                                      << "' has no finite value; every value follows the "
                                         "OutsideRange policy.");
      range[0] = range[1] = 0.0;
    }
    else if (range[0] == range[1])
    {
      vtkWarningMacro("MIDI Field: '" << scalars->GetName() << "' is constant (" << range[0]
                                      << "); every value maps to the tonic.");
    }
  }

  sonicvolume::ScaleMapping mapping;
  if (!sonicvolume::adapter::Configure(this->Mapping, range[0], range[1], mapping, error))
  {
    vtkErrorMacro("MIDI Field: " << error << ".");
    return 0;
  }
  this->MappedRange[0] = range[0];
  this->MappedRange[1] = range[1];

  const vtkIdType numTuples = scalars->GetNumberOfTuples();
  // Reuse the previous execution's arrays when this filter holds the only reference (the
  // previous output let go of them in ShallowCopy above) and the size matches: no allocation
  // and no first-touch page faults on re-execution. Otherwise allocate new ones.
  const auto reusable = [numTuples](vtkDataArray* a) {
    return a && a->GetReferenceCount() == 1 && a->GetNumberOfTuples() == numTuples;
  };
  if (!reusable(this->Degrees) || !reusable(this->Keys) || !reusable(this->Hz))
  {
    this->Degrees = vtkSmartPointer<vtkIntArray>::New();
    this->Degrees->SetName("ScaleDegree");
    this->Degrees->SetNumberOfTuples(numTuples);
    this->Keys = vtkSmartPointer<vtkIntArray>::New();
    this->Keys->SetName("MIDIKey");
    this->Keys->SetNumberOfTuples(numTuples);
    this->Hz = vtkSmartPointer<vtkDoubleArray>::New();
    this->Hz->SetName("Frequency");
    this->Hz->SetNumberOfTuples(numTuples);
  }
  vtkIntArray* degrees = this->Degrees;
  vtkIntArray* keys = this->Keys;
  vtkDoubleArray* hz = this->Hz;

  MapWorker mapWorker;
  mapWorker.Mapping = &mapping;
  mapWorker.Degrees = degrees->GetPointer(0);
  mapWorker.Keys = keys->GetPointer(0);
  mapWorker.Frequencies = hz->GetPointer(0);
  // Chunks, so that ParaView sees progress and can abort a long mapping.
  const vtkIdType chunks = numTuples > (1 << 22) ? 10 : 1;
  for (vtkIdType c = 0; c < chunks; ++c)
  {
    const vtkIdType begin = numTuples * c / chunks;
    const vtkIdType end = numTuples * (c + 1) / chunks;
    if (!vtkArrayDispatch::Dispatch::Execute(scalars, mapWorker, component, begin, end))
    {
      mapWorker(scalars, component, begin, end);
    }
    this->UpdateProgress(static_cast<double>(c + 1) / chunks);
    if (this->GetAbortExecute())
    {
      break;
    }
  }
  if (mapWorker.NonFinite > 0)
  {
    vtkWarningMacro("MIDI Field: " << mapWorker.NonFinite << " NaN or Inf value(s) in '"
                                   << scalars->GetName() << "' mapped by OutsideRange = "
                                   << sonicvolume::OutsideRangeName(mapping.Parameters().outside) << ".");
  }
  if (mapWorker.OutOfRange > 0)
  {
    vtkDebugMacro(<< mapWorker.OutOfRange << " value(s) outside the custom range.");
  }

  degrees->Modified();
  keys->Modified();
  hz->Modified();

  vtkDataSetAttributes* attributes = association == vtkDataObject::FIELD_ASSOCIATION_POINTS
    ? static_cast<vtkDataSetAttributes*>(output->GetPointData())
    : static_cast<vtkDataSetAttributes*>(output->GetCellData());
  attributes->AddArray(degrees);
  attributes->AddArray(hz);
  attributes->AddArray(keys);
  // Colour by note by default. SetScalars() would replace the input's active scalars array;
  // SetActiveScalars keeps it and only moves the flag.
  attributes->SetActiveScalars("MIDIKey");

  // The mapping record, read by downstream filters and the legend.
  sonicvolume::adapter::RecordMapping(mapping, scalars->GetName(), component, fieldData);
  return 1;
}

void vtkMIDIField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mapping:\n";
  this->Mapping->PrintSelf(os, indent.GetNextIndent());
}
