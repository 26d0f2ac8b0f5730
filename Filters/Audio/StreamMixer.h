// SonicVolume playback: the mixer of the low-latency stream (AudioPlayer's streaming mode).
// Plain C++17, no OpenAL: it only turns successive renders into one continuous signal, so it
// is tested sample by sample without a device.
//
// A render is a short piece of stereo audio (a preview of the ray being dragged, a note under
// the pointer, one mode of a ray). Each new render replaces the one sounding, with a
// crossfade: over C frames the old render's gain falls and the new one's rises along a raised
// cosine, g_new(n) = (1 - cos(pi n / C)) / 2 and g_old = 1 - g_new, so the sum never exceeds
// the louder of the two and the gain changes by at most pi / (2 C) per frame: no click. A
// render that plays to its end fades out over its last C frames (at most half of it).
//
// Stale renders are dropped, never queued: a render waits in a single pending slot until the
// crossfade before it has ended (and until its `notBefore` frame, the strike-rate bound of the
// pointer's notes); a newer render arriving meanwhile takes the slot and the waiting one is
// dropped unheard. So at most two renders sound at once and what is heard is always the newest
// one within one crossfade.
//
// The mixer's clock is the count of frames it has mixed (the stream frame). It keeps a log of
// the latest renders: when each was submitted and started, and when its first frame reached
// the output (filled in by the player from the device's sample clock).
#ifndef SonicVolume_StreamMixer_h
#define SonicVolume_StreamMixer_h

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace sonicvolume
{

/// One piece of audio for the stream: interleaved stereo float frames at the stream's rate.
struct StreamRender
{
  std::vector<float> frames; // L R L R ...
  std::size_t FrameCount() const { return this->frames.size() / 2; }
};

/// What happened to one render (the mixer's log, newest last).
struct StreamRenderRecord
{
  std::uint64_t id = 0;
  std::string label;            // given with the render (e.g. the ray's end points)
  double eventFrame = -1.0;     // sample clock of the event that asked for it (-1: unknown)
  std::int64_t submitFrame = 0; // stream frame when it was handed over
  std::int64_t startFrame = -1; // stream frame of its first sample (-1: not started)
  double outputFrame = -1.0;    // device frame where its first sample was output (-1: unknown)
  std::int64_t frames = 0;      // its length
  bool dropped = false;         // replaced in the pending slot before it started
};

class StreamMixer
{
public:
  /// `crossfadeFrames` >= 0 (0: hard switches, for comparison only).
  explicit StreamMixer(int crossfadeFrames = 480);

  void SetCrossfadeFrames(int frames);
  int GetCrossfadeFrames() const { return this->Crossfade; }

  /// Hands a render to the stream and returns its id (1, 2, ...). It starts once the
  /// crossfade before it has ended and the stream has reached `notBefore`; a render still
  /// waiting is dropped. `eventFrame` and `label` only go into the log.
  std::uint64_t Submit(std::shared_ptr<const StreamRender> render, std::int64_t notBefore = 0,
    double eventFrame = -1.0, const std::string& label = std::string());

  /// Fades out what sounds over one crossfade and forgets the pending render (dropped).
  void FadeOut();
  /// Silence at once: no voice, no pending render (when the stream stops).
  void Clear();

  /// Mixes the next `frames` frames into `out` (interleaved stereo, overwritten).
  void Mix(float* out, int frames);

  /// Frames mixed so far: the stream's clock.
  std::int64_t Frame() const { return this->Clock; }
  /// True when nothing sounds and nothing is pending.
  bool Idle() const;
  /// The id of the newest render that started (0: none yet).
  std::uint64_t CurrentId() const { return this->Current.id; }
  /// Which render sounds at stream frame `frame` (the newest started at or before it, within
  /// the log) and how far into it; false before the first render.
  bool RenderAt(std::int64_t frame, std::uint64_t& id, std::int64_t& offset) const;

  std::uint64_t Submitted() const { return this->NextId - 1; }
  std::uint64_t Started() const { return this->StartedCount; }
  std::uint64_t Dropped() const { return this->DroppedCount; }

  /// The log of the latest renders (at most LogLength), oldest first.
  const std::deque<StreamRenderRecord>& Log() const { return this->Records; }
  /// The record of render `id`, or nullptr when it left the log.
  StreamRenderRecord* Record(std::uint64_t id);
  static constexpr std::size_t LogLength = 4096;

private:
  struct Voice
  {
    std::shared_ptr<const StreamRender> render;
    std::uint64_t id = 0;
    std::int64_t position = 0;  // next frame of the render to play
    std::int64_t fadeStart = 0; // stream frame where its fade (in or out) began
    enum Fade
    {
      None,
      In,
      Out
    } fade = None;
  };
  struct Pending
  {
    std::shared_ptr<const StreamRender> render;
    std::uint64_t id = 0;
    std::int64_t notBefore = 0;
  };

  bool CanStart() const;
  void Start();
  /// Gain of `voice` at stream frame `frame`, and whether it still sounds after it.
  double Gain(const Voice& voice, std::int64_t frame) const;

  int Crossfade;
  std::int64_t Clock = 0;
  Voice Current;  // the newest render (fading in, or full)
  Voice Previous; // the one fading out
  double PreviousFrom = 1.0; // its gain when its fade-out began
  Pending Waiting;
  std::uint64_t NextId = 1;
  std::uint64_t StartedCount = 0;
  std::uint64_t DroppedCount = 0;
  std::deque<StreamRenderRecord> Records;
};

} // namespace sonicvolume

#endif
