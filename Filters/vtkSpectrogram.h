/**
 * @class   vtkSpectrogram
 * @brief   The short-time Fourier spectrum of an audio table, as an image to look at.
 *
 * Input: an audio table (field data SampleRate; every float or double column except Time is a
 * channel), e.g. Ray Sonification's Audio output. Output 0: vtkImageData, x = time (s, frame
 * centres every Hop / SampleRate from the table's first Time), y = frequency in kHz (bins of
 * SampleRate / WindowLength up to MaximumFrequency), one float point array per channel named
 * after its column: the magnitude in dB relative to a full-scale sine (a sine of amplitude A on
 * a bin reads 20 log10 A), clamped at FloorDecibels. Output 1: polydata, one horizontal line
 * per note across the time span (cell data MIDIKey, Frequency in Hz) at the mapping's keys
 * (field data MIDI_Keys and MIDI_A4Frequency of the input) or, without them or with NoteLines
 * = ALL_KEYS, at every equal-tempered key in the band. The STFT is the core's
 * (Filters/Core/Spectrogram.h, FFTW).
 */
#ifndef vtkSpectrogram_h
#define vtkSpectrogram_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

class SONICVOLUMEFILTERS_EXPORT vtkSpectrogram : public vtkAlgorithm
{
public:
  static vtkSpectrogram* New();
  vtkTypeMacro(vtkSpectrogram, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Windows
  {
    HANN = 0,
    HAMMING = 1,
    BLACKMAN = 2,
    RECTANGULAR = 3
  };
  enum NoteLineModes
  {
    NO_LINES = 0,
    MAPPING_KEYS = 1,
    ALL_KEYS = 2
  };

  /// Samples per frame (default 2048).
  vtkSetClampMacro(WindowLength, int, 2, 1 << 20);
  vtkGetMacro(WindowLength, int);
  /// Samples between frame centres (default 512).
  vtkSetClampMacro(Hop, int, 1, 1 << 30);
  vtkGetMacro(Hop, int);
  /// HANN (default), HAMMING, BLACKMAN or RECTANGULAR.
  vtkSetClampMacro(Window, int, HANN, RECTANGULAR);
  vtkGetMacro(Window, int);
  /// Highest frequency shown, Hz (default 4000; 0: up to the Nyquist frequency).
  vtkSetClampMacro(MaximumFrequency, double, 0.0, 1e9);
  vtkGetMacro(MaximumFrequency, double);
  /// Lowest level written, dB (default -100).
  vtkSetMacro(FloorDecibels, double);
  vtkGetMacro(FloorDecibels, double);
  /// NO_LINES, MAPPING_KEYS (default) or ALL_KEYS.
  vtkSetClampMacro(NoteLines, int, NO_LINES, ALL_KEYS);
  vtkGetMacro(NoteLines, int);

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs) override;

protected:
  vtkSpectrogram();
  ~vtkSpectrogram() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformationVector** inputs, vtkInformationVector* outputs);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

private:
  vtkSpectrogram(const vtkSpectrogram&) = delete;
  void operator=(const vtkSpectrogram&) = delete;

  int WindowLength = 2048;
  int Hop = 512;
  int Window = HANN;
  double MaximumFrequency = 4000.0;
  double FloorDecibels = -100.0;
  int NoteLines = MAPPING_KEYS;
};

#endif
