#include "vtkTemporalSonification.h"

#include "SonicAllCoresScope.h"
#include "SonicLargeArrays.h"
#include "SonicMappingHolder.h"
#include "SonicScanParallel.h"
#include "SonicTemporalOutputs.h"
#include "SonicFieldMarch.h"
#include "SonicTemporalScan.h"
#include "SonicTimbreFields.h"
#include "TemporalChange.h"
#include "Timbre.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkExecutive.h"
#include "vtkInformationExecutivePortKey.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIDIMapping.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkTemporalSonification);

namespace
{
using sonicvolume::adapter::ParallelController;
using sonicvolume::adapter::StepMarch;
using sonicvolume::adapter::StepRow;
using sonicvolume::adapter::StepSound;

// What the cached marches depend on: the ray, the march, the mapping (scale and range, incl.
// Range Over All Time Steps), the array selection, the upstream pipeline and its time steps.
// Not the sound or alarm settings (TotalDuration, MarkerDuration, Timbre, SampleRate, the
// alarm, ReferenceStep): a change of those only re-sounds the cached marches.
struct MarchKey
{
  double point1[3] = { 0.0, 0.0, 0.0 };
  double point2[3] = { 0.0, 0.0, 0.0 };
  int marchMethod = 0;
  double stepSize = 0.0;
  vtkMTimeType mapping = 0;
  vtkMTimeType arraySelection = 0;
  vtkMTimeType upstream = 0;
  std::vector<double> timeSteps;

  bool operator==(const MarchKey& o) const
  {
    return std::equal(point1, point1 + 3, o.point1) && std::equal(point2, point2 + 3, o.point2) &&
      marchMethod == o.marchMethod && stepSize == o.stepSize && mapping == o.mapping &&
      arraySelection == o.arraySelection && upstream == o.upstream && timeSteps == o.timeSteps;
  }
};

// "0 1 5": the steps a warning concerns.
std::string StepList(const std::vector<int>& steps)
{
  std::string list;
  for (const int s : steps)
  {
    list += (list.empty() ? "" : " ") + std::to_string(s);
  }
  return list;
}
// The key of the pipeline as it stands now (before the upstream executes).
MarchKey CurrentMarchKey(
  vtkTemporalSonification* self, vtkInformation* inInfo, const std::vector<double>& timeSteps)
{
  MarchKey key;
  self->GetPoint1(key.point1);
  self->GetPoint2(key.point2);
  key.marchMethod = self->GetMarchMethod();
  key.stepSize = self->GetStepSize();
  key.mapping = self->GetMapping()->GetMTime();
  key.arraySelection = self->GetInputArrayInformation(0)->GetMTime();
  // The producer's pipeline MTime: any change upstream (a reader's file, a source's property),
  // known here before the upstream executes.
  vtkExecutive* producer = nullptr;
  int port = 0;
  vtkExecutive::PRODUCER()->Get(inInfo, producer, port);
  if (vtkDemandDrivenPipeline* ddp = vtkDemandDrivenPipeline::SafeDownCast(producer))
  {
    key.upstream = ddp->GetPipelineMTime();
  }
  key.timeSteps = timeSteps;
  return key;
}

} // namespace

struct vtkTemporalSonification::Internals
{
  std::vector<double> TimeSteps; // the input's, empty when it has none
  int CurrentStep = 0;           // the step the sweep scans next
  std::vector<double> StepTimes; // of the steps scanned so far in this sweep
  std::vector<StepMarch> Marches; // of the steps marched so far; the cache once complete
  bool Sweeping = false;          // between the sweep's first RequestUpdateExtent and its end
  bool Resound = false;           // this update re-sounds the cache instead of sweeping
  bool CacheValid = false;        // Marches and StepTimes hold a complete sweep made with CachedKey
  MarchKey PendingKey;            // of the sweep under way
  MarchKey CachedKey;
  std::vector<StepSound> Sounds; // while the outputs are made
  sonicvolume::SequenceLayout Layout;
  std::vector<int> MissedSteps; // steps the ray missed, for one warning per sweep
  // Each step's warnings, gathered by text so that one warning names every step it concerns.
  std::vector<std::pair<std::string, std::vector<int>>> Warnings;
  std::string AlarmTimes; // of the last complete sweep

  int NumberOfSteps() const
  {
    return this->TimeSteps.empty() ? 1 : static_cast<int>(this->TimeSteps.size());
  }
};

vtkTemporalSonification::vtkTemporalSonification()
  : Mapping(new sonicvolume::adapter::MappingHolder)
  , Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkTemporalSonification::~vtkTemporalSonification() = default;

void vtkTemporalSonification::SetMapping(vtkMIDIMapping* mapping)
{
  if (this->Mapping->Set(mapping))
  {
    this->Modified();
  }
}

vtkMIDIMapping* vtkTemporalSonification::GetMapping()
{
  return this->Mapping->Get();
}

const char* vtkTemporalSonification::GetLegendAnnotations()
{
  return this->Mapping->LegendAnnotations();
}

const char* vtkTemporalSonification::GetAlarmTimesText()
{
  return this->Internal->AlarmTimes.c_str();
}

vtkMTimeType vtkTemporalSonification::GetMTime()
{
  return this->Mapping->MTime(this->Superclass::GetMTime());
}

int vtkTemporalSonification::FillInputPortInformation(int, vtkInformation* info)
{
  // Composite inputs whole, as Ray Sonification takes them (SonicFieldMarch.h).
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

int vtkTemporalSonification::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
  return 1;
}

vtkTypeBool vtkTemporalSonification::ProcessRequest(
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
    return sonicvolume::adapter::ReportingOutOfMemory(this, "Temporal Sonification",
      [&] { return this->RequestData(request, inputVector, outputVector); });
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkTemporalSonification::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  internal.CurrentStep = 0;
  internal.Sweeping = false;
  internal.TimeSteps.clear();
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* steps = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const int count = inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    internal.TimeSteps.assign(steps, steps + count);
  }
  // The outputs cover every step: they are not temporal. Without TIME_RANGE on an output,
  // VTK's executive does not re-execute for a new UPDATE_TIME_STEP (NeedToExecuteBasedOnTime),
  // so a new animation time does not re-run the sweep.
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    outInfo->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  }
  return 1;
}

int vtkTemporalSonification::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!internal.Sweeping)
  {
    // A new update: re-sound the cached marches when nothing they depend on changed.
    const MarchKey key = CurrentMarchKey(this, inInfo, internal.TimeSteps);
    internal.Resound = internal.CacheValid && key == internal.CachedKey;
    if (!internal.Resound)
    {
      internal.Sweeping = true;
      internal.CacheValid = false;
      internal.PendingKey = key;
    }
  }
  if (internal.Resound)
  {
    // No sweep: keep the input at the step it holds, so the upstream does not execute for the
    // animation time the executive copied from the output request.
    vtkDataObject* held = inInfo->Get(vtkDataObject::DATA_OBJECT());
    if (held && held->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
    {
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(),
        held->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
    }
    return 1;
  }
  // The step the sweep scans next (the piece request keeps the executive's default).
  if (!internal.TimeSteps.empty())
  {
    const int last = static_cast<int>(internal.TimeSteps.size()) - 1;
    inputVector[0]->GetInformationObject(0)->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(),
      internal.TimeSteps[std::min(internal.CurrentStep, last)]);
  }
  // With the mapping's RangeOverTime, a stale range is swept first (SonicTimeRangeSweep.h):
  // its visits ask for their own step, over the one above.
  this->Mapping->RequestTimeSteps(this, inputVector[0]->GetInformationObject(0),
    outputVector->GetInformationObject(0));
  return 1;
}

void vtkTemporalSonification::StopSweep(vtkInformation* request)
{
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  this->Internal->CurrentStep = 0;
  this->Internal->Sweeping = false;
}

bool vtkTemporalSonification::ScanCurrentStep(vtkInformationVector** inputVector)
{
  Internals& internal = *this->Internal;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkMultiProcessController* controller = ParallelController();
  const int step = internal.CurrentStep;
  const int steps = internal.NumberOfSteps();
  // Between steps too: a march may be too short to report progress.
  this->UpdateProgress(static_cast<double>(step) / steps);
  if (this->GetAbortExecute())
  {
    return false;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* chosen = vtkDataSet::SafeDownCast(input)
    ? this->GetInputArrayToProcess(0, inputVector, association)
    : nullptr;
  std::string name, error;
  bool onPoints = true;
  vtkDataArray* array = nullptr;
  if (!sonicvolume::adapter::ChosenArray(this, input, chosen, association, name, onPoints, array, error))
  {
    vtkErrorMacro("Temporal Sonification samples point or cell arrays only.");
    return false;
  }
  const bool localEmpty = sonicvolume::adapter::NumberOfPointsOf(input) == 0;
  if (!array && !(localEmpty && controller))
  {
    vtkErrorMacro("Temporal Sonification: no scalar array to sonify at step "
      << step << ". Choose a point or cell array in 'Scalars'.");
    return false;
  }
  if (!(this->StepSize >= 0.0 && std::isfinite(this->StepSize)))
  {
    vtkErrorMacro("Temporal Sonification: StepSize must be a positive length, or 0 for a "
                  "quarter of the cells' size along the ray; got " << this->StepSize << ".");
    return false;
  }
  sonicvolume::adapter::StepScanSettings settings =
    sonicvolume::adapter::DefaultStepSettings(internal.Layout.scan, this->SampleRate);
  std::copy(this->Point1, this->Point1 + 3, settings.point1);
  std::copy(this->Point2, this->Point2 + 3, settings.point2);
  settings.exactRequested = this->MarchMethod == EXACT;
  settings.stepSize = this->StepSize;
  settings.synth.timbre = sonicvolume::MakeTimbre(this->Timbre);
  auto progress = [this, step, steps](double done) {
    this->UpdateProgress((step + done) / steps);
    return !this->GetAbortExecute();
  };
  StepMarch march;
  bool aborted = false;
  if (!sonicvolume::adapter::MarchStep(input, array, name, onPoints, *this->Mapping, settings,
        controller, march, aborted, error, progress))
  {
    if (!aborted)
    {
      vtkErrorMacro("Temporal Sonification, step " << step << ": " << error << ".");
    }
    return false;
  }
  vtkInformation* dataInfo = input->GetInformation();
  const double time = dataInfo->Has(vtkDataObject::DATA_TIME_STEP())
    ? dataInfo->Get(vtkDataObject::DATA_TIME_STEP())
    : (internal.TimeSteps.empty() ? 0.0 : internal.TimeSteps[step]);
  internal.StepTimes.push_back(time);
  internal.Marches.push_back(std::move(march));
  return true;
}

bool vtkTemporalSonification::PlanLayout()
{
  // The settings a state file or script can set past the XML's domains (the setters do not
  // clamp): refused with the property, the value and what is allowed, before any march.
  std::string error = sonicvolume::adapter::TimbreError(this->Timbre);
  if (error.empty() && !std::isfinite(this->AlarmThresholdCents))
  {
    error = "AlarmThresholdCents must be a finite number of cents (negative turns the rule "
            "off), got " + std::to_string(this->AlarmThresholdCents);
  }
  if (error.empty() && this->AlarmChangedModes < 0)
  {
    error = "AlarmChangedModes must be 0 (off) or a positive number of modes, got " +
      std::to_string(this->AlarmChangedModes);
  }
  if (error.empty() && !(this->SampleRate > 0.0 && std::isfinite(this->SampleRate)))
  {
    error = "SampleRate must be positive";
  }
  if (!error.empty() || !sonicvolume::PlanSequence(this->Internal->NumberOfSteps(),
                          this->TotalDuration, this->MarkerDuration, this->Internal->Layout, error))
  {
    vtkErrorMacro("Temporal Sonification: " << error << ".");
    return false;
  }
  return true;
}

bool vtkTemporalSonification::SoundMarches(vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  if (!this->PlanLayout())
  {
    return false;
  }
  vtkMultiProcessController* controller = ParallelController();
  const bool gathersHere = !controller || controller->GetLocalProcessId() == 0;
  sonicvolume::adapter::StepScanSettings settings =
    sonicvolume::adapter::DefaultStepSettings(internal.Layout.scan, this->SampleRate);
  settings.synth.timbre = sonicvolume::MakeTimbre(this->Timbre);
  internal.Sounds.clear();
  internal.MissedSteps.clear();
  internal.Warnings.clear();
  for (std::size_t step = 0; step < internal.Marches.size(); ++step)
  {
    StepSound sound;
    std::string error;
    if (!gathersHere)
    {
      // Only rank 0 holds the gathered areas; the others only report the march's warnings.
      sound.hit = internal.Marches[step].ray.hit;
      sound.warnings = internal.Marches[step].warnings;
    }
    else if (!sonicvolume::adapter::SoundStep(internal.Marches[step], settings, sound, error))
    {
      vtkErrorMacro("Temporal Sonification, step " << step << ": " << error << ".");
      return false;
    }
    for (const std::string& warning : sound.warnings)
    {
      auto same = std::find_if(internal.Warnings.begin(), internal.Warnings.end(),
        [&warning](const auto& entry) { return entry.first == warning; });
      if (same == internal.Warnings.end())
      {
        internal.Warnings.emplace_back(warning, std::vector<int>());
        same = internal.Warnings.end() - 1;
      }
      same->second.push_back(static_cast<int>(step));
    }
    if (!sound.hit)
    {
      internal.MissedSteps.push_back(static_cast<int>(step));
    }
    internal.Sounds.push_back(std::move(sound));
  }
  for (const auto& warning : internal.Warnings)
  {
    vtkWarningMacro("Temporal Sonification, step(s) " << StepList(warning.second) << ": "
                                                      << warning.first << ".");
  }
  const bool finished = !gathersHere || this->FinishSweep(outputVector);
  internal.Sounds.clear();
  return finished;
}

bool vtkTemporalSonification::FinishSweep(vtkInformationVector* outputVector)
{
  Internals& internal = *this->Internal;
  const int steps = static_cast<int>(internal.Sounds.size());
  if (!internal.MissedSteps.empty())
  {
    vtkWarningMacro("Temporal Sonification: the ray from ("
      << this->Point1[0] << ", " << this->Point1[1] << ", " << this->Point1[2] << ") to ("
      << this->Point2[0] << ", " << this->Point2[1] << ", " << this->Point2[2]
      << ") misses the data at step(s) " << StepList(internal.MissedSteps)
      << "; those slots are silent.");
  }
  int reference = this->ReferenceStep;
  if (reference < 0 || reference >= steps)
  {
    reference = std::clamp(reference, 0, steps - 1);
    vtkWarningMacro("Temporal Sonification: ReferenceStep " << this->ReferenceStep
                                                            << " is not a step of the input (0.."
                                                            << steps - 1 << "); using "
                                                            << reference << ".");
  }
  sonicvolume::AlarmRule rule;
  rule.thresholdCents = this->AlarmThresholdCents;
  rule.changedModes = this->AlarmChangedModes;
  std::vector<StepRow> rows(static_cast<std::size_t>(steps));
  std::vector<bool> alarms(static_cast<std::size_t>(steps), false);
  std::vector<std::vector<float>> scans(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i)
  {
    const StepSound& sound = internal.Sounds[i];
    StepRow& row = rows[i];
    row.step = i;
    row.time = internal.StepTimes[i];
    row.sequenceOnset = internal.Layout.SlotStart(i);
    row.notes = sonicvolume::NoteNames(sound.modes);
    row.modes = static_cast<int>(std::count_if(
      sound.modes.begin(), sound.modes.end(), sonicvolume::IsSoundingMode));
    if (i > 0)
    {
      row.fromPrevious = sonicvolume::CompareSteps(internal.Sounds[i - 1].modes, sound.modes);
    }
    row.fromReference = sonicvolume::CompareSteps(internal.Sounds[reference].modes, sound.modes);
    row.alarm = sonicvolume::IsAlarm(
      this->AlarmAgainst == REFERENCE_STEP ? row.fromReference : row.fromPrevious, rule);
    alarms[i] = row.alarm;
    scans[i] = std::move(internal.Sounds[i].audio);
  }
  std::vector<float> sequence;
  std::string error;
  // The default settings' synthesis is sine: the markers and the earcon keep it whatever the
  // Timbre of the steps' scans (they must stay distinct from the field's notes).
  const sonicvolume::adapter::StepScanSettings settings =
    sonicvolume::adapter::DefaultStepSettings(internal.Layout.scan, this->SampleRate);
  const double a4 = this->GetMapping()->GetA4Frequency();
  if (!sonicvolume::AssembleSequence(
        internal.Layout, scans, alarms, a4, settings.synth, sequence, error))
  {
    vtkErrorMacro("Temporal Sonification: " << error << ".");
    return false;
  }
  if (!sonicvolume::adapter::WriteSequenceAudio(
        vtkTable::GetData(outputVector, 0), sequence, this->SampleRate))
  {
    vtkErrorMacro("Temporal Sonification: not enough memory for the audio ("
      << sequence.size() << " samples); lower TotalDuration or SampleRate.");
    return false;
  }
  sonicvolume::adapter::RecordTimbre(
    sonicvolume::MakeTimbre(this->Timbre), vtkTable::GetData(outputVector, 0)->GetFieldData());
  sonicvolume::adapter::WriteStepTable(vtkTable::GetData(outputVector, 1), rows);
  internal.AlarmTimes = sonicvolume::adapter::AlarmTimesText(rows);
  return true;
}

int vtkTemporalSonification::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const sonicvolume::adapter::AllCoresScope allCores;
  Internals& internal = *this->Internal;
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkTable* audio = vtkTable::GetData(outputVector, 0);
  vtkTable* steps = vtkTable::GetData(outputVector, 1);
  if (!input || !audio || !steps)
  {
    vtkErrorMacro("Temporal Sonification needs a vtkDataSet or composite dataset input.");
    this->StopSweep(request);
    return 0;
  }
  vtkMultiProcessController* controller = ParallelController();
  if (sonicvolume::adapter::NumberOfPointsOf(input) == 0 && !controller)
  {
    vtkErrorMacro("Temporal Sonification: the input is empty at step "
      << internal.CurrentStep << "; there is nothing to sonify.");
    this->StopSweep(request);
    return 0;
  }
  if (internal.Resound)
  {
    // Only sound or alarm settings changed: the cached marches, no step read again.
    internal.Resound = false;
    internal.AlarmTimes.clear();
    return this->SoundMarches(outputVector) ? 1 : 0;
  }
  if (this->Mapping->TimeSweepInProgress())
  {
    // A visit of the range sweep over all time steps; the scan of every step follows it, the
    // range then known for step 0 already (ResolveStepRange).
    vtkDataArray* array =
      vtkDataSet::SafeDownCast(input) ? this->GetInputArrayToProcess(0, inputVector) : nullptr;
    int component = 0;
    std::string ignored; // reported by the scan of the step
    if (array && !sonicvolume::adapter::SelectComponent(this->GetMapping(), array, component, ignored))
    {
      array = nullptr;
    }
    this->Mapping->SweepTimeSteps(this, "Temporal Sonification", request, array, component, controller);
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  const int count = internal.NumberOfSteps();
  if (internal.CurrentStep == 0)
  {
    // A new sweep (the layout checked first, so bad sound settings fail before any march).
    internal.StepTimes.clear();
    internal.Marches.clear();
    internal.AlarmTimes.clear();
    if (!this->PlanLayout())
    {
      this->StopSweep(request);
      return 0;
    }
    if (internal.TimeSteps.empty())
    {
      vtkWarningMacro("Temporal Sonification: the input has no time steps; scanning it as "
                      "one step.");
    }
  }
  if (!this->ScanCurrentStep(inputVector))
  {
    this->StopSweep(request);
    return 0;
  }
  if (internal.CurrentStep + 1 < count)
  {
    ++internal.CurrentStep;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  this->StopSweep(request);
  ++this->NumberOfSweeps;
  internal.CachedKey = internal.PendingKey;
  internal.CacheValid = true;
  if (!this->SoundMarches(outputVector))
  {
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkTemporalSonification::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Point1: " << this->Point1[0] << " " << this->Point1[1] << " " << this->Point1[2] << "\n";
  os << indent << "Point2: " << this->Point2[0] << " " << this->Point2[1] << " " << this->Point2[2] << "\n";
  os << indent << "MarchMethod: " << this->MarchMethod << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "TotalDuration: " << this->TotalDuration << "\n";
  os << indent << "MarkerDuration: " << this->MarkerDuration << "\n";
  os << indent << "ReferenceStep: " << this->ReferenceStep << "\n";
  os << indent << "AlarmThresholdCents: " << this->AlarmThresholdCents << "\n";
  os << indent << "AlarmChangedModes: " << this->AlarmChangedModes << "\n";
  os << indent << "AlarmAgainst: " << this->AlarmAgainst << "\n";
  os << indent << "SampleRate: " << this->SampleRate << "\n";
  os << indent << "Timbre: " << this->Timbre << "\n";
  os << indent << "NumberOfSweeps: " << this->NumberOfSweeps << "\n";
  os << indent << "Mapping:\n";
  this->GetMapping()->PrintSelf(os, indent.GetNextIndent());
}
