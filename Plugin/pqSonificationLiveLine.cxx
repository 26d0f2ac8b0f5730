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

#include <QPointer>

#include <memory>

namespace
{
// Marks a widget already hooked (the panel keeps each source's widgets until it is deleted).
const char* const HookedProperty = "sonicvolumeLiveLine";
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
