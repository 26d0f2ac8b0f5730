// VTK-level tests of vtkMIDIField on vtkImageData and vtkUnstructuredGrid, with point and cell
// data, typed arrays, vectors, and the bad inputs that must give a clear error or warning.
#include "vtkMIDIField.h"
#include "vtkMIDIMapping.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkShortArray.h"
#include "vtkSignedCharArray.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include "SonicMessageLog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
const std::vector<int> CMajor2 = { 60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83 };


struct FilterRun
{
  vtkNew<vtkMIDIField> Filter;
  vtkNew<SonicMessageLog> Log;
  FilterRun()
  {
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Log);
    this->Filter->AddObserver(vtkCommand::WarningEvent, this->Log);
  }
  vtkDataSet* Execute(vtkDataObject* input, const char* array, int association)
  {
    this->Filter->SetInputData(input);
    this->Filter->SetInputArrayToProcess(0, 0, 0, association, array);
    this->Filter->Update();
    return vtkDataSet::SafeDownCast(this->Filter->GetOutputDataObject(0));
  }
};

// 15 x 1 x 1 image whose point values 0, 1, ..., 14 span a 2-octave major scale of 14
// degrees with thresholds at every integer: value n maps to degree min(n, 13).
vtkSmartPointer<vtkImageData> RampImage(vtkDataArray* values)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(values->GetNumberOfTuples()), 1, 1);
  image->GetPointData()->AddArray(values);
  return image;
}

template <typename ArrayT>
vtkSmartPointer<ArrayT> Ramp(const char* name, int n)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  for (int i = 0; i < n; ++i)
  {
    a->InsertNextValue(i);
  }
  return a;
}

// MIDIKey is 1 byte per value: vtkSignedCharArray, -1 for Silent.
std::vector<int> Keys(vtkDataSetAttributes* attributes)
{
  std::vector<int> keys;
  vtkSignedCharArray* a = vtkSignedCharArray::SafeDownCast(attributes->GetArray("MIDIKey"));
  EXPECT_NE(a, nullptr);
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    keys.push_back(a->GetValue(i));
  }
  return keys;
}

std::vector<int> ExpectedRampKeys(int n)
{
  std::vector<int> keys;
  for (int i = 0; i < n; ++i)
  {
    keys.push_back(CMajor2[std::min(i, 13)]);
  }
  return keys;
}

// A 3 x 1 x 1 chain of hexahedra as an unstructured grid (16 points, 3 cells), with a point
// array equal to 14/3 * x (0..14 over x = 0..3) and a cell array of the cell index * 5.
vtkSmartPointer<vtkUnstructuredGrid> HexChain()
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> px;
  px->SetName("px");
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i)
      {
        points->InsertNextPoint(i, j, k);
        px->InsertNextValue(14.0f / 3.0f * i);
      }
  grid->SetPoints(points);
  auto id = [](int i, int j, int k) { return static_cast<vtkIdType>(i + 4 * (j + 2 * k)); };
  vtkNew<vtkDoubleArray> cx;
  cx->SetName("cx");
  for (int i = 0; i < 3; ++i)
  {
    const vtkIdType hex[8] = { id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0),
      id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1) };
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
    cx->InsertNextValue(5.0 * i);
  }
  grid->GetPointData()->AddArray(px);
  grid->GetCellData()->AddArray(cx);
  return grid;
}
} // namespace

TEST(MIDIField, ImagePointDataRampGivesTheScaleTable)
{
  FilterRun run;
  run.Filter->ComputeScaleDegreeOn(); // ScaleDegree and Frequency are opt-in
  run.Filter->ComputeFrequencyOn();
  auto image = RampImage(Ramp<vtkFloatArray>("f", 15));
  vtkDataSet* out = run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  ASSERT_NE(out, nullptr);
  EXPECT_TRUE(run.Log->Errors.empty());
  EXPECT_EQ(Keys(out->GetPointData()), ExpectedRampKeys(15));
  // f = f_max (14) is in the top degree 13.
  auto* degrees = vtkSignedCharArray::SafeDownCast(out->GetPointData()->GetArray("ScaleDegree"));
  ASSERT_NE(degrees, nullptr);
  EXPECT_EQ(degrees->GetValue(14), 13);
  auto* hz = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Frequency"));
  ASSERT_NE(hz, nullptr);
  EXPECT_NEAR(hz->GetValue(0), 261.6255653005986, 1e-9);
  EXPECT_NEAR(hz->GetValue(5), 440.0, 1e-9);
  // MIDIKey is the active scalar, so ParaView colours by note.
  ASSERT_NE(out->GetPointData()->GetScalars(), nullptr);
  EXPECT_STREQ(out->GetPointData()->GetScalars()->GetName(), "MIDIKey");
  // The input array is passed through untouched.
  EXPECT_NE(out->GetPointData()->GetArray("f"), nullptr);
}

TEST(MIDIField, ActiveInputScalarsArePassedThrough)
{
  FilterRun run;
  vtkNew<vtkImageData> image;
  image->SetDimensions(15, 1, 1);
  image->GetPointData()->SetScalars(Ramp<vtkFloatArray>("f", 15));
  vtkDataSet* out = run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  ASSERT_NE(out->GetPointData()->GetArray("f"), nullptr) << "the mapped array must survive";
  EXPECT_STREQ(out->GetPointData()->GetScalars()->GetName(), "MIDIKey");
}

TEST(MIDIField, TypedDispatchCoversIntegerAndDoubleArrays)
{
  for (int type = 0; type < 3; ++type)
  {
    FilterRun run;
    vtkSmartPointer<vtkDataArray> values;
    if (type == 0)
      values = Ramp<vtkDoubleArray>("f", 15);
    else if (type == 1)
      values = Ramp<vtkIntArray>("f", 15);
    else
      values = Ramp<vtkShortArray>("f", 15);
    vtkDataSet* out =
      run.Execute(RampImage(values), "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    EXPECT_EQ(Keys(out->GetPointData()), ExpectedRampKeys(15)) << values->GetClassName();
  }
}

TEST(MIDIField, ImageCellData)
{
  FilterRun run;
  vtkNew<vtkImageData> image;
  image->SetDimensions(16, 2, 2); // 15 x 1 x 1 cells
  image->GetCellData()->AddArray(Ramp<vtkFloatArray>("c", 15));
  vtkDataSet* out = run.Execute(image, "c", vtkDataObject::FIELD_ASSOCIATION_CELLS);
  EXPECT_EQ(Keys(out->GetCellData()), ExpectedRampKeys(15));
  EXPECT_EQ(out->GetPointData()->GetArray("MIDIKey"), nullptr) << "cell input, cell output";
}

TEST(MIDIField, UnstructuredGridPointAndCellData)
{
  {
    FilterRun run;
    vtkDataSet* out =
      run.Execute(HexChain(), "px", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    ASSERT_TRUE(out && out->IsA("vtkUnstructuredGrid"));
    // px = 0, 14/3, 28/3, 14 on x = 0..3 -> degrees 0, 4, 9, 13 (14/3 = 4.67, 28/3 = 9.33).
    std::vector<int> expected;
    for (int p = 0; p < 16; ++p)
    {
      const int i = p % 4;
      expected.push_back(CMajor2[i == 0 ? 0 : i == 1 ? 4 : i == 2 ? 9 : 13]);
    }
    EXPECT_EQ(Keys(out->GetPointData()), expected);
  }
  {
    FilterRun run;
    vtkDataSet* out = run.Execute(HexChain(), "cx", vtkDataObject::FIELD_ASSOCIATION_CELLS);
    // cx = 0, 5, 10 over range [0, 10] with 14 degrees: 0, 7, 13 (the top closes the range).
    EXPECT_EQ(Keys(out->GetCellData()), (std::vector<int>{ 60, 72, 83 }));
  }
}

TEST(MIDIField, VectorsUseMagnitudeOrAChosenComponent)
{
  vtkNew<vtkDoubleArray> v;
  v->SetName("v");
  v->SetNumberOfComponents(3);
  // Magnitudes 0, 5, 10 (3-4-0 and 6-8-0 triangles); component 2 is 14, 7, 0.
  v->InsertNextTuple3(0, 0, 14);
  v->InsertNextTuple3(3, 4, 7);
  v->InsertNextTuple3(6, 8, 0);
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 1, 1);
  image->GetPointData()->AddArray(v);
  {
    FilterRun run;
    run.Filter->GetMapping()->SetVectorMode(vtkMIDIMapping::MAGNITUDE);
    vtkDataSet* out = run.Execute(image, "v", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    // Magnitudes 14, 8.06, 10 over [8.06, 14]: the first is f_max, the second f_min.
    EXPECT_EQ(Keys(out->GetPointData())[0], 83);
    EXPECT_EQ(Keys(out->GetPointData())[1], 60);
  }
  {
    FilterRun run;
    run.Filter->GetMapping()->SetVectorMode(vtkMIDIMapping::COMPONENT);
    run.Filter->GetMapping()->SetComponent(2);
    vtkDataSet* out = run.Execute(image, "v", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    EXPECT_EQ(Keys(out->GetPointData()), (std::vector<int>{ 83, 72, 60 }));
  }
  {
    FilterRun run;
    run.Filter->GetMapping()->SetVectorMode(vtkMIDIMapping::COMPONENT);
    run.Filter->GetMapping()->SetComponent(3);
    run.Execute(image, "v", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    EXPECT_TRUE(run.Log->HasError("Component 3 does not exist")) << "out-of-range component";
  }
}

TEST(MIDIField, FieldDataRecordsTheMappingAndLeavesTheInputAlone)
{
  FilterRun run;
  auto image = RampImage(Ramp<vtkFloatArray>("f", 15));
  vtkDataSet* out = run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  vtkFieldData* fd = out->GetFieldData();
  auto* scale = vtkStringArray::SafeDownCast(fd->GetAbstractArray("MIDI_Scale"));
  ASSERT_NE(scale, nullptr);
  EXPECT_EQ(scale->GetValue(0), "Major");
  auto* range = vtkDoubleArray::SafeDownCast(fd->GetArray("MIDI_Range"));
  ASSERT_NE(range, nullptr);
  EXPECT_EQ(range->GetValue(0), 0.0);
  EXPECT_EQ(range->GetValue(1), 14.0);
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("MIDI_NoteNames"));
  ASSERT_NE(names, nullptr);
  ASSERT_EQ(names->GetNumberOfValues(), 14);
  EXPECT_EQ(names->GetValue(0), "C4");
  EXPECT_EQ(names->GetValue(13), "B5");
  auto* thresholds = vtkDoubleArray::SafeDownCast(fd->GetArray("MIDI_Thresholds"));
  ASSERT_NE(thresholds, nullptr);
  EXPECT_EQ(thresholds->GetNumberOfTuples(), 15);
  EXPECT_EQ(image->GetFieldData()->GetAbstractArray("MIDI_Scale"), nullptr)
    << "the input's field data must not receive the mapping record";
  EXPECT_STREQ(run.Filter->GetLegendAnnotations(),
    "60;C4;62;D4;64;E4;65;F4;67;G4;69;A4;71;B4;72;C5;74;D5;76;E5;77;F5;79;G5;81;A5;83;B5");
}

TEST(MIDIField, CustomRangeAndPolicies)
{
  auto image = RampImage(Ramp<vtkFloatArray>("f", 15));
  const int policies[] = { vtkMIDIMapping::TONIC, vtkMIDIMapping::CLAMP, vtkMIDIMapping::SILENT };
  // Range [4, 10] with 14 degrees of width 3/7: values 0..3 below, 11..14 above.
  const int below[] = { 60, 60, -1 };
  const int above[] = { 60, 83, -1 };
  for (int i = 0; i < 3; ++i)
  {
    FilterRun run;
    run.Filter->GetMapping()->SetUseCustomRange(true);
    run.Filter->GetMapping()->SetCustomRange(4.0, 10.0);
    run.Filter->GetMapping()->SetOutsideRange(policies[i]);
    vtkDataSet* out = run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    const std::vector<int> keys = Keys(out->GetPointData());
    ASSERT_EQ(keys.size(), 15u);
    EXPECT_EQ(keys[0], below[i]);
    EXPECT_EQ(keys[3], below[i]);
    EXPECT_EQ(keys[4], 60);
    EXPECT_EQ(keys[7], CMajor2[7]); // (7-4)/(6/14) = 7
    EXPECT_EQ(keys[10], 83);
    EXPECT_EQ(keys[11], above[i]);
    EXPECT_EQ(keys[14], above[i]);
  }
}

TEST(MIDIField, NoScalarsIsAnError)
{
  FilterRun run;
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 1);
  run.Execute(image, "missing", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  EXPECT_TRUE(run.Log->HasError("no scalar array")) << "errors: " << run.Log->Errors.size();
}

TEST(MIDIField, EmptyDataWarnsAndPassesThrough)
{
  FilterRun run;
  vtkNew<vtkUnstructuredGrid> empty;
  vtkDataSet* out = run.Execute(empty, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  EXPECT_TRUE(run.Log->HasWarning("empty"));
  EXPECT_TRUE(run.Log->Errors.empty());
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
}

TEST(MIDIField, ConstantFieldIsAllTonicWithAWarning)
{
  FilterRun run;
  vtkNew<vtkFloatArray> c;
  c->SetName("c");
  for (int i = 0; i < 8; ++i)
  {
    c->InsertNextValue(3.25f);
  }
  vtkDataSet* out = run.Execute(RampImage(c), "c", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  EXPECT_TRUE(run.Log->HasWarning("constant"));
  EXPECT_EQ(Keys(out->GetPointData()), std::vector<int>(8, 60));
}

TEST(MIDIField, NaNAndInfFollowThePolicyWithAWarning)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  vtkNew<vtkFloatArray> f;
  f->SetName("f");
  for (float v : { 0.0f, nan, 7.0f, inf, 14.0f, -inf })
  {
    f->InsertNextValue(v);
  }
  auto image = RampImage(f);
  {
    FilterRun run; // Tonic: the data range ignores the non-finite values and they map to C4.
    vtkDataSet* out = run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    EXPECT_TRUE(run.Log->HasWarning("3 NaN or Inf"));
    EXPECT_EQ(Keys(out->GetPointData()), (std::vector<int>{ 60, 60, 72, 60, 83, 60 }));
  }
  {
    FilterRun run;
    run.Filter->GetMapping()->SetOutsideRange(vtkMIDIMapping::CLAMP);
    vtkDataSet* out = run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    EXPECT_EQ(Keys(out->GetPointData()), (std::vector<int>{ 60, 60, 72, 83, 83, 60 }));
  }
  {
    FilterRun run;
    run.Filter->GetMapping()->SetOutsideRange(vtkMIDIMapping::SILENT);
    run.Filter->ComputeFrequencyOn();
    vtkDataSet* out = run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    EXPECT_EQ(Keys(out->GetPointData()), (std::vector<int>{ 60, -1, 72, -1, 83, -1 }));
    auto* hz = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Frequency"));
    ASSERT_NE(hz, nullptr);
    EXPECT_EQ(hz->GetValue(1), 0.0);
  }
}

TEST(MIDIField, AllNonFiniteWarnsAndMapsByPolicy)
{
  FilterRun run;
  vtkNew<vtkFloatArray> f;
  f->SetName("f");
  f->InsertNextValue(std::numeric_limits<float>::quiet_NaN());
  f->InsertNextValue(std::numeric_limits<float>::infinity());
  vtkDataSet* out = run.Execute(RampImage(f), "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  EXPECT_TRUE(run.Log->HasWarning("no finite value"));
  EXPECT_EQ(Keys(out->GetPointData()), (std::vector<int>{ 60, 60 }));
}

TEST(MIDIField, InvertedOrEmptyCustomRangeIsAnError)
{
  for (double hi : { 1.0, 0.5 })
  {
    FilterRun run;
    run.Filter->GetMapping()->SetUseCustomRange(true);
    run.Filter->GetMapping()->SetCustomRange(1.0, hi);
    run.Execute(RampImage(Ramp<vtkFloatArray>("f", 15)), "f",
      vtkDataObject::FIELD_ASSOCIATION_POINTS);
    EXPECT_TRUE(run.Log->HasError("min < max")) << hi;
  }
}

TEST(MIDIField, OctavesPastKey127AreAnError)
{
  FilterRun run;
  run.Filter->GetMapping()->SetOctaves(6); // major from C4: the top degree would be B9 = 131
  run.Execute(RampImage(Ramp<vtkFloatArray>("f", 15)), "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  EXPECT_TRUE(run.Log->HasError("past MIDI key 127"));
  EXPECT_STREQ(run.Filter->GetLegendAnnotations(), "") << "no legend for invalid settings";
}

TEST(MIDIField, MalformedCustomStepsAreAnError)
{
  FilterRun run;
  run.Filter->GetMapping()->SetScale(vtkMIDIMapping::CUSTOM);
  run.Filter->GetMapping()->SetCustomSteps("2 2 H 2");
  run.Execute(RampImage(Ramp<vtkFloatArray>("f", 15)), "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  EXPECT_TRUE(run.Log->HasError("'H' at position 3"));
}

TEST(MIDIField, LargeImageMatchesTheCoreMappingEverywhere)
{
  // Enough values to run the chunked, threaded path (> 2^22 tuples) and to compare every
  // value with an independent per-value evaluation of the documented formula.
  const int nx = 256, ny = 128, nz = 130;
  vtkNew<vtkFloatArray> f;
  f->SetName("f");
  f->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny * nz);
  for (vtkIdType i = 0; i < f->GetNumberOfTuples(); ++i)
  {
    f->SetValue(i, static_cast<float>(std::sin(0.001 * i) * std::cos(0.0007 * i)));
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(nx, ny, nz);
  image->GetPointData()->AddArray(f);
  FilterRun run;
  vtkDataSet* out = run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  auto* keys = vtkSignedCharArray::SafeDownCast(out->GetPointData()->GetArray("MIDIKey"));
  ASSERT_NE(keys, nullptr);
  double range[2];
  run.Filter->GetMappedRange(range);
  vtkIdType mismatches = 0;
  for (vtkIdType i = 0; i < f->GetNumberOfTuples(); ++i)
  {
    const double v = f->GetValue(i);
    int n = static_cast<int>(std::floor((v - range[0]) / ((range[1] - range[0]) / 14.0)));
    n = std::min(std::max(n, 0), 13);
    // Values within 1e-12 of a threshold may round either way in the two evaluations.
    const double t = (v - range[0]) / (range[1] - range[0]) * 14.0;
    if (std::abs(t - std::round(t)) < 1e-9)
    {
      continue;
    }
    mismatches += keys->GetValue(i) != CMajor2[n];
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(MIDIField, DefaultOutputIsOneByteKeysOnly)
{
  // Points: 1 B/voxel of output, MIDIKey only; ScaleDegree and Frequency are opt-in.
  {
    FilterRun run;
    vtkDataSet* out = run.Execute(
      RampImage(Ramp<vtkFloatArray>("f", 15)), "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    ASSERT_NE(out, nullptr);
    EXPECT_TRUE(run.Log->Errors.empty());
    vtkDataArray* keys = out->GetPointData()->GetArray("MIDIKey");
    ASSERT_NE(keys, nullptr);
    EXPECT_NE(vtkSignedCharArray::SafeDownCast(keys), nullptr) << keys->GetClassName();
    EXPECT_EQ(keys->GetDataTypeSize(), 1);
    EXPECT_EQ(keys->GetNumberOfComponents(), 1);
    EXPECT_EQ(out->GetPointData()->GetScalars(), keys) << "MIDIKey stays the active scalars";
    EXPECT_EQ(Keys(out->GetPointData()), ExpectedRampKeys(15));
    EXPECT_EQ(out->GetPointData()->GetAbstractArray("ScaleDegree"), nullptr);
    EXPECT_EQ(out->GetPointData()->GetAbstractArray("Frequency"), nullptr);
    // The tables that give degree and Hz for a key are still recorded.
    EXPECT_NE(out->GetFieldData()->GetArray("MIDI_Keys"), nullptr);
    EXPECT_NE(out->GetFieldData()->GetArray("MIDI_A4Frequency"), nullptr);
  }
  // Cells: the same, and nothing on the points.
  {
    FilterRun run;
    vtkDataSet* out = run.Execute(HexChain(), "cx", vtkDataObject::FIELD_ASSOCIATION_CELLS);
    ASSERT_NE(out, nullptr);
    EXPECT_NE(vtkSignedCharArray::SafeDownCast(out->GetCellData()->GetArray("MIDIKey")), nullptr);
    EXPECT_EQ(out->GetCellData()->GetAbstractArray("ScaleDegree"), nullptr);
    EXPECT_EQ(out->GetCellData()->GetAbstractArray("Frequency"), nullptr);
    EXPECT_EQ(out->GetPointData()->GetAbstractArray("MIDIKey"), nullptr);
    EXPECT_EQ(out->GetPointData()->GetAbstractArray("ScaleDegree"), nullptr);
    EXPECT_EQ(out->GetPointData()->GetAbstractArray("Frequency"), nullptr);
  }
}

TEST(MIDIField, OptInDegreeAndFrequencyAgreeWithKeysAndTheKeyTable)
{
  // f = 0..14 and NaN over the custom range [4, 10], Silent outside, A4 = 442 Hz: in-range
  // degrees 0, 2, 4, 7, 9, 11, 13 (width 3/7) and Silent values below, above and for NaN.
  vtkSmartPointer<vtkFloatArray> f = Ramp<vtkFloatArray>("f", 15);
  f->InsertNextValue(std::numeric_limits<float>::quiet_NaN());
  auto image = RampImage(f);
  FilterRun run;
  run.Filter->GetMapping()->SetUseCustomRange(true);
  run.Filter->GetMapping()->SetCustomRange(4.0, 10.0);
  run.Filter->GetMapping()->SetOutsideRange(vtkMIDIMapping::SILENT);
  run.Filter->GetMapping()->SetA4Frequency(442.0);
  run.Filter->ComputeScaleDegreeOn();
  run.Filter->ComputeFrequencyOn();
  vtkDataSet* out = run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  ASSERT_NE(out, nullptr);
  EXPECT_TRUE(run.Log->Errors.empty());

  auto* keys = vtkSignedCharArray::SafeDownCast(out->GetPointData()->GetArray("MIDIKey"));
  auto* degrees = vtkSignedCharArray::SafeDownCast(out->GetPointData()->GetArray("ScaleDegree"));
  auto* hz = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Frequency"));
  ASSERT_NE(keys, nullptr);
  ASSERT_NE(degrees, nullptr) << "ScaleDegree is a vtkSignedCharArray when on";
  ASSERT_NE(hz, nullptr) << "Frequency is a vtkDoubleArray when on";
  ASSERT_EQ(keys->GetNumberOfTuples(), 16);
  ASSERT_EQ(degrees->GetNumberOfTuples(), 16);
  ASSERT_EQ(hz->GetNumberOfTuples(), 16);
  EXPECT_STREQ(out->GetPointData()->GetScalars()->GetName(), "MIDIKey");

  vtkDataArray* table = out->GetFieldData()->GetArray("MIDI_Keys");
  vtkDataArray* a4 = out->GetFieldData()->GetArray("MIDI_A4Frequency");
  ASSERT_NE(table, nullptr);
  ASSERT_NE(a4, nullptr);
  ASSERT_EQ(table->GetNumberOfTuples(), 14);
  EXPECT_EQ(a4->GetTuple1(0), 442.0);
  for (int d = 0; d < 14; ++d)
  {
    EXPECT_EQ(table->GetTuple1(d), CMajor2[d]) << "MIDI_Keys[" << d << "]";
  }

  const std::vector<int> expectedDegrees = { -1, -1, -1, -1, 0, 2, 4, 7, 9, 11, 13, -1, -1, -1,
    -1, -1 };
  for (vtkIdType i = 0; i < 16; ++i)
  {
    const int key = keys->GetValue(i);
    const int degree = degrees->GetValue(i);
    EXPECT_EQ(degree, expectedDegrees[i]) << "value " << i;
    if (degree < 0)
    {
      // Silent: key -1, degree -1, 0 Hz.
      EXPECT_EQ(key, -1) << "value " << i;
      EXPECT_EQ(hz->GetValue(i), 0.0) << "value " << i;
      continue;
    }
    ASSERT_LT(degree, 14);
    EXPECT_EQ(key, static_cast<int>(table->GetTuple1(degree))) << "degree " << degree;
    const double want = a4->GetTuple1(0) * std::exp2((key - 69.0) / 12.0);
    EXPECT_NEAR(hz->GetValue(i), want, 1e-9 * want) << "key " << key;
  }
  // An independent anchor: f = 4 is the tonic C4, 442 * 2^(-9/12) Hz.
  EXPECT_NEAR(hz->GetValue(4), 262.81477241560134, 1e-9 * 262.8);

  // Switched off again, the next execution drops them; MIDIKey is unchanged.
  run.Filter->SetComputeScaleDegree(false);
  run.Filter->SetComputeFrequency(false);
  run.Filter->Update();
  out = vtkDataSet::SafeDownCast(run.Filter->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->GetPointData()->GetAbstractArray("ScaleDegree"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetAbstractArray("Frequency"), nullptr);
  EXPECT_EQ(Keys(out->GetPointData()),
    (std::vector<int>{ -1, -1, -1, -1, 60, 64, 67, 72, 76, 79, 83, -1, -1, -1, -1, -1 }));
}

// The outputs' ranges go to VTK's range cache (so that ParaView's data information does not
// scan them): each cached range must equal the range a fresh scan of the same values gives,
// for keys, degrees and frequencies, with the policy's silent -1 and out-of-range values in.
TEST(MIDIField, CachedOutputRangesEqualAFreshScan)
{
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName("f");
  for (int i = 0; i < 4000; ++i)
  {
    values->InsertNextValue(static_cast<float>(std::sin(i * 0.01) * 3.0));
  }
  values->SetValue(17, std::numeric_limits<float>::quiet_NaN());
  for (int policy : { vtkMIDIMapping::TONIC, vtkMIDIMapping::SILENT, vtkMIDIMapping::CLAMP })
  {
    FilterRun run;
    run.Filter->ComputeScaleDegreeOn();
    run.Filter->ComputeFrequencyOn();
    run.Filter->GetMapping()->SetOutsideRange(policy);
    run.Filter->GetMapping()->SetUseCustomRange(true);
    run.Filter->GetMapping()->SetCustomRange(-1.0, 2.0); // values outside on both sides
    vtkDataSet* out = run.Execute(RampImage(values), "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
    for (const char* name : { "MIDIKey", "ScaleDegree", "Frequency" })
    {
      vtkDataArray* array = out->GetPointData()->GetArray(name);
      ASSERT_NE(array, nullptr) << name;
      vtkSmartPointer<vtkDataArray> fresh = vtk::TakeSmartPointer(array->NewInstance());
      fresh->DeepCopy(array); // DeepCopy drops the cached ranges
      double cached[2], scanned[2], cachedFinite[2], scannedFinite[2];
      array->GetRange(cached, 0);
      fresh->GetRange(scanned, 0);
      array->GetFiniteRange(cachedFinite, 0);
      fresh->GetFiniteRange(scannedFinite, 0);
      EXPECT_EQ(cached[0], scanned[0]) << name << " policy " << policy;
      EXPECT_EQ(cached[1], scanned[1]) << name << " policy " << policy;
      EXPECT_EQ(cachedFinite[0], scannedFinite[0]) << name << " policy " << policy;
      EXPECT_EQ(cachedFinite[1], scannedFinite[1]) << name << " policy " << policy;
    }
  }
}

// Re-executions reuse the filter's kept key arrays only when no output holds them: an output
// someone kept (as ParaView's post-filter keeps the previous one) must never change, and with
// one output held the filter alternates between two arrays instead of allocating.
TEST(MIDIField, KeptArraysAreReusedOnlyWhenNoOutputHoldsThem)
{
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName("f");
  for (int i = 0; i < 1000; ++i)
  {
    values->InsertNextValue(static_cast<float>(i % 100));
  }
  auto image = RampImage(values);
  FilterRun run;
  const auto keysNow = [&]() {
    run.Filter->Update();
    return vtkSignedCharArray::SafeDownCast(
      vtkDataSet::SafeDownCast(run.Filter->GetOutputDataObject(0))->GetPointData()->GetArray("MIDIKey"));
  };
  run.Execute(image, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS);
  vtkSmartPointer<vtkSignedCharArray> held = keysNow(); // like ParaView's post-filter
  const std::vector<int> heldValues = Keys(
    vtkDataSet::SafeDownCast(run.Filter->GetOutputDataObject(0))->GetPointData());
  std::vector<vtkSignedCharArray*> seen;
  for (int tonic : { 62, 64, 65, 67 })
  {
    run.Filter->GetMapping()->SetTonicKey(tonic);
    vtkSignedCharArray* keys = keysNow();
    EXPECT_NE(keys, held.Get()) << "wrote into an array an earlier output still holds";
    EXPECT_EQ(keys->GetValue(0), tonic);
    seen.push_back(keys);
  }
  // The held array is untouched, and with it held the filter alternated between two others.
  for (vtkIdType i = 0; i < held->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(held->GetValue(i), heldValues[static_cast<std::size_t>(i)]) << i;
  }
  EXPECT_EQ(seen[0], seen[1]) << "nothing held the previous output: its array is reused";
  EXPECT_EQ(seen[2], seen[3]);
}
