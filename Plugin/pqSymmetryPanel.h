// The dock's symmetry section: two rays, or one ray and its mirror image or rotation, played
// as a pair through a Symmetry Probe (left ear / right ear), with their difference in cents.
#ifndef pqSymmetryPanel_h
#define pqSymmetryPanel_h

#include <QGroupBox>
#include <QPointer>

#include <functional>

class pqPipelineSource;
class pqSonificationTransport;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

class pqSymmetryPanel : public QGroupBox
{
  Q_OBJECT
public:
  /// `rays` lists the dock's rays; `selected` gives the selected one.
  pqSymmetryPanel(pqSonificationTransport* transport,
    std::function<QList<pqPipelineSource*>()> rays, std::function<pqPipelineSource*()> selected,
    QWidget* parent = nullptr);

public Q_SLOTS:
  /// Builds (or updates) the probe for the chosen pair, shows the difference and plays it.
  void playPair();
  /// Refreshes the lists of rays for "Two rays".
  void refreshRays();

Q_SIGNALS:
  void status(const QString& text);

private:
  pqSonificationTransport* Transport;
  std::function<QList<pqPipelineSource*>()> Rays;
  std::function<pqPipelineSource*()> Selected;
  QComboBox* Mode = nullptr;
  QComboBox* RayB = nullptr;
  QComboBox* Axis = nullptr;
  QDoubleSpinBox* Angle = nullptr;
  QLabel* Result = nullptr;
  QPointer<pqPipelineSource> Probe;
};

#endif
