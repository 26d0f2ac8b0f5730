// VTK-level tests of Ray Sonification's spatialisation: Left/Right columns instead of Mono,
// the side the sound comes from as the scan moves past the listener (explicit and automatic
// listeners; the automatic one is checked against its documented camera formula), no
// re-march for spatial settings, the scan geometry in the field data, and HRTF file errors.
// Ground truth is geometric (which side of the listener the source is on); the renderer's
// accuracy is tested in the core (Testing/Core/TestBinaural.cxx).
#include "vtkRaySonification.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace
{
class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)
      .push_back(data ? static_cast<const char*>(data) : "");
  }
  bool HasError(const std::string& part) const
  {
    for (const auto& s : this->Errors)
      if (s.find(part) != std::string::npos)
        return true;
    return false;
  }
  std::vector<std::string> Errors, Warnings;
};

// f = |x - 7| on a 15 x 2 x 2 grid of spacing 1: x in [0, 14], y and z in [0, 1]. The scan
// along x plays the same notes backwards in its second half, so the two halves have the same
// spectra and a listener facing the middle hears them mirrored.
vtkSmartPointer<vtkImageData> Ramp()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(15, 2, 2);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    values->SetValue(p, std::abs(x[0] - 7.0));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

struct Scan
{
  vtkNew<vtkRaySonification> Filter;
  vtkNew<Messages> Log;
  vtkSmartPointer<vtkImageData> Image = Ramp();
  Scan()
  {
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Log);
    this->Filter->AddObserver(vtkCommand::WarningEvent, this->Log);
    this->Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
    this->Filter->SetInputData(this->Image);
    // Along x through the middle of the slab: from x = 0 to x = 14 in 1 s.
    this->Filter->SetPoint1(0.0, 0.5, 0.5);
    this->Filter->SetPoint2(14.0, 0.5, 0.5);
    this->Filter->SetTotalDuration(1.0);
  }
  vtkTable* Audio() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(0)); }
  std::vector<float> Column(const char* name)
  {
    std::vector<float> v;
    vtkDataArray* a = vtkDataArray::SafeDownCast(this->Audio()->GetColumnByName(name));
    for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
      v.push_back(static_cast<float>(a->GetTuple1(i)));
    return v;
  }
  // Level difference left over right (dB) over a fraction [a, b) of the audio.
  double Ild(double a, double b)
  {
    const std::vector<float> l = this->Column("Left"), r = this->Column("Right");
    double el = 0.0, er = 0.0;
    for (size_t i = static_cast<size_t>(a * l.size()); i < static_cast<size_t>(b * l.size()); ++i)
    {
      el += double(l[i]) * l[i];
      er += double(r[i]) * r[i];
    }
    return 10.0 * std::log10(el / er);
  }
  // Interaural time difference (samples, positive when the left ear leads) over [a, b): the
  // lag maximising sum L[n] R[n + lag] within +-20 samples (0.42 ms, below half the period of
  // the highest note, B5, so the peak is not ambiguous).
  int Itd(double a, double b)
  {
    const std::vector<float> l = this->Column("Left"), r = this->Column("Right");
    const size_t from = static_cast<size_t>(a * l.size()) + 20, to = static_cast<size_t>(b * l.size()) - 20;
    int best = 0;
    double bestValue = -1.0;
    for (int lag = -20; lag <= 20; ++lag)
    {
      double c = 0.0;
      for (size_t i = from; i < to; ++i)
      {
        c += double(l[i]) * r[i + lag];
      }
      if (c > bestValue)
      {
        bestValue = c;
        best = lag;
      }
    }
    return best;
  }
};
} // namespace

TEST(RaySpatialization, LeftRightColumnsFollowTheSourceWithoutReMarching)
{
  Scan s;
  s.Filter->Update();
  ASSERT_TRUE(s.Log->Errors.empty());
  EXPECT_EQ(s.Filter->GetNumberOfMarches(), 1);
  EXPECT_EQ(s.Audio()->GetNumberOfColumns(), 2); // Time, Mono
  ASSERT_NE(s.Audio()->GetColumnByName("Mono"), nullptr);
  const vtkIdType rows = s.Audio()->GetNumberOfRows();
  // Where the source is: the scan from the entry to the exit point over ScanDuration.
  vtkFieldData* fd = s.Audio()->GetFieldData();
  double entry[3], exit[3];
  vtkDataArray::SafeDownCast(fd->GetAbstractArray("ScanEntry"))->GetTuple(0, entry);
  vtkDataArray::SafeDownCast(fd->GetAbstractArray("ScanExit"))->GetTuple(0, exit);
  EXPECT_NEAR(entry[0], 0.0, 1e-12);
  EXPECT_NEAR(exit[0], 14.0, 1e-12);
  EXPECT_NEAR(entry[1], 0.5, 1e-12);
  EXPECT_NEAR(vtkDataArray::SafeDownCast(fd->GetAbstractArray("ScanDuration"))->GetTuple1(0), 1.0, 1e-12);

  // A listener south of the middle of the scan, facing +y with +z up: its left is -x, so the
  // scan starts on its left (35 degrees) and ends on its right.
  s.Filter->SetListenerMode(vtkRaySonification::EXPLICIT);
  s.Filter->SetListenerPosition(7.0, -10.0, 0.5);
  s.Filter->SetListenerForward(0.0, 1.0, 0.0);
  s.Filter->SetListenerUp(0.0, 0.0, 1.0);
  for (int mode : { vtkRaySonification::HRTF, vtkRaySonification::STEREO_PAN })
  {
    s.Filter->SetSpatialization(mode);
    s.Filter->Update();
    ASSERT_TRUE(s.Log->Errors.empty()) << s.Log->Errors.front();
    EXPECT_EQ(s.Filter->GetNumberOfMarches(), 1) << "spatial settings must not re-march";
    vtkTable* audio = s.Audio();
    EXPECT_EQ(audio->GetNumberOfColumns(), 3); // Time, Left, Right
    EXPECT_EQ(audio->GetColumnByName("Mono"), nullptr);
    ASSERT_NE(audio->GetColumnByName("Left"), nullptr);
    ASSERT_NE(audio->GetColumnByName("Right"), nullptr);
    EXPECT_EQ(audio->GetNumberOfRows(), rows);
    for (const char* name : { "Left", "Right" })
    {
      for (float x : s.Column(name))
      {
        ASSERT_TRUE(std::isfinite(x) && std::abs(x) <= 0.8911f) << name;
      }
    }
    // The first fifth is on the left (the source 23 to 35 degrees left), the last fifth on
    // the right. Constant-power pan: 20 log10(cot(pi/4 (1 - sin(az)))) = 5.7 to 9.1 dB, so
    // more than 3 dB. KEMAR at these notes (C4..B5, where the head shadow is still weak):
    // more than 1 dB, and the left ear leads by about Woodworth's 0.20-0.30 ms (10-14
    // samples), so by more than 5 samples. The halves mirror each other within 1 dB (KEMAR
    // is not exactly symmetric).
    const double ildStart = s.Ild(0.0, 0.2), ildEnd = s.Ild(0.8, 1.0);
    EXPECT_GT(ildStart, mode == vtkRaySonification::HRTF ? 1.0 : 3.0) << mode;
    EXPECT_LT(ildEnd, mode == vtkRaySonification::HRTF ? -1.0 : -3.0) << mode;
    EXPECT_NEAR(ildStart, -ildEnd, 1.0) << "mirror-symmetric scan, mode " << mode;
    if (mode == vtkRaySonification::HRTF)
    {
      EXPECT_GT(s.Itd(0.0, 0.2), 5);
      EXPECT_LT(s.Itd(0.8, 1.0), -5);
    }
    else
    {
      EXPECT_EQ(s.Itd(0.0, 0.2), 0) << "panning has no delay";
    }
    std::printf("mode %d: ILD %+.2f / %+.2f dB, ITD %+d / %+d samples\n", mode, ildStart, ildEnd,
      s.Itd(0.0, 0.2), s.Itd(0.8, 1.0));
    const std::string described =
      vtkStringArray::SafeDownCast(audio->GetFieldData()->GetAbstractArray("Spatialization"))->GetValue(0);
    EXPECT_NE(described.find(mode == vtkRaySonification::HRTF ? "SOFA" : "pan"), std::string::npos)
      << described;
  }
  s.Filter->SetReferenceDistance(3.0);
  s.Filter->SetListenerPosition(7.0, -12.0, 0.5);
  s.Filter->Update();
  EXPECT_EQ(s.Filter->GetNumberOfMarches(), 1);
  s.Filter->SetSpatialization(vtkRaySonification::MONO);
  s.Filter->Update();
  EXPECT_EQ(s.Filter->GetNumberOfMarches(), 1);
  EXPECT_NE(s.Audio()->GetColumnByName("Mono"), nullptr);
  EXPECT_EQ(s.Audio()->GetColumnByName("Left"), nullptr);
}

TEST(RaySpatialization, AutomaticListenerIsParaViewsDefaultCamera)
{
  // Automatic: looking down -z at the centre (7, 0.5, 0.5) from radius / sin(15 deg) above,
  // +y up (so its left is -x, the screen's left). Radius = half the diagonal of
  // [0,14]x[0,1]x[0,1]. The same audio must come out of the explicit listener there.
  Scan a;
  a.Filter->SetSpatialization(vtkRaySonification::HRTF);
  a.Filter->Update();
  ASSERT_TRUE(a.Log->Errors.empty());
  // From above the source is at most 14 degrees off centre: Woodworth 0.11 ms (5 samples).
  EXPECT_GT(a.Itd(0.0, 0.2), 2) << "x = 0 is on the screen's left: the left ear leads";
  EXPECT_LT(a.Itd(0.8, 1.0), -2);
  EXPECT_GT(a.Ild(0.0, 0.2), 0.0);
  EXPECT_LT(a.Ild(0.8, 1.0), 0.0);
  std::printf("automatic: ILD %+.2f / %+.2f dB, ITD %+d / %+d samples\n", a.Ild(0.0, 0.2),
    a.Ild(0.8, 1.0), a.Itd(0.0, 0.2), a.Itd(0.8, 1.0));
  const std::vector<float> automaticLeft = a.Column("Left");

  Scan e;
  e.Filter->SetSpatialization(vtkRaySonification::HRTF);
  e.Filter->SetListenerMode(vtkRaySonification::EXPLICIT);
  const double radius = 0.5 * std::sqrt(14.0 * 14.0 + 1.0 + 1.0);
  e.Filter->SetListenerPosition(7.0, 0.5, 0.5 + radius / std::sin(15.0 * M_PI / 180.0));
  e.Filter->SetListenerForward(0.0, 0.0, -1.0);
  e.Filter->SetListenerUp(0.0, 1.0, 0.0);
  e.Filter->Update();
  const std::vector<float> explicitLeft = e.Column("Left");
  ASSERT_EQ(automaticLeft.size(), explicitLeft.size());
  for (size_t i = 0; i < explicitLeft.size(); ++i)
  {
    ASSERT_NEAR(automaticLeft[i], explicitLeft[i], 1e-6) << i; // same listener up to rounding
  }
}

TEST(RaySpatialization, HrtfFileErrorsAreClearAndMonoSkipsTheHrtf)
{
  Scan s;
  s.Filter->SetHRTFFile("/nonexistent/sonicvolume/missing.sofa");
  s.Filter->Update(); // Mono: the HRTF is never opened
  EXPECT_TRUE(s.Log->Errors.empty());

  s.Filter->SetSpatialization(vtkRaySonification::HRTF);
  s.Filter->Update();
  EXPECT_TRUE(s.Log->HasError("/nonexistent/sonicvolume/missing.sofa")) << "names the file";
  EXPECT_TRUE(s.Log->HasError("HRTF"));

  // A truncated copy of the real file.
  const std::string truncated = std::string(SONIC_FILTERS_TMP) + "/truncated.sofa";
  {
    std::ifstream in("/usr/share/libmysofa/default.sofa", std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream out(truncated, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 3));
  }
  s.Log->Errors.clear();
  s.Filter->SetHRTFFile(truncated.c_str());
  s.Filter->Update();
  EXPECT_TRUE(s.Log->HasError("cannot read HRTF file")) << (s.Log->Errors.empty() ? "" : s.Log->Errors[0]);

  s.Log->Errors.clear();
  s.Filter->SetHRTFFile("/usr/share/libmysofa/default.sofa");
  s.Filter->Update();
  EXPECT_TRUE(s.Log->Errors.empty());
  EXPECT_NE(s.Audio()->GetColumnByName("Left"), nullptr);
  EXPECT_EQ(s.Filter->GetNumberOfMarches(), 1);

  // A degenerate explicit listener (up along forward) is an error, not garbage.
  s.Filter->SetListenerMode(vtkRaySonification::EXPLICIT);
  s.Filter->SetListenerForward(0.0, 1.0, 0.0);
  s.Filter->SetListenerUp(0.0, 2.0, 0.0);
  s.Filter->Update();
  EXPECT_TRUE(s.Log->HasError("parallel"));
}
