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
// Streaming mode (StartStream, SubmitRender): a second source on the same device for sound
// that follows the user (a preview of the ray being dragged, the note under the pointer, one
// mode of a ray): short buffers (StreamSettings: 256 frames, 5.3 ms at 48 kHz), at most a few
// of them queued (the bound on queued audio, so a new render is heard within it), refilled
// every 2 ms; successive renders are joined by StreamMixer's crossfades, and a render that
// could not start yet is replaced by a newer one, never queued behind it. While the stream
// runs and nothing is submitted it plays silence, so its clock keeps running.
//
// Devices: the default output, a named one, or the ALC_SOFT_loopback device, which renders
// into memory on demand (RenderLoopback) instead of to a sound card: the test path. With no
// sound card (a server, a container) alcOpenDevice fails: Open returns false with a message
// saying so, and nothing else changes (export to WAV instead). The clocked loopback device is
// the loopback device rendered in real time by a thread of the player into a capture buffer:
// a sound card without one, whose sample clock measures latency (benchmarks, GUI tests).
#ifndef SonicVolume_AudioPlayer_h
#define SonicVolume_AudioPlayer_h

#include "StreamMixer.h"

#include <cstdint>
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
    Loopback = 2, // ALC_SOFT_loopback: stereo float32 at `loopbackRate`, rendered on demand
    ClockedLoopback = 3 // the loopback device rendered in real time by the player, captured
  } kind = Default;
  std::string name;
  int loopbackRate = 48000;
  double captureSeconds = 120.0; // ClockedLoopback: the capture keeps the first N seconds
};

/// The stream's buffering. Latency from a render to its first sample is at most about
/// queuedPeriods * periodFrames frames (plus the device's own buffer on a sound card).
struct StreamSettings
{
  int periodFrames = 256;     // frames per OpenAL buffer, 64..8192
  int queuedPeriods = 3;      // buffers queued at most, 2..16: the bound on queued audio
  int crossfadeFrames = 480;  // between successive renders (10 ms at 48 kHz), >= 0
};

/// The stream's counters.
struct StreamStatus
{
  bool streaming = false;
  std::uint64_t submitted = 0, started = 0, dropped = 0, underruns = 0;
  std::int64_t mixedFrames = 0;  // the mixer's clock
  std::int64_t heardFrame = 0;   // the stream frame at the play head
  std::int64_t queuedFrames = 0; // mixed, not yet heard
  std::uint64_t heardId = 0;     // the render at the play head (0: none)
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

  ///@{
  /// Streaming mode. StartStream starts the stream source at `sampleRate` (renders must have
  /// that rate; OpenAL resamples to the device's), playing silence until a render comes;
  /// StopStream fades nothing: it stops at once. False with a message without a device or for
  /// settings out of range.
  bool StartStream(double sampleRate, const StreamSettings& settings, std::string& error);
  void StopStream();
  bool IsStreaming() const;
  double StreamSampleRate() const;
  /// Hands a render (mono when `right` is empty) to the stream: it replaces what sounds with a
  /// crossfade as soon as the previous crossfade has ended and the stream has mixed
  /// `notBefore` frames; a render still waiting then is dropped. Returns its id, 0 with a
  /// message when no stream runs. `eventFrame` (on ClockFrame's clock) and `label` go into its
  /// record of the log.
  std::uint64_t SubmitRender(const std::vector<float>& left, const std::vector<float>& right,
    std::int64_t notBefore, double eventFrame, const std::string& label, std::string& error);
  /// Fades the stream to silence over one crossfade (it keeps running).
  void FadeOutStream();
  StreamStatus GetStreamStatus() const;
  /// Records of the latest renders (oldest first), and of one render (false: unknown id).
  std::vector<StreamRenderRecord> StreamLog() const;
  bool StreamRecord(std::uint64_t id, StreamRenderRecord& record) const;
  ///@}

  ///@{
  /// The sample clock, in frames, on which a render record's eventFrame and outputFrame are
  /// given: the loopback device's frames rendered so far (the clocked loopback: frames due by
  /// now, continuous), or on a sound card the stream's play head (its device buffer aside).
  double ClockFrame() const;
  /// The rate of that clock: the device's frequency.
  double ClockRate() const;
  ///@}

  ///@{
  /// ClockedLoopback only: what was rendered so far (interleaved stereo), and forgetting it.
  std::vector<float> Capture() const;
  void ClearCapture();
  ///@}

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};

} // namespace sonicvolume

#endif
