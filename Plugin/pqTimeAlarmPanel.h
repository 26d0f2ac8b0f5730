// The "Time" section of the Sonification dock, for data with time steps: the alarms of a
// Temporal Sonification (the steps whose change from the previous or the reference step
// crossed its alarm threshold, read from its AlarmTimesInfo information property, so it works
// in client-server too) in a list where a click moves ParaView's animation to that step; and
// background mode, "Sound while animating": while the user plays or scrubs the animation,
// each new time plays the audible rays again (the Transport section's Play, so their audio at
// that time), after the AudioPlayer's alarm cue when the time enters an alarmed step. The
// player streams on its own thread and the cue's end is awaited with a timer, so nothing
// blocks the GUI. The layout is pqTimeAlarmPanel.ui.
#ifndef pqTimeAlarmPanel_h
#define pqTimeAlarmPanel_h

#include "pqPipelineSource.h" // for QPointer<pqPipelineSource>

#include <QGroupBox>
#include <QPointer>
#include <QTimer>
#include <QVector>

#include <memory>

class pqSonificationTransport;
class pqTransportPanel;
class QListWidgetItem;

namespace Ui
{
class pqTimeAlarmPanel;
}

class pqTimeAlarmPanel : public QGroupBox
{
  Q_OBJECT
public:
  /// `transportPanel` plays the audible rays; `transport` owns the AudioPlayer (the cue).
  pqTimeAlarmPanel(pqSonificationTransport* transport, pqTransportPanel* transportPanel,
    QWidget* parent = nullptr);
  ~pqTimeAlarmPanel() override;

  static bool isTemporalSonification(pqPipelineSource* source);
  /// The Temporal Sonification whose alarms are listed: the active one, else the one listed
  /// last, else the first in the pipeline (nullptr: none).
  pqPipelineSource* temporalSonification() const { return this->Source; }

public Q_SLOTS:
  /// Reads the alarms again (after an update of the filter, a new or removed source, another
  /// active source).
  void refresh();

Q_SIGNALS:
  void status(const QString& text);

private Q_SLOTS:
  void onAlarmChosen(QListWidgetItem* item);
  void onAnimationTime(double time);
  /// Background mode's step, queued after a time change: the cue (if due), then the rays.
  void replay();

private:
  void followAnimationScene();
  /// The index of the time step shown at `time` (the last step at or before it), -1 if the
  /// animation has no time steps.
  static int stepAt(double time);
  /// Plays the AudioPlayer's alarm cue; its length in seconds, or -1 (status) on failure.
  double playAlarmCue();

  pqSonificationTransport* Transport;
  pqTransportPanel* TransportPanel;
  std::unique_ptr<Ui::pqTimeAlarmPanel> Ui;
  QPointer<pqPipelineSource> Source;
  QVector<double> AlarmTimes;
  QTimer ReplayTimer; // coalesces time changes; then waits for the cue's end
  double PendingTime = 0.0;
  bool CueDone = false;
  int LastStepHeard = -1;
  bool Updating = false;
};

#endif
