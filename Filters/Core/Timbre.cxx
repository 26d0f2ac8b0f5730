// SonicVolume core: the timbre presets (Timbre.h).
//
// The frequency ratios follow published modal models; the amplitudes and extra decays are
// chosen by ear to make each preset recognisable (they are not measurements):
//  - Harmonic: 6 harmonics, a_n = 1/n (a sawtooth's spectrum, an open flue pipe's rough
//    shape), c_n = 0.8 (n - 1) /s so the tone darkens as it rings. GM 19 (Church Organ, 20th
//    of GM's 1-based list).
//  - Bar: the first 5 modes of a free-free bar (FreeFreeBarRatios), a struck bar's falling
//    amplitudes, higher modes damped faster (c = 1.2 (r - 1) /s; Fletcher & Rossing ch. 19
//    note that bar partials decay faster with frequency). An untuned rectangular bar is a
//    glockenspiel's: GM 9 (Glockenspiel, 10th).
//  - Bell: the partials of a tuned church bell relative to the prime (strike) note: hum 0.5,
//    prime 1, tierce 1.2 (minor third), quint 1.5, nominal 2, deciem 2.5, duodeciem 3
//    (Rossing & Perrin, "Vibrations of bells", Applied Acoustics 20 (1987) 41-70; Fletcher &
//    Rossing ch. 21), the hum ringing longest. GM 14 (Tubular Bells, 15th).
//  - Sine: GM 0 (Acoustic Grand Piano, 1st): GM has no sine voice, and program 0 is what the
//    MIDI export always wrote.
#include "Timbre.h"

#include <cmath>

namespace sonicvolume
{

std::vector<double> FreeFreeBarRatios(int count)
{
  constexpr double Pi = 3.14159265358979323846;
  std::vector<double> roots;
  for (int n = 1; n <= count; ++n)
  {
    // Newton on g(x) = cos x - 1 / cosh x (cos x cosh x = 1 scaled so that g stays O(1)),
    // from (2n + 1) pi / 2, which is within 0.02 of the root and converges in a few steps.
    double x = (2 * n + 1) * Pi / 2.0;
    for (int it = 0; it < 50; ++it)
    {
      const double ch = std::cosh(x);
      const double g = std::cos(x) - 1.0 / ch;
      const double dg = -std::sin(x) + std::sinh(x) / (ch * ch);
      const double step = g / dg;
      x -= step;
      if (std::fabs(step) < 1e-15 * x)
      {
        break;
      }
    }
    roots.push_back(x);
  }
  std::vector<double> ratios;
  for (double x : roots)
  {
    ratios.push_back((x / roots[0]) * (x / roots[0]));
  }
  return ratios;
}

Timbre MakeTimbre(int preset)
{
  Timbre t;
  switch (preset)
  {
    case Timbre::Harmonic:
      t.name = "Harmonic";
      t.partials.clear();
      for (int n = 1; n <= 6; ++n)
      {
        t.partials.push_back(Partial{ double(n), 1.0 / n, 0.8 * (n - 1) });
      }
      t.gmProgram = 19;
      break;
    case Timbre::Bar:
    {
      t.name = "Bar";
      t.partials.clear();
      const double amplitudes[5] = { 1.0, 0.55, 0.3, 0.16, 0.09 };
      const std::vector<double> ratios = FreeFreeBarRatios(5);
      for (int n = 0; n < 5; ++n)
      {
        t.partials.push_back(Partial{ ratios[n], amplitudes[n], 1.2 * (ratios[n] - 1.0) });
      }
      t.gmProgram = 9;
      break;
    }
    case Timbre::Bell:
      t.name = "Bell";
      t.partials = { { 0.5, 0.5, 0.0 }, { 1.0, 0.6, 0.6 }, { 1.2, 0.8, 0.9 }, { 1.5, 0.3, 1.2 },
        { 2.0, 1.0, 1.5 }, { 2.5, 0.4, 2.5 }, { 3.0, 0.25, 3.5 } };
      t.gmProgram = 14;
      break;
    default:
      break; // Sine: the default-constructed timbre
  }
  return t;
}

double TimbreGain(const Timbre& timbre)
{
  double sum = 0.0;
  for (const Partial& p : timbre.partials)
  {
    sum += std::fabs(p.amplitude);
  }
  return sum > 0.0 ? 1.0 / sum : 0.0;
}

bool CheckTimbre(const Timbre& timbre, std::string& error)
{
  const std::string who = "timbre '" + timbre.name + "': ";
  if (timbre.partials.empty() || timbre.partials.size() > MaxPartials)
  {
    error = who + "needs 1 to " + std::to_string(MaxPartials) + " partials (has " +
      std::to_string(timbre.partials.size()) + ")";
    return false;
  }
  for (std::size_t i = 0; i < timbre.partials.size(); ++i)
  {
    const Partial& p = timbre.partials[i];
    if (!(std::isfinite(p.ratio) && p.ratio > 0.0) || !std::isfinite(p.amplitude) ||
      !(std::isfinite(p.decay) && p.decay >= 0.0))
    {
      error = who + "partial " + std::to_string(i) +
        " needs a finite ratio > 0, a finite amplitude and a finite decay >= 0";
      return false;
    }
  }
  if (!(TimbreGain(timbre) > 0.0) || !std::isfinite(TimbreGain(timbre)))
  {
    error = who + "every partial has amplitude 0";
    return false;
  }
  if (timbre.gmProgram < 0 || timbre.gmProgram > 127)
  {
    error = who + "GM program " + std::to_string(timbre.gmProgram) + " outside 0-127";
    return false;
  }
  return true;
}

} // namespace sonicvolume
