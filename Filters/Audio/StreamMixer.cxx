#include "StreamMixer.h"

#include <algorithm>
#include <cmath>

namespace sonicvolume
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// The raised cosine from 0 (n = 0) to 1 (n = length).
double Rise(std::int64_t n, int length)
{
  return 0.5 * (1.0 - std::cos(Pi * static_cast<double>(n) / length));
}
} // namespace

StreamMixer::StreamMixer(int crossfadeFrames)
  : Crossfade(std::max(0, crossfadeFrames))
{
}

void StreamMixer::SetCrossfadeFrames(int frames)
{
  this->Crossfade = std::max(0, frames);
}

std::uint64_t StreamMixer::Submit(std::shared_ptr<const StreamRender> render,
  std::int64_t notBefore, double eventFrame, const std::string& label)
{
  if (this->Waiting.render)
  {
    // A newer render supersedes the one still waiting: it is never heard.
    if (StreamRenderRecord* old = this->Record(this->Waiting.id))
    {
      old->dropped = true;
    }
    ++this->DroppedCount;
  }
  StreamRenderRecord record;
  record.id = this->NextId++;
  record.label = label;
  record.eventFrame = eventFrame;
  record.submitFrame = this->Clock;
  record.frames = render ? static_cast<std::int64_t>(render->FrameCount()) : 0;
  this->Records.push_back(record);
  while (this->Records.size() > LogLength)
  {
    this->Records.pop_front();
  }
  this->Waiting.render = render ? render : std::make_shared<StreamRender>();
  this->Waiting.id = record.id;
  this->Waiting.notBefore = notBefore;
  return record.id;
}

void StreamMixer::FadeOut()
{
  if (this->Waiting.render)
  {
    if (StreamRenderRecord* old = this->Record(this->Waiting.id))
    {
      old->dropped = true;
    }
    ++this->DroppedCount;
    this->Waiting = Pending();
  }
  if (this->Current.render)
  {
    const double from = this->Gain(this->Current, this->Clock);
    this->Previous = this->Current;
    this->Previous.fade = Voice::Out;
    this->Previous.fadeStart = this->Clock;
    this->PreviousFrom = this->Crossfade > 0 ? from : 0.0;
    this->Current = Voice();
  }
}

void StreamMixer::Clear()
{
  this->FadeOut();
  this->Previous = Voice();
  this->Current = Voice();
}

bool StreamMixer::Idle() const
{
  return !this->Current.render && !this->Previous.render && !this->Waiting.render;
}

bool StreamMixer::CanStart() const
{
  if (!this->Waiting.render || this->Clock < this->Waiting.notBefore)
  {
    return false;
  }
  // One crossfade at a time: the newest render has faded in and the one before it is gone.
  const bool fadingIn = this->Current.render && this->Current.fade == Voice::In &&
    this->Clock - this->Current.fadeStart < this->Crossfade;
  return !fadingIn && !this->Previous.render;
}

void StreamMixer::Start()
{
  if (this->Current.render && this->Crossfade > 0)
  {
    this->PreviousFrom = this->Gain(this->Current, this->Clock);
    this->Previous = this->Current;
    this->Previous.fade = Voice::Out;
    this->Previous.fadeStart = this->Clock;
  }
  else
  {
    this->Previous = Voice(); // a hard switch (no crossfade), or nothing was sounding
  }
  this->Current = Voice();
  this->Current.render = this->Waiting.render;
  this->Current.id = this->Waiting.id;
  this->Current.fadeStart = this->Clock;
  this->Current.fade = this->Crossfade > 0 ? Voice::In : Voice::None;
  if (StreamRenderRecord* record = this->Record(this->Waiting.id))
  {
    record->startFrame = this->Clock;
  }
  ++this->StartedCount;
  this->Waiting = Pending();
}

double StreamMixer::Gain(const Voice& voice, std::int64_t frame) const
{
  double g = 1.0;
  const std::int64_t n = frame - voice.fadeStart;
  if (voice.fade == Voice::In && n < this->Crossfade)
  {
    g = Rise(n, this->Crossfade);
  }
  else if (voice.fade == Voice::Out)
  {
    g = n < this->Crossfade ? this->PreviousFrom * (1.0 - Rise(n, this->Crossfade)) : 0.0;
  }
  // The end of the render fades out over its last E frames, so a render cut short (one mode
  // of a ray) ends without a click too.
  const std::int64_t length = static_cast<std::int64_t>(voice.render->FrameCount());
  const std::int64_t e = std::min<std::int64_t>(this->Crossfade, length / 2);
  if (e > 0 && voice.position >= length - e)
  {
    g *= 1.0 - Rise(voice.position - (length - e) + 1, static_cast<int>(e + 1));
  }
  return g;
}

void StreamMixer::Mix(float* out, int frames)
{
  for (int i = 0; i < frames; ++i)
  {
    if (this->Waiting.render && this->CanStart())
    {
      this->Start();
    }
    double left = 0.0, right = 0.0;
    for (Voice* voice : { &this->Previous, &this->Current })
    {
      if (!voice->render)
      {
        continue;
      }
      const std::int64_t length = static_cast<std::int64_t>(voice->render->FrameCount());
      const bool faded = voice->fade == Voice::Out && this->Clock - voice->fadeStart >= this->Crossfade;
      if (voice->position >= length || faded)
      {
        *voice = Voice(); // done: its end, or the end of its fade-out
        continue;
      }
      const double g = this->Gain(*voice, this->Clock);
      const float* frame = voice->render->frames.data() + 2 * voice->position;
      if (g == 1.0)
      {
        left += frame[0];
        right += frame[1];
      }
      else
      {
        left += g * frame[0];
        right += g * frame[1];
      }
      ++voice->position;
    }
    out[2 * i] = static_cast<float>(left);
    out[2 * i + 1] = static_cast<float>(right);
    ++this->Clock;
  }
}

bool StreamMixer::RenderAt(std::int64_t frame, std::uint64_t& id, std::int64_t& offset) const
{
  for (auto r = this->Records.rbegin(); r != this->Records.rend(); ++r)
  {
    if (r->startFrame >= 0 && r->startFrame <= frame)
    {
      id = r->id;
      offset = frame - r->startFrame;
      return true;
    }
  }
  return false;
}

StreamRenderRecord* StreamMixer::Record(std::uint64_t id)
{
  if (this->Records.empty() || id < this->Records.front().id || id > this->Records.back().id)
  {
    return nullptr;
  }
  // Ids are consecutive in the log.
  StreamRenderRecord& r = this->Records[static_cast<std::size_t>(id - this->Records.front().id)];
  return r.id == id ? &r : nullptr;
}

} // namespace sonicvolume
