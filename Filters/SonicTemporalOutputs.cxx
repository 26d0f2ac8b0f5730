#include "SonicTemporalOutputs.h"

#include "SonicFieldAccess.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cstdio>

namespace sonicvolume
{
namespace adapter
{

bool WriteSequenceAudio(vtkTable* audio, const std::vector<float>& samples, double sampleRate)
{
  const auto length = static_cast<vtkIdType>(samples.size());
  vtkNew<vtkDoubleArray> time;
  time->SetName("Time");
  vtkNew<vtkFloatArray> mono;
  mono->SetName("Mono");
  if (!AllocateTuples(time, length) || !AllocateTuples(mono, length))
  {
    audio->Initialize();
    return false;
  }
  for (vtkIdType n = 0; n < length; ++n)
  {
    time->SetValue(n, static_cast<double>(n) / sampleRate);
    mono->SetValue(n, samples[static_cast<std::size_t>(n)]);
  }
  audio->AddColumn(time);
  audio->AddColumn(mono);
  vtkNew<vtkDoubleArray> rate;
  rate->SetName("SampleRate");
  rate->InsertNextValue(sampleRate);
  audio->GetFieldData()->AddArray(rate);
  return true;
}

void WriteStepTable(vtkTable* table, const std::vector<StepRow>& rows)
{
  const auto n = static_cast<vtkIdType>(rows.size());
  auto intColumn = [table, n](const char* name) {
    vtkNew<vtkIntArray> column;
    column->SetName(name);
    column->SetNumberOfTuples(n);
    table->AddColumn(column);
    return column.Get();
  };
  auto doubleColumn = [table, n](const char* name) {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    column->SetNumberOfTuples(n);
    table->AddColumn(column);
    return column.Get();
  };
  vtkIntArray* step = intColumn("Step");
  vtkDoubleArray* time = doubleColumn("Time");
  vtkDoubleArray* onset = doubleColumn("SequenceOnset");
  vtkNew<vtkStringArray> notes;
  notes->SetName("Notes");
  notes->SetNumberOfValues(n);
  table->AddColumn(notes);
  vtkIntArray* modes = intColumn("NumberOfModes");
  struct ChangeColumns
  {
    vtkDoubleArray* cents;
    vtkIntArray* added;
    vtkIntArray* removed;
    vtkDoubleArray* shift;
  };
  auto changeColumns = [&](const std::string& suffix) {
    return ChangeColumns{ doubleColumn(("MaxCents" + suffix).c_str()),
      intColumn(("Added" + suffix).c_str()), intColumn(("Removed" + suffix).c_str()),
      doubleColumn(("MaxOnsetShift" + suffix).c_str()) };
  };
  const ChangeColumns previous = changeColumns("FromPrevious");
  const ChangeColumns reference = changeColumns("FromReference");
  vtkIntArray* alarm = intColumn("Alarm");
  auto setChange = [](const ChangeColumns& c, vtkIdType i, const StepChange& change) {
    c.cents->SetValue(i, change.maxCents);
    c.added->SetValue(i, change.added);
    c.removed->SetValue(i, change.removed);
    c.shift->SetValue(i, change.maxOnsetShift);
  };
  for (vtkIdType i = 0; i < n; ++i)
  {
    const StepRow& row = rows[static_cast<std::size_t>(i)];
    step->SetValue(i, row.step);
    time->SetValue(i, row.time);
    onset->SetValue(i, row.sequenceOnset);
    notes->SetValue(i, row.notes);
    modes->SetValue(i, row.modes);
    setChange(previous, i, row.fromPrevious);
    setChange(reference, i, row.fromReference);
    alarm->SetValue(i, row.alarm ? 1 : 0);
  }
}

std::string AlarmTimesText(const std::vector<StepRow>& rows)
{
  std::string text;
  for (const StepRow& row : rows)
  {
    if (row.alarm)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "%.17g", row.time);
      text += (text.empty() ? "" : " ") + std::string(buffer);
    }
  }
  return text;
}

} // namespace adapter
} // namespace sonicvolume
