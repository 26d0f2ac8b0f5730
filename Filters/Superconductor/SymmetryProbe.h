// SonicVolume superconductor: comparing two scan rays that should see equal fields (paper section 4.2:
// "we shoot two rays to the field areas that are supposed to be equal; the small differences
// in the field symmetry will sound like a non-perfect unison").
//
//  - IntegrateAlongRay: exact integrals of the trilinear interpolant of a regular grid between
//    given distances along a ray. Between two crossings of grid planes the interpolant is a
//    cubic in the ray parameter, so a 2-point Gauss-Legendre rule per piece is exact.
//  - CompareModes: pairs the modes of ray A and ray B (by index when both rays give the same
//    key sequence, else by key and nearest onset) and reports, per pair, the onset shift, the
//    frequency difference in cents 1200 log2(f_B / f_A) and the beat frequency |f_A - f_B|.
//  - CommonTimingModes: ray B's modes on ray A's modal areas (A's onsets and durations, B's
//    mean value over each of A's intervals), so that both sound in unison except for the
//    field difference: a tiny difference gives a tiny detuning and a slow beat.
// Plain C++17, no VTK.
#ifndef SonicVolume_SymmetryProbe_h
#define SonicVolume_SymmetryProbe_h

#include "ModalSynth.h"
#include "RayMarch.h"
#include "ScaleMapping.h"

#include <string>
#include <vector>

namespace sonicvolume
{

/// integrals[k] = integral of the field over distances [breaks[k], breaks[k+1]] from p1 along
/// p1 -> p2 (world units), counting only the part inside the grid; covered[k] is the length of
/// that part. breaks must ascend. With `effective`, each value is first replaced by
/// effective->EffectiveValue (the OutsideRange policy's value outside the range); non-finite
/// values are left out of both sums. False with a message for bad input (no value function,
/// unsorted or non-finite breaks, a zero-length ray).
bool IntegrateAlongRay(const RegularGrid& grid, const double p1[3], const double p2[3],
  const std::vector<double>& breaks, std::vector<double>& integrals, std::vector<double>& covered,
  std::string& error, const ScaleMapping* effective = nullptr);

/// The mean value of each modal area of a ray, from IntegrateAlongRay over the areas' own
/// intervals (NaN where nothing of an area lies inside the grid).
std::vector<double> AreaMeans(const RegularGrid& grid, const double p1[3], const double p2[3],
  const std::vector<ModalArea>& areas, const ScaleMapping& mapping, std::string& error);

/// Modes for ray B on ray A's areas: A's modes with B's key and frequency from B's mean over
/// each of A's intervals (mapping.Map of that mean: continuous or quantised as configured).
std::vector<Mode> CommonTimingModes(const std::vector<Mode>& modesA, const std::vector<double>& meansB,
  const ScaleMapping& mapping);

struct ModePairing
{
  int a = -1; // index into A's modes, or -1
  int b = -1; // index into B's modes, or -1
  double onsetShift = 0.0; // onset_B - onset_A, seconds
  double cents = 0.0;      // 1200 log2(f_B / f_A); 0 when either is silent
  double beat = 0.0;       // |f_A - f_B| in Hz
  bool bothSounding = false;
};

struct ProbeSummary
{
  double maxAbsCents = 0.0;
  double rmsCents = 0.0;
  double maxBeat = 0.0;
  double maxAbsOnsetShift = 0.0;
  bool sameKeys = false; // the two rays give the same key sequence
  int paired = 0;
  int unpairedA = 0;
  int unpairedB = 0;
  std::string text; // "symmetric within X cents ..."
};

/// Pairs the modes (see the file comment) and summarises. Silent modes pair but do not count
/// in the cents and beats. With `byIndex` mode k of A pairs with mode k of B whatever their
/// keys (common timing: the same intervals).
std::vector<ModePairing> CompareModes(const std::vector<Mode>& a, const std::vector<Mode>& b,
  ProbeSummary& summary, bool byIndex = false);

/// From how many cents apart two sounding notes are no mistuned unison: half a semitone (a
/// quarter tone), where the nearest note of the equal-tempered scale changes.
constexpr double AsymmetricCents = 50.0;

/// The summary sentence, e.g. "symmetric within 0.42 cents (rms 0.2 cents, beats up to
/// 0.11 Hz, onsets within 0.3 ms, same 9 notes)"; from AsymmetricCents on "not symmetric: the
/// rays differ by up to 1196.0 cents (12.0 semitones; ...)".
std::string SummaryText(const ProbeSummary& summary);

} // namespace sonicvolume

#endif
