// The Sonification dock's vertical scroll area. It asks for a width of 320 px whatever its
// content would like, so the dock opens beside the render view without squeezing it, and
// the content (widgetResizable) is laid out to that width: rows wrap instead of widening the
// dock. Its height hint is small, so the dock never forces the docks it shares the side with
// (e.g. the Color Map Editor) to shrink; the content scrolls instead.
#ifndef pqSonificationScrollArea_h
#define pqSonificationScrollArea_h

#include <QScrollArea>

class pqSonificationScrollArea : public QScrollArea
{
public:
  using QScrollArea::QScrollArea;
  QSize sizeHint() const override { return QSize(320, 240); }
  QSize minimumSizeHint() const override { return QSize(160, 80); }
};

#endif
