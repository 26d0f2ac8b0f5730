// VTK-level tests of the range over all time steps (issue 14, vtkMIDIMapping::RangeOverTime,
// Filters/SonicTimeRangeSweep.h) on MIDI Field and Ray Sonification: a drift series whose
// per-step notes never change becomes audible, the range is the exact min/max over the steps,
// the sweep runs once per input (counted executions of the source), and an input without time
// steps warns and uses its own range.
#include "vtkMIDIField.h"
#include "vtkMIDIMapping.h"
#include "vtkNotePatternQuery.h"
#include "vtkRaySonification.h"
#include "vtkSymmetryProbe.h"
#include "vtkTemporalSonification.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageAlgorithm.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSignedCharArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "SonicMessageLog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
using SDDP = vtkStreamingDemandDrivenPipeline;

// The drift series: 21 x 3 points (rows y = 0, 1, 2 alike), value(i, t) = 0.05 i + Drift t at time step t = 0..9
// (times 0, 1, ..., 9), a double array "f". Every step spans a range of width 1, so with
// per-step ranges each point keeps its note; over all steps the range is [0, 1 + 9 Drift].
// Counts its executions (the cost the cache must avoid). Without time steps (HasTimeSteps
// off) it is a plain source of step 0.
class DriftSource : public vtkImageAlgorithm
{
public:
  static DriftSource* New();
  vtkTypeMacro(DriftSource, vtkImageAlgorithm);
  static constexpr int Points = 21;
  static constexpr int Steps = 10;
  static constexpr int Rows = 3;
  static constexpr double Drift = 0.01;
  static double Value(int i, int t) { return 0.05 * i + Drift * t; }
  int Executions = 0;
  bool HasTimeSteps = true;
  bool NonFinite = false; // step 3 then holds NaN, +Inf and -Inf at points 0, 1, 2
  int AllNaNStep = -1;     // a step whose every value is NaN (none by default)

protected:
  DriftSource() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const int extent[6] = { 0, Points - 1, 0, Rows - 1, 0, 0 };
    info->Set(SDDP::WHOLE_EXTENT(), extent, 6);
    info->Remove(SDDP::TIME_STEPS());
    info->Remove(SDDP::TIME_RANGE());
    if (this->HasTimeSteps)
    {
      std::vector<double> times(Steps);
      for (int t = 0; t < Steps; ++t)
      {
        times[t] = t;
      }
      info->Set(SDDP::TIME_STEPS(), times.data(), Steps);
      const double range[2] = { 0.0, Steps - 1.0 };
      info->Set(SDDP::TIME_RANGE(), range, 2);
    }
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    ++this->Executions;
    vtkInformation* info = out->GetInformationObject(0);
    vtkImageData* image = vtkImageData::GetData(info);
    const double time = info->Has(SDDP::UPDATE_TIME_STEP()) ? info->Get(SDDP::UPDATE_TIME_STEP()) : 0;
    const int t = this->HasTimeSteps ? std::max(0, std::min(Steps - 1, static_cast<int>(time))) : 0;
    image->SetDimensions(Points, Rows, 1);
    image->SetSpacing(0.05, 1, 1);
    vtkNew<vtkDoubleArray> f;
    f->SetName("f");
    f->SetNumberOfValues(Points * Rows);
    for (int j = 0; j < Rows; ++j)
    {
      for (int i = 0; i < Points; ++i)
      {
        f->SetValue(j * Points + i, Value(i, t));
      }
    }
    if (this->NonFinite && t == 3)
    {
      f->SetValue(0, std::numeric_limits<double>::quiet_NaN());
      f->SetValue(1, std::numeric_limits<double>::infinity());
      f->SetValue(2, -std::numeric_limits<double>::infinity());
    }
    if (t == this->AllNaNStep)
    {
      f->Fill(std::numeric_limits<double>::quiet_NaN());
    }
    image->GetPointData()->SetScalars(f);
    if (this->HasTimeSteps)
    {
      image->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
    }
    return 1;
  }
};
vtkStandardNewMacro(DriftSource);

const std::vector<int> CMajor2 = { 60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83 };

// The closed form of the mapping (paper 3.4.1, 14 degrees, top value on the top degree).
int ExpectedKey(double value, double lo, double hi)
{
  const int degree = static_cast<int>(std::floor((value - lo) / ((hi - lo) / 14.0)));
  return CMajor2[std::min(13, std::max(0, degree))];
}

struct MIDIFieldRun
{
  vtkNew<DriftSource> Source;
  vtkNew<vtkMIDIField> Filter;
  vtkNew<SonicMessageLog> Log;
  explicit MIDIFieldRun(bool overTime)
  {
    this->Filter->SetInputConnection(this->Source->GetOutputPort());
    this->Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
    this->Filter->GetMapping()->SetRangeOverTime(overTime);
    this->Log->Watch(this->Filter);
  }
  vtkDataSet* At(double time)
  {
    this->Filter->UpdateTimeStep(time);
    return vtkDataSet::SafeDownCast(this->Filter->GetOutputDataObject(0));
  }
  int Key(double time, int point)
  {
    auto* keys = vtkSignedCharArray::SafeDownCast(this->At(time)->GetPointData()->GetArray("MIDIKey"));
    return keys ? keys->GetValue(point) : -100;
  }
};

std::string RangeSource(vtkFieldData* fd)
{
  auto* source = vtkStringArray::SafeDownCast(fd->GetAbstractArray("MIDI_RangeSource"));
  return source && source->GetNumberOfValues() == 1 ? source->GetValue(0) : "(none)";
}

// Point 9 (value 0.45 at step 0) is the one whose closed form is worked out in the comments.
constexpr int Probe = 9;
} // namespace

TEST(TimeRange, PerStepRangesHideTheDrift)
{
  // Each step is re-normalised to its own range: the same key at every step for every point
  // (the drift is a pure offset, so the per-step degree is floor(0.05 i * 14), 0.45 -> B4).
  MIDIFieldRun run(false);
  for (int t = 0; t < DriftSource::Steps; ++t)
  {
    vtkDataSet* out = run.At(t);
    auto* keys = vtkSignedCharArray::SafeDownCast(out->GetPointData()->GetArray("MIDIKey"));
    ASSERT_NE(keys, nullptr);
    for (int i = 0; i < DriftSource::Points; ++i)
    {
      EXPECT_EQ(keys->GetValue(i), ExpectedKey(0.05 * i, 0.0, 1.0)) << "t " << t << " i " << i;
    }
    EXPECT_EQ(RangeSource(out->GetFieldData()), "Data");
  }
  EXPECT_EQ(run.Key(0, Probe), 71); // B4 at every step
  EXPECT_EQ(run.Key(9, Probe), 71);
}

TEST(TimeRange, AllStepsRangeMakesTheDriftAudible)
{
  MIDIFieldRun run(true);
  const double lo = DriftSource::Value(0, 0);
  const double hi = DriftSource::Value(DriftSource::Points - 1, DriftSource::Steps - 1);
  int changed = 0;
  for (int t = 0; t < DriftSource::Steps; ++t)
  {
    vtkDataSet* out = run.At(t);
    // The range is the exact min and max over every step's values (no tolerance: the same
    // doubles, min/max only).
    auto* range = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("MIDI_Range"));
    ASSERT_NE(range, nullptr);
    EXPECT_EQ(range->GetValue(0), lo);
    EXPECT_EQ(range->GetValue(1), hi);
    EXPECT_EQ(RangeSource(out->GetFieldData()), "AllTimeSteps");
    auto* keys = vtkSignedCharArray::SafeDownCast(out->GetPointData()->GetArray("MIDIKey"));
    ASSERT_NE(keys, nullptr);
    for (int i = 0; i < DriftSource::Points; ++i)
    {
      EXPECT_EQ(keys->GetValue(i), ExpectedKey(DriftSource::Value(i, t), lo, hi))
        << "t " << t << " i " << i;
      changed += keys->GetValue(i) != ExpectedKey(DriftSource::Value(i, 0), lo, hi);
    }
  }
  EXPECT_GT(changed, 0);
  // The probe point: dd = 1.09 / 14 = 0.0779; 0.45 / dd = 5.78 -> degree 5, A4 (69) at step 0;
  // 0.54 / dd = 6.94 -> degree 6, B4 (71) at step 9: two semitones up.
  EXPECT_EQ(run.Key(0, Probe), 69);
  EXPECT_EQ(run.Key(9, Probe), 71);
  EXPECT_TRUE(run.Log->Warnings.empty()) << run.Log->All();
}

TEST(TimeRange, SweepsOncePerInput)
{
  MIDIFieldRun run(true);
  run.At(0);
  // One visit per step, the requested step (0) last: no extra execution for the real request.
  EXPECT_EQ(run.Source->Executions, DriftSource::Steps);
  // A change of the mapping alone re-runs the filter, not the source.
  run.Filter->GetMapping()->SetOctaves(1);
  run.At(0);
  EXPECT_EQ(run.Source->Executions, DriftSource::Steps);
  // Another time: one execution upstream, no new sweep.
  run.At(5);
  EXPECT_EQ(run.Source->Executions, DriftSource::Steps + 1);
  // The input changed: swept again.
  run.Source->Modified();
  run.At(5);
  EXPECT_EQ(run.Source->Executions, 2 * DriftSource::Steps + 1);
  // A time between the steps is not a step: every step, then the requested time.
  run.Source->Modified();
  run.At(2.5);
  EXPECT_EQ(run.Source->Executions, 3 * DriftSource::Steps + 2);
  auto* range =
    vtkDoubleArray::SafeDownCast(run.At(2.5)->GetFieldData()->GetArray("MIDI_Range"));
  ASSERT_NE(range, nullptr);
  EXPECT_EQ(range->GetValue(1), DriftSource::Value(DriftSource::Points - 1, DriftSource::Steps - 1));
}

TEST(TimeRange, NonFiniteValuesStayOutOfTheRange)
{
  // NaN and +-Inf at one step: the range is still the finite min/max over all steps, exactly
  // (the sweep's own min/max loop, not VTK's, reads these double arrays).
  MIDIFieldRun run(true);
  run.Source->NonFinite = true;
  auto* range = vtkDoubleArray::SafeDownCast(run.At(5)->GetFieldData()->GetArray("MIDI_Range"));
  ASSERT_NE(range, nullptr);
  EXPECT_EQ(range->GetValue(0), 0.0);
  EXPECT_EQ(range->GetValue(1), DriftSource::Value(DriftSource::Points - 1, DriftSource::Steps - 1));
}

TEST(TimeRange, NoTimeStepsWarnsAndUsesTheCurrentRange)
{
  MIDIFieldRun run(true);
  run.Source->HasTimeSteps = false;
  vtkDataSet* out = run.At(0);
  EXPECT_TRUE(run.Log->HasWarning("no time steps")) << run.Log->All();
  EXPECT_EQ(RangeSource(out->GetFieldData()), "Data");
  EXPECT_EQ(run.Source->Executions, 1);
  EXPECT_EQ(run.Key(0, Probe), 71); // the step's own range [0, 1]
}

TEST(TimeRange, CustomRangeWinsOverAllSteps)
{
  // Old scripts and state files: UseCustomRange on keeps its meaning, no sweep runs.
  MIDIFieldRun run(true);
  run.Filter->GetMapping()->SetUseCustomRange(true);
  run.Filter->GetMapping()->SetCustomRange(0.0, 2.0);
  vtkDataSet* out = run.At(3);
  EXPECT_EQ(RangeSource(out->GetFieldData()), "Custom");
  EXPECT_EQ(run.Source->Executions, 1);
}

TEST(TimeRange, RaySonificationUsesTheAllStepsRange)
{
  vtkNew<DriftSource> source;
  vtkNew<vtkRaySonification> ray;
  vtkNew<SonicMessageLog> log;
  log->Watch(ray);
  ray->SetInputConnection(source->GetOutputPort());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0, 0, 0);
  ray->SetPoint2(1, 0, 0);
  ray->GetMapping()->SetRangeOverTime(true);
  ray->UpdateTimeStep(4);
  auto* audio = vtkTable::SafeDownCast(ray->GetOutputDataObject(0));
  ASSERT_NE(audio, nullptr);
  auto* range = vtkDoubleArray::SafeDownCast(audio->GetFieldData()->GetArray("MIDI_Range"));
  ASSERT_NE(range, nullptr) << log->All();
  EXPECT_EQ(range->GetValue(0), 0.0);
  EXPECT_EQ(range->GetValue(1), DriftSource::Value(DriftSource::Points - 1, DriftSource::Steps - 1));
  EXPECT_EQ(RangeSource(audio->GetFieldData()), "AllTimeSteps");
  EXPECT_EQ(source->Executions, DriftSource::Steps);
  EXPECT_GT(audio->GetNumberOfRows(), 0);
  ray->UpdateTimeStep(6);
  EXPECT_EQ(source->Executions, DriftSource::Steps + 1); // no new sweep
  EXPECT_TRUE(log->Errors.empty()) << log->All();
}

// Issue 27: with Range Over All Time Steps a step without one finite value got no warning from
// Ray Sonification (the range, from the other steps, is finite) and sounded a full-length tonic,
// where MIDI Field warns about that step's NaN values. It now says so, naming the time, the range
// and what the ray sounds by the OutsideRange policy: Tonic (the default, NaN is the tonic, as
// MIDI Field maps it) holds the tonic over the whole scan, Silent is silence. Other steps stay
// quiet. Negative control: without WarnAboutStepWithoutFiniteValue the warnings are missing.
TEST(TimeRange, RaySonificationWarnsAtAStepWithoutFiniteValue)
{
  vtkNew<DriftSource> source;
  source->AllNaNStep = 3;
  vtkNew<vtkRaySonification> ray;
  vtkNew<SonicMessageLog> log;
  log->Watch(ray);
  ray->SetInputConnection(source->GetOutputPort());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0, 0, 0);
  ray->SetPoint2(1, 0, 0);
  ray->GetMapping()->SetRangeOverTime(true);
  ray->UpdateTimeStep(4);
  EXPECT_TRUE(log->Warnings.empty()) << log->All();
  ray->UpdateTimeStep(3);
  const std::string warning = "Ray Sonification: 'f' has no finite value at time 3 (Range Over All "
                              "Time Steps maps it over the other steps' range [0, 1.09]); the ray "
                              "sounds the tonic held for the whole scan";
  EXPECT_TRUE(log->HasWarning(warning)) << log->All();
  EXPECT_EQ(log->Warnings.size(), 1u) << log->All();
  auto* modes = vtkTable::SafeDownCast(ray->GetOutputDataObject(2));
  ASSERT_EQ(modes->GetNumberOfRows(), 1) << "one mode over the whole scan";
  EXPECT_EQ(modes->GetColumnByName("MIDIKey")->GetVariantValue(0).ToInt(), 60);
  EXPECT_EQ(RangeSource(vtkTable::SafeDownCast(ray->GetOutputDataObject(0))->GetFieldData()),
    "AllTimeSteps");

  log->Warnings.clear();
  ray->GetMapping()->SetOutsideRange(vtkMIDIMapping::SILENT);
  ray->UpdateTimeStep(3);
  EXPECT_TRUE(log->HasWarning("has no finite value at time 3 (Range Over All Time Steps maps it "
                              "over the other steps' range [0, 1.09]); the ray sounds silence "
                              "(OutsideRange Silent)."))
    << log->All();
  auto* audio = vtkTable::SafeDownCast(ray->GetOutputDataObject(0));
  vtkDataArray* mono = vtkDataArray::SafeDownCast(audio->GetColumnByName("Mono"));
  ASSERT_NE(mono, nullptr);
  double range[2];
  mono->GetRange(range);
  EXPECT_EQ(range[0], 0.0);
  EXPECT_EQ(range[1], 0.0);
  EXPECT_TRUE(log->Errors.empty()) << log->All();
}

namespace
{
std::vector<float> LeftColumn(vtkAlgorithm* probe)
{
  std::vector<float> values;
  auto* audio = vtkTable::SafeDownCast(probe->GetOutputDataObject(0));
  vtkDataArray* left = audio ? vtkDataArray::SafeDownCast(audio->GetColumnByName("Left")) : nullptr;
  for (vtkIdType k = 0; left && k < left->GetNumberOfTuples(); ++k)
  {
    values.push_back(static_cast<float>(left->GetComponent(k, 0)));
  }
  return values;
}
} // namespace

TEST(TimeRange, SymmetryProbeHearsTheDriftOverAllSteps)
{
  // Both rays along the middle row, the probe's continuous pitch: with per-step ranges every
  // value keeps its place in its step's range, so step 0 and step 9 sound bit-identical; over
  // all steps the values rise within one range, so the audio differs. Continuous pitch maps
  // (f - lo) / (hi - lo) of shifted doubles, equal to round-off only: per step the samples
  // agree to 1e-5 of the peak (float audio), over all steps they differ by more than 1%.
  for (bool overTime : { false, true })
  {
    vtkNew<DriftSource> source;
    vtkNew<vtkSymmetryProbe> probe;
    vtkNew<SonicMessageLog> log;
    log->Watch(probe);
    probe->SetInputConnection(source->GetOutputPort());
    probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
    probe->SetRayMode(vtkSymmetryProbe::TWO_RAYS);
    probe->SetPoint1(0, 1, 0);
    probe->SetPoint2(1, 1, 0);
    probe->SetPoint3(0, 1, 0);
    probe->SetPoint4(1, 1, 0);
    probe->GetMapping()->SetRangeOverTime(overTime);
    probe->UpdateTimeStep(0);
    const std::vector<float> first = LeftColumn(probe);
    EXPECT_EQ(source->Executions, overTime ? DriftSource::Steps : 1);
    probe->UpdateTimeStep(9);
    const std::vector<float> last = LeftColumn(probe);
    EXPECT_EQ(source->Executions, overTime ? DriftSource::Steps + 1 : 2); // no second sweep
    ASSERT_FALSE(first.empty()) << log->All();
    ASSERT_EQ(first.size(), last.size());
    float diff = 0, peak = 0;
    for (std::size_t k = 0; k < first.size(); ++k)
    {
      diff = std::max(diff, std::fabs(first[k] - last[k]));
      peak = std::max(peak, std::fabs(first[k]));
    }
    EXPECT_GT(peak, 0.01f);
    if (overTime)
    {
      EXPECT_GT(diff, 0.01f * peak);
    }
    else
    {
      EXPECT_LT(diff, 1e-5f * peak);
    }
    EXPECT_TRUE(log->Errors.empty()) << log->All();
  }
}

TEST(TimeRange, NotePatternQueryMapsOverAllSteps)
{
  vtkNew<DriftSource> source;
  vtkNew<vtkNotePatternQuery> query;
  vtkNew<SonicMessageLog> log;
  log->Watch(query);
  query->SetInputConnection(source->GetOutputPort());
  query->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  query->SetPattern("C4 D4");
  query->GetMapping()->SetRangeOverTime(true);
  query->UpdateTimeStep(3);
  auto* out = vtkDataSet::SafeDownCast(query->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  auto* range = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("MIDI_Range"));
  ASSERT_NE(range, nullptr) << log->All();
  EXPECT_EQ(range->GetValue(1), DriftSource::Value(DriftSource::Points - 1, DriftSource::Steps - 1));
  EXPECT_EQ(RangeSource(out->GetFieldData()), "AllTimeSteps");
  EXPECT_EQ(source->Executions, DriftSource::Steps);
  EXPECT_TRUE(log->Errors.empty()) << log->All();
}

TEST(TimeRange, TemporalSonificationAlarmsOnlyOverAllSteps)
{
  // The ray along the middle row at every step. Per-step ranges: the same notes at every step,
  // so no alarm. Over all steps the drift moves notes by whole degrees (>= 100 cents, over the
  // default 50-cent threshold), so some step alarms.
  for (bool overTime : { false, true })
  {
    vtkNew<DriftSource> source;
    vtkNew<vtkTemporalSonification> temporal;
    vtkNew<SonicMessageLog> log;
    log->Watch(temporal);
    temporal->SetInputConnection(source->GetOutputPort());
    temporal->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
    temporal->SetPoint1(0, 1, 0);
    temporal->SetPoint2(1, 1, 0);
    temporal->GetMapping()->SetRangeOverTime(overTime);
    temporal->Update();
    // Over all steps: the range sweep (every step; then the request, which had no time: one
    // more visit of the filter, for which the source, up to date without a time, does not
    // run) before the scan of every step.
    EXPECT_EQ(source->Executions, overTime ? 2 * DriftSource::Steps : DriftSource::Steps);
    auto* steps = vtkTable::SafeDownCast(temporal->GetOutputDataObject(1));
    ASSERT_NE(steps, nullptr);
    ASSERT_EQ(steps->GetNumberOfRows(), DriftSource::Steps) << log->All();
    auto* alarm = vtkIntArray::SafeDownCast(steps->GetColumnByName("Alarm"));
    auto* cents = vtkDoubleArray::SafeDownCast(steps->GetColumnByName("MaxCentsFromReference"));
    ASSERT_NE(alarm, nullptr);
    ASSERT_NE(cents, nullptr);
    int alarms = 0;
    for (vtkIdType r = 0; r < steps->GetNumberOfRows(); ++r)
    {
      alarms += alarm->GetValue(r);
    }
    if (overTime)
    {
      EXPECT_GT(alarms, 0);
      EXPECT_GE(cents->GetValue(DriftSource::Steps - 1), 100.0 - 1e-6);
    }
    else
    {
      EXPECT_EQ(alarms, 0);
      EXPECT_LT(cents->GetValue(DriftSource::Steps - 1), 1e-6); // round-off of shifted doubles
    }
    // A change of the alarm alone re-sounds the cached steps: neither sweep runs again.
    temporal->SetAlarmThresholdCents(200);
    temporal->Update();
    EXPECT_EQ(source->Executions, overTime ? 2 * DriftSource::Steps : DriftSource::Steps);
    EXPECT_TRUE(log->Errors.empty()) << log->All();
  }
}
