// VTK-level tests of vtkSoundMatrixChords on a real sound matrix: Ray Sonification's output 3
// for 4 parallel rays through f = x + 2y, whose keys per row are known in closed form. Each
// chord frame's keys equal the matrix column; the FFT of one frame's audio (the core's FFTW
// helper, Filters/Core/Spectrogram.h) shows exactly the frame's equal-tempered frequencies;
// the MIDI export of the chords round-trips through Filters/Audio/MidiFileReader; bad input
// gets clear messages.
#include "vtkMIDIFileWriter.h"
#include "vtkMIDIMapping.h"
#include "vtkRaySonification.h"
#include "vtkSoundMatrixChords.h"

#include "MidiFileReader.h"
#include "Spectrogram.h"

#include "vtkDataArray.h"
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

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const std::vector<int> CMajor2 = { 60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83 };
constexpr int Rays = 4;
constexpr int Columns = 28;

// The closed form: along ray j (y = j) f = x + 2j, one degree per unit of the custom range
// [0, 14]; column c samples x = (c + 1/2) / 2, so its degree is floor(c / 2) + 2j (a quarter
// of a degree from any threshold), silent above the range. Each column is a stack of thirds:
// columns 6 and 7 sound F4 A4 C5 E4 (degrees 3 5 7 9).
int ExpectedKey(int ray, int column)
{
  const int degree = column / 2 + 2 * ray;
  return degree <= 13 ? CMajor2[degree] : -1;
}

vtkSmartPointer<vtkImageData> Ramp()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(15, Rays, 2);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    values->SetValue(p, x[0] + 2.0 * x[1]);
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// Ray Sonification with 4 rays at y = 0..3 across the ramp, and the chords of its matrix.
struct Chords
{
  vtkSmartPointer<vtkImageData> Field = Ramp();
  vtkNew<vtkRaySonification> Ray;
  vtkNew<vtkSoundMatrixChords> Filter;
  vtkNew<SonicMessageLog> Log;
  Chords()
  {
    this->Ray->SetInputData(this->Field);
    this->Ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
    this->Ray->GetMapping()->SetUseCustomRange(true);
    this->Ray->GetMapping()->SetCustomRange(0.0, 14.0);
    this->Ray->GetMapping()->SetOutsideRange(vtkMIDIMapping::SILENT);
    this->Ray->SetPoint1(0.0, 0.0, 0.5);
    this->Ray->SetPoint2(14.0, 0.0, 0.5);
    this->Ray->SetNumberOfRays(Rays);
    this->Ray->SetSweepVector(0.0, Rays - 1.0, 0.0);
    this->Ray->SetMatrixColumns(Columns);
    this->Filter->SetInputConnection(this->Ray->GetOutputPort(3));
    this->Filter->SetTimeMode(vtkSoundMatrixChords::COLUMN_DURATION);
    this->Filter->SetColumnDuration(0.5);
    this->Log->Watch(this->Filter);
  }
  vtkImageData* Matrix() { return vtkImageData::SafeDownCast(this->Ray->GetOutputDataObject(3)); }
  vtkTable* Audio() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(0)); }
  vtkTable* Table() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(1)); }
  vtkTable* Modes() { return vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(2)); }
};

std::vector<double> Values(vtkTable* t, const char* name)
{
  std::vector<double> v;
  auto* a = vtkDataArray::SafeDownCast(t->GetColumnByName(name));
  EXPECT_NE(a, nullptr) << name;
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
    v.push_back(a->GetTuple1(i));
  return v;
}

std::vector<int> ParseKeys(const std::string& text)
{
  std::istringstream s(text);
  return { std::istream_iterator<int>(s), std::istream_iterator<int>() };
}

// The distinct sounding keys of `rays` at column c of the filter's actual input matrix.
std::vector<int> MatrixColumn(vtkImageData* matrix, const std::vector<int>& rays, int c)
{
  auto* keys = vtkDataArray::SafeDownCast(matrix->GetPointData()->GetArray("MIDIKey"));
  std::set<int> set;
  for (int r : rays)
  {
    const int k = static_cast<int>(keys->GetTuple1(r * Columns + c));
    if (k >= 0)
      set.insert(k);
  }
  return { set.begin(), set.end() };
}

std::vector<int> Keys(vtkTable* table, vtkIdType row)
{
  return ParseKeys(vtkStringArray::SafeDownCast(table->GetColumnByName("Keys"))->GetValue(row));
}
} // namespace

TEST(SoundMatrixChordsFilter, EveryChordFrameHasTheKeysOfItsMatrixColumn)
{
  Chords s;
  s.Filter->Update();
  ASSERT_TRUE(s.Log->Errors.empty()) << s.Log->All();
  // The input is the closed form (so the test below is about real Ray Sonification data).
  auto* keys = vtkDataArray::SafeDownCast(s.Matrix()->GetPointData()->GetArray("MIDIKey"));
  for (int j = 0; j < Rays; ++j)
    for (int c = 0; c < Columns; ++c)
      ASSERT_EQ(keys->GetTuple1(j * Columns + c), ExpectedKey(j, c)) << "ray " << j << " column " << c;

  vtkTable* table = s.Table();
  ASSERT_EQ(table->GetNumberOfRows(), Columns);
  const auto count = Values(table, "NumberOfNotes");
  const auto onset = Values(table, "Onset");
  for (int c = 0; c < Columns; ++c)
  {
    const auto expected = MatrixColumn(s.Matrix(), { 0, 1, 2, 3 }, c);
    EXPECT_EQ(Keys(table, c), expected) << "column " << c;
    EXPECT_EQ(count[c], static_cast<double>(expected.size()));
    EXPECT_DOUBLE_EQ(onset[c], 0.5 * c);
  }
  // Held notes: each ray keeps its key for two columns, so one mode per ray per column pair
  // that sounds: 14 + 12 + 10 + 8 notes, each 1 s long.
  const auto duration = Values(s.Modes(), "Duration");
  EXPECT_EQ(duration.size(), 44u);
  for (double d : duration)
    EXPECT_DOUBLE_EQ(d, 1.0);
  // The audio: 28 columns of 0.5 s at 48 kHz, in the layout the writers and the player take.
  EXPECT_EQ(s.Audio()->GetNumberOfRows(), 14 * 48000);
  ASSERT_NE(s.Audio()->GetColumnByName("Mono"), nullptr);
  EXPECT_EQ(vtkDataArray::SafeDownCast(s.Audio()->GetFieldData()->GetArray("SampleRate"))->GetTuple1(0), 48000.0);

  // Re-struck: one mode per voice per frame.
  s.Filter->SetHoldNotes(false);
  s.Filter->Update();
  EXPECT_EQ(s.Modes()->GetNumberOfRows(), 88);
}

TEST(SoundMatrixChordsFilter, RayChoiceAndVoiceLimitOnTheRealMatrix)
{
  Chords s;
  s.Filter->SetRaySelection(vtkSoundMatrixChords::RAY_LIST);
  s.Filter->SetRayList("3, 0");
  s.Filter->Update();
  ASSERT_TRUE(s.Log->Errors.empty()) << s.Log->All();
  for (int c = 0; c < Columns; ++c)
    EXPECT_EQ(Keys(s.Table(), c), MatrixColumn(s.Matrix(), { 0, 3 }, c)) << "column " << c;

  s.Filter->SetRaySelection(vtkSoundMatrixChords::EVERY_KTH_RAY);
  s.Filter->SetRayStride(3); // rays 0 and 3
  s.Filter->Update();
  for (int c = 0; c < Columns; ++c)
    EXPECT_EQ(Keys(s.Table(), c), MatrixColumn(s.Matrix(), { 0, 3 }, c)) << "column " << c;

  // Two voices spread evenly over the four rays: the outer rays 0 and 3 while ray 3 sounds
  // (columns 0-15), then rays 0 and 2 (ray 3 silent: the spread is over the sounding rays).
  s.Filter->SetRaySelection(vtkSoundMatrixChords::ALL_RAYS);
  s.Filter->SetVoiceLimit(2);
  s.Filter->SetVoicePriority(vtkSoundMatrixChords::EVEN_SPREAD);
  s.Filter->Update();
  for (int c = 0; c < Columns; ++c)
  {
    const std::vector<int> rays = c < 16 ? std::vector<int>{ 0, 3 } : c < 20 ? std::vector<int>{ 0, 2 } : std::vector<int>{ 0, 1 };
    const auto keys = Keys(s.Table(), c);
    EXPECT_LE(keys.size(), 2u);
    EXPECT_EQ(keys, MatrixColumn(s.Matrix(), c < 24 ? rays : std::vector<int>{ 0 }, c)) << "column " << c;
  }
}

namespace
{
// Local maxima of the power spectrum of x[begin, end) (Hann window, zero padding to 2^20 for
// 0.046 Hz bins at 48 kHz), as (Hz, dB relative to the strongest), the frequency refined by a
// parabola through the log power (the Hann peak is close to a Gaussian there).
std::vector<std::pair<double, double>> Peaks(const std::vector<float>& x, std::size_t begin,
  std::size_t end, double rate, double minHz, double maxHz)
{
  const std::size_t n = end - begin, padded = 1u << 20;
  std::vector<float> buffer(padded, 0.0f);
  const auto hann = sonicvolume::SpectrogramWindowValues(sonicvolume::SpectrogramWindow::Hann, static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i)
    buffer[i] = static_cast<float>(x[begin + i] * hann[i]);
  // Rectangular frames of the padded length, hop half of it: frame 1 covers [0, padded).
  sonicvolume::SpectrogramSettings settings;
  settings.windowLength = static_cast<int>(padded);
  settings.hop = static_cast<int>(padded / 2);
  settings.window = sonicvolume::SpectrogramWindow::Rectangular;
  sonicvolume::SpectrogramResult r;
  std::string error;
  EXPECT_TRUE(sonicvolume::ComputeSpectrogram(buffer.data(), buffer.size(), rate, settings, r, error)) << error;
  const double* p = r.power.data() + static_cast<std::size_t>(r.bins);
  double strongest = 0.0;
  for (int k = 0; k < r.bins; ++k)
    strongest = std::max(strongest, p[k]);
  std::vector<std::pair<double, double>> peaks;
  for (int k = 1; k + 1 < r.bins; ++k)
  {
    const double hz = k * r.binHz;
    if (hz < minHz || hz > maxHz || !(p[k] > p[k - 1] && p[k] >= p[k + 1]))
      continue;
    const double a = std::log(p[k - 1]), b = std::log(p[k]), c = std::log(p[k + 1]);
    const double delta = 0.5 * (a - c) / (a - 2 * b + c);
    peaks.emplace_back((k + delta) * r.binHz, 10.0 * std::log10(p[k] / strongest));
  }
  return peaks;
}
} // namespace

TEST(SoundMatrixChordsFilter, OneFramesSpectrumHasExactlyItsChordsFrequencies)
{
  Chords s;
  s.Filter->Update();
  ASSERT_TRUE(s.Log->Errors.empty()) << s.Log->All();
  // Columns 6 and 7 (one held chord, 3 s to 4 s): F4 A4 C5 E5.
  const std::vector<int> chord = Keys(s.Table(), 6);
  ASSERT_EQ(chord, (std::vector<int>{ 65, 69, 72, 76 }));
  auto* mono = vtkFloatArray::SafeDownCast(s.Audio()->GetColumnByName("Mono"));
  ASSERT_NE(mono, nullptr);
  const std::vector<float> x(mono->GetPointer(0), mono->GetPointer(0) + mono->GetNumberOfTuples());
  // From a third of a note after the onset: with Non Overlapping decay the previous chord's
  // modes live 4/3 of their 1 s (to the tail level 1e-4 from DecayLevel 1e-3 at 1 s) and are
  // gone by 3.34 s, so only this chord sounds until the next onset at 4 s.
  const double rate = 48000.0;
  const auto peaks = Peaks(x, static_cast<std::size_t>(3.34 * rate), static_cast<std::size_t>(4.0 * rate), rate, 20.0, 6000.0);
  // Every expected partial: a peak within 1 cent of A4 = 440 Hz equal temperament (the
  // interpolated peak of a Hann-windowed decaying sine sits at its frequency: the window times
  // the envelope is real, so its spectrum is symmetric about the partial), and, every note
  // having the same amplitude, within 1 dB of the strongest (the neighbours' leakage at
  // >= 90 Hz, 60 of the window's 1.5 Hz bins, is far below that).
  double worstCents = 0.0;
  for (int key : chord)
  {
    const double hz = sonicvolume::EqualTemperedHz(key, 440.0);
    double bestCents = 1e9, level = -1e9;
    for (const auto& pk : peaks)
    {
      const double cents = 1200.0 * std::log2(pk.first / hz);
      if (std::fabs(cents) < std::fabs(bestCents))
      {
        bestCents = cents;
        level = pk.second;
      }
    }
    EXPECT_LT(std::fabs(bestCents), 1.0) << "key " << key << " (" << hz << " Hz)";
    worstCents = std::max(worstCents, std::fabs(bestCents));
    EXPECT_GT(level, -1.0) << "key " << key;
  }
  // No other partial above -70 dB. A Hann window's sidelobes fall 18 dB per octave from
  // -31.5 dB at 2.5 bins: below -75 dB beyond 13 bins, 20 Hz for this 0.66 s window, so peaks
  // within 20 Hz of a partial are its own sidelobes (the partials are >= 90 Hz apart). Anything
  // else at -70 dB would be a wrong or left-over note: the previous chord, had its tail been
  // inside the window (analysed from 3.0 s), reads -63 dB. Measured here: -81 dB.
  double worst = -1e9;
  for (const auto& pk : peaks)
  {
    bool own = false;
    for (int key : chord)
      own = own || std::fabs(pk.first - sonicvolume::EqualTemperedHz(key, 440.0)) < 20.0;
    if (!own)
      worst = std::max(worst, pk.second);
    EXPECT_TRUE(own || pk.second < -70.0) << "a partial at " << pk.first << " Hz, " << pk.second << " dB";
  }
  std::printf("chord frame spectrum: partials within %.4f cents, strongest other local maximum %.1f dB\n",
    worstCents, worst);
}

TEST(SoundMatrixChordsFilter, MidiExportRoundTripsThroughTheReader)
{
  Chords s;
  s.Filter->Update();
  vtkNew<vtkMIDIFileWriter> writer;
  writer->SetInputConnection(s.Filter->GetOutputPort(2));
  const std::string path = std::string(SONIC_CHORDS_TMP) + "/chords.mid";
  std::remove(path.c_str());
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  // Format 1 with a tempo track and a track per ray.
  std::ifstream file(path, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  ASSERT_GE(bytes.size(), 14u);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "MThd");
  EXPECT_EQ(bytes[8] * 256 + bytes[9], 1) << "format";
  EXPECT_EQ(bytes[10] * 256 + bytes[11], Rays + 1) << "tracks";
  // The reader merges the tracks by tick, lower track first on ties: the modes in the order of
  // the table (onset, then ray).
  std::vector<int> keys;
  std::string error;
  ASSERT_TRUE(sonicvolume::ReadMidiFileNoteKeys(path, keys, error)) << error;
  std::vector<int> expected;
  for (double k : Values(s.Modes(), "MIDIKey"))
    expected.push_back(static_cast<int>(k));
  EXPECT_EQ(keys, expected);
  // And each chord of the file is the column's: the first four notes are column 0's chord.
  ASSERT_GE(keys.size(), 4u);
  std::vector<int> first(keys.begin(), keys.begin() + 4);
  std::sort(first.begin(), first.end());
  EXPECT_EQ(first, MatrixColumn(s.Matrix(), { 0, 1, 2, 3 }, 0));
}

TEST(SoundMatrixChordsFilter, BadInputGetsAClearMessage)
{
  vtkNew<vtkSoundMatrixChords> filter;
  vtkNew<SonicMessageLog> log;
  log->Watch(filter);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(8, 2, 1);
  vtkNew<vtkIntArray> other;
  other->SetName("Other");
  other->SetNumberOfTuples(16);
  other->FillValue(60);
  image->GetPointData()->AddArray(other);
  filter->SetInputData(image);
  filter->Update();
  EXPECT_TRUE(log->HasError("no point array MIDIKey")) << log->All();

  vtkNew<vtkIntArray> keys;
  keys->SetName("MIDIKey");
  keys->SetNumberOfTuples(16);
  keys->FillValue(-1);
  image->GetPointData()->AddArray(keys);
  image->Modified();
  filter->Update();
  EXPECT_TRUE(log->HasError("the sound matrix is silent")) << log->All();

  keys->FillValue(64);
  keys->Modified();
  filter->SetRaySelection(vtkSoundMatrixChords::RAY_LIST);
  filter->SetRayList("");
  filter->Update();
  EXPECT_TRUE(log->HasError("no ray given")) << log->All();
  filter->SetRayList("0 2");
  filter->Update();
  EXPECT_TRUE(log->HasError("ray 2 of the ray list does not exist")) << log->All();

  // One row: a warning, and still audio (a melody).
  auto row = vtkSmartPointer<vtkImageData>::New();
  row->SetDimensions(8, 1, 1);
  vtkNew<vtkIntArray> rowKeys;
  rowKeys->SetName("MIDIKey");
  rowKeys->SetNumberOfTuples(8);
  rowKeys->FillValue(69);
  row->GetPointData()->AddArray(rowKeys);
  log->Errors.clear();
  filter->SetInputData(row);
  filter->SetRaySelection(vtkSoundMatrixChords::ALL_RAYS);
  filter->Update();
  EXPECT_TRUE(log->HasWarning("not a chord")) << log->All();
  EXPECT_TRUE(log->HasWarning("no MIDI_A4Frequency")) << log->All();
  EXPECT_TRUE(log->Errors.empty()) << log->All();
  EXPECT_EQ(vtkTable::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfRows(), 5 * 48000);
}

// Issue 27: a Timbre past the presets is an error naming it (it played Bell), and a preset
// works again on the same filter.
TEST(SoundMatrixChordsFilter, OutOfRangeTimbreIsAnError)
{
  vtkNew<vtkSoundMatrixChords> filter;
  vtkNew<SonicMessageLog> log;
  log->Watch(filter);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(8, 2, 1);
  vtkNew<vtkIntArray> keys;
  keys->SetName("MIDIKey");
  keys->SetNumberOfTuples(16);
  keys->FillValue(64);
  image->GetPointData()->AddArray(keys);
  filter->SetInputData(image);
  filter->SetTimbre(50);
  filter->Update();
  EXPECT_TRUE(log->HasError("Sound Matrix Chords: Timbre must be in 0..3 (0 Sine, 1 Harmonic "
                            "(organ), 2 Bar (glockenspiel), 3 Bell), got 50."))
    << log->All();
  EXPECT_EQ(vtkTable::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfRows(), 0);
  log->Errors.clear();
  filter->SetTimbre(vtkSoundMatrixChords::BELL);
  filter->Update();
  EXPECT_TRUE(log->Errors.empty()) << log->All();
  EXPECT_EQ(vtkTable::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfRows(), 5 * 48000);
}

// Issue 16: the Timbre on the chords. Ray 0 alone holds F4 over columns 6 and 7 (3 s to 4 s);
// with Bell the FFT of the window of OneFramesSpectrumHasExactlyItsChordsFrequencies shows
// every Bell partial (hum 0.5, prime 1, tierce 1.2, quint 1.5, nominal 2, deciem 2.5,
// duodeciem 3 times F4, Filters/Core/Timbre.cxx) within 1 cent, as Testing/Core's Timbre tests
// ask (the same interpolated-peak argument as above: each partial is a real envelope times a
// sine, its neighbours >= 70 Hz, 45 bins, away). The audio records Timbre Bell and GMProgram
// 14, the note table a GMProgram column of 14, and the MIDI file's Program Change is 14.
TEST(SoundMatrixChordsFilter, ABellNoteHasTheBellsPartialsAndItsProgram)
{
  Chords s;
  s.Filter->SetRaySelection(vtkSoundMatrixChords::RAY_LIST);
  s.Filter->SetRayList("0");
  EXPECT_EQ(s.Filter->GetTimbre(), vtkSoundMatrixChords::SINE);
  s.Filter->SetTimbre(vtkSoundMatrixChords::BELL);
  s.Filter->Update();
  ASSERT_TRUE(s.Log->Errors.empty()) << s.Log->All();
  ASSERT_EQ(Keys(s.Table(), 6), (std::vector<int>{ 65 }));
  ASSERT_EQ(Keys(s.Table(), 7), (std::vector<int>{ 65 }));
  auto* mono = vtkFloatArray::SafeDownCast(s.Audio()->GetColumnByName("Mono"));
  ASSERT_NE(mono, nullptr);
  const std::vector<float> x(mono->GetPointer(0), mono->GetPointer(0) + mono->GetNumberOfTuples());
  const double rate = 48000.0;
  const auto peaks = Peaks(x, static_cast<std::size_t>(3.34 * rate), static_cast<std::size_t>(4.0 * rate), rate, 20.0, 6000.0);
  const double f4 = sonicvolume::EqualTemperedHz(65, 440.0);
  double worstCents = 0.0, weakest = 0.0;
  for (const double ratio : { 0.5, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0 })
  {
    double bestCents = 1e9, level = -1e9;
    for (const auto& pk : peaks)
    {
      const double cents = 1200.0 * std::log2(pk.first / (ratio * f4));
      if (std::fabs(cents) < std::fabs(bestCents))
      {
        bestCents = cents;
        level = pk.second;
      }
    }
    EXPECT_LT(std::fabs(bestCents), 1.0) << "Bell partial " << ratio << " x F4";
    // A partial, not a sidelobe or the noise floor: the weakest Bell partial in this window
    // (duodeciem, amplitude 0.25 decaying 2/s faster than the nominal) is about -24 dB.
    EXPECT_GT(level, -40.0) << "Bell partial " << ratio << " x F4";
    worstCents = std::max(worstCents, std::fabs(bestCents));
    weakest = std::min(weakest, level);
  }
  std::printf("Bell chord note: partials within %.4f cents, the weakest at %.1f dB\n", worstCents, weakest);

  vtkFieldData* fd = s.Audio()->GetFieldData();
  ASSERT_NE(fd->GetAbstractArray("Timbre"), nullptr);
  EXPECT_EQ(fd->GetAbstractArray("Timbre")->GetVariantValue(0).ToString(), "Bell");
  ASSERT_NE(fd->GetAbstractArray("GMProgram"), nullptr);
  EXPECT_EQ(fd->GetAbstractArray("GMProgram")->GetVariantValue(0).ToInt(), 14);
  const std::vector<double> programs = Values(s.Modes(), "GMProgram");
  EXPECT_EQ(programs.size(), static_cast<std::size_t>(s.Modes()->GetNumberOfRows()));
  EXPECT_TRUE(!programs.empty() && std::all_of(programs.begin(), programs.end(), [](double p) { return p == 14.0; }));

  vtkNew<vtkMIDIFileWriter> writer;
  writer->SetInputConnection(s.Filter->GetOutputPort(2));
  const std::string path = std::string(SONIC_CHORDS_TMP) + "/bell-chords.mid";
  std::remove(path.c_str());
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  std::ifstream file(path, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  // Program Change events (status 0xC0-0xCF after a delta time of 0) and their program.
  std::set<int> changes;
  for (std::size_t i = 22; i + 2 < bytes.size(); ++i)
    if (bytes[i] == 0 && (bytes[i + 1] & 0xF0) == 0xC0 && bytes[i + 2] < 0x80)
      changes.insert(bytes[i + 2]);
  EXPECT_EQ(changes, (std::set<int>{ 14 }));

  // Back to Sine: a fresh filter's default samples again (the Timbre leaves nothing behind).
  s.Filter->SetTimbre(vtkSoundMatrixChords::SINE);
  s.Filter->SetRaySelection(vtkSoundMatrixChords::ALL_RAYS);
  s.Filter->Update();
  Chords fresh;
  fresh.Filter->Update();
  auto* back = vtkFloatArray::SafeDownCast(s.Audio()->GetColumnByName("Mono"));
  auto* byDefault = vtkFloatArray::SafeDownCast(fresh.Audio()->GetColumnByName("Mono"));
  ASSERT_TRUE(back && byDefault);
  ASSERT_EQ(back->GetNumberOfTuples(), byDefault->GetNumberOfTuples());
  EXPECT_TRUE(std::equal(back->GetPointer(0), back->GetPointer(0) + back->GetNumberOfTuples(),
    byDefault->GetPointer(0)));
  EXPECT_EQ(s.Audio()->GetFieldData()->GetAbstractArray("Timbre")->GetVariantValue(0).ToString(), "Sine");
}
