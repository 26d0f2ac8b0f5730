// Voices of vtkRaySonification (issue 16) against ground truth derived here: on f = x^2 along x
// the field, gradient (2x) and curvature (2) voices each hold one key, so the FFT of the mixed
// audio must show each voice's key frequency within 1 cent; the mix is the gain-weighted sum of
// the voices alone; the outputs say which mode is which voice; derived voices on other inputs
// warn and name ParaView's Gradient filter; bad voice settings give clear errors.
#include "vtkMIDIMapping.h"
#include "vtkRaySonification.h"

#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkCellData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include "SonicMessageLog.h"
#include "Spectrogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace
{
constexpr double Rate = 48000.0;

// f = x^2 on x in [1, 3] (41 points at spacing 0.05) and g = 10 - x as a second point array.
vtkSmartPointer<vtkImageData> Parabola()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(41, 3, 3);
  image->SetSpacing(0.05, 0.5, 0.5);
  image->SetOrigin(1.0, 0.0, 0.0);
  vtkNew<vtkDoubleArray> f, g;
  f->SetName("f");
  g->SetName("g");
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    f->InsertNextValue(x[0] * x[0]);
    g->InsertNextValue(10.0 - x[0]);
  }
  image->GetPointData()->SetScalars(f);
  image->GetPointData()->AddArray(g);
  return image;
}

struct Voices
{
  vtkNew<vtkRaySonification> Filter;
  vtkNew<SonicMessageLog> Log;
  explicit Voices(vtkDataObject* input)
  {
    this->Log->Watch(this->Filter);
    this->Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
    this->Filter->SetInputData(input);
    // Just inside the nodes x = 1.2 and 2.8, so the crossed cells span exactly 1.2 .. 2.8.
    this->Filter->SetPoint1(1.21, 0.4, 0.6);
    this->Filter->SetPoint2(2.79, 0.4, 0.6);
    this->Filter->SetAbsorption(0.0);
    this->Filter->SetInitialAmplitude(0.2); // the mix stays below PeakLevel: no limiting
    // The field voice holds one key: x^2 in [1.44, 7.84] is inside degree 0 of [0, 100].
    this->Filter->GetMapping()->SetUseCustomRange(true);
    this->Filter->GetMapping()->SetCustomRange(0.0, 100.0);
    this->Filter->GetMapping()->SetTonicKey(60);
    this->Filter->GetMapping()->SetOctaves(1);
    // Voice 2: the gradient 2x in [2.4, 5.6], one key from a custom range; voice 3: the
    // curvature, constant 2 (its own along-the-ray range is one value: the tonic).
    this->Filter->SetNumberOfVoices(3);
    this->Filter->SetVoiceQuantity(vtkRaySonification::GRADIENT_MAGNITUDE,
      vtkRaySonification::CURVATURE, vtkRaySonification::FIELD);
    this->Filter->SetVoiceTonic(43, 84, 48);
    this->Filter->SetVoiceUseCustomRange(1, 0, 0);
    this->Filter->SetVoiceCustomRange(0.0, 100.0, 0.0, 1.0, 0.0, 1.0);
  }
  std::vector<double> Column(vtkTable* t, const char* name)
  {
    std::vector<double> v;
    vtkDataArray* a = vtkDataArray::SafeDownCast(t->GetColumnByName(name));
    EXPECT_NE(a, nullptr) << name;
    for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
      v.push_back(a->GetTuple1(i));
    return v;
  }
  std::vector<double> Audio()
  {
    return this->Column(vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(0)), "Mono");
  }
  vtkTable* Modes() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(2)); }
};

double KeyHz(int key)
{
  return 440.0 * std::exp2((key - 69) / 12.0);
}

// The strongest frequency within 3% of `near` in the first 2 s of the audio: one rectangular
// frame of 2^19 samples (the Spectrogram core, FFTW) holding the 2 s zero-padded, so bins are
// 0.09 Hz apart, and a parabola through the log power around the peak bin.
double PeakNear(const std::vector<double>& audio, double near)
{
  const int n = 1 << 19;
  std::vector<float> frame(n / 2, 0.0f); // frame 0 covers [-n/2, n/2): the signal in its second half
  const std::size_t used = std::min<std::size_t>(audio.size(), static_cast<std::size_t>(2.0 * Rate));
  for (std::size_t i = 0; i < used; ++i)
  {
    // A Hann taper over the 2 s, so the neighbours' leakage stays far below each peak.
    const double w = 0.5 - 0.5 * std::cos(2.0 * M_PI * i / (used - 1));
    frame[i] = static_cast<float>(audio[i] * w);
  }
  sonicvolume::SpectrogramSettings settings;
  settings.windowLength = n;
  settings.hop = n;
  settings.window = sonicvolume::SpectrogramWindow::Rectangular;
  sonicvolume::SpectrogramResult result;
  std::string error;
  EXPECT_TRUE(sonicvolume::ComputeSpectrogram(frame.data(), frame.size(), Rate, settings, result, error))
    << error;
  const int lo = static_cast<int>(0.97 * near / result.binHz);
  const int hi = static_cast<int>(1.03 * near / result.binHz);
  int best = lo;
  for (int k = lo; k <= hi; ++k)
  {
    if (result.power[k] > result.power[best])
      best = k;
  }
  const double a = std::log(result.power[best - 1]), b = std::log(result.power[best]),
               c = std::log(result.power[best + 1]);
  return (best + 0.5 * (a - c) / (a - 2 * b + c)) * result.binHz;
}
} // namespace

TEST(RaySonificationVoices, FftShowsEachVoiceWithinOneCent)
{
  auto image = Parabola();
  Voices v(image);
  v.Filter->Update();
  ASSERT_TRUE(v.Log->Errors.empty()) << v.Log->All();
  const std::vector<double> keys = v.Column(v.Modes(), "MIDIKey");
  const std::vector<double> voice = v.Column(v.Modes(), "Voice");
  // One mode per voice: field C4, gradient G2 (degree 0 of the custom range), curvature C6.
  ASSERT_EQ(3u, keys.size());
  EXPECT_EQ((std::vector<double>{ 60, 43, 84 }), keys);
  EXPECT_EQ((std::vector<double>{ 1, 2, 3 }), voice);
  const std::vector<double> audio = v.Audio();
  for (int key : { 60, 43, 84 })
  {
    const double f = PeakNear(audio, KeyHz(key));
    EXPECT_LT(std::abs(1200.0 * std::log2(f / KeyHz(key))), 1.0)
      << "key " << key << " measured " << f << " Hz";
  }
  // The voices' mappings are recorded with the modes and segments.
  auto* range = vtkDoubleArray::SafeDownCast(v.Modes()->GetFieldData()->GetArray("Voice3_MIDI_Range"));
  ASSERT_NE(range, nullptr);
  EXPECT_NEAR(2.0, range->GetValue(0), 1e-9) << "the curvature of x^2 along x";
  EXPECT_EQ(range->GetValue(0), range->GetValue(1)) << "a constant voice";
  auto* segments = vtkPolyData::SafeDownCast(v.Filter->GetOutputDataObject(1));
  ASSERT_NE(segments->GetCellData()->GetArray("Voice"), nullptr);
  ASSERT_NE(segments->GetFieldData()->GetAbstractArray("Voice2_Quantity"), nullptr);
}

TEST(RaySonificationVoices, MixIsTheGainWeightedSumOfTheVoicesAlone)
{
  auto image = Parabola();
  const double gains[4] = { 1.0, 0.5, 0.25, 0.0 };
  std::vector<std::vector<double>> alone;
  for (int only = 0; only < 3; ++only)
  {
    Voices v(image);
    double g[4] = { 0.0, 0.0, 0.0, 0.0 };
    g[only] = 1.0;
    v.Filter->SetVoiceGain(g);
    v.Filter->Update();
    ASSERT_TRUE(v.Log->Errors.empty()) << v.Log->All();
    alone.push_back(v.Audio());
  }
  Voices mixed(image);
  mixed.Filter->SetVoiceGain(const_cast<double*>(gains));
  mixed.Filter->Update();
  const std::vector<double> audio = mixed.Audio();
  ASSERT_EQ(alone[0].size(), audio.size());
  double worst = 0.0, peak = 0.0;
  for (std::size_t n = 0; n < audio.size(); ++n)
  {
    const double expected = gains[0] * alone[0][n] + gains[1] * alone[1][n] + gains[2] * alone[2][n];
    worst = std::max(worst, std::abs(audio[n] - expected));
    peak = std::max(peak, std::abs(expected));
  }
  EXPECT_GT(peak, 0.1); // the voices sound
  // Float samples of values below 0.4: rounding is below 1e-7; a wrong gain is off by >= 1e-2.
  EXPECT_LT(worst, 1e-6);
  const std::vector<double> amplitude = mixed.Column(mixed.Modes(), "Amplitude");
  ASSERT_EQ(3u, amplitude.size());
  EXPECT_DOUBLE_EQ(0.2 * 0.5, amplitude[1]);
  EXPECT_DOUBLE_EQ(0.2 * 0.25, amplitude[2]);
}

TEST(RaySonificationVoices, GradientVoiceRangeIsTheAlongTheRayRangeOf2x)
{
  auto image = Parabola();
  Voices v(image);
  v.Filter->SetVoiceUseCustomRange(0, 0, 0);
  v.Filter->SetVoiceScale(5, 0, 0); // chromatic, 24 degrees over 2x
  v.Filter->Update();
  ASSERT_TRUE(v.Log->Errors.empty()) << v.Log->All();
  auto* range = vtkDoubleArray::SafeDownCast(v.Modes()->GetFieldData()->GetArray("Voice2_MIDI_Range"));
  ASSERT_NE(range, nullptr);
  // The crossed cells span x = 1.2 .. 2.8 exactly (nodes every 0.05): 2x from 2.4 to 5.6.
  EXPECT_NEAR(2.4, range->GetValue(0), 1e-9);
  EXPECT_NEAR(5.6, range->GetValue(1), 1e-9);
  const std::vector<double> voice = v.Column(v.Modes(), "Voice");
  const std::vector<double> keys = v.Column(v.Modes(), "MIDIKey");
  int gradientModes = 0;
  for (std::size_t m = 0; m < voice.size(); ++m)
  {
    if (voice[m] == 2)
    {
      EXPECT_EQ(43 + gradientModes, keys[m]) << "2x rises through every chromatic key";
      ++gradientModes;
    }
  }
  EXPECT_EQ(24, gradientModes);
}

TEST(RaySonificationVoices, OneVoiceIgnoresTheVoiceSettingsAndGainsDoNotReMarch)
{
  auto image = Parabola();
  Voices reference(image);
  reference.Filter->SetNumberOfVoices(1);
  reference.Filter->Update();
  Voices other(image);
  other.Filter->SetNumberOfVoices(1);
  other.Filter->SetVoiceQuantity(3, 3, 3); // no array named: would be an error with voices
  other.Filter->SetVoiceTonic(10, 20, 30);
  other.Filter->Update();
  ASSERT_TRUE(other.Log->Errors.empty()) << other.Log->All();
  EXPECT_EQ(reference.Audio(), other.Audio()) << "one voice: the field alone, bit for bit";
  EXPECT_EQ((std::vector<double>{ 1 }), other.Column(other.Modes(), "Voice"));

  Voices v(image);
  v.Filter->Update();
  EXPECT_EQ(1, v.Filter->GetNumberOfMarches());
  v.Filter->SetVoiceGain(1.0, 0.1, 0.2, 0.3);
  v.Filter->Update();
  EXPECT_EQ(1, v.Filter->GetNumberOfMarches()) << "a gain is an audio setting";
  v.Filter->SetVoiceTonic(40, 84, 48);
  v.Filter->Update();
  EXPECT_EQ(2, v.Filter->GetNumberOfMarches()) << "a voice's mapping re-marches";
}

TEST(RaySonificationVoices, OtherDatasetsVoicePointArraysAndWarnForDerivedOnes)
{
  auto image = Parabola();
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(image);
  tets->Update();
  Voices v(tets->GetOutput());
  v.Filter->SetStepSize(0.01);
  v.Filter->SetVoiceQuantity(vtkRaySonification::POINT_ARRAY, vtkRaySonification::CURVATURE, 0);
  v.Filter->SetVoice2Array("g");
  v.Filter->SetVoiceScale(5, 0, 0);
  v.Filter->SetVoiceUseCustomRange(0, 0, 0);
  v.Filter->Update();
  ASSERT_TRUE(v.Log->Errors.empty()) << v.Log->All();
  EXPECT_TRUE(v.Log->HasWarning("Gradient filter")) << v.Log->All();
  const std::vector<double> voice = v.Column(v.Modes(), "Voice");
  const std::vector<double> keys = v.Column(v.Modes(), "MIDIKey");
  int second = 0, third = 0, last = 1000;
  for (std::size_t m = 0; m < voice.size(); ++m)
  {
    second += voice[m] == 2;
    third += voice[m] == 3;
    if (voice[m] == 2)
    {
      EXPECT_LT(keys[m], last) << "g = 10 - x falls along the ray";
      last = static_cast<int>(keys[m]);
    }
  }
  // g spans 1.56 over the ray sampled every 0.01: its 24 chromatic keys all sound.
  EXPECT_EQ(24, second);
  EXPECT_EQ(0, third) << "the curvature voice is silent on a non-image input";
}

TEST(RaySonificationVoices, BadVoiceSettingsGiveClearErrors)
{
  auto image = Parabola();
  {
    Voices v(image);
    v.Filter->SetVoiceQuantity(vtkRaySonification::POINT_ARRAY, 0, 0);
    v.Filter->SetVoice2Array("nothing");
    v.Filter->Update();
    EXPECT_TRUE(v.Log->HasError("voice 2 names the array 'nothing'")) << v.Log->All();
  }
  {
    Voices v(image);
    v.Filter->SetVoiceGain(1.0, -1.0, 0.5, 0.5);
    v.Filter->Update();
    EXPECT_TRUE(v.Log->HasError("the gain of voice 2")) << v.Log->All();
  }
  {
    Voices v(image);
    v.Filter->SetVoiceCustomRange(5.0, 1.0, 0.0, 1.0, 0.0, 1.0);
    v.Filter->Update();
    EXPECT_TRUE(v.Log->HasError("voice 2 needs a custom range")) << v.Log->All();
  }
  {
    Voices v(image);
    v.Filter->SetVoiceScale(0, 7, 0); // Custom
    v.Filter->Update();
    EXPECT_TRUE(v.Log->HasError("voice 3")) << v.Log->All();
  }
}

namespace
{
// f(x) on 41 x 3 x 3 points, x in [-10, 10] at spacing 0.5 (y, z spacing 1), as doubles.
vtkSmartPointer<vtkImageData> FieldAlongX(const std::function<double(double)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(41, 3, 3);
  image->SetSpacing(0.5, 1.0, 1.0);
  image->SetOrigin(-10.0, 0.0, 0.0);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    values->InsertNextValue(f(x[0]));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// The keys voice `voice` plays along the ray, in order, with the README's voice layout:
// voice 2 the gradient magnitude, voice 3 the curvature, each over one chromatic octave of its
// own range along the ray (tonics 36 and 84).
std::vector<int> VoiceKeys(vtkImageData* image, int voice, std::string& messages)
{
  vtkNew<vtkRaySonification> ray;
  vtkNew<SonicMessageLog> log;
  log->Watch(ray);
  ray->SetInputData(image);
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(-9.9, 1.0, 1.0);
  ray->SetPoint2(9.9, 1.0, 1.0);
  ray->SetNumberOfVoices(3);
  ray->SetVoiceQuantity(vtkRaySonification::GRADIENT_MAGNITUDE, vtkRaySonification::CURVATURE,
    vtkRaySonification::FIELD);
  ray->SetVoiceScale(5, 5, 0); // Chromatic
  ray->SetVoiceTonic(36, 84, 48);
  ray->SetVoiceOctaves(1, 1, 1);
  ray->Update();
  messages = log->All();
  std::vector<int> keys;
  vtkTable* modes = vtkTable::SafeDownCast(ray->GetOutputDataObject(2));
  vtkDataArray* voices = vtkDataArray::SafeDownCast(modes->GetColumnByName("Voice"));
  vtkDataArray* key = vtkDataArray::SafeDownCast(modes->GetColumnByName("MIDIKey"));
  for (vtkIdType r = 0; voices && key && r < modes->GetNumberOfRows(); ++r)
  {
    if (static_cast<int>(voices->GetTuple1(r)) == voice)
    {
      keys.push_back(static_cast<int>(key->GetTuple1(r)));
    }
  }
  return keys;
}

std::size_t Distinct(std::vector<int> keys)
{
  std::sort(keys.begin(), keys.end());
  return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}
} // namespace

// Issue 27: a derived voice's constant test judges its values against the rounding of the
// finite differences (relative to the field's size and the grid), not against the values
// themselves. On f = 1000 + 0.001 x the curvature is 0 up to +-1e-13 of rounding, which the old
// test (1e-9 of the values' own size) spread over the octave 84..95 as a melody; it must be
// one note, the tonic. On f = 1e6 + 1e-6 x the gradient's rounding (~1e-10) is 1e-4 of its
// value, again a melody before. A real small change is still heard: the curvature of
// 1000 + 0.001 x + 1e-9 x^3 (6e-9 x, about 1e-7: ~1e-11 of the field, 2000 times the bound)
// and the gradient of 1e6 + 1e-6 x + 1e-7 x^2 play many keys. Negative control: with the
// rounding bound at 0 (the old test) both linear fields play melodies and this test fails.
TEST(RaySonificationVoices, LinearFieldsRoundingIsTheTonicWhileSmallRealChangesAreHeard)
{
  std::string messages;
  const auto linear = FieldAlongX([](double x) { return 1000.0 + 0.001 * x; });
  EXPECT_EQ(VoiceKeys(linear, 3, messages), std::vector<int>{ 84 }) << "curvature 0: the tonic\n"
                                                                    << messages;
  EXPECT_EQ(VoiceKeys(linear, 2, messages), std::vector<int>{ 36 }) << "constant gradient\n"
                                                                    << messages;
  const auto large = FieldAlongX([](double x) { return 1e6 + 1e-6 * x; });
  EXPECT_EQ(VoiceKeys(large, 2, messages), std::vector<int>{ 36 }) << messages;
  EXPECT_EQ(VoiceKeys(large, 3, messages), std::vector<int>{ 84 }) << messages;

  const auto cubic = FieldAlongX([](double x) { return 1000.0 + 0.001 * x + 1e-9 * x * x * x; });
  const std::vector<int> curvature = VoiceKeys(cubic, 3, messages);
  EXPECT_GE(Distinct(curvature), 10u) << "6e-9 x over [-9.9, 9.9]: an octave\n" << messages;
  EXPECT_TRUE(std::is_sorted(curvature.begin(), curvature.end())) << "rising with x";
  const auto quadratic = FieldAlongX([](double x) { return 1e6 + 1e-6 * x + 1e-7 * x * x; });
  EXPECT_GE(Distinct(VoiceKeys(quadratic, 2, messages)), 6u) << "|1e-6 + 2e-7 x|\n" << messages;
  EXPECT_EQ(VoiceKeys(quadratic, 3, messages), std::vector<int>{ 84 })
    << "a quadratic's curvature (2e-7) is constant: its rounding stays the tonic\n" << messages;
}
