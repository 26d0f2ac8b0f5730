// SonicVolume core: timbres, the instruments a mode can sound as (issue 16).
//
// A timbre is a list of partials. A mode of frequency f, amplitude A and envelope rate k
// (ModalSynth.h) sounds as
//
//   sum_p  A * g * a_p * sin(2 pi r_p f (t - t_i)) * exp(-(k + c_p)(t - t_i)),
//
// r_p the partial's frequency ratio, a_p its relative amplitude, c_p its extra decay rate
// (1/s) and g = 1 / sum_p |a_p|, so that no timbre peaks above A (the sine's peak). Sine
// (the paper's, the default) is the single partial {1, 1, 0}: exactly the old synthesis.
// Plain C++17, no VTK.
#ifndef SonicVolume_Timbre_h
#define SonicVolume_Timbre_h

#include <string>
#include <vector>

namespace sonicvolume
{

struct Partial
{
  double ratio = 1.0;     // frequency / the mode's frequency
  double amplitude = 1.0; // relative amplitude a_p
  double decay = 0.0;     // extra envelope decay rate c_p, 1/s, added to the mode's k
};

struct Timbre
{
  /// The named presets (the filters' Timbre property uses these values).
  enum Preset : int
  {
    Sine = 0,     // one partial: the paper's decaying sine
    Harmonic = 1, // organ-like: integer ratios, amplitude 1/n, higher partials decay faster
    Bar = 2,      // free-free Euler-Bernoulli bar (untuned, as a glockenspiel bar)
    Bell = 3      // a tuned church bell: hum, prime, tierce, quint, nominal...
  };
  std::string name = "Sine";
  std::vector<Partial> partials{ Partial{} };
  /// General MIDI program for the MIDI export, 0-based as in the file (0-127); the 1-based
  /// number of GM's list is gmProgram + 1.
  int gmProgram = 0;
};

constexpr int NumberOfTimbrePresets = 4;
/// At most this many partials per timbre (each costs as much as a sine per sample).
constexpr std::size_t MaxPartials = 64;

/// A preset. Out-of-range values give Sine.
Timbre MakeTimbre(int preset);

/// The partial ratios of a free-free Euler-Bernoulli bar: (x_n / x_1)^2, x_n the n-th positive
/// root of cos x cosh x = 1 (x_n ~ (2n + 1) pi / 2): 1, 2.7565, 5.4039, 8.9330, 13.3443...
/// (Fletcher & Rossing, The Physics of Musical Instruments, 2nd ed., section 2.15,
/// and chapter 19, "Percussion instruments with bars").
std::vector<double> FreeFreeBarRatios(int count);

/// g = 1 / sum |a_p|; 0 for a timbre without sound.
double TimbreGain(const Timbre& timbre);

/// False with a message unless the timbre has 1..MaxPartials partials, each with a finite
/// ratio > 0, a finite amplitude and a finite decay >= 0, not all amplitudes 0, and a GM
/// program in 0-127.
bool CheckTimbre(const Timbre& timbre, std::string& error);

} // namespace sonicvolume

#endif
