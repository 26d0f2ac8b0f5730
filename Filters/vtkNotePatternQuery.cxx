#include "vtkNotePatternQuery.h"

#include "MidiFileReader.h"
#include "NotePattern.h"
#include "ScaleMapping.h"
#include "SonicAllCoresScope.h"
#include "SonicLargeArrays.h"
#include "SonicFieldAccess.h"
#include "SonicMappingHolder.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIDIMapping.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkNotePatternQuery);

namespace
{
using sonicvolume::KeyRun;
using sonicvolume::NotePatternMatcher;
using sonicvolume::RunMatch;

// Rays of one scan share these limits: beyond them the request is an error, not a hang.
constexpr double MaximumSamples = 2.0e9;
constexpr double MaximumRays = 1.0e8;  // lines of a line scan
// Rays scanned together along the grid lines of image data, so that reading the samples of
// rays along Y or Z walks memory in whole cache lines (64 one-byte keys, 16 floats) rather
// than one value per line.
template <typename ValueT>
constexpr vtkIdType RayGroupOf()
{
  return sizeof(ValueT) >= 64 ? 1 : static_cast<vtkIdType>(64 / sizeof(ValueT));
}

// One match found on one ray. FirstSample..LastSample are inclusive sample indices. The
// matched run keys (as many as the pattern has notes) and, for line scans, the ids to
// highlight (one per sample, -1 for none) live in the pools of the thread that found it:
// a plain struct keeps millions of matches cheap to gather and sort.
struct FoundMatch
{
  vtkIdType Ray = 0;
  vtkIdType FirstSample = 0;
  vtkIdType LastSample = 0;
  double Start[3] = { 0, 0, 0 };
  double End[3] = { 0, 0, 0 };
  std::size_t KeyOffset = 0;
  std::size_t MarkOffset = 0;
  int Pool = 0;
};

struct MatchPools
{
  std::vector<int> Keys;
  std::vector<vtkIdType> Marks;
};

// How a value becomes a key.
struct KeyRule
{
  bool Existing = false;
  int Component = 0;
  const sonicvolume::ScaleMapping* Mapping = nullptr;
  const int* DegreeKeys = nullptr;

  int FromValue(double f) const
  {
    if (this->Existing)
    {
      // Keys are integers; a value that is no number of a sensible size is no note.
      return (f > -1.0e6 && f < 1.0e6) ? static_cast<int>(std::lround(f)) : sonicvolume::SilentKey;
    }
    const int d = this->Mapping->Degree(f);
    return d < 0 ? sonicvolume::SilentKey : this->DegreeKeys[d];
  }
};

// Per-thread work space.
struct Scratch
{
  std::vector<int> Keys;
  std::vector<std::int8_t> Bytes;
  std::vector<double> T;
  std::vector<vtkIdType> Marks;
  std::vector<KeyRun> Runs;
  std::vector<int> RunKeys;
  std::vector<RunMatch> Matches;
  std::vector<double> Weights;
  vtkSmartPointer<vtkGenericCell> Cell;
  vtkIdType MaxRuns = 0;
  std::deque<FoundMatch> Found; // a deque: growing never copies what was found
  MatchPools Pools;

  /// A block of n keys of type KeyT (int or one byte), kept between calls.
  template <typename KeyT>
  KeyT* Block(std::size_t n)
  {
    if constexpr (sizeof(KeyT) == 1)
    {
      this->Bytes.resize(n);
      return this->Bytes.data();
    }
    else
    {
      this->Keys.resize(n);
      return this->Keys.data();
    }
  }
};

// What every scan shares.
struct ScanSetup
{
  KeyRule Rule;
  const NotePatternMatcher* Matcher = nullptr;
  std::size_t MinRun = 1;
  // Called between batches with the fraction done; returns false to stop (abort).
  std::function<bool(double)> Progress;
  vtkIdType MaxRuns = 0;
  bool Stopped = false;
  std::deque<FoundMatch> Found; // from every thread, in no particular order
  std::vector<MatchPools> Pools; // FoundMatch::Pool indexes these

  void Collect(vtkSMPThreadLocal<Scratch>& scratch)
  {
    for (Scratch& s : scratch)
    {
      this->MaxRuns = std::max(this->MaxRuns, s.MaxRuns);
      const int pool = static_cast<int>(this->Pools.size());
      for (FoundMatch& f : s.Found)
      {
        f.Pool = pool;
      }
      if (this->Found.empty())
      {
        this->Found.swap(s.Found); // one thread (the Sequential backend): no copy
      }
      else
      {
        this->Found.insert(this->Found.end(), s.Found.begin(), s.Found.end());
      }
      this->Pools.push_back(std::move(s.Pools));
      s.Found = std::deque<FoundMatch>();
      s.Pools = MatchPools();
    }
  }
};

// Run-length encodes one ray, matches the runs, and records the matches. For line scans
// `t` (parameter of each sample), p0/dir (the line) and `marks` give positions and the
// ids to highlight; for grid-line scans they are null and filled in later.
template <typename KeyT>
void MatchRay(const KeyT* keys, std::size_t ns, vtkIdType ray, const double* t, const double* p0,
  const double* dir, const vtkIdType* marks, Scratch& s, const ScanSetup& setup)
{
  sonicvolume::RunLengthEncode(keys, ns, setup.MinRun, s.Runs);
  s.MaxRuns = std::max(s.MaxRuns, static_cast<vtkIdType>(s.Runs.size()));
  if (s.Runs.size() < setup.Matcher->Pattern().size())
  {
    return;
  }
  s.RunKeys.resize(s.Runs.size());
  for (std::size_t r = 0; r < s.Runs.size(); ++r)
  {
    s.RunKeys[r] = s.Runs[r].key;
  }
  s.Matches.clear();
  setup.Matcher->Find(s.RunKeys, s.Matches);
  if (s.Matches.empty())
  {
    return;
  }
  std::deque<FoundMatch>& out = s.Found;
  for (const RunMatch& m : s.Matches)
  {
    FoundMatch f;
    f.Ray = ray;
    f.FirstSample = static_cast<vtkIdType>(s.Runs[m.beginRun].begin);
    f.LastSample = static_cast<vtkIdType>(s.Runs[m.endRun - 1].end) - 1;
    f.KeyOffset = s.Pools.Keys.size();
    s.Pools.Keys.insert(s.Pools.Keys.end(), s.RunKeys.begin() + static_cast<long>(m.beginRun),
      s.RunKeys.begin() + static_cast<long>(m.endRun));
    if (t)
    {
      for (int c = 0; c < 3; ++c)
      {
        f.Start[c] = p0[c] + t[f.FirstSample] * dir[c];
        f.End[c] = p0[c] + t[f.LastSample] * dir[c];
      }
      f.MarkOffset = s.Pools.Marks.size();
      s.Pools.Marks.insert(s.Pools.Marks.end(), marks + f.FirstSample, marks + f.LastSample + 1);
    }
    out.push_back(f);
  }
}

// Runs body(begin, end) over [0, n) with vtkSMPTools, in batches between which progress is
// reported and an abort honoured.
void RunBatched(vtkIdType n, double samples, ScanSetup& setup,
  const std::function<void(vtkIdType, vtkIdType)>& body)
{
  const vtkIdType batches = samples > double(1 << 22) ? std::min<vtkIdType>(n, 10) : 1;
  for (vtkIdType b = 0; b < batches; ++b)
  {
    const vtkIdType begin = n * b / batches;
    const vtkIdType end = n * (b + 1) / batches;
    vtkSMPTools::For(begin, end, body);
    if (setup.Progress && !setup.Progress(static_cast<double>(b + 1) / batches))
    {
      setup.Stopped = true;
      return;
    }
  }
}

template <typename TupleRangeT>
inline int KeyAt(const TupleRangeT& tuples, vtkIdType id, const KeyRule& rule)
{
  using ValueT = typename TupleRangeT::ComponentType;
  if constexpr (std::is_integral<ValueT>::value)
  {
    if (rule.Existing)
    {
      // Integer keys (MIDI Field's signed char MIDIKey): no conversion to double and no
      // rounding; the same "no sensible size, no note" rule as FromValue.
      const ValueT v = tuples[id][rule.Component];
      if constexpr (sizeof(ValueT) == 1)
      {
        return static_cast<int>(v);
      }
      else
      {
        return (v > ValueT(-1000000) || !std::is_signed<ValueT>::value) && v < ValueT(1000000)
          ? static_cast<int>(v)
          : sonicvolume::SilentKey;
      }
    }
  }
  return rule.FromValue(sonicvolume::adapter::ScalarOf(tuples, id, rule.Component));
}

// ---- grid lines of image data ------------------------------------------------------------

// keys[r * ns + j] = the key of sample j of ray r, for `count` rays starting at tuple `base`,
// rays strideU apart, samples strideA apart. Everything arrives by value and the block is
// __restrict: one-byte stores may alias anything, and without both the compiler reloads the
// loop's bounds and pointers after every store.
template <typename TupleRangeT, typename KeyT>
void GatherGroup(const TupleRangeT& tuples, const KeyRule rule, const vtkIdType base,
  const vtkIdType strideA, const vtkIdType strideU, const vtkIdType ns, const vtkIdType count,
  KeyT* __restrict keys)
{
  for (vtkIdType j = 0; j < ns; ++j)
  {
    const vtkIdType id = base + j * strideA;
    KeyT* __restrict column = keys + j;
    for (vtkIdType r = 0; r < count; ++r)
    {
      column[r * ns] = static_cast<KeyT>(KeyAt(tuples, id + r * strideU, rule));
    }
  }
}

struct AxisGeometry
{
  int Axis = 1;
  int U = 0; // the faster of the two other axes
  int V = 2;
  vtkIdType Dims[3] = { 1, 1, 1 };   // samples (points, or cells) per axis
  vtkIdType Stride[3] = { 1, 1, 1 }; // tuple-id step per axis

  vtkIdType NumberOfRays() const { return this->Dims[this->U] * this->Dims[this->V]; }
  vtkIdType Base(vtkIdType ray) const
  {
    return (ray % this->Dims[this->U]) * this->Stride[this->U] +
      (ray / this->Dims[this->U]) * this->Stride[this->V];
  }
};

struct AxisScanWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const AxisGeometry& g, ScanSetup& setup)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    constexpr vtkIdType RayGroup = RayGroupOf<typename decltype(tuples)::ComponentType>();
    const vtkIdType ns = g.Dims[g.Axis];
    const vtkIdType nu = g.Dims[g.U];
    const vtkIdType nv = g.Dims[g.V];
    const vtkIdType strideA = g.Stride[g.Axis];
    const vtkIdType strideU = g.Stride[g.U];
    const vtkIdType groupsPerRow = (nu + RayGroup - 1) / RayGroup;
    const KeyRule rule = setup.Rule;
    vtkSMPThreadLocal<Scratch> scratch;
    // Keys are gathered a group of rays at a time (a cache line of each row) into a per-thread
    // block, one ray after the other, then each ray is encoded and matched. One-byte keys when
    // every key fits (mapped values, or a one-byte key array such as MIDI Field's MIDIKey):
    // the block stays in L1 and run ends are found eight keys at a time.
    using ValueT = typename decltype(tuples)::ComponentType;
    const bool byteKeys = !rule.Existing || sizeof(ValueT) == 1;
    // One-byte keys stored contiguously (MIDI Field's MIDIKey): rays along X are read where
    // they lie, rays along Y or Z are transposed out 8 x 8 bytes at a time.
    const std::int8_t* rawBytes = nullptr;
    if constexpr (sizeof(ValueT) == 1 &&
      std::is_base_of<vtkAOSDataArrayTemplate<ValueT>, ArrayT>::value)
    {
      if (rule.Existing && array->GetNumberOfComponents() == 1)
      {
        rawBytes = reinterpret_cast<const std::int8_t*>(array->GetPointer(0));
      }
    }
    const auto scan = [&](auto* keyType) {
      using KeyT = std::remove_pointer_t<decltype(keyType)>;
      RunBatched(groupsPerRow * nv, double(ns) * nu * nv, setup,
        [&](vtkIdType begin, vtkIdType end) {
          Scratch& s = scratch.Local();
          KeyT* keys = s.Block<KeyT>(static_cast<std::size_t>(RayGroup * ns));
          for (vtkIdType group = begin; group < end; ++group)
          {
            const vtkIdType v = group / groupsPerRow;
            const vtkIdType u0 = (group % groupsPerRow) * RayGroup;
            const vtkIdType count = std::min<vtkIdType>(RayGroup, nu - u0);
            const vtkIdType base = g.Base(u0 + nu * v);
            const KeyT* rays = keys;
            vtkIdType rayStride = ns;
            if constexpr (sizeof(KeyT) == 1)
            {
              if (rawBytes && strideA == 1)
              {
                rays = rawBytes + base; // ray r at base + r * strideU, samples contiguous
                rayStride = strideU;
              }
              else if (rawBytes && strideU == 1)
              {
                sonicvolume::GatherRays(rawBytes + base, strideA, static_cast<std::size_t>(ns),
                  static_cast<std::size_t>(count), keys);
              }
              else
              {
                GatherGroup(tuples, rule, base, strideA, strideU, ns, count, keys);
              }
            }
            else
            {
              GatherGroup(tuples, rule, base, strideA, strideU, ns, count, keys);
            }
            for (vtkIdType r = 0; r < count; ++r)
            {
              MatchRay(rays + r * rayStride, static_cast<std::size_t>(ns), u0 + r + nu * v,
                nullptr, nullptr, nullptr, nullptr, s, setup);
            }
          }
        });
    };
    if (byteKeys)
    {
      scan(static_cast<std::int8_t*>(nullptr));
    }
    else
    {
      scan(static_cast<int*>(nullptr));
    }
    setup.Collect(scratch);
  }
};

// ---- parallel lines --------------------------------------------------------------------

// Parallel lines along Dir, Spacing apart, covering the bounds: line (iu, iv) is
// Center + OffU(iu) U + OffV(iv) V + t Dir.
struct LineSet
{
  double Dir[3], U[3], V[3], Center[3];
  double Spacing = 1.0;
  double Step = 1.0;
  vtkIdType NU = 0, NV = 0;
  double HalfLength = 0.0; // |t| <= HalfLength covers the bounds

  vtkIdType NumberOfLines() const { return this->NU * this->NV; }
  void Origin(vtkIdType line, double p[3]) const
  {
    const double ou = (static_cast<double>(line % this->NU) - 0.5 * (this->NU - 1)) * this->Spacing;
    const double ov = (static_cast<double>(line / this->NU) - 0.5 * (this->NV - 1)) * this->Spacing;
    for (int c = 0; c < 3; ++c)
    {
      p[c] = this->Center[c] + ou * this->U[c] + ov * this->V[c];
    }
  }
};

void Normalize(double v[3])
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int c = 0; c < 3; ++c)
  {
    v[c] /= n;
  }
}

// False when the direction is zero or not finite.
bool MakeLineSet(const double direction[3], const double bounds[6], double spacing, double step,
  LineSet& lines)
{
  double d[3] = { direction[0], direction[1], direction[2] };
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(n > 0.0) || !std::isfinite(n))
  {
    return false;
  }
  Normalize(d);
  // U perpendicular to d, built from the axis least aligned with d; V = d x U.
  int least = 0;
  for (int c = 1; c < 3; ++c)
  {
    if (std::abs(d[c]) < std::abs(d[least]))
    {
      least = c;
    }
  }
  double a[3] = { 0, 0, 0 };
  a[least] = 1.0;
  double u[3] = { d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0] };
  Normalize(u);
  const double v[3] = { d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0] };
  double center[3];
  for (int c = 0; c < 3; ++c)
  {
    lines.Dir[c] = d[c];
    lines.U[c] = u[c];
    lines.V[c] = v[c];
    center[c] = 0.5 * (bounds[2 * c] + bounds[2 * c + 1]);
  }
  // The extents of the box projected on U and V (from the centre), and on d.
  double hu = 0, hv = 0, hd = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    double p[3];
    for (int c = 0; c < 3; ++c)
    {
      p[c] = bounds[2 * c + ((corner >> c) & 1)] - center[c];
    }
    hu = std::max(hu, std::abs(p[0] * u[0] + p[1] * u[1] + p[2] * u[2]));
    hv = std::max(hv, std::abs(p[0] * v[0] + p[1] * v[1] + p[2] * v[2]));
    hd = std::max(hd, std::abs(p[0] * d[0] + p[1] * d[1] + p[2] * d[2]));
  }
  lines.Spacing = spacing;
  lines.Step = step;
  // Lines at centre + (i - (N-1)/2) h: N = floor(2 hu / h) + 1 lines cover [-hu, hu] in
  // steps of h, centred (so an axis-aligned scan of a grid hits its grid lines).
  lines.NU = static_cast<vtkIdType>(std::floor(2.0 * hu / spacing + 1e-9)) + 1;
  lines.NV = static_cast<vtkIdType>(std::floor(2.0 * hv / spacing + 1e-9)) + 1;
  lines.HalfLength = hd * (1.0 + 1e-12) + 1e-300;
  for (int c = 0; c < 3; ++c)
  {
    lines.Center[c] = center[c];
  }
  return true;
}

// [t0, t1] of p + t d inside the box lo..hi (slabs; `eps` of slack on each side). False if
// the line misses.
bool ClipLine(const double p[3], const double d[3], const double lo[3], const double hi[3],
  double eps, double& t0, double& t1)
{
  for (int c = 0; c < 3; ++c)
  {
    const double a = lo[c] - eps;
    const double b = hi[c] + eps;
    if (std::abs(d[c]) < 1e-300)
    {
      if (p[c] < a || p[c] > b)
      {
        return false;
      }
      continue;
    }
    double ta = (a - p[c]) / d[c];
    double tb = (b - p[c]) / d[c];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

// The samples of one line: t0 + s step, s = 0 .. floor((t1 - t0)/step).
std::size_t SampleCount(double t0, double t1, double step)
{
  return static_cast<std::size_t>(std::floor((t1 - t0) / step + 1e-9)) + 1;
}

struct ImageLineGeometry
{
  vtkImageData* Image = nullptr;
  int Extent[6];
  vtkIdType PointDims[3];
  vtkIdType CellDims[3];
  bool Cells = false;
  bool Trilinear = true;
};

struct ImageLineWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, const ImageLineGeometry& g, const LineSet& lines, ScanSetup& setup)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const KeyRule rule = setup.Rule;
    const bool trilinear = g.Trilinear && !g.Cells && !rule.Existing;
    const vtkIdType* dims = g.Cells ? g.CellDims : g.PointDims;
    const vtkIdType* pd = g.PointDims;
    // The box in index space (structured coordinates relative to the extent's start).
    const double lo[3] = { 0.0, 0.0, 0.0 };
    const double hi[3] = { double(pd[0] - 1), double(pd[1] - 1), double(pd[2] - 1) };
    const double ijk0[3] = { double(g.Extent[0]), double(g.Extent[2]), double(g.Extent[4]) };
    vtkSMPThreadLocal<Scratch> scratch;
    const double samplesPerLine = 2.0 * lines.HalfLength / lines.Step + 1.0;
    RunBatched(lines.NumberOfLines(), samplesPerLine * lines.NumberOfLines(), setup,
      [&](vtkIdType begin, vtkIdType end) {
        Scratch& s = scratch.Local();
        for (vtkIdType line = begin; line < end; ++line)
        {
          double p0[3], p1[3], i0[3], i1[3], di[3];
          lines.Origin(line, p0);
          for (int c = 0; c < 3; ++c)
          {
            p1[c] = p0[c] + lines.Dir[c];
          }
          // The line in index space (an affine map, so exact): i(t) = i0 + t di.
          g.Image->TransformPhysicalPointToContinuousIndex(p0, i0);
          g.Image->TransformPhysicalPointToContinuousIndex(p1, i1);
          for (int c = 0; c < 3; ++c)
          {
            i0[c] -= ijk0[c];
            di[c] = i1[c] - i0[c] - ijk0[c];
          }
          // The exact box, or with a little slack for lines that graze a face.
          double t0 = -lines.HalfLength;
          double t1 = lines.HalfLength;
          if (!ClipLine(i0, di, lo, hi, 0.0, t0, t1))
          {
            t0 = -lines.HalfLength;
            t1 = lines.HalfLength;
            if (!ClipLine(i0, di, lo, hi, 1e-9, t0, t1))
            {
              continue;
            }
          }
          const std::size_t ns = SampleCount(t0, t1, lines.Step);
          s.Keys.resize(ns);
          s.T.resize(ns);
          s.Marks.resize(ns);
          for (std::size_t k = 0; k < ns; ++k)
          {
            const double t = t0 + static_cast<double>(k) * lines.Step;
            s.T[k] = t;
            double x[3];
            vtkIdType nearest = 0;
            vtkIdType stride = 1;
            for (int c = 0; c < 3; ++c)
            {
              x[c] = i0[c] + t * di[c];
              vtkIdType n = g.Cells
                ? static_cast<vtkIdType>(std::floor(x[c])) // the containing cell
                : static_cast<vtkIdType>(std::llround(x[c])); // the nearest point
              n = std::min(std::max<vtkIdType>(n, 0), dims[c] - 1);
              nearest += n * stride;
              stride *= dims[c];
            }
            s.Marks[k] = nearest;
            if (!trilinear)
            {
              s.Keys[k] = KeyAt(tuples, nearest, rule);
              continue;
            }
            // Trilinear interpolation of the value, then the mapping.
            vtkIdType b[3];
            double f[3];
            for (int c = 0; c < 3; ++c)
            {
              if (pd[c] < 2)
              {
                b[c] = 0;
                f[c] = 0.0;
                continue;
              }
              b[c] = std::min(std::max<vtkIdType>(static_cast<vtkIdType>(std::floor(x[c])), 0), pd[c] - 2);
              f[c] = std::min(std::max(x[c] - double(b[c]), 0.0), 1.0);
            }
            double value = 0.0;
            for (int corner = 0; corner < 8; ++corner)
            {
              double w = 1.0;
              vtkIdType id = 0;
              vtkIdType st = 1;
              bool skip = false;
              for (int c = 0; c < 3; ++c)
              {
                const int bit = (corner >> c) & 1;
                if (bit && pd[c] < 2)
                {
                  skip = true;
                  break;
                }
                w *= bit ? f[c] : 1.0 - f[c];
                id += (b[c] + bit) * st;
                st *= pd[c];
              }
              if (!skip && w != 0.0)
              {
                value += w * sonicvolume::adapter::ScalarOf(tuples, id, rule.Component);
              }
            }
            s.Keys[k] = rule.FromValue(value);
          }
          MatchRay(s.Keys.data(), ns, line, s.T.data(), p0, lines.Dir, s.Marks.data(), s, setup);
        }
      });
    setup.Collect(scratch);
  }
};

// Lines through any dataset, probed with a static cell locator.
void ProbeLines(vtkDataSet* data, vtkDataArray* array, bool cells, vtkStaticCellLocator* locator,
  const LineSet& lines, ScanSetup& setup)
{
  double bounds[6];
  data->GetBounds(bounds);
  const double lo[3] = { bounds[0], bounds[2], bounds[4] };
  const double hi[3] = { bounds[1], bounds[3], bounds[5] };
  const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const int maxCell = std::max(8, data->GetMaxCellSize());
  const KeyRule rule = setup.Rule;
  vtkSMPThreadLocal<Scratch> scratch;
  const double samplesPerLine = 2.0 * lines.HalfLength / lines.Step + 1.0;
  RunBatched(lines.NumberOfLines(), samplesPerLine * lines.NumberOfLines(), setup,
    [&](vtkIdType begin, vtkIdType end) {
      Scratch& s = scratch.Local();
      if (!s.Cell)
      {
        s.Cell = vtkSmartPointer<vtkGenericCell>::New();
        s.Weights.resize(static_cast<std::size_t>(maxCell));
      }
      for (vtkIdType line = begin; line < end; ++line)
      {
        double p0[3];
        lines.Origin(line, p0);
        double t0 = -lines.HalfLength;
        double t1 = lines.HalfLength;
        // The exact box (a sample just outside the data would find no cell), or with a
        // little slack for lines that graze a face.
        if (!ClipLine(p0, lines.Dir, lo, hi, 0.0, t0, t1))
        {
          t0 = -lines.HalfLength;
          t1 = lines.HalfLength;
          if (!ClipLine(p0, lines.Dir, lo, hi, 1e-9 * diag, t0, t1))
          {
            continue;
          }
        }
        const std::size_t ns = SampleCount(t0, t1, lines.Step);
        s.Keys.resize(ns);
        s.T.resize(ns);
        s.Marks.resize(ns);
        for (std::size_t k = 0; k < ns; ++k)
        {
          const double t = t0 + static_cast<double>(k) * lines.Step;
          s.T[k] = t;
          double x[3] = { p0[0] + t * lines.Dir[0], p0[1] + t * lines.Dir[1], p0[2] + t * lines.Dir[2] };
          double pcoords[3];
          int subId = 0;
          const vtkIdType cell = locator->FindCell(x, 0.0, s.Cell, subId, pcoords, s.Weights.data());
          if (cell < 0)
          {
            s.Keys[k] = sonicvolume::SilentKey; // outside the data: no note
            s.Marks[k] = -1;
            continue;
          }
          if (cells)
          {
            s.Marks[k] = cell;
            s.Keys[k] = rule.FromValue(sonicvolume::adapter::ValueOf(array, cell, rule.Component));
            continue;
          }
          const vtkIdType n = s.Cell->GetNumberOfPoints();
          vtkIdType best = 0;
          double value = 0.0;
          for (vtkIdType i = 0; i < n; ++i)
          {
            if (s.Weights[i] > s.Weights[best])
            {
              best = i;
            }
            if (!rule.Existing)
            {
              value += s.Weights[i] *
                sonicvolume::adapter::ValueOf(array, s.Cell->GetPointId(i), rule.Component);
            }
          }
          s.Marks[k] = s.Cell->GetPointId(best);
          s.Keys[k] = rule.Existing
            ? rule.FromValue(sonicvolume::adapter::ValueOf(array, s.Marks[k], rule.Component))
            : rule.FromValue(value);
        }
        MatchRay(s.Keys.data(), ns, line, s.T.data(), p0, lines.Dir, s.Marks.data(), s, setup);
      }
    });
  setup.Collect(scratch);
}

bool IsIntegerArray(vtkDataArray* array)
{
  switch (array->GetDataType())
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

// Mean point spacing: (volume of the non-flat bounds / points)^(1 / their dimension).
double MeanSpacing(vtkDataSet* data)
{
  double b[6];
  data->GetBounds(b);
  double measure = 1.0;
  int dim = 0;
  double largest = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double l = b[2 * c + 1] - b[2 * c];
    largest = std::max(largest, l);
    if (l > 0.0)
    {
      measure *= l;
      ++dim;
    }
  }
  if (dim == 0)
  {
    return 1.0;
  }
  const double n = std::max<double>(2.0, static_cast<double>(data->GetNumberOfPoints()));
  const double h = std::pow(measure / n, 1.0 / dim);
  return (h > 0.0 && std::isfinite(h)) ? h : largest;
}

} // namespace

vtkNotePatternQuery::vtkNotePatternQuery()
  : Mapping(vtkSmartPointer<vtkMIDIMapping>::New())
{
  this->SetNumberOfOutputPorts(3);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkNotePatternQuery::~vtkNotePatternQuery() = default;

void vtkNotePatternQuery::SetMapping(vtkMIDIMapping* mapping)
{
  if (mapping && mapping != this->Mapping)
  {
    this->Mapping = mapping;
    this->Modified();
  }
}

vtkMIDIMapping* vtkNotePatternQuery::GetMapping()
{
  return this->Mapping;
}

vtkMTimeType vtkNotePatternQuery::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Mapping->GetMTime());
}

int vtkNotePatternQuery::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    return this->Superclass::FillOutputPortInformation(port, info);
  }
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkNotePatternQuery::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Output 0 has the input's type; outputs 1 and 2 (table, polydata) are made by the
  // executive from their port information.
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  if (!input)
  {
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkDataSet* output = vtkDataSet::SafeDownCast(info->Get(vtkDataObject::DATA_OBJECT()));
  if (!output || !output->IsA(input->GetClassName()))
  {
    vtkSmartPointer<vtkDataSet> made;
    made.TakeReference(input->NewInstance());
    info->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  return 1;
}

int vtkNotePatternQuery::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const sonicvolume::adapter::AllCoresScope allCores;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  vtkPolyData* segments = vtkPolyData::GetData(outputVector, 2);
  this->NumberOfMatches = 0;
  this->NumberOfRays = 0;
  this->MaximumRunsPerRay = 0;
  this->PatternKeys.clear();
  this->PatternNotes.clear();
  if (!input || !output || !table || !segments)
  {
    vtkErrorMacro("Note Pattern Query needs a vtkDataSet input.");
    return 0;
  }
  output->ShallowCopy(input);
  vtkNew<vtkFieldData> fieldData; // private: the input's must not receive our arrays
  fieldData->ShallowCopy(input->GetFieldData());
  output->SetFieldData(fieldData);

  // ---- the pattern
  std::vector<int> pattern;
  std::string error;
  if (this->PatternSource == MIDI_FILE)
  {
    if (this->PatternFile.empty())
    {
      vtkErrorMacro("Note Pattern Query: Pattern Source is MIDI File but no Pattern File is set.");
      return 0;
    }
    if (!sonicvolume::ReadMidiFileNoteKeys(this->PatternFile, pattern, error))
    {
      vtkErrorMacro("Note Pattern Query: " << error << ".");
      return 0;
    }
  }
  else if (!sonicvolume::ParseNotePattern(this->Pattern, pattern, error))
  {
    vtkErrorMacro("Note Pattern Query: " << error << ".");
    return 0;
  }
  if (this->Tolerance == 0)
  {
    const std::vector<int> given = pattern;
    if (sonicvolume::CollapseRepeatedKeys(pattern) > 0)
    {
      vtkWarningMacro("Note Pattern Query: the pattern repeats notes ("
        << sonicvolume::KeysToNoteNames(given) << "); neighbouring runs never share a key, so "
        << "repeated notes were merged: searching for " << sonicvolume::KeysToNoteNames(pattern)
        << ".");
    }
  }
  const auto mode = static_cast<sonicvolume::MatchMode>(this->MatchMode);
  NotePatternMatcher matcher;
  if (!matcher.Configure(pattern, mode, this->Tolerance, error))
  {
    vtkErrorMacro("Note Pattern Query: " << error << ".");
    return 0;
  }
  if (pattern.size() == 1 && mode == sonicvolume::MatchMode::Transposed)
  {
    vtkWarningMacro("Note Pattern Query: a one-note pattern in Transposed mode matches every run.");
  }
  this->PatternKeys = sonicvolume::KeysToString(pattern);
  this->PatternNotes = sonicvolume::KeysToNoteNames(pattern);

  // ---- the keys
  if (input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("Note Pattern Query: the input is empty; nothing to search.");
    return 1;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector, association);
  if (!array)
  {
    vtkErrorMacro("Note Pattern Query: no array to search. Choose a point or cell array in "
                  "'Scalars' (MIDIKey, or scalars to map).");
    return 0;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkErrorMacro("Note Pattern Query searches point or cell arrays only; '"
      << (array->GetName() ? array->GetName() : "") << "' is neither.");
    return 0;
  }
  const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  const std::string arrayName = array->GetName() ? array->GetName() : "";
  bool existing = this->KeySource == EXISTING_KEYS;
  if (this->KeySource == AUTO)
  {
    existing = arrayName == "MIDIKey" && array->GetNumberOfComponents() == 1 && IsIntegerArray(array);
  }
  KeyRule rule;
  rule.Existing = existing;
  sonicvolume::ScaleMapping mapping;
  if (existing)
  {
    if (array->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro("Note Pattern Query: existing keys need a one-component array; '"
        << arrayName << "' has " << array->GetNumberOfComponents() << " components.");
      return 0;
    }
    if (!IsIntegerArray(array))
    {
      vtkWarningMacro("Note Pattern Query: '" << arrayName
                                              << "' is not an integer array; its values are "
                                                 "rounded to MIDI keys.");
    }
    rule.Component = 0;
  }
  else
  {
    if (!sonicvolume::adapter::SelectComponent(this->Mapping, array, rule.Component, error))
    {
      vtkErrorMacro("Note Pattern Query: " << error << ".");
      return 0;
    }
    double range[2];
    if (this->Mapping->GetUseCustomRange())
    {
      this->Mapping->GetCustomRange(range);
      if (!(std::isfinite(range[0]) && std::isfinite(range[1]) && range[1] > range[0]))
      {
        vtkErrorMacro("Note Pattern Query: the custom range must satisfy min < max with finite "
                      "values; got ["
          << range[0] << ", " << range[1] << "].");
        return 0;
      }
    }
    else if (!sonicvolume::adapter::FiniteRange(array, rule.Component, range))
    {
      vtkWarningMacro("Note Pattern Query: '" << arrayName
                                              << "' has no finite value; every value follows "
                                                 "the OutsideRange policy.");
      range[0] = range[1] = 0.0;
    }
    else if (range[0] == range[1])
    {
      vtkWarningMacro("Note Pattern Query: '" << arrayName << "' is constant (" << range[0]
                                              << "); every value maps to the tonic.");
    }
    if (!this->Mapping->ToCore(range[0], range[1], mapping, error))
    {
      vtkErrorMacro("Note Pattern Query: " << error << ".");
      return 0;
    }
    rule.Mapping = &mapping;
    rule.DegreeKeys = mapping.Keys().data();
  }

  // ---- the scan
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  const bool axisScan = image && this->ScanDirection != ARBITRARY;
  ScanSetup setup;
  setup.Rule = rule;
  setup.Matcher = &matcher;
  setup.MinRun = static_cast<std::size_t>(std::max(1, this->MinimumRunLength));
  setup.Progress = [this](double done) {
    this->UpdateProgress(done);
    return !this->GetAbortExecute();
  };

  AxisGeometry axis;
  vtkSmartPointer<vtkStaticCellLocator> locator;
  if (axisScan)
  {
    int extent[6];
    image->GetExtent(extent);
    for (int c = 0; c < 3; ++c)
    {
      const vtkIdType points = extent[2 * c + 1] - extent[2 * c] + 1;
      axis.Dims[c] = cells ? std::max<vtkIdType>(1, points - 1) : points;
    }
    axis.Stride[0] = 1;
    axis.Stride[1] = axis.Dims[0];
    axis.Stride[2] = axis.Dims[0] * axis.Dims[1];
    axis.Axis = this->ScanDirection;
    axis.U = axis.Axis == 0 ? 1 : 0;
    axis.V = axis.Axis == 2 ? 1 : 2;
    this->NumberOfRays = axis.NumberOfRays();
    AxisScanWorker worker;
    if (!vtkArrayDispatch::Dispatch::Execute(array, worker, axis, setup))
    {
      worker(array, axis, setup);
    }
  }
  else
  {
    double direction[3] = { 0, 0, 0 };
    if (this->ScanDirection == ARBITRARY)
    {
      std::copy(this->Direction, this->Direction + 3, direction);
    }
    else
    {
      direction[this->ScanDirection] = 1.0;
    }
    double bounds[6];
    input->GetBounds(bounds);
    double automatic = 0.0;
    if (image)
    {
      double spacing[3];
      image->GetSpacing(spacing);
      int dims[3];
      image->GetDimensions(dims);
      automatic = std::numeric_limits<double>::infinity();
      for (int c = 0; c < 3; ++c)
      {
        if (dims[c] > 1 && spacing[c] != 0.0)
        {
          automatic = std::min(automatic, std::abs(spacing[c]));
        }
      }
      if (!std::isfinite(automatic))
      {
        automatic = 1.0; // a single point
      }
    }
    else
    {
      automatic = MeanSpacing(input);
    }
    const double step = this->StepSize > 0.0 ? this->StepSize : automatic;
    const double spacing = this->RaySpacing > 0.0 ? this->RaySpacing : automatic;
    LineSet lines;
    if (!MakeLineSet(direction, bounds, spacing, step, lines))
    {
      vtkErrorMacro("Note Pattern Query: the scan Direction must be a non-zero finite vector; got ("
        << direction[0] << ", " << direction[1] << ", " << direction[2] << ").");
      return 0;
    }
    const double rays = double(lines.NU) * double(lines.NV);
    const double samples = rays * (2.0 * lines.HalfLength / step + 1.0);
    if (!(rays <= MaximumRays) || !(samples <= MaximumSamples))
    {
      vtkErrorMacro("Note Pattern Query: the scan would need " << rays << " lines and up to "
        << samples << " samples (Step Size " << step << ", Ray Spacing " << spacing
        << "); increase Step Size or Ray Spacing.");
      return 0;
    }
    this->NumberOfRays = lines.NumberOfLines();
    if (image)
    {
      ImageLineGeometry g;
      g.Image = image;
      image->GetExtent(g.Extent);
      for (int c = 0; c < 3; ++c)
      {
        g.PointDims[c] = g.Extent[2 * c + 1] - g.Extent[2 * c] + 1;
        g.CellDims[c] = std::max<vtkIdType>(1, g.PointDims[c] - 1);
      }
      g.Cells = cells;
      g.Trilinear = this->Interpolation == TRILINEAR;
      ImageLineWorker worker;
      if (!vtkArrayDispatch::Dispatch::Execute(array, worker, g, lines, setup))
      {
        worker(array, g, lines, setup);
      }
    }
    else
    {
      if (input->GetNumberOfCells() == 0)
      {
        vtkErrorMacro("Note Pattern Query: '"
          << input->GetClassName() << "' has points but no cells, so there is nothing to sample "
          << "between them along a scan line. Give the points cells (e.g. Delaunay 3D, or "
             "Mask Points with Generate Vertices) or resample them to an image.");
        return 0;
      }
      locator = vtkSmartPointer<vtkStaticCellLocator>::New();
      locator->SetDataSet(input);
      locator->BuildLocator();
      // Warm-up from one thread, so the dataset's lazily built cell structures exist before
      // the threads ask for cells.
      vtkNew<vtkGenericCell> cell;
      input->GetCell(0, cell);
      ProbeLines(input, array, cells, locator, lines, setup);
    }
  }
  this->MaximumRunsPerRay = setup.MaxRuns;
  if (setup.Stopped)
  {
    vtkWarningMacro("Note Pattern Query: aborted; the results are incomplete.");
  }

  // ---- the outputs
  const vtkIdType numTuples = array->GetNumberOfTuples();

  // Ids in ray order, then along the ray (each ray's matches have distinct first samples).
  std::deque<FoundMatch>& found = setup.Found;
  const auto inOrder = [](const FoundMatch& a, const FoundMatch& b) {
    return a.Ray != b.Ray ? a.Ray < b.Ray : a.FirstSample < b.FirstSample;
  };
  if (!std::is_sorted(found.begin(), found.end(), inOrder)) // one thread: already in order
  {
    std::sort(found.begin(), found.end(), inOrder);
  }
  if (found.size() >= static_cast<std::size_t>(VTK_INT_MAX))
  {
    vtkErrorMacro("Note Pattern Query: " << found.size()
                                         << " matches exceed the int range of PatternMatch.");
    return 0;
  }
  const vtkIdType count = static_cast<vtkIdType>(found.size());
  const std::size_t m = pattern.size();
  int extent[6] = { 0, 0, 0, 0, 0, 0 };
  if (image)
  {
    image->GetExtent(extent);
  }
  const auto gridPoint = [&](vtkIdType ray, vtkIdType sample, double x[3]) {
    // Structured coordinates of a sample of a grid-line ray, then world coordinates.
    double ijk[3];
    vtkIdType idx[3];
    idx[axis.Axis] = sample;
    idx[axis.U] = ray % axis.Dims[axis.U];
    idx[axis.V] = ray / axis.Dims[axis.U];
    for (int c = 0; c < 3; ++c)
    {
      const bool flat = extent[2 * c + 1] == extent[2 * c];
      ijk[c] = extent[2 * c] + static_cast<double>(idx[c]) + (cells && !flat ? 0.5 : 0.0);
    }
    image->TransformContinuousIndexToPhysicalPoint(ijk, x);
  };

  // PatternMatch: the match id (1..count) of each value, 0 for none, in the smallest unsigned
  // type that holds the largest id (one byte up to 255 matches): the array is as large as the
  // field, and its pages are what a query pays for, not the matching.
  const int markType = count <= VTK_UNSIGNED_CHAR_MAX ? VTK_UNSIGNED_CHAR
    : count <= VTK_UNSIGNED_SHORT_MAX                 ? VTK_UNSIGNED_SHORT
                                                      : VTK_INT;
  // The previous execution's array when only this filter holds it (the previous output let
  // go of it in ShallowCopy above) and it fits: then only what it marked is cleared.
  vtkSmartPointer<vtkDataArray> marks = this->KeptMarks;
  const bool reuse = marks && marks->GetReferenceCount() == 2 && marks->GetDataType() == markType &&
    marks->GetNumberOfTuples() == numTuples && marks->GetNumberOfComponents() == 1;
  if (!reuse)
  {
    this->KeptMarks = nullptr;
    if (markType == VTK_UNSIGNED_CHAR)
    {
      marks = sonicvolume::adapter::NewLargeArray<vtkUnsignedCharArray>("PatternMatch", numTuples, true);
    }
    else if (markType == VTK_UNSIGNED_SHORT)
    {
      marks = sonicvolume::adapter::NewLargeArray<vtkUnsignedShortArray>("PatternMatch", numTuples, true);
    }
    else
    {
      marks = sonicvolume::adapter::NewLargeArray<vtkIntArray>("PatternMatch", numTuples, true);
    }
  }
  if (!marks)
  {
    vtkErrorMacro("Note Pattern Query: cannot allocate PatternMatch for " << numTuples << " values.");
    return 0;
  }
  // A new array starts zeroed (untouched pages); a reused one is cleared where it was marked,
  // or wholly when its marks were not recorded.
  const bool clearAll = reuse && this->MarksAllDirty;
  this->MarksAllDirty = !axisScan; // line scans do not record their runs
  vtkIdType markedSamples = 0, largestId = 0; // for the range of PatternMatch
  const auto writeMarks = [&](auto* mark) {
    using MarkT = std::remove_pointer_t<decltype(mark)>;
    if (clearAll)
    {
      vtkSMPTools::Fill(mark, mark + numTuples, MarkT(0));
    }
    else if (reuse)
    {
      for (const auto& run : this->MarkedRuns)
      {
        for (vtkIdType i = 0; i < run[2]; ++i)
        {
          mark[run[0] + i * run[1]] = 0;
        }
      }
    }
    this->MarkedRuns.clear();
    const auto markOnce = [&](MarkT& target, MarkT id) {
      if (!target)
      {
        target = id;
        ++markedSamples;
        largestId = static_cast<vtkIdType>(id);
      }
    };
    // Serial, in id order, so overlapping matches keep the lowest id.
    for (vtkIdType n = 0; n < count; ++n)
    {
      FoundMatch& f = found[n];
      const MarkT id = static_cast<MarkT>(n + 1);
      if (axisScan)
      {
        gridPoint(f.Ray, f.FirstSample, f.Start);
        gridPoint(f.Ray, f.LastSample, f.End);
        const vtkIdType base = axis.Base(f.Ray);
        const vtkIdType stride = axis.Stride[axis.Axis];
        for (vtkIdType sample = f.FirstSample; sample <= f.LastSample; ++sample)
        {
          markOnce(mark[base + sample * stride], id);
        }
        this->MarkedRuns.push_back(
          { base + f.FirstSample * stride, stride, f.LastSample - f.FirstSample + 1 });
      }
      else
      {
        const vtkIdType* ids = setup.Pools[f.Pool].Marks.data() + f.MarkOffset;
        for (vtkIdType sample = 0; sample <= f.LastSample - f.FirstSample; ++sample)
        {
          const vtkIdType t = ids[sample];
          if (t >= 0 && t < numTuples)
          {
            markOnce(mark[t], id);
          }
        }
      }
    }
  };
  if (auto* bytes = vtkUnsignedCharArray::FastDownCast(marks))
  {
    writeMarks(bytes->GetPointer(0));
  }
  else if (auto* shorts = vtkUnsignedShortArray::FastDownCast(marks))
  {
    writeMarks(shorts->GetPointer(0));
  }
  else
  {
    writeMarks(vtkIntArray::FastDownCast(marks)->GetPointer(0));
  }

  // The table and the segments, allocated once and filled in parallel.
  vtkNew<vtkIntArray> idColumn;
  idColumn->SetName("MatchId");
  idColumn->SetNumberOfTuples(count);
  vtkNew<vtkIdTypeArray> rayColumn;
  rayColumn->SetName("RayIndex");
  rayColumn->SetNumberOfTuples(count);
  vtkNew<vtkIdTypeArray> firstColumn;
  firstColumn->SetName("FirstSample");
  firstColumn->SetNumberOfTuples(count);
  vtkNew<vtkIdTypeArray> lastColumn;
  lastColumn->SetName("LastSample");
  lastColumn->SetNumberOfTuples(count);
  vtkNew<vtkDoubleArray> startColumn;
  startColumn->SetName("Start");
  startColumn->SetNumberOfComponents(3);
  startColumn->SetNumberOfTuples(count);
  vtkNew<vtkDoubleArray> endColumn;
  endColumn->SetName("End");
  endColumn->SetNumberOfComponents(3);
  endColumn->SetNumberOfTuples(count);
  vtkNew<vtkStringArray> keysColumn;
  keysColumn->SetName("Keys");
  keysColumn->SetNumberOfValues(count);
  vtkNew<vtkStringArray> notesColumn;
  notesColumn->SetName("Notes");
  notesColumn->SetNumberOfValues(count);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(2 * count);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(count + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(2 * count);
  vtkNew<vtkIntArray> segmentIds;
  segmentIds->SetName("MatchId");
  segmentIds->SetNumberOfTuples(count);
  vtkNew<vtkIdTypeArray> segmentRays;
  segmentRays->SetName("RayIndex");
  segmentRays->SetNumberOfTuples(count);
  double* pointData = static_cast<vtkDoubleArray*>(points->GetData())->GetPointer(0);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkStdString* keyText = keysColumn->GetPointer(0);
  vtkStdString* noteText = notesColumn->GetPointer(0);
  off[count] = 2 * count;
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    std::vector<int> keys(m);
    for (vtkIdType n = begin; n < end; ++n)
    {
      const FoundMatch& f = found[n];
      const int id = static_cast<int>(n) + 1;
      const int* k = setup.Pools[f.Pool].Keys.data() + f.KeyOffset;
      keys.assign(k, k + m);
      idColumn->SetValue(n, id);
      rayColumn->SetValue(n, f.Ray);
      firstColumn->SetValue(n, f.FirstSample);
      lastColumn->SetValue(n, f.LastSample);
      startColumn->SetTypedTuple(n, f.Start);
      endColumn->SetTypedTuple(n, f.End);
      keyText[n] = sonicvolume::KeysToString(keys); // distinct elements: no race
      noteText[n] = sonicvolume::KeysToNoteNames(keys);
      std::copy(f.Start, f.Start + 3, pointData + 6 * n);
      std::copy(f.End, f.End + 3, pointData + 6 * n + 3);
      off[n] = 2 * n;
      conn[2 * n] = 2 * n;
      conn[2 * n + 1] = 2 * n + 1;
      segmentIds->SetValue(n, id);
      segmentRays->SetValue(n, f.Ray);
    }
  });
  keysColumn->DataChanged();
  notesColumn->DataChanged();
  vtkNew<vtkCellArray> lineCells;
  lineCells->SetData(offsets, connectivity);
  this->NumberOfMatches = count;

  vtkDataSetAttributes* attributes = cells
    ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
    : static_cast<vtkDataSetAttributes*>(output->GetPointData());
  marks->Modified(); // a reused array's cached range must not survive the new marks
  // Known without a pass: 0 wherever nothing matched, ids up to the largest one written.
  sonicvolume::adapter::SetKnownRange(
    marks, markedSamples < numTuples ? 0.0 : 1.0, static_cast<double>(largestId));
  attributes->AddArray(marks);
  this->KeptMarks = marks;
  attributes->SetActiveScalars("PatternMatch"); // highlight by default; keeps the other arrays

  table->AddColumn(idColumn);
  table->AddColumn(rayColumn);
  table->AddColumn(firstColumn);
  table->AddColumn(lastColumn);
  table->AddColumn(startColumn);
  table->AddColumn(endColumn);
  table->AddColumn(keysColumn);
  table->AddColumn(notesColumn);

  segments->SetPoints(points);
  segments->SetLines(lineCells);
  segments->GetCellData()->AddArray(segmentIds);
  segments->GetCellData()->AddArray(segmentRays);

  vtkNew<vtkIntArray> patternArray;
  patternArray->SetName("NotePattern_Keys");
  for (int k : pattern)
  {
    patternArray->InsertNextValue(k);
  }
  fieldData->AddArray(patternArray);
  vtkNew<vtkIdTypeArray> countArray;
  countArray->SetName("NotePattern_NumberOfMatches");
  countArray->InsertNextValue(this->NumberOfMatches);
  fieldData->AddArray(countArray);
  if (!existing)
  {
    sonicvolume::adapter::RecordMapping(mapping, arrayName.c_str(), rule.Component, fieldData);
  }

  if (this->MaximumRunsPerRay < static_cast<vtkIdType>(pattern.size()))
  {
    vtkWarningMacro("Note Pattern Query: the pattern has "
      << pattern.size() << " notes but no ray has more than " << this->MaximumRunsPerRay
      << " runs of one key: no match. Try a shorter pattern, a smaller Minimum Run Length or "
         "more octaves in the mapping.");
  }
  return 1;
}

void vtkNotePatternQuery::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "KeySource: " << this->KeySource << "\n";
  os << indent << "PatternSource: " << this->PatternSource << "\n";
  os << indent << "Pattern: " << this->Pattern << "\n";
  os << indent << "PatternFile: " << this->PatternFile << "\n";
  os << indent << "MatchMode: " << this->MatchMode << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MinimumRunLength: " << this->MinimumRunLength << "\n";
  os << indent << "ScanDirection: " << this->ScanDirection << "\n";
  os << indent << "Direction: " << this->Direction[0] << " " << this->Direction[1] << " "
     << this->Direction[2] << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "RaySpacing: " << this->RaySpacing << "\n";
  os << indent << "Interpolation: " << this->Interpolation << "\n";
  os << indent << "NumberOfMatches: " << this->NumberOfMatches << "\n";
  os << indent << "Mapping:\n";
  this->Mapping->PrintSelf(os, indent.GetNextIndent());
}
