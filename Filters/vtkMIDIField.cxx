#include "vtkMIDIField.h"

#include "ScaleMapping.h"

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
// Reads the value to map from tuple t: one component, or the Euclidean magnitude. Templated on
// the array type by vtkArrayDispatch, so no virtual call is made per value.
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

// Pass 1 (data range only): finite min and max of the mapped scalar, in parallel.
struct FiniteRangeWorker
{
  double Range[2] = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };

  template <typename ArrayT>
  void operator()(ArrayT* array, int component)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const vtkIdType n = tuples.size();
    struct MinMax
    {
      double Min = std::numeric_limits<double>::infinity();
      double Max = -std::numeric_limits<double>::infinity();
    };
    vtkSMPThreadLocal<MinMax> local;
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      MinMax& mm = local.Local();
      for (vtkIdType t = begin; t < end; ++t)
      {
        const double f = ScalarOf(tuples, t, component);
        if (std::isfinite(f))
        {
          mm.Min = std::min(mm.Min, f);
          mm.Max = std::max(mm.Max, f);
        }
      }
    });
    for (const MinMax& mm : local)
    {
      this->Range[0] = std::min(this->Range[0], mm.Min);
      this->Range[1] = std::max(this->Range[1], mm.Max);
    }
  }
};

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

template <typename T, typename ArrayT>
void AddFieldValue(vtkFieldData* fd, const char* name, const T& value)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

vtkMIDIField::vtkMIDIField()
{
  // Default input array: the active point scalars.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

namespace
{
// Property values -> core parameters; shared by RequestData and GetLegendAnnotations.
bool MakeParameters(vtkMIDIField* self, double lo, double hi, sonicvolume::MappingParameters& p,
  std::string& error)
{
  p.scale = static_cast<sonicvolume::Scale>(self->GetScale());
  if (p.scale == sonicvolume::Scale::Custom &&
    !sonicvolume::ParseSteps(self->GetCustomSteps() ? self->GetCustomSteps() : "", p.customSteps, error))
  {
    return false;
  }
  p.octaves = self->GetOctaves();
  p.tonicKey = self->GetTonicKey();
  p.a4Hz = self->GetA4Frequency();
  p.rangeMin = lo;
  p.rangeMax = hi;
  p.outside = static_cast<sonicvolume::OutsideRange>(self->GetOutsideRange());
  return true;
}
} // namespace

const char* vtkMIDIField::GetLegendAnnotations()
{
  // The keys depend on the scale settings only, not on the data, so the legend is known
  // before the filter runs.
  sonicvolume::MappingParameters p;
  sonicvolume::ScaleMapping mapping;
  std::string error;
  this->LegendAnnotations.clear();
  if (MakeParameters(this, 0.0, 1.0, p, error) && mapping.Configure(p, error))
  {
    std::ostringstream out;
    for (size_t n = 0; n < mapping.Keys().size(); ++n)
    {
      out << (n ? ";" : "") << mapping.Keys()[n] << ";" << sonicvolume::KeyName(mapping.Keys()[n]);
    }
    this->LegendAnnotations = out.str();
  }
  return this->LegendAnnotations.c_str();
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
  const vtkIdType numTuples = scalars->GetNumberOfTuples();
  const int numComps = scalars->GetNumberOfComponents();
  int component = -1; // magnitude
  if (numComps == 1)
  {
    component = 0;
  }
  else if (this->VectorMode == COMPONENT)
  {
    if (this->Component < 0 || this->Component >= numComps)
    {
      vtkErrorMacro("MIDI Field: Component " << this->Component << " does not exist; '"
                                             << scalars->GetName() << "' has " << numComps
                                             << " components.");
      return 0;
    }
    component = this->Component;
  }

  // The value range: the data's finite range, or the user's.
  double range[2];
  if (this->UseCustomRange)
  {
    range[0] = this->CustomRange[0];
    range[1] = this->CustomRange[1];
    if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[1] > range[0]))
    {
      vtkErrorMacro("MIDI Field: the custom range must satisfy min < max with finite values; got ["
        << range[0] << ", " << range[1] << "].");
      return 0;
    }
  }
  else
  {
    FiniteRangeWorker rangeWorker;
    if (!vtkArrayDispatch::Dispatch::Execute(scalars, rangeWorker, component))
    {
      rangeWorker(scalars, component); // unusual array type: generic vtkDataArray path
    }
    range[0] = rangeWorker.Range[0];
    range[1] = rangeWorker.Range[1];
    if (!(range[0] <= range[1]))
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

  sonicvolume::MappingParameters params;
  sonicvolume::ScaleMapping mapping;
  std::string error;
  if (!MakeParameters(this, range[0], range[1], params, error) || !mapping.Configure(params, error))
  {
    vtkErrorMacro("MIDI Field: " << error << ".");
    return 0;
  }
  this->MappedRange[0] = range[0];
  this->MappedRange[1] = range[1];

  vtkNew<vtkIntArray> degrees;
  degrees->SetName("ScaleDegree");
  degrees->SetNumberOfTuples(numTuples);
  vtkNew<vtkIntArray> keys;
  keys->SetName("MIDIKey");
  keys->SetNumberOfTuples(numTuples);
  vtkNew<vtkDoubleArray> hz;
  hz->SetName("Frequency");
  hz->SetNumberOfTuples(numTuples);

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
                                   << sonicvolume::OutsideRangeName(params.outside) << ".");
  }
  if (mapWorker.OutOfRange > 0)
  {
    vtkDebugMacro(<< mapWorker.OutOfRange << " value(s) outside the custom range.");
  }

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
  AddFieldValue<std::string, vtkStringArray>(
    fieldData, "MIDI_Scale", sonicvolume::ScaleName(params.scale));
  AddFieldValue<std::string, vtkStringArray>(
    fieldData, "MIDI_OutsideRange", sonicvolume::OutsideRangeName(params.outside));
  AddFieldValue<std::string, vtkStringArray>(fieldData, "MIDI_SourceArray",
    scalars->GetName() ? scalars->GetName() : "");
  AddFieldValue<int, vtkIntArray>(fieldData, "MIDI_TonicKey", params.tonicKey);
  AddFieldValue<int, vtkIntArray>(fieldData, "MIDI_Octaves", params.octaves);
  AddFieldValue<int, vtkIntArray>(fieldData, "MIDI_Component", component);
  AddFieldValue<double, vtkDoubleArray>(fieldData, "MIDI_A4Frequency", params.a4Hz);
  vtkNew<vtkDoubleArray> rangeArray;
  rangeArray->SetName("MIDI_Range");
  rangeArray->InsertNextValue(range[0]);
  rangeArray->InsertNextValue(range[1]);
  fieldData->AddArray(rangeArray);
  vtkNew<vtkIntArray> steps;
  steps->SetName("MIDI_ScaleSteps");
  for (int s : mapping.Steps())
  {
    steps->InsertNextValue(s);
  }
  fieldData->AddArray(steps);
  vtkNew<vtkIntArray> keyList;
  keyList->SetName("MIDI_Keys");
  vtkNew<vtkStringArray> names;
  names->SetName("MIDI_NoteNames");
  vtkNew<vtkDoubleArray> thresholds;
  thresholds->SetName("MIDI_Thresholds");
  for (int n = 0; n < mapping.NumberOfDegrees(); ++n)
  {
    keyList->InsertNextValue(mapping.Keys()[n]);
    names->InsertNextValue(sonicvolume::KeyName(mapping.Keys()[n]));
    thresholds->InsertNextValue(mapping.Threshold(n));
  }
  thresholds->InsertNextValue(mapping.Threshold(mapping.NumberOfDegrees()));
  fieldData->AddArray(keyList);
  fieldData->AddArray(names);
  fieldData->AddArray(thresholds);
  return 1;
}

void vtkMIDIField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "CustomSteps: " << this->CustomSteps << "\n";
  os << indent << "Octaves: " << this->Octaves << "\n";
  os << indent << "TonicKey: " << this->TonicKey << "\n";
  os << indent << "A4Frequency: " << this->A4Frequency << "\n";
  os << indent << "UseCustomRange: " << this->UseCustomRange << "\n";
  os << indent << "CustomRange: " << this->CustomRange[0] << " " << this->CustomRange[1] << "\n";
  os << indent << "OutsideRange: " << this->OutsideRange << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "Component: " << this->Component << "\n";
}
