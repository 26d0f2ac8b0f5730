// VTK-level tests of vtkSonicAudioPlayer on OpenAL's loopback device: a spatialised Ray
// Sonification table plays its Left and Right columns bit for bit, a mono table plays Mono on
// both channels, and a missing table, a table without audio or a device that does not exist
// give clear errors; PlayNotes sounds each previewed MIDI key at its frequency (the DFT peak of
// each note's slot within 1 Hz) in turn; PlayAlarmCue sounds the core's earcon. The player core
// itself is tested in Testing/Audio/TestAudioPlayer.cxx. Where OpenAL Soft (1.20 and later)
// fades by itself around the end or a new start, the frames it fades are left out as
// Testing/Audio/OpenALClickRemoval.h says; everything else is bit for bit on every version.
#include "../Audio/OpenALClickRemoval.h"
#include "vtkMIDIMapping.h"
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
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
// The frequency in [lo, hi] Hz with the largest Hann-windowed DFT magnitude of x (rate 48 kHz),
// searched on a 0.1 Hz grid: a brute-force DFT, fine for a few thousand samples.
double PeakFrequency(const std::vector<double>& x, double lo, double hi)
{
  const double pi = 3.14159265358979323846;
  const size_t n = x.size();
  std::vector<double> w(n);
  for (size_t i = 0; i < n; ++i)
  {
    w[i] = x[i] * (0.5 - 0.5 * std::cos(2.0 * pi * static_cast<double>(i) / static_cast<double>(n - 1)));
  }
  double best = lo, bestPower = -1.0;
  for (double f = lo; f <= hi; f += 0.1)
  {
    // Rotating phasor: cheap and accurate enough over 14400 samples.
    const double step = 2.0 * pi * f / 48000.0;
    const double cs = std::cos(step), sn = std::sin(step);
    double c = 1.0, s = 0.0, re = 0.0, im = 0.0;
    for (size_t i = 0; i < n; ++i)
    {
      re += w[i] * c;
      im -= w[i] * s;
      const double c2 = c * cs - s * sn;
      s = s * cs + c * sn;
      c = c2;
    }
    if (re * re + im * im > bestPower)
    {
      bestPower = re * re + im * im;
      best = f;
    }
  }
  return best;
}
// A Mono audio table of n samples of `value` at `sampleRate`.
vtkSmartPointer<vtkTable> ConstantMono(float value, vtkIdType n, double sampleRate)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkFloatArray> mono;
  mono->SetName("Mono");
  mono->SetNumberOfTuples(n);
  mono->FillValue(value);
  table->AddColumn(mono);
  vtkNew<vtkDoubleArray> rate;
  rate->SetName("SampleRate");
  rate->InsertNextValue(sampleRate);
  table->GetFieldData()->AddArray(rate);
  return table;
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
  const std::vector<float> out = Render(
    player, static_cast<int>(n + sonicvolume::testing::OpenALClickRemovalFrames) + 100);
  vtkDataArray* left = vtkDataArray::SafeDownCast(audio->GetColumnByName("Left"));
  vtkDataArray* right = vtkDataArray::SafeDownCast(audio->GetColumnByName("Right"));
  for (vtkIdType i = 0; i < n; ++i)
  {
    ASSERT_EQ(out[2 * i], static_cast<float>(left->GetTuple1(i))) << i;
    ASSERT_EQ(out[2 * i + 1], static_cast<float>(right->GetTuple1(i))) << i;
  }
  size_t bad = 0;
  EXPECT_TRUE(sonicvolume::testing::SilentAfterClickRemoval(out, n, out.size() / 2, &bad))
    << "frame " << bad << ": (" << out[2 * bad] << ", " << out[2 * bad + 1] << "), the last ("
    << out[2 * n - 2] << ", " << out[2 * n - 1] << ")";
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

  vtkSmartPointer<vtkTable> table = ConstantMono(0.25f, 100, 44100.0);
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

TEST(SonicAudioPlayer, PlayNotesSoundsEachKeyAtItsFrequency)
{
  (void)ConfigureOpenAL;
  vtkNew<vtkSonicAudioPlayer> player;
  vtkNew<Errors> errors;
  player->AddObserver(vtkCommand::ErrorEvent, errors);
  player->SetDevice("loopback");
  EXPECT_FALSE(player->PlayNotes());
  EXPECT_NE(std::string(player->GetLastError()).find("no notes"), std::string::npos);
  player->AddNoteKey(128);
  EXPECT_FALSE(player->PlayNotes());
  EXPECT_NE(std::string(player->GetLastError()).find("outside MIDI"), std::string::npos);
  player->ClearNoteKeys();

  // A4 then E5 (an interval a listener hears at once), 0.3 s each.
  const int keys[2] = { 69, 76 };
  for (int key : keys)
  {
    player->AddNoteKey(key);
  }
  EXPECT_EQ(player->GetNumberOfNoteKeys(), 2);
  EXPECT_EQ(player->GetNoteKey(1), 76);
  player->SetNoteDuration(0.3);
  ASSERT_TRUE(player->PlayNotes()) << player->GetLastError();
  EXPECT_STREQ(player->GetLastError(), "");
  EXPECT_STREQ(player->GetChannels(), "Notes");
  EXPECT_EQ(player->GetPlaying(), 1);
  EXPECT_NEAR(player->GetDuration(), 0.6, 1.0 / 48000);
  const int frames = static_cast<int>(0.6 * 48000);
  const std::vector<float> out = Render(player, frames + 480);
  EXPECT_EQ(player->GetPlaying(), 0) << "stops after the last note";
  double peak = 0.0;
  for (int i = 0; i < frames; ++i)
  {
    ASSERT_EQ(out[2 * i], out[2 * i + 1]) << "mono on both channels, frame " << i;
    peak = std::max(peak, static_cast<double>(std::abs(out[2 * i])));
  }
  EXPECT_GT(peak, 0.3) << "audible";
  EXPECT_LE(peak, 0.5 + 1e-6) << "each note at amplitude 0.5";
  for (int n = 0; n < 2; ++n)
  {
    // The note's slot without its first and last 10 ms (attack, release).
    std::vector<double> slot;
    for (int i = n * 14400 + 480; i < (n + 1) * 14400 - 480; ++i)
    {
      slot.push_back(out[2 * i]);
    }
    const double expected = vtkMIDIMapping::KeyToFrequency(keys[n]);
    EXPECT_NEAR(PeakFrequency(slot, 200.0, 1000.0), expected, 1.0)
      << vtkMIDIMapping::KeyName(keys[n]) << " (" << expected << " Hz)";
  }
  EXPECT_NEAR(vtkMIDIMapping::KeyToFrequency(69), 440.0, 1e-12);
  EXPECT_NEAR(vtkMIDIMapping::KeyToFrequency(76, 432.0), 432.0 * std::pow(2.0, 7.0 / 12.0), 1e-9);
  EXPECT_EQ(vtkMIDIMapping::KeyName(60), "C4");
  EXPECT_EQ(vtkMIDIMapping::KeyName(61), "C#4");

  // Play after the notes loads the table again: a constant 0.25 plays.
  vtkSmartPointer<vtkTable> table = ConstantMono(0.25f, 100, 48000.0);
  player->SetInputData(table);
  ASSERT_TRUE(player->Play()) << player->GetLastError();
  EXPECT_STREQ(player->GetChannels(), "Mono");
  // After OpenAL's gain ramp on a new start (none before 1.20), exactly the table's 0.25.
  EXPECT_EQ(Render(player, 100)[2 * 99], 0.25f);
  // And the same notes again replace it.
  ASSERT_TRUE(player->PlayNotes()) << player->GetLastError();
  EXPECT_NEAR(player->GetDuration(), 0.6, 1.0 / 48000);
  EXPECT_EQ(errors->Messages.size(), 2u);
}

// The alarm cue (PlayAlarmCue, the dock's background mode): the core's earcon, four 40 ms tones
// alternating A6 and D#7 (1760 and 2489 Hz at A4 = 440 Hz), tuned from NoteA4Frequency, and
// then the table plays again. Each tone's peak is found in its slot without 5 ms at each end
// (ramps): a 30 ms Hann window resolves a pure tone's peak to a few Hz, and 10 Hz is a tenth
// of the semitone there, so a wrong tone or tuning fails.
TEST(SonicAudioPlayer, PlayAlarmCuePlaysTheCoreEarcon)
{
  (void)ConfigureOpenAL;
  vtkNew<vtkSonicAudioPlayer> player;
  player->SetDevice("loopback");
  for (const double a4 : { 440.0, 432.0 })
  {
    player->SetNoteA4Frequency(a4);
    ASSERT_TRUE(player->PlayAlarmCue()) << player->GetLastError();
    EXPECT_STREQ(player->GetChannels(), "AlarmCue");
    EXPECT_NEAR(player->GetDuration(), 0.16, 1.0 / 48000);
    const int frames = static_cast<int>(0.16 * 48000);
    const std::vector<float> out = Render(player, frames + 480);
    EXPECT_EQ(player->GetPlaying(), 0) << "stops after the cue";
    double peak = 0.0;
    for (int i = 0; i < frames; ++i)
    {
      peak = std::max(peak, static_cast<double>(std::abs(out[2 * i])));
    }
    // Measured 0.226: each 40 ms tone starts at amplitude 0.5 but has decayed by its end, so
    // the ramp-in never reaches 0.5. Above 0.15 it is clearly audible (and not silent).
    EXPECT_GT(peak, 0.15) << "audible";
    EXPECT_LE(peak, 0.5 + 1e-6) << "each tone at amplitude 0.5";
    for (int n = 0; n < 4; ++n)
    {
      std::vector<double> slot;
      for (int i = n * 1920 + 240; i < (n + 1) * 1920 - 240; ++i)
      {
        slot.push_back(out[2 * i]);
      }
      const double expected = 4.0 * a4 * (n % 2 == 0 ? 1.0 : std::pow(2.0, 0.5));
      EXPECT_NEAR(PeakFrequency(slot, 1500.0, 2800.0), expected, 10.0) << "tone " << n << ", A4 " << a4;
    }
  }
  // Play afterwards loads the table again.
  vtkSmartPointer<vtkTable> table = ConstantMono(0.25f, 100, 48000.0);
  player->SetInputData(table);
  ASSERT_TRUE(player->Play()) << player->GetLastError();
  EXPECT_STREQ(player->GetChannels(), "Mono");
  // After OpenAL's gain ramp on a new start (none before 1.20), exactly the table's 0.25.
  EXPECT_EQ(Render(player, 100)[2 * 99], 0.25f);
  player->SetNoteA4Frequency(0.0);
  EXPECT_FALSE(player->PlayAlarmCue());
  EXPECT_NE(std::string(player->GetLastError()).find("positive frequency"), std::string::npos);
}
