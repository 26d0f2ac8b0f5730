// Client-side playback for the Sonification dock, through the session's AudioPlayer proxy
// (vtkSonicAudioPlayer, XML/SonicPlayback.xml), the same player pvpython's sonicvolume.play()
// uses: one way to play. It fetches the audio of the rays to the client (ParaView's DataMover,
// so it works in client-server too), mixes the audible rays, hands the table to the player and
// drives it with proxy commands (Play, Pause, Stop, Seek, PlayNotes) and properties (Loop,
// Gain, NoteKeys), reading Position/Playing/LastError back. A cursor moves along the ray in
// the render view in step with what is heard: from the audio's field data ScanEntry (t = 0)
// to ScanExit (t = ScanDuration), at the player's Position. Also plays notes (the piano, a
// matched pattern) through the player's PlayNotes, and single modes (keyboard stepping) on the
// player's live stream.
#ifndef pqSonificationTransport_h
#define pqSonificationTransport_h

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>
#include <QVector>

#include "vtkSmartPointer.h"

class pqPipelineSource;
class pqRenderView;
class pqServer;
class vtkActor;
class vtkDataObject;
class vtkSMProxy;
class vtkSphereSource;
class vtkTable;

class pqSonificationTransport : public QObject
{
  Q_OBJECT
public:
  explicit pqSonificationTransport(QObject* parent = nullptr);
  ~pqSonificationTransport() override;

  /// The AudioPlayer proxy of the active session (created on first use, not registered, so
  /// state files do not hold it); nullptr without a session or the plugin's XML.
  vtkSMProxy* player();
  QString errorString() const { return this->Error; }
  bool isPlaying();
  /// True after pause() until play() or stop(): there is audio to resume or stop.
  bool isPaused() const { return this->Paused; }
  /// The key of the first played ray's mode sounding now (-1: none), from its Modes table.
  int soundingKey() const { return this->SoundingKey; }

  /// The rays to hear together (muted ones already left out by the caller); the cursor
  /// follows the first.
  bool play(const QList<pqPipelineSource*>& rays, bool loop, double gain);
  void pause();
  /// Continues paused audio where it was paused (or seeked to).
  bool resume();
  void stop();
  void setLoop(bool loop);
  void setGain(double gain);
  /// Seconds into the current audio (the player's Position).
  double position();
  /// Moves the cursor (and the player, when it has audio) to `seconds` into the scan, e.g.
  /// when the animation time is scrubbed.
  void seek(double seconds);
  /// Reads where `ray`'s sound source goes and its modes without playing it, so that seek()
  /// can place the cursor; false (errorString()) when it has no audio.
  bool cue(pqPipelineSource* ray);
  /// Seconds the first played ray's scan lasts (0 before any play).
  double scanSeconds() const { return this->HasScan ? this->ScanSeconds : 0.0; }

  /// One short note at `midi` (A4 = `a4`), e.g. a piano key.
  bool playNote(int midi, double a4 = 440.0) { return this->playNotes({ midi }, 0.6, a4); }
  /// Notes one after the other, `seconds` each (e.g. a matched pattern): the player's
  /// PlayNotes.
  bool playNotes(const QVector<int>& keys, double seconds, double a4 = 440.0);
  /// Mode `index` of `ray`: streams its part of the ray's audio (its onset for its duration,
  /// crossfaded from the step before) and puts the cursor there. Returns a description
  /// "E4 at (x, y, z), 1.20 s" for the dock, or "" on failure.
  QString playMode(pqPipelineSource* ray, int index);
  int numberOfModes(pqPipelineSource* ray) const;

  /// Fetches output `port` of `source` to the client (rank 0's piece, where the filters
  /// gather their results). The caller owns a reference.
  static vtkTable* fetchTable(pqPipelineSource* source, int port);
  /// The degree thresholds of `ray`'s mapping (MIDI_Thresholds of its modal segments, output
  /// 1: one more than there are degrees), for the piano legend's value ranges; empty if none.
  /// The ray's pipeline is not updated (the legend refreshes when its data was updated).
  static QVector<double> fetchThresholds(pqPipelineSource* ray);

Q_SIGNALS:
  void positionChanged(double seconds);
  void stateChanged();
  /// The key sounding now changed (-1: none): for the piano legend to light it.
  void soundingKeyChanged(int midi);

private Q_SLOTS:
  void tick();
  void forgetPlayer(pqServer* server);

private:
  /// Output `port` of `source` on the client (rank 0's piece); the caller owns a reference.
  /// `update`: bring the pipeline up to date first (which announces dataUpdated: not from a
  /// slot of that signal).
  static vtkDataObject* fetchData(pqPipelineSource* source, int port, bool update);
  /// Invokes a command of the player; false (and Error = its LastError) when it failed.
  bool command(const char* name);
  /// Takes ScanEntry/ScanExit/ScanDuration from an audio table; false when it has none.
  bool readScan(vtkTable* audio);
  void placeCursor(double seconds);
  void showCursor(bool show);
  /// Keeps the onsets, durations and keys of `ray`'s Modes table, for soundingKey().
  void readModes(pqPipelineSource* ray);
  /// Sets the sounding key to the mode heard at `seconds` (-1 past the modes).
  void updateSoundingKey(double seconds);
  void setSoundingKey(int midi);

  vtkSmartPointer<vtkSMProxy> Player;
  QString Error;
  QTimer Timer;
  double Gain = 1.0;    // given to the player when it is created
  int Step = 0;         // counts mode steps (a newer one takes the sounding key over)
  bool Paused = false;
  int SoundingKey = -1;
  QVector<double> ModeOnsets, ModeEnds;
  QVector<int> ModeKeys;
  // The first ray's sound source: from Entry (t = 0) to Exit (t = ScanSeconds).
  bool HasScan = false;
  double Entry[3] = { 0, 0, 0 };
  double Exit[3] = { 0, 0, 0 };
  double ScanSeconds = 0.0;
  QPointer<pqRenderView> View;
  vtkActor* Cursor = nullptr;
  vtkSphereSource* CursorSource = nullptr;
};

#endif
