// VTK-level tests of vtkSonicAudioPlayer on OpenAL's loopback device: a spatialised Ray
// Sonification table plays its Left and Right columns bit for bit, a mono table plays Mono on
// both channels, and a missing table, a table without audio or a device that does not exist
// give clear errors. The player core itself is tested in Testing/Core/TestAudioPlayer.cxx.
#include "vtkRaySonification.h"
#include "vtkSonicAudioPlayer.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace
{
// No user alsoft.conf (e.g. hrtf=true) may change what the loopback device renders.
const int ConfigureOpenAL = setenv("ALSOFT_CONF", "/dev/null", 1);

class Errors : public vtkCommand
{
public:
  static Errors* New() { return new Errors; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (event == vtkCommand::ErrorEvent)
      this->Messages.push_back(data ? static_cast<const char*>(data) : "");
  }
  std::vector<std::string> Messages;
};

std::vector<float> Render(vtkSonicAudioPlayer* player, int frames)
{
  std::vector<float> out(2 * static_cast<size_t>(frames));
  EXPECT_TRUE(player->RenderLoopback(out.data(), frames)) << player->GetLastError();
  return out;
}
} // namespace

TEST(SonicAudioPlayer, PlaysRaySonificationLeftAndRightBitExactly)
{
  (void)ConfigureOpenAL;
  vtkNew<vtkImageData> image;
  image->SetDimensions(15, 2, 2);
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  f->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    f->SetValue(p, x[0]);
  }
  image->GetPointData()->SetScalars(f);
  vtkNew<vtkRaySonification> ray;
  ray->SetInputData(image);
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0.0, 0.5, 0.5);
  ray->SetPoint2(14.0, 0.5, 0.5);
  ray->SetTotalDuration(0.25);
  ray->SetSpatialization(vtkRaySonification::HRTF);
  ray->Update();
  vtkTable* audio = vtkTable::SafeDownCast(ray->GetOutputDataObject(0));
  ASSERT_NE(audio, nullptr);

  vtkNew<vtkSonicAudioPlayer> player;
  player->SetDevice("loopback");
  player->SetInputData(audio);
  ASSERT_TRUE(player->Play()) << player->GetLastError();
  EXPECT_STREQ(player->GetChannels(), "Left,Right");
  EXPECT_EQ(player->GetPlaying(), 1);
  const vtkIdType n = audio->GetNumberOfRows();
  EXPECT_NEAR(player->GetDuration(), n / 48000.0, 1e-12);
  const std::vector<float> out = Render(player, static_cast<int>(n) + 100);
  vtkDataArray* left = vtkDataArray::SafeDownCast(audio->GetColumnByName("Left"));
  vtkDataArray* right = vtkDataArray::SafeDownCast(audio->GetColumnByName("Right"));
  for (vtkIdType i = 0; i < n; ++i)
  {
    ASSERT_EQ(out[2 * i], static_cast<float>(left->GetTuple1(i))) << i;
    ASSERT_EQ(out[2 * i + 1], static_cast<float>(right->GetTuple1(i))) << i;
  }
  EXPECT_EQ(out[2 * n], 0.0f);
  EXPECT_EQ(player->GetPlaying(), 0) << "stops at the end";
  EXPECT_NEAR(player->GetPosition(), player->GetDuration(), 1e-12);

  // Mono after a re-render: the new table is loaded at the next Play.
  ray->SetSpatialization(vtkRaySonification::MONO);
  ray->Update();
  audio = vtkTable::SafeDownCast(ray->GetOutputDataObject(0));
  player->SetInputData(audio);
  ASSERT_TRUE(player->Play()) << player->GetLastError();
  EXPECT_STREQ(player->GetChannels(), "Mono");
  const std::vector<float> mono = Render(player, 1000);
  vtkDataArray* m = vtkDataArray::SafeDownCast(audio->GetColumnByName("Mono"));
  for (vtkIdType i = 0; i < 1000; ++i)
  {
    ASSERT_EQ(mono[2 * i], static_cast<float>(m->GetTuple1(i)));
    ASSERT_EQ(mono[2 * i + 1], static_cast<float>(m->GetTuple1(i)));
  }
  player->Pause();
  EXPECT_EQ(player->GetState(), 2);
  player->Seek(0.1);
  EXPECT_NEAR(player->GetPosition(), 0.1, 1.0 / 48000);
  player->Stop();
  EXPECT_EQ(player->GetState(), 0);
  EXPECT_EQ(player->GetPosition(), 0.0);
}

TEST(SonicAudioPlayer, ClearErrors)
{
  vtkNew<vtkSonicAudioPlayer> player;
  vtkNew<Errors> errors;
  player->AddObserver(vtkCommand::ErrorEvent, errors);
  player->SetDevice("loopback");
  EXPECT_FALSE(player->Play());
  EXPECT_NE(std::string(player->GetLastError()).find("no audio table"), std::string::npos);

  vtkNew<vtkTable> empty;
  vtkNew<vtkDoubleArray> time;
  time->SetName("Time");
  time->SetNumberOfTuples(10);
  empty->AddColumn(time);
  player->SetInputData(empty);
  EXPECT_FALSE(player->Play());
  EXPECT_NE(std::string(player->GetLastError()).find("no audio column"), std::string::npos);

  vtkNew<vtkTable> table;
  vtkNew<vtkFloatArray> mono;
  mono->SetName("Mono");
  mono->SetNumberOfTuples(100);
  mono->FillValue(0.25f);
  table->AddColumn(mono);
  vtkNew<vtkDoubleArray> rate;
  rate->SetName("SampleRate");
  rate->InsertNextValue(44100.0);
  table->GetFieldData()->AddArray(rate);
  player->SetDevice("SonicVolume no such device");
  player->SetInputData(table);
  EXPECT_FALSE(player->Play());
  EXPECT_NE(std::string(player->GetLastError()).find("could not open"), std::string::npos)
    << player->GetLastError();
  EXPECT_EQ(player->GetPlaying(), 0);
  EXPECT_EQ(errors->Messages.size(), 3u);

  player->SetDevice("loopback"); // at the table's rate
  ASSERT_TRUE(player->Play()) << player->GetLastError();
  const std::vector<float> out = Render(player, 100);
  EXPECT_EQ(out[0], 0.25f);
  EXPECT_NEAR(player->GetDuration(), 100 / 44100.0, 1e-12);
  EXPECT_STREQ(player->GetLastError(), "");
}
