// AudioPlayer's streaming mode and the loopback device's sample clock (see AudioPlayer.h).
#include "AudioPlayerDetail.h"

#include <algorithm>
#include <cmath>

namespace sonicvolume
{
using namespace detail;

bool AudioPlayer::Impl::StartStreamLocked(
  double rate, const StreamSettings& settings, std::string& error)
{
  if (!this->Context)
  {
    error = "no audio device is open";
    return false;
  }
  if (!(rate >= 8000.0 && rate <= 384000.0))
  {
    error = "the stream's sample rate must be in [8000, 384000] Hz";
    return false;
  }
  if (settings.periodFrames < 64 || settings.periodFrames > 8192 || settings.queuedPeriods < 2 ||
    settings.queuedPeriods > MaxStreamBuffers || settings.crossfadeFrames < 0)
  {
    error = "stream settings out of range (period 64-8192 frames, 2-16 queued periods, a "
            "crossfade of 0 frames or more)";
    return false;
  }
  this->MakeCurrent();
  this->StopStreamLocked();
  alGetError();
  alGenSources(1, &this->StreamSource);
  this->StreamBuffers.assign(static_cast<std::size_t>(settings.queuedPeriods), 0u);
  alGenBuffers(settings.queuedPeriods, this->StreamBuffers.data());
  if (alGetError() != AL_NO_ERROR)
  {
    error = "OpenAL could not create the stream's source and buffers";
    this->StopStreamLocked();
    return false;
  }
  // Untouched, as the table player's source.
  alSourcei(this->StreamSource, AL_SOURCE_RELATIVE, AL_TRUE);
  alSource3f(this->StreamSource, AL_POSITION, 0.0f, 0.0f, 0.0f);
  alSourcef(this->StreamSource, AL_ROLLOFF_FACTOR, 0.0f);
  alSourcei(this->StreamSource, AL_DIRECT_CHANNELS_SOFT, AL_TRUE);
  alSourcei(this->StreamSource, AL_LOOPING, AL_FALSE);
  alSourcef(this->StreamSource, AL_MAX_GAIN, 16.0f);
  alSourcef(this->StreamSource, AL_GAIN, static_cast<float>(this->Gain));
  this->StreamFree.assign(this->StreamBuffers.begin(), this->StreamBuffers.end());
  this->Stream = settings;
  this->StreamRate = rate;
  this->Mixer = StreamMixer(settings.crossfadeFrames);
  this->StreamUnqueued = 0;
  this->Underruns = 0;
  this->Streaming = true;
  this->PumpStream(); // queue silence and start: the clock runs from now
  return true;
}

void AudioPlayer::Impl::StopStreamLocked()
{
  if (this->StreamSource)
  {
    alSourceStop(this->StreamSource);
    alSourcei(this->StreamSource, AL_BUFFER, 0);
    alDeleteSources(1, &this->StreamSource);
  }
  if (!this->StreamBuffers.empty() && this->StreamBuffers[0])
  {
    alDeleteBuffers(static_cast<ALsizei>(this->StreamBuffers.size()), this->StreamBuffers.data());
  }
  this->StreamSource = 0;
  this->StreamBuffers.clear();
  this->StreamFree.clear();
  this->StreamQueue.clear();
  this->Streaming = false;
}

void AudioPlayer::Impl::PumpStream()
{
  if (!this->Streaming)
  {
    return;
  }
  this->MakeCurrent();
  ALint state = AL_INITIAL, processed = 0;
  alGetSourcei(this->StreamSource, AL_SOURCE_STATE, &state);
  if (state == AL_STOPPED && !this->StreamQueue.empty())
  {
    ++this->Underruns; // it ran dry: everything queued was heard
  }
  alGetSourcei(this->StreamSource, AL_BUFFERS_PROCESSED, &processed);
  while (processed-- > 0 && !this->StreamQueue.empty())
  {
    ALuint b = 0;
    alSourceUnqueueBuffers(this->StreamSource, 1, &b);
    this->StreamUnqueued += this->StreamQueue.front().count;
    this->StreamQueue.pop_front();
    this->StreamFree.push_back(b);
  }
  // Keep at most queuedPeriods buffers ahead of the play head: a new render is heard after
  // them.
  const int period = this->Stream.periodFrames;
  this->StreamScratch.resize(2 * static_cast<std::size_t>(period));
  while (!this->StreamFree.empty())
  {
    const std::int64_t start = this->Mixer.Frame();
    this->Mixer.Mix(this->StreamScratch.data(), period);
    const ALuint b = this->StreamFree.front();
    this->StreamFree.pop_front();
    alBufferData(b, AL_FORMAT_STEREO_FLOAT32, this->StreamScratch.data(),
      static_cast<ALsizei>(this->StreamScratch.size() * sizeof(float)),
      static_cast<ALsizei>(std::lround(this->StreamRate)));
    alSourceQueueBuffers(this->StreamSource, 1, &b);
    this->StreamQueue.push_back({ b, start, period });
  }
  alGetSourcei(this->StreamSource, AL_SOURCE_STATE, &state);
  if (state != AL_PLAYING && !this->StreamQueue.empty())
  {
    alSourcePlay(this->StreamSource);
  }
  if (!this->IsLoopback)
  {
    // On a sound card the clock is the play head: a render's first sample is out when the
    // play head has passed it.
    const std::int64_t heard = this->StreamPlayhead();
    for (auto r = this->Mixer.Log().rbegin(); r != this->Mixer.Log().rend(); ++r)
    {
      if (r->startFrame >= 0 && r->outputFrame < 0 && r->startFrame <= heard)
      {
        this->Mixer.Record(r->id)->outputFrame = static_cast<double>(r->startFrame);
      }
      else if (r->startFrame >= 0 && r->outputFrame >= 0)
      {
        break;
      }
    }
  }
}

std::int64_t AudioPlayer::Impl::StreamPlayhead()
{
  if (!this->Streaming || this->StreamQueue.empty())
  {
    return this->StreamUnqueued;
  }
  ALint state = AL_STOPPED, offset = 0;
  alGetSourcei(this->StreamSource, AL_SOURCE_STATE, &state);
  if (state == AL_STOPPED)
  {
    // Ran dry: every queued buffer was heard.
    std::int64_t all = 0;
    for (const StreamQueued& q : this->StreamQueue)
    {
      all += q.count;
    }
    return this->StreamUnqueued + all;
  }
  if (state != AL_PLAYING && state != AL_PAUSED)
  {
    return this->StreamUnqueued;
  }
  // For a queue the offset counts from the first buffer still queued, processed or not.
  alGetSourcei(this->StreamSource, AL_SAMPLE_OFFSET, &offset);
  return this->StreamUnqueued + std::max(0, offset);
}

void AudioPlayer::Impl::RenderBlock(float* out, int frames)
{
  this->MakeCurrent();
  while (frames > 0)
  {
    // A stream never renders more than it queued: at most a period per pump.
    const int n = std::min(frames, this->Streaming ? this->Stream.periodFrames : Chunk);
    if (this->St == Playing)
    {
      this->Pump();
    }
    this->PumpStream();
    const std::int64_t before = this->StreamPlayhead();
    this->RenderSamples(this->Device, out, n);
    const std::int64_t after = this->StreamPlayhead();
    // Where the renders that began in this block came out, on the device's sample clock.
    for (auto r = this->Mixer.Log().rbegin(); this->Streaming && r != this->Mixer.Log().rend(); ++r)
    {
      if (r->startFrame >= 0 && r->startFrame < before)
      {
        break;
      }
      if (r->startFrame >= before && r->startFrame < after)
      {
        this->Mixer.Record(r->id)->outputFrame =
          static_cast<double>(this->DeviceFrames + (r->startFrame - before));
      }
    }
    this->DeviceFrames += n;
    out += 2 * n;
    frames -= n;
  }
  if (this->St == Playing)
  {
    this->Pump();
  }
  this->PumpStream();
}

void AudioPlayer::Impl::RunClock()
{
  std::unique_lock<std::mutex> lock(this->M);
  const int block = 256; // 5.3 ms at 48 kHz: a small sound card period
  std::vector<float> out(2 * block);
  while (!this->ClockQuit)
  {
    // Block k is due when the card has played k blocks: render it then (catching up after a
    // late wake-up), so the clock's frames are the wall clock's time times the rate.
    const auto due = this->ClockStart +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(static_cast<double>(this->DeviceFrames) / this->DeviceRate));
    if (std::chrono::steady_clock::now() < due)
    {
      this->ClockWake.wait_until(lock, due, [this] { return this->ClockQuit; });
      continue;
    }
    this->RenderBlock(out.data(), block);
    const std::size_t room = 2 * this->CaptureLimit - std::min(2 * this->CaptureLimit, this->Capture.size());
    this->Capture.insert(this->Capture.end(), out.begin(),
      out.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(room, out.size())));
  }
  if (this->SetThreadContext)
  {
    this->SetThreadContext(nullptr);
  }
}

void AudioPlayer::Impl::StopClock(std::unique_lock<std::mutex>& lock)
{
  if (this->ClockThread.joinable())
  {
    this->ClockQuit = true;
    this->ClockWake.notify_all();
    lock.unlock();
    this->ClockThread.join();
    lock.lock();
    this->ClockQuit = false;
  }
  this->Clocked = false;
}

double AudioPlayer::Impl::ClockFrameLocked() const
{
  if (this->Clocked)
  {
    const std::chrono::duration<double> since = std::chrono::steady_clock::now() - this->ClockStart;
    return since.count() * this->DeviceRate;
  }
  if (this->IsLoopback)
  {
    return static_cast<double>(this->DeviceFrames);
  }
  return -1.0; // a sound card: see ClockFrame
}

bool AudioPlayer::StartStream(double sampleRate, const StreamSettings& settings, std::string& error)
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->StartStreamLocked(sampleRate, settings, error);
}

void AudioPlayer::StopStream()
{
  std::lock_guard<std::mutex> lock(this->P->M);
  if (this->P->Context)
  {
    this->P->MakeCurrent();
    this->P->StopStreamLocked();
  }
}

bool AudioPlayer::IsStreaming() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->Streaming;
}

double AudioPlayer::StreamSampleRate() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->StreamRate;
}

std::uint64_t AudioPlayer::SubmitRender(const std::vector<float>& left,
  const std::vector<float>& right, std::int64_t notBefore, double eventFrame,
  const std::string& label, std::string& error)
{
  if (!right.empty() && right.size() != left.size())
  {
    error = "the left and right channels differ in length";
    return 0;
  }
  // Interleaved outside the lock: the stream keeps playing meanwhile.
  auto render = std::make_shared<StreamRender>();
  const std::vector<float>& r = right.empty() ? left : right;
  render->frames.resize(2 * left.size());
  for (std::size_t i = 0; i < left.size(); ++i)
  {
    render->frames[2 * i] = std::isfinite(left[i]) ? left[i] : 0.0f;
    render->frames[2 * i + 1] = std::isfinite(r[i]) ? r[i] : 0.0f;
  }
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  if (!p.Streaming)
  {
    error = "no stream is running (StartStream first)";
    return 0;
  }
  const std::uint64_t id = p.Mixer.Submit(std::move(render), notBefore, eventFrame, label);
  p.Wake.notify_all(); // the worker mixes it into the next free buffer
  return id;
}

void AudioPlayer::FadeOutStream()
{
  std::lock_guard<std::mutex> lock(this->P->M);
  this->P->Mixer.FadeOut();
}

StreamStatus AudioPlayer::GetStreamStatus() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  StreamStatus s;
  s.streaming = p.Streaming;
  s.submitted = p.Mixer.Submitted();
  s.started = p.Mixer.Started();
  s.dropped = p.Mixer.Dropped();
  s.underruns = p.Underruns;
  s.mixedFrames = p.Mixer.Frame();
  if (p.Streaming)
  {
    p.MakeCurrent();
    s.heardFrame = p.StreamPlayhead();
  }
  s.queuedFrames = s.mixedFrames - s.heardFrame;
  std::int64_t offset = 0;
  if (!p.Mixer.RenderAt(s.heardFrame, s.heardId, offset))
  {
    s.heardId = 0;
  }
  return s;
}

std::vector<StreamRenderRecord> AudioPlayer::StreamLog() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return { this->P->Mixer.Log().begin(), this->P->Mixer.Log().end() };
}

bool AudioPlayer::StreamRecord(std::uint64_t id, StreamRenderRecord& record) const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  const StreamRenderRecord* r = this->P->Mixer.Record(id);
  if (r)
  {
    record = *r;
  }
  return r != nullptr;
}

double AudioPlayer::ClockFrame() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  Impl& p = *this->P;
  const double frame = p.ClockFrameLocked();
  if (frame >= 0.0 || !p.Streaming)
  {
    return std::max(frame, 0.0);
  }
  p.MakeCurrent();
  return static_cast<double>(p.StreamPlayhead());
}

double AudioPlayer::ClockRate() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->IsLoopback ? this->P->DeviceRate : this->P->StreamRate;
}

std::vector<float> AudioPlayer::Capture() const
{
  std::lock_guard<std::mutex> lock(this->P->M);
  return this->P->Capture;
}

void AudioPlayer::ClearCapture()
{
  std::lock_guard<std::mutex> lock(this->P->M);
  this->P->Capture.clear();
}

} // namespace sonicvolume
