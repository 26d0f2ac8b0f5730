// Live rays: the line widget of a ray is the one of ParaView's Properties panel (the
// "InteractiveLine" group of Ray Sonification, one widget per ray, as for any filter). When a
// drag of its handles ends, the ray is applied and updated at once, so the modal segments
// and the sound follow the line without a pending Apply. The change is one undo step and is
// traced as PropertiesModified, as ParaView's auto-apply does for the same widget.
#ifndef pqSonificationLiveLine_h
#define pqSonificationLiveLine_h

#include <QObject>

class pqLinePropertyWidget;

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

Q_SIGNALS:
  /// A ray was applied after a drag of its line widget.
  void rayMoved();

private:
  void applyDrag(pqLinePropertyWidget* widget, bool wasUnmodified);

public:
  /// Whether the active ray's line widget is shown (for the GUI tests); false without one.
  static bool activeRayLineShown();
};

#endif
