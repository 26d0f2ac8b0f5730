// The Rays actions of the Sonification dock: New Ray, Remove Ray, Solo, Snap X/Y/Z/View.
// They are QActions in the main window's Sonification menu (pqSonificationMenu, section
// "Rays"), so Tools > Customize Shortcuts lists them and the dock's buttons only trigger
// them. Each action that changes a proxy is one undo step and is recorded by Python trace
// (the property changes as PropertiesModified, as ParaView's auto-apply records them).
#ifndef pqSonificationRayActions_h
#define pqSonificationRayActions_h

#include <QObject>

#include <functional>

class pqPipelineSource;
class QAction;

class pqSonificationRayActions : public QObject
{
  Q_OBJECT
public:
  /// `selected` gives the ray the actions act on (the dock's selection, which is the active
  /// source when that is a ray).
  pqSonificationRayActions(std::function<pqPipelineSource*()> selected, QObject* parent);

  QAction* newRay() const { return this->NewRay; }
  QAction* removeRay() const { return this->RemoveRay; }
  QAction* solo() const { return this->Solo; }
  /// Snap along axis 0, 1, 2 (x, y, z) or 3 (the view direction).
  QAction* snap(int axis) const { return this->Snap[axis]; }

  /// True for a Ray Sonification source.
  static bool isRay(pqPipelineSource* source);
  /// Every Ray Sonification of the session.
  static QList<pqPipelineSource*> allRays();
  /// Pushes `ray`'s properties to the server, updates it and renders its views; an Apply of
  /// this ray alone (a new ray leaves the "uninitialized" state; pending edits of the
  /// Properties panel stay pending).
  static void applyRay(pqPipelineSource* ray);

public Q_SLOTS:
  /// Enables the actions that can act now (a ray selected, a source to put a ray on, a render
  /// view for snapping) and checks Solo for a solo ray.
  void updateEnabledState();
  /// Creates a Ray Sonification on the active source (or on the active ray's input), applied
  /// and shown at once, and makes it the active source. On a MIDI Field it sonifies the field
  /// MIDI Field mapped; an opaque surface of the input is made translucent (the ray is inside).
  void createRay();
  void removeSelectedRay();
  void setSolo(bool solo);
  /// Snaps the selected ray to an axis through the view's focal point, spanning the data;
  /// axis 3 = along the view direction through the focal point.
  void snapRay(int axis);

Q_SIGNALS:
  /// A sentence for the dock's status line ("" clears it).
  void status(const QString& text);
  /// A ray was created, removed or changed by an action.
  void raysChanged();

private:
  /// On a MIDI Field output the new ray sonifies the field MIDI Field mapped, not MIDIKey.
  static void preferMappedField(pqPipelineSource* ray, pqPipelineSource* input);
  /// Makes `input`'s opaque surface in `view` translucent, so that the new ray inside it shows;
  /// true when it did.
  static bool revealRayIn(pqPipelineSource* input, class pqView* view);

  std::function<pqPipelineSource*()> Selected;
  QAction* NewRay = nullptr;
  QAction* RemoveRay = nullptr;
  QAction* Solo = nullptr;
  QAction* Snap[4] = { nullptr, nullptr, nullptr, nullptr };
};

#endif
