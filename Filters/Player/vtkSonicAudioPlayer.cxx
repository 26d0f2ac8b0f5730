#include "vtkSonicAudioPlayer.h"
#include "vtkSonicAudioPlayerInternals.h"

#include "AudioPlayer.h"
#include "ModalSynth.h"
#include "RayScan.h"
#include "ScaleMapping.h"
#include "TemporalChange.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <cmath>
#include <cstdlib>
#include <vector>

vtkStandardNewMacro(vtkSonicAudioPlayer);

namespace
{
// The previews' synthesis: the core's modal synthesis, mono at 48 kHz, `seconds` long.
bool RenderModes(const std::vector<sonicvolume::Mode>& modes, double seconds,
  std::vector<float>& samples, double& rate, std::string& error)
{
  sonicvolume::SynthParameters params;
  params.sampleRate = 48000.0;
  rate = params.sampleRate;
  sonicvolume::SynthReport report;
  return sonicvolume::Synthesize(modes, seconds, params, samples, report, error);
}
} // namespace

vtkSonicAudioPlayer::vtkSonicAudioPlayer()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2); // for scripts: streamed audio, render log
}

vtkSonicAudioPlayer::~vtkSonicAudioPlayer()
{
  this->WriteCaptureFiles(); // the player then stops and closes
}

int vtkSonicAudioPlayer::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
  return 1;
}

int vtkSonicAudioPlayer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

vtkTypeBool vtkSonicAudioPlayer::ProcessRequest(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1; // a sink: the table is read when Play() is called
}

void vtkSonicAudioPlayer::SetInputData(vtkTable* table)
{
  this->SetInputDataInternal(0, table);
}

void vtkSonicAudioPlayer::SetDevice(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->Device)
  {
    this->Device = value;
    this->Internal->Player.Close();
    this->Internal->Table = nullptr;
    this->Modified();
  }
}

bool vtkSonicAudioPlayer::Fail(const std::string& message)
{
  this->LastError = message;
  vtkErrorMacro("Audio Player: " << message);
  return false;
}

vtkTable* vtkSonicAudioPlayer::InputTable()
{
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    int port = 0;
    if (vtkAlgorithm* producer = this->GetInputAlgorithm(0, 0, port))
    {
      producer->Update(port);
    }
  }
  return vtkTable::SafeDownCast(this->GetInputDataObject(0, 0));
}

bool SonicAudioColumns(vtkTable* table, std::vector<float>& l, std::vector<float>& r,
  double& rate, std::string& channels, bool& hasRate, std::string& error)
{
  auto column = [table](const char* name) {
    vtkDataArray* a = vtkDataArray::SafeDownCast(table->GetColumnByName(name));
    return a && a->GetNumberOfComponents() == 1 ? a : nullptr;
  };
  vtkDataArray* left = column("Left");
  vtkDataArray* right = column("Right");
  channels = "Left,Right";
  if (!left || !right)
  {
    right = nullptr;
    left = column("Mono");
    channels = "Mono";
    for (vtkIdType c = 0; !left && c < table->GetNumberOfColumns(); ++c)
    {
      vtkDataArray* a = vtkDataArray::SafeDownCast(table->GetColumn(c));
      const char* name = table->GetColumnName(c);
      if (a && a->GetNumberOfComponents() == 1 && !(name && std::string(name) == "Time"))
      {
        left = a;
        channels = name ? name : "column " + std::to_string(c);
      }
    }
  }
  if (!left)
  {
    error = "the table has no audio column (Left and Right, Mono, or any numeric column "
            "besides Time).";
    return false;
  }
  rate = 48000.0;
  vtkDataArray* rateArray = table->GetFieldData()
    ? vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("SampleRate"))
    : nullptr;
  hasRate = rateArray && rateArray->GetNumberOfTuples() > 0;
  if (hasRate)
  {
    rate = rateArray->GetTuple1(0);
  }
  l.resize(static_cast<size_t>(left->GetNumberOfTuples()));
  r.assign(right ? l.size() : 0, 0.0f);
  for (vtkIdType n = 0; n < left->GetNumberOfTuples(); ++n)
  {
    l[n] = static_cast<float>(left->GetTuple1(n));
    if (right)
    {
      r[n] = static_cast<float>(right->GetTuple1(n));
    }
  }
  return true;
}

bool vtkSonicAudioPlayer::LoadTable()
{
  vtkTable* table = this->InputTable();
  if (!table)
  {
    return this->Fail("no audio table to play: give it the Audio output (port 0) of Ray "
                      "Sonification, e.g. sonicvolume.play(ray) in pvpython.");
  }
  Internals& internal = *this->Internal;
  if (table == internal.Table && table->GetMTime() == internal.TableTime)
  {
    return true; // already loaded
  }
  std::vector<float> l, r;
  double rate = 48000.0;
  std::string channels, error;
  bool hasRate = false;
  if (!SonicAudioColumns(table, l, r, rate, channels, hasRate, error))
  {
    return this->Fail(error);
  }
  if (!hasRate)
  {
    vtkWarningMacro("Audio Player: the table has no SampleRate field data; playing at 48000 Hz.");
  }
  if (!this->EnsureDevice(rate))
  {
    return false;
  }
  if (!internal.Player.SetAudio(l, r, rate, error))
  {
    return this->Fail(error + ".");
  }
  internal.Table = table;
  internal.TableTime = table->GetMTime();
  internal.Rate = rate;
  this->Channels = channels;
  return true;
}

std::string vtkSonicAudioPlayer::DeviceToOpen() const
{
  if (!this->Device.empty())
  {
    return this->Device;
  }
  const char* fromEnvironment = std::getenv("SONICVOLUME_AUDIO_DEVICE");
  return fromEnvironment ? fromEnvironment : "";
}

bool vtkSonicAudioPlayer::EnsureDevice(double rate)
{
  Internals& internal = *this->Internal;
  const std::string name = this->DeviceToOpen();
  // The loopback device renders at one rate: reopen it for another one (the tests compare
  // sample for sample). The real-time loopback keeps its capture and lets OpenAL resample.
  if (internal.Player.IsOpen() && !(name == "loopback" && rate != internal.Rate && internal.Rate > 0))
  {
    return true;
  }
  this->WriteCaptureFiles();
  sonicvolume::PlaybackDevice device;
  if (name == "loopback" || name == "loopback-realtime")
  {
    device.kind = name == "loopback" ? sonicvolume::PlaybackDevice::Loopback
                                     : sonicvolume::PlaybackDevice::ClockedLoopback;
    device.loopbackRate = static_cast<int>(std::lround(rate));
  }
  else if (!name.empty())
  {
    device.kind = sonicvolume::PlaybackDevice::Named;
    device.name = name;
  }
  std::string error;
  if (!internal.Player.Open(device, error))
  {
    internal.Table = nullptr;
    return this->Fail(error);
  }
  internal.Player.SetLoop(this->Loop != 0);
  internal.Player.SetGain(this->Gain);
  internal.Table = nullptr;
  internal.Rate = rate;
  this->StruckKey = -1;
  return true;
}

bool vtkSonicAudioPlayer::Play()
{
  this->LastError.clear();
  if (!this->LoadTable())
  {
    return false;
  }
  std::string error;
  if (!this->Internal->Player.Play(error))
  {
    return this->Fail(error + ".");
  }
  return true;
}

void vtkSonicAudioPlayer::Pause()
{
  this->Internal->Player.Pause();
}

void vtkSonicAudioPlayer::Stop()
{
  this->Internal->Player.Stop();
}

void vtkSonicAudioPlayer::Seek(double seconds)
{
  this->Internal->Player.Seek(seconds);
}

void vtkSonicAudioPlayer::Close()
{
  this->WriteCaptureFiles();
  this->Internal->Player.Close();
  this->Internal->Table = nullptr;
  this->Internal->Rate = 0.0;
}

void vtkSonicAudioPlayer::SetLoop(int loop)
{
  if (loop != this->Loop)
  {
    this->Loop = loop;
    this->Internal->Player.SetLoop(loop != 0);
    this->Modified();
  }
}

void vtkSonicAudioPlayer::SetGain(double gain)
{
  const double g = std::isfinite(gain) ? std::min(std::max(gain, 0.0), 16.0) : 1.0;
  if (g != this->Gain)
  {
    this->Gain = g;
    this->Internal->Player.SetGain(g);
    this->Modified();
  }
}

double vtkSonicAudioPlayer::GetPosition()
{
  return this->Internal->Player.Position();
}

double vtkSonicAudioPlayer::GetDuration()
{
  return this->Internal->Player.IsOpen() ? this->Internal->Player.Duration() : 0.0;
}

int vtkSonicAudioPlayer::GetPlaying()
{
  return this->Internal->Player.IsPlaying() ? 1 : 0;
}

int vtkSonicAudioPlayer::GetState()
{
  return static_cast<int>(this->Internal->Player.GetState());
}

const char* vtkSonicAudioPlayer::GetDeviceName()
{
  this->DeviceNameCache = this->Internal->Player.DeviceName();
  return this->DeviceNameCache.c_str();
}

void vtkSonicAudioPlayer::AddNoteKey(int key)
{
  this->NoteKeys.push_back(key);
  this->Modified();
}

void vtkSonicAudioPlayer::ClearNoteKeys()
{
  if (!this->NoteKeys.empty())
  {
    this->NoteKeys.clear();
    this->Modified();
  }
}

int vtkSonicAudioPlayer::GetNoteKey(int i) const
{
  return i >= 0 && i < static_cast<int>(this->NoteKeys.size()) ? this->NoteKeys[i] : -1;
}

void vtkSonicAudioPlayer::SetNoteDuration(double seconds)
{
  if (seconds != this->NoteDuration)
  {
    this->NoteDuration = seconds;
    this->Modified();
  }
}

void vtkSonicAudioPlayer::SetNoteA4Frequency(double hz)
{
  if (hz != this->NoteA4Frequency)
  {
    this->NoteA4Frequency = hz;
    this->Modified();
  }
}

bool vtkSonicAudioPlayer::PlayNotes()
{
  this->LastError.clear();
  if (this->NoteKeys.empty())
  {
    return this->Fail("no notes to play: give NoteKeys (MIDI keys, e.g. 60 64 67).");
  }
  for (int key : this->NoteKeys)
  {
    if (key < 0 || key > 127)
    {
      return this->Fail("the note key " + std::to_string(key) + " is outside MIDI 0..127.");
    }
  }
  const double seconds = this->NoteDuration;
  if (!(seconds > 0.0 && seconds <= 60.0))
  {
    return this->Fail("NoteDuration must be in (0, 60] seconds.");
  }
  if (!(this->NoteA4Frequency > 0.0 && std::isfinite(this->NoteA4Frequency)))
  {
    return this->Fail("NoteA4Frequency must be a positive frequency.");
  }
  const std::vector<sonicvolume::Mode> modes =
    sonicvolume::NoteSequenceModes(this->NoteKeys, seconds, this->NoteA4Frequency);
  std::vector<float> samples;
  double rate = 0.0;
  std::string error;
  if (!RenderModes(modes, seconds * static_cast<double>(modes.size()), samples, rate, error))
  {
    return this->Fail(error + ".");
  }
  return this->PlaySamples(samples, rate, "Notes");
}

bool vtkSonicAudioPlayer::PlayAlarmCue()
{
  this->LastError.clear();
  if (!(this->NoteA4Frequency > 0.0 && std::isfinite(this->NoteA4Frequency)))
  {
    return this->Fail("NoteA4Frequency must be a positive frequency.");
  }
  const std::vector<sonicvolume::Mode> modes =
    sonicvolume::AlarmCueModes(0.0, this->NoteA4Frequency);
  std::vector<float> samples;
  double rate = 0.0;
  std::string error;
  if (!RenderModes(modes, sonicvolume::AlarmCueDuration, samples, rate, error))
  {
    return this->Fail(error + ".");
  }
  return this->PlaySamples(samples, rate, "AlarmCue");
}

bool vtkSonicAudioPlayer::PlaySamples(
  const std::vector<float>& samples, double rate, const std::string& channels)
{
  if (!this->EnsureDevice(rate))
  {
    return false;
  }
  Internals& internal = *this->Internal;
  std::string error;
  if (!internal.Player.SetAudio(samples, {}, rate, error))
  {
    return this->Fail(error + ".");
  }
  // The synthesised audio replaces the loaded table: the next Play loads the table again.
  internal.Table = nullptr;
  internal.Rate = rate;
  this->Channels = channels;
  if (!internal.Player.Play(error))
  {
    return this->Fail(error + ".");
  }
  return true;
}

bool vtkSonicAudioPlayer::RenderLoopback(float* out, int frames)
{
  std::string error;
  if (!this->Internal->Player.RenderLoopback(out, frames, error))
  {
    return this->Fail(error + ".");
  }
  return true;
}

void vtkSonicAudioPlayer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Device: " << (this->Device.empty() ? "(default)" : this->Device) << "\n";
  os << indent << "Loop: " << this->Loop << "\n";
  os << indent << "Gain: " << this->Gain << "\n";
  os << indent << "Channels: " << this->Channels << "\n";
  os << indent << "NoteKeys:";
  for (int key : this->NoteKeys)
  {
    os << " " << key;
  }
  os << "\n" << indent << "NoteDuration: " << this->NoteDuration << "\n";
  os << indent << "NoteA4Frequency: " << this->NoteA4Frequency << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
