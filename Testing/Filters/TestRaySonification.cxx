// VTK-level tests of vtkRaySonification against ground truth derived here: closed-form
// threshold crossings of analytic fields, the FFT of each mode's segment of the audio
// (vtkFFT), onsets in samples, the no-re-march rule, the requested update extent, parallel
// rays, and the bad inputs.
#include "vtkMIDIMapping.h"
#include "vtkRaySonification.h"

#include "vtkCommand.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFFT.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"
#include "vtkUnstructuredGrid.h"

#include "SonicMessageLog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <limits>
#include <string>
#include <vector>

namespace
{
const std::vector<int> CMajor2 = { 60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83 };


// An image whose point values are f(x, y, z) at the point positions.
vtkSmartPointer<vtkImageData> Field(int nx, int ny, int nz, double spacing, const double origin[3],
  const std::function<double(double, double, double)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    values->SetValue(p, f(x[0], x[1], x[2]));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

struct Sonifier
{
  vtkNew<vtkRaySonification> Filter;
  vtkNew<SonicMessageLog> Log;
  Sonifier()
  {
    this->Filter->AddObserver(vtkCommand::ErrorEvent, this->Log);
    this->Filter->AddObserver(vtkCommand::WarningEvent, this->Log);
    this->Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  }
  vtkTable* Audio() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(0)); }
  vtkPolyData* Segments() { return vtkPolyData::SafeDownCast(this->Filter->GetOutputDataObject(1)); }
  vtkTable* Modes() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(2)); }
  vtkImageData* Matrix() { return vtkImageData::SafeDownCast(this->Filter->GetOutputDataObject(3)); }
  std::vector<double> Column(vtkTable* t, const char* name)
  {
    std::vector<double> v;
    vtkDataArray* a = vtkDataArray::SafeDownCast(t->GetColumnByName(name));
    EXPECT_NE(a, nullptr) << name;
    for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
      v.push_back(a->GetTuple1(i));
    return v;
  }
};

// Frequency of the strongest component of x[begin, end): Hann window, zero padding to 2^19
// and a parabola through the log-magnitude peak (Gaussian interpolation).
double PeakFrequency(const std::vector<double>& x, size_t begin, size_t end, double rate)
{
  const size_t n = end - begin, padded = 1u << 19;
  std::vector<vtkFFT::ScalarNumber> buffer(padded, 0.0);
  for (size_t i = 0; i < n; ++i)
  {
    const double w = 0.5 * (1.0 - std::cos(2.0 * M_PI * i / (n - 1)));
    buffer[i] = x[begin + i] * w;
  }
  const std::vector<vtkFFT::ComplexNumber> spectrum = vtkFFT::RFft(buffer);
  size_t best = 1;
  std::vector<double> mag(spectrum.size());
  for (size_t k = 0; k < spectrum.size(); ++k)
  {
    mag[k] = std::log(std::hypot(spectrum[k].r, spectrum[k].i) + 1e-300);
    if (k > 0 && k + 1 < spectrum.size() && mag[k] > mag[best])
      best = k;
  }
  const double a = mag[best - 1], b = mag[best], c = mag[best + 1];
  const double delta = 0.5 * (a - c) / (a - 2 * b + c);
  return (best + delta) * rate / padded;
}

double Cents(double f, double reference)
{
  return 1200.0 * std::log2(f / reference);
}
} // namespace

TEST(RaySonification, LinearRampGivesClosedFormBoundaries)
{
  // f = x over x in [0, 14]: exactly trilinear; the 14 degrees of C major (2 octaves) have
  // thresholds at the integers, so area n starts where the ray reaches x = n.
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(15, 3, 3, 1.0, origin, [](double x, double, double) { return x; });
  Sonifier s;
  s.Filter->SetInputData(image);
  // An oblique ray from outside: P(t) = P1 + t (P2 - P1).
  const double p1[3] = { -1.0, 0.2, 0.3 }, p2[3] = { 15.0, 1.8, 1.7 };
  s.Filter->SetPoint1(p1);
  s.Filter->SetPoint2(p2);
  s.Filter->Update();
  ASSERT_TRUE(s.Log->Errors.empty());
  const double length = std::sqrt(16.0 * 16.0 + 1.6 * 1.6 + 1.4 * 1.4);
  const std::vector<double> distance = s.Column(s.Modes(), "Distance");
  const std::vector<double> keys = s.Column(s.Modes(), "MIDIKey");
  ASSERT_EQ(distance.size(), 14u);
  double worst = 0.0;
  for (int n = 0; n < 14; ++n)
  {
    // x(t) = -1 + 16 t = n  ->  t = (n + 1)/16.
    const double expected = (n + 1) / 16.0 * length;
    worst = std::max(worst, std::abs(distance[n] - expected));
    EXPECT_EQ(keys[n], CMajor2[n]);
  }
  // The interpolant is exact for a linear field: only rounding remains.
  EXPECT_LT(worst, 1e-12 * length);
}

TEST(RaySonification, FrequenciesWithinOneCentAndOnsetsWithinOneSample)
{
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(15, 2, 2, 1.0, origin, [](double x, double, double) { return x; });
  Sonifier s;
  s.Filter->SetInputData(image);
  s.Filter->SetPoint1(0.0, 0.5, 0.5);
  s.Filter->SetPoint2(14.0, 0.5, 0.5);
  s.Filter->SetTotalDuration(7.0); // 0.5 s per mode
  s.Filter->SetAttack(0.0);       // a sine from phase 0: the first non-zero sample is the onset
  s.Filter->SetDecayLevel(1e-7);  // each mode has died out before the next starts
  s.Filter->Update();
  ASSERT_TRUE(s.Log->Errors.empty());
  const double rate = 48000.0;
  const std::vector<double> audio = s.Column(s.Audio(), "Mono");
  const std::vector<double> onset = s.Column(s.Modes(), "Onset");
  const std::vector<double> hz = s.Column(s.Modes(), "Frequency");
  ASSERT_EQ(onset.size(), 14u);
  ASSERT_EQ(audio.size(), static_cast<size_t>(7.0 * rate));
  for (int n = 0; n < 14; ++n)
  {
    EXPECT_NEAR(onset[n], 0.5 * n, 1e-12) << "closed-form onset";
    const double keyHz = 440.0 * std::exp2((CMajor2[n] - 69) / 12.0);
    EXPECT_NEAR(hz[n], keyHz, 1e-9 * keyHz);
    // The first 0.2 s of the mode, where it is loud.
    const size_t begin = static_cast<size_t>(std::ceil(onset[n] * rate));
    const double f = PeakFrequency(audio, begin, begin + static_cast<size_t>(0.2 * rate), rate);
    EXPECT_LT(std::abs(Cents(f, keyHz)), 1.0) << "mode " << n << " measured " << f << " Hz";
    if (n > 0)
    {
      // Onset: the first non-zero sample after the silence before the mode.
      size_t first = begin - 200;
      while (first < audio.size() && audio[first] == 0.0)
        ++first;
      const long expected = static_cast<long>(std::ceil(onset[n] * rate - 1e-9));
      EXPECT_LE(std::labs(static_cast<long>(first) - expected), 1) << "mode " << n;
    }
  }
}

TEST(RaySonification, FixedStepErrorIsAtMostHalfAStep)
{
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(15, 2, 2, 1.0, origin, [](double x, double, double) { return x; });
  for (double h : { 1.0, 0.25, 1.0 / 64 })
  {
    Sonifier s;
    s.Filter->SetInputData(image);
    s.Filter->SetPoint1(0.0, 0.5, 0.5);
    s.Filter->SetPoint2(14.0, 0.5, 0.5);
    s.Filter->SetMarchMethod(vtkRaySonification::FIXED_STEP);
    s.Filter->SetStepSize(h);
    s.Filter->Update();
    const std::vector<double> distance = s.Column(s.Modes(), "Distance");
    const std::vector<double> keys = s.Column(s.Modes(), "MIDIKey");
    ASSERT_EQ(distance.size(), 14u) << "h = " << h;
    for (int n = 0; n < 14; ++n)
    {
      EXPECT_LE(std::abs(distance[n] - n), 0.5 * h + 1e-12) << "h = " << h << " n = " << n;
      EXPECT_EQ(keys[n], CMajor2[n]);
    }
  }
}

TEST(RaySonification, UnstructuredGridIsMarchedExactlyThroughItsCells)
{
  // The ramp as tetrahedra: linear interpolation reproduces f = x, so the exact march through
  // the cells puts every boundary at x = n (up to rounding), with the default settings and no
  // warning (StepSize only matters to the Fixed Step march).
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(15, 2, 2, 1.0, origin, [](double x, double, double) { return x; });
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(image);
  Sonifier s;
  s.Filter->SetInputConnection(tets->GetOutputPort());
  s.Filter->SetPoint1(-2.0, 0.4, 0.6);
  s.Filter->SetPoint2(16.0, 0.4, 0.6);
  s.Filter->SetStepSize(0.05);
  s.Filter->Update();
  EXPECT_TRUE(s.Log->Warnings.empty()) << s.Log->All();
  const std::vector<double> distance = s.Column(s.Modes(), "Distance");
  ASSERT_EQ(distance.size(), 14u);
  for (int n = 0; n < 14; ++n)
  {
    EXPECT_LE(std::abs(distance[n] - (n + 2.0)), 1e-12 * 18.0) << n;
  }
}

TEST(RaySonification, RadialFieldMatchesSphereCrossings)
{
  // f = |x - c| sampled on a fine grid; the trilinear interpolant differs from the cone by
  // O(h^2 / r), so with h = 0.05 and crossings at r >= 1 the error stays below 2e-3.
  const double origin[3] = { -4, -4, -4 };
  auto image = Field(161, 161, 161, 0.05, origin,
    [](double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); });
  Sonifier s;
  s.Filter->SetInputData(image);
  s.Filter->GetMapping()->SetUseCustomRange(true);
  s.Filter->GetMapping()->SetCustomRange(0.0, 3.5); // 14 degrees of width 0.25
  s.Filter->SetPoint1(-4.0, 0.3, 0.1);
  s.Filter->SetPoint2(4.0, 0.3, 0.1);
  s.Filter->Update();
  const std::vector<double> distance = s.Column(s.Modes(), "Distance");
  const std::vector<double> keys = s.Column(s.Modes(), "MIDIKey");
  // Along the ray x = -4 + d, the radius is sqrt(x^2 + 0.1); r = 0.25 n at x = ±sqrt(r^2 - 0.1).
  const double b2 = 0.3 * 0.3 + 0.1 * 0.1;
  std::vector<double> expected;
  for (int n = 13; n >= 4; --n) // inbound: r falls through 3.25 .. 1.0 (keys above 3.5: tonic)
    expected.push_back(-std::sqrt(0.0625 * n * n - b2) + 4.0);
  size_t checked = 0;
  for (size_t i = 0; i < distance.size(); ++i)
  {
    for (double e : expected)
    {
      if (std::abs(distance[i] - e) < 0.02)
      {
        EXPECT_LT(std::abs(distance[i] - e), 2e-3) << "crossing at " << e;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, expected.size()) << "every inbound crossing was found";
  EXPECT_EQ(keys.front(), 60) << "outside the custom range: the tonic";
}

TEST(RaySonification, AudioOnlyChangesDoNotReMarch)
{
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(15, 2, 2, 1.0, origin, [](double x, double, double) { return x; });
  Sonifier s;
  s.Filter->SetInputData(image);
  s.Filter->SetPoint1(0.0, 0.5, 0.5);
  s.Filter->SetPoint2(14.0, 0.5, 0.5);
  s.Filter->Update();
  EXPECT_EQ(s.Filter->GetNumberOfMarches(), 1);
  const vtkIdType samplesBefore = s.Audio()->GetNumberOfRows();
  s.Filter->SetTotalDuration(2.0);
  s.Filter->SetEnvelope(vtkRaySonification::PAPER);
  s.Filter->SetAbsorption(0.1);
  s.Filter->SetSampleRate(44100.0);
  s.Filter->SetSpatialization(vtkRaySonification::HRTF);
  s.Filter->SetListenerMode(vtkRaySonification::EXPLICIT);
  s.Filter->SetListenerPosition(7.0, -10.0, 0.5);
  s.Filter->SetListenerForward(0.0, 1.0, 0.0);
  s.Filter->SetListenerUp(0.0, 0.0, 1.0);
  s.Filter->SetReferenceDistance(5.0);
  s.Filter->Update();
  EXPECT_EQ(s.Filter->GetNumberOfMarches(), 1) << "audio settings must not re-march";
  EXPECT_NE(s.Audio()->GetColumnByName("Left"), nullptr) << "spatialised";
  EXPECT_NE(s.Audio()->GetNumberOfRows(), samplesBefore) << "but the audio is re-rendered";
  EXPECT_EQ(s.Audio()->GetNumberOfRows(), static_cast<vtkIdType>(2.0 * 44100));
  s.Filter->SetPoint1(0.0, 0.6, 0.5);
  s.Filter->Update();
  EXPECT_EQ(s.Filter->GetNumberOfMarches(), 2) << "moving the ray re-marches";
  s.Filter->GetMapping()->SetOctaves(1);
  s.Filter->Update();
  EXPECT_EQ(s.Filter->GetNumberOfMarches(), 3) << "a new mapping re-marches";
}

TEST(RaySonification, OnlyTheCrossedExtentIsRequestedWithACustomRange)
{
  vtkNew<vtkRTAnalyticSource> wavelet; // 201^3 points if read whole
  wavelet->SetWholeExtent(-100, 100, -100, 100, -100, 100);
  Sonifier s;
  s.Filter->SetInputConnection(wavelet->GetOutputPort());
  s.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RTData");
  s.Filter->GetMapping()->SetUseCustomRange(true);
  s.Filter->GetMapping()->SetCustomRange(40.0, 280.0);
  s.Filter->SetPoint1(-100.0, 3.2, -7.5);
  s.Filter->SetPoint2(100.0, 3.2, -7.5);
  s.Filter->Update();
  int extent[6];
  vtkImageData::SafeDownCast(wavelet->GetOutputDataObject(0))->GetExtent(extent);
  // Along x the whole line, in y and z only the cells around the ray (+1 point margin).
  EXPECT_EQ(extent[0], -100);
  EXPECT_EQ(extent[1], 100);
  EXPECT_LE(extent[3] - extent[2], 4);
  EXPECT_LE(extent[5] - extent[4], 4);
  EXPECT_GT(s.Modes()->GetNumberOfRows(), 1);
}

TEST(RaySonification, SoundMatrixShowsADisplacementAsAShiftedBand)
{
  // f = x - 2 y over y = 0..4: each row (ray at y = j) is the ramp displaced by 2 j in x.
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(29, 5, 2, 1.0, origin, [](double x, double y, double) { return x - 2 * y; });
  Sonifier s;
  s.Filter->SetInputData(image);
  s.Filter->GetMapping()->SetUseCustomRange(true);
  s.Filter->GetMapping()->SetCustomRange(0.0, 14.0);
  s.Filter->GetMapping()->SetOutsideRange(vtkMIDIMapping::SILENT);
  s.Filter->SetPoint1(0.0, 0.0, 0.5);
  s.Filter->SetPoint2(28.0, 0.0, 0.5);
  s.Filter->SetNumberOfRays(5);
  s.Filter->SetSweepVector(0.0, 4.0, 0.0);
  s.Filter->SetMatrixColumns(56); // two columns per unit of x
  s.Filter->Update();
  vtkImageData* matrix = s.Matrix();
  int dims[3];
  matrix->GetDimensions(dims);
  ASSERT_EQ(dims[0], 56);
  ASSERT_EQ(dims[1], 5);
  auto* keys = vtkIntArray::SafeDownCast(matrix->GetPointData()->GetArray("MIDIKey"));
  ASSERT_NE(keys, nullptr);
  for (int j = 0; j < 5; ++j)
  {
    for (int c = 0; c < 56; ++c)
    {
      const double x = (c + 0.5) / 2.0;
      const double f = x - 2.0 * j;
      const int expected = (f < 0 || f > 14) ? -1 : CMajor2[std::min(13, static_cast<int>(f))];
      EXPECT_EQ(keys->GetValue(j * 56 + c), expected) << "row " << j << " column " << c;
    }
  }
}

TEST(RaySonification, MissingRayWarnsAndIsSilent)
{
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(5, 5, 5, 1.0, origin, [](double x, double, double) { return x; });
  Sonifier s;
  s.Filter->SetInputData(image);
  s.Filter->SetPoint1(10.0, 10.0, 10.0);
  s.Filter->SetPoint2(20.0, 10.0, 10.0);
  s.Filter->SetTotalDuration(0.5);
  s.Filter->Update();
  EXPECT_TRUE(s.Log->HasWarning("misses the data"));
  const std::vector<double> audio = s.Column(s.Audio(), "Mono");
  EXPECT_EQ(audio.size(), 24000u);
  for (double v : audio)
    ASSERT_EQ(v, 0.0);
  EXPECT_EQ(s.Modes()->GetNumberOfRows(), 0);
}

// Issue 27: absorption from a far ray start silenced everything without a word. With
// AbsorptionOrigin Ray Start, m = 0.05 and Point1 a million units before the data, every
// amplitude is exp(-50000) = 0; the warning names D (Point1 to the data at x = 0: 1e6), m,
// the level and what to change, as the miss warning says the audio is silent. Limit (the
// default) hears nothing below -90 dB of InitialAmplitude (the first note at D = 390:
// -169 dB); Peak scales a quiet buffer up, so there only amplitudes flushed to 0 are silent.
// No warning when the notes are audible, nor for Data Entry (the first note gets A_ini) or
// m = 0. Negative control: without WarnAboutAbsorption the three silent cases get no warning.
TEST(RaySonification, AbsorptionThatSilencesTheRaySaysWhy)
{
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(15, 2, 2, 1.0, origin, [](double x, double, double) { return x; });
  const auto run = [&image](double start, int normalization, int origin, double m) {
    auto s = std::make_unique<Sonifier>();
    s->Filter->SetInputData(image);
    s->Filter->SetPoint1(start, 0.5, 0.5);
    s->Filter->SetPoint2(14.0, 0.5, 0.5);
    s->Filter->SetTotalDuration(0.5);
    s->Filter->SetAbsorptionOrigin(origin);
    s->Filter->SetAbsorption(m);
    s->Filter->SetNormalization(normalization);
    s->Filter->Update();
    EXPECT_TRUE(s->Log->Errors.empty()) << s->Log->All();
    return s;
  };
  const auto peak = [](Sonifier& s) {
    double largest = 0.0;
    for (double v : s.Column(s.Audio(), "Mono"))
      largest = std::max(largest, std::abs(v));
    return largest;
  };
  const int rayStart = vtkRaySonification::RAY_START, dataEntry = vtkRaySonification::DATA_ENTRY;
  const int limit = vtkRaySonification::LIMIT, peakNorm = vtkRaySonification::PEAK;
  {
    auto s = run(-1e6, limit, rayStart, 0.05);
    EXPECT_TRUE(s->Log->HasWarning("Ray Sonification: absorption over D = 1e+06 at m = 0.05 "
                                   "(AbsorptionOrigin Ray Start: D from Point1 to the first "
                                   "note) leaves every amplitude below 1e-30, flushed to 0 "
                                   "(exp(-m D) is -434294 dB); the audio is silent. Lower "
                                   "Absorption (m D = 10 is -87 dB), move Point1 next to the "
                                   "data, or set AbsorptionOrigin to Data Entry."))
      << s->Log->All();
    EXPECT_EQ(peak(*s), 0.0);
  }
  {
    auto s = run(-1e6, peakNorm, rayStart, 0.05);
    EXPECT_TRUE(s->Log->HasWarning("leaves every amplitude below 1e-30, flushed to 0"))
      << s->Log->All();
    EXPECT_EQ(peak(*s), 0.0) << "Peak cannot raise zeros";
  }
  {
    auto s = run(-390.0, limit, rayStart, 0.05);
    EXPECT_TRUE(s->Log->HasWarning("absorption over D = 390 at m = 0.05 (AbsorptionOrigin Ray "
                                   "Start: D from Point1 to the first note) leaves every "
                                   "amplitude below -90 dB of InitialAmplitude (exp(-m D) is "
                                   "-169.375 dB)"))
      << s->Log->All();
    EXPECT_GT(peak(*s), 0.0);
    EXPECT_LT(peak(*s), 1e-8) << "-169 dB";
  }
  {
    // Audible: Peak raises the same -169 dB notes to PeakLevel; m D = 9 under Limit is
    // -78 dB; Data Entry's first note has A_ini; m = 0 absorbs nothing.
    struct Audible
    {
      double start;
      int normalization, origin;
      double m;
    };
    for (const Audible& a : { Audible{ -390.0, peakNorm, rayStart, 0.05 },
           Audible{ -180.0, limit, rayStart, 0.05 }, Audible{ -1e6, limit, dataEntry, 0.05 },
           Audible{ -1e6, limit, rayStart, 0.0 } })
    {
      auto s = run(a.start, a.normalization, a.origin, a.m);
      EXPECT_FALSE(s->Log->HasWarning("absorption over")) << a.start << "\n" << s->Log->All();
      EXPECT_GT(peak(*s), 1.0 / 32767.0) << "above a 16-bit step; " << a.start << "\n"
                                         << s->Log->All();
    }
  }
}

TEST(RaySonification, NonFiniteValuesNeverReachTheAudio)
{
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(15, 2, 2, 1.0, origin, [](double x, double y, double) {
    return (x > 5 && x < 8 && y < 0.5) ? std::numeric_limits<double>::quiet_NaN()
                                        : (x > 10 ? std::numeric_limits<double>::infinity() : x);
  });
  Sonifier s;
  s.Filter->SetInputData(image);
  s.Filter->SetPoint1(0.0, 0.5, 0.5);
  s.Filter->SetPoint2(14.0, 0.5, 0.5);
  s.Filter->Update();
  EXPECT_TRUE(s.Log->Errors.empty());
  for (double v : s.Column(s.Audio(), "Mono"))
    ASSERT_TRUE(std::isfinite(v));
  for (double v : s.Column(s.Modes(), "Distance"))
    ASSERT_TRUE(std::isfinite(v));
}

TEST(RaySonification, CompositingFollowsFrontToBackOpacity)
{
  // Two degrees only (chromatic over 1 octave would be 12): use a custom 1-step scale with 2
  // octaves... simpler: the ramp with major scale, opacity 0.5 per unit everywhere. Each area
  // has length 1, alpha = 0.5, so A_i = 0.5 * 0.5^i.
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(15, 2, 2, 1.0, origin, [](double x, double, double) { return x; });
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.5);
  opacity->AddPoint(14.0, 0.5);
  Sonifier s;
  s.Filter->SetInputData(image);
  s.Filter->SetPoint1(0.0, 0.5, 0.5);
  s.Filter->SetPoint2(14.0, 0.5, 0.5);
  s.Filter->SetAmplitudeMode(vtkRaySonification::COMPOSITING);
  s.Filter->SetScalarOpacityFunction(opacity);
  s.Filter->Update();
  ASSERT_TRUE(s.Log->Errors.empty()) << s.Log->Errors[0];
  const std::vector<double> amplitude = s.Column(s.Modes(), "Amplitude");
  ASSERT_EQ(amplitude.size(), 14u);
  for (int n = 0; n < 14; ++n)
  {
    EXPECT_NEAR(amplitude[n], 0.5 * std::pow(0.5, n), 1e-12) << n;
  }
}

TEST(RaySonification, BadSettingsGiveClearErrors)
{
  const double origin[3] = { 0, 0, 0 };
  auto image = Field(5, 5, 5, 1.0, origin, [](double x, double, double) { return x; });
  {
    Sonifier s;
    s.Filter->SetInputData(image);
    s.Filter->SetPoint1(1.0, 1.0, 1.0);
    s.Filter->SetPoint2(1.0, 1.0, 1.0);
    s.Filter->Update();
    EXPECT_TRUE(s.Log->HasError("distinct"));
  }
  {
    Sonifier s;
    s.Filter->SetInputData(image);
    s.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nope");
    s.Filter->Update();
    EXPECT_TRUE(s.Log->HasError("no scalar array"));
  }
  {
    Sonifier s;
    s.Filter->SetInputData(image);
    s.Filter->SetPoint2(4.0, 4.0, 4.0);
    s.Filter->SetTotalDuration(3600.0); // one hour exceeds the default 20-minute bound
    s.Filter->Update();
    EXPECT_TRUE(s.Log->HasError("limit"));
  }
  {
    Sonifier s;
    s.Filter->SetInputData(image);
    s.Filter->SetPoint2(4.0, 4.0, 4.0);
    s.Filter->SetAmplitudeMode(vtkRaySonification::COMPOSITING);
    s.Filter->Update();
    EXPECT_TRUE(s.Log->HasError("ScalarOpacityFunction"));
  }
}

TEST(RaySonification, AMatrixRequestDoesNotCropTheInput)
{
  // Updating the sound matrix (output 3, extent columns x rays) first must not pass its extent
  // upstream as if it were the field's: the input keeps its whole extent and the ray its modes.
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-10, 10, -10, 10, -10, 10);
  Sonifier s;
  s.Filter->SetInputConnection(wavelet->GetOutputPort());
  s.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RTData");
  s.Filter->SetPoint1(-10.0, -10.0, -10.0);
  s.Filter->SetPoint2(10.0, 10.0, 10.0);
  s.Filter->Update(3);
  EXPECT_TRUE(s.Log->Errors.empty());
  int extent[6];
  vtkImageData::SafeDownCast(wavelet->GetOutputDataObject(0))->GetExtent(extent);
  EXPECT_EQ(extent[0], -10);
  EXPECT_EQ(extent[1], 10);
  EXPECT_EQ(extent[5], 10);
  s.Filter->Update(0);
  EXPECT_GT(s.Modes()->GetNumberOfRows(), 5);
}
