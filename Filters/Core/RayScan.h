// SonicVolume core: a scan of a field by one or more rays, from the march to the spatialised
// audio (paper sections 3.3 and 3.4.2). It strings together what RayMarch.h, ModalSynth.h and
// Binaural.h provide, in stages a caller can run one by one:
//
//   rays -> march (exact through a grid, or at a fixed step through a sampler)
//        -> [the caller may gather and merge the areas of several pieces: MergeAreas]
//        -> modes (BuildModes) -> synthesis (mono per ray) -> spatialisation of ray 0
//
// so that a distributed caller can exchange the modal areas between the march and the sound.
// The outputs are plain data: per-ray modal areas and modes, audio channels, the source's path
// (entry and exit points, duration), the sound-matrix keys and warnings as strings.
// The spatialiser gets an already opened HRTF: this class never opens files.
// Plain C++17, no VTK.
#ifndef SonicVolume_RayScan_h
#define SonicVolume_RayScan_h

#include "Binaural.h"
#include "Hrtf.h"
#include "ModalSynth.h"
#include "RayMarch.h"
#include "ScaleMapping.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sonicvolume
{

/// One ray of a scan: its end points and, once marched, where it is inside the data and its
/// modal areas (distances from p1, world units).
struct ScanRay
{
  double p1[3] = { 0.0, 0.0, 0.0 };
  double p2[3] = { 1.0, 0.0, 0.0 };
  double length = 1.0; // |p2 - p1|
  bool hit = false;
  double entry = 0.0;
  double exit = 0.0;
  bool aborted = false; // the last march of this ray was stopped by its progress callback
  std::vector<ModalArea> areas;

  /// The point at distance d from p1: p1 + (p2 - p1) / length * d.
  void PointAt(double d, double x[3]) const;
  /// Where the sound source starts and ends: the entry and exit points (p1 and p2 when the ray
  /// misses the data).
  void SourceEnds(double entryPoint[3], double exitPoint[3]) const;
};

/// A field on a regular grid for the exact march. `toGrid`, when set, takes a world point into
/// the grid's axis-aligned frame (origin + index * spacing), e.g. undoing an image's rotation;
/// the areas' distances are then scaled back to world distances. Empty: the grid is in world
/// coordinates.
struct GridField
{
  RegularGrid grid;
  std::function<void(const double world[3], double gridFrame[3])> toGrid;
};

/// The exact modal areas of `ray` through a grid field (MarchExact, with the field's frame
/// transform), in world distances from the ray's p1: what RayScan::MarchExact stores, for a
/// caller that combines several fields along one ray.
std::vector<ModalArea> MarchGridField(const ScanRay& ray, const GridField& field,
  const ScaleMapping& mapping, MarchReport& report, const ProgressCallback& progress = nullptr);

/// A field sampled at world points: false when the point is outside the field.
using PointSampler = std::function<bool(const double x[3], double& value)>;

/// Where the listener is for the spatialisation.
struct ScanSpatialSettings
{
  SpatialMode mode = SpatialMode::Mono;
  /// True: ParaView's default camera for the data bounds (looking down -z at the centre, +y up,
  /// at the distance that fits the bounding sphere in a 30 degree view angle). False: `listener`.
  bool automaticListener = true;
  double bounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 }; // the data bounds, for the automatic one
  Listener listener;
  double referenceDistance = 0.0; // <= 0: the listener's distance to the middle of the scan
  std::shared_ptr<const HrtfSource> hrtf; // required for SpatialMode::Hrtf (opened by the caller)
};

/// A voice of a scan besides the field itself (issue 16; the quantities in RayVoices.h): its
/// own mapping and gain, and its modal areas along the same rays.
struct ScanVoice
{
  std::string label; // what it says, e.g. "GradientMagnitude(f)", for the outputs
  ScaleMapping mapping;
  double gain = 1.0;
  std::vector<std::vector<ModalArea>> areas; // per ray
};

/// Sorts areas gathered from several pieces by start and joins neighbours of the same key and
/// degree that are at most `tolerance` apart.
void MergeAreas(std::vector<ModalArea>& areas, double tolerance);

/// ParaView's default camera for `bounds` (vtkRenderer::ResetCamera with a 30 degree view
/// angle): at the centre moved to +z by radius / sin(15 deg) (1 for empty bounds), looking down
/// -z with +y up.
Listener DefaultCameraListener(const double bounds[6]);

/// The index sub-extent of an axis-aligned regular grid (its whole extent, origin and spacing)
/// that `rays` parallel rays cross (ray j from point1 + f sweep to point2 + f sweep, f =
/// j / (rays - 1)), with one point of margin each side, clamped to the whole extent; an axis of
/// zero spacing keeps its whole range. False when no ray crosses the grid's bounds.
bool CrossedSubExtent(const double point1[3], const double point2[3], const double sweep[3],
  int rays, const int whole[6], const double origin[3], const double spacing[3], int extent[6]);

/// The modes of a note preview (the dock's piano and query notes, the player's PlayNotes):
/// `keys` one after another, each `seconds` long from onset i * seconds, at amplitude 0.5 and
/// the equal-temperament frequency for `a4Frequency`. The caller checks the keys (0..127).
std::vector<Mode> NoteSequenceModes(
  const std::vector<int>& keys, double seconds, double a4Frequency);

/// Renders each ray's modes to mono audio (Synthesize), rays[j] lasting durations[j]. On
/// failure the channels are cleared. `progress` gets the fraction of all rays done.
bool SynthesizeRays(const std::vector<std::vector<Mode>>& modes,
  const std::vector<double>& durations, const SynthParameters& synth,
  std::vector<std::vector<float>>& channels, std::vector<SynthReport>& reports, std::string& error,
  const ProgressCallback& progress = nullptr);

class RayScan
{
public:
  // ---- rays ----
  /// NumberOfRays parallel rays: ray j runs from point1 + f sweep to point2 + f sweep with
  /// f = j / (count - 1). False with a message for a count below 1 or equal or non-finite ends.
  bool SetParallelRays(const double point1[3], const double point2[3], const double sweep[3],
    int count, std::string& error);
  /// Rays given by their end points {p1, p2}. False when a ray has equal or non-finite ends.
  bool SetRays(const std::vector<std::array<double, 6>>& ends, std::string& error);
  const std::vector<ScanRay>& Rays() const { return this->RayList; }
  /// For the caller's gather and merge of the areas between the march and the sound.
  std::vector<ScanRay>& Rays() { return this->RayList; }

  // ---- march ----
  void SetMapping(const ScaleMapping& mapping) { this->Map = mapping; }
  const ScaleMapping& Mapping() const { return this->Map; }
  /// The exact march of ray j through the grid (MarchExact): its areas, hit, entry and exit.
  /// False when aborted.
  bool MarchExact(std::size_t j, const GridField& field, const ProgressCallback& progress = nullptr);
  /// The fixed-step march of ray j over [entry, exit] (distances from p1): `sampleAt(d)` is the
  /// field at distance d, NaN outside (AlongRay makes one from a point sampler). On success the
  /// ray is a hit from entry to exit (`aborted` says whether the progress callback stopped it;
  /// the call still succeeds, so that a distributed caller can go on with its collectives).
  /// False with a message for invalid parameters or too many samples.
  bool MarchFixedStep(std::size_t j, const std::function<double(double)>& sampleAt, double entry,
    double exit, double step, std::int64_t maxSamples, std::string& error,
    const ProgressCallback& progress = nullptr);
  /// The field at distance d along `ray` from a point sampler: NaN where it has no value.
  static std::function<double(double)> AlongRay(const ScanRay& ray, const PointSampler& sampler);
  /// Where ray j is inside `bounds`, as distances from p1; false when it misses them.
  bool SpanInBounds(std::size_t j, const double bounds[6], double& entry, double& exit) const;

  // ---- voices (the field is voice 1; ExtraVoices are voices 2, 3, ...) ----
  /// Voice 1's gain: its modes' amplitudes are multiplied by it (1, the default, leaves them
  /// untouched).
  void SetFieldGain(double gain) { this->Gain = gain; }
  double FieldGain() const { return this->Gain; }
  /// The caller sets each extra voice's label, mapping and gain, then marches it ray by ray
  /// after the ray itself (the voice keeps the ray's entry and exit). Empty by default.
  std::vector<ScanVoice>& ExtraVoices() { return this->Voices; }
  const std::vector<ScanVoice>& ExtraVoices() const { return this->Voices; }
  /// The exact march of extra voice v along ray j through `field` (a grid with the field's
  /// geometry, e.g. DerivedGrid). A ray that missed the data gets no areas. False when aborted.
  bool MarchVoiceExact(std::size_t v, std::size_t j, const GridField& field,
    const ProgressCallback& progress = nullptr);
  /// The fixed-step march of extra voice v over ray j's entry..exit. False with a message.
  bool MarchVoiceFixedStep(std::size_t v, std::size_t j,
    const std::function<double(double)>& sampleAt, double step, std::int64_t maxSamples,
    std::string& error, const ProgressCallback& progress = nullptr);

  // ---- modes ----
  /// Modes of every ray, and each ray's audio duration (the part inside the data at the scan
  /// speed, or the total duration; a missed ray is silent for the whole ray's time). With extra
  /// voices, a ray's modes are the field's followed by each voice's (not sorted by onset; the
  /// synthesiser visits them by onset), each voice's amplitudes times its gain. Under
  /// Compositing the extra voices take Absorption with the same A_ini and m: the opacity
  /// function is a function of the field's value, not of a derived quantity.
  bool BuildModes(const TimeMapping& time, const AmplitudeModel& amplitude, std::string& error);
  const std::vector<std::vector<Mode>>& Modes() const { return this->ModeList; }
  const std::vector<double>& Durations() const { return this->DurationList; }
  /// The voice of each mode of ray j, in Modes()'s order: 1 for the field, 2.. for the extra
  /// voices.
  const std::vector<std::vector<int>>& ModeVoices() const { return this->VoiceList; }
  /// NyquistMessage over the modes of every ray (empty when none is at or above Nyquist),
  /// counting the timbre's partials.
  std::string NyquistWarning(double sampleRate, const Timbre& timbre = Timbre()) const;

  // ---- synthesis and spatialisation ----
  /// Mono audio of ray 0, or of every ray with `everyRay`. False with a message.
  bool Synthesize(const SynthParameters& synth, bool everyRay, std::string& error,
    const ProgressCallback& progress = nullptr);
  /// Mono channel of ray j (after Synthesize). The caller may take its samples away.
  std::vector<std::vector<float>>& Channels() { return this->ChannelList; }
  const std::vector<std::vector<float>>& Channels() const { return this->ChannelList; }
  /// Ray 0's mono audio as the source moving from its entry (t = 0) to its exit (at its
  /// duration) for the listener, both channels normalised together as `synth` says.
  /// Mono mode does nothing. False with a message.
  bool Spatialize(const ScanSpatialSettings& settings, const SynthParameters& synth,
    std::string& error, const ProgressCallback& progress = nullptr);
  std::vector<float>& Left() { return this->LeftChannel; }
  std::vector<float>& Right() { return this->RightChannel; }
  /// "mono", "constant-power pan" or the HRTF's description.
  const std::string& SpatialDescription() const { return this->Description; }
  /// Gives the audio's memory back.
  void ReleaseAudio();

  // ---- the sound matrix ----
  /// Keys of `columns` time steps per ray into keys[j * columns + c]: the key of ray j at
  /// distance (c + 1/2) / columns * length, SilentKey outside every area.
  void FillMatrix(int columns, int* keys) const;
  /// The matrix image's spacing and origin: columns along ray 0, rows |sweep| / (rays - 1) apart.
  void MatrixGeometry(int columns, const double sweep[3], double spacing[3], double origin[3]) const;

private:
  std::vector<ScanRay> RayList;
  ScaleMapping Map;
  std::vector<std::vector<Mode>> ModeList;
  std::vector<double> DurationList;
  std::vector<std::vector<int>> VoiceList;
  std::vector<ScanVoice> Voices;
  double Gain = 1.0;
  std::vector<std::vector<float>> ChannelList;
  std::vector<float> LeftChannel, RightChannel;
  std::string Description = "mono";
};

} // namespace sonicvolume

#endif
