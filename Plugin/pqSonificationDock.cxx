#include "pqSonificationDock.h"

#include "pqPianoKeyboardWidget.h"
#include "pqSonificationTransport.h"
#include "pqNoteQueryPanel.h"
#include "pqSymmetryPanel.h"
#include "pqTransportPanel.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDeleteReaction.h"
#include "pqLinePropertyWidget.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineFilter.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "pqView.h"

#include "vtkCamera.h"
#include "vtkPVDataInformation.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyGroup.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkScalarsToColors.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace
{
bool IsRay(pqPipelineSource* source)
{
  return source && source->getProxy() &&
    QString(source->getProxy()->GetXMLName()) == "RaySonification";
}

// A scroll area that asks for a modest width, so the dock opens beside the render view
// without squeezing it (the line widget's help text would otherwise ask for ~500 px).
class CompactScrollArea : public QScrollArea
{
public:
  using QScrollArea::QScrollArea;
  QSize sizeHint() const override { return QSize(340, QScrollArea::sizeHint().height()); }
};

pqPipelineSource* InputOf(pqPipelineSource* source)
{
  auto* filter = qobject_cast<pqPipelineFilter*>(source);
  return filter ? filter->getInput(0) : nullptr;
}

QList<pqPipelineSource*> AllRays()
{
  QList<pqPipelineSource*> rays;
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (pqPipelineSource* source : model->findItems<pqPipelineSource*>())
  {
    if (IsRay(source))
    {
      rays.push_back(source);
    }
  }
  return rays;
}
} // namespace

pqSonificationDock::pqSonificationDock(const QString& title, QWidget* parent, Qt::WindowFlags flags)
  : Superclass(title, parent, flags)
{
  this->setWindowTitle(tr("Sonification"));
  auto* scroll = new CompactScrollArea(this);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setObjectName("Scroll");
  scroll->setWidgetResizable(true);
  auto* body = new QWidget(scroll);
  body->setObjectName("Body");
  auto* layout = new QVBoxLayout(body);
  this->Transport = new pqSonificationTransport(this);
  layout->addWidget(this->buildRaysSection());
  this->TransportPanel = new pqTransportPanel(this->Transport, &AllRays, [this]() { return this->selectedRay(); }, body);
  this->TransportPanel->installShortcuts(this->parentWidget() ? this->parentWidget() : this);
  layout->addWidget(this->TransportPanel);
  layout->addWidget(this->buildLegendSection());
  this->Query = new pqNoteQueryPanel(this->Transport, body);
  layout->addWidget(this->Query);
  auto* symmetry = new pqSymmetryPanel(this->Transport, &AllRays, [this]() { return this->selectedRay(); }, body);
  layout->addWidget(symmetry);
  this->Status = new QLabel(body);
  this->Status->setObjectName("Status");
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);
  QObject::connect(this->TransportPanel, &pqTransportPanel::status, this->Status, &QLabel::setText);
  QObject::connect(this->Query, &pqNoteQueryPanel::status, this->Status, &QLabel::setText);
  QObject::connect(symmetry, &pqSymmetryPanel::status, this->Status, &QLabel::setText);
  layout->addStretch(1);
  scroll->setWidget(body);
  this->setWidget(scroll);

  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::sourceAdded, this, &pqSonificationDock::refreshRayList);
  QObject::connect(model, &pqServerManagerModel::sourceRemoved, this, [this](pqPipelineSource*) {
    // The model still lists the source while it announces its removal: refresh afterwards.
    QMetaObject::invokeMethod(this, "refreshRayList", Qt::QueuedConnection);
  });
  QObject::connect(model, &pqServerManagerModel::nameChanged, this, &pqSonificationDock::refreshRayList);
  QObject::connect(model, &pqServerManagerModel::dataUpdated, this, [this](pqPipelineSource* s) {
    if (s == this->selectedRay())
    {
      this->refreshLegend();
    }
  });
  this->refreshRayList();
}

pqSonificationDock::~pqSonificationDock() = default;

QWidget* pqSonificationDock::buildRaysSection()
{
  auto* box = new QGroupBox(tr("Scan rays"));
  box->setObjectName("ScanRays");
  auto* layout = new QVBoxLayout(box);

  auto* buttons = new QHBoxLayout();
  auto* add = new QPushButton(tr("New Ray"), box);
  add->setObjectName("NewRay");
  add->setToolTip(tr("Create a Ray Sonification on the active source (Ctrl+Shift+R)"));
  add->setShortcut(QKeySequence(tr("Ctrl+Shift+R")));
  auto* remove = new QPushButton(tr("Remove"), box);
  remove->setObjectName("RemoveRay");
  auto* solo = new QPushButton(tr("Solo"), box);
  solo->setObjectName("SoloRay");
  solo->setToolTip(tr("Toggle solo for the selected ray: when any ray is solo, only solo rays play"));
  buttons->addWidget(add);
  buttons->addWidget(remove);
  buttons->addWidget(solo);
  QObject::connect(solo, &QPushButton::clicked, this, [this]() {
    if (pqPipelineSource* ray = this->selectedRay())
    {
      vtkSMPropertyHelper helper(ray->getProxy(), "Solo");
      helper.Set(helper.GetAsInt() ? 0 : 1);
      ray->getProxy()->UpdateVTKObjects();
      this->refreshRayList();
    }
  });
  layout->addLayout(buttons);
  QObject::connect(add, &QPushButton::clicked, this, &pqSonificationDock::createRay);
  QObject::connect(remove, &QPushButton::clicked, this, &pqSonificationDock::removeRay);

  this->RayList = new QListWidget(box);
  this->RayList->setObjectName("RayList");
  this->RayList->setToolTip(tr("Double-click to rename."));
  this->RayList->setMaximumHeight(110);
  layout->addWidget(this->RayList);
  QObject::connect(this->RayList, &QListWidget::itemSelectionChanged, this,
    &pqSonificationDock::onRaySelectionChanged);
  QObject::connect(
    this->RayList, &QListWidget::itemChanged, this, &pqSonificationDock::onRayItemChanged);

  auto* snap = new QHBoxLayout();
  const char* labels[4] = { "X", "Y", "Z", "View" };
  const char* tips[4] = { "Along X through the focal point", "Along Y through the focal point",
    "Along Z through the focal point", "Along the view direction through the focal point" };
  for (int axis = 0; axis < 4; ++axis)
  {
    auto* b = new QPushButton(tr(labels[axis]), box);
    b->setObjectName(QString("Snap%1").arg(labels[axis]));
    b->setToolTip(tr(tips[axis]));
    QObject::connect(b, &QPushButton::clicked, this, [this, axis]() { this->snapRay(axis); });
    snap->addWidget(b);
  }
  layout->addLayout(snap);

  // The interactive line widget of the selected ray lives here.
  this->LineWidgetHolder = new QVBoxLayout();
  layout->addLayout(this->LineWidgetHolder);

  auto* parallel = new QGroupBox(tr("Parallel rays (sound matrix)"), box);
  parallel->setObjectName("ParallelRays");
  auto* form = new QFormLayout(parallel);
  this->NumberOfRays = new QSpinBox(parallel);
  this->NumberOfRays->setObjectName("NumberOfRays");
  this->NumberOfRays->setRange(1, 4096);
  form->addRow(tr("Rays"), this->NumberOfRays);
  auto* sweep = new QHBoxLayout();
  for (int a = 0; a < 3; ++a)
  {
    this->Sweep[a] = new QDoubleSpinBox(parallel);
    this->Sweep[a]->setObjectName(QString("Sweep%1").arg(a));
    this->Sweep[a]->setRange(-1e9, 1e9);
    this->Sweep[a]->setDecimals(4);
    sweep->addWidget(this->Sweep[a]);
    QObject::connect(this->Sweep[a], &QDoubleSpinBox::editingFinished, this,
      &pqSonificationDock::onParallelSettingsChanged);
  }
  form->addRow(tr("Sweep"), sweep);
  this->MatrixColumns = new QSpinBox(parallel);
  this->MatrixColumns->setObjectName("MatrixColumns");
  this->MatrixColumns->setRange(1, 65536);
  form->addRow(tr("Columns"), this->MatrixColumns);
  QObject::connect(this->NumberOfRays, &QSpinBox::editingFinished, this,
    &pqSonificationDock::onParallelSettingsChanged);
  QObject::connect(this->MatrixColumns, &QSpinBox::editingFinished, this,
    &pqSonificationDock::onParallelSettingsChanged);
  layout->addWidget(parallel);
  return box;
}

QWidget* pqSonificationDock::buildLegendSection()
{
  auto* box = new QGroupBox(tr("Piano legend"));
  box->setObjectName("PianoLegend");
  auto* layout = new QVBoxLayout(box);
  this->Piano = new pqPianoKeyboardWidget(box);
  layout->addWidget(this->Piano);
  QObject::connect(this->Piano, &pqPianoKeyboardWidget::keyClicked, this, &pqSonificationDock::onPianoKey);
  QObject::connect(this->Transport, &pqSonificationTransport::soundingKeyChanged, this->Piano,
    &pqPianoKeyboardWidget::setSoundingKey);
  return box;
}

pqPipelineSource* pqSonificationDock::selectedRay() const
{
  const QList<QListWidgetItem*> items = this->RayList->selectedItems();
  if (items.isEmpty())
  {
    return nullptr;
  }
  auto* source = reinterpret_cast<pqPipelineSource*>(items[0]->data(Qt::UserRole).value<quintptr>());
  return AllRays().contains(source) ? source : nullptr;
}

void pqSonificationDock::refreshRayList()
{
  pqPipelineSource* selected = this->selectedRay();
  this->Updating = true;
  this->RayList->clear();
  for (pqPipelineSource* ray : AllRays())
  {
    vtkSMProxy* proxy = ray->getProxy();
    const bool solo = vtkSMPropertyHelper(proxy, "Solo").GetAsInt() != 0;
    auto* item = new QListWidgetItem(ray->getSMName(), this->RayList);
    item->setData(Qt::UserRole, QVariant::fromValue(reinterpret_cast<quintptr>(ray)));
    item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
    // Checked = audible; the Muted property of the proxy holds it.
    item->setCheckState(vtkSMPropertyHelper(proxy, "Muted").GetAsInt() ? Qt::Unchecked : Qt::Checked);
    item->setToolTip(solo ? tr("Solo: only solo rays are played") : tr("Uncheck to mute"));
    QFont font = item->font();
    font.setBold(solo);
    item->setFont(font);
    if (ray == selected)
    {
      item->setSelected(true);
    }
  }
  if (this->RayList->selectedItems().isEmpty() && this->RayList->count() > 0)
  {
    this->RayList->item(this->RayList->count() - 1)->setSelected(true);
  }
  this->Updating = false;
  this->onRaySelectionChanged();
}

void pqSonificationDock::onRayItemChanged(QListWidgetItem* item)
{
  if (this->Updating || !item)
  {
    return;
  }
  auto* ray = reinterpret_cast<pqPipelineSource*>(item->data(Qt::UserRole).value<quintptr>());
  if (!AllRays().contains(ray))
  {
    return;
  }
  const int muted = item->checkState() == Qt::Checked ? 0 : 1;
  if (vtkSMPropertyHelper(ray->getProxy(), "Muted").GetAsInt() != muted)
  {
    vtkSMPropertyHelper(ray->getProxy(), "Muted").Set(muted);
    ray->getProxy()->UpdateVTKObjects();
  }
  if (item->text() != ray->getSMName() && !item->text().isEmpty())
  {
    ray->rename(item->text());
  }
}

void pqSonificationDock::createRay()
{
  pqPipelineSource* input = pqActiveObjects::instance().activeSource();
  if (IsRay(input))
  {
    input = InputOf(input);
  }
  if (!input)
  {
    this->Status->setText(tr("Select a source with a scalar field first."));
    return;
  }
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  pqPipelineSource* ray = builder->createFilter("filters", "RaySonification", input);
  if (!ray)
  {
    this->Status->setText(tr("Could not create a Ray Sonification (is the plugin loaded?)."));
    return;
  }
  ray->rename(QString("Ray %1").arg(AllRays().size()));
  // One click: apply at once and show the ray's modal segments in the active view.
  ray->getProxy()->UpdateVTKObjects();
  ray->updatePipeline();
  ray->setModifiedState(pqProxy::UNMODIFIED);
  if (pqView* view = pqActiveObjects::instance().activeView())
  {
    vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
    controller->Show(vtkSMSourceProxy::SafeDownCast(ray->getProxy()), 1, view->getViewProxy());
    view->render();
  }
  this->refreshRayList();
  for (int i = 0; i < this->RayList->count(); ++i)
  {
    QListWidgetItem* item = this->RayList->item(i);
    item->setSelected(item->data(Qt::UserRole).value<quintptr>() == reinterpret_cast<quintptr>(ray));
  }
  this->Status->setText(tr("%1 created on %2.").arg(ray->getSMName(), input->getSMName()));
}

void pqSonificationDock::removeRay()
{
  if (pqPipelineSource* ray = this->selectedRay())
  {
    delete this->LineWidget;
    QSet<pqProxy*> sources;
    sources.insert(ray);
    pqDeleteReaction::deleteSources(sources);
  }
}

void pqSonificationDock::onRaySelectionChanged()
{
  if (this->Updating)
  {
    return;
  }
  pqPipelineSource* ray = this->selectedRay();
  this->showLineWidget(ray);
  this->Updating = true;
  const bool has = ray != nullptr;
  this->NumberOfRays->setEnabled(has);
  this->MatrixColumns->setEnabled(has);
  for (auto* s : this->Sweep)
  {
    s->setEnabled(has);
  }
  if (ray)
  {
    vtkSMProxy* proxy = ray->getProxy();
    this->NumberOfRays->setValue(vtkSMPropertyHelper(proxy, "NumberOfRays").GetAsInt());
    this->MatrixColumns->setValue(vtkSMPropertyHelper(proxy, "MatrixColumns").GetAsInt());
    for (int a = 0; a < 3; ++a)
    {
      this->Sweep[a]->setValue(vtkSMPropertyHelper(proxy, "SweepVector").GetAsDouble(a));
    }
  }
  this->TransportPanel->setRay(ray);
  this->Updating = false;
  this->refreshLegend();
}

void pqSonificationDock::showLineWidget(pqPipelineSource* ray)
{
  delete this->LineWidget;
  if (!ray)
  {
    return;
  }
  vtkSMProxy* proxy = ray->getProxy();
  for (size_t g = 0; g < proxy->GetNumberOfPropertyGroups(); ++g)
  {
    vtkSMPropertyGroup* group = proxy->GetPropertyGroup(g);
    if (group->GetPanelWidget() && QString(group->GetPanelWidget()) == "InteractiveLine")
    {
      auto* widget = new pqLinePropertyWidget(proxy, group, this);
      widget->setObjectName("LineWidget");
      this->LineWidgetHolder->addWidget(widget);
      widget->setView(pqActiveObjects::instance().activeView());
      widget->select();
      QObject::connect(widget, &pqPropertyWidget::changeFinished, this,
        &pqSonificationDock::onLineWidgetChanged);
      QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::viewChanged, widget,
        &pqPropertyWidget::setView);
      this->LineWidget = widget;
      return;
    }
  }
}

void pqSonificationDock::applyAndRender(pqPipelineSource* ray)
{
  ray->getProxy()->UpdateVTKObjects();
  ray->updatePipeline();
  ray->setModifiedState(pqProxy::UNMODIFIED);
  if (pqView* view = pqActiveObjects::instance().activeView())
  {
    view->render();
  }
}

void pqSonificationDock::onLineWidgetChanged()
{
  pqPipelineSource* ray = this->selectedRay();
  if (ray && this->LineWidget)
  {
    // The widget edits unchecked values; push them, so dragging updates the ray live.
    this->LineWidget->apply();
    this->applyAndRender(ray);
  }
}

void pqSonificationDock::onParallelSettingsChanged()
{
  pqPipelineSource* ray = this->selectedRay();
  if (!ray || this->Updating)
  {
    return;
  }
  vtkSMProxy* proxy = ray->getProxy();
  vtkSMPropertyHelper(proxy, "NumberOfRays").Set(this->NumberOfRays->value());
  vtkSMPropertyHelper(proxy, "MatrixColumns").Set(this->MatrixColumns->value());
  const double sweep[3] = { this->Sweep[0]->value(), this->Sweep[1]->value(), this->Sweep[2]->value() };
  vtkSMPropertyHelper(proxy, "SweepVector").Set(sweep, 3);
  this->applyAndRender(ray);
}

void pqSonificationDock::snapRay(int axis)
{
  pqPipelineSource* ray = this->selectedRay();
  pqPipelineSource* input = ray ? InputOf(ray) : nullptr;
  auto* view = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  if (!ray || !input || !view)
  {
    this->Status->setText(tr("Select a ray and a render view first."));
    return;
  }
  double bounds[6];
  input->getOutputPort(0)->getDataInformation()->GetBounds(bounds);
  vtkCamera* camera = view->getRenderViewProxy()->GetActiveCamera();
  double focal[3], direction[3] = { 0, 0, 0 };
  camera->GetFocalPoint(focal);
  if (axis < 3)
  {
    direction[axis] = 1.0;
  }
  else
  {
    camera->GetDirectionOfProjection(direction);
  }
  // Span the data: from the focal point back and forth by the bounding diagonal.
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) + (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double half = axis < 3 ? 0.5 * (bounds[2 * axis + 1] - bounds[2 * axis]) : 0.5 * diagonal;
  double p1[3], p2[3];
  for (int a = 0; a < 3; ++a)
  {
    const double center = axis < 3 && a == axis ? 0.5 * (bounds[2 * a] + bounds[2 * a + 1]) : focal[a];
    p1[a] = center - half * direction[a];
    p2[a] = center + half * direction[a];
  }
  vtkSMPropertyHelper(ray->getProxy(), "Point1").Set(p1, 3);
  vtkSMPropertyHelper(ray->getProxy(), "Point2").Set(p2, 3);
  this->applyAndRender(ray);
  if (this->LineWidget)
  {
    this->LineWidget->reset();
  }
}

void pqSonificationDock::refreshLegend()
{
  QVector<pqPianoKeyboardWidget::Key> keys;
  pqPipelineSource* ray = this->selectedRay();
  if (ray)
  {
    vtkSMProxy* proxy = ray->getProxy();
    proxy->UpdatePropertyInformation();
    const QStringList items =
      QString(vtkSMPropertyHelper(proxy, "LegendAnnotations").GetAsString()).split(';');
    vtkNew<vtkSMTransferFunctionManager> manager;
    vtkSMProxy* lut = manager->GetColorTransferFunction("MIDIKey", proxy->GetSessionProxyManager());
    auto* colors = lut ? vtkScalarsToColors::SafeDownCast(lut->GetClientSideObject()) : nullptr;
    for (int i = 0; i + 1 < items.size(); i += 2)
    {
      pqPianoKeyboardWidget::Key key;
      key.midi = items[i].toInt();
      key.name = items[i + 1];
      double rgb[3] = { 0.8, 0.8, 0.8 };
      if (colors)
      {
        colors->GetColor(key.midi, rgb);
      }
      key.color = QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
      keys.push_back(key);
    }
  }
  this->Piano->setKeys(keys);
  this->Piano->setValueRanges(ray ? pqSonificationTransport::fetchThresholds(ray) : QVector<double>());
}

void pqSonificationDock::onPianoKey(int midi)
{
  this->Piano->setHighlightedKey(midi);
  if (this->Query->pianoInputEnabled())
  {
    this->Query->appendKey(midi);
  }
  if (!this->Transport->playNote(midi))
  {
    this->Status->setText(this->Transport->errorString());
  }
}
