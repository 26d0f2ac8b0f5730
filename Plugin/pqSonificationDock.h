// The "Sonification" dock: seven collapsible sections in a vertical scroll area
// (pqSonificationDock.ui): Rays (the scan rays, their actions and the parallel-ray settings),
// the piano Legend, Transport (pqTransportPanel), Live sound (pqLiveSoundPanel: sound while a
// ray is dragged, pqSonificationScrub, and at the pointer, pqSonificationPointer), Time (pqTimeAlarmPanel: a Temporal
// Sonification's alarms, sound while animating), note-pattern Query (pqNoteQueryPanel) and
// Symmetry (pqSymmetryPanel). It only drives proxies (so state files, undo and Python trace
// record what it does) and calls client-side playback.
//
// One truth for the ray: the ray selected in the dock is ParaView's active source when that
// is a ray (selecting either selects the other); its line widget is the Properties panel's,
// and dragging it applies the ray at once (pqSonificationLiveLine).
#ifndef pqSonificationDock_h
#define pqSonificationDock_h

#include <QDockWidget>

#include "vtkNew.h"

#include <memory>

class pqLiveSoundPanel;
class pqNoteQueryPanel;
class pqPipelineSource;
class pqSonificationRayActions;
class pqSonificationPointer;
class pqSonificationRayMessages;
class pqSonificationScrub;
class pqSonificationTransport;
class pqSymmetryPanel;
class pqTimeAlarmPanel;
class pqTransportPanel;
class QLabel;
class vtkEventQtSlotConnect;
class QListWidgetItem;
namespace Ui
{
class pqSonificationDock;
}

class pqSonificationDock : public QDockWidget
{
  Q_OBJECT
  typedef QDockWidget Superclass;
  /// "all reachable", or the names of the visible controls the dock clips or cuts (outside
  /// an enclosing widget, needing horizontal scrolling, or a label or button narrower than
  /// its text). Read by the GUI test GUI.DockSectionsReachable through a QtTesting check.
  Q_PROPERTY(QString unreachableControls READ unreachableControls)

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

  QString unreachableControls() const;

protected Q_SLOTS:
  void refreshRayList();
  void onActiveSourceChanged(pqPipelineSource* source);
  void onRaySelectionChanged();
  void onRayItemChanged(QListWidgetItem* item);
  void onParallelSettingsChanged();
  void refreshLegend();
  void onPianoKey(int midi);
  /// A property of the selected ray changed (undo, redo, the Properties panel, Python):
  /// refreshes the list and fields once the change is done.
  void onRayPropertyModified();

private:
  /// When a dock of the same side of the main window opens next to this one (e.g. the Color
  /// Map Editor), gives it at least half the height instead of the sliver Qt leaves it.
  void yieldToDocks();
  void hostPanels();
  void connectActions();
  void selectInList(pqPipelineSource* ray);
  /// The Rays section's status: `text` (an action's result) and the selected ray's errors.
  void showRayStatus(const QString& text);

  std::unique_ptr<Ui::pqSonificationDock> Ui;
  pqSonificationRayActions* Actions = nullptr;
  pqSonificationRayMessages* Messages = nullptr;
  pqSonificationTransport* Transport = nullptr;
  pqTransportPanel* TransportPanel = nullptr;
  pqSonificationScrub* Scrub = nullptr;
  pqSonificationPointer* Pointer = nullptr;
  pqLiveSoundPanel* LivePanel = nullptr;
  pqTimeAlarmPanel* TimeAlarms = nullptr;
  pqNoteQueryPanel* Query = nullptr;
  pqSymmetryPanel* Symmetry = nullptr;
  vtkNew<vtkEventQtSlotConnect> RayObserver;
  bool RefreshQueued = false;
  QString RayActionText;
  bool Updating = false;
};

#endif
