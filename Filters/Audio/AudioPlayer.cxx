#include "AudioPlayerDetail.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>

namespace sonicvolume
{
using namespace detail;
namespace
{
std::string AlcErrorText(ALCenum e)
{
  switch (e)
  {
    case ALC_INVALID_DEVICE:
      return "invalid device";
    case ALC_INVALID_CONTEXT:
      return "invalid context";
    case ALC_INVALID_ENUM:
      return "invalid enum";
    case ALC_INVALID_VALUE:
      return "invalid value";
    case ALC_OUT_OF_MEMORY:
      return "out of memory";
    default:
      return "error " + std::to_string(e);
  }
}
// Players with an open device. OpenAL Soft tears its devices down in an exit handler of its own
// (registered when the library loads); a player still open then (a script that calls exit(),
// a static object) would close its device afterwards and trip OpenAL's lock assertion. Ours,
// registered at the first Open and so run before OpenAL's, closes them first. Leaked on
// purpose: it must outlive every static player.
std::mutex& RegistryLock()
{
  static auto* lock = new std::mutex;
  return *lock;
}
std::set<AudioPlayer*>& OpenPlayers()
{
  static auto* players = new std::set<AudioPlayer*>;
  return *players;
}
void CloseOpenPlayersAtExit()
{
  std::set<AudioPlayer*> players;
  {
    std::lock_guard<std::mutex> lock(RegistryLock());
    players = OpenPlayers();
  }
  for (AudioPlayer* player : players)
  {
    player->Close();
  }
}
void Register(AudioPlayer* player)
{
  static std::once_flag once;
  std::call_once(once, [] { std::atexit(CloseOpenPlayersAtExit); });
  std::lock_guard<std::mutex> lock(RegistryLock());
  OpenPlayers().insert(player);
}
void Unregister(AudioPlayer* player)
{
  std::lock_guard<std::mutex> lock(RegistryLock());
  OpenPlayers().erase(player);
}
} // namespace

void AudioPlayer::Impl::MakeCurrent()
{
  if (this->SetThreadContext)
  {
    this->SetThreadContext(this->Context);
  }
  else
  {
    alcMakeContextCurrent(this->Context);
  }
}

// Stops the source and detaches every queued buffer. Rewinding leaves it AL_INITIAL: on a
// stopped source OpenAL counts every newly queued buffer as processed already.
void AudioPlayer::Impl::ClearQueue()
{
  alSourceStop(this->Source);
  alSourcei(this->Source, AL_BUFFER, 0);
  alSourceRewind(this->Source);
  this->Queue.clear();
  this->Free.assign(this->Buffers, this->Buffers + QueueLength);
}

// Unqueues played chunks, queues new ones, restarts after an underrun, and notices the end.
void AudioPlayer::Impl::Pump()
{
  this->MakeCurrent();
  ALint state = AL_INITIAL, processed = 0;
  alGetSourcei(this->Source, AL_SOURCE_STATE, &state);
  if (state == AL_STOPPED)
  {
    // It ran dry (the end, or an underrun): everything queued was heard.
    this->ClearQueue();
  }
  else
  {
    alGetSourcei(this->Source, AL_BUFFERS_PROCESSED, &processed);
    while (processed-- > 0 && !this->Queue.empty())
    {
      ALuint b = 0;
      alSourceUnqueueBuffers(this->Source, 1, &b);
      this->Queue.pop_front();
      this->Free.push_back(b);
    }
  }
  while (!this->Free.empty() && this->Frames > 0 && (this->ReadFrame < this->Frames || this->Loop))
  {
    if (this->ReadFrame >= this->Frames)
    {
      this->ReadFrame = 0; // looping
    }
    const size_t start = this->ReadFrame;
    size_t count = std::min<size_t>(Chunk, this->Frames - start);
    const float* data = this->Data.data() + 2 * start;
    if (this->Loop && count < static_cast<size_t>(Chunk))
    {
      // Wrap inside the chunk: the end of the buffer, then its start again.
      this->Scratch.clear();
      size_t f = start;
      while (this->Scratch.size() < 2 * static_cast<size_t>(Chunk))
      {
        this->Scratch.push_back(this->Data[2 * f]);
        this->Scratch.push_back(this->Data[2 * f + 1]);
        f = (f + 1) % this->Frames;
      }
      count = Chunk;
      data = this->Scratch.data();
      this->ReadFrame = f == 0 ? this->Frames : f;
    }
    else
    {
      this->ReadFrame = start + count;
    }
    size_t queued = count;
    if (!this->Loop && this->ReadFrame >= this->Frames)
    {
      // The last chunk ends on a few frames of silence: OpenAL Soft 1.24 keeps outputting the
      // last sample of a source that ran dry until the voice stops at its next update (266
      // frames were measured on the loopback device), a step that would click for audio
      // that does not end on zero. 1.19 outputs silence there; both then hold a zero.
      this->Scratch.assign(data, data + 2 * count);
      this->Scratch.resize(2 * (count + EndSilence), 0.0f);
      data = this->Scratch.data();
      queued = count + EndSilence;
    }
    const ALuint b = this->Free.front();
    this->Free.pop_front();
    alBufferData(b, AL_FORMAT_STEREO_FLOAT32, data,
      static_cast<ALsizei>(queued * 2 * sizeof(float)), static_cast<ALsizei>(this->Rate));
    alSourceQueueBuffers(this->Source, 1, &b);
    this->Queue.push_back({ b, start, count });
  }
  alGetSourcei(this->Source, AL_SOURCE_STATE, &state);
  if (this->St == Playing && state != AL_PLAYING)
  {
    if (!this->Queue.empty())
    {
      alSourcePlay(this->Source); // the start, a resume, or a restart after an underrun
    }
    else
    {
      this->St = Stopped; // everything has been heard
      this->EndReached = true;
    }
  }
}

size_t AudioPlayer::Impl::PositionFrame()
{
  if (this->EndReached)
  {
    return this->Frames;
  }
  if (this->Queue.empty() || this->Frames == 0)
  {
    return std::min(this->ReadFrame, this->Frames);
  }
  this->MakeCurrent();
  ALint state = AL_STOPPED, queued = 0, processed = 0;
  alGetSourcei(this->Source, AL_SOURCE_STATE, &state);
  alGetSourcei(this->Source, AL_BUFFERS_QUEUED, &queued);
  alGetSourcei(this->Source, AL_BUFFERS_PROCESSED, &processed);
  if (state == AL_STOPPED && processed >= queued)
  {
    return std::min(this->ReadFrame, this->Frames); // all heard; Pump has not noticed yet
  }
  ALint offset = 0;
  alGetSourcei(this->Source, AL_SAMPLE_OFFSET, &offset);
  size_t off = static_cast<size_t>(std::max(0, offset));
  for (const Queued& q : this->Queue)
  {
    if (off < q.count)
    {
      return (q.start + off) % this->Frames;
    }
    off -= q.count;
  }
  // In the silence after the last chunk (or between queued chunks while looping).
  return !this->Loop && this->ReadFrame >= this->Frames ? this->Frames : this->ReadFrame % this->Frames;
}

void AudioPlayer::Impl::StopWorker(std::unique_lock<std::mutex>& lock)
{
  if (this->Worker.joinable())
  {
    this->Quit = true;
    this->Wake.notify_all();
    lock.unlock();
    this->Worker.join();
    lock.lock();
    this->Quit = false;
  }
}

void AudioPlayer::Impl::CloseLocked(std::unique_lock<std::mutex>& lock)
{
  this->StopWorker(lock);
  this->StopClock(lock);
  if (this->Context)
  {
    this->MakeCurrent();
    this->StopStreamLocked();
    if (this->Source)
    {
      alSourceStop(this->Source);
      alSourcei(this->Source, AL_BUFFER, 0);
      alDeleteSources(1, &this->Source);
    }
    if (this->Buffers[0])
    {
      alDeleteBuffers(QueueLength, this->Buffers);
    }
    if (this->SetThreadContext)
    {
      this->SetThreadContext(nullptr);
    }
    if (alcGetCurrentContext() == this->Context)
    {
      alcMakeContextCurrent(nullptr);
    }
    alcDestroyContext(this->Context);
  }
  if (this->Device)
  {
    alcCloseDevice(this->Device);
  }
  this->Device = nullptr;
  this->Context = nullptr;
  this->Source = 0;
  std::fill(this->Buffers, this->Buffers + QueueLength, 0u);
  this->Queue.clear();
  this->Free.clear();
  this->Name.clear();
  this->St = Stopped;
  this->IsLoopback = false;
  this->DeviceFrames = 0;
}

void AudioPlayer::Impl::Run()
{
  std::unique_lock<std::mutex> lock(this->M);
  while (!this->Quit)
  {
    this->Wake.wait_for(lock, this->Streaming ? StreamPumpInterval : PumpInterval,
      [this] { return this->Quit; });
    if (!this->Quit && this->St == Playing)
    {
      this->Pump();
    }
    if (!this->Quit && this->Streaming)
    {
      this->PumpStream();
    }
  }
  if (this->SetThreadContext)
  {
    this->SetThreadContext(nullptr);
  }
}

AudioPlayer::AudioPlayer()
  : P(new Impl)
{
}

AudioPlayer::~AudioPlayer()
{
  this->Close();
}

bool AudioPlayer::Open(const PlaybackDevice& device, std::string& error)
{
  std::unique_lock<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  p.CloseLocked(lock);
  if (alcIsExtensionPresent(nullptr, "ALC_EXT_thread_local_context"))
  {
    p.SetThreadContext = reinterpret_cast<ALCboolean(ALC_APIENTRY*)(ALCcontext*)>(
      alcGetProcAddress(nullptr, "alcSetThreadContext"));
  }
  std::vector<ALCint> attributes;
  const bool loopback =
    device.kind == PlaybackDevice::Loopback || device.kind == PlaybackDevice::ClockedLoopback;
  if (loopback)
  {
    if (!alcIsExtensionPresent(nullptr, "ALC_SOFT_loopback"))
    {
      error = "this OpenAL has no loopback device (ALC_SOFT_loopback)";
      return false;
    }
    auto openLoopback = reinterpret_cast<ALCdevice*(ALC_APIENTRY*)(const ALCchar*)>(
      alcGetProcAddress(nullptr, "alcLoopbackOpenDeviceSOFT"));
    auto formatSupported =
      reinterpret_cast<ALCboolean(ALC_APIENTRY*)(ALCdevice*, ALCsizei, ALCenum, ALCenum)>(
        alcGetProcAddress(nullptr, "alcIsRenderFormatSupportedSOFT"));
    p.RenderSamples = reinterpret_cast<void(ALC_APIENTRY*)(ALCdevice*, ALCvoid*, ALCsizei)>(
      alcGetProcAddress(nullptr, "alcRenderSamplesSOFT"));
    if (!openLoopback || !formatSupported || !p.RenderSamples)
    {
      error = "OpenAL's loopback functions are missing";
      return false;
    }
    p.Device = openLoopback(nullptr);
    if (!p.Device)
    {
      error = "OpenAL could not open a loopback device";
      return false;
    }
    if (!formatSupported(p.Device, device.loopbackRate, ALC_STEREO_SOFT, ALC_FLOAT_SOFT))
    {
      error = "the loopback device cannot render stereo float32 at " +
        std::to_string(device.loopbackRate) + " Hz";
      p.CloseLocked(lock);
      return false;
    }
    attributes = { ALC_FORMAT_CHANNELS_SOFT, ALC_STEREO_SOFT, ALC_FORMAT_TYPE_SOFT, ALC_FLOAT_SOFT,
      ALC_FREQUENCY, device.loopbackRate };
    p.IsLoopback = true;
    p.DeviceRate = device.loopbackRate;
  }
  else
  {
    const char* name = device.kind == PlaybackDevice::Named ? device.name.c_str() : nullptr;
    p.Device = alcOpenDevice(name);
    if (!p.Device)
    {
      error = std::string("OpenAL could not open ") +
        (name ? "the audio device '" + device.name + "'" : std::string("an audio output device")) +
        ": no sound card or audio server is reachable from this process (OpenAL Soft tried "
        "its backends: PulseAudio, ALSA, JACK, OSS, ...). The audio can still be saved as a "
        "WAV file (File > Save Data on the Audio output).";
      return false;
    }
  }
  // The audio is already spatialised: no HRTF and no limiter of OpenAL's own.
  attributes.insert(attributes.end(), { ALC_HRTF_SOFT, ALC_FALSE, ALC_OUTPUT_LIMITER_SOFT, ALC_FALSE, 0 });
  p.Context = alcCreateContext(p.Device, attributes.data());
  if (!p.Context)
  {
    error = "OpenAL could not create a context on the audio device: " +
      AlcErrorText(alcGetError(p.Device));
    p.CloseLocked(lock);
    return false;
  }
  p.MakeCurrent();
  if (!alIsExtensionPresent("AL_EXT_FLOAT32") || !alIsExtensionPresent("AL_SOFT_direct_channels"))
  {
    error = "this OpenAL lacks AL_EXT_FLOAT32 or AL_SOFT_direct_channels (OpenAL Soft has both)";
    p.CloseLocked(lock);
    return false;
  }
  alGetError();
  alGenSources(1, &p.Source);
  alGenBuffers(QueueLength, p.Buffers);
  if (alGetError() != AL_NO_ERROR)
  {
    error = "OpenAL could not create a source and its buffers";
    p.CloseLocked(lock);
    return false;
  }
  // Play untouched: at the listener, no distance model, direct to the output channels.
  alSourcei(p.Source, AL_SOURCE_RELATIVE, AL_TRUE);
  alSource3f(p.Source, AL_POSITION, 0.0f, 0.0f, 0.0f);
  alSourcef(p.Source, AL_ROLLOFF_FACTOR, 0.0f);
  alSourcei(p.Source, AL_DIRECT_CHANNELS_SOFT, AL_TRUE);
  alSourcei(p.Source, AL_LOOPING, AL_FALSE); // loops are streamed
  alSourcef(p.Source, AL_MAX_GAIN, 16.0f);
  alSourcef(p.Source, AL_GAIN, static_cast<float>(p.Gain));
  p.Free.assign(p.Buffers, p.Buffers + QueueLength);
  const ALCchar* actual = alcGetString(p.Device, ALC_ALL_DEVICES_SPECIFIER);
  if (!actual || !*actual)
  {
    actual = alcGetString(p.Device, ALC_DEVICE_SPECIFIER);
  }
  p.Name = actual ? actual : "";
  p.DeviceFrames = 0;
  if (!p.IsLoopback)
  {
    ALCint frequency = 0;
    alcGetIntegerv(p.Device, ALC_FREQUENCY, 1, &frequency);
    p.DeviceRate = frequency > 0 ? frequency : 48000.0;
    p.Worker = std::thread([&p] { p.Run(); });
  }
  else if (device.kind == PlaybackDevice::ClockedLoopback)
  {
    // A sound card's clock without a sound card: a thread renders the loopback device in
    // real time into the capture buffer.
    p.Clocked = true;
    p.Capture.clear();
    p.CaptureLimit = static_cast<std::size_t>(
      std::max(0.0, device.captureSeconds) * device.loopbackRate);
    p.ClockStart = std::chrono::steady_clock::now();
    p.ClockThread = std::thread([&p] { p.RunClock(); });
  }
  Register(this);
  return true;
}

void AudioPlayer::Close()
{
  Unregister(this);
  std::unique_lock<std::mutex> lock(this->P->M);
  this->P->CloseLocked(lock);
}

bool AudioPlayer::IsOpen() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->Context != nullptr;
}

std::string AudioPlayer::DeviceName() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->Name;
}

bool AudioPlayer::SetAudio(const std::vector<float>& left, const std::vector<float>& right,
  double sampleRate, std::string& error)
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  if (!p.Context)
  {
    error = "no audio device is open";
    return false;
  }
  if (!right.empty() && right.size() != left.size())
  {
    error = "the left and right channels differ in length";
    return false;
  }
  if (!(sampleRate >= 8000.0 && sampleRate <= 384000.0))
  {
    error = "the sample rate must be in [8000, 384000] Hz";
    return false;
  }
  p.MakeCurrent();
  p.ClearQueue();
  const std::vector<float>& r = right.empty() ? left : right;
  p.Data.resize(2 * left.size());
  for (size_t i = 0; i < left.size(); ++i)
  {
    p.Data[2 * i] = std::isfinite(left[i]) ? left[i] : 0.0f;
    p.Data[2 * i + 1] = std::isfinite(r[i]) ? r[i] : 0.0f;
  }
  p.Frames = left.size();
  p.Rate = sampleRate;
  p.ReadFrame = 0;
  p.EndReached = false;
  p.St = Stopped;
  return true;
}

double AudioPlayer::Duration() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->Frames / this->P->Rate;
}

double AudioPlayer::SampleRate() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->Rate;
}

bool AudioPlayer::Play(std::string& error)
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  if (!p.Context)
  {
    error = "no audio device is open";
    return false;
  }
  if (p.Frames == 0)
  {
    error = "there is no audio to play";
    return false;
  }
  if (p.St == Playing)
  {
    return true;
  }
  p.MakeCurrent();
  if (p.EndReached)
  {
    p.ClearQueue();
    p.ReadFrame = 0;
    p.EndReached = false;
  }
  p.St = Playing;
  p.Pump(); // queues the first chunks and starts (or resumes) the source
  return true;
}

void AudioPlayer::Pause()
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  if (p.Context && p.St == Playing)
  {
    p.MakeCurrent();
    alSourcePause(p.Source);
    p.St = Paused;
  }
}

void AudioPlayer::Stop()
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  if (p.Context)
  {
    p.MakeCurrent();
    p.ClearQueue();
  }
  p.ReadFrame = 0;
  p.EndReached = false;
  p.St = Stopped;
}

AudioPlayer::State AudioPlayer::GetState() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->St;
}

void AudioPlayer::Seek(double seconds)
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  if (!p.Context)
  {
    return;
  }
  const double f = std::isfinite(seconds) ? seconds * p.Rate : 0.0;
  const size_t frame = static_cast<size_t>(std::clamp(std::floor(f), 0.0, static_cast<double>(p.Frames)));
  p.MakeCurrent();
  p.ClearQueue();
  p.ReadFrame = frame;
  p.EndReached = false;
  if (p.St == Playing)
  {
    p.Pump(); // refills from the new position and restarts the source
  }
}

double AudioPlayer::Position() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  if (!p.Context)
  {
    return 0.0;
  }
  return p.PositionFrame() / p.Rate;
}

void AudioPlayer::SetLoop(bool loop)
{
  std::lock_guard<std::mutex> lock(this->P->M);
  this->P->Loop = loop;
}

bool AudioPlayer::GetLoop() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->Loop;
}

void AudioPlayer::SetGain(double gain)
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  p.Gain = std::isfinite(gain) ? std::clamp(gain, 0.0, 16.0) : 1.0;
  if (p.Context)
  {
    p.MakeCurrent();
    alSourcef(p.Source, AL_GAIN, static_cast<float>(p.Gain));
    if (p.StreamSource)
    {
      alSourcef(p.StreamSource, AL_GAIN, static_cast<float>(p.Gain));
    }
  }
}

double AudioPlayer::GetGain() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->Gain;
}

bool AudioPlayer::RenderLoopback(float* out, int frames, std::string& error)
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  if (!p.Context || !p.IsLoopback)
  {
    error = "RenderLoopback needs an open loopback device";
    return false;
  }
  if (p.Clocked)
  {
    error = "the clocked loopback device renders itself in real time (read its capture instead)";
    return false;
  }
  p.MakeCurrent();
  p.RenderBlock(out, frames);
  return true;
}

int AudioPlayer::ChunkFrames()
{
  return Chunk;
}

} // namespace sonicvolume
