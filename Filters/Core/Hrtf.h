// SonicVolume core: head-related impulse responses (HRIRs) by direction, for the binaural
// renderer (Binaural.h). Plain C++17, no VTK.
//
// Directions are in the listener's frame with the SOFA convention: +x front, +y left, +z up
// (Binaural.h converts world positions). Two sources share one interface:
//  - a SOFA file read through libmysofa (measured HRTFs, e.g. MIT KEMAR, Debian's default):
//    file I/O, so it lives in the audio library (Filters/Audio/SofaHrtf.h);
//  - a synthetic spherical head generated here, with exact Woodworth delays and a known,
//    frequency-independent level difference: ground truth for tests.
#ifndef SonicVolume_Hrtf_h
#define SonicVolume_Hrtf_h

#include <memory>
#include <string>

namespace sonicvolume
{

/// Left/right impulse responses by direction at one sample rate. Implementations are safe to
/// call from several threads at once.
class HrtfSource
{
public:
  virtual ~HrtfSource() = default;
  /// Sample rate of the responses, Hz.
  virtual double SampleRate() const = 0;
  /// Taps of every response GetFilter writes; any interaural delay is inside the taps.
  virtual int FilterLength() const = 0;
  /// Distance of the measured (or modelled) source from the head centre, metres. libmysofa
  /// clamps the radius to the file's range, so distance attenuation is the renderer's job.
  virtual double MeasurementDistance() const = 0;
  /// Writes FilterLength() taps of the left and right responses for a source in direction
  /// `dir` (listener frame, +x front, +y left, +z up; any length; a zero or non-finite vector
  /// counts as straight ahead, +x).
  virtual void GetFilter(const double dir[3], float* left, float* right) const = 0;
  /// A line for messages, e.g. the file name and the filter length.
  virtual std::string Description() const = 0;
};

/// `in` as a unit vector; a zero or non-finite direction counts as straight ahead, +x
/// (libmysofa returns NaN for (0, 0, 0)). For every HrtfSource's GetFilter.
void SafeDirection(const double in[3], double out[3]);

/// Parameters of the synthetic spherical head.
struct SphericalHeadParameters
{
  double radius = 0.0875;      // head radius a, metres (Woodworth's classic value)
  double speedOfSound = 343.0; // c, m/s
  double shadow = 0.5;         // ear gain g = 1 + shadow * cos(gamma), gamma the angle between
                               // the source direction and the ear's axis (+y left, -y right)
  int halfWidth = 16;          // half length of the windowed-sinc fractional delay, samples
  double cutoff = 0.9;         // low-pass edge of the fractional delay, fraction of Nyquist
};

/// Woodworth's far-field delay of one ear relative to the head centre, seconds (negative:
/// earlier). gamma = angle between the direction and the ear axis; delay = -(a/c) cos(gamma)
/// for a visible ear (gamma <= 90 deg) and (a/c)(gamma - pi/2) around the head. In the
/// horizontal plane at lateral angle theta this gives ITD = (a/c)(theta + sin theta).
double WoodworthEarDelay(const double dir[3], bool leftEar, double radius, double speedOfSound);

/// The frequency-independent gain of one ear of the spherical head, 1 + shadow * cos(gamma).
double SphericalHeadEarGain(const double dir[3], bool leftEar, double shadow);

/// A spherical head: each ear's response is a Blackman-windowed sinc at the exact fractional
/// delay halfWidth + (a/c + Woodworth delay) * rate samples (so the earliest possible arrival
/// sits at tap halfWidth), scaled so its DC gain is exactly the ear gain. Returns null with a
/// message for invalid parameters.
std::shared_ptr<const HrtfSource> MakeSphericalHeadHrtf(
  double sampleRate, const SphericalHeadParameters& params, std::string& error);

} // namespace sonicvolume

#endif
