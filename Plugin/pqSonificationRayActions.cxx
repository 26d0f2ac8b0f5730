#include "pqSonificationRayActions.h"

#include "pqSonificationMenu.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDeleteReaction.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineFilter.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqView.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"

#include "vtkCamera.h"
#include "vtkPVDataInformation.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMRepresentationProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTrace.h"

#include <QAction>
#include <QSet>

#include <cmath>

namespace
{
pqPipelineSource* InputOf(pqPipelineSource* source)
{
  auto* filter = qobject_cast<pqPipelineFilter*>(source);
  return filter ? filter->getInput(0) : nullptr;
}

QAction* MakeAction(QObject* parent, const char* name, const QString& text, const QString& tip)
{
  auto* action = new QAction(text, parent);
  action->setObjectName(name);
  action->setToolTip(tip);
  action->setStatusTip(tip);
  pqSonificationMenu::addAction("Rays", action);
  return action;
}
} // namespace

pqSonificationRayActions::pqSonificationRayActions(
  std::function<pqPipelineSource*()> selected, QObject* parent)
  : QObject(parent)
  , Selected(std::move(selected))
{
  this->NewRay = MakeAction(this, "actionSonificationNewRay", tr("New Ray"),
    tr("Create a Ray Sonification on the active source, applied and shown at once"));
  this->NewRay->setShortcut(QKeySequence(tr("Ctrl+Shift+R")));
  this->RemoveRay = MakeAction(this, "actionSonificationRemoveRay", tr("Remove Ray"),
    tr("Delete the selected ray (as Edit > Delete does)"));
  this->RemoveRay->setIconText(tr("Remove"));
  this->Solo = MakeAction(this, "actionSonificationSolo", tr("Solo"),
    tr("Solo the selected ray: when any ray is solo, only solo rays play"));
  this->Solo->setCheckable(true);
  const char* names[4] = { "actionSonificationSnapX", "actionSonificationSnapY",
    "actionSonificationSnapZ", "actionSonificationSnapView" };
  const QString texts[4] = { tr("Snap Ray to X"), tr("Snap Ray to Y"), tr("Snap Ray to Z"),
    tr("Snap Ray to View") };
  const QString iconTexts[4] = { tr("X"), tr("Y"), tr("Z"), tr("View") };
  const QString tips[4] = { tr("Put the selected ray along x through the focal point, across the data"),
    tr("Put the selected ray along y through the focal point, across the data"),
    tr("Put the selected ray along z through the focal point, across the data"),
    tr("Put the selected ray along the view direction through the focal point") };
  for (int axis = 0; axis < 4; ++axis)
  {
    this->Snap[axis] = MakeAction(this, names[axis], texts[axis], tips[axis]);
    // The dock's buttons show the icon text, under a row titled "Snap the selected ray along".
    this->Snap[axis]->setIconText(iconTexts[axis]);
    QObject::connect(this->Snap[axis], &QAction::triggered, this, [this, axis]() { this->snapRay(axis); });
  }
  QObject::connect(this->NewRay, &QAction::triggered, this, &pqSonificationRayActions::createRay);
  QObject::connect(this->RemoveRay, &QAction::triggered, this, &pqSonificationRayActions::removeSelectedRay);
  QObject::connect(this->Solo, &QAction::triggered, this, &pqSonificationRayActions::setSolo);

  pqActiveObjects& active = pqActiveObjects::instance();
  QObject::connect(&active, &pqActiveObjects::sourceChanged, this, &pqSonificationRayActions::updateEnabledState);
  QObject::connect(&active, &pqActiveObjects::viewChanged, this, &pqSonificationRayActions::updateEnabledState);
  this->updateEnabledState();
}

bool pqSonificationRayActions::isRay(pqPipelineSource* source)
{
  return source && source->getProxy() &&
    QString(source->getProxy()->GetXMLName()) == "RaySonification";
}

QList<pqPipelineSource*> pqSonificationRayActions::allRays()
{
  QList<pqPipelineSource*> rays;
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (pqPipelineSource* source : model->findItems<pqPipelineSource*>())
  {
    if (isRay(source))
    {
      rays.push_back(source);
    }
  }
  return rays;
}

void pqSonificationRayActions::applyRay(pqPipelineSource* ray)
{
  ray->getProxy()->UpdateVTKObjects();
  ray->updatePipeline();
  if (ray->modifiedState() == pqProxy::UNINITIALIZED)
  {
    ray->setModifiedState(pqProxy::UNMODIFIED);
  }
  ray->renderAllViews();
}

void pqSonificationRayActions::updateEnabledState()
{
  pqPipelineSource* ray = this->Selected();
  pqPipelineSource* active = pqActiveObjects::instance().activeSource();
  const bool canCreate = active && (!isRay(active) || InputOf(active));
  const bool hasView = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  this->NewRay->setEnabled(canCreate);
  this->RemoveRay->setEnabled(ray != nullptr);
  this->Solo->setEnabled(ray != nullptr);
  this->Solo->setChecked(ray && vtkSMPropertyHelper(ray->getProxy(), "Solo").GetAsInt() != 0);
  for (QAction* snap : this->Snap)
  {
    snap->setEnabled(ray && hasView && InputOf(ray));
  }
}

void pqSonificationRayActions::createRay()
{
  pqPipelineSource* input = pqActiveObjects::instance().activeSource();
  if (isRay(input))
  {
    input = InputOf(input);
  }
  if (!input)
  {
    Q_EMIT this->status(tr("Select a source with a scalar field first."));
    return;
  }
  pqPipelineSource* ray = nullptr;
  bool seeThrough = false;
  {
    SCOPED_UNDO_SET(tr("Create Ray"));
    pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
    ray = builder->createFilter("filters", "RaySonification", input);
    if (!ray)
    {
      Q_EMIT this->status(tr("Could not create a Ray Sonification (is the plugin loaded?)."));
      return;
    }
    ray->rename(QString("Ray %1").arg(allRays().size()));
    preferMappedField(ray, input);
    // One click: apply at once and show the ray's modal segments in the active view.
    applyRay(ray);
    if (pqView* view = pqActiveObjects::instance().activeView())
    {
      vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
      controller->Show(vtkSMSourceProxy::SafeDownCast(ray->getProxy()), 1, view->getViewProxy());
      seeThrough = revealRayIn(input, view);
      view->render();
    }
  }
  pqActiveObjects::instance().setActiveSource(ray);
  Q_EMIT this->raysChanged();
  Q_EMIT this->status(seeThrough
      ? tr("%1 created on %2 (made translucent, so that the ray inside it shows).")
          .arg(ray->getSMName(), input->getSMName())
      : tr("%1 created on %2.").arg(ray->getSMName(), input->getSMName()));
}

bool pqSonificationRayActions::revealRayIn(pqPipelineSource* input, pqView* view)
{
  // The default ray runs along the data's diagonal, inside it: an opaque surface of the
  // field hides it completely. Such a surface becomes translucent (the query's context slice
  // uses the same opacity), in the same undo step as the ray.
  vtkSMProxy* repr = view->getViewProxy()->FindRepresentation(
    vtkSMSourceProxy::SafeDownCast(input->getProxy()), 0);
  if (!repr || !repr->GetProperty("Opacity") || !repr->GetProperty("Representation") ||
    vtkSMPropertyHelper(repr, "Visibility").GetAsInt() == 0 ||
    vtkSMPropertyHelper(repr, "Opacity").GetAsDouble() < 1.0)
  {
    return false;
  }
  const QString type = vtkSMPropertyHelper(repr, "Representation").GetAsString();
  if (type != "Surface" && type != "Surface With Edges")
  {
    return false;
  }
  SM_SCOPED_TRACE(PropertiesModified).arg("proxy", repr);
  vtkSMPropertyHelper(repr, "Opacity").Set(0.35);
  repr->UpdateVTKObjects();
  return true;
}

void pqSonificationRayActions::preferMappedField(pqPipelineSource* ray, pqPipelineSource* input)
{
  // On a MIDI Field the ray's default array is MIDIKey (the active scalars); the ray maps
  // values itself, so it would hear keys mapped again, and the piano's value ranges would be
  // in key units. It takes the field that MIDI Field mapped, when that is in its output.
  vtkSMProxy* field = input->getProxy();
  if (QString(field->GetXMLName()) != "MIDIField")
  {
    return;
  }
  vtkSMPropertyHelper mapped(field, "SelectInputScalars");
  const char* name = mapped.GetAsString(4);
  const int association = mapped.GetAsInt(3);
  vtkPVDataInformation* info = input->getOutputPort(0)->getDataInformation();
  if (!name || !*name || !info || !info->GetArrayInformation(name, association))
  {
    return;
  }
  vtkSMPropertyHelper scalars(ray->getProxy(), "SelectInputScalars");
  scalars.Set(3, vtkSMPropertyHelper(field, "SelectInputScalars").GetAsString(3));
  scalars.Set(4, name);
  ray->getProxy()->UpdateVTKObjects();
}

void pqSonificationRayActions::removeSelectedRay()
{
  if (pqPipelineSource* ray = this->Selected())
  {
    const QString name = ray->getSMName();
    // pqDeleteReaction makes its own undo step and trace, as Edit > Delete does.
    QSet<pqProxy*> sources;
    sources.insert(ray);
    pqDeleteReaction::deleteSources(sources);
    Q_EMIT this->raysChanged();
    Q_EMIT this->status(tr("%1 removed.").arg(name));
  }
}

void pqSonificationRayActions::setSolo(bool solo)
{
  pqPipelineSource* ray = this->Selected();
  if (!ray)
  {
    return;
  }
  vtkSMProxy* proxy = ray->getProxy();
  {
    SCOPED_UNDO_SET(solo ? tr("Solo %1").arg(ray->getSMName()) : tr("Unsolo %1").arg(ray->getSMName()));
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
    vtkSMPropertyHelper(proxy, "Solo").Set(solo ? 1 : 0);
    proxy->UpdateVTKObjects();
  }
  Q_EMIT this->raysChanged();
  Q_EMIT this->status(QString());
}

void pqSonificationRayActions::snapRay(int axis)
{
  pqPipelineSource* ray = this->Selected();
  pqPipelineSource* input = ray ? InputOf(ray) : nullptr;
  auto* view = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  if (!ray || !input || !view)
  {
    Q_EMIT this->status(tr("Select a ray and a render view first."));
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
  // Span the data: along an axis its extent on that axis, along the view the bounding
  // diagonal, centred on the focal point (on an axis, on the data's middle).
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
  vtkSMProxy* proxy = ray->getProxy();
  {
    SCOPED_UNDO_SET(this->Snap[axis]->text());
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
    vtkSMPropertyHelper(proxy, "Point1").Set(p1, 3);
    vtkSMPropertyHelper(proxy, "Point2").Set(p2, 3);
    proxy->UpdateVTKObjects();
  }
  applyRay(ray);
  Q_EMIT this->raysChanged();
  Q_EMIT this->status(QString());
}
