// What the GUI tests ask the Sonification dock (QtTesting checks of its properties): whether
// every control is reachable, whether the piano shows the view's note colours.
#include "pqSonificationDock.h"
#include "ui_pqSonificationDock.h"

#include "pqPianoKeyboardWidget.h"
#include "pqSonificationLiveLine.h"
#include "pqTransportPanel.h"

#include "pqActiveObjects.h"
#include "pqPipelineFilter.h"
#include "pqPipelineSource.h"
#include "pqView.h"

#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRepresentationProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkScalarsToColors.h"

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QRadioButton>
#include <QScrollBar>
#include <QSlider>

#include <algorithm>
#include <cstdlib>

namespace
{
bool IsControl(QWidget* w)
{
  return qobject_cast<QAbstractButton*>(w) || qobject_cast<QLineEdit*>(w) ||
    qobject_cast<QComboBox*>(w) || qobject_cast<QAbstractSpinBox*>(w) ||
    qobject_cast<QSlider*>(w) || qobject_cast<QAbstractItemView*>(w) ||
    qobject_cast<QLabel*>(w) || qobject_cast<pqPianoKeyboardWidget*>(w) ||
    w->inherits("pqExpanderButton");
}

// True when `w` shows less than its text: a button or check box narrower than its label, or
// a one-line label narrower than its text.
bool TextIsCut(QWidget* w)
{
  const QFontMetrics metrics(w->font());
  if (auto* box = qobject_cast<QCheckBox*>(w))
  {
    return box->width() < box->sizeHint().width();
  }
  if (auto* radio = qobject_cast<QRadioButton*>(w))
  {
    return radio->width() < radio->sizeHint().width();
  }
  if (auto* button = qobject_cast<QAbstractButton*>(w))
  {
    // 4 px of frame each side: the least the styles here draw around a button's text.
    const QString text = button->text().remove('&');
    return !text.isEmpty() && metrics.horizontalAdvance(text) + 8 > button->width();
  }
  if (auto* label = qobject_cast<QLabel*>(w))
  {
    return !label->wordWrap() && !label->text().isEmpty() &&
      label->width() < label->minimumSizeHint().width();
  }
  return false;
}

QString NameOf(QWidget* w)
{
  if (!w->objectName().isEmpty())
  {
    return w->objectName();
  }
  auto* button = qobject_cast<QAbstractButton*>(w);
  return QString("%1 \"%2\"").arg(w->metaObject()->className(), button ? button->text() : QString());
}
} // namespace

QString pqSonificationDock::pianoMatchesLegend() const
{
  vtkSMProxy* lut = keyLookupTable(this->selectedRay());
  auto* colors = lut ? vtkScalarsToColors::SafeDownCast(lut->GetClientSideObject()) : nullptr;
  QStringList differ;
  for (const pqPianoKeyboardWidget::Key& key : this->Ui->PianoKeyboard->keys())
  {
    double rgb[3] = { -1, -1, -1 };
    if (colors)
    {
      colors->GetColor(key.midi, rgb);
    }
    const QColor view = QColor::fromRgbF(std::max(rgb[0], 0.0), std::max(rgb[1], 0.0), std::max(rgb[2], 0.0));
    // One step of 8-bit colour: the piano draws 8-bit colours.
    if (!colors || std::abs(view.red() - key.color.red()) > 1 ||
      std::abs(view.green() - key.color.green()) > 1 || std::abs(view.blue() - key.color.blue()) > 1)
    {
      differ.push_back(tr("%1 %2 (view %3)").arg(key.name, key.color.name(), view.name()));
    }
  }
  return differ.isEmpty() ? QString("agree") : differ.join(", ");
}

QString pqSonificationDock::unreachableControls() const
{
  QWidget* body = this->Ui->Body;
  QStringList clipped;
  if (this->Ui->Scroll->horizontalScrollBar()->maximum() > 0)
  {
    clipped.push_back(tr("the sections (wider than the dock)"));
  }
  for (QWidget* w : body->findChildren<QWidget*>())
  {
    QWidget* parent = w->parentWidget();
    // Controls the user sees; the editors inside spin boxes, combo boxes and lists are theirs.
    if (!IsControl(w) || !w->isVisibleTo(body) || qobject_cast<QAbstractSpinBox*>(parent) ||
      qobject_cast<QComboBox*>(parent) || (parent && qobject_cast<QAbstractItemView*>(parent->parentWidget())))
    {
      continue;
    }
    bool inside = true;
    QRect rect(QPoint(0, 0), w->size());
    for (QWidget* p = w; p != body && inside; p = p->parentWidget())
    {
      rect.translate(p->pos());
      inside = QRect(QPoint(0, 0), p->parentWidget()->size()).contains(rect);
    }
    // Reachable without horizontal scrolling: within the visible width of the dock.
    inside = inside && rect.right() < this->Ui->Scroll->viewport()->width();
    // A list whose rows run past its right edge (a horizontal scroll bar, shown or not).
    auto* view = qobject_cast<QAbstractItemView*>(w);
    const bool rowsCut = view && view->horizontalScrollBar()->maximum() > 0;
    if (!inside || w->width() <= 0 || w->height() <= 0 || TextIsCut(w) || rowsCut)
    {
      clipped.push_back(NameOf(w));
    }
  }
  return clipped.isEmpty() ? QString("all reachable") : clipped.join(", ");
}

QString pqSonificationDock::messagesInView() const
{
  // The visible part of the scroll area's content.
  QWidget* body = this->Ui->Body;
  const QRect shown(-body->pos(), this->Ui->Scroll->viewport()->size());
  QStringList hidden;
  for (QLabel* label : { this->Ui->RayStatus, this->Ui->LegendStatus, this->Ui->TransportStatus,
         this->Ui->TimeStatus, this->Ui->QueryStatus, this->Ui->SymmetryStatus })
  {
    if (!label->isVisibleTo(body) || label->text().isEmpty())
    {
      continue;
    }
    const QRect where(label->mapTo(body, QPoint(0, 0)), label->size());
    if (!shown.contains(where))
    {
      hidden.push_back(label->objectName());
    }
  }
  return hidden.isEmpty() ? QString("all in view") : hidden.join(", ");
}

bool pqSonificationDock::transportButtonsInView() const
{
  QWidget* body = this->Ui->Body;
  const QRect shown(-body->pos(), this->Ui->Scroll->viewport()->size());
  for (const char* name : { "Play", "Pause", "Stop" })
  {
    auto* button = this->TransportPanel->findChild<QWidget*>(name);
    if (!button || !button->isVisibleTo(body) ||
      !shown.contains(QRect(button->mapTo(body, QPoint(0, 0)), button->size())))
    {
      return false;
    }
  }
  return true;
}

bool pqSonificationDock::rayLineShown() const
{
  return pqSonificationLiveLine::activeRayLineShown();
}

QString pqSonificationDock::selectedRayScalars() const
{
  pqPipelineSource* ray = this->selectedRay();
  return ray ? QString(vtkSMPropertyHelper(ray->getProxy(), "SelectInputScalars").GetAsString(4))
             : QString();
}

double pqSonificationDock::selectedRayInputOpacity() const
{
  auto* ray = qobject_cast<pqPipelineFilter*>(this->selectedRay());
  pqPipelineSource* input = ray ? ray->getInput(0) : nullptr;
  pqView* view = pqActiveObjects::instance().activeView();
  vtkSMProxy* repr = input && view
    ? view->getViewProxy()->FindRepresentation(vtkSMSourceProxy::SafeDownCast(input->getProxy()), 0)
    : nullptr;
  return repr && repr->GetProperty("Opacity") ? vtkSMPropertyHelper(repr, "Opacity").GetAsDouble() : -1.0;
}
