// SonicVolume playback, private: the state behind AudioPlayer, shared by AudioPlayer.cxx (the
// device, the table player) and AudioPlayerStream.cxx (the low-latency stream, the loopback
// device's sample clock). Not installed, not included by anything else.
#ifndef SonicVolume_AudioPlayerDetail_h
#define SonicVolume_AudioPlayerDetail_h

#include "AudioPlayer.h"
#include "StreamMixer.h"

#include <AL/al.h>
#include <AL/alc.h>
#include <AL/alext.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace sonicvolume
{
namespace detail
{
constexpr int Chunk = 2048; // frames per queued buffer of the table player (43 ms at 48 kHz)
constexpr int QueueLength = 4;
constexpr size_t EndSilence = 64; // frames of silence after the table's end (see Pump)
constexpr auto PumpInterval = std::chrono::milliseconds(5);
// While streaming the worker refills more often: a period is 5.3 ms at 256 frames.
constexpr auto StreamPumpInterval = std::chrono::milliseconds(2);
constexpr int MaxStreamBuffers = 16;
} // namespace detail

struct AudioPlayer::Impl
{
  mutable std::mutex M;
  ALCdevice* Device = nullptr;
  ALCcontext* Context = nullptr;
  bool IsLoopback = false;
  std::string Name;
  ALuint Source = 0;
  ALuint Buffers[detail::QueueLength] = { 0, 0, 0, 0 };
  std::deque<ALuint> Free;
  struct Queued
  {
    ALuint buffer;
    size_t start; // frame of the buffer where this chunk starts
    size_t count;
  };
  std::deque<Queued> Queue;
  std::vector<float> Data; // interleaved stereo
  size_t Frames = 0;
  double Rate = 48000.0;
  size_t ReadFrame = 0; // next frame to queue
  bool EndReached = false;
  State St = Stopped;
  bool Loop = false;
  double Gain = 1.0;
  std::vector<float> Scratch;

  ALCboolean(ALC_APIENTRY* SetThreadContext)(ALCcontext*) = nullptr;
  void(ALC_APIENTRY* RenderSamples)(ALCdevice*, ALCvoid*, ALCsizei) = nullptr;

  std::thread Worker;
  std::condition_variable Wake;
  bool Quit = false;

  // The stream (AudioPlayerStream.cxx): its own source, short buffers, the mixer.
  bool Streaming = false;
  StreamSettings Stream;
  double StreamRate = 48000.0;
  ALuint StreamSource = 0;
  std::vector<ALuint> StreamBuffers;
  std::deque<ALuint> StreamFree;
  struct StreamQueued
  {
    ALuint buffer;
    std::int64_t start; // stream frame of its first frame
    int count;
  };
  std::deque<StreamQueued> StreamQueue;
  std::int64_t StreamUnqueued = 0; // stream frames heard and unqueued
  StreamMixer Mixer;
  std::vector<float> StreamScratch;
  std::uint64_t Underruns = 0;

  // The loopback device's sample clock: frames rendered so far; for the clocked loopback a
  // thread renders in real time into Capture (at most CaptureLimit frames).
  double DeviceRate = 48000.0;
  std::int64_t DeviceFrames = 0;
  bool Clocked = false;
  std::thread ClockThread;
  bool ClockQuit = false;
  std::condition_variable ClockWake;
  std::chrono::steady_clock::time_point ClockStart;
  std::vector<float> Capture;
  std::size_t CaptureLimit = 0;

  void MakeCurrent();
  void ClearQueue();
  void Pump();
  size_t PositionFrame();
  void StopWorker(std::unique_lock<std::mutex>& lock);
  void CloseLocked(std::unique_lock<std::mutex>& lock);
  void Run();

  // AudioPlayerStream.cxx
  bool StartStreamLocked(double rate, const StreamSettings& settings, std::string& error);
  void StopStreamLocked();
  void PumpStream();
  /// The stream frame at the source's play head (what is being heard).
  std::int64_t StreamPlayhead();
  /// Renders `frames` frames of the loopback device into `out`, refilling both sources, and
  /// notes where each newly started render came out (the device's sample clock).
  void RenderBlock(float* out, int frames);
  void RunClock();
  void StopClock(std::unique_lock<std::mutex>& lock);
  double ClockFrameLocked() const;
};

} // namespace sonicvolume

#endif
