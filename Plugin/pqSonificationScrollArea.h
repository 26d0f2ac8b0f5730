// The Sonification dock's vertical scroll area. It asks for a width of 320 px whatever its
// content would like, so the dock opens beside the render view without squeezing it, and
// the content (widgetResizable) is laid out to that width: rows wrap instead of widening the
// dock. It never gets narrower than its content's minimum width (the piano, the Play / Pause
// / Stop row, the widest row that cannot wrap): a dock squeezed below that would hide them
// behind a horizontal scroll bar. Its height hint is small, so the dock never forces the
// docks it shares the side with (e.g. the Color Map Editor) to shrink; the content scrolls
// instead.
#ifndef pqSonificationScrollArea_h
#define pqSonificationScrollArea_h

#include <QScrollArea>
#include <QScrollBar>

#include <algorithm>

class pqSonificationScrollArea : public QScrollArea
{
public:
  using QScrollArea::QScrollArea;
  QSize sizeHint() const override { return QSize(std::max(320, this->usableWidth()), 240); }
  QSize minimumSizeHint() const override { return QSize(this->usableWidth(), 80); }

  /// The content's minimum width, its vertical scroll bar and the frame.
  int usableWidth() const
  {
    const int content = this->widget() ? this->widget()->minimumSizeHint().width() : 160;
    return content + this->verticalScrollBar()->sizeHint().width() + 2 * this->frameWidth();
  }
};

#endif
