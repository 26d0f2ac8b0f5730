// SonicVolume playback: plays a stereo (or mono) float buffer through OpenAL Soft.
// Plain C++17, no VTK; its own small library (SonicVolume::Playback) so that only what plays
// sound links OpenAL.
//
// The buffer plays untouched: a source-relative source at the origin with rolloff 0 and
// AL_DIRECT_CHANNELS_SOFT, fed AL_FORMAT_STEREO_FLOAT32 (a mono buffer is sent to both
// channels at its own level), so an alsoft.conf with hrtf=true does not re-spatialise an
// already binaural signal. It is streamed: 4 queued chunks of 2048 frames, refilled on
// AL_BUFFERS_PROCESSED by a worker thread every 5 ms, so no call blocks for long.
// Play/Pause/Stop/Seek/loop/gain, and the playing position (for a cursor on the ray).
//
// Devices: the default output, a named one, or the ALC_SOFT_loopback device, which renders
// into memory on demand (RenderLoopback) instead of to a sound card: the test path. With no
// sound card (a server, a container) alcOpenDevice fails: Open returns false with a message
// saying so, and nothing else changes (export to WAV instead).
#ifndef SonicVolume_AudioPlayer_h
#define SonicVolume_AudioPlayer_h

#include <memory>
#include <string>
#include <vector>

namespace sonicvolume
{

struct PlaybackDevice
{
  enum Kind
  {
    Default = 0,  // the system's default output
    Named = 1,    // `name`, as alcGetString(ALC_ALL_DEVICES_SPECIFIER) lists it
    Loopback = 2  // ALC_SOFT_loopback: stereo float32 at `loopbackRate`, rendered on demand
  } kind = Default;
  std::string name;
  int loopbackRate = 48000;
};

class AudioPlayer
{
public:
  enum State
  {
    Stopped = 0,
    Playing = 1,
    Paused = 2
  };

  AudioPlayer();
  ~AudioPlayer(); // stops and closes the device
  AudioPlayer(const AudioPlayer&) = delete;
  AudioPlayer& operator=(const AudioPlayer&) = delete;

  /// Opens the device (closing any open one). False with a clear message when OpenAL has no
  /// usable device or lacks AL_EXT_FLOAT32 / AL_SOFT_direct_channels.
  bool Open(const PlaybackDevice& device, std::string& error);
  void Close();
  bool IsOpen() const;
  /// The opened device's name as OpenAL reports it ("" when closed).
  std::string DeviceName() const;

  /// Copies the audio (stops playback, position 0). `right` empty: mono, sent to both
  /// channels. False for unequal lengths, a rate outside [8000, 384000] Hz, or no device.
  bool SetAudio(const std::vector<float>& left, const std::vector<float>& right,
    double sampleRate, std::string& error);
  double Duration() const; // seconds
  double SampleRate() const;

  /// Plays from the current position (from the start after the end was reached).
  bool Play(std::string& error);
  void Pause();
  void Stop(); // and rewind to 0
  State GetState() const;
  bool IsPlaying() const { return this->GetState() == Playing; }

  /// Moves the playing position (clamped to [0, duration]); keeps the state.
  void Seek(double seconds);
  /// The position being heard now, seconds from the start of the buffer.
  double Position() const;

  void SetLoop(bool loop);
  bool GetLoop() const;
  /// Linear gain (>= 0), applied by OpenAL (smoothly, without clicks).
  void SetGain(double gain);
  double GetGain() const;

  /// Loopback devices only: renders `frames` stereo frames (interleaved float) into `out`,
  /// refilling the stream as it goes. False with a message on any other device.
  bool RenderLoopback(float* out, int frames, std::string& error);

  /// The chunk size of the stream, frames (a test hook).
  static int ChunkFrames();

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};

} // namespace sonicvolume

#endif
