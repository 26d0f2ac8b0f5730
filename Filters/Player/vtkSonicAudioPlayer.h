/**
 * @class   vtkSonicAudioPlayer
 * @brief   Plays an audio table (Ray Sonification's output 0) through OpenAL Soft.
 *
 * A sink: its input is a vtkTable with float channel columns and field data SampleRate, as
 * vtkRaySonification makes: Left and Right when both exist (played untouched, with
 * AL_SOFT_direct_channels), else Mono (sent to both channels), else the first numeric column
 * that is not Time. The table is read when Play() is called; a newer table (or a changed one)
 * is loaded again.
 *
 * It lives on the client, where the listener is: the ParaView proxy AudioPlayer (group
 * sonicvolume_players, processes="client") wraps it, and pvpython's sonicvolume.play(source)
 * fetches the audio table from the server and hands it over. The commands Play, Pause, Stop
 * and Seek, and the information Position/Duration/Playing/LastError, are proxy properties.
 *
 * PlayNotes synthesises a list of MIDI keys (NoteKeys, NoteDuration, NoteA4Frequency) with
 * the core and plays them the same way: the Sonification dock previews piano keys and matched
 * patterns through it, so the GUI and pvpython have one way to play. PlayAlarmCue plays the
 * core's alarm earcon (sonicvolume::AlarmCueModes) the same way: the dock's background mode
 * sounds it when the animation enters a Temporal Sonification's alarmed step.
 *
 * Streaming happens on a worker thread (SonicVolume::Playback), so no call blocks. The device
 * is opened at the first Play: with no sound card, Play fails, reports a clear error
 * (vtkErrorMacro and LastError) and nothing else happens; WAV export is unaffected.
 *
 * Live sound (vtkSonicAudioPlayerStream.cxx): a low-latency stream beside the table player,
 * for sound that follows the user. StreamAudio plays the input table (or the part StreamStart,
 * StreamLength of it: one mode of a ray) and StreamChord the chord of an input Modes table
 * (Ray Sonification's output 2) for PreviewDuration seconds; each replaces what the stream
 * plays with a crossfade of CrossfadeTime, and a render that could not start before the next
 * one arrived is dropped, never queued (the Sonification dock's scrubbing while a ray is
 * dragged, and its mode stepping). StreamNote strikes StreamNoteKey only when the key differs
 * from the last one struck, at most once every StrikeInterval seconds (the dock's "listen at
 * the pointer"); a held note decays over StreamNoteDuration. The stream's buffers are
 * StreamPeriod frames, at most StreamQueuedPeriods queued. MarkEvent stamps the next render
 * with the sample clock now; GetRenderLog reports when each render was asked for, started and
 * came out, on that clock (the loopback device's frames; see AudioPlayer::ClockFrame).
 *
 * Devices for tests and benchmarks: "loopback" (rendered only by RenderLoopback) and
 * "loopback-realtime" (the loopback device rendered in real time by the player itself into a
 * capture, GetCapture: a sound card's clock without a sound card). When Device is empty, the
 * environment variable SONICVOLUME_AUDIO_DEVICE names the device instead, and with
 * SONICVOLUME_AUDIO_CAPTURE=path the capture is written to path (a float WAV) and the render
 * log to path.renders.csv when the device closes: how the GUI tests listen.
 */
#ifndef vtkSonicAudioPlayer_h
#define vtkSonicAudioPlayer_h

#include "SonicVolumePlayerModule.h" // for export macro
#include "vtkAlgorithm.h"

#include <cstdint> // for std::uint64_t
#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkFloatArray;
class vtkTable;

class SONICVOLUMEPLAYER_EXPORT vtkSonicAudioPlayer : public vtkAlgorithm
{
public:
  static vtkSonicAudioPlayer* New();
  vtkTypeMacro(vtkSonicAudioPlayer, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The output device: "" (default) for the system's default, an OpenAL device name, or
  /// "loopback" for an in-memory device that renders only through RenderLoopback (tests).
  /// Changing it closes the open device.
  void SetDevice(const char* name);
  const char* GetDevice() const { return this->Device.c_str(); }
  ///@}

  /// The audio table to play (the input on port 0).
  void SetInputData(vtkTable* table);

  /// Starts (or resumes) playing the input table. False, with LastError and an error
  /// message, when there is no table, no usable audio column, or no audio device.
  bool Play();
  void Pause();
  void Stop();
  /// Moves the playing position (seconds, clamped to the audio); keeps playing or paused.
  void Seek(double seconds);
  /// Stops, closes the device and forgets the loaded audio (the next Play opens it again).
  void Close();

  ///@{
  /// Loop the audio (default off) and the linear gain (default 1, at most 16).
  void SetLoop(int loop);
  int GetLoop() const { return this->Loop; }
  void SetGain(double gain);
  double GetGain() const { return this->Gain; }
  ///@}

  /// The position being heard, seconds from the start (for a cursor on the ray).
  double GetPosition();
  /// Length of the loaded audio, seconds (0 before the first Play).
  double GetDuration();
  /// 1 while playing, 0 when stopped (or at the end) or paused.
  int GetPlaying();
  /// 0 stopped, 1 playing, 2 paused.
  int GetState();
  /// Which column(s) play: "Left,Right", "Mono", ... ("" before the first Play).
  const char* GetChannels() const { return this->Channels.c_str(); }
  /// The message of the last failure ("" after a success).
  const char* GetLastError() const { return this->LastError.c_str(); }
  /// The opened device's name ("" when none is open).
  const char* GetDeviceName();

  ///@{
  /// Note preview (the dock's piano keys and matched patterns, or a script): PlayNotes()
  /// synthesises NoteKeys one after the other, NoteDuration seconds each (default 0.6), with
  /// the core's modal synthesis (equal temperament from NoteA4Frequency, default 440 Hz; each
  /// note amplitude 0.5, decaying to -60 dB by the next onset; mono, 48 kHz) and plays them
  /// through the same device, Loop and Gain as a table. It replaces what was playing; the
  /// next Play() loads the input table again. Position, Duration and State then describe the
  /// notes. False, with LastError, when there is no key, a key outside 0..127, a duration
  /// outside (0, 60] s, or no audio device.
  void AddNoteKey(int key);
  void ClearNoteKeys();
  int GetNumberOfNoteKeys() const { return static_cast<int>(this->NoteKeys.size()); }
  int GetNoteKey(int i) const;
  void SetNoteDuration(double seconds);
  double GetNoteDuration() const { return this->NoteDuration; }
  void SetNoteA4Frequency(double hz);
  double GetNoteA4Frequency() const { return this->NoteA4Frequency; }
  bool PlayNotes();
  ///@}

  /// The alarm cue: synthesises the core's earcon, sonicvolume::AlarmCueModes
  /// (Filters/Core/TemporalChange.h, the figure that marks an alarmed step in a Temporal
  /// Sonification's sequence, unlike any field mode), tuned from NoteA4Frequency, mono at
  /// 48 kHz, and plays it like PlayNotes (same device, Loop and Gain; it replaces what was
  /// playing; Duration then gives the cue's length). False, with LastError, without a device.
  bool PlayAlarmCue();

  /// Loopback device only: renders `frames` frames of interleaved stereo float (tests).
  bool RenderLoopback(float* out, int frames);

  ///@{
  /// For scripts (the class is not wrapped for Python; its outputs, two vtkTables, are reached
  /// through vtkAlgorithm::GetOutputDataObject): RenderLoopbackToOutput renders LoopbackFrames
  /// frames of the loopback device into output 0 (float columns Left, Right; field data
  /// SampleRate); CaptureToOutput puts what "loopback-realtime" captured there instead;
  /// UpdateRenderLog puts GetRenderLog's table into output 1.
  vtkSetClampMacro(LoopbackFrames, int, 0, 48000 * 600);
  vtkGetMacro(LoopbackFrames, int);
  bool RenderLoopbackToOutput();
  void CaptureToOutput();
  void UpdateRenderLog();
  ///@}

  ///@{
  /// The stream (live sound). StartStream starts it at the rate of the device (48 kHz unless
  /// a table or render asked for another one), StopStream stops it, FadeOutStream fades it to
  /// silence over one crossfade. The Stream* commands start it when needed. False, with
  /// LastError, without a device or for settings out of range.
  bool StartStream();
  void StopStream();
  void FadeOutStream();
  /// Streams the input audio table (a column chosen as Play does), from StreamStart for
  /// StreamLength seconds (negative: to its end).
  bool StreamAudio();
  /// Streams the chord of the input Modes table's ray 0 (sonicvolume::RayChordModes): every
  /// key its modes sound, struck together for PreviewDuration seconds (mono, the table's
  /// Frequency and Amplitude columns).
  bool StreamChord();
  /// Strikes StreamNoteKey (a decaying sine of StreamNoteDuration, equal temperament from
  /// NoteA4Frequency) unless it is the key struck last and that note still sounds; not sooner
  /// than StrikeInterval after the last strike began (it then waits, and a newer key replaces
  /// it). -1 releases (fades out).
  bool StreamNote();
  /// The sample clock now becomes the event time of the next render (for latency).
  void MarkEvent();
  /// EventClock (seconds on the sample clock, see GetStreamClock) becomes the event time of the
  /// next render: for a benchmark whose events were due earlier than it could handle them.
  void MarkEventAt();
  vtkSetMacro(EventClock, double);
  vtkGetMacro(EventClock, double);

  vtkSetClampMacro(StreamPeriod, int, 64, 8192);
  vtkGetMacro(StreamPeriod, int);
  vtkSetClampMacro(StreamQueuedPeriods, int, 2, 16);
  vtkGetMacro(StreamQueuedPeriods, int);
  vtkSetClampMacro(CrossfadeTime, double, 0.0, 1.0);
  vtkGetMacro(CrossfadeTime, double);
  vtkSetMacro(StreamStart, double);
  vtkGetMacro(StreamStart, double);
  vtkSetMacro(StreamLength, double);
  vtkGetMacro(StreamLength, double);
  vtkSetClampMacro(PreviewDuration, double, 0.01, 60.0);
  vtkGetMacro(PreviewDuration, double);
  vtkSetMacro(StreamNoteKey, int);
  vtkGetMacro(StreamNoteKey, int);
  vtkSetClampMacro(StreamNoteDuration, double, 0.01, 60.0);
  vtkGetMacro(StreamNoteDuration, double);
  vtkSetClampMacro(StrikeInterval, double, 0.0, 10.0);
  vtkGetMacro(StrikeInterval, double);
  /// A label for the next render's record (e.g. the ray's end points).
  void SetStreamLabel(const char* label) { this->StreamLabel = label ? label : ""; }
  const char* GetStreamLabel() const { return this->StreamLabel.c_str(); }

  /// 1 while the stream runs.
  int GetStreaming();
  /// The sample clock now, seconds (see AudioPlayer::ClockFrame).
  double GetStreamClock();
  int GetRendersSubmitted();
  int GetRendersStarted();
  int GetRendersDropped();
  int GetStreamUnderruns();
  /// Seconds mixed but not yet heard: at most StreamQueuedPeriods periods.
  double GetStreamQueuedTime();
  /// The id of the last render handed to the stream (0: none).
  int GetLastRenderId() const { return static_cast<int>(this->LastRenderId); }
  /// The key struck last by StreamNote (-1: none).
  int GetStruckKey() const { return this->StruckKey; }
  /// Fills `log` with the records of the latest renders: Id, EventFrame, SubmitFrame,
  /// StartFrame, OutputFrame, Frames, Dropped, Label; field data ClockRate (frames per second
  /// of EventFrame and OutputFrame) and StreamRate (of SubmitFrame, StartFrame, Frames).
  void GetRenderLog(vtkTable* log);
  /// "loopback-realtime" only: what it rendered so far, 2 components (left, right).
  void GetCapture(vtkFloatArray* samples);
  void ClearCapture();
  ///@}

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkSonicAudioPlayer();
  ~vtkSonicAudioPlayer() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

private:
  vtkSonicAudioPlayer(const vtkSonicAudioPlayer&) = delete;
  void operator=(const vtkSonicAudioPlayer&) = delete;

  bool Fail(const std::string& message);
  bool EnsureDevice(double rate);
  bool LoadTable();
  /// The input table, its producer updated first (nullptr: none).
  vtkTable* InputTable();
  /// Plays synthesised mono `samples` at `rate` in place of the table (the next Play loads the
  /// table again); `channels` names them in GetChannels().
  bool PlaySamples(const std::vector<float>& samples, double rate, const std::string& channels);
  /// The device name to open: Device, else $SONICVOLUME_AUDIO_DEVICE.
  std::string DeviceToOpen() const;
  /// Starts the stream at `rate` if it is not running at that rate.
  bool EnsureStream(double rate);
  /// Hands samples to the stream (mono when `right` is empty), with the event and label.
  bool SubmitToStream(const std::vector<float>& left, const std::vector<float>& right,
    double rate, std::int64_t notBefore = 0);
  /// $SONICVOLUME_AUDIO_CAPTURE: writes the capture and the render log when the device closes.
  void WriteCaptureFiles();
  /// Output 0 holds `frames` interleaved stereo frames as columns Left, Right.
  void SetAudioOutput(const float* frames, vtkIdType count, double rate);

  std::string Device;
  std::vector<int> NoteKeys;
  double NoteDuration = 0.6;
  double NoteA4Frequency = 440.0;
  int Loop = 0;
  double Gain = 1.0;
  std::string Channels;
  std::string LastError;
  std::string DeviceNameCache;
  int LoopbackFrames = 4800;
  int StreamPeriod = 256;
  int StreamQueuedPeriods = 3;
  double CrossfadeTime = 0.01;
  double StreamStart = 0.0;
  double StreamLength = -1.0;
  double PreviewDuration = 0.5;
  int StreamNoteKey = -1;
  double StreamNoteDuration = 1.0;
  double StrikeInterval = 0.05;
  std::string StreamLabel;
  double EventFrame = -1.0;
  double EventClock = 0.0;
  std::uint64_t LastRenderId = 0;
  int StruckKey = -1;
  std::uint64_t StruckId = 0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
