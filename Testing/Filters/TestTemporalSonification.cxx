// VTK-level tests of vtkTemporalSonification: a synthetic temporal source (below) that is
// constant for steps 0-4 and changes by a known amount at step 5 (alarm, closed-form cents),
// agreement with vtkRaySonification run on each step alone (modes and audio samples), the
// sweep not re-running for a new animation time, and the bad inputs.
#include "vtkMIDIMapping.h"
#include "vtkRaySonification.h"
#include "vtkTemporalSonification.h"

#include "vtkCommand.h"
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
#include <cstdio>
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

TEST(TemporalSonification, EachStepAgreesWithRaySonificationAlone)
{
  Temporal t;
  // A field with several notes that drift over time: the boundaries and pitches move.
  t.Source->Value = [](double x, int step) { return std::sin(0.6 * x + 0.35 * step) + 0.05 * x; };
  t.Filter->Update();
  ASSERT_TRUE(t.Log->Errors.empty()) << t.Log->All();
  vtkFloatArray* sequence = vtkFloatArray::SafeDownCast(t.Audio()->GetColumnByName("Mono"));
  ASSERT_NE(sequence, nullptr);
  EXPECT_EQ(t.Audio()->GetFieldData()->GetArray("SampleRate")->GetTuple1(0), 48000.0);
  EXPECT_EQ(sequence->GetNumberOfTuples(), 8 * 48000);

  vtkNew<vtkRaySonification> ray;
  ray->SetInputConnection(t.Source->GetOutputPort());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 1.0, 1.0);
  ray->SetPoint2(10.0, 1.0, 1.0);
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
  // A property change is a new sweep.
  t.Filter->SetMarkerDuration(0.1);
  t.Filter->Update();
  EXPECT_EQ(t.Filter->GetNumberOfSweeps(), 2);
  EXPECT_EQ(t.Source->Executions, executions + 8);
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
    EXPECT_TRUE(t.Log->HasWarning("misses the data at step(s) 0 1 2")) << t.Log->All();
  }
  {
    // NaN on the ray and a constant field.
    Temporal t;
    t.Source->Value = [](double x, int step) {
      return step == 2 && x > 4.0 && x < 5.0 ? std::nan("") : (step == 3 ? 1.0 : x);
    };
    t.Filter->Update();
    EXPECT_TRUE(t.Log->HasWarning("step 2: the ray crosses NaN")) << t.Log->All();
    EXPECT_TRUE(t.Log->HasWarning("step 3: 'f' is constant")) << t.Log->All();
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
