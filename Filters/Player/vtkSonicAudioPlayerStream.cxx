// vtkSonicAudioPlayer's live stream (see the class documentation): previews of a dragged ray
// (StreamAudio, StreamChord), the note under the pointer (StreamNote), one mode of a ray
// (StreamAudio with StreamStart and StreamLength), through AudioPlayer's streaming mode.
#include "vtkSonicAudioPlayer.h"
#include "vtkSonicAudioPlayerInternals.h"

#include "AudioFormats.h"
#include "ModalSynth.h"
#include "RayChord.h"
#include "RayScan.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace
{
// The previews' synthesis: the core's modal synthesis, mono, `seconds` long.
bool RenderMono(const std::vector<sonicvolume::Mode>& modes, double seconds, double rate,
  std::vector<float>& samples, std::string& error)
{
  sonicvolume::SynthParameters params;
  params.sampleRate = rate;
  sonicvolume::SynthReport report;
  return sonicvolume::Synthesize(modes, seconds, params, samples, report, error);
}
} // namespace

bool vtkSonicAudioPlayer::EnsureStream(double rate)
{
  if (!this->EnsureDevice(rate))
  {
    return false;
  }
  Internals& internal = *this->Internal;
  sonicvolume::StreamSettings settings;
  settings.periodFrames = this->StreamPeriod;
  settings.queuedPeriods = this->StreamQueuedPeriods;
  settings.crossfadeFrames = static_cast<int>(std::lround(this->CrossfadeTime * rate));
  const bool same = settings.periodFrames == internal.StreamStarted.periodFrames &&
    settings.queuedPeriods == internal.StreamStarted.queuedPeriods &&
    settings.crossfadeFrames == internal.StreamStarted.crossfadeFrames;
  if (internal.Player.IsStreaming() && internal.Player.StreamSampleRate() == rate && same)
  {
    return true;
  }
  std::string error;
  if (!internal.Player.StartStream(rate, settings, error))
  {
    return this->Fail(error + ".");
  }
  internal.StreamStarted = settings;
  this->StruckKey = -1;
  this->StruckId = 0;
  return true;
}

bool vtkSonicAudioPlayer::StartStream()
{
  this->LastError.clear();
  const double rate = this->Internal->Player.IsStreaming()
    ? this->Internal->Player.StreamSampleRate()
    : 48000.0;
  return this->EnsureStream(rate);
}

void vtkSonicAudioPlayer::StopStream()
{
  this->Internal->Player.StopStream();
  this->StruckKey = -1;
  this->StruckId = 0;
}

void vtkSonicAudioPlayer::FadeOutStream()
{
  this->Internal->Player.FadeOutStream();
  this->StruckKey = -1;
}

void vtkSonicAudioPlayer::MarkEvent()
{
  if (!this->Internal->Player.IsOpen() && !this->EnsureDevice(48000.0))
  {
    return;
  }
  this->EventFrame = this->Internal->Player.ClockFrame();
}

void vtkSonicAudioPlayer::MarkEventAt()
{
  if (!this->Internal->Player.IsOpen() && !this->EnsureDevice(48000.0))
  {
    return;
  }
  this->EventFrame = std::max(0.0, this->EventClock) * this->Internal->Player.ClockRate();
}

bool vtkSonicAudioPlayer::SubmitToStream(const std::vector<float>& left,
  const std::vector<float>& right, double rate, std::int64_t notBefore)
{
  if (!this->EnsureStream(rate))
  {
    return false;
  }
  Internals& internal = *this->Internal;
  const double event = this->EventFrame >= 0.0 ? this->EventFrame : internal.Player.ClockFrame();
  std::string error;
  const std::uint64_t id =
    internal.Player.SubmitRender(left, right, notBefore, event, this->StreamLabel, error);
  this->EventFrame = -1.0;
  this->StreamLabel.clear();
  if (id == 0)
  {
    return this->Fail(error + ".");
  }
  this->LastRenderId = id;
  return true;
}

bool vtkSonicAudioPlayer::StreamAudio()
{
  this->LastError.clear();
  vtkTable* table = this->InputTable();
  if (!table)
  {
    return this->Fail("no audio table to stream: give it an Audio output (port 0) of Ray "
                      "Sonification.");
  }
  std::vector<float> l, r;
  double rate = 48000.0;
  std::string channels, error;
  bool hasRate = false;
  if (!SonicAudioColumns(table, l, r, rate, channels, hasRate, error))
  {
    return this->Fail(error);
  }
  if (!(std::isfinite(this->StreamStart) && std::isfinite(this->StreamLength)))
  {
    return this->Fail("StreamStart and StreamLength must be finite.");
  }
  // The part asked for: [StreamStart, StreamStart + StreamLength) seconds, within the audio.
  const std::size_t n = l.size();
  const std::size_t from =
    std::min(n, static_cast<std::size_t>(std::max(0.0, std::round(this->StreamStart * rate))));
  const std::size_t count = this->StreamLength < 0.0
    ? n - from
    : std::min(n - from, static_cast<std::size_t>(std::round(this->StreamLength * rate)));
  std::vector<float> left(l.begin() + from, l.begin() + from + count);
  std::vector<float> right;
  if (!r.empty())
  {
    right.assign(r.begin() + from, r.begin() + from + count);
  }
  this->Channels = channels;
  return this->SubmitToStream(left, right, rate);
}

bool vtkSonicAudioPlayer::StreamChord()
{
  this->LastError.clear();
  vtkTable* table = this->InputTable();
  auto column = [table](const char* name) {
    return table ? vtkDataArray::SafeDownCast(table->GetColumnByName(name)) : nullptr;
  };
  vtkDataArray* key = column("MIDIKey");
  vtkDataArray* frequency = column("Frequency");
  vtkDataArray* amplitude = column("Amplitude");
  vtkDataArray* ray = column("RayIndex");
  if (!key || !frequency || !amplitude)
  {
    return this->Fail("no modes table to play as a chord: give it the Modes output (port 2) "
                      "of Ray Sonification (MIDIKey, Frequency and Amplitude columns).");
  }
  std::vector<sonicvolume::Mode> modes;
  for (vtkIdType i = 0; i < table->GetNumberOfRows(); ++i)
  {
    if (ray && ray->GetTuple1(i) != 0.0)
    {
      continue; // the chord of ray 0, the one the cursor and the preview follow
    }
    sonicvolume::Mode m;
    m.key = static_cast<int>(key->GetTuple1(i));
    m.frequency = frequency->GetTuple1(i);
    m.amplitude = amplitude->GetTuple1(i);
    modes.push_back(m);
  }
  const std::vector<sonicvolume::Mode> chord =
    sonicvolume::RayChordModes(modes, this->PreviewDuration);
  this->Channels = "Chord";
  const double rate =
    this->Internal->Player.IsStreaming() ? this->Internal->Player.StreamSampleRate() : 48000.0;
  if (chord.empty())
  {
    // The ray crosses no sounding note (it misses the data): the preview is silence.
    if (this->EnsureStream(rate))
    {
      this->Internal->Player.FadeOutStream();
    }
    this->EventFrame = -1.0;
    return this->LastError.empty();
  }
  std::vector<float> samples;
  std::string error;
  if (!RenderMono(chord, this->PreviewDuration, rate, samples, error))
  {
    return this->Fail(error + ".");
  }
  return this->SubmitToStream(samples, {}, rate);
}

bool vtkSonicAudioPlayer::StreamNote()
{
  this->LastError.clear();
  const int key = this->StreamNoteKey;
  if (key < 0)
  {
    this->FadeOutStream();
    return true;
  }
  if (key > 127)
  {
    return this->Fail("the note key " + std::to_string(key) + " is outside MIDI 0..127.");
  }
  if (!(this->NoteA4Frequency > 0.0 && std::isfinite(this->NoteA4Frequency)))
  {
    return this->Fail("NoteA4Frequency must be a positive frequency.");
  }
  Internals& internal = *this->Internal;
  sonicvolume::StreamRenderRecord last;
  const bool hasLast = this->StruckId != 0 && internal.Player.StreamRecord(this->StruckId, last);
  if (key == this->StruckKey && hasLast &&
    (last.startFrame < 0 ||
      internal.Player.GetStreamStatus().mixedFrames < last.startFrame + last.frames))
  {
    return true; // the same note still sounds: it is not struck again, it decays
  }
  const double rate = internal.Player.IsStreaming() ? internal.Player.StreamSampleRate() : 48000.0;
  if (!this->EnsureStream(rate))
  {
    return false;
  }
  // The strike-rate bound: StrikeInterval after the last strike began, or after the time the
  // one still waiting was to begin (it is replaced, so the new key waits as long).
  std::int64_t notBefore = 0;
  if (hasLast)
  {
    const std::int64_t interval = std::llround(this->StrikeInterval * rate);
    notBefore = last.startFrame >= 0 ? last.startFrame + interval : internal.StrikeNotBefore;
  }
  const std::vector<sonicvolume::Mode> modes =
    sonicvolume::NoteSequenceModes({ key }, this->StreamNoteDuration, this->NoteA4Frequency);
  std::vector<float> samples;
  std::string error;
  if (!RenderMono(modes, this->StreamNoteDuration, rate, samples, error))
  {
    return this->Fail(error + ".");
  }
  if (!this->SubmitToStream(samples, {}, rate, notBefore))
  {
    return false;
  }
  this->Channels = "Note";
  this->StruckKey = key;
  this->StruckId = this->LastRenderId;
  internal.StrikeNotBefore = notBefore;
  return true;
}

int vtkSonicAudioPlayer::GetStreaming()
{
  return this->Internal->Player.IsStreaming() ? 1 : 0;
}

double vtkSonicAudioPlayer::GetStreamClock()
{
  const sonicvolume::AudioPlayer& player = this->Internal->Player;
  const double rate = player.ClockRate();
  return player.IsOpen() && rate > 0 ? player.ClockFrame() / rate : 0.0;
}

int vtkSonicAudioPlayer::GetRendersSubmitted()
{
  return static_cast<int>(this->Internal->Player.GetStreamStatus().submitted);
}

int vtkSonicAudioPlayer::GetRendersStarted()
{
  return static_cast<int>(this->Internal->Player.GetStreamStatus().started);
}

int vtkSonicAudioPlayer::GetRendersDropped()
{
  return static_cast<int>(this->Internal->Player.GetStreamStatus().dropped);
}

int vtkSonicAudioPlayer::GetStreamUnderruns()
{
  return static_cast<int>(this->Internal->Player.GetStreamStatus().underruns);
}

double vtkSonicAudioPlayer::GetStreamQueuedTime()
{
  const sonicvolume::StreamStatus s = this->Internal->Player.GetStreamStatus();
  const double rate = this->Internal->Player.StreamSampleRate();
  return s.streaming && rate > 0 ? static_cast<double>(s.queuedFrames) / rate : 0.0;
}

void vtkSonicAudioPlayer::GetRenderLog(vtkTable* log)
{
  if (!log)
  {
    return;
  }
  log->Initialize();
  const char* names[] = { "Id", "EventFrame", "SubmitFrame", "StartFrame", "OutputFrame",
    "Frames", "Dropped" };
  vtkNew<vtkDoubleArray> columns[7];
  for (int c = 0; c < 7; ++c)
  {
    columns[c]->SetName(names[c]);
    log->AddColumn(columns[c]);
  }
  vtkNew<vtkStringArray> labels;
  labels->SetName("Label");
  log->AddColumn(labels);
  for (const sonicvolume::StreamRenderRecord& r : this->Internal->Player.StreamLog())
  {
    const double values[7] = { static_cast<double>(r.id), r.eventFrame,
      static_cast<double>(r.submitFrame), static_cast<double>(r.startFrame), r.outputFrame,
      static_cast<double>(r.frames), r.dropped ? 1.0 : 0.0 };
    for (int c = 0; c < 7; ++c)
    {
      columns[c]->InsertNextValue(values[c]);
    }
    labels->InsertNextValue(r.label);
  }
  auto addRate = [log](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    log->GetFieldData()->AddArray(a);
  };
  addRate("ClockRate", this->Internal->Player.ClockRate());
  addRate("StreamRate", this->Internal->Player.StreamSampleRate());
}

void vtkSonicAudioPlayer::GetCapture(vtkFloatArray* samples)
{
  if (!samples)
  {
    return;
  }
  const std::vector<float> capture = this->Internal->Player.Capture();
  samples->SetNumberOfComponents(2);
  samples->SetNumberOfTuples(static_cast<vtkIdType>(capture.size() / 2));
  std::copy(capture.begin(), capture.end(), samples->GetPointer(0));
}

void vtkSonicAudioPlayer::SetAudioOutput(const float* frames, vtkIdType count, double rate)
{
  vtkNew<vtkTable> table;
  vtkNew<vtkFloatArray> left, right;
  left->SetName("Left");
  right->SetName("Right");
  left->SetNumberOfTuples(count);
  right->SetNumberOfTuples(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    left->SetValue(i, frames[2 * i]);
    right->SetValue(i, frames[2 * i + 1]);
  }
  table->AddColumn(left);
  table->AddColumn(right);
  vtkNew<vtkDoubleArray> sampleRate;
  sampleRate->SetName("SampleRate");
  sampleRate->InsertNextValue(rate);
  table->GetFieldData()->AddArray(sampleRate);
  this->GetExecutive()->SetOutputData(0, table);
}

bool vtkSonicAudioPlayer::RenderLoopbackToOutput()
{
  this->LastError.clear();
  std::vector<float> out(2 * static_cast<std::size_t>(this->LoopbackFrames));
  if (this->LoopbackFrames > 0 && !this->RenderLoopback(out.data(), this->LoopbackFrames))
  {
    return false;
  }
  this->SetAudioOutput(out.data(), this->LoopbackFrames, this->Internal->Player.ClockRate());
  return true;
}

void vtkSonicAudioPlayer::CaptureToOutput()
{
  const std::vector<float> capture = this->Internal->Player.Capture();
  this->SetAudioOutput(capture.data(), static_cast<vtkIdType>(capture.size() / 2),
    this->Internal->Player.ClockRate());
}

void vtkSonicAudioPlayer::UpdateRenderLog()
{
  vtkNew<vtkTable> log;
  this->GetRenderLog(log);
  this->GetExecutive()->SetOutputData(1, log);
}

void vtkSonicAudioPlayer::ClearCapture()
{
  this->Internal->Player.ClearCapture();
}

void vtkSonicAudioPlayer::WriteCaptureFiles()
{
  const char* path = std::getenv("SONICVOLUME_AUDIO_CAPTURE");
  sonicvolume::AudioPlayer& player = this->Internal->Player;
  if (!path || !*path || !player.IsOpen())
  {
    return;
  }
  const std::vector<float> capture = player.Capture();
  std::vector<std::vector<float>> channels(2);
  for (std::size_t i = 0; i + 1 < capture.size(); i += 2)
  {
    channels[0].push_back(capture[i]);
    channels[1].push_back(capture[i + 1]);
  }
  std::string error;
  if (!channels[0].empty() &&
    !sonicvolume::WriteWav(path, channels, static_cast<int>(std::lround(player.ClockRate())),
      sonicvolume::WavEncoding::Float32, error))
  {
    vtkWarningMacro("Audio Player: could not write the capture to " << path << ": " << error);
  }
  std::ofstream csv(std::string(path) + ".renders.csv");
  csv.precision(17);
  csv << "Id,EventFrame,SubmitFrame,StartFrame,OutputFrame,Frames,Dropped,ClockRate,StreamRate,Label\n";
  for (const sonicvolume::StreamRenderRecord& r : player.StreamLog())
  {
    csv << r.id << "," << r.eventFrame << "," << r.submitFrame << "," << r.startFrame << ","
        << r.outputFrame << "," << r.frames << "," << (r.dropped ? 1 : 0) << ","
        << player.ClockRate() << "," << player.StreamSampleRate() << ",\"" << r.label << "\"\n";
  }
}
