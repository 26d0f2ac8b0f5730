#include "vtkNotePatternQuery.h"

#include "MidiFileReader.h"
#include "NotePattern.h"
#include "PatternScan.h"
#include "ScaleMapping.h"
#include "SonicAllCoresScope.h"
#include "SonicFieldAccess.h"
#include "SonicMappingHolder.h"
#include "SonicQueryOutputs.h"
#include "SonicQueryParallel.h"
#include "SonicQueryScan.h"
#include "SonicScanParallel.h"

#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIDIMapping.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkNotePatternQuery);

namespace
{
using sonicvolume::KeyRule;

bool IsIntegerArray(vtkDataArray* array)
{
  switch (array->GetDataType())
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

// KeySource AUTO: an integer one-component array named MIDIKey holds keys, any other is mapped.
bool ReadsExistingKeys(int keySource, vtkDataArray* array)
{
  if (keySource != vtkNotePatternQuery::AUTO)
  {
    return keySource == vtkNotePatternQuery::EXISTING_KEYS;
  }
  const char* name = array->GetName();
  return name && std::string(name) == "MIDIKey" && array->GetNumberOfComponents() == 1 &&
    IsIntegerArray(array);
}

// A distributed run goes on on every rank or on none: any rank's error stops all of them, and
// the pieces that have the array say whether keys are read or mapped (a piece without points
// has no array to tell). False with `error` set (this rank's, or a pointer to the other's).
bool AgreeOnKeys(vtkMultiProcessController* controller, bool hasArray, bool& existing, std::string& error)
{
  int local[3] = { error.empty() ? 0 : 1, hasArray && existing ? 1 : 0, hasArray && !existing ? 1 : 0 };
  int any[3] = { 0, 0, 0 };
  controller->AllReduce(local, any, 3, vtkCommunicator::MAX_OP);
  if (any[0])
  {
    if (error.empty())
    {
      error = "another rank could not scan its piece (see its error).";
    }
    return false;
  }
  if (any[1] && any[2])
  {
    error = "the pieces disagree on the array to search (keys on some ranks, values to map on others).";
    return false;
  }
  existing = any[1] != 0;
  return true;
}

// How the values of `array` become keys: its values (existing keys) or the shared mapping
// configured for its range. Warnings and the error are sentences without the filter's name.
struct KeySelection
{
  KeyRule Rule;
  sonicvolume::ScaleMapping Mapping; // Rule points into it: never copied
  std::string ArrayName;
};

// In a distributed run (controller non-null) the range is the whole data's, and a piece
// without the array (no points) maps with it too: `existing` then says how the others read keys.
bool SelectKeys(const sonicvolume::adapter::MappingHolder& holder, int keySource,
  vtkDataArray* array, vtkMultiProcessController* controller, bool existing, KeySelection& keys,
  std::vector<std::string>& warnings, std::string& error)
{
  if (!array)
  {
    keys.Rule.existing = existing;
    double range[2];
    using RangeSource = sonicvolume::adapter::MappingHolder::RangeSource;
    RangeSource source = RangeSource::Data;
    if (existing)
    {
      return true;
    }
    if (!holder.ResolveRange(nullptr, 0, controller, range, source, error) ||
      !holder.Configure(range[0], range[1], keys.Mapping, error))
    {
      error += ".";
      return false;
    }
    keys.Rule.mapping = &keys.Mapping;
    keys.Rule.degreeKeys = keys.Mapping.Keys().data();
    return true;
  }
  keys.ArrayName = array->GetName() ? array->GetName() : "";
  const std::string& name = keys.ArrayName;
  KeyRule& rule = keys.Rule;
  rule.existing = ReadsExistingKeys(keySource, array);
  if (rule.existing)
  {
    if (array->GetNumberOfComponents() != 1)
    {
      error = "existing keys need a one-component array; '" + name + "' has " +
        std::to_string(array->GetNumberOfComponents()) + " components.";
      return false;
    }
    if (!IsIntegerArray(array))
    {
      warnings.push_back("'" + name + "' is not an integer array; its values are rounded to MIDI keys.");
    }
    rule.component = 0;
    return true;
  }
  if (!sonicvolume::adapter::SelectComponent(holder.Get(), array, rule.component, error))
  {
    error += ".";
    return false;
  }
  double range[2];
  using RangeSource = sonicvolume::adapter::MappingHolder::RangeSource;
  RangeSource source = RangeSource::Data;
  if (!holder.ResolveRange(array, rule.component, controller, range, source, error))
  {
    error += ".";
    return false;
  }
  if (source == RangeSource::NoFiniteValue)
  {
    warnings.push_back(
      "'" + name + "' has no finite value; every value follows the OutsideRange policy.");
  }
  else if (source == RangeSource::Data && range[0] == range[1])
  {
    std::ostringstream os;
    os << "'" << name << "' is constant (" << range[0] << "); every value maps to the tonic.";
    warnings.push_back(os.str());
  }
  if (!holder.Configure(range[0], range[1], keys.Mapping, error))
  {
    error += ".";
    return false;
  }
  rule.mapping = &keys.Mapping;
  rule.degreeKeys = keys.Mapping.Keys().data();
  return true;
}

// Scans `array` of `input`: along the grid lines of image data (axisScan; `grid` is set), or
// along the parallel lines of `lineSettings` (sampled on the image, or probed through a cell

// The pattern properties as the core's settings.
sonicvolume::PatternQuerySettings PatternSettingsOf(vtkNotePatternQuery* self)
{
  sonicvolume::PatternQuerySettings query;
  query.fromMidiFile = self->GetPatternSource() == vtkNotePatternQuery::MIDI_FILE;
  query.text = self->GetPattern();
  query.file = self->GetPatternFile();
  if (query.fromMidiFile && !query.file.empty())
  {
    // The file is read here (the audio library), the core only sees its keys.
    query.fileReadable =
      sonicvolume::ReadMidiFileNoteKeys(query.file, query.fileKeys, query.fileError);
  }
  query.mode = static_cast<sonicvolume::MatchMode>(self->GetMatchMode());
  query.tolerance = self->GetTolerance();
  query.minimumRunLength = self->GetMinimumRunLength();
  query.heldAtLeast = self->GetHeldAtLeast();
  query.heldAtMost = self->GetHeldAtMost();
  query.reportRunLengths = self->GetReportRunLengths();
  return query;
}

// The scan properties: an axis (grid lines of image data, else lines along that axis) or
// ARBITRARY lines along Direction.
sonicvolume::adapter::QueryScanSettings ScanSettingsOf(vtkNotePatternQuery* self, bool cells)
{
  sonicvolume::adapter::QueryScanSettings scan;
  const int direction = self->GetScanDirection();
  scan.axis = direction == vtkNotePatternQuery::ARBITRARY ? -1 : direction;
  double* d = scan.lines.direction;
  std::fill(d, d + 3, 0.0);
  if (scan.axis < 0)
  {
    self->GetDirection(d);
  }
  else
  {
    d[scan.axis] = 1.0;
  }
  scan.lines.stepSize = self->GetStepSize();
  scan.lines.raySpacing = self->GetRaySpacing();
  scan.trilinear = self->GetInterpolation() == vtkNotePatternQuery::TRILINEAR;
  scan.cells = cells;
  return scan;
}

// What a scan sampled: grid lines, or its line step, spacing and values (SamplingInfo).
std::string SamplingOf(vtkNotePatternQuery* self, vtkDataSet* input, bool cells,
  const sonicvolume::PatternScanResults& results)
{
  std::ostringstream out;
  out.precision(4);
  const bool image = vtkImageData::SafeDownCast(input) != nullptr;
  const int direction = self->GetScanDirection();
  if (image && direction != vtkNotePatternQuery::ARBITRARY)
  {
    out << "every grid " << (cells ? "cell" : "point") << " along " << "XYZ"[direction]
        << " (grid lines)";
    return out.str();
  }
  out << "every " << results.lineStep << " along parallel lines " << results.lineSpacing
      << " apart";
  if (!(self->GetStepSize() > 0.0))
  {
    out << " (the step: "
        << (image ? "the smallest grid spacing" : "a quarter of the mean cell size") << ")";
  }
  if (image)
  {
    out << "; " << (cells ? "the containing cell's value"
                          : (self->GetInterpolation() == vtkNotePatternQuery::TRILINEAR
                                ? "trilinear interpolation"
                                : "the nearest grid point's value"));
  }
  else
  {
    out << "; " << (cells ? "the containing cell's value" : "each cell's own interpolation")
        << ", found with a cell locator";
  }
  return out.str();
}

// How far the matched voxels (output 3) reach past a match's segment: on image data the cells
// touching a matched point reach one spacing past it (a matched cell, half a spacing past its
// centre); elsewhere one Step Size. Clipped to the data's bounds.
void MatchedVoxelExtent(vtkDataSet* input, bool cells, double stepSize, double pad[3], double bounds[6])
{
  input->GetBounds(bounds);
  auto* image = vtkImageData::SafeDownCast(input);
  for (int c = 0; c < 3; ++c)
  {
    pad[c] = image ? (cells ? 0.5 : 1.0) * std::fabs(image->GetSpacing()[c]) : stepSize;
  }
}

} // namespace

vtkNotePatternQuery::vtkNotePatternQuery()
  : Mapping(new sonicvolume::adapter::MappingHolder)
{
  this->SetNumberOfOutputPorts(4);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkNotePatternQuery::~vtkNotePatternQuery() = default;

void vtkNotePatternQuery::SetMapping(vtkMIDIMapping* mapping)
{
  if (this->Mapping->Set(mapping))
  {
    this->Modified();
  }
}

vtkMIDIMapping* vtkNotePatternQuery::GetMapping()
{
  return this->Mapping->Get();
}

const char* vtkNotePatternQuery::GetPatternError()
{
  sonicvolume::PreparedPattern pattern;
  std::vector<std::string> warnings;
  this->PatternError.clear();
  if (!sonicvolume::PreparePattern(PatternSettingsOf(this), pattern, warnings, this->PatternError) &&
    this->PatternError.empty())
  {
    this->PatternError = "the pattern cannot be searched";
  }
  return this->PatternError.c_str();
}

vtkMTimeType vtkNotePatternQuery::GetMTime()
{
  return this->Mapping->MTime(this->Superclass::GetMTime());
}

int vtkNotePatternQuery::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    return this->Superclass::FillOutputPortInformation(port, info);
  }
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkNotePatternQuery::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Output 0 has the input's type; outputs 1 to 3 (table, polydata) are made by the
  // executive from their port information.
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  if (!input)
  {
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkDataSet* output = vtkDataSet::SafeDownCast(info->Get(vtkDataObject::DATA_OBJECT()));
  if (!output || !output->IsA(input->GetClassName()))
  {
    vtkSmartPointer<vtkDataSet> made;
    made.TakeReference(input->NewInstance());
    info->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  return 1;
}

int vtkNotePatternQuery::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Mapping->RequestTimeSteps(
    this, inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
  return 1;
}

int vtkNotePatternQuery::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const sonicvolume::adapter::AllCoresScope allCores;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  vtkPolyData* segments = vtkPolyData::GetData(outputVector, 2);
  vtkPolyData* voxels = vtkPolyData::GetData(outputVector, 3);
  this->NumberOfMatches = 0;
  this->NumberOfRays = 0;
  this->MaximumRunsPerRay = 0;
  this->PatternKeys.clear();
  this->PatternNotes.clear();
  if (!input || !output || !table || !segments || !voxels)
  {
    vtkErrorMacro("Note Pattern Query needs a vtkDataSet input.");
    return 0;
  }
  if (this->Mapping->WantsAllTimeSteps())
  {
    // A visit of the sweep over the time steps (true: more to come). Existing keys are not
    // mapped, so their range is not taken.
    vtkDataArray* swept = this->GetInputArrayToProcess(0, inputVector);
    int component = 0;
    std::string ignored; // reported below on the requested step
    if (swept &&
      (ReadsExistingKeys(this->KeySource, swept) ||
        !sonicvolume::adapter::SelectComponent(this->GetMapping(), swept, component, ignored)))
    {
      swept = nullptr;
    }
    if (this->Mapping->SweepTimeSteps(this, "Note Pattern Query", request, swept, component,
          sonicvolume::adapter::ParallelController()))
    {
      return 1;
    }
  }
  output->ShallowCopy(input);
  vtkNew<vtkFieldData> fieldData; // private: the input's must not receive our arrays
  fieldData->ShallowCopy(input->GetFieldData());
  output->SetFieldData(fieldData);
  std::vector<std::string> warnings;
  std::string error;
  const auto report = [this, &warnings, &error](bool ok) { // warnings first, then any error
    for (const std::string& w : warnings)
    {
      vtkWarningMacro("Note Pattern Query: " << w);
    }
    warnings.clear();
    if (!ok)
    {
      vtkErrorMacro("Note Pattern Query: " << error);
    }
    return ok;
  };

  // ---- the pattern
  sonicvolume::PreparedPattern pattern;
  if (!report(sonicvolume::PreparePattern(PatternSettingsOf(this), pattern, warnings, error)))
  {
    return 0;
  }
  this->PatternKeys = sonicvolume::KeysToString(pattern.keys);
  this->PatternNotes = sonicvolume::PatternWithBounds(pattern.keys, pattern.matcher.Bounds());

  // ---- the keys
  // In a distributed run every rank takes part in the scan, a piece without points too.
  vtkMultiProcessController* controller = sonicvolume::adapter::ParallelController();
  const bool emptyPiece = input->GetNumberOfPoints() == 0;
  if (emptyPiece && !controller)
  {
    vtkWarningMacro("Note Pattern Query: the input is empty; nothing to search.");
    return 1;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
  if (!array && !emptyPiece)
  {
    error = "no array to search. Choose a point or cell array in 'Scalars' (MIDIKey, or scalars to map).";
  }
  else if (array && association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    error = "the query searches point or cell arrays only; '" +
      std::string(array->GetName() ? array->GetName() : "") + "' is neither.";
  }
  bool existing = array && ReadsExistingKeys(this->KeySource, array);
  if (controller && !AgreeOnKeys(controller, array != nullptr, existing, error))
  {
    return report(false);
  }
  if (!error.empty())
  {
    return report(false);
  }
  const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  KeySelection keys;
  if (!report(SelectKeys(
        *this->Mapping, this->KeySource, array, controller, existing, keys, warnings, error)))
  {
    return 0;
  }

  // ---- the scan
  const auto progress = [this](double done) {
    this->UpdateProgress(done);
    return !this->GetAbortExecute();
  };
  sonicvolume::GridLineScan grid;
  bool onGridLines = false;
  sonicvolume::PatternScanResults results;
  const bool scanned = controller
    ? sonicvolume::adapter::ScanForPatternDistributed(controller, input,
        inputVector[0]->GetInformationObject(0), array, ScanSettingsOf(this, cells), keys.Rule,
        pattern, results, error)
    : sonicvolume::adapter::ScanForPattern(input, array, ScanSettingsOf(this, cells), keys.Rule,
        pattern, progress, grid, onGridLines, results, error);
  this->NumberOfRays = results.numberOfRays;
  if (!report(scanned))
  {
    return 0;
  }
  this->MaximumRunsPerRay = results.maxRuns;
  this->SamplingInfo = SamplingOf(this, input, cells, results);
  if (results.stopped)
  {
    vtkWarningMacro("Note Pattern Query: aborted; the results are incomplete.");
  }

  // ---- the outputs: ids in ray order, then along the ray. Distributed: every piece
  // highlights its own samples (their ids travel with the matches), and the table and the
  // segments, which hold every match, are made on rank 0 only (once, as serially).
  results.SortInOrder();
  const vtkIdType values = array ? array->GetNumberOfTuples() : 0;
  vtkSmartPointer<vtkDataArray> marks = sonicvolume::adapter::WritePatternMatch(results,
    onGridLines ? &grid : nullptr, values,
    { this->KeptMarks, this->MarkedRuns, this->MarksAllDirty }, error);
  if (!report(marks != nullptr))
  {
    return 0;
  }
  const bool writesRecords = !controller || controller->GetLocalProcessId() == 0;
  sonicvolume::adapter::WriteMatchRecords(
    writesRecords ? results : sonicvolume::PatternScanResults(), pattern.keys.size(),
    pattern.recordRunLengths, table, segments);
  double pad[3], bounds[6];
  MatchedVoxelExtent(input, cells, this->StepSize, pad, bounds);
  sonicvolume::adapter::WriteMatchedVoxels(
    writesRecords ? results : sonicvolume::PatternScanResults(), pad, bounds, voxels);
  this->NumberOfMatches = static_cast<vtkIdType>(results.found.size());
  vtkDataSetAttributes* attributes = cells
    ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
    : static_cast<vtkDataSetAttributes*>(output->GetPointData());
  attributes->AddArray(marks);
  attributes->SetActiveScalars("PatternMatch"); // highlight by default; keeps the other arrays
  sonicvolume::adapter::WritePatternRecord(pattern.keys, this->NumberOfMatches, fieldData);
  vtkNew<vtkStringArray> sampling;
  sampling->SetName("NotePattern_Sampling");
  sampling->InsertNextValue(this->SamplingInfo);
  fieldData->AddArray(sampling);
  if (!keys.Rule.existing)
  {
    sonicvolume::adapter::RecordMapping(
      keys.Mapping, keys.ArrayName.c_str(), keys.Rule.component, fieldData);
    this->Mapping->RecordRangeSource(fieldData);
  }
  const std::string tooFew =
    sonicvolume::TooFewRunsWarning(pattern.keys.size(), this->MaximumRunsPerRay);
  if (!tooFew.empty())
  {
    vtkWarningMacro("Note Pattern Query: " << tooFew);
  }
  return 1;
}

void vtkNotePatternQuery::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "KeySource: " << this->KeySource << "\n";
  os << indent << "PatternSource: " << this->PatternSource << "\n";
  os << indent << "Pattern: " << this->Pattern << "\n";
  os << indent << "PatternFile: " << this->PatternFile << "\n";
  os << indent << "MatchMode: " << this->MatchMode << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MinimumRunLength: " << this->MinimumRunLength << "\n";
  os << indent << "HeldAtLeast: " << this->HeldAtLeast << "\n";
  os << indent << "HeldAtMost: " << this->HeldAtMost << "\n";
  os << indent << "ReportRunLengths: " << this->ReportRunLengths << "\n";
  os << indent << "ScanDirection: " << this->ScanDirection << "\n";
  os << indent << "Direction: " << this->Direction[0] << " " << this->Direction[1] << " "
     << this->Direction[2] << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "RaySpacing: " << this->RaySpacing << "\n";
  os << indent << "Interpolation: " << this->Interpolation << "\n";
  os << indent << "NumberOfMatches: " << this->NumberOfMatches << "\n";
  os << indent << "Mapping:\n";
  this->GetMapping()->PrintSelf(os, indent.GetNextIndent());
}
