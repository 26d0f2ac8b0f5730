// The dock's symmetry section: two rays, or one ray and its mirror image or rotation, played
// as a pair through a Symmetry Probe (left ear / right ear), with their difference in cents;
// the probe's two rays are shown in the view. The layout is pqSymmetryPanel.ui.
#ifndef pqSymmetryPanel_h
#define pqSymmetryPanel_h

#include <QGroupBox>
#include <QPointer>

#include <functional>
#include <memory>

class pqPipelineSource;
class pqSonificationTransport;

namespace Ui
{
class pqSymmetryPanel;
}

class pqSymmetryPanel : public QGroupBox
{
  Q_OBJECT
public:
  /// `rays` lists the dock's rays; `selected` gives the selected one.
  pqSymmetryPanel(pqSonificationTransport* transport,
    std::function<QList<pqPipelineSource*>()> rays, std::function<pqPipelineSource*()> selected,
    QWidget* parent = nullptr);
  ~pqSymmetryPanel() override;

public Q_SLOTS:
  /// Builds (or updates) the probe for the chosen pair, shows the difference and plays it.
  void playPair();
  /// Refreshes the lists of rays for "Two rays" (also done whenever rays come and go).
  void refreshRays();
  /// Forgets the probe and its summary: the session was reset.
  void clear();

Q_SIGNALS:
  void status(const QString& text);

private Q_SLOTS:
  /// Enables only the controls that apply to the chosen pair, and Play pair when it can act.
  void updateEnabledState();
  void showProbeRays(bool show);
  /// The probe's summary, marked stale when a ray of the pair moved since it was compared,
  /// "—" when there is no probe.
  void showSummary();

private:
  /// The end points of `ray` (Point1, Point2).
  static void RayPoints(pqPipelineSource* ray, double points[6]);

  pqSonificationTransport* Transport;
  std::function<QList<pqPipelineSource*>()> Rays;
  std::function<pqPipelineSource*()> Selected;
  std::unique_ptr<Ui::pqSymmetryPanel> Ui;
  QPointer<pqPipelineSource> Probe;
  // The rays the probe compared, and where they were then.
  QPointer<pqPipelineSource> PairRays[2];
  double PairPoints[2][6] = { { 0, 0, 0, 0, 0, 0 }, { 0, 0, 0, 0, 0, 0 } };
};

#endif
