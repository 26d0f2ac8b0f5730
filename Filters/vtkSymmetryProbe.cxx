#include "vtkSymmetryProbe.h"

#include "ModalSynth.h"
#include "RayMarch.h"
#include "ScaleMapping.h"
#include "SonicAllCoresScope.h"
#include "SonicLargeArrays.h"
#include "SonicFieldAccess.h"
#include "SonicMappingHolder.h"
#include "SymmetryProbe.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIDIMapping.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <new>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkSymmetryProbe);

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();


// The mode sounding at time t (onset <= t < onset + duration), or -1.
int ModeAt(const std::vector<sonicvolume::Mode>& modes, double t)
{
  auto it = std::upper_bound(modes.begin(), modes.end(), t,
    [](double time, const sonicvolume::Mode& m) { return time < m.onset; });
  if (it == modes.begin())
  {
    return -1;
  }
  --it;
  return t < it->onset + it->duration ? static_cast<int>(it - modes.begin()) : -1;
}

vtkSmartPointer<vtkDoubleArray> DoubleColumn(const char* name)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  return a;
}

vtkSmartPointer<vtkIntArray> IntColumn(const char* name)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  return a;
}
} // namespace

vtkSymmetryProbe::vtkSymmetryProbe()
  : Mapping(vtkSmartPointer<vtkMIDIMapping>::New())
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(4);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkSymmetryProbe::~vtkSymmetryProbe() = default;

void vtkSymmetryProbe::SetMapping(vtkMIDIMapping* mapping)
{
  if (mapping && mapping != this->Mapping)
  {
    this->Mapping = mapping;
    this->Modified();
  }
}

vtkMIDIMapping* vtkSymmetryProbe::GetMapping()
{
  return this->Mapping;
}

const char* vtkSymmetryProbe::GetLegendAnnotations()
{
  return this->Mapping->GetLegendAnnotations();
}

vtkMTimeType vtkSymmetryProbe::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Mapping->GetMTime());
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
    sonicvolume::adapter::RequestWholeExtent(inputVector[0]->GetInformationObject(0));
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
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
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
  if (!sonicvolume::adapter::SelectComponent(this->Mapping, array, component, error))
  {
    vtkErrorMacro("Symmetry Probe: " << error << ".");
    return 0;
  }
  double range[2];
  if (this->Mapping->GetUseCustomRange())
  {
    this->Mapping->GetCustomRange(range);
    if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[1] > range[0]))
    {
      vtkErrorMacro("Symmetry Probe: the custom range must satisfy min < max with finite values.");
      return 0;
    }
  }
  else if (!sonicvolume::adapter::FiniteRange(array, component, range))
  {
    vtkErrorMacro("Symmetry Probe: '" << (array->GetName() ? array->GetName() : "") << "' has no finite value.");
    return 0;
  }
  sonicvolume::ScaleMapping mapping;
  if (!this->Mapping->ToCore(range[0], range[1], mapping, error))
  {
    vtkErrorMacro("Symmetry Probe: " << error << ".");
    return 0;
  }
  if (mapping.IsContinuous() != this->ContinuousPitch)
  {
    sonicvolume::MappingParameters p = mapping.Parameters();
    p.continuousPitch = this->ContinuousPitch;
    mapping.Configure(p, error);
  }
  if (mapping.IsDegenerate())
  {
    vtkWarningMacro("Symmetry Probe: the field is constant; both rays sound the tonic.");
  }

  double a1[3], a2[3], b1[3], b2[3];
  if (!this->RayB(inputVector, a1, a2, b1, b2))
  {
    return 0;
  }
  const double lengthA = std::sqrt((a2[0] - a1[0]) * (a2[0] - a1[0]) + (a2[1] - a1[1]) * (a2[1] - a1[1]) +
    (a2[2] - a1[2]) * (a2[2] - a1[2]));
  const double lengthB = std::sqrt((b2[0] - b1[0]) * (b2[0] - b1[0]) + (b2[1] - b1[1]) * (b2[1] - b1[1]) +
    (b2[2] - b1[2]) * (b2[2] - b1[2]));
  if (!(lengthA > 0.0) || !(lengthB > 0.0) || !std::isfinite(lengthA) || !std::isfinite(lengthB))
  {
    vtkErrorMacro("Symmetry Probe: each ray needs two distinct finite end points.");
    return 0;
  }

  // March both rays (quantised areas; continuous frequencies from their means).
  const sonicvolume::RegularGrid grid = sonicvolume::adapter::GridOf(image, array, component);
  sonicvolume::MarchReport reportA, reportB;
  auto progressA = [this](double done) {
    this->UpdateProgress(0.3 * done);
    return !this->GetAbortExecute();
  };
  auto progressB = [this](double done) {
    this->UpdateProgress(0.3 + 0.3 * done);
    return !this->GetAbortExecute();
  };
  const std::vector<sonicvolume::ModalArea> areasA = sonicvolume::adapter::MarchImage(image, grid, mapping, a1, a2, reportA, progressA);
  const std::vector<sonicvolume::ModalArea> areasB = sonicvolume::adapter::MarchImage(image, grid, mapping, b1, b2, reportB, progressB);
  if (reportA.aborted || reportB.aborted)
  {
    return 0;
  }
  if (!reportA.hit || !reportB.hit)
  {
    vtkErrorMacro("Symmetry Probe: ray " << (reportA.hit ? "B" : "A") << " misses the data.");
    return 0;
  }
  const double insideA = reportA.exit - reportA.entry, insideB = reportB.exit - reportB.entry;
  if (std::fabs(lengthA - lengthB) > 1e-9 * std::max(lengthA, lengthB) ||
    std::fabs(reportA.entry - reportB.entry) > 1e-9 * lengthA || std::fabs(insideA - insideB) > 1e-9 * lengthA)
  {
    vtkWarningMacro("Symmetry Probe: the rays differ in length or in the part inside the data (A: "
      << insideA << " from " << reportA.entry << ", B: " << insideB << " from " << reportB.entry
      << "); the comparison covers what both see.");
  }

  // Modes: each ray's own areas, and B on A's areas (common timing).
  sonicvolume::TimeMapping time;
  time.mode = this->TimeMode == SCAN_SPEED ? sonicvolume::TimeMapping::ScanSpeed : sonicvolume::TimeMapping::TotalDuration;
  time.speed = this->ScanSpeed;
  time.totalDuration = this->TotalDuration;
  sonicvolume::AmplitudeModel amplitude;
  amplitude.mode = sonicvolume::AmplitudeModel::Absorption;
  amplitude.initialAmplitude = this->InitialAmplitude;
  amplitude.absorption = this->Absorption;
  amplitude.origin = this->AbsorptionOrigin == RAY_START ? sonicvolume::AmplitudeModel::RayStart
                                                         : sonicvolume::AmplitudeModel::DataEntry;
  std::vector<sonicvolume::Mode> ownA, ownB;
  if (!sonicvolume::BuildModes(areasA, mapping, reportA.entry, reportA.exit, time, amplitude, ownA, error) ||
    !sonicvolume::BuildModes(areasB, mapping, reportB.entry, reportB.exit, time, amplitude, ownB, error))
  {
    vtkErrorMacro("Symmetry Probe: " << error << ".");
    return 0;
  }
  std::vector<sonicvolume::Mode> soundA, soundB;
  if (this->Timing == COMMON)
  {
    // Both from the same exact integrals over A's intervals, so that equal fields give equal
    // pitches to round-off.
    const std::vector<double> meansA = sonicvolume::AreaMeans(grid, a1, a2, areasA, mapping, error);
    const std::vector<double> meansB = sonicvolume::AreaMeans(grid, b1, b2, areasA, mapping, error);
    if (!error.empty())
    {
      vtkErrorMacro("Symmetry Probe: " << error << ".");
      return 0;
    }
    soundA = sonicvolume::CommonTimingModes(ownA, meansA, mapping);
    soundB = sonicvolume::CommonTimingModes(ownA, meansB, mapping);
  }
  else
  {
    soundA = ownA;
    soundB = ownB;
  }

  // Audio: one gain for both channels.
  sonicvolume::SynthParameters synth;
  synth.sampleRate = this->SampleRate;
  synth.envelope = this->Envelope == PAPER ? sonicvolume::SynthParameters::Paper
    : (this->Envelope == EXPONENTIAL_IN_TIME ? sonicvolume::SynthParameters::ExponentialInTime
                                             : sonicvolume::SynthParameters::NonOverlapping);
  synth.decayLevel = this->DecayLevel;
  synth.attack = this->Attack;
  synth.release = this->Release;
  synth.normalization = sonicvolume::SynthParameters::Limit;
  synth.peakLevel = 1.0;
  if (!(this->MaximumDuration > 0.0) || !(this->SampleRate > 0.0) ||
    !(this->PeakLevel > 0.0 && this->PeakLevel <= 1.0))
  {
    vtkErrorMacro("Symmetry Probe: SampleRate and MaximumDuration must be positive and PeakLevel in (0, 1].");
    return 0;
  }
  synth.maxSamples = static_cast<std::int64_t>(std::ceil(this->MaximumDuration * this->SampleRate));
  const double durationA = this->TimeMode == SCAN_SPEED ? insideA / this->ScanSpeed : this->TotalDuration;
  const double durationB = this->Timing == COMMON
    ? durationA
    : (this->TimeMode == SCAN_SPEED ? insideB / this->ScanSpeed : this->TotalDuration);
  {
    // Modes at or above the Nyquist frequency are left out by the synthesiser: say so.
    sonicvolume::NyquistCount nyquist;
    sonicvolume::CountAboveNyquist(soundA, this->SampleRate, nyquist);
    sonicvolume::CountAboveNyquist(soundB, this->SampleRate, nyquist);
    const std::string message = sonicvolume::NyquistMessage(nyquist, this->SampleRate);
    if (!message.empty())
    {
      vtkWarningMacro("Symmetry Probe: " << message << ". Lower A4Frequency or raise SampleRate.");
    }
  }
  std::vector<float> left, right;
  sonicvolume::SynthReport synthA, synthB;
  auto synthProgress = [this](double done) {
    this->UpdateProgress(0.6 + 0.3 * done);
    return !this->GetAbortExecute();
  };
  if (!sonicvolume::Synthesize(soundA, durationA, synth, left, synthA, error, synthProgress) ||
    !sonicvolume::Synthesize(soundB, durationB, synth, right, synthB, error, synthProgress))
  {
    vtkErrorMacro("Symmetry Probe: " << error << ".");
    return 0;
  }
  const std::size_t length = std::max(left.size(), right.size());
  left.resize(length, 0.0f);
  right.resize(length, 0.0f);
  // Undo the per-channel limiting, then limit the pair (or the mix) as one.
  const double common = std::min(synthA.gain, synthB.gain);
  const float ga = static_cast<float>(common / synthA.gain), gb = static_cast<float>(common / synthB.gain);
  double peak = 0.0;
  for (std::size_t n = 0; n < length; ++n)
  {
    left[n] *= ga;
    right[n] *= gb;
    peak = std::max(peak, this->PlayMode == MIXED ? 0.5 * std::fabs(double(left[n]) + right[n])
                                                   : std::max(std::fabs(double(left[n])), std::fabs(double(right[n]))));
  }
  const double limit = peak > this->PeakLevel ? this->PeakLevel / peak : 1.0;
  vtkNew<vtkDoubleArray> timeColumn;
  timeColumn->SetName("Time");
  if (!sonicvolume::adapter::AllocateTuples(timeColumn, static_cast<vtkIdType>(length)))
  {
    throw std::bad_alloc(); // VTK reported it; ProcessRequest turns it into an error
  }
  for (std::size_t n = 0; n < length; ++n)
  {
    timeColumn->SetValue(static_cast<vtkIdType>(n), static_cast<double>(n) / this->SampleRate);
  }
  audio->AddColumn(timeColumn);
  const float cap = static_cast<float>(this->PeakLevel);
  auto clamp = [cap](double x) { return static_cast<float>(std::max(-double(cap), std::min(double(cap), x))); };
  if (this->PlayMode == MIXED)
  {
    vtkNew<vtkFloatArray> mono;
    mono->SetName("Mono");
    if (!sonicvolume::adapter::AllocateTuples(mono, static_cast<vtkIdType>(length)))
    {
      throw std::bad_alloc();
    }
    for (std::size_t n = 0; n < length; ++n)
    {
      mono->SetValue(static_cast<vtkIdType>(n), clamp(0.5 * (double(left[n]) + right[n]) * limit));
    }
    audio->AddColumn(mono);
  }
  else
  {
    vtkNew<vtkFloatArray> l, r;
    l->SetName("Left");
    r->SetName("Right");
    if (!sonicvolume::adapter::AllocateTuples(l, static_cast<vtkIdType>(length)) ||
      !sonicvolume::adapter::AllocateTuples(r, static_cast<vtkIdType>(length)))
    {
      throw std::bad_alloc();
    }
    for (std::size_t n = 0; n < length; ++n)
    {
      l->SetValue(static_cast<vtkIdType>(n), clamp(left[n] * limit));
      r->SetValue(static_cast<vtkIdType>(n), clamp(right[n] * limit));
    }
    audio->AddColumn(l);
    audio->AddColumn(r);
  }
  vtkNew<vtkDoubleArray> rate;
  rate->SetName("SampleRate");
  rate->InsertNextValue(this->SampleRate);
  audio->GetFieldData()->AddArray(rate);

  // Comparisons: what sounds (cents, beats) and each ray's own areas (onsets, notes).
  sonicvolume::ProbeSummary soundSummary, ownSummary;
  const std::vector<sonicvolume::ModePairing> soundPairs = sonicvolume::CompareModes(soundA, soundB, soundSummary, this->Timing == COMMON);
  const std::vector<sonicvolume::ModePairing> ownPairs = sonicvolume::CompareModes(ownA, ownB, ownSummary);
  sonicvolume::ProbeSummary summary = soundSummary;
  summary.maxAbsOnsetShift = ownSummary.maxAbsOnsetShift;
  summary.sameKeys = ownSummary.sameKeys;
  summary.unpairedA = ownSummary.unpairedA;
  summary.unpairedB = ownSummary.unpairedB;
  if (!ownSummary.sameKeys)
  {
    summary.paired = ownSummary.paired;
  }
  this->Summary = sonicvolume::SummaryText(summary);
  this->MaximumCents = summary.maxAbsCents;
  this->RmsCents = summary.rmsCents;

  // Output 2: per mode pair.
  {
    std::vector<double> shiftOfA(ownA.size(), NaN);
    for (const sonicvolume::ModePairing& p : ownPairs)
    {
      if (p.a >= 0 && p.b >= 0)
      {
        shiftOfA[p.a] = p.onsetShift;
      }
    }
    auto pair = IntColumn("Pair");
    auto onsetA = DoubleColumn("OnsetA"), onsetB = DoubleColumn("OnsetB");
    auto durA = DoubleColumn("DurationA"), durB = DoubleColumn("DurationB");
    auto keyA = IntColumn("KeyA"), keyB = IntColumn("KeyB");
    auto fA = DoubleColumn("FrequencyA"), fB = DoubleColumn("FrequencyB");
    auto cents = DoubleColumn("Cents"), beat = DoubleColumn("BeatFrequency"), shift = DoubleColumn("OnsetShift");
    int index = 0;
    for (const sonicvolume::ModePairing& p : soundPairs)
    {
      const sonicvolume::Mode* ma = p.a >= 0 ? &soundA[p.a] : nullptr;
      const sonicvolume::Mode* mb = p.b >= 0 ? &soundB[p.b] : nullptr;
      pair->InsertNextValue(index++);
      onsetA->InsertNextValue(ma ? ma->onset : NaN);
      onsetB->InsertNextValue(mb ? mb->onset : NaN);
      durA->InsertNextValue(ma ? ma->duration : NaN);
      durB->InsertNextValue(mb ? mb->duration : NaN);
      keyA->InsertNextValue(ma ? ma->key : sonicvolume::SilentKey);
      keyB->InsertNextValue(mb ? mb->key : sonicvolume::SilentKey);
      fA->InsertNextValue(ma ? ma->frequency : 0.0);
      fB->InsertNextValue(mb ? mb->frequency : 0.0);
      cents->InsertNextValue(p.cents);
      beat->InsertNextValue(p.beat);
      // With common timing A's sounding modes are A's own; with own timing likewise.
      shift->InsertNextValue(p.a >= 0 && p.a < static_cast<int>(shiftOfA.size()) ? shiftOfA[p.a] : NaN);
    }
    for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ pair, onsetA, onsetB, durA,
           durB, keyA, keyB, fA, fB, cents, beat, shift })
    {
      perMode->AddColumn(a);
    }
    vtkFieldData* fd = perMode->GetFieldData();
    vtkNew<vtkStringArray> text;
    text->SetName("SymmetrySummary");
    text->InsertNextValue(this->Summary);
    fd->AddArray(text);
    const std::pair<const char*, double> values[] = { { "MaximumCents", summary.maxAbsCents },
      { "RmsCents", summary.rmsCents }, { "MaximumBeat", summary.maxBeat },
      { "MaximumOnsetShift", summary.maxAbsOnsetShift } };
    for (const auto& v : values)
    {
      vtkNew<vtkDoubleArray> a;
      a->SetName(v.first);
      a->InsertNextValue(v.second);
      fd->AddArray(a);
    }
    vtkNew<vtkIntArray> same;
    same->SetName("SameNotes");
    same->InsertNextValue(summary.sameKeys ? 1 : 0);
    fd->AddArray(same);
    sonicvolume::adapter::RecordMapping(mapping, array->GetName(), component, fd);
    audio->GetFieldData()->AddArray(text);
  }

  // Output 1: per time.
  {
    const int rows = std::max(1, this->Resolution);
    const double total = static_cast<double>(length) / this->SampleRate;
    auto t = DoubleColumn("Time"), fA = DoubleColumn("FrequencyA"), fB = DoubleColumn("FrequencyB"),
         cents = DoubleColumn("Cents"), beat = DoubleColumn("BeatFrequency");
    auto kA = IntColumn("KeyA"), kB = IntColumn("KeyB"), both = IntColumn("BothSounding");
    for (int r = 0; r < rows; ++r)
    {
      const double tr = (r + 0.5) / rows * total;
      const int ia = ModeAt(soundA, tr), ib = ModeAt(soundB, tr);
      const double fa = ia >= 0 && soundA[ia].key != sonicvolume::SilentKey ? soundA[ia].frequency : 0.0;
      const double fb = ib >= 0 && soundB[ib].key != sonicvolume::SilentKey ? soundB[ib].frequency : 0.0;
      const bool sounding = fa > 0.0 && fb > 0.0;
      t->InsertNextValue(tr);
      fA->InsertNextValue(fa);
      fB->InsertNextValue(fb);
      cents->InsertNextValue(sounding ? 1200.0 * std::log2(fb / fa) : 0.0);
      beat->InsertNextValue(sounding ? std::fabs(fa - fb) : 0.0);
      kA->InsertNextValue(ia >= 0 ? soundA[ia].key : sonicvolume::SilentKey);
      kB->InsertNextValue(ib >= 0 ? soundB[ib].key : sonicvolume::SilentKey);
      both->InsertNextValue(sounding ? 1 : 0);
    }
    for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ t, fA, fB, cents, beat, kA, kB, both })
    {
      perTime->AddColumn(a);
    }
    perTime->GetFieldData()->PassData(perMode->GetFieldData());
  }

  // Output 3: the rays.
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    const vtkIdType ra[2] = { points->InsertNextPoint(a1), points->InsertNextPoint(a2) };
    const vtkIdType rb[2] = { points->InsertNextPoint(b1), points->InsertNextPoint(b2) };
    lines->InsertNextCell(2, ra);
    lines->InsertNextCell(2, rb);
    raysOut->SetPoints(points);
    raysOut->SetLines(lines);
    auto member = IntColumn("Member");
    member->InsertNextValue(0);
    member->InsertNextValue(1);
    raysOut->GetCellData()->AddArray(member);
    raysOut->GetCellData()->SetActiveScalars("Member");
  }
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
  os << indent << "ContinuousPitch: " << this->ContinuousPitch << "\n";
  os << indent << "Summary: " << this->Summary << "\n";
}
