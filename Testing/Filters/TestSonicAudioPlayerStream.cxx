// VTK-level tests of vtkSonicAudioPlayer's live stream on OpenAL's loopback device (checked on
// its sample clock, never the wall clock): StreamAudio plays a part of a Ray Sonification's
// audio bit for bit between the fades, StreamChord sounds exactly the keys the ray's modes
// sound (DFT peaks within 1 Hz of their frequencies, nothing at a key it does not cross),
// StreamNote strikes only on a new key and never sooner than StrikeInterval after the last
// strike (a key passed over within the interval is dropped unheard), and the render log.
#include "vtkRaySonification.h"
#include "vtkSonicAudioPlayer.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <vector>

namespace
{
const int ConfigureOpenAL = setenv("ALSOFT_CONF", "/dev/null", 1);
constexpr double Pi = 3.14159265358979323846;

std::vector<float> Render(vtkSonicAudioPlayer* player, int frames)
{
  std::vector<float> out(2 * static_cast<size_t>(frames));
  for (int done = 0; done < frames; done += 256)
  {
    const int n = std::min(256, frames - done);
    EXPECT_TRUE(player->RenderLoopback(out.data() + 2 * done, n)) << player->GetLastError();
  }
  return out;
}

// f = x on a 15 x 2 x 2 grid: a ray along x crosses every degree of the default mapping once.
struct Ramp
{
  vtkNew<vtkImageData> image;
  vtkNew<vtkRaySonification> ray;
  Ramp(double seconds)
  {
    this->image->SetDimensions(15, 2, 2);
    vtkNew<vtkDoubleArray> f;
    f->SetName("f");
    f->SetNumberOfTuples(this->image->GetNumberOfPoints());
    for (vtkIdType p = 0; p < this->image->GetNumberOfPoints(); ++p)
    {
      double x[3];
      this->image->GetPoint(p, x);
      f->SetValue(p, x[0]);
    }
    this->image->GetPointData()->SetScalars(f);
    this->ray->SetInputData(this->image);
    this->ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
    this->ray->SetPoint1(0.0, 0.5, 0.5);
    this->ray->SetPoint2(14.0, 0.5, 0.5);
    this->ray->SetTotalDuration(seconds);
    this->ray->Update();
  }
  vtkTable* Output(int port) { return vtkTable::SafeDownCast(this->ray->GetOutputDataObject(port)); }
};

// The Hann-windowed DFT magnitude of x at `hz` (48 kHz), relative to a full-scale sine's.
double Level(const std::vector<double>& x, double hz)
{
  double re = 0.0, im = 0.0, w = 0.0;
  const size_t n = x.size();
  for (size_t i = 0; i < n; ++i)
  {
    const double h = 0.5 - 0.5 * std::cos(2 * Pi * i / (n - 1));
    re += h * x[i] * std::cos(2 * Pi * hz * i / 48000.0);
    im -= h * x[i] * std::sin(2 * Pi * hz * i / 48000.0);
    w += h;
  }
  return 2.0 * std::sqrt(re * re + im * im) / w;
}

double OutputFrame(vtkSonicAudioPlayer* player, int id)
{
  vtkNew<vtkTable> log;
  player->GetRenderLog(log);
  for (vtkIdType r = 0; r < log->GetNumberOfRows(); ++r)
  {
    if (log->GetValueByName(r, "Id").ToInt() == id)
    {
      return log->GetValueByName(r, "OutputFrame").ToDouble();
    }
  }
  return -2.0;
}
} // namespace

TEST(SonicAudioPlayerStream, StreamAudioPlaysAPartOfARayBitForBit)
{
  (void)ConfigureOpenAL;
  Ramp ramp(2.0);
  vtkTable* audio = ramp.Output(0);
  vtkNew<vtkSonicAudioPlayer> player;
  player->SetDevice("loopback");
  player->SetInputData(audio);
  player->SetStreamStart(0.5);
  player->SetStreamLength(0.25);
  player->SetStreamLabel("half a second in");
  ASSERT_TRUE(player->StreamAudio()) << player->GetLastError();
  EXPECT_EQ(player->GetStreaming(), 1);
  const std::vector<float> out = Render(player, 24000);
  const double first = OutputFrame(player, player->GetLastRenderId());
  ASSERT_GE(first, 0.0);
  vtkDataArray* mono = vtkDataArray::SafeDownCast(audio->GetColumnByName("Mono"));
  const int fade = 480; // 10 ms crossfade at 48 kHz
  for (int i = fade; i < 12000 - fade; ++i)
  {
    ASSERT_EQ(out[2 * (static_cast<size_t>(first) + i)], static_cast<float>(mono->GetTuple1(24000 + i)))
      << "frame " << i;
  }
  // Nothing after the part's end.
  for (size_t i = static_cast<size_t>(first) + 12000; i < 24000; ++i)
  {
    ASSERT_EQ(out[2 * i], 0.0f);
  }
  vtkNew<vtkTable> log;
  player->GetRenderLog(log);
  ASSERT_EQ(log->GetNumberOfRows(), 1);
  EXPECT_EQ(log->GetValueByName(0, "Label").ToString(), "half a second in");
  EXPECT_EQ(log->GetValueByName(0, "Frames").ToInt(), 12000);
}

TEST(SonicAudioPlayerStream, StreamChordSoundsTheKeysTheRayCrosses)
{
  Ramp ramp(2.0);
  vtkTable* modes = ramp.Output(2);
  std::set<int> keys;
  std::vector<double> frequencies;
  vtkDataArray* key = vtkDataArray::SafeDownCast(modes->GetColumnByName("MIDIKey"));
  vtkDataArray* hz = vtkDataArray::SafeDownCast(modes->GetColumnByName("Frequency"));
  for (vtkIdType i = 0; i < modes->GetNumberOfRows(); ++i)
  {
    if (keys.insert(static_cast<int>(key->GetTuple1(i))).second)
    {
      frequencies.push_back(hz->GetTuple1(i));
    }
  }
  ASSERT_EQ(keys.size(), 14u); // two octaves of a major scale from C4
  vtkNew<vtkSonicAudioPlayer> player;
  player->SetDevice("loopback");
  player->SetInputData(modes);
  player->SetPreviewDuration(1.0);
  ASSERT_TRUE(player->StreamChord()) << player->GetLastError();
  const std::vector<float> out = Render(player, 48000);
  const size_t first = static_cast<size_t>(OutputFrame(player, player->GetLastRenderId()));
  // 0.3 s from the end of the fade-in: a resolution of 3.3 Hz, enough for notes >= 13 Hz apart.
  std::vector<double> x;
  for (size_t i = first + 480; i < first + 480 + 14400; ++i)
  {
    x.push_back(out[2 * i]);
  }
  double weakest = 1.0;
  for (double f : frequencies)
  {
    weakest = std::min(weakest, Level(x, f));
  }
  // A note it does not cross: C#4 and D#5 are not in C major. Each chord note's level is its
  // amplitude (at most 1/14 of the peak after limiting) decayed over 0.3 s of its 1 s: above
  // 0.005; a key left out or added shows at the leakage floor, below 1e-3 at 15 Hz or more.
  EXPECT_GT(weakest, 0.005);
  EXPECT_LT(Level(x, 277.18), 0.1 * weakest);
  EXPECT_LT(Level(x, 622.25), 0.1 * weakest);
}

TEST(SonicAudioPlayerStream, StreamNoteStrikesNewKeysAtABoundedRate)
{
  vtkNew<vtkSonicAudioPlayer> player;
  player->SetDevice("loopback");
  player->SetStrikeInterval(0.05); // 2400 frames
  player->SetStreamNoteKey(60);
  ASSERT_TRUE(player->StreamNote()) << player->GetLastError();
  Render(player, 1000);
  player->SetStreamNoteKey(60); // the same key: not struck again
  ASSERT_TRUE(player->StreamNote());
  EXPECT_EQ(player->GetRendersSubmitted(), 1);
  // Two new keys within the interval: 62 waits, 64 replaces it (62 is never heard).
  player->SetStreamNoteKey(62);
  ASSERT_TRUE(player->StreamNote());
  player->SetStreamNoteKey(64);
  ASSERT_TRUE(player->StreamNote());
  EXPECT_EQ(player->GetStruckKey(), 64);
  Render(player, 6000);
  EXPECT_EQ(player->GetRendersSubmitted(), 3);
  EXPECT_EQ(player->GetRendersDropped(), 1);
  EXPECT_EQ(player->GetRendersStarted(), 2);
  vtkNew<vtkTable> log;
  player->GetRenderLog(log);
  const double start60 = log->GetValueByName(0, "StartFrame").ToDouble();
  const double start64 = log->GetValueByName(2, "StartFrame").ToDouble();
  EXPECT_EQ(log->GetValueByName(1, "Dropped").ToInt(), 1);
  EXPECT_EQ(log->GetValueByName(1, "StartFrame").ToDouble(), -1.0);
  EXPECT_EQ(start64 - start60, 2400.0); // exactly the strike interval
  // After the held note has died away (1 s), the same key sounds again.
  Render(player, 48000);
  player->SetStreamNoteKey(64);
  ASSERT_TRUE(player->StreamNote());
  EXPECT_EQ(player->GetRendersSubmitted(), 4);
  // -1 releases: the stream fades to silence.
  player->SetStreamNoteKey(-1);
  ASSERT_TRUE(player->StreamNote());
  Render(player, 2000);
  const std::vector<float> after = Render(player, 2000);
  for (float v : after)
  {
    ASSERT_EQ(v, 0.0f);
  }
  player->SetStreamNoteKey(128);
  EXPECT_FALSE(player->StreamNote());
}

TEST(SonicAudioPlayerStream, ClearErrorsWithoutInput)
{
  vtkNew<vtkSonicAudioPlayer> player;
  player->SetDevice("loopback");
  player->GlobalWarningDisplayOff();
  EXPECT_FALSE(player->StreamAudio());
  EXPECT_NE(std::string(player->GetLastError()).find("no audio table"), std::string::npos);
  Ramp ramp(1.0);
  player->SetInputData(ramp.Output(0)); // an audio table is no modes table
  EXPECT_FALSE(player->StreamChord());
  EXPECT_NE(std::string(player->GetLastError()).find("Modes output"), std::string::npos);
  vtkObject::GlobalWarningDisplayOn();
}
