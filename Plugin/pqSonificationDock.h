// The "Sonification" dock: scan rays, the piano legend and (as the parts land) transport,
// note-pattern queries and the symmetry probe. It only drives proxies (so state files and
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
class QCheckBox;
class QSlider;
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

  /// Transport: plays every audible ray (muted left out, solo respected) with a cursor.
  void play();
  void pause();
  void stop();
  /// Steps the cursor to the next (+1) or previous (-1) mode of the selected ray and plays it.
  void stepMode(int direction);

protected Q_SLOTS:
  void refreshRayList();
  void onRaySelectionChanged();
  void onRayItemChanged(QListWidgetItem* item);
  void onLineWidgetChanged();
  void onParallelSettingsChanged();
  void refreshLegend();
  void onPianoKey(int midi);
  void onDurationChanged();
  void onTransportStateChanged();

private:
  QWidget* buildRaysSection();
  QWidget* buildLegendSection();
  QWidget* buildTransportSection();
  void showLineWidget(pqPipelineSource* ray);
  void applyAndRender(pqPipelineSource* ray);
  /// Puts the listener of the spatialised rays at the active view's camera (position, focal
  /// direction, view-up) through their explicit listener properties.
  void listenAtCamera(const QList<pqPipelineSource*>& rays);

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
