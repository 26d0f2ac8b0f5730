// VTK-level tests of vtkTemporalSonification: a synthetic temporal source (below) that is
// constant for steps 0-4 and changes by a known amount at step 5 (alarm, closed-form cents),
// agreement with vtkRaySonification run on each step alone (modes and audio samples), the
// sweep not re-running for a new animation time, and the bad inputs.
#include "vtkMIDIMapping.h"
#include "vtkRaySonification.h"
#include "vtkTemporalSonification.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageAlgorithm.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "SonicMessageLog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace
{
// A 1D-ish image source with time steps 0, 0.5, 1, ... whose point array "f" is
// Value(x, step) for the requested step; counts its executions.
class TemporalField : public vtkImageAlgorithm
{
public:
  static TemporalField* New();
  vtkTypeMacro(TemporalField, vtkImageAlgorithm);
  int Steps = 8;
  bool Temporal = true;
  std::function<double(double x, int step)> Value = [](double, int) { return 0.0; };
  int Executions = 0;
  static double TimeOf(int step) { return 0.5 * step; }

protected:
  TemporalField() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const int extent[6] = { 0, 40, 0, 2, 0, 2 };
    const double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { 0.25, 1.0, 1.0 };
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    info->Set(vtkDataObject::ORIGIN(), origin, 3);
    info->Set(vtkDataObject::SPACING(), spacing, 3);
    vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_DOUBLE, 1);
    if (this->Temporal)
    {
      std::vector<double> times;
      for (int s = 0; s < this->Steps; ++s)
      {
        times.push_back(TimeOf(s));
      }
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), this->Steps);
      const double range[2] = { times.front(), times.back() };
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    }
    return 1;
  }
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override
  {
    ++this->Executions;
    vtkImageData* image = this->AllocateOutputData(output, outInfo);
    int step = 0;
    if (this->Temporal && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      step = static_cast<int>(std::lround(t / 0.5));
      image->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), TimeOf(step));
    }
    vtkDataArray* values = image->GetPointData()->GetScalars();
    values->SetName("f");
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    {
      double x[3];
      image->GetPoint(p, x);
      values->SetTuple1(p, this->Value(x[0], step));
    }
  }
};
vtkStandardNewMacro(TemporalField);

struct Temporal
{
  vtkNew<TemporalField> Source;
  vtkNew<vtkTemporalSonification> Filter;
  vtkNew<SonicMessageLog> Log;
  Temporal()
  {
    this->Log->Watch(this->Filter);
    this->Filter->SetInputConnection(this->Source->GetOutputPort());
    this->Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
    this->Filter->SetPoint1(0.0, 1.0, 1.0);
    this->Filter->SetPoint2(10.0, 1.0, 1.0);
    this->Filter->SetTotalDuration(8.0); // 1 s per step of 8: 0.2 s marker, 0.8 s scan
  }
  vtkTable* Audio() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(0)); }
  vtkTable* Steps() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(1)); }
  double Number(const char* column, vtkIdType row)
  {
    vtkAbstractArray* a = this->Steps()->GetColumnByName(column);
    EXPECT_NE(a, nullptr) << column;
    return a ? a->GetVariantValue(row).ToDouble() : NAN;
  }
};

// Continuous pitch, C major over two octaves, custom range [0, 4]: key(v) = 60 + 23 v / 4
// (TestContinuousPitch), so a uniform value change dv is 100 * 23 dv / 4 cents.
void ContinuousMapping(vtkMIDIMapping* m)
{
  m->SetContinuousPitch(true);
  m->SetUseCustomRange(true);
  m->SetCustomRange(0.0, 4.0);
}
} // namespace

TEST(TemporalSonification, AlarmAtTheStepThatChangesWithTheClosedFormCents)
{
  Temporal t;
  const double v = 1.3, dv = 0.4; // 230 cents, and the key moves up a degree
  t.Source->Value = [=](double, int step) { return step >= 5 ? v + dv : v; };
  ContinuousMapping(t.Filter->GetMapping());
  t.Filter->Update();
  ASSERT_TRUE(t.Log->Errors.empty()) << t.Log->All();
  ASSERT_EQ(t.Steps()->GetNumberOfRows(), 8);
  const double expected = 100.0 * 23.0 * dv / 4.0;
  for (vtkIdType s = 0; s < 8; ++s)
  {
    EXPECT_EQ(t.Number("Step", s), s);
    EXPECT_EQ(t.Number("Time", s), TemporalField::TimeOf(s));
    EXPECT_DOUBLE_EQ(t.Number("SequenceOnset", s), s * 1.0);
    EXPECT_EQ(t.Number("NumberOfModes", s), 1);
    // No alarm before 5, one at 5 (a change of 230 cents > 50, and one changed key), none after.
    EXPECT_EQ(t.Number("Alarm", s), s == 5 ? 1 : 0) << "step " << s;
    // 0.1 cent: the product's requirement (the computation is exact to ~1e-12 cents).
    EXPECT_NEAR(t.Number("MaxCentsFromPrevious", s), s == 5 ? expected : 0.0, 0.1);
    EXPECT_NEAR(t.Number("MaxCentsFromReference", s), s >= 5 ? expected : 0.0, 0.1);
    EXPECT_EQ(t.Number("AddedFromPrevious", s) + t.Number("RemovedFromPrevious", s), 0);
    EXPECT_EQ(t.Number("MaxOnsetShiftFromPrevious", s), 0.0);
  }
  // The sequence: step 5's slot starts with the earcon (four loud tones), the others with the
  // soft tick: over the 0.2 s markers, more than 10 times the energy (0.5 against 0.15 in
  // amplitude, 160 ms of tones against 20 ms: about 90 times before the envelopes).
  vtkFloatArray* mono = vtkFloatArray::SafeDownCast(t.Audio()->GetColumnByName("Mono"));
  ASSERT_NE(mono, nullptr);
  const auto markerEnergy = [mono](int step) {
    double e = 0.0;
    for (vtkIdType k = 48000 * step; k < 48000 * step + 9600; ++k)
    {
      e += double(mono->GetValue(k)) * mono->GetValue(k);
    }
    return e;
  };
  EXPECT_GT(markerEnergy(4), 0.0);
  EXPECT_GT(markerEnergy(5), 10.0 * markerEnergy(4));
  EXPECT_NEAR(markerEnergy(6), markerEnergy(4), 1e-9 * markerEnergy(4));
  char five[32];
  std::snprintf(five, sizeof(five), "%.17g", TemporalField::TimeOf(5));
  EXPECT_EQ(std::string(t.Filter->GetAlarmTimesText()), five);
  // Against the reference step (0) the later steps stay changed: alarms at 5, 6 and 7.
  t.Filter->SetAlarmAgainst(vtkTemporalSonification::REFERENCE_STEP);
  t.Filter->Update();
  for (vtkIdType s = 0; s < 8; ++s)
  {
    EXPECT_EQ(t.Number("Alarm", s), s >= 5 ? 1 : 0) << "step " << s;
  }
  // A threshold above the change and the mode count off: no alarm at all.
  t.Filter->SetAlarmThresholdCents(expected + 1.0);
  t.Filter->SetAlarmChangedModes(0);
  t.Filter->Update();
  for (vtkIdType s = 0; s < 8; ++s)
  {
    EXPECT_EQ(t.Number("Alarm", s), 0) << "step " << s;
  }
  EXPECT_STREQ(t.Filter->GetAlarmTimesText(), "");
}

namespace
{
// Runs `t` on `input` (the source, or a filter after it) with `method`, then Ray Sonification
// on each step of the same input alone, and compares the notes and each slot's audio.
void ExpectAgreementWithRaySonification(Temporal& t, vtkAlgorithmOutput* input, int method)
{
  // A field with several notes that drift over time: the boundaries and pitches move.
  t.Source->Value = [](double x, int step) { return std::sin(0.6 * x + 0.35 * step) + 0.05 * x; };
  t.Filter->SetInputConnection(input);
  t.Filter->SetMarchMethod(method);
  t.Filter->SetStepSize(0.05);
  t.Filter->Update();
  ASSERT_TRUE(t.Log->Errors.empty()) << t.Log->All();
  vtkFloatArray* sequence = vtkFloatArray::SafeDownCast(t.Audio()->GetColumnByName("Mono"));
  ASSERT_NE(sequence, nullptr);
  EXPECT_EQ(t.Audio()->GetFieldData()->GetArray("SampleRate")->GetTuple1(0), 48000.0);
  EXPECT_EQ(sequence->GetNumberOfTuples(), 8 * 48000);

  vtkNew<vtkRaySonification> ray;
  ray->SetInputConnection(input);
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 1.0, 1.0);
  ray->SetPoint2(10.0, 1.0, 1.0);
  ray->SetMarchMethod(method);
  ray->SetStepSize(0.05);
  ray->SetTotalDuration(0.8); // the scan's share of each 1 s slot
  int alarms = 0;
  for (int s = 0; s < 8; ++s)
  {
    ray->UpdateTimeStep(TemporalField::TimeOf(s));
    vtkTable* modes = vtkTable::SafeDownCast(ray->GetOutputDataObject(2));
    vtkStringArray* notes = vtkStringArray::SafeDownCast(modes->GetColumnByName("Note"));
    vtkIntArray* keys = vtkIntArray::SafeDownCast(modes->GetColumnByName("MIDIKey"));
    std::string expected;
    int sounding = 0;
    for (vtkIdType m = 0; m < modes->GetNumberOfRows(); ++m)
    {
      if (keys->GetValue(m) >= 0)
      {
        expected += (expected.empty() ? "" : " ") + notes->GetValue(m);
        ++sounding;
      }
    }
    EXPECT_EQ(t.Steps()->GetColumnByName("Notes")->GetVariantValue(s).ToString(), expected);
    EXPECT_EQ(t.Number("NumberOfModes", s), sounding);
    EXPECT_GT(sounding, 2) << "the field should give several notes";
    alarms += static_cast<int>(t.Number("Alarm", s));
    // The slot's scan against Ray Sonification's audio, sample for sample. Tolerance 0: both run
    // the same core march, modes and synthesis on the same values (the scan starts at sample
    // 48000 s + 9600, after the 0.2 s marker).
    vtkFloatArray* mono = vtkFloatArray::SafeDownCast(
      vtkTable::SafeDownCast(ray->GetOutputDataObject(0))->GetColumnByName("Mono"));
    ASSERT_NE(mono, nullptr);
    const vtkIdType start = 48000 * s + 9600;
    const vtkIdType n = std::min<vtkIdType>(mono->GetNumberOfTuples(), 48000 * (s + 1) - start);
    EXPECT_GE(n, 38400 - 1);
    double worst = 0.0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      worst = std::max(worst, std::abs(double(sequence->GetValue(start + k)) - mono->GetValue(k)));
    }
    EXPECT_EQ(worst, 0.0) << "step " << s;
  }
  EXPECT_GT(alarms, 0) << "the drifting notes should raise alarms";
}
} // namespace

TEST(TemporalSonification, EachStepAgreesWithRaySonificationAlone)
{
  Temporal t;
  ExpectAgreementWithRaySonification(t, t.Source->GetOutputPort(), vtkTemporalSonification::EXACT);
}

TEST(TemporalSonification, EachStepAgreesWithRaySonificationOnUnstructuredData)
{
  // Tetrahedra: the fixed-step march through the dataset's own cells, at every step.
  Temporal t;
  vtkNew<vtkDataSetTriangleFilter> tetrahedra;
  tetrahedra->SetInputConnection(t.Source->GetOutputPort());
  ExpectAgreementWithRaySonification(
    t, tetrahedra->GetOutputPort(), vtkTemporalSonification::FIXED_STEP);
}

TEST(TemporalSonification, AnimationTimeDoesNotRerunTheSweep)
{
  Temporal t;
  t.Source->Value = [](double x, int step) { return x + step; };
  t.Filter->Update();
  ASSERT_EQ(t.Filter->GetNumberOfSweeps(), 1);
  const int executions = t.Source->Executions;
  EXPECT_EQ(executions, 8); // one per step
  vtkInformation* outInfo = t.Filter->GetOutputInformation(0);
  EXPECT_FALSE(outInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  // A downstream request at other times, as ParaView's animation makes.
  for (const double time : { 1.0, 2.5, 0.0 })
  {
    t.Filter->UpdateTimeStep(time);
    EXPECT_EQ(t.Steps()->GetNumberOfRows(), 8);
  }
  EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 1);
  EXPECT_EQ(t.Source->Executions, executions);
  // A sound setting re-sounds the cached steps; a change of the ray is a new sweep.
  t.Filter->SetMarkerDuration(0.1);
  t.Filter->Update();
  EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 1);
  EXPECT_EQ(t.Source->Executions, executions);
  t.Filter->SetPoint2(9.0, 1.0, 1.0);
  t.Filter->Update();
  EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 2);
  EXPECT_EQ(t.Source->Executions, executions + 8);
}

TEST(TemporalSonification, AbortStopsTheSweepAndTheNextUpdateStartsAgain)
{
  Temporal t;
  t.Source->Value = [](double x, int step) { return x + step; };
  // Abort once the sweep reaches step 3 (progress 3/8).
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(t.Filter.Get());
  abort->SetCallback([](vtkObject*, unsigned long, void* filter, void* progress) {
    if (*static_cast<double*>(progress) >= 3.0 / 8.0)
    {
      static_cast<vtkTemporalSonification*>(filter)->SetAbortExecute(1);
    }
  });
  const unsigned long tag = t.Filter->AddObserver(vtkCommand::ProgressEvent, abort);
  t.Filter->Update();
  EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 0);
  EXPECT_EQ(t.Source->Executions, 4); // steps 0..3 were read, nothing after
  EXPECT_EQ(t.Steps()->GetNumberOfRows(), 0);
  // Without the abort (VTK leaves resetting the flag to the caller) the next update sweeps
  // every step from step 0.
  t.Filter->RemoveObserver(tag);
  t.Filter->SetAbortExecute(0);
  t.Filter->Modified();
  t.Filter->Update();
  EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 1);
  EXPECT_EQ(t.Steps()->GetNumberOfRows(), 8);
  EXPECT_EQ(t.Number("Time", 0), 0.0);
}

TEST(TemporalSonification, BadInputsGiveClearMessages)
{
  {
    // No time steps: scanned once, with a warning.
    Temporal t;
    t.Source->Temporal = false;
    t.Source->Value = [](double x, int) { return x; };
    t.Filter->Update();
    EXPECT_TRUE(t.Log->HasWarning("no time steps")) << t.Log->All();
    EXPECT_EQ(t.Steps()->GetNumberOfRows(), 1);
  }
  {
    // A ray that misses the data: one warning naming the steps.
    Temporal t;
    t.Source->Value = [](double x, int) { return x; };
    t.Filter->SetPoint1(0.0, 50.0, 1.0);
    t.Filter->SetPoint2(10.0, 50.0, 1.0);
    t.Filter->Update();
    EXPECT_TRUE(t.Log->HasWarning("misses the data at step(s) 0 1 2 3 4 5 6 7;"))
      << t.Log->All();
    EXPECT_EQ(t.Log->Warnings.size(), 1u) << t.Log->All();
  }
  {
    // Unstructured input with the Exact method: marched exactly through its cells, no
    // warning; a reference step beyond the last one is the last one, with a warning.
    Temporal t;
    t.Source->Value = [](double x, int) { return x; };
    vtkNew<vtkDataSetTriangleFilter> tetrahedra;
    tetrahedra->SetInputConnection(t.Source->GetOutputPort());
    t.Filter->SetInputConnection(tetrahedra->GetOutputPort());
    t.Filter->SetReferenceStep(20);
    t.Filter->Update();
    EXPECT_TRUE(t.Log->HasWarning("ReferenceStep 20 is not a step of the input (0..7); using 7"))
      << t.Log->All();
    EXPECT_EQ(t.Log->Warnings.size(), 1u) << t.Log->All();
    EXPECT_EQ(t.Steps()->GetNumberOfRows(), 8);
  }
  {
    // NaN on the ray and a constant field.
    Temporal t;
    t.Source->Value = [](double x, int step) {
      return step == 2 && x > 4.0 && x < 5.0 ? std::nan("") : (step == 3 ? 1.0 : x);
    };
    t.Filter->Update();
    EXPECT_TRUE(t.Log->HasWarning("step(s) 2: the ray crosses NaN")) << t.Log->All();
    EXPECT_TRUE(t.Log->HasWarning("step(s) 3: 'f' is constant")) << t.Log->All();
    EXPECT_TRUE(t.Log->Errors.empty()) << t.Log->All();
  }
  {
    // Slots shorter than the marker, a bad sample rate, no array.
    Temporal t;
    t.Source->Value = [](double x, int) { return x; };
    t.Filter->SetTotalDuration(1.0); // 8 steps: 0.125 s each < 0.2 s marker
    t.Filter->Update();
    EXPECT_TRUE(t.Log->HasError("MarkerDuration")) << t.Log->All();
    t.Filter->SetTotalDuration(8.0);
    t.Filter->SetSampleRate(0.0);
    t.Filter->Update();
    EXPECT_TRUE(t.Log->HasError("SampleRate must be positive")) << t.Log->All();
    t.Filter->SetSampleRate(48000.0);
    t.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nope");
    t.Filter->Update();
    EXPECT_TRUE(t.Log->HasError("no scalar array")) << t.Log->All();
  }
}

// Issue 27: values past the XML's domains (a state file, a script) are errors naming the
// property, the value and what is allowed, not clamped into a "valid" but unasked-for meaning:
// Timbre 50 played Bell, AlarmThresholdCents NaN (with AlarmChangedModes 0) meant "no alarm",
// AlarmChangedModes -5 meant "off". Each is checked alone on a good field, before the sweep
// goes past the first step; the documented "off" values (negative cents, 0 modes) still work.
TEST(TemporalSonification, OutOfDomainSettingsAreErrors)
{
  const auto expectRefused = [](const std::function<void(vtkTemporalSonification*)>& set,
                               const std::string& message) {
    Temporal t;
    t.Source->Value = [](double x, int) { return x; };
    set(t.Filter);
    t.Filter->Update();
    EXPECT_TRUE(t.Log->HasError(message)) << t.Log->All();
    // The executive reads step 0 before RequestData runs; the sweep stops there.
    EXPECT_EQ(t.Source->Executions, 1) << "refused before the sweep: " << message;
    EXPECT_EQ(t.Steps()->GetNumberOfRows(), 0) << message;
  };
  expectRefused([](vtkTemporalSonification* f) { f->SetTimbre(50); },
    "Timbre must be in 0..3 (0 Sine, 1 Harmonic (organ), 2 Bar (glockenspiel), 3 Bell), got 50");
  expectRefused(
    [](vtkTemporalSonification* f) {
      f->SetAlarmChangedModes(0);
      f->SetAlarmThresholdCents(std::nan(""));
    },
    "AlarmThresholdCents must be a finite number of cents (negative turns the rule off), got nan");
  expectRefused([](vtkTemporalSonification* f) { f->SetAlarmChangedModes(-5); },
    "AlarmChangedModes must be 0 (off) or a positive number of modes, got -5");

  // The documented off values still work, silently.
  Temporal t;
  t.Source->Value = [](double x, int step) { return x + 3.0 * step; };
  t.Filter->SetAlarmThresholdCents(-1.0);
  t.Filter->SetAlarmChangedModes(0);
  t.Filter->SetTimbre(vtkTemporalSonification::BELL);
  t.Filter->Update();
  EXPECT_TRUE(t.Log->Errors.empty()) << t.Log->All();
  ASSERT_EQ(t.Steps()->GetNumberOfRows(), 8);
  for (vtkIdType r = 0; r < 8; ++r)
  {
    EXPECT_EQ(t.Number("Alarm", r), 0.0) << "both rules off: no alarm at step " << r;
  }
}

namespace
{
// The drifting field of ExpectAgreementWithRaySonification: several notes per step and alarms,
// so the sequence holds scans, ticks and earcons.
void DriftingField(Temporal& t)
{
  t.Source->Value = [](double x, int step) { return std::sin(0.6 * x + 0.35 * step) + 0.05 * x; };
}

vtkFloatArray* Mono(vtkTable* audio)
{
  return vtkFloatArray::SafeDownCast(audio->GetColumnByName("Mono"));
}
} // namespace

namespace
{
std::string FieldText(vtkTable* table, const char* name)
{
  vtkAbstractArray* a = table->GetFieldData()->GetAbstractArray(name);
  return a ? a->GetVariantValue(0).ToString() : "(none)";
}
} // namespace

// Issue 16: the Timbre sounds in every step, not in the markers. With Bell, each slot's scan
// is Ray Sonification's Bell audio of that step alone, sample for sample (tolerance 0: the same
// core modes and synthesis; Ray Sonification's Bell partials are checked by FFT in
// Python.Timbre and Filters.Timbre*, Temporal Sonification's own in Python.Timbre too), and each
// slot's marker (tick or earcon, the first 0.2 s) is the Sine sequence's, sample for sample:
// the cues stay sine, distinct from the field's notes. The audio records Timbre and GMProgram.
// A Timbre change re-sounds the cached steps: no step is read again.
TEST(TemporalSonification, TimbreSoundsInEveryStepAndTheMarkersStaySine)
{
  Temporal sine;
  DriftingField(sine);
  sine.Filter->Update();
  ASSERT_TRUE(sine.Log->Errors.empty()) << sine.Log->All();
  EXPECT_EQ(FieldText(sine.Audio(), "Timbre"), "Sine");
  EXPECT_EQ(FieldText(sine.Audio(), "GMProgram"), "0");
  vtkFloatArray* sineMono = Mono(sine.Audio());
  ASSERT_NE(sineMono, nullptr);

  Temporal bell;
  DriftingField(bell);
  EXPECT_EQ(bell.Filter->GetTimbre(), vtkTemporalSonification::SINE);
  bell.Filter->Update();
  const int executions = bell.Source->Executions;
  bell.Filter->SetTimbre(vtkTemporalSonification::BELL);
  bell.Filter->Update();
  ASSERT_TRUE(bell.Log->Errors.empty()) << bell.Log->All();
  EXPECT_EQ(bell.Filter->GetNumberOfSweeps(), 1);
  EXPECT_EQ(bell.Source->Executions, executions) << "a Timbre change must not re-read a step";
  EXPECT_EQ(FieldText(bell.Audio(), "Timbre"), "Bell");
  EXPECT_EQ(FieldText(bell.Audio(), "GMProgram"), "14");
  vtkFloatArray* bellMono = Mono(bell.Audio());
  ASSERT_NE(bellMono, nullptr);
  ASSERT_EQ(bellMono->GetNumberOfTuples(), sineMono->GetNumberOfTuples());

  vtkNew<vtkRaySonification> ray;
  ray->SetInputConnection(bell.Source->GetOutputPort());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 1.0, 1.0);
  ray->SetPoint2(10.0, 1.0, 1.0);
  ray->SetTotalDuration(0.8); // the scan's share of each 1 s slot
  ray->SetTimbre(vtkRaySonification::BELL);
  int alarms = 0;
  double scanDifference = 0.0; // Bell against Sine in the scans: the Timbre did change them
  for (int s = 0; s < 8; ++s)
  {
    alarms += static_cast<int>(bell.Number("Alarm", s));
    const vtkIdType slot = 48000 * s, scanStart = slot + 9600;
    double markerWorst = 0.0;
    for (vtkIdType k = slot; k < scanStart; ++k)
    {
      markerWorst = std::max(markerWorst, std::abs(double(bellMono->GetValue(k)) - sineMono->GetValue(k)));
    }
    EXPECT_EQ(markerWorst, 0.0) << "marker of step " << s;
    ray->UpdateTimeStep(TemporalField::TimeOf(s));
    vtkFloatArray* rayMono = Mono(vtkTable::SafeDownCast(ray->GetOutputDataObject(0)));
    ASSERT_NE(rayMono, nullptr);
    const vtkIdType n = std::min<vtkIdType>(rayMono->GetNumberOfTuples(), 48000 * (s + 1) - scanStart);
    EXPECT_GE(n, 38400 - 1);
    double scanWorst = 0.0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      scanWorst = std::max(scanWorst, std::abs(double(bellMono->GetValue(scanStart + k)) - rayMono->GetValue(k)));
      scanDifference = std::max(scanDifference, std::abs(double(bellMono->GetValue(scanStart + k)) - sineMono->GetValue(scanStart + k)));
    }
    EXPECT_EQ(scanWorst, 0.0) << "scan of step " << s;
  }
  EXPECT_GT(alarms, 0) << "some markers should be earcons";
  // The partials of a Bell differ from a sine by far more than rounding: 0.05 of full scale
  // is a loose floor (the notes peak near 0.9).
  EXPECT_GT(scanDifference, 0.05);
}

namespace
{
// Every cell of the steps table and every sample of the audio, exactly: a re-sounding runs the
// same synthesis on the same marched areas as a fresh filter, so no tolerance is due.
void ExpectSameOutputs(Temporal& a, Temporal& b)
{
  ASSERT_EQ(a.Steps()->GetNumberOfColumns(), b.Steps()->GetNumberOfColumns());
  ASSERT_EQ(a.Steps()->GetNumberOfRows(), b.Steps()->GetNumberOfRows());
  for (vtkIdType c = 0; c < a.Steps()->GetNumberOfColumns(); ++c)
  {
    vtkAbstractArray* x = a.Steps()->GetColumn(c);
    vtkAbstractArray* y = b.Steps()->GetColumnByName(x->GetName());
    ASSERT_NE(y, nullptr) << x->GetName();
    for (vtkIdType r = 0; r < a.Steps()->GetNumberOfRows(); ++r)
    {
      EXPECT_EQ(x->GetVariantValue(r).ToString(), y->GetVariantValue(r).ToString())
        << x->GetName() << " row " << r;
    }
  }
  vtkFloatArray* monoA = Mono(a.Audio());
  vtkFloatArray* monoB = Mono(b.Audio());
  ASSERT_NE(monoA, nullptr);
  ASSERT_NE(monoB, nullptr);
  ASSERT_EQ(monoA->GetNumberOfValues(), monoB->GetNumberOfValues());
  EXPECT_EQ(std::memcmp(monoA->GetPointer(0), monoB->GetPointer(0),
              sizeof(float) * static_cast<std::size_t>(monoA->GetNumberOfValues())),
    0);
  EXPECT_EQ(FieldText(a.Audio(), "Timbre"), FieldText(b.Audio(), "Timbre"));
  EXPECT_EQ(FieldText(a.Audio(), "SampleRate"), FieldText(b.Audio(), "SampleRate"));
}
} // namespace

// The steps' marches are cached: a change of the alarm threshold, the total duration or the
// timbre reads no step again and sweeps no more (source executions and NumberOfSweeps
// unchanged), and gives exactly the outputs of a fresh filter with those settings; a change of
// Point2 or of the mapping's scale sweeps again.
TEST(TemporalSonification, SoundSettingsResoundTheCachedSteps)
{
  // Drifting steps (every step sounds different), the alarm on cents only: 230 cents at step 5
  // alarms against 50 cents, not against 500.
  auto base = [](Temporal& t) {
    t.Source->Value = [](double x, int step) { return 0.2 * x + (step >= 5 ? 0.4 : 0.0); };
    ContinuousMapping(t.Filter->GetMapping());
    t.Filter->SetAlarmChangedModes(0);
  };
  using Change = std::function<void(vtkTemporalSonification*)>;
  const std::vector<std::pair<const char*, Change>> changes = {
    { "AlarmThresholdCents", [](vtkTemporalSonification* f) { f->SetAlarmThresholdCents(500.0); } },
    { "TotalDuration", [](vtkTemporalSonification* f) { f->SetTotalDuration(6.0); } },
    { "Timbre", [](vtkTemporalSonification* f) { f->SetTimbre(vtkTemporalSonification::BELL); } },
  };
  Temporal t;
  base(t);
  t.Filter->Update();
  ASSERT_TRUE(t.Log->Errors.empty()) << t.Log->All();
  ASSERT_EQ(t.Filter->GetNumberOfSweeps(), 1);
  const int executions = t.Source->Executions;
  EXPECT_STRNE(t.Filter->GetAlarmTimesText(), "") << "the threshold change must have an effect";
  const vtkIdType samples = Mono(t.Audio())->GetNumberOfValues();
  for (std::size_t k = 0; k < changes.size(); ++k)
  {
    SCOPED_TRACE(changes[k].first);
    changes[k].second(t.Filter);
    t.Filter->Update();
    EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 1);
    EXPECT_EQ(t.Source->Executions, executions);
    Temporal fresh; // with every change so far
    base(fresh);
    for (std::size_t j = 0; j <= k; ++j)
    {
      changes[j].second(fresh.Filter);
    }
    fresh.Filter->Update();
    ASSERT_TRUE(fresh.Log->Errors.empty()) << fresh.Log->All();
    ExpectSameOutputs(t, fresh);
  }
  EXPECT_STREQ(t.Filter->GetAlarmTimesText(), "");
  EXPECT_LT(Mono(t.Audio())->GetNumberOfValues(), samples); // 6 s instead of 8 s
  EXPECT_TRUE(t.Log->Errors.empty()) << t.Log->All();

  // The march parameters: the ray and the mapping sweep again over every step.
  t.Filter->SetPoint2(9.0, 1.0, 1.0);
  t.Filter->Update();
  EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 2);
  EXPECT_EQ(t.Source->Executions, executions + 8);
  t.Filter->GetMapping()->SetScale(vtkMIDIMapping::NATURAL_MINOR);
  t.Filter->Update();
  EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 3);
  EXPECT_EQ(t.Source->Executions, executions + 16);
  // And so does any change upstream (the producer's pipeline MTime).
  t.Source->Modified();
  t.Filter->Update();
  EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 4);
  EXPECT_EQ(t.Source->Executions, executions + 24);
}
