// Scrubbing: while a ray's line widget is dragged (a handle or the whole line), its sound
// follows the pointer. Each update sounds a short preview of the ray where it is now, on the
// AudioPlayer's live stream (crossfaded from the previous one, a stale one dropped): the modes
// as a quick sweep (a hidden copy of the ray, its Total Duration 0.2-1 s: the same march and
// sound as the ray itself, only faster) or the chord of the modes the ray crosses (the
// player's StreamChord on the same copy's modes). Then the ray itself is re-marched in place,
// so the view shows its segments following the drag: no Apply and no undo step per motion (the
// end of the drag is one undo step, pqSonificationLiveLine).
//
// Nothing piles up: a motion sounds at once (within the motion's own event, before the view
// redraws) unless the previous preview is younger than a crossfade or half its own cost; then
// the motion only marks a preview as wanted, which a timer plays with the newest position. The
// ray's own update, costlier (its whole scan and the view), follows on its own timer at most
// every 100 ms or twice its cost, whichever is longer, with the newest position too. So the GUI stays
// responsive and no stale position is ever sounded or drawn. In client-server sessions the copy
// runs on the server like the ray and only its short preview (or its few modes, for a chord)
// comes to the client.
//
// On by default; the toggle is the QAction "Sound While Dragging" (Ctrl+Shift+D) in the
// Sonification menu, its state and the preview's kind and length kept in ParaView's settings.
#ifndef pqSonificationScrub_h
#define pqSonificationScrub_h

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include "vtkSmartPointer.h"

#include <ctime>

class pqPipelineSource;
class pqSonificationLiveLine;
class pqSonificationTransport;
class QAction;
class vtkSMProxy;
class vtkSMSourceProxy;

class pqSonificationScrub : public QObject
{
  Q_OBJECT
public:
  enum Preview
  {
    Sweep = 0, // the ray's modes in PreviewSeconds
    Chord = 1  // every key the ray's modes sound, together
  };

  pqSonificationScrub(pqSonificationTransport* transport, QObject* parent);
  ~pqSonificationScrub() override;

  /// Listens to the drags of the rays' line widgets.
  void follow(pqSonificationLiveLine* line);

  /// The on/off toggle (checkable, Ctrl+Shift+D), in the Sonification menu.
  QAction* toggleAction() const { return this->Toggle; }
  bool isOn() const;

  int previewMode() const { return this->Mode; }
  void setPreviewMode(int mode);
  /// The sweep's length, clamped to [0.2, 1] s; also the chord's.
  double previewSeconds() const { return this->Seconds; }
  void setPreviewSeconds(double seconds);

  /// Updates sounded since the drag began, and motion events folded into a newer update.
  int updates() const { return this->Updates; }
  int folded() const { return this->Folded; }

public Q_SLOTS:
  void dragStarted(pqPipelineSource* ray);
  void dragMoved(pqPipelineSource* ray);
  void dragEnded(pqPipelineSource* ray);

Q_SIGNALS:
  /// A sentence for the dock ("" clears it): what the last update played, or why nothing did.
  void status(const QString& text);

private:
  /// The hidden copy of `ray` that sounds the previews (created per drag).
  bool preparePreview(pqPipelineSource* ray);
  void schedulePreview();
  void runPreview();
  void scheduleMove();
  void runMove();
  /// Marches the copy at the points and streams its preview; false with status on failure.
  bool soundPreview(const double points[6]);
  /// Sets the ray's end points without an undo step and updates it (its segments in the view).
  void moveRayInPlace(const double points[6]);
  void releasePreview();

  pqSonificationTransport* Transport;
  pqSonificationLiveLine* Line = nullptr;
  QAction* Toggle = nullptr;
  int Mode = Sweep;
  double Seconds = 0.5;
  QPointer<pqPipelineSource> Ray;
  vtkSmartPointer<vtkSMSourceProxy> Preview;
  vtkSmartPointer<vtkSMProxy> Mover; // fetches the preview to the client
  int MoverPort = -1;
  double Sounded[6] = { 0, 0, 0, 0, 0, 0 };
  bool HasSounded = false;
  bool PreviewWanted = false;
  bool MoveWanted = false;
  bool Busy = false;
  QTimer PreviewTimer;
  QTimer MoveTimer;
  QElapsedTimer LastPreview; // since the end of the last preview
  QElapsedTimer LastMove;    // since the end of the last update of the ray
  qint64 PreviewCostMs = 0;
  qint64 MoveCostMs = 0;
  int Updates = 0;
  int Folded = 0;
  std::clock_t DragCpu = 0; // the process's CPU clock when the drag began
  QElapsedTimer DragWall;
};

#endif
