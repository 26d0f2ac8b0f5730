// The "Transport" section of the Sonification dock: Play, Pause, Stop, Loop, Gain, the
// selected ray's scan duration, the position heard, "listen at the camera", and stepping
// through the modes of the selected ray. It chooses the audible rays (solo, mute) and hands
// them to pqSonificationTransport, which plays through the AudioPlayer proxy.
#ifndef pqTransportPanel_h
#define pqTransportPanel_h

#include <QGroupBox>
#include <QList>

#include <functional>

class pqPipelineSource;
class pqSonificationTransport;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

class pqTransportPanel : public QGroupBox
{
  Q_OBJECT
public:
  /// `rays` lists the dock's rays; `selected` gives the selected one.
  pqTransportPanel(pqSonificationTransport* transport,
    std::function<QList<pqPipelineSource*>()> rays, std::function<pqPipelineSource*()> selected,
    QWidget* parent = nullptr);

  /// Keyboard-only use, application-wide on `window`: Ctrl+Shift+P play/pause, Ctrl+Shift+S
  /// stop, Ctrl+Shift+Right/Left next/previous mode.
  void installShortcuts(QWidget* window);

public Q_SLOTS:
  /// Plays every audible ray (muted left out, solo respected) with a cursor.
  void play();
  void pause();
  void stop();
  /// Steps the cursor to the next (+1) or previous (-1) mode of the selected ray and plays it.
  void stepMode(int direction);
  /// The selected ray changed (nullptr: none): shows its Total Duration, restarts stepping.
  void setRay(pqPipelineSource* ray);

Q_SIGNALS:
  void status(const QString& text);

private Q_SLOTS:
  void onDurationChanged();
  void onTransportStateChanged();

private:
  /// Puts the listener of the spatialised rays at the active view's camera (position, focal
  /// direction, view-up) through their explicit listener properties.
  void listenAtCamera(const QList<pqPipelineSource*>& rays);

  pqSonificationTransport* Transport;
  std::function<QList<pqPipelineSource*>()> Rays;
  std::function<pqPipelineSource*()> Selected;
  QPushButton* PlayButton = nullptr;
  QPushButton* PauseButton = nullptr;
  QPushButton* StopButton = nullptr;
  QCheckBox* Loop = nullptr;
  QCheckBox* ListenAtCamera = nullptr;
  QSlider* Gain = nullptr;
  QDoubleSpinBox* Duration = nullptr;
  QLabel* PositionLabel = nullptr;
  int CurrentMode = -1;
  bool Updating = false;
};

#endif
