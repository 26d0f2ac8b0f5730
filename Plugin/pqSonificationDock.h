// The "Sonification" dock: scan rays and the piano legend, with the transport
// (pqTransportPanel), note-pattern queries (pqNoteQueryPanel) and the symmetry probe
// (pqSymmetryPanel) as their own panels. It only drives proxies (so state files and
// Python trace record what it does) and calls client-side playback.
#ifndef pqSonificationDock_h
#define pqSonificationDock_h

#include <QDockWidget>
#include <QPointer>

class pqPipelineSource;
class pqPropertyWidget;
class pqPianoKeyboardWidget;
class pqSonificationTransport;
class pqNoteQueryPanel;
class pqTransportPanel;
class QListWidget;
class QListWidgetItem;
class QLabel;
class QPushButton;
class QSpinBox;
class QDoubleSpinBox;
class QVBoxLayout;
class vtkSMProxy;

class pqSonificationDock : public QDockWidget
{
  Q_OBJECT
  typedef QDockWidget Superclass;

public:
  explicit pqSonificationDock(QWidget* parent = nullptr)
    : pqSonificationDock(QString("Sonification"), parent)
  {
  }
  pqSonificationDock(const QString& title, QWidget* parent = nullptr,
    Qt::WindowFlags flags = Qt::WindowFlags());
  ~pqSonificationDock() override;

  /// The ray selected in the list (nullptr if none).
  pqPipelineSource* selectedRay() const;

public Q_SLOTS:
  /// Creates a Ray Sonification on the active source (one click) and selects it.
  void createRay();
  /// Removes the selected ray.
  void removeRay();
  /// Snaps the selected ray to an axis (0, 1, 2) through the view's focal point, spanning
  /// the data; axis 3 = along the view direction through the focal point.
  void snapRay(int axis);

protected Q_SLOTS:
  void refreshRayList();
  void onRaySelectionChanged();
  void onRayItemChanged(QListWidgetItem* item);
  void onLineWidgetChanged();
  void onParallelSettingsChanged();
  void refreshLegend();
  void onPianoKey(int midi);

private:
  QWidget* buildRaysSection();
  QWidget* buildLegendSection();
  void showLineWidget(pqPipelineSource* ray);
  void applyAndRender(pqPipelineSource* ray);

  QListWidget* RayList = nullptr;
  QVBoxLayout* LineWidgetHolder = nullptr;
  QPointer<pqPropertyWidget> LineWidget;
  QSpinBox* NumberOfRays = nullptr;
  QDoubleSpinBox* Sweep[3] = { nullptr, nullptr, nullptr };
  QSpinBox* MatrixColumns = nullptr;
  pqPianoKeyboardWidget* Piano = nullptr;
  QLabel* Status = nullptr;
  pqSonificationTransport* Transport = nullptr;
  pqNoteQueryPanel* Query = nullptr;
  pqTransportPanel* TransportPanel = nullptr;
  bool Updating = false;
};

#endif
