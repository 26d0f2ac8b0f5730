#include "pqSonificationLiveLine.h"

#include "pqSonificationRayActions.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqLinePropertyWidget.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"

#include "vtkSMProxy.h"
#include "vtkSMTrace.h"

#include <QCheckBox>
#include <QEvent>
#include <QTimer>
#include <QPointer>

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
    // Whether the ray had no pending edit when the drag began: only then is it unmodified
    // again after the drag is applied (other pending edits of the panel stay pending).
    auto wasUnmodified = std::make_shared<bool>(true);
    QPointer<pqLinePropertyWidget> guarded(widget);
    QObject::connect(widget, &pqInteractivePropertyWidgetAbstract::startInteraction, this,
      [guarded, wasUnmodified]() {
        pqServerManagerModel* smm = pqApplicationCore::instance()->getServerManagerModel();
        auto* ray = guarded ? smm->findItem<pqPipelineSource*>(guarded->proxy()) : nullptr;
        *wasUnmodified = ray && ray->modifiedState() == pqProxy::UNMODIFIED;
      });
    // Queued: after the panel has marked the ray modified for the same end of interaction.
    QObject::connect(widget, &pqInteractivePropertyWidgetAbstract::endInteraction, this,
      [this, guarded, wasUnmodified]() {
        if (guarded)
        {
          this->applyDrag(guarded, *wasUnmodified);
        }
      },
      Qt::QueuedConnection);
  }
}

void pqSonificationLiveLine::applyDrag(pqLinePropertyWidget* widget, bool wasUnmodified)
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  auto* ray = model->findItem<pqPipelineSource*>(widget->proxy());
  if (!ray)
  {
    return;
  }
  {
    SCOPED_UNDO_SET(tr("Move %1").arg(ray->getSMName()));
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", ray->getProxy());
    // The widget holds the dragged end points as unchecked values: push only those.
    widget->apply();
    ray->getProxy()->UpdateVTKObjects();
  }
  pqSonificationRayActions::applyRay(ray);
  if (wasUnmodified)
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
