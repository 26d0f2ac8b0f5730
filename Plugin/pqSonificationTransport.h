// Client-side playback for the Sonification dock: fetches the audio of the rays to the client
// (ParaView's DataMover, so it works in client-server too), mixes the audible rays, plays them
// through OpenAL (sonicvolume::AudioPlayer), and moves a cursor along the ray in the render
// view in step with what is heard. Also plays single notes (the piano) and single modes (the
// keyboard stepping).
#ifndef pqSonificationTransport_h
#define pqSonificationTransport_h

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>
#include <QVector>

#include <memory>

class pqPipelineSource;
class pqRenderView;
class vtkActor;
class vtkSphereSource;
class vtkTable;
namespace sonicvolume
{
class AudioPlayer;
}

class pqSonificationTransport : public QObject
{
  Q_OBJECT
public:
  explicit pqSonificationTransport(QObject* parent = nullptr);
  ~pqSonificationTransport() override;

  /// Opens the default device once; false (and errorString()) when there is none.
  bool ensureDevice();
  QString errorString() const { return this->Error; }
  bool isPlaying() const;

  /// The rays to hear together (muted ones already left out by the caller); the cursor
  /// follows the first.
  bool play(const QList<pqPipelineSource*>& rays, bool loop, double gain);
  void pause();
  void stop();
  void setLoop(bool loop);
  void setGain(double gain);
  /// Seconds into the current audio.
  double position() const;

  /// One short note at `midi` (A4 = `a4`), e.g. a piano key.
  bool playNote(int midi, double a4 = 440.0) { return this->playNotes({ midi }, 0.6, a4); }
  /// Notes one after the other, `seconds` each (e.g. a matched pattern).
  bool playNotes(const QVector<int>& keys, double seconds, double a4 = 440.0);
  /// Mode `index` of `ray`: seeks to its onset, plays its duration, puts the cursor there.
  /// Returns a description "E4 at (x, y, z), 1.20 s" for the dock, or "" on failure.
  QString playMode(pqPipelineSource* ray, int index);
  int numberOfModes(pqPipelineSource* ray) const;

  /// Fetches output `port` of `source` to the client (rank 0's piece, where the filters
  /// gather their results). The caller owns a reference.
  static vtkTable* fetchTable(pqPipelineSource* source, int port);

Q_SIGNALS:
  void positionChanged(double seconds);
  void stateChanged();

private Q_SLOTS:
  void tick();

private:
  void placeCursor(double fraction);
  void showCursor(bool show);

  std::unique_ptr<sonicvolume::AudioPlayer> Player;
  bool DeviceTried = false;
  QString Error;
  QTimer Timer;
  double StopAt = -1.0; // stop when a single mode has been heard
  // Where the first ray's scan enters and leaves the data, and how long its audio lasts.
  double Entry[3] = { 0, 0, 0 };
  double Exit[3] = { 0, 0, 0 };
  double ScanSeconds = 0.0;
  QPointer<pqRenderView> View;
  vtkActor* Cursor = nullptr;
  vtkSphereSource* CursorSource = nullptr;
};

#endif
