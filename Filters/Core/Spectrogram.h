// SonicVolume core: the short-time Fourier transform of a sampled signal, so a user can look at
// the sound (issue 13). Plain C++17 with FFTW3 (as the binaural renderer); no VTK.
//
// Frames are centred: frame t covers samples [t*hop - N/2, t*hop + N/2) of the signal (zero
// outside it), so frame t belongs to time t*hop/rate, and frames run while t*hop < count.
// Bin k is frequency k*rate/N, k = 0..N/2. power[t*bins + k] = |X_t(k)|^2 of the windowed
// frame's DFT (one-sided, not scaled).
// Decibels: 20 log10(|X| / (sum(w)/2)), so a sine of amplitude A centred on a bin reads
// 20 log10(A) (0 dB for full scale), clamped below at floorDb.
#ifndef SonicVolume_Spectrogram_h
#define SonicVolume_Spectrogram_h

#include <cstddef>
#include <string>
#include <vector>

namespace sonicvolume
{

enum class SpectrogramWindow
{
  Hann = 0,     // periodic: w(n) = 0.5 - 0.5 cos(2 pi n / N); its square sums to 3N/8 per N/4 hop
  Hamming = 1,  // periodic: 0.54 - 0.46 cos(2 pi n / N)
  Blackman = 2, // periodic: 0.42 - 0.5 cos(2 pi n / N) + 0.08 cos(4 pi n / N)
  Rectangular = 3
};

struct SpectrogramSettings
{
  int windowLength = 2048; // N, samples, 2 to 2^20
  int hop = 512;           // samples between frames, >= 1
  SpectrogramWindow window = SpectrogramWindow::Hann;
};

struct SpectrogramResult
{
  int frames = 0;
  int bins = 0;            // N/2 + 1
  double binHz = 0.0;      // rate / N
  double hopSeconds = 0.0; // hop / rate
  double windowSum = 0.0;  // sum(w), for the dB reference
  double windowSquareSum = 0.0;
  std::vector<double> power; // frames * bins, frame-major
};

/// The window's N values.
std::vector<double> SpectrogramWindowValues(SpectrogramWindow window, int length);

/// The STFT of `count` samples at `sampleRate`. False with a message for a bad window length or
/// hop, a non-positive rate, no samples, or non-finite samples.
bool ComputeSpectrogram(const float* samples, std::size_t count, double sampleRate,
  const SpectrogramSettings& settings, SpectrogramResult& result, std::string& error);

/// power -> dB relative to a full-scale sine (see the file comment), floor at floorDb.
std::vector<float> SpectrogramDecibels(const SpectrogramResult& result, double floorDb);

/// Hz of MIDI key `key` in equal temperament with A4 at `a4Hz`.
double EqualTemperedHz(int key, double a4Hz);

} // namespace sonicvolume

#endif
