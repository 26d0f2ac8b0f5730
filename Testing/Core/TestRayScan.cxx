// The core scan object (RayScan.h) against derived ground truth: an analytic linear field whose
// crossings of the degree thresholds have closed-form distances, the box clip's entry and exit
// points, the pitch of the synthesised audio, the listener of ParaView's default camera and the
// side a panned source is heard on.
#include "RayScan.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace
{
using namespace sonicvolume;

// Chromatic, one octave from C4 over [0, 12]: degree n covers [n, n + 1), key 60 + n.
ScaleMapping Chromatic(double a4Hz = 440.0)
{
  MappingParameters p;
  p.scale = Scale::Chromatic;
  p.octaves = 1;
  p.tonicKey = 60;
  p.rangeMin = 0.0;
  p.rangeMax = 12.0;
  p.a4Hz = a4Hz;
  ScaleMapping mapping;
  std::string error;
  EXPECT_TRUE(mapping.Configure(p, error)) << error;
  return mapping;
}

// f(x, y, z) = x on the points 0..12 x 0..2 x 0..2: trilinear interpolation reproduces it
// exactly, so f crosses the threshold n at x = n.
GridField LinearField()
{
  GridField field;
  field.grid.dims[0] = 13;
  field.grid.dims[1] = 3;
  field.grid.dims[2] = 3;
  field.grid.value = [](int i, int, int) { return static_cast<double>(i); };
  return field;
}

GridField ConstantField(double value)
{
  GridField field = LinearField();
  field.grid.value = [value](int, int, int) { return value; };
  return field;
}

const double Bounds[6] = { 0.0, 12.0, 0.0, 2.0, 0.0, 2.0 };

// Along x from x = -2 to x = 14 at y = z = 1: enters at distance 2 (x = 0), leaves at 14.
RayScan ScanAlongX(int rays = 1, const double sweep[3] = nullptr)
{
  RayScan scan;
  scan.SetMapping(Chromatic());
  const double p1[3] = { -2.0, 1.0, 1.0 }, p2[3] = { 14.0, 1.0, 1.0 };
  const double none[3] = { 0.0, 0.0, 0.0 };
  std::string error;
  EXPECT_TRUE(scan.SetParallelRays(p1, p2, sweep ? sweep : none, rays, error)) << error;
  return scan;
}

double Rms(const std::vector<float>& x, std::size_t from, std::size_t to)
{
  double sum = 0.0;
  for (std::size_t n = from; n < to; ++n)
  {
    sum += double(x[n]) * x[n];
  }
  return std::sqrt(sum / (to - from));
}
} // namespace

TEST(RayScan, ExactMarchFindsTheClosedFormCrossings)
{
  RayScan scan = ScanAlongX();
  ASSERT_TRUE(scan.MarchExact(0, LinearField()));
  const ScanRay& ray = scan.Rays()[0];
  EXPECT_TRUE(ray.hit);
  EXPECT_NEAR(ray.length, 16.0, 1e-12);
  EXPECT_NEAR(ray.entry, 2.0, 1e-9);
  EXPECT_NEAR(ray.exit, 14.0, 1e-9);
  ASSERT_EQ(ray.areas.size(), 12u);
  for (int n = 0; n < 12; ++n)
  {
    const ModalArea& a = ray.areas[n];
    EXPECT_NEAR(a.start, 2.0 + n, 1e-9) << "area " << n;
    EXPECT_NEAR(a.end, 3.0 + n, 1e-9) << "area " << n;
    EXPECT_EQ(a.key, 60 + n);
    EXPECT_EQ(a.degree, n);
  }
  // The source's path: the box clip's entry and exit points.
  double in[3], out[3];
  ray.SourceEnds(in, out);
  EXPECT_NEAR(in[0], 0.0, 1e-12);
  EXPECT_NEAR(out[0], 12.0, 1e-12);
  EXPECT_NEAR(in[1], 1.0, 1e-12);
  EXPECT_NEAR(out[2], 1.0, 1e-12);
}

TEST(RayScan, ExactMarchInARotatedFrameScalesBackToWorldDistances)
{
  // The world ray runs along -y from (1, 14, 1) to (1, -2, 1); toGrid maps world (x, y, z) to
  // grid (y, x, z) and halves it, so the grid sees a ray of length 8 along x. In grid units the
  // crossings would be at 1 + n/2 ... the world distances must still be those of the field
  // f = y_world / 1 seen through the transform: grid x = y_world / 2 is a value 2 * (x / 2).
  GridField field = LinearField();
  field.grid.spacing[0] = 0.5; // grid points at x = 0, 0.5, ..., 6 carry 0..12
  field.toGrid = [](const double w[3], double g[3]) {
    g[0] = 0.5 * w[1];
    g[1] = 0.5 * w[0] + 0.5;
    g[2] = 0.5 * w[2] + 0.5;
  };
  RayScan scan;
  scan.SetMapping(Chromatic());
  std::string error;
  ASSERT_TRUE(scan.SetRays({ { 1.0, 14.0, 1.0, 1.0, -2.0, 1.0 } }, error)) << error;
  ASSERT_TRUE(scan.MarchExact(0, field));
  const ScanRay& ray = scan.Rays()[0];
  // f at world y: grid x = y / 2, value 2 * (y / 2) = y. Entering at y = 12 (distance 2),
  // the key falls from 71 to 60, crossing y = 11..1 at distances 3..13.
  ASSERT_TRUE(ray.hit);
  EXPECT_NEAR(ray.entry, 2.0, 1e-9);
  EXPECT_NEAR(ray.exit, 14.0, 1e-9);
  ASSERT_EQ(ray.areas.size(), 12u);
  for (int n = 0; n < 12; ++n)
  {
    EXPECT_NEAR(ray.areas[n].start, 2.0 + n, 1e-9);
    EXPECT_EQ(ray.areas[n].key, 71 - n);
  }
}

TEST(RayScan, FixedStepBoundariesAreWithinHalfAStep)
{
  RayScan scan = ScanAlongX();
  double entry = 0.0, exit = 0.0;
  ASSERT_TRUE(scan.SpanInBounds(0, Bounds, entry, exit));
  EXPECT_NEAR(entry, 2.0, 1e-12);
  EXPECT_NEAR(exit, 14.0, 1e-12);
  int calls = 0;
  const PointSampler sampler = [&calls](const double x[3], double& v) {
    ++calls;
    if (x[0] < 0.0 || x[0] > 12.0)
    {
      return false;
    }
    v = x[0];
    return true;
  };
  const double step = 0.3; // not a divisor of 1: the boundaries fall between samples
  std::string error;
  ASSERT_TRUE(scan.MarchFixedStep(
    0, RayScan::AlongRay(scan.Rays()[0], sampler), entry, exit, step, 1 << 20, error))
    << error;
  EXPECT_GE(calls, 40); // ceil(12 / 0.3) samples, give or take the rounding of 12 / 0.3
  EXPECT_LE(calls, 41);
  const ScanRay& ray = scan.Rays()[0];
  EXPECT_TRUE(ray.hit);
  EXPECT_FALSE(ray.aborted);
  ASSERT_EQ(ray.areas.size(), 12u);
  for (int n = 1; n < 12; ++n)
  {
    EXPECT_LE(std::fabs(ray.areas[n].start - (2.0 + n)), 0.5 * step + 1e-12) << "boundary " << n;
    EXPECT_EQ(ray.areas[n].key, 60 + n);
  }
  // Too many samples is an error, not a silent truncation.
  EXPECT_FALSE(scan.MarchFixedStep(
    0, RayScan::AlongRay(scan.Rays()[0], sampler), entry, exit, step, 10, error));
  EXPECT_FALSE(error.empty());
}

TEST(RayScan, MergeAreasJoinsPiecesOfOneKey)
{
  std::vector<ModalArea> areas(4);
  areas[0] = { 5.0, 7.0, 2, 62, 293.66 };
  areas[1] = { 2.0, 5.0 - 1e-12, 0, 60, 261.63 };
  areas[2] = { 0.0, 2.0, 0, 60, 261.63 };
  areas[3] = { 7.0, 9.0, 2, 62, 293.66 };
  MergeAreas(areas, 1e-9);
  ASSERT_EQ(areas.size(), 2u);
  EXPECT_EQ(areas[0].key, 60);
  EXPECT_DOUBLE_EQ(areas[0].start, 0.0);
  EXPECT_DOUBLE_EQ(areas[0].end, 5.0 - 1e-12);
  EXPECT_EQ(areas[1].key, 62);
  EXPECT_DOUBLE_EQ(areas[1].start, 5.0);
  EXPECT_DOUBLE_EQ(areas[1].end, 9.0);
  // A gap larger than the tolerance keeps them apart.
  std::vector<ModalArea> apart = { { 0.0, 1.0, 0, 60, 1.0 }, { 1.1, 2.0, 0, 60, 1.0 } };
  MergeAreas(apart, 1e-9);
  EXPECT_EQ(apart.size(), 2u);
}

TEST(RayScan, ModesAndAudioHaveThePitchOfTheField)
{
  // Value 9.5 is degree 9, key 69: A4, 440 Hz, on the whole ray.
  RayScan scan = ScanAlongX(2, std::array<double, 3>{ 0.0, 0.5, 0.0 }.data());
  const GridField field = ConstantField(9.5);
  ASSERT_TRUE(scan.MarchExact(0, field));
  ASSERT_TRUE(scan.MarchExact(1, field));
  TimeMapping time; // TotalDuration 5 s by default
  time.totalDuration = 1.0;
  AmplitudeModel amplitude;
  std::string error;
  ASSERT_TRUE(scan.BuildModes(time, amplitude, error)) << error;
  ASSERT_EQ(scan.Modes().size(), 2u);
  ASSERT_EQ(scan.Modes()[0].size(), 1u);
  const Mode& m = scan.Modes()[0][0];
  EXPECT_EQ(m.key, 69);
  EXPECT_NEAR(m.frequency, 440.0, 1e-9);
  EXPECT_NEAR(m.distance, 2.0, 1e-9);
  EXPECT_NEAR(m.length, 12.0, 1e-9);
  EXPECT_NEAR(scan.Durations()[0], 1.0, 1e-12);
  EXPECT_TRUE(scan.NyquistWarning(48000.0).empty());

  SynthParameters synth;
  synth.envelope = SynthParameters::ExponentialInTime;
  ASSERT_TRUE(scan.Synthesize(synth, false, error)) << error;
  ASSERT_EQ(scan.Channels().size(), 1u); // ray 0 only
  const std::vector<float>& audio = scan.Channels()[0];
  ASSERT_EQ(audio.size(), 48000u);
  // Zero crossings over 0.1 .. 0.9 s: two per period.
  int crossings = 0;
  for (std::size_t n = 4800 + 1; n < 43200; ++n)
  {
    crossings += (audio[n - 1] < 0.0f) != (audio[n] < 0.0f) ? 1 : 0;
  }
  const double hz = crossings / 2.0 / 0.8;
  EXPECT_NEAR(hz, 440.0, 2.0);
  ASSERT_TRUE(scan.Synthesize(synth, true, error)) << error;
  EXPECT_EQ(scan.Channels().size(), 2u);
  scan.ReleaseAudio();
  EXPECT_TRUE(scan.Channels().empty());
}

TEST(RayScan, NyquistWarningNamesModesAboveHalfTheRate)
{
  RayScan scan;
  scan.SetMapping(Chromatic(30000.0)); // key 69 at 30 kHz, above 24 kHz
  const double p1[3] = { -2.0, 1.0, 1.0 }, p2[3] = { 14.0, 1.0, 1.0 }, none[3] = { 0, 0, 0 };
  std::string error;
  ASSERT_TRUE(scan.SetParallelRays(p1, p2, none, 1, error));
  ASSERT_TRUE(scan.MarchExact(0, ConstantField(9.5)));
  ASSERT_TRUE(scan.BuildModes(TimeMapping(), AmplitudeModel(), error)) << error;
  EXPECT_FALSE(scan.NyquistWarning(48000.0).empty());
  EXPECT_TRUE(scan.NyquistWarning(96000.0).empty());
}

TEST(RayScan, AMissedRayIsSilentForTheScanTime)
{
  RayScan scan;
  scan.SetMapping(Chromatic());
  std::string error;
  ASSERT_TRUE(scan.SetRays({ { -5.0, -5.0, -5.0, -5.0, -5.0, -1.0 } }, error));
  ASSERT_TRUE(scan.MarchExact(0, LinearField()));
  EXPECT_FALSE(scan.Rays()[0].hit);
  TimeMapping time;
  time.mode = TimeMapping::ScanSpeed;
  time.speed = 2.0;
  ASSERT_TRUE(scan.BuildModes(time, AmplitudeModel(), error)) << error;
  EXPECT_TRUE(scan.Modes()[0].empty());
  EXPECT_NEAR(scan.Durations()[0], 4.0 / 2.0, 1e-12);
  double in[3], out[3];
  scan.Rays()[0].SourceEnds(in, out);
  EXPECT_NEAR(in[2], -5.0, 1e-12);
  EXPECT_NEAR(out[2], -1.0, 1e-12);
  time.speed = 0.0;
  EXPECT_FALSE(scan.BuildModes(time, AmplitudeModel(), error));
}

TEST(RayScan, RaysNeedDistinctFiniteEnds)
{
  RayScan scan;
  std::string error;
  const double p[3] = { 1.0, 2.0, 3.0 }, q[3] = { 2.0, 2.0, 3.0 }, sweep[3] = { 0, 1, 0 };
  EXPECT_FALSE(scan.SetParallelRays(p, p, sweep, 1, error));
  EXPECT_FALSE(scan.SetParallelRays(p, q, sweep, 0, error));
  const double nan[3] = { std::nan(""), 0.0, 0.0 };
  EXPECT_FALSE(scan.SetParallelRays(nan, q, sweep, 1, error));
  ASSERT_TRUE(scan.SetParallelRays(p, q, sweep, 3, error));
  ASSERT_EQ(scan.Rays().size(), 3u);
  EXPECT_DOUBLE_EQ(scan.Rays()[1].p1[1], 2.5); // j / (N - 1) of the sweep
  EXPECT_DOUBLE_EQ(scan.Rays()[2].p2[1], 3.0);
  EXPECT_FALSE(scan.SetRays({ { 0, 0, 0, 0, 0, 0 } }, error));
}

TEST(RayScan, SoundMatrixKeysFollowTheAreas)
{
  const double sweep[3] = { 0.0, 0.0, 0.5 };
  RayScan scan = ScanAlongX(2, sweep);
  for (std::size_t j = 0; j < 2; ++j)
  {
    ASSERT_TRUE(scan.MarchExact(j, LinearField()));
  }
  const int columns = 16; // column c at distance c + 1/2: x = c - 1.5
  std::vector<int> keys(2 * columns, -2);
  scan.FillMatrix(columns, keys.data());
  for (int j = 0; j < 2; ++j)
  {
    for (int c = 0; c < columns; ++c)
    {
      const double x = c + 0.5 - 2.0;
      const int expected = x < 0.0 || x > 12.0 ? SilentKey : 60 + static_cast<int>(std::floor(x));
      EXPECT_EQ(keys[j * columns + c], expected) << "ray " << j << " column " << c;
    }
  }
  double spacing[3], origin[3];
  scan.MatrixGeometry(columns, sweep, spacing, origin);
  EXPECT_DOUBLE_EQ(spacing[0], 1.0);
  EXPECT_DOUBLE_EQ(spacing[1], 0.5); // |sweep| / (rays - 1)
  EXPECT_DOUBLE_EQ(origin[0], 0.5);
}

TEST(RayScan, DefaultCameraListenerFitsTheBoundingSphere)
{
  const Listener l = DefaultCameraListener(Bounds);
  const double radius = std::sqrt(36.0 + 1.0 + 1.0);
  const double pi = std::acos(-1.0);
  EXPECT_NEAR(l.position[0], 6.0, 1e-12);
  EXPECT_NEAR(l.position[1], 1.0, 1e-12);
  EXPECT_NEAR(l.position[2], 1.0 + radius / std::sin(pi / 12.0), 1e-9);
  EXPECT_EQ(l.forward[2], -1.0);
  EXPECT_EQ(l.up[1], 1.0);
  const double point[6] = { 2.0, 2.0, 3.0, 3.0, 4.0, 4.0 };
  EXPECT_NEAR(DefaultCameraListener(point).position[2], 5.0, 1e-12); // empty: 1 unit away
}

TEST(RayScan, StereoPanPutsTheSourceWhereTheRayIs)
{
  RayScan scan = ScanAlongX();
  ASSERT_TRUE(scan.MarchExact(0, ConstantField(9.5)));
  TimeMapping time;
  time.totalDuration = 1.0;
  std::string error;
  ASSERT_TRUE(scan.BuildModes(time, AmplitudeModel(), error)) << error;
  SynthParameters synth;
  synth.envelope = SynthParameters::ExponentialInTime;
  ASSERT_TRUE(scan.Synthesize(synth, false, error)) << error;

  ScanSpatialSettings mono;
  ASSERT_TRUE(scan.Spatialize(mono, synth, error));
  EXPECT_EQ(scan.SpatialDescription(), "mono");
  EXPECT_TRUE(scan.Left().empty());

  ScanSpatialSettings pan;
  pan.mode = SpatialMode::StereoPan;
  std::copy(Bounds, Bounds + 6, pan.bounds);
  ASSERT_TRUE(scan.Spatialize(pan, synth, error)) << error;
  EXPECT_EQ(scan.SpatialDescription(), "constant-power pan");
  const std::vector<float>& left = scan.Left();
  const std::vector<float>& right = scan.Right();
  ASSERT_EQ(left.size(), 48000u);
  ASSERT_EQ(right.size(), 48000u);
  // Seen from the default camera (+x to the right), the source starts at x = 0, 6 units left of
  // the centre 25.3 units away: the constant-power gains are cos/sin(pi/4 (1 - s)), s the sine
  // of the lateral angle, a ratio of about 1.46 between the ears at the ends.
  const double s = 6.0 / std::hypot(6.0, 1.0 + std::sqrt(38.0) / std::sin(std::acos(-1.0) / 12.0) - 1.0);
  const double pi4 = std::acos(-1.0) / 4.0;
  const double ratio = std::cos(pi4 * (1.0 - s)) / std::sin(pi4 * (1.0 - s));
  const double early = Rms(left, 0, 2400) / Rms(right, 0, 2400);
  const double late = Rms(right, 45600, 48000) / Rms(left, 45600, 48000);
  EXPECT_NEAR(early, ratio, 0.05 * ratio);
  EXPECT_NEAR(late, ratio, 0.05 * ratio);

  // An explicit listener looking the other way (down +z from below) hears it mirrored.
  ScanSpatialSettings below = pan;
  below.automaticListener = false;
  below.listener.position[0] = 6.0;
  below.listener.position[1] = 1.0;
  below.listener.position[2] = -30.0;
  below.listener.forward[0] = 0.0;
  below.listener.forward[2] = 1.0;
  below.listener.up[1] = 1.0;
  below.listener.up[2] = 0.0;
  ASSERT_TRUE(scan.Spatialize(below, synth, error)) << error;
  EXPECT_GT(Rms(scan.Right(), 0, 2400), 1.2 * Rms(scan.Left(), 0, 2400));
}

TEST(RayScan, HrtfIsHandedOverNotOpened)
{
  RayScan scan = ScanAlongX();
  ASSERT_TRUE(scan.MarchExact(0, ConstantField(9.5)));
  TimeMapping time;
  time.totalDuration = 0.25;
  std::string error;
  ASSERT_TRUE(scan.BuildModes(time, AmplitudeModel(), error)) << error;
  SynthParameters synth;
  ASSERT_TRUE(scan.Synthesize(synth, false, error)) << error;
  ScanSpatialSettings settings;
  settings.mode = SpatialMode::Hrtf;
  std::copy(Bounds, Bounds + 6, settings.bounds);
  EXPECT_FALSE(scan.Spatialize(settings, synth, error)); // no HRTF given
  EXPECT_FALSE(error.empty());
  settings.hrtf = MakeSphericalHeadHrtf(48000.0, SphericalHeadParameters(), error);
  ASSERT_TRUE(settings.hrtf) << error;
  ASSERT_TRUE(scan.Spatialize(settings, synth, error)) << error;
  EXPECT_EQ(scan.SpatialDescription(), settings.hrtf->Description());
  ASSERT_EQ(scan.Left().size(), scan.Channels()[0].size());
  EXPECT_GT(Rms(scan.Left(), 0, scan.Left().size()), 1e-3);
  // The start is left of the camera: the left ear is louder there.
  EXPECT_GT(Rms(scan.Left(), 0, 1200), Rms(scan.Right(), 0, 1200));
}

TEST(RayScan, CrossedSubExtentHasOnePointOfMargin)
{
  const int whole[6] = { 0, 20, 0, 10, 0, 4 };
  const double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { 0.5, 1.0, 1.0 };
  // From x = 3 to x = 5 (indices 6..10) at y = 4.5, z = 2; a second ray 2 further in y.
  const double p1[3] = { 3.0, 4.5, 2.0 }, p2[3] = { 5.0, 4.5, 2.0 }, sweep[3] = { 0.0, 2.0, 0.0 };
  int extent[6];
  ASSERT_TRUE(CrossedSubExtent(p1, p2, sweep, 2, whole, origin, spacing, extent));
  EXPECT_EQ(extent[0], 5);
  EXPECT_EQ(extent[1], 11);
  EXPECT_EQ(extent[2], 3); // floor(4.5) - 1
  EXPECT_EQ(extent[3], 8); // ceil(6.5) + 1
  EXPECT_EQ(extent[4], 1);
  EXPECT_EQ(extent[5], 3);
  // Clamped to the whole extent at the edges, and a miss is reported.
  const double q1[3] = { -5.0, 5.0, 2.0 }, q2[3] = { 20.0, 5.0, 2.0 };
  ASSERT_TRUE(CrossedSubExtent(q1, q2, sweep, 1, whole, origin, spacing, extent));
  EXPECT_EQ(extent[0], 0);
  EXPECT_EQ(extent[1], 20);
  EXPECT_EQ(extent[2], 4);
  EXPECT_EQ(extent[3], 6);
  const double far1[3] = { 0.0, 50.0, 0.0 }, far2[3] = { 1.0, 50.0, 0.0 };
  EXPECT_FALSE(CrossedSubExtent(far1, far2, sweep, 1, whole, origin, spacing, extent));
}

// The note preview: key i sounds from i * seconds for seconds at A4 * 2^((key - 69) / 12).
TEST(RayScan, NoteSequenceModesFollowEachOther)
{
  const std::vector<Mode> modes = NoteSequenceModes({ 69, 60, 81 }, 0.25, 442.0);
  ASSERT_EQ(modes.size(), 3u);
  const double expected[3] = { 442.0, 442.0 * std::pow(2.0, -9.0 / 12.0), 884.0 };
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(modes[i].onset, 0.25 * static_cast<double>(i));
    EXPECT_DOUBLE_EQ(modes[i].duration, 0.25);
    EXPECT_NEAR(modes[i].frequency, expected[i], 1e-9 * expected[i]);
    EXPECT_EQ(modes[i].amplitude, 0.5);
  }
  EXPECT_EQ(modes[1].key, 60);
  EXPECT_TRUE(NoteSequenceModes({}, 1.0, 440.0).empty());
}
