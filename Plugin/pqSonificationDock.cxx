#include "pqSonificationDock.h"
#include "ui_pqSonificationDock.h"

#include "pqLiveSoundPanel.h"
#include "pqNoteQueryPanel.h"
#include "pqPianoKeyboardWidget.h"
#include "pqSonicKeyLegendBehavior.h"
#include "pqSonificationLiveLine.h"
#include "pqSonificationPointer.h"
#include "pqSonificationRayActions.h"
#include "pqSonificationRayMessages.h"
#include "pqSonificationScrub.h"
#include "pqSonificationTransport.h"
#include "pqSymmetryPanel.h"
#include "pqTimeAlarmPanel.h"
#include "pqTransportPanel.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"

#include "vtkCommand.h"
#include "vtkEventQtSlotConnect.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMTrace.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkScalarsToColors.h"

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QMainWindow>
#include <QRadioButton>
#include <QScrollBar>
#include <QSlider>
#include <QToolButton>
#include <QPointer>
#include <QTimer>
#include <QWheelEvent>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace
{
using RayActions = pqSonificationRayActions;

pqPipelineSource* RayOf(QListWidgetItem* item)
{
  auto* source = reinterpret_cast<pqPipelineSource*>(item->data(Qt::UserRole).value<quintptr>());
  return RayActions::allRays().contains(source) ? source : nullptr;
}

void SetStatus(QLabel* label, const QString& text)
{
  label->setText(text);
  label->setVisible(!text.isEmpty());
}

// Spin boxes, combo boxes and sliders change their value under the mouse wheel: inside a
// scrolled dock that turns scrolling into edits. Unless the control has the keyboard focus
// (clicked or tabbed to), the wheel scrolls the dock instead. Lists keep the wheel only while
// they can scroll themselves (Qt hands it on at their ends).
class WheelToScrollArea : public QObject
{
public:
  WheelToScrollArea(QAbstractScrollArea* area)
    : QObject(area)
    , Area(area)
  {
  }
  bool eventFilter(QObject* watched, QEvent* event) override
  {
    auto* widget = qobject_cast<QWidget*>(watched);
    if (event->type() == QEvent::Wheel && widget && !widget->hasFocus())
    {
      QCoreApplication::sendEvent(this->Area->verticalScrollBar(), event);
      return true;
    }
    return false;
  }

private:
  QAbstractScrollArea* Area;
};

} // namespace

pqSonificationDock::pqSonificationDock(const QString& title, QWidget* parent, Qt::WindowFlags flags)
  : Superclass(title, parent, flags)
  , Ui(new Ui::pqSonificationDock())
{
  this->setWindowTitle(tr("Sonification"));
  auto* contents = new QWidget(this);
  this->Ui->setupUi(contents);
  this->setWidget(contents);
  for (auto* label : { this->Ui->RayStatus, this->Ui->LegendStatus, this->Ui->TransportStatus,
         this->Ui->LiveStatus, this->Ui->TimeStatus, this->Ui->QueryStatus, this->Ui->SymmetryStatus })
  {
    SetStatus(label, QString());
  }
  // Collapsible sections, as the Properties panel's.
  const std::pair<pqExpanderButton*, QWidget*> sections[] = { { this->Ui->RaysHeader, this->Ui->RaysSection },
    { this->Ui->LegendHeader, this->Ui->LegendSection },
    { this->Ui->TransportHeader, this->Ui->TransportSection },
    { this->Ui->LiveHeader, this->Ui->LiveSection },
    { this->Ui->TimeHeader, this->Ui->TimeSection },
    { this->Ui->QueryHeader, this->Ui->QuerySection },
    { this->Ui->SymmetryHeader, this->Ui->SymmetrySection } };
  for (const auto& section : sections)
  {
    QObject::connect(section.first, &pqExpanderButton::toggled, section.second, &QWidget::setVisible);
  }

  this->Transport = new pqSonificationTransport(this);
  this->Actions = new pqSonificationRayActions([this]() { return this->selectedRay(); }, this);
  this->Messages = new pqSonificationRayMessages(this);
  auto* liveLine = new pqSonificationLiveLine(this);
  this->Scrub = new pqSonificationScrub(this->Transport, this);
  this->Scrub->follow(liveLine);
  this->Pointer = new pqSonificationPointer(this->Transport, [this]() { return this->selectedRay(); }, this);
  this->hostPanels();
  this->connectActions();

  for (auto* field : { this->Ui->Sweep0, this->Ui->Sweep1, this->Ui->Sweep2 })
  {
    QObject::connect(field, &pqDoubleLineEdit::textChangedAndEditingFinished, this,
      &pqSonificationDock::onParallelSettingsChanged);
  }
  QObject::connect(this->Ui->NumberOfRays, &QSpinBox::editingFinished, this,
    &pqSonificationDock::onParallelSettingsChanged);
  QObject::connect(this->Ui->MatrixColumns, &QSpinBox::editingFinished, this,
    &pqSonificationDock::onParallelSettingsChanged);
  QObject::connect(this->Ui->RayList, &QListWidget::itemSelectionChanged, this,
    &pqSonificationDock::onRaySelectionChanged);
  QObject::connect(this->Ui->RayList, &QListWidget::itemChanged, this, &pqSonificationDock::onRayItemChanged);

  auto* wheel = new WheelToScrollArea(this->Ui->Scroll);
  for (QWidget* w : this->Ui->Body->findChildren<QWidget*>())
  {
    if (auto* combo = qobject_cast<QComboBox*>(w))
    {
      // A combo box as wide as its longest choice would widen the dock: elide instead (the
      // open list shows the choices in full).
      combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
      combo->setMinimumContentsLength(6);
    }
    if (qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w) || qobject_cast<QSlider*>(w))
    {
      w->setFocusPolicy(Qt::StrongFocus);
      w->installEventFilter(wheel);
    }
  }

  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::sourceAdded, this, &pqSonificationDock::refreshRayList);
  QObject::connect(model, &pqServerManagerModel::sourceRemoved, this, [this](pqPipelineSource*) {
    // The model still lists the source while it announces its removal: refresh afterwards.
    QMetaObject::invokeMethod(this, "refreshRayList", Qt::QueuedConnection);
  });
  // Queued: a rename from the list itself arrives inside the list's itemChanged.
  QObject::connect(model, &pqServerManagerModel::nameChanged, this, &pqSonificationDock::refreshRayList,
    Qt::QueuedConnection);
  QObject::connect(model, &pqServerManagerModel::dataUpdated, this, [this](pqPipelineSource* s) {
    if (s == this->selectedRay())
    {
      this->refreshLegend();
    }
  });
  QObject::connect(this->Messages, &pqSonificationRayMessages::changed, this, [this](pqPipelineSource* ray) {
    if (ray == this->selectedRay())
    {
      this->showRayStatus(this->RayActionText);
    }
  });
  // Edit > Reset Session (or a disconnect): nothing the dock showed holds any more.
  QObject::connect(model, &pqServerManagerModel::serverRemoved, this, &pqSonificationDock::resetForNewSession);
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::sourceChanged, this,
    &pqSonificationDock::onActiveSourceChanged);
  QObject::connect(liveLine, &pqSonificationLiveLine::rayMoved, this, [this]() {
    this->RayActionText.clear();
    this->onRaySelectionChanged();
  });
  this->refreshRayList();
  this->yieldToDocks();
  this->keepWidthBesideBottomDocks();
}

pqSonificationDock::~pqSonificationDock() = default;

void pqSonificationDock::resetForNewSession()
{
  this->Query->clear();
  this->Symmetry->clear();
  this->RayActionText.clear();
  for (auto* label : { this->Ui->RayStatus, this->Ui->LegendStatus, this->Ui->TransportStatus,
         this->Ui->TimeStatus, this->Ui->QueryStatus, this->Ui->SymmetryStatus })
  {
    SetStatus(label, QString());
  }
  this->Ui->PianoKeyboard->setHighlightedKey(-1);
  this->refreshRayList();
}

void pqSonificationDock::hostPanels()
{
  auto rays = &RayActions::allRays;
  auto selected = [this]() { return this->selectedRay(); };
  QObject::connect(this->Ui->PianoKeyboard, &pqPianoKeyboardWidget::keyClicked, this, &pqSonificationDock::onPianoKey);
  QObject::connect(this->Transport, &pqSonificationTransport::soundingKeyChanged,
    this->Ui->PianoKeyboard, &pqPianoKeyboardWidget::setSoundingKey);
  this->TransportPanel = new pqTransportPanel(this->Transport, rays, selected, this->Ui->TransportSection);
  this->TransportPanel->installShortcuts(this->parentWidget() ? this->parentWidget() : this);
  this->TimeAlarms = new pqTimeAlarmPanel(this->Transport, this->TransportPanel, this->Ui->TimeSection);
  this->Query = new pqNoteQueryPanel(this->Transport, this->Ui->QuerySection);
  this->LivePanel = new pqLiveSoundPanel(this->Scrub, this->Pointer, this->Ui->LiveSection);
  QObject::connect(this->Pointer, &pqSonificationPointer::keyChanged, this->Ui->PianoKeyboard,
    &pqPianoKeyboardWidget::setSoundingKey);
  for (QAction* action : { this->Scrub->toggleAction(), this->Pointer->toggleAction() })
  {
    // Application-wide, also while the dock floats (they are in the Sonification menu too).
    if (this->parentWidget())
    {
      this->parentWidget()->addAction(action);
    }
  }
  this->Symmetry = new pqSymmetryPanel(this->Transport, rays, selected, this->Ui->SymmetrySection);
  const std::pair<QWidget*, QWidget*> hosted[] = { { this->TransportPanel, this->Ui->TransportSection },
    { this->LivePanel, this->Ui->LiveSection },
    { this->TimeAlarms, this->Ui->TimeSection }, { this->Query, this->Ui->QuerySection }, { this->Symmetry, this->Ui->SymmetrySection } };
  for (const auto& host : hosted)
  {
    // The section's header already names the panel: no second frame and title.
    if (auto* box = qobject_cast<QGroupBox*>(host.first))
    {
      box->setTitle(QString());
      box->setFlat(true);
    }
    static_cast<QVBoxLayout*>(host.second->layout())->insertWidget(0, host.first);
  }
  // The transport's messages (no audio device, the mode stepped to) right under the Play and
  // stepping rows, where the user acted: at the section's foot they were below the visible
  // part of the dock at the default window size.
  static_cast<QVBoxLayout*>(this->TransportPanel->layout())->insertWidget(2, this->Ui->TransportStatus);
  QObject::connect(this->TransportPanel, &pqTransportPanel::status, this,
    [this](const QString& text) { this->showStatusInView(this->Ui->TransportStatus, text); });
  QObject::connect(this->LivePanel, &pqLiveSoundPanel::status, this,
    [this](const QString& text) { SetStatus(this->Ui->LiveStatus, text); });
  QObject::connect(this->TimeAlarms, &pqTimeAlarmPanel::status, this,
    [this](const QString& text) { SetStatus(this->Ui->TimeStatus, text); });
  QObject::connect(this->Query, &pqNoteQueryPanel::status, this,
    [this](const QString& text) { this->showStatusInView(this->Ui->QueryStatus, text); });
  QObject::connect(this->Symmetry, &pqSymmetryPanel::status, this,
    [this](const QString& text) { this->showStatusInView(this->Ui->SymmetryStatus, text); });
}

void pqSonificationDock::showStatusInView(QLabel* label, const QString& text)
{
  SetStatus(label, text);
  if (!text.isEmpty())
  {
    // Scrolled into view once laid out: a message the user cannot see does not tell anything.
    QPointer<QLabel> guarded(label);
    QTimer::singleShot(0, this, [this, guarded]() {
      if (guarded && guarded->isVisible())
      {
        this->Ui->Scroll->ensureWidgetVisible(guarded, 0, 4);
      }
    });
  }
}

void pqSonificationDock::connectActions()
{
  // The buttons show and trigger the menu's actions (text, tool tip, enabled, checked).
  this->Ui->NewRay->setDefaultAction(this->Actions->newRay());
  this->Ui->RemoveRay->setDefaultAction(this->Actions->removeRay());
  this->Ui->SoloRay->setDefaultAction(this->Actions->solo());
  QToolButton* snaps[4] = { this->Ui->SnapX, this->Ui->SnapY, this->Ui->SnapZ, this->Ui->SnapView };
  for (int axis = 0; axis < 4; ++axis)
  {
    snaps[axis]->setDefaultAction(this->Actions->snap(axis));
  }
  QObject::connect(this->Actions, &pqSonificationRayActions::status, this, &pqSonificationDock::showRayStatus);
  QObject::connect(this->Actions, &pqSonificationRayActions::raysChanged, this, &pqSonificationDock::refreshRayList);
}

pqPipelineSource* pqSonificationDock::selectedRay() const
{
  const QList<QListWidgetItem*> items = this->Ui->RayList->selectedItems();
  return items.isEmpty() ? nullptr : RayOf(items[0]);
}

void pqSonificationDock::selectInList(pqPipelineSource* ray)
{
  this->Updating = true;
  this->Ui->RayList->clearSelection();
  for (int i = 0; i < this->Ui->RayList->count(); ++i)
  {
    QListWidgetItem* item = this->Ui->RayList->item(i);
    if (ray && RayOf(item) == ray)
    {
      item->setSelected(true);
      this->Ui->RayList->setCurrentItem(item);
    }
  }
  this->Updating = false;
}

void pqSonificationDock::refreshRayList()
{
  this->Updating = true;
  this->Ui->RayList->clear();
  for (pqPipelineSource* ray : RayActions::allRays())
  {
    vtkSMProxy* proxy = ray->getProxy();
    const bool solo = vtkSMPropertyHelper(proxy, "Solo").GetAsInt() != 0;
    auto* item = new QListWidgetItem(ray->getSMName(), this->Ui->RayList);
    item->setData(Qt::UserRole, QVariant::fromValue(reinterpret_cast<quintptr>(ray)));
    item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
    // Checked = audible; the Muted property of the proxy holds it.
    item->setCheckState(vtkSMPropertyHelper(proxy, "Muted").GetAsInt() ? Qt::Unchecked : Qt::Checked);
    item->setToolTip(solo ? tr("Solo: only solo rays are played") : tr("Uncheck to mute"));
    QFont font = item->font();
    font.setBold(solo);
    item->setFont(font);
  }
  this->Updating = false;
  // The dock's selection is the active source when that is a ray, and nothing otherwise.
  pqPipelineSource* active = pqActiveObjects::instance().activeSource();
  this->selectInList(RayActions::isRay(active) ? active : nullptr);
  this->onRaySelectionChanged();
}

void pqSonificationDock::onActiveSourceChanged(pqPipelineSource* source)
{
  pqPipelineSource* ray = RayActions::isRay(source) ? source : nullptr;
  if (ray != this->selectedRay())
  {
    this->RayActionText.clear();
    this->selectInList(ray);
    this->onRaySelectionChanged();
  }
}

void pqSonificationDock::onRayItemChanged(QListWidgetItem* item)
{
  pqPipelineSource* ray = item && !this->Updating ? RayOf(item) : nullptr;
  if (!ray)
  {
    return;
  }
  vtkSMProxy* proxy = ray->getProxy();
  const int muted = item->checkState() == Qt::Checked ? 0 : 1;
  if (vtkSMPropertyHelper(proxy, "Muted").GetAsInt() != muted)
  {
    SCOPED_UNDO_SET(muted ? tr("Mute %1").arg(ray->getSMName()) : tr("Unmute %1").arg(ray->getSMName()));
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
    vtkSMPropertyHelper(proxy, "Muted").Set(muted);
    proxy->UpdateVTKObjects();
  }
  if (item->text() != ray->getSMName() && !item->text().isEmpty())
  {
    SCOPED_UNDO_SET(tr("Rename %1").arg(ray->getSMName()));
    ray->rename(item->text());
  }
}

void pqSonificationDock::onRaySelectionChanged()
{
  if (this->Updating)
  {
    return;
  }
  pqPipelineSource* ray = this->selectedRay();
  if (ray && ray != pqActiveObjects::instance().activeSource())
  {
    // Selecting in the dock selects in the Pipeline Browser (and shows the ray's properties
    // and line widget in the Properties panel).
    this->RayActionText.clear();
    pqActiveObjects::instance().setActiveSource(ray);
  }
  this->RayObserver->Disconnect();
  if (ray)
  {
    this->RayObserver->Connect(ray->getProxy(), vtkCommand::PropertyModifiedEvent, this,
      SLOT(onRayPropertyModified()));
  }
  this->Updating = true;
  const bool has = ray != nullptr;
  QWidget* fields[] = { this->Ui->NumberOfRays, this->Ui->MatrixColumns, this->Ui->Sweep0,
    this->Ui->Sweep1, this->Ui->Sweep2 };
  for (QWidget* field : fields)
  {
    field->setEnabled(has);
  }
  if (ray)
  {
    vtkSMProxy* proxy = ray->getProxy();
    this->Ui->NumberOfRays->setValue(vtkSMPropertyHelper(proxy, "NumberOfRays").GetAsInt());
    this->Ui->MatrixColumns->setValue(vtkSMPropertyHelper(proxy, "MatrixColumns").GetAsInt());
    pqDoubleLineEdit* sweep[3] = { this->Ui->Sweep0, this->Ui->Sweep1, this->Ui->Sweep2 };
    for (int a = 0; a < 3; ++a)
    {
      sweep[a]->setText(QString::number(vtkSMPropertyHelper(proxy, "SweepVector").GetAsDouble(a), 'g', 17));
    }
  }
  this->TransportPanel->setRay(ray);
  this->Updating = false;
  this->Actions->updateEnabledState();
  this->showRayStatus(this->RayActionText);
  this->refreshLegend();
}

void pqSonificationDock::onRayPropertyModified()
{
  // Queued and coalesced: the change may come from this dock's own handlers (e.g. a list
  // item's check box), which must not see their list rebuilt under them.
  if (!this->RefreshQueued)
  {
    this->RefreshQueued = true;
    QMetaObject::invokeMethod(this, [this]() {
      this->RefreshQueued = false;
      this->refreshRayList();
    }, Qt::QueuedConnection);
  }
}

void pqSonificationDock::showRayStatus(const QString& text)
{
  this->RayActionText = text;
  QStringList lines;
  if (!text.isEmpty())
  {
    lines.push_back(text);
  }
  if (pqPipelineSource* ray = this->selectedRay())
  {
    const QString messages = this->Messages->messages(ray);
    if (!messages.isEmpty())
    {
      lines.push_back(tr("%1: %2").arg(ray->getSMName(), messages));
    }
  }
  SetStatus(this->Ui->RayStatus, lines.join('\n'));
}

void pqSonificationDock::onParallelSettingsChanged()
{
  pqPipelineSource* ray = this->selectedRay();
  if (!ray || this->Updating)
  {
    return;
  }
  vtkSMProxy* proxy = ray->getProxy();
  const double sweep[3] = { this->Ui->Sweep0->text().toDouble(), this->Ui->Sweep1->text().toDouble(),
    this->Ui->Sweep2->text().toDouble() };
  const int rays = this->Ui->NumberOfRays->value();
  const int columns = this->Ui->MatrixColumns->value();
  vtkSMPropertyHelper sweepHelper(proxy, "SweepVector");
  if (vtkSMPropertyHelper(proxy, "NumberOfRays").GetAsInt() == rays &&
    vtkSMPropertyHelper(proxy, "MatrixColumns").GetAsInt() == columns &&
    sweepHelper.GetAsDouble(0) == sweep[0] && sweepHelper.GetAsDouble(1) == sweep[1] &&
    sweepHelper.GetAsDouble(2) == sweep[2])
  {
    return; // focus left a field without a change: no undo step, no update
  }
  {
    SCOPED_UNDO_SET(tr("Parallel Rays of %1").arg(ray->getSMName()));
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
    vtkSMPropertyHelper(proxy, "NumberOfRays").Set(rays);
    vtkSMPropertyHelper(proxy, "MatrixColumns").Set(columns);
    sweepHelper.Set(sweep, 3);
    proxy->UpdateVTKObjects();
  }
  RayActions::applyRay(ray);
}

vtkSMProxy* pqSonificationDock::keyLookupTable(pqPipelineSource* ray)
{
  vtkNew<vtkSMTransferFunctionManager> manager;
  return ray ? manager->GetColorTransferFunction("MIDIKey", ray->getProxy()->GetSessionProxyManager())
             : nullptr;
}

void pqSonificationDock::refreshLegend()
{
  // Coalesced: a New Ray, an Apply or a selection asks several times in one turn of the event
  // loop (each asks the server for the ray's thresholds).
  if (!this->LegendQueued)
  {
    this->LegendQueued = true;
    QMetaObject::invokeMethod(this, [this]() {
      this->LegendQueued = false;
      this->refreshLegendNow();
    }, Qt::QueuedConnection);
  }
}

void pqSonificationDock::refreshLegendNow()
{
  QVector<pqPianoKeyboardWidget::Key> keys;
  pqPipelineSource* ray = this->selectedRay();
  vtkSMProxy* lut = keyLookupTable(ray);
  if (ray)
  {
    vtkSMProxy* proxy = ray->getProxy();
    proxy->UpdatePropertyInformation();
    const QStringList items =
      QString(vtkSMPropertyHelper(proxy, "LegendAnnotations").GetAsString()).split(';');
    std::vector<int> midi;
    for (int i = 0; i + 1 < items.size(); i += 2)
    {
      midi.push_back(items[i].toInt());
    }
    // The view's note legend: the lookup table's colours once it names these notes (the user
    // may have edited them), else the colours the legend is about to get, so the piano never
    // shows another colour map (ParaView's default blue-white-red) in between.
    const bool legend = pqSonicKeyLegendBehavior::namesNotes(lut, midi);
    auto* colors = legend ? vtkScalarsToColors::SafeDownCast(lut->GetClientSideObject()) : nullptr;
    for (int i = 0; i + 1 < items.size(); i += 2)
    {
      pqPianoKeyboardWidget::Key key;
      key.midi = items[i].toInt();
      key.name = items[i + 1];
      if (colors)
      {
        double rgb[3];
        colors->GetColor(key.midi, rgb);
        key.color = QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
      }
      else
      {
        key.color = pqSonicKeyLegendBehavior::noteColor(i / 2, midi.size(), key.name.toStdString());
      }
      keys.push_back(key);
    }
  }
  // Follow the lookup table: the legend set after this, or a user's colour edits.
  this->LookupTableObserver->Disconnect();
  if (lut)
  {
    this->LookupTableObserver->Connect(lut, vtkCommand::PropertyModifiedEvent, this,
      SLOT(onLookupTableModified()));
  }
  this->Ui->PianoKeyboard->setKeys(keys);
  this->Ui->PianoKeyboard->setValueRanges(
    ray ? pqSonificationTransport::fetchThresholds(ray) : QVector<double>());
}

void pqSonificationDock::onLookupTableModified()
{
  this->refreshLegend(); // coalesced: a new legend sets several properties
}

void pqSonificationDock::onPianoKey(int midi)
{
  this->Ui->PianoKeyboard->setHighlightedKey(midi);
  if (this->Query->pianoInputEnabled())
  {
    this->Query->appendKey(midi);
  }
  SetStatus(this->Ui->LegendStatus,
    this->Transport->playNote(midi) ? QString() : this->Transport->errorString());
}
