// Live rays: the line widget of a ray is the one of ParaView's Properties panel (the
// "InteractiveLine" group of Ray Sonification, one widget per ray, as for any filter). When a
// drag of its handles ends, the ray is applied and updated at once, so the modal segments
// and the sound follow the line without a pending Apply. The change is one undo step and is
// traced as PropertiesModified, as ParaView's auto-apply does for the same widget.
//
// During the drag it announces dragStarted, dragMoved (every motion of the widget) and
// dragEnded, so scrubbing (pqSonificationScrub) can re-march the ray in place and sound it
// while it moves. Whatever was set on the ray during the drag, its end is one undo step from
// where the ray was when the drag began to where it was released.
#ifndef pqSonificationLiveLine_h
#define pqSonificationLiveLine_h

#include <QHash>
#include <QObject>
#include <QPointer>

class pqLinePropertyWidget;
class pqPipelineSource;

class pqSonificationLiveLine : public QObject
{
  Q_OBJECT
public:
  explicit pqSonificationLiveLine(QObject* parent);

public Q_SLOTS:
  /// Finds the Properties panel's line widgets of rays not hooked yet and hooks them, and
  /// shows the active ray's line again when the user had it shown. The panel makes a source's
  /// widgets when the source first becomes active, so this runs after each change of the
  /// active source.
  void hookWidgets();

  /// Where the line widget of `ray` is now, also while it is dragged: read from the widget's
  /// representation itself (during a motion ParaView announces the motion before it copies the
  /// new position to the ray's unchecked Point1 and Point2; those are read when there is no
  /// widget).
  void draggedPoints(pqPipelineSource* ray, double point1[3], double point2[3]) const;

Q_SIGNALS:
  /// A ray was applied after a drag of its line widget.
  void rayMoved();
  /// A drag of `ray`'s line widget (a handle or the whole line) began, moved, ended (before
  /// the ray is applied at its end).
  void dragStarted(pqPipelineSource* ray);
  void dragMoved(pqPipelineSource* ray);
  void dragEnded(pqPipelineSource* ray);

private:
  struct Drag;
  QHash<pqPipelineSource*, QPointer<pqLinePropertyWidget>> Widgets;
  void applyDrag(pqLinePropertyWidget* widget, const Drag& drag);

public:
  /// Whether the active ray's line widget is shown (for the GUI tests); false without one.
  static bool activeRayLineShown();
};

#endif
