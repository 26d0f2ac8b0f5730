// VTK-level tests of the Symmetry Probe and of the continuous-pitch mapping option, on the
// vortex lattice models whose symmetry is known exactly: 0 cents (to round-off) where the grid
// itself is symmetric, 0 cents within the interpolation bound elsewhere, a reading that grows
// monotonically with the displacement delta of one vortex, the pair/mix channels, the ray
// constructions, and the bad inputs.
#include "vtkMIDIField.h"
#include "vtkMIDIMapping.h"
#include "vtkRaySonification.h"
#include "vtkSymmetryProbe.h"
#include "vtkVortexDetection.h"
#include "vtkVortexLatticeSource.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
const double Pi = 3.14159265358979323846;

class Log : public vtkCommand
{
public:
  static Log* New() { return new Log; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(data ? static_cast<const char*>(data) : "");
  }
  std::vector<std::string> Errors, Warnings;
};

std::vector<double> Column(vtkTable* t, const char* name)
{
  std::vector<double> v;
  vtkDataArray* a = vtkDataArray::SafeDownCast(t->GetColumnByName(name));
  EXPECT_NE(a, nullptr) << name;
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
    v.push_back(a->GetTuple1(i));
  return v;
}

struct Lattice
{
  vtkNew<vtkVortexLatticeSource> Source;
  vtkImageData* Image() { return vtkImageData::SafeDownCast(this->Source->GetOutputDataObject(0)); }
  vtkPolyData* Truth() { return vtkPolyData::SafeDownCast(this->Source->GetOutputDataObject(1)); }
  // The true vortex nearest (x, y).
  void Nearest(double x, double y, double p[3], double skipX = 1e300, double skipY = 1e300)
  {
    double best = 1e300;
    for (vtkIdType k = 0; k < this->Truth()->GetNumberOfPoints(); ++k)
    {
      double q[3];
      this->Truth()->GetPoint(k, q);
      if (std::hypot(q[0] - skipX, q[1] - skipY) < 1e-9)
        continue;
      const double r = std::hypot(q[0] - x, q[1] - y);
      if (r < best)
      {
        best = r;
        std::copy(q, q + 3, p);
      }
    }
  }
};

// Ray A from c through n (extended by `ext` bond lengths at both ends), rotated about c.
void SetBondRay(vtkSymmetryProbe* probe, const double c[3], const double n[3], double ext, double angle)
{
  const double dx = n[0] - c[0], dy = n[1] - c[1];
  probe->SetPoint1(c[0] - ext * dx, c[1] - ext * dy, 0.0);
  probe->SetPoint2(n[0] + ext * dx, n[1] + ext * dy, 0.0);
  probe->SetRayMode(vtkSymmetryProbe::ROTATION);
  probe->SetRotationCentre(c[0], c[1], 0.0);
  probe->SetRotationAxis(0, 0, 1);
  probe->SetRotationAngle(angle);
}

double FieldNumber(vtkTable* t, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(t->GetFieldData()->GetAbstractArray(name));
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : NAN;
}

// The bilinear interpolation bound of the field: e <= hx^2/8 max|f_xx| + hy^2/8 max|f_yy|, with
// the second derivatives from second differences of the grid (x 1.2 for their own O(h^2)).
double InterpolationBound(vtkImageData* image, double& range)
{
  int dims[3];
  image->GetDimensions(dims);
  const double* h = image->GetSpacing();
  vtkDataArray* f = image->GetPointData()->GetArray("psi2");
  double fxx = 0, fyy = 0, lo = 1e300, hi = -1e300;
  for (int j = 0; j < dims[1]; ++j)
    for (int i = 0; i < dims[0]; ++i)
    {
      const double v = f->GetTuple1(i + j * dims[0]);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      if (i > 0 && i + 1 < dims[0])
        fxx = std::max(fxx, std::fabs(f->GetTuple1(i + 1 + j * dims[0]) - 2 * v + f->GetTuple1(i - 1 + j * dims[0])) / (h[0] * h[0]));
      if (j > 0 && j + 1 < dims[1])
        fyy = std::max(fyy, std::fabs(f->GetTuple1(i + (j + 1) * dims[0]) - 2 * v + f->GetTuple1(i + (j - 1) * dims[0])) / (h[1] * h[1]));
    }
  range = hi - lo;
  return 1.2 * (h[0] * h[0] * fxx + h[1] * h[1] * fyy) / 8.0;
}
} // namespace

TEST(SymmetryProbe, ExactlyZeroWhereTheGridIsSymmetricToo)
{
  // Square lattice, vortices on grid points (even points per cell), rays along the grid from a
  // vortex: the 90-degree rotation maps the grid onto itself, so both rays read the same
  // values and the probe must read 0 cents to round-off. Mirror (in the diagonal) likewise.
  Lattice lattice;
  lattice.Source->SetLatticeType(vtkVortexLatticeSource::SQUARE);
  lattice.Source->SetUnitCells(6, 6);
  lattice.Source->SetPointsPerCell(16, 16);
  lattice.Source->Update();
  double bounds[6];
  lattice.Image()->GetBounds(bounds);
  double c[3], n[3];
  lattice.Nearest(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), c);
  const double a = std::sqrt(2 * Pi / 0.5);
  const double nx[3] = { c[0] + a, c[1], 0 };
  vtkNew<vtkSymmetryProbe> probe;
  probe->SetInputConnection(lattice.Source->GetOutputPort(0));
  probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi2");
  SetBondRay(probe, c, nx, 0.25, 90.0);
  probe->Update();
  EXPECT_LT(probe->GetMaximumCents(), 1e-9);
  EXPECT_NE(std::string(probe->GetSummary()).find("symmetric within 0.000 cents"), std::string::npos)
    << probe->GetSummary();
  vtkTable* audio = vtkTable::SafeDownCast(probe->GetOutputDataObject(0));
  const std::vector<double> left = Column(audio, "Left"), right = Column(audio, "Right");
  ASSERT_EQ(left.size(), right.size());
  double diff = 0, peak = 0;
  for (std::size_t k = 0; k < left.size(); ++k)
  {
    diff = std::max(diff, std::fabs(left[k] - right[k]));
    peak = std::max(peak, std::fabs(left[k]));
  }
  EXPECT_LT(diff, 1e-5 * peak); // float samples of equal modes
  EXPECT_GT(peak, 0.1);
  // Mirror in the diagonal through the vortex maps +x onto +y: the same reading.
  probe->SetRayMode(vtkSymmetryProbe::MIRROR);
  probe->SetMirrorOrigin(c[0], c[1], 0);
  probe->SetMirrorNormal(1, -1, 0);
  probe->Update();
  EXPECT_LT(probe->GetMaximumCents(), 1e-9);
  vtkPolyData* rays = vtkPolyData::SafeDownCast(probe->GetOutputDataObject(3));
  double b2[3];
  rays->GetPoint(3, b2);
  EXPECT_NEAR(b2[0], c[0], 1e-9);
  EXPECT_NEAR(b2[1], c[1] + 1.25 * a, 1e-9);
}

TEST(SymmetryProbe, ZeroWithinTheInterpolationBoundAndConvergesAsHSquared)
{
  // Triangular lattice, 60-degree pair: the rotated ray crosses the grid differently, so the
  // bilinear interpolant differs between the two rays by at most 2 e (e the interpolation
  // bound); the cents per unit of value are 100 (K_top - K_0) / range = 2300 / range (C major,
  // two octaves). The reading must stay below that bound, and fall ~4x when h halves.
  double previous = 0.0;
  for (int px : { 16, 32 })
  {
    Lattice lattice;
    lattice.Source->SetUnitCells(8, 8);
    lattice.Source->SetPointsPerCell(px, px);
    lattice.Source->Update();
    double bounds[6];
    lattice.Image()->GetBounds(bounds);
    double c[3], n[3];
    lattice.Nearest(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), c);
    lattice.Nearest(c[0] + 3.0, c[1] + 1.0, n, c[0], c[1]);
    vtkNew<vtkSymmetryProbe> probe;
    probe->SetInputConnection(lattice.Source->GetOutputPort(0));
    probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi2");
    SetBondRay(probe, c, n, 0.25, 60.0);
    probe->Update();
    double range;
    const double e = InterpolationBound(lattice.Image(), range);
    const double bound = 2300.0 * 2.0 * e / range;
    const double reading = probe->GetMaximumCents();
    std::printf("  %2d points per cell: reading %.4f cents, bound %.4f cents\n", px, reading, bound);
    EXPECT_LT(reading, bound);
    EXPECT_GT(reading, 0.0); // the grid does break the symmetry a little
    if (previous > 0.0)
      EXPECT_NEAR(previous / reading, 4.0, 1.5);
    previous = reading;
  }
}

TEST(SymmetryProbe, ReadingGrowsMonotonicallyWithTheDisplacement)
{
  // One vortex D displaced by delta along a fixed direction; the rays stay those of the
  // undistorted lattice: A from a neighbour C through D, B = A rotated by 60 degrees about C.
  Lattice reference;
  reference.Source->SetUnitCells(8, 8);
  reference.Source->SetPointsPerCell(32, 32);
  reference.Source->Update();
  double bounds[6];
  reference.Image()->GetBounds(bounds);
  double d[3], c[3];
  reference.Nearest(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), d);
  reference.Nearest(d[0] - 3.0, d[1] + 0.5, c, d[0], d[1]);
  std::vector<double> readings, rms;
  for (double delta : { 0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4 })
  {
    Lattice lattice;
    lattice.Source->SetUnitCells(8, 8);
    lattice.Source->SetPointsPerCell(32, 32);
    lattice.Source->SetDisplaceNearPoint(true);
    lattice.Source->SetDisplacedVortexPoint(d[0], d[1]);
    lattice.Source->SetDisplacement(delta * std::cos(0.3), delta * std::sin(0.3));
    vtkNew<vtkSymmetryProbe> probe;
    probe->SetInputConnection(lattice.Source->GetOutputPort(0));
    probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi2");
    probe->GetMapping()->SetUseCustomRange(true); // the same mapping for every delta
    probe->GetMapping()->SetCustomRange(0.0, 1.0); // above the displaced peaks: no Tonic areas
    SetBondRay(probe, c, d, 0.25, 60.0);
    probe->Update();
    readings.push_back(probe->GetMaximumCents());
    rms.push_back(FieldNumber(vtkTable::SafeDownCast(probe->GetOutputDataObject(2)), "RmsCents"));
    std::printf("  delta %.2f xi: max %8.3f cents, rms %8.3f cents; %s\n", delta, readings.back(),
      rms.back(), probe->GetSummary());
  }
  for (std::size_t k = 1; k < readings.size(); ++k)
  {
    EXPECT_GT(readings[k], readings[k - 1]) << "delta index " << k;
    EXPECT_GT(rms[k], rms[k - 1]) << "delta index " << k;
  }
  // Small delta: the first-order (linear) response, reading(0.02) = 2 reading(0.01) within 10%.
  EXPECT_NEAR(readings[2] / readings[1], 2.0, 0.2);
  // Well above the undistorted floor already at delta = 0.01 xi.
  EXPECT_GT(readings[1], 3.0 * readings[0]);
}

TEST(SymmetryProbe, PairAndMixAndTimingOutputs)
{
  Lattice lattice;
  lattice.Source->SetUnitCells(6, 6);
  lattice.Source->SetPointsPerCell(20, 20);
  lattice.Source->SetDisplacement(0.3, 0.0);
  lattice.Source->Update();
  double bounds[6];
  lattice.Image()->GetBounds(bounds);
  double d[3], c[3];
  lattice.Nearest(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), d);
  lattice.Nearest(d[0] - 3.0, d[1], c, d[0], d[1]);
  vtkNew<vtkSymmetryProbe> probe;
  probe->SetInputConnection(lattice.Source->GetOutputPort(0));
  probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi2");
  probe->SetSampleRate(44100);
  probe->SetTotalDuration(2.0);
  SetBondRay(probe, c, d, 0.25, 60.0);
  probe->Update();
  vtkTable* audio = vtkTable::SafeDownCast(probe->GetOutputDataObject(0));
  const std::vector<double> left = Column(audio, "Left"), right = Column(audio, "Right");
  EXPECT_EQ(left.size(), 88200u);
  EXPECT_EQ(audio->GetNumberOfColumns(), 3); // Time, Left, Right: a stereo WAV
  EXPECT_GT(probe->GetMaximumCents(), 1.0);
  // Per time: cents and beats agree with the frequencies.
  vtkTable* perTime = vtkTable::SafeDownCast(probe->GetOutputDataObject(1));
  const std::vector<double> fa = Column(perTime, "FrequencyA"), fb = Column(perTime, "FrequencyB"),
                            cents = Column(perTime, "Cents"), beat = Column(perTime, "BeatFrequency");
  ASSERT_EQ(fa.size(), 512u);
  double maxCents = 0;
  for (std::size_t k = 0; k < fa.size(); ++k)
  {
    if (fa[k] > 0 && fb[k] > 0)
    {
      EXPECT_NEAR(cents[k], 1200 * std::log2(fb[k] / fa[k]), 1e-9);
      EXPECT_NEAR(beat[k], std::fabs(fa[k] - fb[k]), 1e-9);
      maxCents = std::max(maxCents, std::fabs(cents[k]));
    }
  }
  EXPECT_NEAR(maxCents, probe->GetMaximumCents(), 1e-9 + 1e-6 * maxCents);
  // Per note: common timing gives equal onsets; the summary is in the field data.
  vtkTable* perNote = vtkTable::SafeDownCast(probe->GetOutputDataObject(2));
  const std::vector<double> oa = Column(perNote, "OnsetA"), ob = Column(perNote, "OnsetB");
  for (std::size_t k = 0; k < oa.size(); ++k)
    EXPECT_EQ(oa[k], ob[k]);
  EXPECT_NEAR(FieldNumber(perNote, "MaximumCents"), probe->GetMaximumCents(), 1e-12);
  vtkAbstractArray* text = perNote->GetFieldData()->GetAbstractArray("SymmetrySummary");
  ASSERT_NE(text, nullptr);
  EXPECT_EQ(text->GetVariantValue(0).ToString(), probe->GetSummary());
  // Mixed: Mono = (Left + Right) / 2 with the same gain.
  probe->SetPlayMode(vtkSymmetryProbe::MIXED);
  probe->Update();
  audio = vtkTable::SafeDownCast(probe->GetOutputDataObject(0));
  EXPECT_EQ(audio->GetNumberOfColumns(), 2);
  const std::vector<double> mono = Column(audio, "Mono");
  ASSERT_EQ(mono.size(), left.size());
  for (std::size_t k = 0; k < mono.size(); k += 7)
    EXPECT_NEAR(mono[k], 0.5 * (left[k] + right[k]), 2e-7);
  // Own timing: onsets differ by the measured shifts, and the reading is recomputed.
  probe->SetTiming(vtkSymmetryProbe::OWN);
  probe->SetPlayMode(vtkSymmetryProbe::PAIR);
  probe->Update();
  perNote = vtkTable::SafeDownCast(probe->GetOutputDataObject(2));
  const std::vector<double> shift = Column(perNote, "OnsetShift");
  const std::vector<double> oa2 = Column(perNote, "OnsetA"), ob2 = Column(perNote, "OnsetB");
  int compared = 0;
  for (std::size_t k = 0; k < shift.size(); ++k)
    if (std::isfinite(shift[k]) && std::isfinite(oa2[k]) && std::isfinite(ob2[k]))
    {
      EXPECT_NEAR(shift[k], ob2[k] - oa2[k], 1e-12);
      ++compared;
    }
  EXPECT_GT(compared, 5);
}

// The probe's audio says where ray A's sound source is (ScanEntry/ScanExit/ScanDuration, as
// Ray Sonification's audio), so a player's cursor follows ray A: the ray's points where it
// lies inside the data, else where it crosses the data's bounds.
TEST(SymmetryProbe, AudioCarriesRayAsPath)
{
  Lattice lattice;
  lattice.Source->SetUnitCells(6, 6);
  lattice.Source->SetPointsPerCell(20, 20);
  lattice.Source->Update();
  double bounds[6];
  lattice.Image()->GetBounds(bounds);
  const double y = 0.5 * (bounds[2] + bounds[3]);
  vtkNew<vtkSymmetryProbe> probe;
  probe->SetInputConnection(lattice.Source->GetOutputPort(0));
  probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi2");
  probe->SetTotalDuration(1.5);
  probe->SetRayMode(vtkSymmetryProbe::ROTATION);
  probe->SetRotationCentre(0.5 * (bounds[0] + bounds[1]), y, 0.0);
  probe->SetRotationAxis(0, 0, 1);
  probe->SetRotationAngle(90.0);
  struct Case
  {
    double x1, x2;       // ray A along x at height y
    double entry, exit;  // expected x of its entry and exit
  };
  const double w = bounds[1] - bounds[0];
  for (const Case& c : { Case{ bounds[0] + 0.25 * w, bounds[0] + 0.75 * w, bounds[0] + 0.25 * w,
                           bounds[0] + 0.75 * w },
         Case{ bounds[0] - 1.0, bounds[1] + 2.0, bounds[0], bounds[1] } })
  {
    probe->SetPoint1(c.x1, y, 0.0);
    probe->SetPoint2(c.x2, y, 0.0);
    probe->Update();
    vtkTable* audio = vtkTable::SafeDownCast(probe->GetOutputDataObject(0));
    ASSERT_NE(audio, nullptr);
    vtkFieldData* fd = audio->GetFieldData();
    vtkDataArray* entry = vtkDataArray::SafeDownCast(fd->GetAbstractArray("ScanEntry"));
    vtkDataArray* exit = vtkDataArray::SafeDownCast(fd->GetAbstractArray("ScanExit"));
    ASSERT_NE(entry, nullptr);
    ASSERT_NE(exit, nullptr);
    ASSERT_EQ(entry->GetNumberOfComponents(), 3);
    // The clip is exact up to rounding of the ray parameter: 1e-9 of the ray's length.
    const double tol = 1e-9 * (c.x2 - c.x1);
    EXPECT_NEAR(entry->GetComponent(0, 0), c.entry, tol);
    EXPECT_NEAR(entry->GetComponent(0, 1), y, tol);
    EXPECT_NEAR(exit->GetComponent(0, 0), c.exit, tol);
    EXPECT_NEAR(exit->GetComponent(0, 1), y, tol);
    EXPECT_DOUBLE_EQ(FieldNumber(audio, "ScanDuration"), 1.5);
  }
}

TEST(SymmetryProbe, RaysFromDetectionPairsAndIdenticalRays)
{
  Lattice lattice;
  lattice.Source->SetUnitCells(6, 6);
  lattice.Source->SetPointsPerCell(20, 20);
  vtkNew<vtkVortexDetection> detection;
  detection->SetInputConnection(lattice.Source->GetOutputPort(0));
  detection->SetMaximumNumberOfPairs(4);
  vtkNew<vtkSymmetryProbe> probe;
  probe->SetInputConnection(0, lattice.Source->GetOutputPort(0));
  probe->SetPairsConnection(detection->GetOutputPort(2));
  probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi2");
  probe->SetRayMode(vtkSymmetryProbe::FROM_PAIRS);
  probe->SetPairIndex(2);
  probe->Update();
  vtkPolyData* suggested = vtkPolyData::SafeDownCast(detection->GetOutputDataObject(2));
  vtkPolyData* used = vtkPolyData::SafeDownCast(probe->GetOutputDataObject(3));
  for (int m = 0; m < 2; ++m)
  {
    vtkNew<vtkIdList> ids;
    suggested->GetCellPoints(4 + m, ids);
    double p[3], q[3];
    suggested->GetPoint(ids->GetId(1), p);
    used->GetPoint(2 * m + 1, q);
    EXPECT_NEAR(p[0], q[0], 1e-12);
    EXPECT_NEAR(p[1], q[1], 1e-12);
  }
  // A suggested pair on an undistorted lattice reads near 0 (detected positions and grid).
  EXPECT_LT(probe->GetMaximumCents(), 10.0);
  // Two identical rays: exactly the same channels, 0 cents.
  probe->SetRayMode(vtkSymmetryProbe::TWO_RAYS);
  probe->SetPoint1(1, 1, 0);
  probe->SetPoint2(12, 9, 0);
  probe->SetPoint3(1, 1, 0);
  probe->SetPoint4(12, 9, 0);
  probe->Update();
  EXPECT_EQ(probe->GetMaximumCents(), 0.0);
  vtkTable* audio = vtkTable::SafeDownCast(probe->GetOutputDataObject(0));
  EXPECT_EQ(Column(audio, "Left"), Column(audio, "Right"));
}

TEST(SymmetryProbe, BadInput)
{
  Lattice lattice;
  lattice.Source->SetUnitCells(3, 3);
  lattice.Source->SetPointsPerCell(10, 10);
  struct Case
  {
    const char* what;
    void (*set)(vtkSymmetryProbe*);
  } cases[] = {
    { "zero mirror normal",
      [](vtkSymmetryProbe* p) {
        p->SetRayMode(vtkSymmetryProbe::MIRROR);
        p->SetMirrorNormal(0, 0, 0);
      } },
    { "zero rotation axis",
      [](vtkSymmetryProbe* p) {
        p->SetRayMode(vtkSymmetryProbe::ROTATION);
        p->SetRotationAxis(0, 0, 0);
      } },
    { "no pairs input", [](vtkSymmetryProbe* p) { p->SetRayMode(vtkSymmetryProbe::FROM_PAIRS); } },
    { "ray misses",
      [](vtkSymmetryProbe* p) {
        p->SetPoint1(100, 100, 0);
        p->SetPoint2(110, 100, 0);
      } },
    { "point ray",
      [](vtkSymmetryProbe* p) {
        p->SetPoint1(1, 1, 0);
        p->SetPoint2(1, 1, 0);
      } },
    { "no array",
      [](vtkSymmetryProbe* p) { p->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nothing"); } },
    { "bad peak", [](vtkSymmetryProbe* p) { p->SetPeakLevel(2.0); } },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkSymmetryProbe> probe;
    vtkNew<Log> log;
    probe->AddObserver(vtkCommand::ErrorEvent, log);
    probe->SetInputConnection(lattice.Source->GetOutputPort(0));
    probe->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "psi2");
    probe->SetPoint1(1, 1, 0);
    probe->SetPoint2(6, 4, 0);
    probe->SetRotationCentre(5, 5, 0);
    probe->SetRotationAngle(10);
    c.set(probe);
    probe->Update();
    EXPECT_FALSE(log->Errors.empty()) << c.what;
  }
}

TEST(ContinuousPitchFilters, MIDIFieldAndRaySonificationFollowTheValue)
{
  // A ramp f = x on [0, 10]: MIDI Field's Frequency is the continuous pitch of each value (keys
  // stay quantised); Ray Sonification's modes sound at the continuous pitch of each area's mean
  // value, which for a ramp is the area's midpoint.
  vtkNew<vtkImageData> image;
  image->SetDimensions(11, 3, 3);
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  f->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    f->SetValue(p, image->GetPoint(p)[0]);
  image->GetPointData()->SetScalars(f);
  auto continuousHz = [](double v) { return 440.0 * std::exp2((60.0 + 23.0 * v / 10.0 - 69.0) / 12.0); };

  vtkNew<vtkMIDIField> midi;
  midi->SetInputData(image);
  midi->GetMapping()->SetContinuousPitch(true);
  midi->ComputeFrequencyOn(); // MIDI Field's Frequency array is opt-in
  midi->Update();
  vtkDataArray* hz = vtkImageData::SafeDownCast(midi->GetOutputDataObject(0))->GetPointData()->GetArray("Frequency");
  vtkDataArray* keys = vtkImageData::SafeDownCast(midi->GetOutputDataObject(0))->GetPointData()->GetArray("MIDIKey");
  ASSERT_NE(hz, nullptr);
  ASSERT_NE(keys, nullptr);
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    EXPECT_NEAR(hz->GetTuple1(p), continuousHz(f->GetValue(p)), 1e-9);
    EXPECT_EQ(std::fmod(keys->GetTuple1(p), 1.0), 0.0);
  }
  midi->GetMapping()->SetContinuousPitch(false); // the default: the degree's frequency
  midi->Update();
  hz = vtkImageData::SafeDownCast(midi->GetOutputDataObject(0))->GetPointData()->GetArray("Frequency");
  keys = vtkImageData::SafeDownCast(midi->GetOutputDataObject(0))->GetPointData()->GetArray("MIDIKey");
  ASSERT_NE(hz, nullptr);
  ASSERT_NE(keys, nullptr);
  EXPECT_NEAR(hz->GetTuple1(5), 440.0 * std::exp2((keys->GetTuple1(5) - 69.0) / 12.0), 1e-9);

  vtkNew<vtkRaySonification> ray;
  ray->SetInputData(image);
  ray->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "f");
  ray->SetPoint1(0, 1, 1);
  ray->SetPoint2(10, 1, 1);
  ray->GetMapping()->SetContinuousPitch(true);
  ray->Update();
  vtkTable* modes = vtkTable::SafeDownCast(ray->GetOutputDataObject(2));
  const std::vector<double> distance = Column(modes, "Distance"), length = Column(modes, "Length"),
                            frequency = Column(modes, "Frequency");
  ASSERT_EQ(distance.size(), 14u);
  for (std::size_t k = 0; k < distance.size(); ++k)
    EXPECT_NEAR(frequency[k], continuousHz(distance[k] + 0.5 * length[k]), 1e-9 * frequency[k]);
}
