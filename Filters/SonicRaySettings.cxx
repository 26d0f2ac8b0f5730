#include "SonicRaySettings.h"

#include "SofaHrtf.h"
#include "SonicFieldAccess.h"
#include "SonicScanParallel.h"
#include "SonicTimbreFields.h"
#include "Timbre.h"
#include "vtkRaySonification.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkMIDIMapping.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace sonicvolume
{
namespace adapter
{

bool CheckSettings(vtkRaySonification* self)
{
  const std::string timbre = TimbreError(self->GetTimbre());
  if (!timbre.empty())
  {
    vtkErrorWithObjectMacro(self, "Ray Sonification: " << timbre << ".");
    return false;
  }
  const int voices = self->GetNumberOfVoices();
  if (voices < 1 || voices > 4)
  {
    vtkErrorWithObjectMacro(self, "Ray Sonification: NumberOfVoices must be in 1..4 (the field "
                                  "and up to three more voices), got " << voices << ".");
    return false;
  }
  return true;
}

void WarnAboutStepWithoutFiniteValue(vtkRaySonification* self, vtkDataObject* input,
  const std::string& name, vtkDataArray* values, int component,
  vtkMultiProcessController* controller, const double range[2])
{
  double own[2] = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  if (values)
  {
    FiniteRange(values, component, own); // VTK caches it: one pass per new array
  }
  ReduceIntervals(controller, own, 1);
  if (own[0] <= own[1])
  {
    return;
  }
  vtkInformation* info = input->GetInformation();
  const bool timed = info && info->Has(vtkDataObject::DATA_TIME_STEP());
  const int policy = self->GetMapping()->GetOutsideRange();
  const char* sound = policy == vtkMIDIMapping::SILENT
    ? "silence (OutsideRange Silent)"
    : "the tonic held for the whole scan (OutsideRange Tonic or Clamp: NaN is the tonic); set "
      "OutsideRange to Silent to hear nothing at such steps";
  std::ostringstream when;
  if (timed)
  {
    when << " at time " << info->Get(vtkDataObject::DATA_TIME_STEP());
  }
  vtkWarningWithObjectMacro(self, "Ray Sonification: '" << name << "' has no finite value"
      << when.str() << " (Range Over All Time Steps maps it over the other steps' range ["
      << range[0] << ", " << range[1] << "]); the ray sounds " << sound << ".");
}

// The audio settings of the filter as the core's parameters. False with a message.
bool ReadSoundSettings(vtkRaySonification* self, sonicvolume::TimeMapping& time,
  sonicvolume::AmplitudeModel& amplitude, sonicvolume::SynthParameters& synth)
{
  time.mode = self->GetTimeMode() == vtkRaySonification::SCAN_SPEED
    ? sonicvolume::TimeMapping::ScanSpeed
    : sonicvolume::TimeMapping::TotalDuration;
  time.speed = self->GetScanSpeed();
  time.totalDuration = self->GetTotalDuration();
  const bool compositing = self->GetAmplitudeMode() == vtkRaySonification::COMPOSITING;
  amplitude.mode = compositing ? sonicvolume::AmplitudeModel::Compositing
                               : sonicvolume::AmplitudeModel::Absorption;
  amplitude.initialAmplitude = self->GetInitialAmplitude();
  amplitude.absorption = self->GetAbsorption();
  amplitude.origin = self->GetAbsorptionOrigin() == vtkRaySonification::RAY_START
    ? sonicvolume::AmplitudeModel::RayStart
    : sonicvolume::AmplitudeModel::DataEntry;
  if (compositing)
  {
    vtkPiecewiseFunction* opacity = self->GetScalarOpacityFunction();
    if (!opacity || opacity->GetSize() == 0)
    {
      vtkErrorWithObjectMacro(
        self, "Ray Sonification: Compositing needs a ScalarOpacityFunction with points.");
      return false;
    }
    for (int i = 0; i < opacity->GetSize(); ++i)
    {
      double node[4];
      opacity->GetNodeValue(i, node);
      amplitude.opacity.x.push_back(node[0]);
      amplitude.opacity.alpha.push_back(node[1]);
    }
    amplitude.opacity.unitDistance = self->GetOpacityUnitDistance();
  }
  const int envelope = self->GetEnvelope();
  synth.sampleRate = self->GetSampleRate();
  synth.timbre = sonicvolume::MakeTimbre(self->GetTimbre());
  synth.envelope = envelope == vtkRaySonification::PAPER
    ? sonicvolume::SynthParameters::Paper
    : (envelope == vtkRaySonification::EXPONENTIAL_IN_TIME
          ? sonicvolume::SynthParameters::ExponentialInTime
          : sonicvolume::SynthParameters::NonOverlapping);
  synth.decayLevel = self->GetDecayLevel();
  synth.attack = self->GetAttack();
  synth.release = self->GetRelease();
  synth.normalization = self->GetNormalization() == vtkRaySonification::PEAK
    ? sonicvolume::SynthParameters::Peak
    : sonicvolume::SynthParameters::Limit;
  synth.peakLevel = self->GetPeakLevel();
  if (!(self->GetMaximumDuration() > 0.0) || !(self->GetSampleRate() > 0.0))
  {
    vtkErrorWithObjectMacro(
      self, "Ray Sonification: SampleRate and MaximumDuration must be positive.");
    return false;
  }
  synth.maxSamples =
    static_cast<std::int64_t>(std::ceil(self->GetMaximumDuration() * self->GetSampleRate()));
  return true;
}

// The spatial settings of the filter; HRTF opens the filter's SOFA file. False with a message.
bool ReadSpatialSettings(vtkRaySonification* self, const double bounds[6],
  sonicvolume::ScanSpatialSettings& settings, std::string& error)
{
  const bool hrtf = self->GetSpatialization() == vtkRaySonification::HRTF;
  settings.mode = hrtf ? sonicvolume::SpatialMode::Hrtf : sonicvolume::SpatialMode::StereoPan;
  settings.automaticListener = self->GetListenerMode() == vtkRaySonification::AUTOMATIC;
  std::copy(bounds, bounds + 6, settings.bounds);
  self->GetListenerPosition(settings.listener.position);
  self->GetListenerForward(settings.listener.forward);
  self->GetListenerUp(settings.listener.up);
  settings.referenceDistance = self->GetReferenceDistance();
  if (hrtf)
  {
    const char* file = self->GetHRTFFile();
    settings.hrtf = sonicvolume::OpenSofaHrtf(file ? file : "", self->GetSampleRate(), error);
    if (!settings.hrtf)
    {
      error += " (choose another HRTF File, or Spatialization Stereo Pan or Mono)";
      return false;
    }
  }
  return true;
}

namespace
{
// Below this level (dB of InitialAmplitude) a mode is under a 16-bit sample's resolution
// (-90.3 dBFS): inaudible, and 0 in a PCM export.
constexpr double InaudibleDecibels = -90.0;

// A ray start far from the data with AbsorptionOrigin Ray Start (m = 0.05 and Point1 a
// million units away) gives exp(-m D) = 0 for every mode: silence without a word, unlike a
// ray that misses. Say what did it and what to change.
void WarnAboutAbsorption(vtkRaySonification* self, const sonicvolume::RayScan& scan,
  const sonicvolume::AmplitudeModel& amplitude)
{
  sonicvolume::AbsorptionLoss loss;
  if (scan.Rays().empty() || !scan.Rays()[0].hit || scan.Modes().empty() ||
    !(amplitude.absorption > 0.0) ||
    !sonicvolume::LeastAbsorption(scan.Modes()[0], scan.Rays()[0].entry, amplitude, loss))
  {
    return;
  }
  const bool peak = self->GetNormalization() == vtkRaySonification::PEAK;
  if (peak ? !loss.flushed : !(loss.decibels < InaudibleDecibels))
  {
    return; // audible (Peak scales a quiet buffer up to PeakLevel)
  }
  const bool fromStart = amplitude.origin == sonicvolume::AmplitudeModel::RayStart;
  vtkWarningWithObjectMacro(self, "Ray Sonification: absorption over D = "
      << loss.distance << " at m = " << amplitude.absorption
      << (fromStart ? " (AbsorptionOrigin Ray Start: D from Point1 to the first note)"
                    : " (AbsorptionOrigin Data Entry: D from where the ray enters the data)")
      << " leaves every amplitude "
      << (loss.flushed ? "below 1e-30, flushed to 0" : "below -90 dB of InitialAmplitude")
      << " (exp(-m D) is " << loss.decibels << " dB); the audio is silent. Lower Absorption "
      << "(m D = 10 is -87 dB)"
      << (fromStart ? ", move Point1 next to the data, or set AbsorptionOrigin to Data Entry."
                    : "."));
}
} // namespace

// Modes at or above the Nyquist frequency would alias to a wrong pitch: the synthesiser leaves
// them out. Say so, instead of silent audio without a word; and say when ray 0 is silent.
void WarnAboutSound(vtkRaySonification* self, const sonicvolume::RayScan& scan,
  const sonicvolume::Timbre& timbre, const sonicvolume::AmplitudeModel& amplitude)
{
  const std::string nyquist = scan.NyquistWarning(self->GetSampleRate(), timbre);
  if (!nyquist.empty())
  {
    vtkWarningWithObjectMacro(self, "Ray Sonification: " << nyquist
                                    << ". Lower A4Frequency or the keys, or raise SampleRate.");
  }
  if (!scan.Rays()[0].hit)
  {
    const double* p1 = self->GetPoint1();
    const double* p2 = self->GetPoint2();
    vtkWarningWithObjectMacro(self, "Ray Sonification: the ray from ("
        << p1[0] << ", " << p1[1] << ", " << p1[2] << ") to (" << p2[0] << ", " << p2[1] << ", "
        << p2[2] << ") misses the data; the audio is silent.");
  }
  WarnAboutAbsorption(self, scan, amplitude);
}

} // namespace adapter
} // namespace sonicvolume
