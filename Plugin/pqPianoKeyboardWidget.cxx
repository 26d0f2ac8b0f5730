#include "pqPianoKeyboardWidget.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <cmath>

pqPianoKeyboardWidget::pqPianoKeyboardWidget(QWidget* parent)
  : QWidget(parent)
{
  this->setObjectName("PianoKeyboard");
  this->setMouseTracking(false);
  this->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void pqPianoKeyboardWidget::setKeys(const QVector<Key>& keys)
{
  this->Keys = keys;
  this->update();
}

void pqPianoKeyboardWidget::setValueRanges(const QVector<double>& thresholds)
{
  const bool fits = thresholds.size() == this->Keys.size() + 1;
  for (int i = 0; i < this->Keys.size(); ++i)
  {
    this->Keys[i].low = fits ? thresholds[i] : std::numeric_limits<double>::quiet_NaN();
    this->Keys[i].high = fits ? thresholds[i + 1] : std::numeric_limits<double>::quiet_NaN();
  }
}

void pqPianoKeyboardWidget::setHighlightedKey(int midi)
{
  if (midi != this->Highlighted)
  {
    this->Highlighted = midi;
    this->update();
  }
}

void pqPianoKeyboardWidget::setSoundingKey(int midi)
{
  if (midi != this->Sounding)
  {
    this->Sounding = midi;
    this->update();
  }
}

int pqPianoKeyboardWidget::indexAt(int x) const
{
  if (this->Keys.isEmpty() || this->width() <= 0)
  {
    return -1;
  }
  const int index = x * this->Keys.size() / this->width();
  return (index >= 0 && index < this->Keys.size()) ? index : -1;
}

bool pqPianoKeyboardWidget::event(QEvent* event)
{
  if (event->type() != QEvent::ToolTip)
  {
    return QWidget::event(event);
  }
  auto* help = static_cast<QHelpEvent*>(event);
  const int i = this->indexAt(help->pos().x());
  if (i < 0)
  {
    QToolTip::showText(help->globalPos(), tr("The notes of the current mapping (select a ray)."), this);
    return true;
  }
  const Key& key = this->Keys[i];
  QString text = tr("%1 (MIDI key %2)").arg(key.name).arg(key.midi);
  if (!std::isnan(key.low) && !std::isnan(key.high))
  {
    // The top degree also holds the range's maximum itself.
    text += tr("\nvalues %1 to %2%3")
              .arg(key.low, 0, 'g', 5)
              .arg(key.high, 0, 'g', 5)
              .arg(i + 1 == this->Keys.size() ? tr(" (inclusive)") : QString());
  }
  text += tr("\nClick to hear it (or to add it to the query pattern).");
  QToolTip::showText(help->globalPos(), text, this, this->rect());
  return true;
}

void pqPianoKeyboardWidget::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  painter.fillRect(this->rect(), this->palette().window());
  if (this->Keys.isEmpty())
  {
    painter.drawText(this->rect(), Qt::AlignCenter, tr("no mapping"));
    return;
  }
  const int n = this->Keys.size();
  const double w = static_cast<double>(this->width()) / n;
  const int h = this->height();
  // Every name must fit its key: shrink the font down to 6 pt, then drop the octave digit.
  QFont font = painter.font();
  int widest = 0;
  for (const Key& key : this->Keys)
  {
    widest = std::max(widest, QFontMetrics(font).horizontalAdvance(key.name));
  }
  if (widest > w - 2 && widest > 0)
  {
    font.setPointSizeF(std::max(6.0, font.pointSizeF() * (w - 2) / widest));
  }
  painter.setFont(font);
  const bool namesFit = QFontMetrics(font).horizontalAdvance("C#4") <= w - 2;
  for (int i = 0; i < n; ++i)
  {
    const Key& key = this->Keys[i];
    const bool sharp = key.name.contains('#');
    const bool sounding = key.midi == this->Sounding;
    // Sharps are drawn shorter, as black keys are, in their note colour.
    const QRectF box(i * w + 1, 0, w - 2, sharp ? 0.7 * h : h - 1);
    painter.setPen(key.midi == this->Highlighted ? QPen(Qt::white, 3) : QPen(Qt::black, 1));
    painter.setBrush(key.color);
    painter.drawRect(box);
    if (sounding)
    {
      // The key heard now: a bright bar along its foot and a thick outline.
      painter.setPen(QPen(QColor(255, 215, 0), 3));
      painter.setBrush(Qt::NoBrush);
      painter.drawRect(box.adjusted(1.5, 1.5, -1.5, -1.5));
      painter.fillRect(QRectF(box.left(), box.bottom() - 6, box.width(), 6), QColor(255, 215, 0));
    }
    painter.setPen(key.color.lightnessF() > 0.55 ? Qt::black : Qt::white);
    const QString label = namesFit ? key.name : key.name.left(key.name.size() - 1);
    painter.drawText(box.adjusted(0, 0, 0, sounding ? -9 : -3), Qt::AlignHCenter | Qt::AlignBottom, label);
  }
}

void pqPianoKeyboardWidget::mousePressEvent(QMouseEvent* event)
{
  const int i = this->indexAt(static_cast<int>(event->pos().x()));
  if (i >= 0)
  {
    Q_EMIT this->keyClicked(this->Keys[i].midi);
  }
}
