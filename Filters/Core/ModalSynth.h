// SonicVolume core: modes and their synthesis, paper section 3.4.2.
//
//   I(d) = sum_i A_i * M_i * env_i(d),  M_i = sin(w_i (t - t_i))
//
// Modal areas (RayMarch.h) become modes with an onset time, a duration and an amplitude; the
// synthesiser renders them to a sample buffer, touching only the modes alive at each sample.
// Plain C++17, no VTK.
#ifndef SonicVolume_ModalSynth_h
#define SonicVolume_ModalSynth_h

#include "RayMarch.h"
#include "Timbre.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sonicvolume
{

/// A mode: one modal area as sound.
struct Mode
{
  double distance = 0.0;  // D_i: distance from Point1 where the area starts (world units)
  double length = 0.0;    // the area's length along the ray (world units)
  int degree = 0;
  int key = 0;            // SilentKey for a silent area: it keeps its time slot, makes no sound
  double frequency = 0.0; // Hz
  double onset = 0.0;     // t_i in seconds from the start of the audio (the ray's entry point)
  double duration = 0.0;  // dur_i in seconds (time to the next mode's onset)
  double durationDistance = 0.0; // dur_i along the ray: D_k - D_i, D_k the next mode's start
                                 // (the exit for the last), world units: the paper's dur_i
  double distancePerSecond = 1.0; // v of the mode's ray (DistancePerSecond): d - D_i = v (t - t_i)
  double amplitude = 0.0; // A_i
};

/// How distance along the ray becomes time.
struct TimeMapping
{
  enum Mode
  {
    ScanSpeed = 0,    // seconds = distance / speed (world units per second)
    TotalDuration = 1 // the part of the ray inside the data lasts `totalDuration` seconds
  } mode = TotalDuration;
  double speed = 1.0;
  double totalDuration = 5.0;
};

/// v, the world units of ray per second of audio (d - D_i = v (t - t_i)) for a ray inside the
/// data over [entry, exit]: the scan speed, or (exit - entry) / totalDuration.
double DistancePerSecond(const TimeMapping& time, double entry, double exit);

/// Piecewise-linear opacity function of the scalar value, as ParaView's volume rendering
/// uses: (x, alpha) points, sorted by x, alpha in [0, 1] per `unitDistance` of ray.
struct OpacityFunction
{
  std::vector<double> x;
  std::vector<double> alpha;
  double unitDistance = 1.0;
  double Evaluate(double value) const; // clamped at the ends; 0 when empty
};

struct AmplitudeModel
{
  enum Mode
  {
    Absorption = 0,   // A_i = A_ini * exp(-m * D_i) (the paper), D_i from `origin`
    Compositing = 1   // front-to-back compositing of the opacity function (eq. 3)
  } mode = Absorption;
  /// Where the absorbed distance D_i is measured from.
  enum Origin : int
  {
    DataEntry = 0, // where the ray enters the data: the first mode always gets A_ini
    RayStart = 1   // the ray's start point (Point1), as the paper's D_i
  } origin = DataEntry;
  double initialAmplitude = 1.0; // A_ini
  double absorption = 0.0;       // m, per world unit
  OpacityFunction opacity;       // for Compositing
};

/// Modes from modal areas. `entry`/`exit` are the distances where the ray is inside the
/// data (the audio covers [entry, exit]). For Compositing, each area's opacity is the
/// function evaluated at the centre value of its degree's interval (mapping thresholds),
/// accumulated over the area's length: alpha_area = 1 - (1 - alpha)^(length / unitDistance);
/// A_i = A_ini * alpha_area * (1 - accumulated alpha before it).
/// Returns false with a message for invalid parameters (non-positive speed or duration...).
bool BuildModes(const std::vector<ModalArea>& areas, const ScaleMapping& mapping, double entry,
  double exit, const TimeMapping& time, const AmplitudeModel& amplitude, std::vector<Mode>& modes,
  std::string& error);

/// How much Absorption takes from the least absorbed sounding mode of `modes` (those
/// BuildModes made with `amplitude` and this `entry`; Silent modes do not count): its absorbed
/// distance D (from the data entry or Point1, as `amplitude.origin` says), the factor
/// exp(-m D) in dB (-20 log10(e) m D, finite however large m D is) and whether A_ini exp(-m D)
/// falls below the 1e-30 BuildModes flushes to exactly 0 (A_ini itself above it), so that
/// every mode is silent.
/// False when no mode sounds or the model is not Absorption.
struct AbsorptionLoss
{
  double distance = 0.0;
  double decibels = 0.0;
  bool flushed = false;
};
bool LeastAbsorption(const std::vector<Mode>& modes, double entry, const AmplitudeModel& amplitude,
  AbsorptionLoss& loss);

struct SynthParameters
{
  double sampleRate = 48000.0; // 44100 or 48000 (any positive rate is accepted)
  enum Envelope
  {
    ExponentialInTime = 0, // env_i = exp(-dur_i (t - t_i)), dur_i and t in seconds (this was
                           // called "Paper"; it equals the paper's only at 1 world unit/s)
    NonOverlapping = 1,    // env_i = exp(-k_i (t - t_i)), k_i set so env_i(t_i + dur_i) = decayLevel
    Paper = 2              // the paper's env_i = exp(dur_i (D_i - d)), dur_i = D_k - D_i and d
                           // in world units along the ray: d - D_i = v (t - t_i), so
                           // env_i = exp(-durationDistance * distancePerSecond * (t - t_i))
  } envelope = NonOverlapping;
  double decayLevel = 1e-3;   // level a NonOverlapping mode has reached at the next onset
  double attack = 0.005;      // raised-cosine attack ramp, seconds (shortened for short modes)
  double release = 0.005;     // raised-cosine release ramp at the end of a mode's life
  double tailLevel = 1e-4;    // a mode ends (after its release ramp) once env_i < tailLevel
  enum Normalization
  {
    Peak = 0,  // scale the whole buffer so that its peak is `peakLevel`
    Limit = 1  // leave levels alone unless the peak exceeds `peakLevel`, then scale down
  } normalization = Limit;
  double peakLevel = 0.891; // -1 dBFS
  std::int64_t maxSamples = 48000LL * 60 * 20; // memory bound: 20 minutes at 48 kHz
  /// The instrument: each mode sounds as the timbre's partials (Timbre.h). The default, Sine,
  /// is the single partial of the paper's model.
  Timbre timbre;
};

struct SynthReport
{
  std::int64_t samples = 0;
  double peakBeforeNormalization = 0.0;
  double gain = 1.0;          // the normalisation gain applied
  std::int64_t maxAliveModes = 0;
  bool aborted = false;
};

/// Modes that would sound (a key, a positive duration and amplitude), and how many of them are
/// at or above the Nyquist frequency sampleRate / 2, which Synthesize leaves out: they would
/// alias to a wrong pitch. The filters warn with NyquistMessage instead of silent audio.
/// With a timbre of several partials, the counts are of partials (`partials` true).
struct NyquistCount
{
  std::size_t sounding = 0;
  std::size_t above = 0;
  bool partials = false;
};
/// Adds the modes of one sound to `count`; with `timbre`, each sounding mode adds its partials
/// of nonzero amplitude, at frequency ratio * f.
void CountAboveNyquist(const std::vector<Mode>& modes, double sampleRate, NyquistCount& count,
  const Timbre& timbre = Timbre());
/// "A of S modes (or partials) are at or above the Nyquist frequency (X Hz at SampleRate R)
/// and are left out" (and "; the audio is silent" when A == S); empty when none is.
std::string NyquistMessage(const NyquistCount& count, double sampleRate);

/// Renders the modes to `samples` (mono, length ceil(total duration * sampleRate)).
/// Returns false with a message when the buffer would exceed maxSamples or parameters are
/// invalid. Every output sample is finite and |x| <= peakLevel.
bool Synthesize(const std::vector<Mode>& modes, double totalDuration, const SynthParameters& params,
  std::vector<float>& samples, SynthReport& report, std::string& error,
  const ProgressCallback& progress = nullptr);

} // namespace sonicvolume

#endif
