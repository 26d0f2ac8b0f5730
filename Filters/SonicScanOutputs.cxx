#include "SonicScanOutputs.h"

#include "SonicFieldAccess.h"
#include "SonicMappingHolder.h"
#include "SonicVoices.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <new>
#include <utility>

namespace sonicvolume
{
namespace adapter
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

vtkSmartPointer<vtkDoubleArray> DoubleColumn(const char* name)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  return a;
}

vtkSmartPointer<vtkIntArray> IntColumn(const char* name)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  return a;
}

// The mode sounding at time t (onset <= t < onset + duration), or -1.
int ModeAt(const std::vector<Mode>& modes, double t)
{
  auto it = std::upper_bound(modes.begin(), modes.end(), t,
    [](double time, const Mode& m) { return time < m.onset; });
  if (it == modes.begin())
  {
    return -1;
  }
  --it;
  return t < it->onset + it->duration ? static_cast<int>(it - modes.begin()) : -1;
}

// Where the sound source is: linear from ScanEntry (t = 0) to ScanExit (t = ScanDuration),
// for the dock's cursor and for scripts.
void AddSourcePath(vtkTable* audio, const ScanRay& ray, double duration)
{
  vtkNew<vtkDoubleArray> entryPoint, exitPoint, scanDuration;
  entryPoint->SetName("ScanEntry");
  exitPoint->SetName("ScanExit");
  entryPoint->SetNumberOfComponents(3);
  exitPoint->SetNumberOfComponents(3);
  double a[3], b[3];
  ray.SourceEnds(a, b);
  entryPoint->InsertNextTuple(a);
  exitPoint->InsertNextTuple(b);
  scanDuration->SetName("ScanDuration");
  scanDuration->InsertNextValue(duration);
  for (vtkAbstractArray* array : { static_cast<vtkAbstractArray*>(entryPoint.Get()),
         static_cast<vtkAbstractArray*>(exitPoint.Get()),
         static_cast<vtkAbstractArray*>(scanDuration.Get()) })
  {
    audio->GetFieldData()->AddArray(array);
  }
}

void AddSpatialization(vtkTable* audio, const RayScan& scan)
{
  vtkNew<vtkStringArray> spatial;
  spatial->SetName("Spatialization");
  spatial->InsertNextValue(scan.SpatialDescription());
  audio->GetFieldData()->AddArray(spatial);
}
} // namespace

bool WriteScanAudio(vtkTable* audio, RayScan& scan, double sampleRate, bool spatialised,
  bool everyRay, std::string& failed, std::size_t& length)
{
  std::vector<std::vector<float>>& channels = scan.Channels();
  length = 0;
  for (const auto& c : channels)
  {
    length = std::max(length, c.size());
  }
  const auto outOfMemory = [&](const std::string& what) {
    // Give the memory back first: the message itself needs some.
    scan.ReleaseAudio();
    audio->Initialize();
    failed = what;
    return false;
  };
  vtkNew<vtkDoubleArray> timeColumn;
  timeColumn->SetName("Time");
  if (!AllocateTuples(timeColumn, static_cast<vtkIdType>(length)))
  {
    return outOfMemory("Time");
  }
  for (std::size_t n = 0; n < length; ++n)
  {
    timeColumn->SetValue(static_cast<vtkIdType>(n), static_cast<double>(n) / sampleRate);
  }
  audio->AddColumn(timeColumn);
  auto addColumn = [audio, length](const char* name, const std::vector<float>& source) {
    vtkNew<vtkFloatArray> column;
    column->SetName(name);
    if (!AllocateTuples(column, static_cast<vtkIdType>(length)))
    {
      return false;
    }
    for (std::size_t n = 0; n < length; ++n)
    {
      column->SetValue(static_cast<vtkIdType>(n), n < source.size() ? source[n] : 0.0f);
    }
    audio->AddColumn(column);
    return true;
  };
  for (std::size_t j = 0; j < channels.size() + (everyRay ? 1 : 0); ++j)
  {
    // Mono is ray 0 (Left and Right when spatialised); with everyRay, Ray0, Ray1, ... (mono)
    // follow.
    if (j == 0 && spatialised)
    {
      if (!addColumn("Left", scan.Left()) || !addColumn("Right", scan.Right()))
      {
        return outOfMemory("Left/Right");
      }
    }
    else
    {
      const std::string name = j == 0 ? "Mono" : "Ray" + std::to_string(j - 1);
      if (!addColumn(name.c_str(), channels[j == 0 ? 0 : j - 1]))
      {
        return outOfMemory(name);
      }
      // The samples are in the table now: give the vector's memory back for the next column.
      if (j > 0)
      {
        std::vector<float>().swap(channels[j - 1]);
      }
    }
    if (!everyRay)
    {
      break;
    }
  }
  AddSourcePath(audio, scan.Rays()[0], scan.Durations()[0]);
  AddSpatialization(audio, scan);
  vtkNew<vtkDoubleArray> rate;
  rate->SetName("SampleRate");
  rate->InsertNextValue(sampleRate);
  audio->GetFieldData()->AddArray(rate);
  return true;
}

void WriteModalSegments(
  vtkPolyData* segments, vtkTable* modeTable, const RayScan& scan, const char* arrayName)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto makeInt = [](const char* name) { return vtkSmartPointer<vtkDataArray>(IntColumn(name)); };
  auto makeDouble = [](const char* name) { return vtkSmartPointer<vtkDataArray>(DoubleColumn(name)); };
  vtkSmartPointer<vtkDataArray> cellKey = makeInt("MIDIKey"), cellDegree = makeInt("ScaleDegree"),
                                cellRay = makeInt("RayIndex"), cellHz = makeDouble("Frequency"),
                                cellOnset = makeDouble("Onset"), cellDur = makeDouble("Duration"),
                                cellAmp = makeDouble("Amplitude"), cellVoice = makeInt("Voice");
  vtkSmartPointer<vtkDataArray> tRay = makeInt("RayIndex"), tDist = makeDouble("Distance"),
                                tLen = makeDouble("Length"), tOnset = makeDouble("Onset"),
                                tDur = makeDouble("Duration"), tDegree = makeInt("ScaleDegree"),
                                tKey = makeInt("MIDIKey"), tHz = makeDouble("Frequency"),
                                tAmp = makeDouble("Amplitude"), tVoice = makeInt("Voice");
  vtkNew<vtkStringArray> tNote;
  tNote->SetName("Note");
  for (std::size_t j = 0; j < scan.Rays().size(); ++j)
  {
    const ScanRay& ray = scan.Rays()[j];
    const std::vector<int>* voices = j < scan.ModeVoices().size() ? &scan.ModeVoices()[j] : nullptr;
    for (std::size_t i = 0; i < scan.Modes()[j].size(); ++i)
    {
      const Mode& m = scan.Modes()[j][i];
      const int voice = voices && i < voices->size() ? (*voices)[i] : 1;
      cellVoice->InsertNextTuple1(voice);
      tVoice->InsertNextTuple1(voice);
      double a[3], b[3];
      ray.PointAt(m.distance, a);
      ray.PointAt(m.distance + m.length, b);
      const vtkIdType ids[2] = { points->InsertNextPoint(a), points->InsertNextPoint(b) };
      lines->InsertNextCell(2, ids);
      cellKey->InsertNextTuple1(m.key);
      cellDegree->InsertNextTuple1(m.degree);
      cellRay->InsertNextTuple1(static_cast<double>(j));
      cellHz->InsertNextTuple1(m.frequency);
      cellOnset->InsertNextTuple1(m.onset);
      cellDur->InsertNextTuple1(m.duration);
      cellAmp->InsertNextTuple1(m.amplitude);
      tRay->InsertNextTuple1(static_cast<double>(j));
      tDist->InsertNextTuple1(m.distance);
      tLen->InsertNextTuple1(m.length);
      tOnset->InsertNextTuple1(m.onset);
      tDur->InsertNextTuple1(m.duration);
      tDegree->InsertNextTuple1(m.degree);
      tKey->InsertNextTuple1(m.key);
      tHz->InsertNextTuple1(m.frequency);
      tAmp->InsertNextTuple1(m.amplitude);
      tNote->InsertNextValue(KeyName(m.key));
    }
  }
  segments->SetPoints(points);
  segments->SetLines(lines);
  for (vtkDataArray* a : { cellKey.Get(), cellDegree.Get(), cellHz.Get(), cellOnset.Get(),
         cellDur.Get(), cellAmp.Get(), cellRay.Get(), cellVoice.Get() })
  {
    segments->GetCellData()->AddArray(a);
  }
  segments->GetCellData()->SetActiveScalars("MIDIKey");
  RecordMapping(scan.Mapping(), arrayName, 0, segments->GetFieldData());
  RecordVoices(scan, segments->GetFieldData());
  RecordVoices(scan, modeTable->GetFieldData());
  for (vtkAbstractArray* a : { static_cast<vtkAbstractArray*>(tRay.Get()),
         static_cast<vtkAbstractArray*>(tDist.Get()), static_cast<vtkAbstractArray*>(tLen.Get()),
         static_cast<vtkAbstractArray*>(tOnset.Get()), static_cast<vtkAbstractArray*>(tDur.Get()),
         static_cast<vtkAbstractArray*>(tDegree.Get()), static_cast<vtkAbstractArray*>(tKey.Get()),
         static_cast<vtkAbstractArray*>(tHz.Get()), static_cast<vtkAbstractArray*>(tAmp.Get()),
         static_cast<vtkAbstractArray*>(tNote.Get()), static_cast<vtkAbstractArray*>(tVoice.Get()) })
  {
    modeTable->AddColumn(a);
  }
}

bool WriteSoundMatrix(vtkImageData* matrix, const RayScan& scan, int columns,
  const double sweep[3], const char* arrayName)
{
  const int rows = static_cast<int>(scan.Rays().size());
  matrix->SetExtent(0, columns - 1, 0, rows - 1, 0, 0);
  double spacing[3], origin[3];
  scan.MatrixGeometry(columns, sweep, spacing, origin);
  matrix->SetSpacing(spacing);
  matrix->SetOrigin(origin);
  vtkNew<vtkIntArray> matrixKeys;
  matrixKeys->SetName("MIDIKey");
  if (!AllocateTuples(matrixKeys, static_cast<vtkIdType>(columns) * rows))
  {
    return false;
  }
  scan.FillMatrix(columns, matrixKeys->GetPointer(0));
  matrix->GetPointData()->SetScalars(matrixKeys);
  RecordMapping(scan.Mapping(), arrayName, 0, matrix->GetFieldData());
  return true;
}

void WriteProbeAudio(vtkTable* audio, std::vector<float>& left, std::vector<float>& right,
  double gainA, double gainB, bool mixed, double peakLevel, double sampleRate,
  const ScanRay& rayA, double durationA)
{
  const std::size_t length = std::max(left.size(), right.size());
  left.resize(length, 0.0f);
  right.resize(length, 0.0f);
  // Undo the per-channel limiting, then limit the pair (or the mix) as one.
  const double common = std::min(gainA, gainB);
  const float ga = static_cast<float>(common / gainA), gb = static_cast<float>(common / gainB);
  double peak = 0.0;
  for (std::size_t n = 0; n < length; ++n)
  {
    left[n] *= ga;
    right[n] *= gb;
    peak = std::max(peak, mixed ? 0.5 * std::fabs(double(left[n]) + right[n])
                                : std::max(std::fabs(double(left[n])), std::fabs(double(right[n]))));
  }
  const double limit = peak > peakLevel ? peakLevel / peak : 1.0;
  vtkNew<vtkDoubleArray> timeColumn;
  timeColumn->SetName("Time");
  if (!AllocateTuples(timeColumn, static_cast<vtkIdType>(length)))
  {
    throw std::bad_alloc(); // VTK reported it; ProcessRequest turns it into an error
  }
  for (std::size_t n = 0; n < length; ++n)
  {
    timeColumn->SetValue(static_cast<vtkIdType>(n), static_cast<double>(n) / sampleRate);
  }
  audio->AddColumn(timeColumn);
  AddSourcePath(audio, rayA, durationA);
  const float cap = static_cast<float>(peakLevel);
  auto clamp = [cap](double x) { return static_cast<float>(std::max(-double(cap), std::min(double(cap), x))); };
  if (mixed)
  {
    vtkNew<vtkFloatArray> mono;
    mono->SetName("Mono");
    if (!AllocateTuples(mono, static_cast<vtkIdType>(length)))
    {
      throw std::bad_alloc();
    }
    for (std::size_t n = 0; n < length; ++n)
    {
      mono->SetValue(static_cast<vtkIdType>(n), clamp(0.5 * (double(left[n]) + right[n]) * limit));
    }
    audio->AddColumn(mono);
  }
  else
  {
    vtkNew<vtkFloatArray> l, r;
    l->SetName("Left");
    r->SetName("Right");
    if (!AllocateTuples(l, static_cast<vtkIdType>(length)) ||
      !AllocateTuples(r, static_cast<vtkIdType>(length)))
    {
      throw std::bad_alloc();
    }
    for (std::size_t n = 0; n < length; ++n)
    {
      l->SetValue(static_cast<vtkIdType>(n), clamp(left[n] * limit));
      r->SetValue(static_cast<vtkIdType>(n), clamp(right[n] * limit));
    }
    audio->AddColumn(l);
    audio->AddColumn(r);
  }
  vtkNew<vtkDoubleArray> rate;
  rate->SetName("SampleRate");
  rate->InsertNextValue(sampleRate);
  audio->GetFieldData()->AddArray(rate);
}

void WriteProbeComparison(vtkTable* perTime, vtkTable* perMode, vtkTable* audio,
  const std::vector<Mode>& soundA, const std::vector<Mode>& soundB,
  const std::vector<ModePairing>& soundPairs, const std::vector<ModePairing>& ownPairs,
  std::size_t ownModesA, const ProbeSummary& summary, const std::string& summaryText, int rows,
  double total, const ScaleMapping& mapping, const char* arrayName, int component)
{
  // Output 2: per mode pair.
  {
    std::vector<double> shiftOfA(ownModesA, NaN);
    for (const ModePairing& p : ownPairs)
    {
      if (p.a >= 0 && p.b >= 0)
      {
        shiftOfA[p.a] = p.onsetShift;
      }
    }
    auto pair = IntColumn("Pair");
    auto onsetA = DoubleColumn("OnsetA"), onsetB = DoubleColumn("OnsetB");
    auto durA = DoubleColumn("DurationA"), durB = DoubleColumn("DurationB");
    auto keyA = IntColumn("KeyA"), keyB = IntColumn("KeyB");
    auto fA = DoubleColumn("FrequencyA"), fB = DoubleColumn("FrequencyB");
    auto cents = DoubleColumn("Cents"), beat = DoubleColumn("BeatFrequency"), shift = DoubleColumn("OnsetShift");
    int index = 0;
    for (const ModePairing& p : soundPairs)
    {
      const Mode* ma = p.a >= 0 ? &soundA[p.a] : nullptr;
      const Mode* mb = p.b >= 0 ? &soundB[p.b] : nullptr;
      pair->InsertNextValue(index++);
      onsetA->InsertNextValue(ma ? ma->onset : NaN);
      onsetB->InsertNextValue(mb ? mb->onset : NaN);
      durA->InsertNextValue(ma ? ma->duration : NaN);
      durB->InsertNextValue(mb ? mb->duration : NaN);
      keyA->InsertNextValue(ma ? ma->key : SilentKey);
      keyB->InsertNextValue(mb ? mb->key : SilentKey);
      fA->InsertNextValue(ma ? ma->frequency : 0.0);
      fB->InsertNextValue(mb ? mb->frequency : 0.0);
      cents->InsertNextValue(p.cents);
      beat->InsertNextValue(p.beat);
      // With common timing A's sounding modes are A's own; with own timing likewise.
      shift->InsertNextValue(p.a >= 0 && p.a < static_cast<int>(shiftOfA.size()) ? shiftOfA[p.a] : NaN);
    }
    for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ pair, onsetA, onsetB, durA,
           durB, keyA, keyB, fA, fB, cents, beat, shift })
    {
      perMode->AddColumn(a);
    }
    vtkFieldData* fd = perMode->GetFieldData();
    vtkNew<vtkStringArray> text;
    text->SetName("SymmetrySummary");
    text->InsertNextValue(summaryText);
    fd->AddArray(text);
    const std::pair<const char*, double> values[] = { { "MaximumCents", summary.maxAbsCents },
      { "RmsCents", summary.rmsCents }, { "MaximumBeat", summary.maxBeat },
      { "MaximumOnsetShift", summary.maxAbsOnsetShift } };
    for (const auto& v : values)
    {
      vtkNew<vtkDoubleArray> a;
      a->SetName(v.first);
      a->InsertNextValue(v.second);
      fd->AddArray(a);
    }
    vtkNew<vtkIntArray> same;
    same->SetName("SameNotes");
    same->InsertNextValue(summary.sameKeys ? 1 : 0);
    fd->AddArray(same);
    RecordMapping(mapping, arrayName, component, fd);
    audio->GetFieldData()->AddArray(text);
  }

  // Output 1: per time.
  auto t = DoubleColumn("Time"), fA = DoubleColumn("FrequencyA"), fB = DoubleColumn("FrequencyB"),
       cents = DoubleColumn("Cents"), beat = DoubleColumn("BeatFrequency");
  auto kA = IntColumn("KeyA"), kB = IntColumn("KeyB"), both = IntColumn("BothSounding");
  for (int r = 0; r < rows; ++r)
  {
    const double tr = (r + 0.5) / rows * total;
    const int ia = ModeAt(soundA, tr), ib = ModeAt(soundB, tr);
    const double fa = ia >= 0 && soundA[ia].key != SilentKey ? soundA[ia].frequency : 0.0;
    const double fb = ib >= 0 && soundB[ib].key != SilentKey ? soundB[ib].frequency : 0.0;
    const bool sounding = fa > 0.0 && fb > 0.0;
    t->InsertNextValue(tr);
    fA->InsertNextValue(fa);
    fB->InsertNextValue(fb);
    cents->InsertNextValue(sounding ? 1200.0 * std::log2(fb / fa) : 0.0);
    beat->InsertNextValue(sounding ? std::fabs(fa - fb) : 0.0);
    kA->InsertNextValue(ia >= 0 ? soundA[ia].key : SilentKey);
    kB->InsertNextValue(ib >= 0 ? soundB[ib].key : SilentKey);
    both->InsertNextValue(sounding ? 1 : 0);
  }
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ t, fA, fB, cents, beat, kA, kB, both })
  {
    perTime->AddColumn(a);
  }
  perTime->GetFieldData()->PassData(perMode->GetFieldData());
}

void WriteProbeRays(vtkPolyData* rays, const ScanRay& a, const ScanRay& b)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  const vtkIdType ra[2] = { points->InsertNextPoint(a.p1), points->InsertNextPoint(a.p2) };
  const vtkIdType rb[2] = { points->InsertNextPoint(b.p1), points->InsertNextPoint(b.p2) };
  lines->InsertNextCell(2, ra);
  lines->InsertNextCell(2, rb);
  rays->SetPoints(points);
  rays->SetLines(lines);
  auto member = IntColumn("Member");
  member->InsertNextValue(0);
  member->InsertNextValue(1);
  rays->GetCellData()->AddArray(member);
  rays->GetCellData()->SetActiveScalars("Member");
}

} // namespace adapter
} // namespace sonicvolume
