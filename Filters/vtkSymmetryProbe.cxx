#include "vtkSymmetryProbe.h"

#include "ModalSynth.h"
#include "RayMarch.h"
#include "RayScan.h"
#include "ScaleMapping.h"
#include "SonicAllCoresScope.h"
#include "SonicFieldMarch.h"
#include "SonicLargeArrays.h"
#include "SonicFieldAccess.h"
#include "SonicMappingHolder.h"
#include "SonicScanOutputs.h"
#include "SonicTimbreFields.h"
#include "SymmetryProbe.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIDIMapping.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkSymmetryProbe);

namespace
{
constexpr double Pi = 3.14159265358979323846;

// The mapping of both rays: the custom range or the array's finite range, with the probe's
// own continuous-pitch choice. False with a message.
bool ProbeMapping(vtkSymmetryProbe* self, const sonicvolume::adapter::MappingHolder& holder,
  vtkDataArray* array, int component, sonicvolume::ScaleMapping& mapping)
{
  std::string error;
  double range[2];
  using RangeSource = sonicvolume::adapter::MappingHolder::RangeSource;
  RangeSource source = RangeSource::Data;
  if (!holder.ResolveRange(array, component, nullptr, range, source, error))
  {
    vtkErrorWithObjectMacro(self, "Symmetry Probe: " << error << ".");
    return false;
  }
  if (source == RangeSource::NoFiniteValue)
  {
    vtkErrorWithObjectMacro(self, "Symmetry Probe: '" << (array->GetName() ? array->GetName() : "")
                                                      << "' has no finite value.");
    return false;
  }
  if (!holder.Configure(range[0], range[1], mapping, error))
  {
    vtkErrorWithObjectMacro(self, "Symmetry Probe: " << error << ".");
    return false;
  }
  if (mapping.IsContinuous() != self->GetContinuousPitch())
  {
    sonicvolume::MappingParameters p = mapping.Parameters();
    p.continuousPitch = self->GetContinuousPitch();
    mapping.Configure(p, error);
  }
  if (mapping.IsDegenerate())
  {
    vtkWarningWithObjectMacro(self, "Symmetry Probe: the field is constant; both rays sound the tonic.");
  }
  return true;
}

void ReadModeSettings(
  vtkSymmetryProbe* self, sonicvolume::TimeMapping& time, sonicvolume::AmplitudeModel& amplitude)
{
  time.mode = self->GetTimeMode() == vtkSymmetryProbe::SCAN_SPEED
    ? sonicvolume::TimeMapping::ScanSpeed
    : sonicvolume::TimeMapping::TotalDuration;
  time.speed = self->GetScanSpeed();
  time.totalDuration = self->GetTotalDuration();
  amplitude.mode = sonicvolume::AmplitudeModel::Absorption;
  amplitude.initialAmplitude = self->GetInitialAmplitude();
  amplitude.absorption = self->GetAbsorption();
  amplitude.origin = self->GetAbsorptionOrigin() == vtkSymmetryProbe::RAY_START
    ? sonicvolume::AmplitudeModel::RayStart
    : sonicvolume::AmplitudeModel::DataEntry;
}

// Both channels are synthesised to peak 1 at most; the pair is limited together afterwards.
bool ReadSynthSettings(vtkSymmetryProbe* self, sonicvolume::SynthParameters& synth)
{
  const std::string timbre = sonicvolume::adapter::TimbreError(self->GetTimbre());
  if (!timbre.empty())
  {
    vtkErrorWithObjectMacro(self, "Symmetry Probe: " << timbre << ".");
    return false;
  }
  const int envelope = self->GetEnvelope();
  synth.sampleRate = self->GetSampleRate();
  synth.timbre = sonicvolume::MakeTimbre(self->GetTimbre());
  synth.envelope = envelope == vtkSymmetryProbe::PAPER
    ? sonicvolume::SynthParameters::Paper
    : (envelope == vtkSymmetryProbe::EXPONENTIAL_IN_TIME
          ? sonicvolume::SynthParameters::ExponentialInTime
          : sonicvolume::SynthParameters::NonOverlapping);
  synth.decayLevel = self->GetDecayLevel();
  synth.attack = self->GetAttack();
  synth.release = self->GetRelease();
  synth.normalization = sonicvolume::SynthParameters::Limit;
  synth.peakLevel = 1.0;
  if (!(self->GetMaximumDuration() > 0.0) || !(self->GetSampleRate() > 0.0) ||
    !(self->GetPeakLevel() > 0.0 && self->GetPeakLevel() <= 1.0))
  {
    vtkErrorWithObjectMacro(self, "Symmetry Probe: SampleRate and MaximumDuration must be "
                                  "positive and PeakLevel in (0, 1].");
    return false;
  }
  synth.maxSamples =
    static_cast<std::int64_t>(std::ceil(self->GetMaximumDuration() * self->GetSampleRate()));
  return true;
}

std::array<double, 6> Ends(const double p1[3], const double p2[3])
{
  return { p1[0], p1[1], p1[2], p2[0], p2[1], p2[2] };
}

// Both rays must cross the data; a difference in length or in the part inside is a warning.
bool CheckRays(vtkSymmetryProbe* self, const sonicvolume::ScanRay& rayA, const sonicvolume::ScanRay& rayB)
{
  if (!rayA.hit || !rayB.hit)
  {
    vtkErrorWithObjectMacro(self, "Symmetry Probe: ray " << (rayA.hit ? "B" : "A") << " misses the data.");
    return false;
  }
  const double lengthA = rayA.length, lengthB = rayB.length;
  const double insideA = rayA.exit - rayA.entry, insideB = rayB.exit - rayB.entry;
  if (std::fabs(lengthA - lengthB) > 1e-9 * std::max(lengthA, lengthB) ||
    std::fabs(rayA.entry - rayB.entry) > 1e-9 * lengthA || std::fabs(insideA - insideB) > 1e-9 * lengthA)
  {
    vtkWarningWithObjectMacro(self, "Symmetry Probe: the rays differ in length or in the part inside the data (A: "
      << insideA << " from " << rayA.entry << ", B: " << insideB << " from " << rayB.entry
      << "); the comparison covers what both see.");
  }
  return true;
}

// Modes: each ray's own areas (in the scan), and what sounds: with common timing B on A's areas.
bool SoundingModes(vtkSymmetryProbe* self, sonicvolume::RayScan& scan,
  const sonicvolume::RegularGrid& grid, std::vector<std::vector<sonicvolume::Mode>>& sound)
{
  std::string error;
  const sonicvolume::ScaleMapping& mapping = scan.Mapping();
  const sonicvolume::ScanRay& rayA = scan.Rays()[0];
  const sonicvolume::ScanRay& rayB = scan.Rays()[1];
  sonicvolume::TimeMapping time;
  sonicvolume::AmplitudeModel amplitude;
  ReadModeSettings(self, time, amplitude);
  if (!scan.BuildModes(time, amplitude, error))
  {
    vtkErrorWithObjectMacro(self, "Symmetry Probe: " << error << ".");
    return false;
  }
  const std::vector<sonicvolume::Mode>& ownA = scan.Modes()[0];
  const std::vector<sonicvolume::Mode>& ownB = scan.Modes()[1];
  sound.assign(2, std::vector<sonicvolume::Mode>());
  if (self->GetTiming() == vtkSymmetryProbe::COMMON)
  {
    // Both from the same exact integrals over A's intervals, so that equal fields give equal
    // pitches to round-off.
    const std::vector<double> meansA =
      sonicvolume::AreaMeans(grid, rayA.p1, rayA.p2, rayA.areas, mapping, error);
    const std::vector<double> meansB =
      sonicvolume::AreaMeans(grid, rayB.p1, rayB.p2, rayA.areas, mapping, error);
    if (!error.empty())
    {
      vtkErrorWithObjectMacro(self, "Symmetry Probe: " << error << ".");
      return false;
    }
    sound[0] = sonicvolume::CommonTimingModes(ownA, meansA, mapping);
    sound[1] = sonicvolume::CommonTimingModes(ownA, meansB, mapping);
  }
  else
  {
    sound[0] = ownA;
    sound[1] = ownB;
  }
  return true;
}

// Modes at or above the Nyquist frequency are left out by the synthesiser: say so.
void WarnAboveNyquist(vtkSymmetryProbe* self, const std::vector<std::vector<sonicvolume::Mode>>& sound,
  const sonicvolume::Timbre& timbre)
{
  const double rate = self->GetSampleRate();
  sonicvolume::NyquistCount nyquist;
  sonicvolume::CountAboveNyquist(sound[0], rate, nyquist, timbre);
  sonicvolume::CountAboveNyquist(sound[1], rate, nyquist, timbre);
  const std::string message = sonicvolume::NyquistMessage(nyquist, rate);
  if (!message.empty())
  {
    vtkWarningWithObjectMacro(self, "Symmetry Probe: " << message << ". Lower A4Frequency or raise SampleRate.");
  }
}

// What sounds gives cents and beats; each ray's own areas give onsets and notes.
sonicvolume::ProbeSummary Combined(
  const sonicvolume::ProbeSummary& soundSummary, const sonicvolume::ProbeSummary& ownSummary)
{
  sonicvolume::ProbeSummary summary = soundSummary;
  summary.maxAbsOnsetShift = ownSummary.maxAbsOnsetShift;
  summary.sameKeys = ownSummary.sameKeys;
  summary.unpairedA = ownSummary.unpairedA;
  summary.unpairedB = ownSummary.unpairedB;
  if (!ownSummary.sameKeys)
  {
    summary.paired = ownSummary.paired;
  }
  return summary;
}
} // namespace


vtkSymmetryProbe::vtkSymmetryProbe()
  : Mapping(new sonicvolume::adapter::MappingHolder)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(4);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkSymmetryProbe::~vtkSymmetryProbe() = default;

void vtkSymmetryProbe::SetMapping(vtkMIDIMapping* mapping)
{
  if (this->Mapping->Set(mapping))
  {
    this->Modified();
  }
}

vtkMIDIMapping* vtkSymmetryProbe::GetMapping()
{
  return this->Mapping->Get();
}

const char* vtkSymmetryProbe::GetLegendAnnotations()
{
  return this->Mapping->LegendAnnotations();
}

vtkMTimeType vtkSymmetryProbe::GetMTime()
{
  return this->Mapping->MTime(this->Superclass::GetMTime());
}

int vtkSymmetryProbe::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkSymmetryProbe::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 3 ? "vtkPolyData" : "vtkTable");
  return 1;
}

vtkTypeBool vtkSymmetryProbe::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    sonicvolume::adapter::RequestWholeExtent(
      inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
    // With the mapping's RangeOverTime: each time step in turn (SonicTimeRangeSweep.h).
    this->Mapping->RequestTimeSteps(
      this, inputVector[0]->GetInformationObject(0), outputVector->GetInformationObject(0));
    return 1;
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return sonicvolume::adapter::ReportingOutOfMemory(this, "Symmetry Probe",
      [&] { return this->RequestData(request, inputVector, outputVector); });
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

bool vtkSymmetryProbe::RayB(
  vtkInformationVector** inputVector, double a1[3], double a2[3], double b1[3], double b2[3])
{
  for (int c = 0; c < 3; ++c)
  {
    a1[c] = this->Point1[c];
    a2[c] = this->Point2[c];
  }
  switch (this->RayMode)
  {
    case TWO_RAYS:
      for (int c = 0; c < 3; ++c)
      {
        b1[c] = this->Point3[c];
        b2[c] = this->Point4[c];
      }
      return true;
    case MIRROR:
    {
      const double* n = this->MirrorNormal;
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (!(len > 0.0) || !std::isfinite(len))
      {
        vtkErrorMacro("Symmetry Probe: the mirror normal must be a non-zero vector.");
        return false;
      }
      auto reflect = [&](const double p[3], double out[3]) {
        double d = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          d += (p[c] - this->MirrorOrigin[c]) * n[c] / len;
        }
        for (int c = 0; c < 3; ++c)
        {
          out[c] = p[c] - 2.0 * d * n[c] / len;
        }
      };
      reflect(a1, b1);
      reflect(a2, b2);
      return true;
    }
    case ROTATION:
    {
      const double* k = this->RotationAxis;
      const double len = std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
      if (!(len > 0.0) || !std::isfinite(len) || !std::isfinite(this->RotationAngle))
      {
        vtkErrorMacro("Symmetry Probe: the rotation axis must be a non-zero vector and the angle finite.");
        return false;
      }
      const double u[3] = { k[0] / len, k[1] / len, k[2] / len };
      const double theta = this->RotationAngle * Pi / 180.0;
      const double c = std::cos(theta), s = std::sin(theta);
      auto rotate = [&](const double p[3], double out[3]) {
        const double v[3] = { p[0] - this->RotationCentre[0], p[1] - this->RotationCentre[1],
          p[2] - this->RotationCentre[2] };
        const double kv = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
        const double cross[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
        for (int a = 0; a < 3; ++a)
        {
          out[a] = this->RotationCentre[a] + v[a] * c + cross[a] * s + u[a] * kv * (1.0 - c);
        }
      };
      rotate(a1, b1);
      rotate(a2, b2);
      return true;
    }
    case FROM_PAIRS:
    {
      vtkPolyData* pairs = vtkPolyData::GetData(inputVector[1]);
      if (!pairs)
      {
        vtkErrorMacro("Symmetry Probe: Ray Mode 'From Pairs' needs the ray pairs (e.g. Vortex "
                      "Detection's Suggested Rays) on the second input.");
        return false;
      }
      vtkDataArray* ids = pairs->GetCellData()->GetArray("PairId");
      vtkDataArray* member = pairs->GetCellData()->GetArray("Member");
      if (!ids || !member)
      {
        vtkErrorMacro("Symmetry Probe: the ray pairs need cell arrays PairId and Member.");
        return false;
      }
      bool found[2] = { false, false };
      vtkNew<vtkIdList> points;
      for (vtkIdType c = 0; c < pairs->GetNumberOfCells(); ++c)
      {
        if (static_cast<int>(ids->GetTuple1(c)) != this->PairIndex)
        {
          continue;
        }
        const int m = static_cast<int>(member->GetTuple1(c));
        pairs->GetCellPoints(c, points);
        if ((m != 0 && m != 1) || points->GetNumberOfIds() < 2)
        {
          continue;
        }
        pairs->GetPoint(points->GetId(0), m == 0 ? a1 : b1);
        pairs->GetPoint(points->GetId(points->GetNumberOfIds() - 1), m == 0 ? a2 : b2);
        found[m] = true;
      }
      if (!found[0] || !found[1])
      {
        vtkErrorMacro("Symmetry Probe: pair " << this->PairIndex << " is not among the ray pairs ("
                                              << pairs->GetNumberOfCells() / 2 << " pairs).");
        return false;
      }
      return true;
    }
  }
  return false;
}

int vtkSymmetryProbe::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const sonicvolume::adapter::AllCoresScope allCores;
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkTable* audio = vtkTable::GetData(outputVector, 0);
  vtkTable* perTime = vtkTable::GetData(outputVector, 1);
  vtkTable* perMode = vtkTable::GetData(outputVector, 2);
  vtkPolyData* raysOut = vtkPolyData::GetData(outputVector, 3);
  this->Summary.clear();
  this->MaximumCents = 0.0;
  this->RmsCents = 0.0;
  if (!image || !audio || !perTime || !perMode || !raysOut)
  {
    vtkErrorMacro("Symmetry Probe needs vtkImageData input.");
    return 0;
  }
  if (this->Mapping->WantsAllTimeSteps())
  {
    // A visit of the sweep over the time steps (true: more to come). Piece 0 holds the whole
    // field, so no reduction over the ranks (as for the probe's own range).
    vtkDataArray* swept = this->GetInputArrayToProcess(0, inputVector);
    int component = 0;
    std::string ignored; // reported below on the requested step
    if (swept && !sonicvolume::adapter::SelectComponent(this->GetMapping(), swept, component, ignored))
    {
      swept = nullptr;
    }
    if (this->Mapping->SweepTimeSteps(this, "Symmetry Probe", request, swept, component, nullptr))
    {
      return 1;
    }
  }
  if (!sonicvolume::adapter::IsFirstPiece(outputVector->GetInformationObject(0)))
  {
    return 1; // distributed: piece 0 probes the whole field; the others stay empty
  }
  if (image->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Symmetry Probe: the input is empty.");
    return 0;
  }
  if (this->Resolution < 1 || this->Resolution > 1000000) // the XML's range
  {
    vtkErrorMacro("Symmetry Probe: Resolution must be in 1..1000000, got " << this->Resolution << ".");
    return 0;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
  if (!array || association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    vtkErrorMacro("Symmetry Probe: choose a point array to sonify in 'Scalars'.");
    return 0;
  }
  std::string error;
  int component = 0;
  sonicvolume::ScaleMapping mapping;
  if (!sonicvolume::adapter::SelectComponent(this->GetMapping(), array, component, error))
  {
    vtkErrorMacro("Symmetry Probe: " << error << ".");
    return 0;
  }
  double a1[3], a2[3], b1[3], b2[3];
  if (!ProbeMapping(this, *this->Mapping, array, component, mapping) ||
    !this->RayB(inputVector, a1, a2, b1, b2))
  {
    return 0;
  }

  // March both rays with the core scan (quantised areas; continuous frequencies from means).
  sonicvolume::RayScan scan;
  scan.SetMapping(mapping);
  if (!scan.SetRays({ Ends(a1, a2), Ends(b1, b2) }, error))
  {
    vtkErrorMacro("Symmetry Probe: each ray needs two distinct finite end points.");
    return 0;
  }
  // Ray Sonification's exact march (SonicFieldMarch.h), on the image's point data.
  sonicvolume::adapter::FieldMarch march;
  march.Setup(image, array->GetName() ? array->GetName() : "", true, component, array);
  const sonicvolume::GridField& field = *march.ImageGrid();
  for (std::size_t j = 0; j < 2; ++j)
  {
    auto progress = [this, j](double done) {
      this->UpdateProgress(0.3 * (j + done));
      return !this->GetAbortExecute();
    };
    sonicvolume::adapter::MarchNotes notes;
    if (!march.March(scan.Rays()[j], mapping, sonicvolume::adapter::MarchSettings{}, nullptr,
          notes, error, progress) ||
      scan.Rays()[j].aborted)
    {
      return 0; // aborted
    }
  }
  const sonicvolume::ScanRay& rayA = scan.Rays()[0];
  const sonicvolume::ScanRay& rayB = scan.Rays()[1];
  if (!CheckRays(this, rayA, rayB))
  {
    return 0;
  }

  // Modes: each ray's own areas, and (common timing) B on A's areas.
  std::vector<std::vector<sonicvolume::Mode>> sound;
  if (!SoundingModes(this, scan, field.grid, sound))
  {
    return 0;
  }
  const std::vector<sonicvolume::Mode>& ownA = scan.Modes()[0];
  const std::vector<sonicvolume::Mode>& ownB = scan.Modes()[1];

  // Audio: one gain for both channels.
  sonicvolume::SynthParameters synth;
  if (!ReadSynthSettings(this, synth))
  {
    return 0;
  }
  const double durationA = scan.Durations()[0];
  const double durationB = this->Timing == COMMON ? durationA : scan.Durations()[1];
  WarnAboveNyquist(this, sound, synth.timbre);
  std::vector<std::vector<float>> channels;
  std::vector<sonicvolume::SynthReport> reports;
  auto synthProgress = [this](double done) {
    this->UpdateProgress(0.6 + 0.3 * done);
    return !this->GetAbortExecute();
  };
  if (!sonicvolume::SynthesizeRays(
        sound, { durationA, durationB }, synth, channels, reports, error, synthProgress))
  {
    vtkErrorMacro("Symmetry Probe: " << error << ".");
    return 0;
  }
  sonicvolume::adapter::WriteProbeAudio(audio, channels[0], channels[1], reports[0].gain,
    reports[1].gain, this->PlayMode == MIXED, this->PeakLevel, this->SampleRate, rayA, durationA);
  const std::size_t length = channels[0].size();

  // Comparisons: what sounds (cents, beats) and each ray's own areas (onsets, notes).
  sonicvolume::ProbeSummary soundSummary, ownSummary;
  const std::vector<sonicvolume::ModePairing> soundPairs =
    sonicvolume::CompareModes(sound[0], sound[1], soundSummary, this->Timing == COMMON);
  const std::vector<sonicvolume::ModePairing> ownPairs = sonicvolume::CompareModes(ownA, ownB, ownSummary);
  const sonicvolume::ProbeSummary summary = Combined(soundSummary, ownSummary);
  this->Summary = sonicvolume::SummaryText(summary);
  this->MaximumCents = summary.maxAbsCents;
  this->RmsCents = summary.rmsCents;
  sonicvolume::adapter::WriteProbeComparison(perTime, perMode, audio, sound[0], sound[1],
    soundPairs, ownPairs, ownA.size(), summary, this->Summary, std::max(1, this->Resolution),
    static_cast<double>(length) / this->SampleRate, mapping, array->GetName(), component);
  sonicvolume::adapter::WriteProbeRays(raysOut, rayA, rayB);
  sonicvolume::adapter::RecordTimbre(synth.timbre, audio->GetFieldData());
  sonicvolume::adapter::RecordTimbre(synth.timbre, perMode->GetFieldData());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSymmetryProbe::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RayMode: " << this->RayMode << "\n";
  os << indent << "Point1: " << this->Point1[0] << " " << this->Point1[1] << " " << this->Point1[2] << "\n";
  os << indent << "Point2: " << this->Point2[0] << " " << this->Point2[1] << " " << this->Point2[2] << "\n";
  os << indent << "RotationAngle: " << this->RotationAngle << "\n";
  os << indent << "Timing: " << this->Timing << "\n";
  os << indent << "PlayMode: " << this->PlayMode << "\n";
  os << indent << "Timbre: " << this->Timbre << "\n";
  os << indent << "ContinuousPitch: " << this->ContinuousPitch << "\n";
  os << indent << "Summary: " << this->Summary << "\n";
}
