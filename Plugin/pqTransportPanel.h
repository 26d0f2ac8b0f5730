// The "Transport" section of the Sonification dock: Play, Pause, Stop, Loop, Gain, the
// selected ray's scan duration, the position heard, "listen at the camera", and stepping
// through the modes of the selected ray. It chooses the audible rays (solo, mute) and hands
// them to pqSonificationTransport, which plays through the AudioPlayer proxy. Its commands
// are QActions in the Sonification menu's "Transport" section (so Tools > Customize
// Shortcuts lists and rebinds them); the layout is pqTransportPanel.ui.
#ifndef pqTransportPanel_h
#define pqTransportPanel_h

#include <QGroupBox>
#include <QList>

#include <functional>
#include <memory>

class pqPipelineSource;
class pqSonificationTransport;
class QAction;

namespace Ui
{
class pqTransportPanel;
}

class pqTransportPanel : public QGroupBox
{
  Q_OBJECT
public:
  /// `rays` lists the dock's rays; `selected` gives the selected one.
  pqTransportPanel(pqSonificationTransport* transport,
    std::function<QList<pqPipelineSource*>()> rays, std::function<pqPipelineSource*()> selected,
    QWidget* parent = nullptr);
  ~pqTransportPanel() override;

  /// Makes the transport actions (Ctrl+Shift+P play/pause, Ctrl+Shift+S stop,
  /// Ctrl+Shift+Right/Left next/previous mode by default) work application-wide, also while
  /// the dock floats, by adding them to `window`. They are in the Sonification menu anyway.
  void installShortcuts(QWidget* window);

  /// The actions, in menu order: Play/Pause, Stop, Next mode, Previous mode.
  QList<QAction*> transportActions() const;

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
  /// Enables each button and action only when it can act.
  void updateEnabledState();
  /// The animation time moved: while nothing plays, the cursor follows it.
  void onAnimationTime(double time);

private:
  /// Puts the listener of the spatialised rays at the active view's camera (position, focal
  /// direction, view-up) through their explicit listener properties.
  void listenAtCamera(const QList<pqPipelineSource*>& rays);
  /// The rays that would play: the soloed ones if any, else every ray that is not muted; the
  /// selected ray first.
  QList<pqPipelineSource*> audibleRays() const;
  void followAnimationScene();

  pqSonificationTransport* Transport;
  std::function<QList<pqPipelineSource*>()> Rays;
  std::function<pqPipelineSource*()> Selected;
  std::unique_ptr<Ui::pqTransportPanel> Ui;
  QAction* PlayPauseAction = nullptr;
  QAction* StopAction = nullptr;
  QAction* NextModeAction = nullptr;
  QAction* PreviousModeAction = nullptr;
  int CurrentMode = -1;
  bool Updating = false;
};

#endif
