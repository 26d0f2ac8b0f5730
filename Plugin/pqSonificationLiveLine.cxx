#include "pqSonificationLiveLine.h"

#include "pqSonificationRayActions.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqLinePropertyWidget.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"

#include "vtkSMNewWidgetRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMTrace.h"
#include "vtkSMUncheckedPropertyHelper.h"

#include <QCheckBox>
#include <QEvent>
#include <QPointer>
#include <QTimer>

#include <algorithm>
#include <memory>

namespace
{
// Marks a widget already hooked (the panel keeps each source's widgets until it is deleted).
const char* const HookedProperty = "sonicvolumeLiveLine";
// The user's Show Line choice for a ray's line widget.
const char* const ShowLineProperty = "sonicvolumeShowLine";

// Each time the panel shows a ray's line widget again (the ray selected), the line is shown
// if the user had it shown; after the widget's own show handler, which restores "hidden".
class RestoreShowLine : public QObject
{
public:
  explicit RestoreShowLine(pqLinePropertyWidget* widget)
    : QObject(widget)
    , Widget(widget)
  {
  }
  bool eventFilter(QObject*, QEvent* event) override
  {
    if (event->type() == QEvent::Show)
    {
      QTimer::singleShot(0, this, [this]() {
        if (this->Widget && this->Widget->isVisible() &&
          this->Widget->property(ShowLineProperty).toBool() && !this->Widget->isWidgetVisible())
        {
          this->Widget->setWidgetVisible(true);
        }
      });
    }
    return false;
  }

private:
  QPointer<pqLinePropertyWidget> Widget;
};


pqPipelineSource* RayOf(pqLinePropertyWidget* widget)
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  return widget ? model->findItem<pqPipelineSource*>(widget->proxy()) : nullptr;
}
} // namespace

// What a drag began from.
struct pqSonificationLiveLine::Drag
{
  // Whether the ray had no pending edit when the drag began: only then is it unmodified again
  // after the drag is applied (other pending edits of the panel stay pending).
  bool wasUnmodified = true;
  double point1[3] = { 0, 0, 0 };
  double point2[3] = { 0, 0, 0 };
};

void pqSonificationLiveLine::draggedPoints(
  pqPipelineSource* ray, double point1[3], double point2[3]) const
{
  pqLinePropertyWidget* widget = this->Widgets.value(ray);
  vtkSMProxy* representation = widget ? widget->widgetProxy() : nullptr;
  if (representation && representation->GetProperty("Point1WorldPositionInfo") &&
    representation->GetProperty("Point2WorldPositionInfo"))
  {
    representation->UpdatePropertyInformation();
    vtkSMPropertyHelper(representation, "Point1WorldPositionInfo").Get(point1, 3);
    vtkSMPropertyHelper(representation, "Point2WorldPositionInfo").Get(point2, 3);
    return;
  }
  vtkSMUncheckedPropertyHelper(ray->getProxy(), "Point1").Get(point1, 3);
  vtkSMUncheckedPropertyHelper(ray->getProxy(), "Point2").Get(point2, 3);
}

pqSonificationLiveLine::pqSonificationLiveLine(QObject* parent)
  : QObject(parent)
{
  // Queued: the Properties panel builds the new active source's widgets in its own slot of
  // the same signal.
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::sourceChanged, this,
    &pqSonificationLiveLine::hookWidgets, Qt::QueuedConnection);
}

void pqSonificationLiveLine::hookWidgets()
{
  QWidget* window = pqCoreUtilities::mainWidget();
  if (!window)
  {
    return;
  }
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (pqLinePropertyWidget* widget : window->findChildren<pqLinePropertyWidget*>())
  {
    if (widget->property(HookedProperty).toBool() ||
      !pqSonificationRayActions::isRay(model->findItem<pqPipelineSource*>(widget->proxy())))
    {
      continue;
    }
    widget->setProperty(HookedProperty, true);
    // Show Line as the user last set it (default on). ParaView's panel deselects a line widget
    // before hiding it when another source becomes active, so the widget remembers "hidden"
    // (pqInteractivePropertyWidgetAbstract::hideEvent) and comes back unticked; only a click
    // on the check box is the user's choice.
    widget->setProperty(ShowLineProperty, true);
    widget->installEventFilter(new RestoreShowLine(widget));
    if (auto* box = widget->findChild<QCheckBox*>("show3DWidget"))
    {
      QObject::connect(box, &QCheckBox::clicked, widget,
        [guardedWidget = QPointer<pqLinePropertyWidget>(widget)](bool checked) {
          if (guardedWidget)
          {
            guardedWidget->setProperty(ShowLineProperty, checked);
          }
        });
    }
    this->Widgets.insert(model->findItem<pqPipelineSource*>(widget->proxy()), widget);
    auto drag = std::make_shared<Drag>();
    QPointer<pqLinePropertyWidget> guarded(widget);
    QObject::connect(widget, &pqInteractivePropertyWidgetAbstract::startInteraction, this,
      [this, guarded, drag]() {
        pqPipelineSource* ray = RayOf(guarded);
        drag->wasUnmodified = ray && ray->modifiedState() == pqProxy::UNMODIFIED;
        if (ray)
        {
          vtkSMPropertyHelper(ray->getProxy(), "Point1").Get(drag->point1, 3);
          vtkSMPropertyHelper(ray->getProxy(), "Point2").Get(drag->point2, 3);
          Q_EMIT this->dragStarted(ray);
        }
      });
    QObject::connect(widget, &pqInteractivePropertyWidgetAbstract::interaction, this,
      [this, guarded]() {
        if (pqPipelineSource* ray = RayOf(guarded))
        {
          Q_EMIT this->dragMoved(ray);
        }
      });
    // Queued: after the panel has marked the ray modified for the same end of interaction.
    QObject::connect(widget, &pqInteractivePropertyWidgetAbstract::endInteraction, this,
      [this, guarded, drag]() {
        if (guarded)
        {
          this->applyDrag(guarded, *drag);
        }
      },
      Qt::QueuedConnection);
  }
}

void pqSonificationLiveLine::applyDrag(pqLinePropertyWidget* widget, const Drag& drag)
{
  pqPipelineSource* ray = RayOf(widget);
  if (!ray)
  {
    return;
  }
  Q_EMIT this->dragEnded(ray);
  vtkSMProxy* proxy = ray->getProxy();
  double point1[3], point2[3], now1[3], now2[3];
  draggedPoints(ray, point1, point2);
  vtkSMPropertyHelper(proxy, "Point1").Get(now1, 3);
  vtkSMPropertyHelper(proxy, "Point2").Get(now2, 3);
  if (!std::equal(now1, now1 + 3, drag.point1) || !std::equal(now2, now2 + 3, drag.point2))
  {
    // Scrubbing moved the ray in place during the drag (no undo steps): put it back where the
    // drag began, so that the undo step below goes from there to the release point.
    const pqScopedUndoExclude noUndo;
    vtkSMPropertyHelper(proxy, "Point1").Set(drag.point1, 3);
    vtkSMPropertyHelper(proxy, "Point2").Set(drag.point2, 3);
    proxy->UpdateVTKObjects();
  }
  {
    SCOPED_UNDO_SET(tr("Move %1").arg(ray->getSMName()));
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
    // The dragged end points (the widget's unchecked values); the widget's own apply then
    // finds nothing left to push.
    vtkSMPropertyHelper(proxy, "Point1").Set(point1, 3);
    vtkSMPropertyHelper(proxy, "Point2").Set(point2, 3);
    widget->apply();
    proxy->UpdateVTKObjects();
  }
  pqSonificationRayActions::applyRay(ray);
  if (drag.wasUnmodified)
  {
    ray->setModifiedState(pqProxy::UNMODIFIED);
  }
  Q_EMIT this->rayMoved();
}

bool pqSonificationLiveLine::activeRayLineShown()
{
  QWidget* window = pqCoreUtilities::mainWidget();
  pqPipelineSource* active = pqActiveObjects::instance().activeSource();
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (pqLinePropertyWidget* widget :
    window ? window->findChildren<pqLinePropertyWidget*>() : QList<pqLinePropertyWidget*>())
  {
    if (active && model->findItem<pqPipelineSource*>(widget->proxy()) == active)
    {
      return widget->isWidgetVisible();
    }
  }
  return false;
}
