#include "pqPianoKeyboardWidget.h"

#include <QMouseEvent>
#include <QPainter>

pqPianoKeyboardWidget::pqPianoKeyboardWidget(QWidget* parent)
  : QWidget(parent)
{
  this->setObjectName("PianoKeyboard");
  this->setMouseTracking(false);
  this->setToolTip(tr("The notes of the current mapping in the colours of the MIDIKey colour "
                      "map. Click a key to hear it (or to add it to the query pattern)."));
}

void pqPianoKeyboardWidget::setKeys(const QVector<Key>& keys)
{
  this->Keys = keys;
  this->update();
}

void pqPianoKeyboardWidget::setHighlightedKey(int midi)
{
  if (midi != this->Highlighted)
  {
    this->Highlighted = midi;
    this->update();
  }
}

int pqPianoKeyboardWidget::keyAt(int x) const
{
  if (this->Keys.isEmpty() || this->width() <= 0)
  {
    return -1;
  }
  const int index = x * this->Keys.size() / this->width();
  return (index >= 0 && index < this->Keys.size()) ? this->Keys[index].midi : -1;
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
  for (int i = 0; i < n; ++i)
  {
    const Key& key = this->Keys[i];
    const bool sharp = key.name.contains('#');
    // Sharps are drawn shorter, as black keys are, in their note colour.
    const QRectF box(i * w + 1, 0, w - 2, sharp ? 0.7 * h : h - 1);
    painter.setPen(key.midi == this->Highlighted ? QPen(Qt::white, 3) : QPen(Qt::black, 1));
    painter.setBrush(key.color);
    painter.drawRect(box);
    painter.setPen(key.color.lightnessF() > 0.55 ? Qt::black : Qt::white);
    painter.drawText(box.adjusted(0, 0, 0, -3), Qt::AlignHCenter | Qt::AlignBottom, key.name);
  }
}

void pqPianoKeyboardWidget::mousePressEvent(QMouseEvent* event)
{
  const int midi = this->keyAt(static_cast<int>(event->pos().x()));
  if (midi >= 0)
  {
    Q_EMIT this->keyClicked(midi);
  }
}
