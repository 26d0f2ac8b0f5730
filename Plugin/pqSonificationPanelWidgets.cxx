#include "pqSonificationPanelWidgets.h"

#include <QAbstractScrollArea>
#include <QEvent>
#include <QPushButton>
#include <QScrollBar>
#include <QWidget>

namespace
{
class WheelGuard : public QObject
{
public:
  explicit WheelGuard(QWidget* owner)
    : QObject(owner)
    , Owner(owner)
  {
  }

protected:
  bool eventFilter(QObject* watched, QEvent* event) override
  {
    if (event->type() == QEvent::Wheel && !this->Owner->hasFocus())
    {
      // Not ours yet: ignored and filtered, QApplication hands the wheel on to the parents,
      // up to the dock's scroll area.
      event->ignore();
      return true;
    }
    return QObject::eventFilter(watched, event);
  }

private:
  QWidget* Owner;
};
} // namespace

void pqSonificationPanelWidgets::guardWheel(QWidget* widget)
{
  auto* guard = new WheelGuard(widget); // a child of the widget: goes with it
  // Wheel focus would let the wheel itself give focus; a click or Tab must.
  widget->setFocusPolicy(Qt::StrongFocus);
  widget->installEventFilter(guard);
  if (auto* area = qobject_cast<QAbstractScrollArea*>(widget))
  {
    area->viewport()->installEventFilter(guard);
    area->verticalScrollBar()->installEventFilter(guard);
    area->horizontalScrollBar()->installEventFilter(guard);
  }
}

void pqSonificationPanelWidgets::compactButtons(QWidget* panel)
{
  for (QPushButton* button : panel->findChildren<QPushButton*>())
  {
    button->setMinimumWidth(button->fontMetrics().horizontalAdvance(button->text()) + 16);
  }
}
