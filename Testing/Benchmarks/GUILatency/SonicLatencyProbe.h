// The GUI benchmark's latency probe (see SonicLatencyProbe.cxx): preloaded into the real
// ParaView client, it times what a user waits for after each action of a QtTesting script.
#ifndef SonicLatencyProbe_h
#define SonicLatencyProbe_h

#include <QElapsedTimer>
#include <QObject>
#include <QSet>
#include <QString>

#include <memory>

class QFile;
class pqView;
class vtkObject;
class vtkRenderWindow;

class SonicLatencyProbe : public QObject
{
  Q_OBJECT
public:
  explicit SonicLatencyProbe(const QString& logFile);
  ~SonicLatencyProbe() override;

  /// Hooks the test player, the views and the dock's transport once ParaView is up; false
  /// while it is not (then call again later).
  bool connectToParaView();

public Q_SLOTS:
  void onEventAboutToBePlayed(const QString& object, const QString& command, const QString& arguments);
  void onEventPlayed(const QString& object, const QString& command, const QString& arguments);
  /// The dock's transport: the player's position while it plays.
  void onPosition(double seconds);
  void watchView(pqView* view);
  /// Writes the current window's line.
  void flush();

private:
  struct Window
  {
    QString label;
    qint64 start = -1;
    qint64 played = -1;
    qint64 lastRender = -1;
    qint64 firstSound = -1;
    int renders = 0;
    double cpuStart = 0.0;  // process CPU seconds (all threads) at the start
    double cpuAtView = -1.0; // ... at the end of the last render
    double cpuAtSound = -1.0; // ... at the first sound
  };
  static void OnRenderEnd(vtkObject*, unsigned long, void* client, void*);
  static bool IsWait(const QString& command);
  static double ProcessCpuSeconds();
  void watchTransport();
  double msSinceStart(qint64 t) const;

  QElapsedTimer Clock;
  std::unique_ptr<QFile> Log;
  Window Current;
  QString NextLabel;
  QSet<vtkRenderWindow*> Watched;
};

#endif
