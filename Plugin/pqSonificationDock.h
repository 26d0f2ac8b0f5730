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
class vtkSMProxy;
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
  /// an enclosing widget, needing horizontal scrolling, a label or button narrower than its
  /// text, or a list whose rows run past its right edge). Read by the GUI test GUI.DockSectionsReachable through a QtTesting check.
  Q_PROPERTY(QString unreachableControls READ unreachableControls)
  /// "agree" when every key of the piano legend has the colour the view's MIDIKey lookup
  /// table gives that key, else the keys that differ. For the GUI tests.
  Q_PROPERTY(QString pianoMatchesLegend READ pianoMatchesLegend)
  /// "all in view", or the status lines with a message that lie outside the visible part of
  /// the dock (scrolled away). For the GUI tests.
  Q_PROPERTY(QString messagesInView READ messagesInView)
  /// True when Play, Pause and Stop lie in the visible part of the dock. For the GUI tests.
  Q_PROPERTY(bool transportButtonsInView READ transportButtonsInView)
  /// Whether the active ray's line widget (the Properties panel's Show Line) is shown.
  Q_PROPERTY(bool rayLineShown READ rayLineShown)
  /// The array the selected ray sonifies (its Scalars), "" without a ray. For the GUI tests.
  Q_PROPERTY(QString selectedRayScalars READ selectedRayScalars)
  /// The opacity of the selected ray's input in the active view (-1: not shown there). For
  /// the GUI tests.
  Q_PROPERTY(double selectedRayInputOpacity READ selectedRayInputOpacity)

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
  QString pianoMatchesLegend() const;
  QString messagesInView() const;
  bool transportButtonsInView() const;
  bool rayLineShown() const;
  QString selectedRayScalars() const;
  double selectedRayInputOpacity() const;

protected Q_SLOTS:
  void refreshRayList();
  void onActiveSourceChanged(pqPipelineSource* source);
  void onRaySelectionChanged();
  void onRayItemChanged(QListWidgetItem* item);
  void onParallelSettingsChanged();
  /// Refreshes the piano legend once the current event is done (coalesced).
  void refreshLegend();
  void onPianoKey(int midi);
  /// The MIDIKey lookup table changed (the legend set, a user's edit): recolour the piano.
  void onLookupTableModified();
  /// A property of the selected ray changed (undo, redo, the Properties panel, Python):
  /// refreshes the list and fields once the change is done.
  void onRayPropertyModified();
  /// The session was reset (or disconnected): clears every result and message of the dock.
  void resetForNewSession();

private:
  /// When a dock of the same side of the main window opens next to this one (e.g. the Color
  /// Map Editor), gives it at least half the height instead of the sliver Qt leaves it.
  void yieldToDocks();
  /// Bottom docks (Output Messages, ...) run under this dock instead of beside it, so they
  /// never squeeze it below its usable width or widen the window.
  void keepWidthBesideBottomDocks();
  void hostPanels();
  void connectActions();
  void selectInList(pqPipelineSource* ray);
  /// The Rays section's status: `text` (an action's result) and the selected ray's errors.
  void showRayStatus(const QString& text);
  /// A panel's status line: `text`, scrolled into the visible part of the dock when not empty.
  void showStatusInView(QLabel* label, const QString& text);
  /// The session's MIDIKey lookup table (nullptr without a ray).
  static vtkSMProxy* keyLookupTable(pqPipelineSource* ray);
  void refreshLegendNow();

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
  vtkNew<vtkEventQtSlotConnect> LookupTableObserver;
  bool RefreshQueued = false;
  bool LegendQueued = false;
  QString RayActionText;
  bool Updating = false;
};

#endif
