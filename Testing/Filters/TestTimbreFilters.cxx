// VTK-level tests of the Timbre property (issue 16): Ray Sonification re-synthesises with a
// new timbre without re-marching and records it (field data Timbre, GMProgram on the audio, a
// GMProgram column on the mode table); Symmetry Probe records it too; the MIDI writer puts the recorded program (or its
// Program override) into a Program Change at time 0, and refuses a recorded value that is
// not a GM program. The partials' pitches are tested on the core (Testing/Core/TestTimbre).
#include "vtkMIDIFileWriter.h"
#include "vtkRaySonification.h"
#include "vtkSymmetryProbe.h"

#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "SonicMessageLog.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace
{

// f = x on [0, 14] x [0, 6] x [0, 1]: a ray along x walks up the scale.
vtkSmartPointer<vtkImageData> Ramp()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(15, 7, 2);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    values->SetValue(p, x[0]);
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

std::vector<float> Samples(vtkTable* audio, const char* column)
{
  std::vector<float> v;
  vtkFloatArray* a = vtkFloatArray::SafeDownCast(audio->GetColumnByName(column));
  EXPECT_NE(a, nullptr) << column;
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    v.push_back(a->GetValue(i));
  }
  return v;
}

// The recorded instrument of a table: (Timbre, GMProgram), or ("", -99) when absent.
std::pair<std::string, int> Recorded(vtkTable* table)
{
  vtkFieldData* fd = table->GetFieldData();
  auto* name = vtkStringArray::SafeDownCast(fd->GetAbstractArray("Timbre"));
  auto* program = vtkIntArray::SafeDownCast(fd->GetAbstractArray("GMProgram"));
  return { name && name->GetNumberOfValues() == 1 ? name->GetValue(0) : std::string(),
    program && program->GetNumberOfValues() == 1 ? program->GetValue(0) : -99 };
}

// The GMProgram column of a mode table: every row's value must be `program`.
bool ProgramColumnIs(vtkTable* modes, int program)
{
  auto* column = vtkIntArray::SafeDownCast(modes->GetColumnByName("GMProgram"));
  if (!column || column->GetNumberOfValues() != modes->GetNumberOfRows() || modes->GetNumberOfRows() == 0)
  {
    return false;
  }
  for (vtkIdType r = 0; r < column->GetNumberOfValues(); ++r)
  {
    if (column->GetValue(r) != program)
    {
      return false;
    }
  }
  return true;
}

std::vector<unsigned char> ReadBytes(const std::string& path)
{
  std::vector<unsigned char> bytes;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
  {
    return bytes;
  }
  for (int c; (c = std::fgetc(f)) != EOF;)
  {
    bytes.push_back(static_cast<unsigned char>(c));
  }
  std::fclose(f);
  return bytes;
}

// The programs of the Program Change events (status 0xC0-0xCF after a zero delta) of a
// format-0 file written by vtkMIDIFileWriter (explicit status bytes, no running status; a
// note's data bytes are < 0x80, so 0x00 0xCn 0xpp only matches a program change at delta 0).
std::vector<int> ProgramChanges(const std::vector<unsigned char>& bytes)
{
  std::vector<int> programs;
  for (std::size_t i = 22; i + 2 < bytes.size(); ++i) // after MThd (14) and the MTrk header (8)
  {
    if (bytes[i] == 0x00 && (bytes[i + 1] & 0xF0) == 0xC0 && bytes[i + 2] < 0x80)
    {
      programs.push_back(bytes[i + 2]);
    }
  }
  return programs;
}

} // namespace

TEST(Timbre, RaySonificationReSynthesisesWithoutReMarchingAndRecordsIt)
{
  vtkNew<vtkRaySonification> ray;
  vtkNew<SonicMessageLog> log;
  log->Watch(ray);
  ray->SetInputData(Ramp());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 3.0, 0.5);
  ray->SetPoint2(14.0, 3.0, 0.5);
  ray->SetTotalDuration(1.0);
  ray->Update();
  ASSERT_EQ(ray->GetNumberOfMarches(), 1) << log->All();
  vtkTable* audio = vtkTable::SafeDownCast(ray->GetOutputDataObject(0));
  vtkTable* modes = vtkTable::SafeDownCast(ray->GetOutputDataObject(2));
  const std::vector<float> sine = Samples(audio, "Mono");
  EXPECT_EQ(Recorded(audio), std::make_pair(std::string("Sine"), 0));
  EXPECT_TRUE(ProgramColumnIs(modes, 0));
  // No field data on the mode table: that keeps the audio writers off its Save Data list.
  EXPECT_EQ(modes->GetFieldData()->GetNumberOfArrays(), 0);

  ray->SetTimbre(vtkRaySonification::BELL);
  ray->Update();
  EXPECT_EQ(ray->GetNumberOfMarches(), 1) << "a timbre is an audio setting: no re-march";
  const std::vector<float> bell = Samples(audio, "Mono");
  ASSERT_EQ(bell.size(), sine.size());
  EXPECT_NE(bell, sine) << "but the audio is re-synthesised";
  EXPECT_EQ(Recorded(audio), std::make_pair(std::string("Bell"), 14));
  EXPECT_TRUE(ProgramColumnIs(modes, 14));

  ray->SetTimbre(vtkRaySonification::SINE);
  ray->Update();
  EXPECT_EQ(ray->GetNumberOfMarches(), 1);
  EXPECT_EQ(Samples(audio, "Mono"), sine) << "back to Sine: the same samples, bit for bit";
  EXPECT_TRUE(log->Errors.empty()) << log->All();

}

// Issue 27: a Timbre past the presets (a state file or a script can set any integer) is an
// error naming the property, the value and the presets, not Bell (the setter used to clamp
// 99 to the last preset). Refused before the march; a preset works again afterwards.
TEST(Timbre, OutOfRangeTimbreIsAnError)
{
  const std::string presets = "Timbre must be in 0..3 (0 Sine, 1 Harmonic (organ), 2 Bar "
                              "(glockenspiel), 3 Bell), got ";
  vtkNew<vtkRaySonification> ray;
  vtkNew<SonicMessageLog> log;
  log->Watch(ray);
  ray->SetInputData(Ramp());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 3.0, 0.5);
  ray->SetPoint2(14.0, 3.0, 0.5);
  ray->SetTotalDuration(1.0);
  for (const int timbre : { 99, 4, -1 })
  {
    log->Errors.clear();
    ray->SetTimbre(timbre);
    EXPECT_EQ(ray->GetTimbre(), timbre) << "the setter keeps the value, RequestData refuses it";
    ray->Update();
    EXPECT_TRUE(log->HasError("Ray Sonification: " + presets + std::to_string(timbre) + "."))
      << log->All();
    EXPECT_EQ(ray->GetNumberOfMarches(), 0) << "refused before the march";
    EXPECT_EQ(vtkTable::SafeDownCast(ray->GetOutputDataObject(0))->GetNumberOfRows(), 0);
  }
  log->Errors.clear();
  ray->SetTimbre(vtkRaySonification::BELL);
  ray->Update();
  EXPECT_TRUE(log->Errors.empty()) << log->All();
  EXPECT_EQ(Recorded(vtkTable::SafeDownCast(ray->GetOutputDataObject(0))),
    std::make_pair(std::string("Bell"), 14));

  vtkNew<vtkSymmetryProbe> probe;
  vtkNew<SonicMessageLog> probeLog;
  probeLog->Watch(probe);
  probe->SetInputData(Ramp());
  probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  probe->SetPoint1(0.0, 2.0, 0.5);
  probe->SetPoint2(14.0, 2.0, 0.5);
  probe->SetTimbre(17);
  probe->Update();
  EXPECT_TRUE(probeLog->HasError("Symmetry Probe: " + presets + "17.")) << probeLog->All();
}

// Issue 27: NumberOfVoices outside 1..4 is an error (0 gave one voice, 5 four), before the
// march.
TEST(Timbre, NumberOfVoicesOutsideOneToFourIsAnError)
{
  vtkNew<vtkRaySonification> ray;
  vtkNew<SonicMessageLog> log;
  log->Watch(ray);
  ray->SetInputData(Ramp());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 3.0, 0.5);
  ray->SetPoint2(14.0, 3.0, 0.5);
  ray->SetTotalDuration(1.0);
  for (const int voices : { 0, 5, -3 })
  {
    log->Errors.clear();
    ray->SetNumberOfVoices(voices);
    ray->Update();
    EXPECT_TRUE(log->HasError("Ray Sonification: NumberOfVoices must be in 1..4 (the field and "
                              "up to three more voices), got " + std::to_string(voices) + "."))
      << log->All();
    EXPECT_EQ(ray->GetNumberOfMarches(), 0);
  }
  log->Errors.clear();
  ray->SetNumberOfVoices(4);
  ray->Update();
  EXPECT_TRUE(log->Errors.empty()) << log->All();
  EXPECT_EQ(ray->GetNumberOfMarches(), 1);
}

TEST(Timbre, HighPartialsAboveNyquistAreNamedInTheWarning)
{
  // At SampleRate 8000 (Nyquist 4 kHz) the ramp's notes (C4..) are below Nyquist as sines, but
  // the Harmonic timbre's upper partials (6 x 262 Hz = 1.6 kHz ... up to 6 x 880 Hz) partly
  // are not: the warning counts partials.
  vtkNew<vtkRaySonification> ray;
  vtkNew<SonicMessageLog> log;
  log->Watch(ray);
  ray->SetInputData(Ramp());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 3.0, 0.5);
  ray->SetPoint2(14.0, 3.0, 0.5);
  ray->SetSampleRate(8000.0);
  ray->Update();
  EXPECT_FALSE(log->HasWarning("Nyquist")) << log->All();
  ray->SetTimbre(vtkRaySonification::HARMONIC);
  ray->Update();
  EXPECT_TRUE(log->HasWarning("partials are at or above the Nyquist frequency")) << log->All();
}

TEST(Timbre, SymmetryProbeRecordsItsTimbre)
{
  vtkNew<vtkSymmetryProbe> probe;
  vtkNew<SonicMessageLog> log;
  log->Watch(probe);
  probe->SetInputData(Ramp());
  probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  probe->SetRayMode(vtkSymmetryProbe::TWO_RAYS);
  probe->SetPoint1(0.0, 2.0, 0.5);
  probe->SetPoint2(14.0, 2.0, 0.5);
  probe->SetPoint3(0.0, 4.0, 0.5);
  probe->SetPoint4(14.0, 4.0, 0.5);
  probe->Update();
  vtkTable* audio = vtkTable::SafeDownCast(probe->GetOutputDataObject(0));
  vtkTable* pairs = vtkTable::SafeDownCast(probe->GetOutputDataObject(2));
  ASSERT_GT(audio->GetNumberOfRows(), 0) << log->All();
  const std::vector<float> sine = Samples(audio, "Left");
  EXPECT_EQ(Recorded(audio), std::make_pair(std::string("Sine"), 0));
  probe->SetTimbre(vtkSymmetryProbe::BAR);
  probe->Update();
  EXPECT_EQ(Recorded(audio), std::make_pair(std::string("Bar"), 9));
  EXPECT_EQ(Recorded(pairs), std::make_pair(std::string("Bar"), 9));
  EXPECT_NE(Samples(audio, "Left"), sine);
  EXPECT_TRUE(log->Errors.empty()) << log->All();
}

TEST(Timbre, MidiWriterWritesTheRecordedProgramOrTheOverride)
{
  vtkNew<vtkRaySonification> ray;
  ray->SetInputData(Ramp());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 3.0, 0.5);
  ray->SetPoint2(14.0, 3.0, 0.5);
  ray->SetTimbre(vtkRaySonification::HARMONIC);
  ray->Update();
  const std::string path = std::string(SONIC_FILTERS_TMP) + "/timbre-organ.mid";
  vtkNew<vtkMIDIFileWriter> writer;
  vtkNew<SonicMessageLog> log;
  log->Watch(writer);
  writer->SetInputConnection(ray->GetOutputPort(2));
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->GetProgram(), -1); // default: from the input
  writer->Write();
  EXPECT_EQ(ProgramChanges(ReadBytes(path)), std::vector<int>{ 19 }) << "Church Organ, 0-based";

  writer->SetProgram(73); // override: Flute (GM's 74th)
  writer->Write();
  EXPECT_EQ(ProgramChanges(ReadBytes(path)), std::vector<int>{ 73 });

  // A table without the column: field data GMProgram (a table made elsewhere), else GM's
  // default 0. A recorded value outside 0-127: refused.
  vtkNew<vtkTable> copy;
  copy->DeepCopy(vtkTable::SafeDownCast(ray->GetOutputDataObject(2)));
  copy->RemoveColumnByName("GMProgram");
  writer->SetInputData(copy);
  writer->SetProgram(-1);
  writer->Write();
  EXPECT_EQ(ProgramChanges(ReadBytes(path)), std::vector<int>{ 0 });
  vtkNew<vtkIntArray> field;
  field->SetName("GMProgram");
  field->InsertNextValue(14);
  copy->GetFieldData()->AddArray(field);
  writer->Write();
  EXPECT_EQ(ProgramChanges(ReadBytes(path)), std::vector<int>{ 14 });
  EXPECT_TRUE(log->Errors.empty()) << log->All();

  field->SetValue(0, 200);
  copy->Modified();
  std::remove(path.c_str());
  writer->Write();
  EXPECT_TRUE(log->HasError("GMProgram 200 is not a General MIDI program")) << log->All();
  EXPECT_TRUE(ReadBytes(path).empty()) << "nothing written";

  // Rows that disagree: the first written row's program, and a warning.
  copy->GetFieldData()->RemoveArray("GMProgram");
  vtkNew<vtkIntArray> mixed;
  mixed->SetName("GMProgram");
  for (vtkIdType r = 0; r < copy->GetNumberOfRows(); ++r)
  {
    mixed->InsertNextValue(r == 0 ? 9 : 14);
  }
  copy->AddColumn(mixed);
  ASSERT_GT(copy->GetNumberOfRows(), 1);
  writer->Write();
  EXPECT_EQ(ProgramChanges(ReadBytes(path)), std::vector<int>{ 9 });
  EXPECT_TRUE(log->HasWarning("different GMProgram values")) << log->All();
}

// Issue 27: a Program outside -1..127 is an error and nothing is written (the setter clamped
// 200 to 127, Gunshot, and -5 to -1, "the input's").
TEST(Timbre, MidiWriterRefusesAProgramOutsideTheRange)
{
  vtkNew<vtkRaySonification> ray;
  ray->SetInputData(Ramp());
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 3.0, 0.5);
  ray->SetPoint2(14.0, 3.0, 0.5);
  ray->Update();
  const std::string path = std::string(SONIC_FILTERS_TMP) + "/program-out-of-range.mid";
  vtkNew<vtkMIDIFileWriter> writer;
  vtkNew<SonicMessageLog> log;
  log->Watch(writer);
  writer->SetInputConnection(ray->GetOutputPort(2));
  writer->SetFileName(path.c_str());
  for (const int program : { 200, 128, -5, -2 })
  {
    std::remove(path.c_str());
    log->Errors.clear();
    writer->SetProgram(program);
    EXPECT_EQ(writer->GetProgram(), program);
    writer->Write();
    EXPECT_TRUE(log->HasError("MIDI writer: Program must be in -1..127 (-1: the input's "
                              "GMProgram; 0-127: a General MIDI program, 0-based), got " +
      std::to_string(program) + ". Nothing written."))
      << log->All();
    EXPECT_TRUE(ReadBytes(path).empty()) << "nothing written for Program " << program;
  }
  log->Errors.clear();
  writer->SetProgram(127);
  writer->Write();
  EXPECT_TRUE(log->Errors.empty()) << log->All();
  EXPECT_EQ(ProgramChanges(ReadBytes(path)), std::vector<int>{ 127 });
}
