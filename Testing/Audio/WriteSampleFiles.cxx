// Writes known WAV and MIDI files with SonicVolume::Core so that check_exported_files.py can
// read them back with independent tools (sox, ffprobe, mido).
//
//   SonicVolumeWriteSampleFiles <output-directory>
//
// The content is fixed; check_exported_files.py holds the same table and must be kept in
// step with it:
//   WAV: a 440 Hz sine, sample n of channel c = float(amplitude_c * sin(2 pi 440 n / rate)).
//     sine_pcm16_mono.wav     PCM16,   44100 Hz, 1 channel,  11025 frames, amplitude 0.5
//     sine_pcm16_stereo.wav   PCM16,   48000 Hz, 2 channels, 24000 frames, amplitudes 0.5, 0.25
//     sine_float_mono.wav     Float32, 48000 Hz, 1 channel,  24000 frames, amplitude 0.75
//     sine_float_stereo.wav   Float32, 44100 Hz, 2 channels, 22050 frames, amplitudes 0.5, 0.25
//   MIDI: modes.mid, 480 ticks per quarter, 100 bpm, channel 2, program 40, min velocity 10,
//     the modes listed in MidiModes() below.
#include "AudioFormats.h"
#include "ScaleMapping.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{

struct WavSpec
{
  const char* name;
  WavEncoding encoding;
  int rate;
  int frames;
  std::vector<double> amplitudes; // one per channel
};

// One 440 Hz sine per amplitude (the header's formula), `frames` samples at `rate`.
std::vector<std::vector<float>> SineChannels(
  const std::vector<double>& amplitudes, int frames, int rate)
{
  const double pi = 3.14159265358979323846;
  std::vector<std::vector<float>> channels;
  for (double amplitude : amplitudes)
  {
    std::vector<float> samples(static_cast<std::size_t>(frames));
    for (int n = 0; n < frames; ++n)
    {
      samples[n] = static_cast<float>(amplitude * std::sin(2.0 * pi * 440.0 * n / rate));
    }
    channels.push_back(std::move(samples));
  }
  return channels;
}

std::vector<Mode> MidiModes()
{
  const auto mode = [](double onset, double duration, int key, double amplitude) {
    Mode m;
    m.onset = onset;
    m.duration = duration;
    m.key = key;
    m.amplitude = amplitude;
    return m;
  };
  return {
    mode(0.00, 0.50, 60, 1.00),
    mode(0.50, 0.25, SilentKey, 0.90), // silent: no events
    mode(0.75, 0.50, 64, 0.50),
    mode(1.25, 0.00, 67, 0.25),        // zero duration: one tick
    mode(1.30, 1.00, 72, 0.80),        // cut at 1.8 s by the next 72
    mode(1.80, 0.70, 72, 0.60),
    mode(2.50, 0.30, 60, 0.05),        // velocity round(6.35) = 6, raised to the minimum 10
  };
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: %s <output-directory>\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const std::vector<WavSpec> specs = {
    { "sine_pcm16_mono.wav", WavEncoding::PCM16, 44100, 11025, { 0.5 } },
    { "sine_pcm16_stereo.wav", WavEncoding::PCM16, 48000, 24000, { 0.5, 0.25 } },
    { "sine_float_mono.wav", WavEncoding::Float32, 48000, 24000, { 0.75 } },
    { "sine_float_stereo.wav", WavEncoding::Float32, 44100, 22050, { 0.5, 0.25 } },
  };
  std::string error;
  for (const WavSpec& spec : specs)
  {
    const std::vector<std::vector<float>> channels =
      SineChannels(spec.amplitudes, spec.frames, spec.rate);
    const std::string path = dir + "/" + spec.name;
    if (!WriteWav(path, channels, spec.rate, spec.encoding, error))
    {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    std::printf("wrote %s\n", path.c_str());
  }

  // Issue 13: the libsndfile formats. A 4- and a 6-channel WAV (extensible header, mask 0),
  // FLAC (lossless 16-bit) and Ogg Vorbis (lossy) stereo; the same 440 Hz sine per channel.
  struct FormatSpec
  {
    const char* name;
    AudioContainer container;
    WavEncoding encoding;
    int rate;
    int frames;
    std::vector<double> amplitudes;
  };
  const std::vector<FormatSpec> formats = {
    { "sine_pcm16_4ch.wav", AudioContainer::Wav, WavEncoding::PCM16, 48000, 4800,
      { 0.5, 0.4, 0.3, 0.2 } },
    { "sine_float_6ch.wav", AudioContainer::Wav, WavEncoding::Float32, 44100, 4410,
      { 0.6, 0.5, 0.4, 0.3, 0.2, 0.1 } },
    { "sine_stereo.flac", AudioContainer::Flac, WavEncoding::PCM16, 48000, 24000, { 0.5, 0.25 } },
    { "sine_stereo.ogg", AudioContainer::OggVorbis, WavEncoding::Float32, 44100, 44100,
      { 0.5, 0.25 } },
  };
  for (const FormatSpec& spec : formats)
  {
    const std::vector<std::vector<float>> channels =
      SineChannels(spec.amplitudes, spec.frames, spec.rate);
    AudioFileSettings settings;
    settings.container = spec.container;
    settings.encoding = spec.encoding;
    const std::string path = dir + "/" + spec.name;
    if (!WriteAudioFile(path, channels, spec.rate, settings, error))
    {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    std::printf("wrote %s\n", path.c_str());
  }
  // Issue 27: empty audio (0 frames), mono, in every container: valid files, not 0 bytes.
  const std::vector<FormatSpec> empty = {
    { "empty.wav", AudioContainer::Wav, WavEncoding::PCM16, 48000, 0, { 0.0 } },
    { "empty.flac", AudioContainer::Flac, WavEncoding::PCM16, 48000, 0, { 0.0 } },
    { "empty.ogg", AudioContainer::OggVorbis, WavEncoding::Float32, 48000, 0, { 0.0 } },
  };
  for (const FormatSpec& spec : empty)
  {
    AudioFileSettings settings;
    settings.container = spec.container;
    settings.encoding = spec.encoding;
    const std::string path = dir + "/" + spec.name;
    if (!WriteAudioFile(path, { {} }, spec.rate, settings, error))
    {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    std::printf("wrote %s\n", path.c_str());
  }

  MidiFileParameters params;
  params.ticksPerQuarter = 480;
  params.tempoBpm = 100.0;
  params.channel = 2;
  params.program = 40;
  params.minVelocity = 10.0;
  const std::string midi = dir + "/modes.mid";
  if (!WriteMidiFile(midi, MidiModes(), params, error))
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s\n", midi.c_str());

  // Format 1, one track per ray: ray 0 the modes above, ray 1 them a fifth up at half the
  // amplitude, ray 2 silent (an empty track).
  std::vector<Mode> fifth = MidiModes();
  for (Mode& m : fifth)
  {
    m.key = m.key == SilentKey ? m.key : m.key + 7;
    m.amplitude *= 0.5;
  }
  const std::string rays = dir + "/rays.mid";
  if (!WriteMidiFileTracks(rays, { MidiModes(), fifth, {} }, params, error))
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s\n", rays.c_str());
  return 0;
}
