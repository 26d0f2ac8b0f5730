// The Sonification dock among ParaView's other docks: it yields height to a dock stacked with
// it, and bottom docks never take its width (pqSonificationDock.h).
#include "pqSonificationDock.h"

#include <QMainWindow>

void pqSonificationDock::keepWidthBesideBottomDocks()
{
  auto* window = qobject_cast<QMainWindow*>(this->parentWidget());
  if (!window)
  {
    return;
  }
  // ParaView gives the bottom corners to the side docks, so a bottom dock (Output Messages,
  // the Python Shell, the Time Manager) sits between the left docks and this one and must fit
  // there: Output Messages needs about 680 px, which at the default 1152 px widened the window
  // and squeezed this dock to 150 px. While this dock is docked on a side, the bottom corner
  // of that side belongs to the bottom area instead: bottom docks run under this dock (it gets
  // shorter and scrolls) and never compete with its width. ParaView's corner comes back when
  // the dock floats or is closed.
  const Qt::DockWidgetArea paraviewLeft = window->corner(Qt::BottomLeftCorner);
  const Qt::DockWidgetArea paraviewRight = window->corner(Qt::BottomRightCorner);
  auto update = [this, window, paraviewLeft, paraviewRight]() {
    const Qt::DockWidgetArea area = window->dockWidgetArea(this);
    const bool docked = !this->isFloating() && !this->isHidden();
    window->setCorner(Qt::BottomLeftCorner,
      docked && area == Qt::LeftDockWidgetArea ? Qt::BottomDockWidgetArea : paraviewLeft);
    window->setCorner(Qt::BottomRightCorner,
      docked && area == Qt::RightDockWidgetArea ? Qt::BottomDockWidgetArea : paraviewRight);
  };
  QObject::connect(this, &QDockWidget::dockLocationChanged, this, update);
  QObject::connect(this, &QDockWidget::topLevelChanged, this, update);
  QObject::connect(this, &QDockWidget::visibilityChanged, this, update);
  update();
}

void pqSonificationDock::yieldToDocks()
{
  auto* window = qobject_cast<QMainWindow*>(this->parentWidget());
  if (!window)
  {
    return;
  }
  for (QDockWidget* other : window->findChildren<QDockWidget*>())
  {
    if (other == this)
    {
      continue;
    }
    QObject::connect(other, &QDockWidget::visibilityChanged, this, [this, window, other](bool visible) {
      // Only a dock stacked with this one on the same side (not tabbed with it, not floating).
      if (!visible || other->isFloating() || this->isFloating() || !this->isVisible() ||
        window->dockWidgetArea(other) != window->dockWidgetArea(this) ||
        window->tabifiedDockWidgets(this).contains(other))
      {
        return;
      }
      // Queued: Qt places the newly shown dock first.
      QMetaObject::invokeMethod(this, [this, window, other]() {
        const bool vertical = qAbs(other->y() - this->y()) > qAbs(other->x() - this->x());
        if (!vertical)
        {
          return;
        }
        const int total = other->height() + this->height();
        // At least half; up to two thirds when it asks for more (the Sonification dock
        // scrolls, most other docks do not).
        const int wanted = qMax(total / 2, qMin(other->sizeHint().height(), 2 * total / 3));
        if (other->height() < wanted)
        {
          window->resizeDocks({ other, this }, { wanted, total - wanted }, Qt::Vertical);
        }
      }, Qt::QueuedConnection);
    });
  }
}
