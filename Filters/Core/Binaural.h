// SonicVolume core: spatialisation of the ray's sound (paper section 3.3, second part).
// Plain C++17, no VTK.
//
// The source sits at the scan position on the ray as time advances (a Trajectory); the
// listener has a position, a forward and an up direction. Each block of samples the source
// position is converted to the listener's frame in SOFA coordinates (+x front, +y left, +z up)
// and rendered:
//  - StereoPan: constant-power panning by the lateral angle;
//  - Hrtf: binaural convolution with head-related impulse responses (Hrtf.h), by FFT
//    (FFTW3, overlap-save). The filter is updated once per block and the switch is hidden by
//    crossfading, over `crossfade` samples, the block filtered by the old filter into the
//    block filtered by the new one (as OpenAL Soft does over 128 samples; both run over the
//    whole input history, so a static source gives exactly plain convolution).
// Distance: libmysofa clamps the radius to the file's range, so the gain
//   g = referenceDistance / max(r, minimumDistance)
// is applied here (1/r, gain 1 at referenceDistance, world units), folded into the filter (and
// so crossfaded too).
#ifndef SonicVolume_Binaural_h
#define SonicVolume_Binaural_h

#include "Hrtf.h"
#include "ModalSynth.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sonicvolume
{

/// Where the listener is and where it looks, in world coordinates.
struct Listener
{
  double position[3] = { 0.0, 0.0, 0.0 };
  double forward[3] = { 1.0, 0.0, 0.0 };
  double up[3] = { 0.0, 0.0, 1.0 };
};

/// The listener's orthonormal frame: front = forward, up = the part of `up` orthogonal to it,
/// left = up x front (right-handed: +x front, +y left, +z up, as SOFA).
class ListenerFrame
{
public:
  /// False with a message when forward is zero or not finite, or up is parallel to it.
  bool Set(const Listener& listener, std::string& error);
  /// A world point as a vector from the listener in SOFA coordinates.
  void ToSofa(const double world[3], double sofa[3]) const;

private:
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Front[3] = { 1.0, 0.0, 0.0 };
  double Left[3] = { 0.0, 1.0, 0.0 };
  double Up[3] = { 0.0, 0.0, 1.0 };
};

/// Source positions over time: linear between keys (times ascending), held before the first
/// key and after the last. Empty: the origin.
struct Trajectory
{
  std::vector<double> times;
  std::vector<std::array<double, 3>> points;
  void At(double t, double p[3]) const;
};

enum class SpatialMode
{
  Mono = 0,      // no spatialisation (both channels are the mono signal)
  StereoPan = 1, // constant-power pan by the lateral angle, distance gain
  Hrtf = 2       // binaural convolution, distance gain
};

struct SpatialParameters
{
  SpatialMode mode = SpatialMode::Hrtf;
  double sampleRate = 48000.0;
  int blockSize = 256;     // samples between filter (and gain) updates (5.3 ms at 48 kHz)
  int crossfade = 256;     // samples of linear crossfade at each update (at most blockSize).
                           // The whole block (the default) makes the filter a piecewise-linear
                           // interpolation in time: a moving 1 kHz tone then has ~4000x less
                           // energy above 6 kHz than with OpenAL Soft's 128 samples in a
                           // 256-sample block (Testing/Core/TestBinaural.cxx), at no extra
                           // cost. 0 switches hard, which clicks: a negative control for tests.
  double referenceDistance = 0.0; // distance of gain 1 (world units); <= 0: no distance gain
  double minimumDistance = 0.0;   // closer counts as this (finite gain); <= 0: 1e-2 x reference
  std::shared_ptr<const HrtfSource> hrtf; // required for Hrtf; its rate must be sampleRate
};

struct SpatialReport
{
  std::int64_t blocks = 0;
  std::int64_t filterUpdates = 0; // blocks whose filter (direction or gain) changed
  double minDistance = 0.0;       // source-listener distance range over the blocks
  double maxDistance = 0.0;
  bool aborted = false;
};

/// Block-based binaural convolution: overlap-save FFT convolution (FFTW3, double precision)
/// of size N = next power of two >= blockSize + filterLength - 1, one filter per block,
/// crossfaded from the previous block's filter over the first `crossfade` output samples.
class BinauralRenderer
{
public:
  BinauralRenderer();
  ~BinauralRenderer();
  BinauralRenderer(const BinauralRenderer&) = delete;
  BinauralRenderer& operator=(const BinauralRenderer&) = delete;

  /// False with a message for a null source or block/crossfade sizes out of range.
  bool Configure(std::shared_ptr<const HrtfSource> hrtf, int blockSize, int crossfade,
    std::string& error);
  int BlockSize() const;
  int FftSize() const;
  /// Forgets the input history and the current filter.
  void Reset();
  /// Renders exactly BlockSize() input samples with the filter for `direction` (listener
  /// frame, SOFA coordinates) scaled by `gain`. Returns true when the filter changed.
  bool Process(const float* in, const double direction[3], double gain, float* left, float* right);

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};

/// Constant-power pan gains for a direction in the listener frame: with s = y/|dir| (the sine
/// of the lateral angle, +1 fully left), left = cos(pi/4 (1 - s)), right = sin(pi/4 (1 - s)),
/// so left^2 + right^2 = 1 and straight ahead (or a zero vector) gives 1/sqrt(2) each.
void ConstantPowerPan(const double direction[3], double& left, double& right);

/// Spatialises `mono` moving along `trajectory` (world positions by time in seconds from
/// sample 0) for `listener`. Outputs have the input's length (the response tail past the end
/// is cut, as the mono buffer already ends with its release). Returns false with a message
/// for invalid parameters, a missing or mismatched HRTF, or on abort (report.aborted).
bool Spatialize(const std::vector<float>& mono, const Trajectory& trajectory,
  const Listener& listener, const SpatialParameters& params, std::vector<float>& left,
  std::vector<float>& right, SpatialReport& report, std::string& error,
  const ProgressCallback& progress = nullptr);

/// Scales the channels together as Synthesize does: Peak to `peakLevel`, or Limit (down only,
/// if the joint peak exceeds it). Non-finite samples become 0. Returns the gain applied.
double NormalizeChannels(const std::vector<std::vector<float>*>& channels,
  SynthParameters::Normalization normalization, double peakLevel);

} // namespace sonicvolume

#endif
