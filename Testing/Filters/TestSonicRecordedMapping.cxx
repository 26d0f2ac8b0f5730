// vtkSonicRecordedMapping rebuilds the mapping a filter recorded in its field data (MIDI_*):
// on a smooth random field, for several mappings (scales, an outside policy, the closing
// octave, a custom range that leaves values outside, a vector magnitude), it gives every
// point the key MIDI Field gave it, and it names the source array and component; missing or
// broken records are clear errors. Ground truth: MIDI Field's own MIDIKey array.
#include "vtkMIDIField.h"
#include "vtkMIDIMapping.h"
#include "vtkSonicRecordedMapping.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
vtkNew<vtkImageData> Field()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(20, 20, 5);
  vtkNew<vtkDoubleArray> f, v;
  f->SetName("f");
  v->SetName("v");
  v->SetNumberOfComponents(3);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> noise(-0.3, 0.3);
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    f->InsertNextValue(std::sin(0.3 * x[0]) * std::cos(0.2 * x[1]) + x[2] + noise(gen));
    v->InsertNextTuple3(x[0], -x[1], 0.5 * x[2]);
  }
  image->GetPointData()->AddArray(f);
  image->GetPointData()->AddArray(v);
  return image;
}

void ExpectSameKeys(vtkMIDIField* midi, vtkImageData* input, const char* array)
{
  midi->SetInputData(input);
  midi->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
  midi->Update();
  vtkDataSet* out = vtkDataSet::SafeDownCast(midi->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  vtkNew<vtkSonicRecordedMapping> mapping;
  ASSERT_TRUE(mapping->ReadFieldData(out->GetFieldData())) << mapping->GetError();
  EXPECT_STREQ(mapping->GetSourceArray(), array);
  vtkDataArray* values = input->GetPointData()->GetArray(array);
  vtkDataArray* keys = out->GetPointData()->GetArray("MIDIKey");
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    ASSERT_EQ(mapping->MapToKey(mapping->ValueOf(values, p)), keys->GetTuple1(p)) << "point " << p;
  }
}
} // namespace

TEST(SonicRecordedMapping, GivesTheKeysMIDIFieldGave)
{
  vtkNew<vtkImageData> image = Field();
  vtkNew<vtkMIDIField> midi;
  ExpectSameKeys(midi, image, "f"); // defaults: C major, two octaves from C4, data range
  midi->GetMapping()->SetScale(vtkMIDIMapping::MAJOR_PENTATONIC);
  midi->GetMapping()->SetTonicKey(45);
  midi->GetMapping()->SetOctaves(3);
  ExpectSameKeys(midi, image, "f");
  midi->GetMapping()->SetUseCustomRange(true);
  midi->GetMapping()->SetCustomRange(0.5, 3.0);
  for (int outside : { vtkMIDIMapping::TONIC, vtkMIDIMapping::CLAMP, vtkMIDIMapping::SILENT })
  {
    midi->GetMapping()->SetOutsideRange(outside);
    midi->GetMapping()->SetTopNote(vtkMIDIMapping::CLOSING_OCTAVE);
    ExpectSameKeys(midi, image, "f");
  }
  midi->GetMapping()->SetUseCustomRange(false);
  midi->GetMapping()->SetTopNote(vtkMIDIMapping::TOP_DEGREE);
  ExpectSameKeys(midi, image, "v"); // the magnitude of a vector
}

TEST(SonicRecordedMapping, MissingOrBrokenRecordsAreErrors)
{
  vtkNew<vtkSonicRecordedMapping> mapping;
  EXPECT_FALSE(mapping->ReadFieldData(nullptr));
  vtkNew<vtkFieldData> empty;
  EXPECT_FALSE(mapping->ReadFieldData(empty));
  EXPECT_NE(std::string(mapping->GetError()).find("no recorded mapping"), std::string::npos);
  EXPECT_FALSE(mapping->IsValid());
  EXPECT_EQ(mapping->MapToKey(1.0), -1);
  // A record whose range is inverted.
  vtkNew<vtkImageData> image = Field();
  vtkNew<vtkMIDIField> midi;
  midi->SetInputData(image);
  midi->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  midi->Update();
  vtkNew<vtkFieldData> broken;
  broken->DeepCopy(vtkDataSet::SafeDownCast(midi->GetOutputDataObject(0))->GetFieldData());
  vtkDataArray* range = vtkDataArray::SafeDownCast(broken->GetAbstractArray("MIDI_Range"));
  range->SetTuple1(0, 10.0);
  range->SetTuple1(1, -10.0);
  EXPECT_FALSE(mapping->ReadFieldData(broken));
  EXPECT_NE(std::string(mapping->GetError()).find("invalid"), std::string::npos);
}
