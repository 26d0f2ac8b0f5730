// "Listen at the pointer": Hover Points for the ear. While it is on, moving the mouse over
// what the active render view shows plays the note of the field at the point under the
// pointer, and its name and value appear beside the pointer and in the status bar.
//
// Where the pointer is: on a surface or a slice (the Slice filter), ParaView's own picking (the
// render view's SelectSurfaceCells, then its PickingHelper for the exact point on the picked
// cell). What that picking does not see: in a volume, the first point along the view ray where
// the volume's opacity function makes it visible (the representation's data probed along that
// ray); on image data shown as Slice (a texture), the view ray's point on that slice's plane;
// on image data shown as Surface, where the view ray enters its box (exact, and without the
// picking's render passes, which take seconds on a software renderer for a large block).
// The nearest of these wins; with a volume shown, surfaces are not picked (ParaView's picking
// would render the volume again at every motion). The
// value there is probed from the picked data (ParaView's Probe Location filter, interpolated),
// and it becomes a note by the mapping of a ray (the dock's selected ray, else the first one):
// the very key that ray, and the piano legend, give that value (vtkSonicRecordedMapping).
//
// The note sounds on the AudioPlayer's live stream (StreamNote): struck only when the key
// changes (or the held note has died away), at most once every 50 ms, and a held note decays
// on its own. Motion events only note where the pointer is; one pick runs at a time with the
// newest position. Works in client-server sessions (the picking and probing run on the server,
// one point or one short line of values comes to the client).
//
// The toggle is the QAction "Listen at the Pointer" (Ctrl+Shift+H) in the Sonification menu.
#ifndef pqSonificationPointer_h
#define pqSonificationPointer_h

#include <QObject>
#include <QPoint>
#include <QPointer>
#include <QString>
#include <QTimer>

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <functional>

class pqPipelineSource;
class pqRenderView;
class pqSonificationTransport;
class pqView;
class QAction;
class vtkDataSet;
class vtkSMProxy;
class vtkSMSourceProxy;
class vtkSonicRecordedMapping;

class pqSonificationPointer : public QObject
{
  Q_OBJECT
public:
  /// `mappingRay` gives the ray whose mapping names the notes (the dock's selected ray).
  pqSonificationPointer(pqSonificationTransport* transport,
    std::function<pqPipelineSource*()> mappingRay, QObject* parent);
  ~pqSonificationPointer() override;

  /// The toggle (checkable, Ctrl+Shift+H), in the Sonification menu.
  QAction* toggleAction() const { return this->Toggle; }

  /// What the pointer found last ("E4  RTData = 123.4"), or why nothing sounds.
  QString lastText() const { return this->LastText; }

Q_SIGNALS:
  /// The text shown beside the pointer changed.
  void noteText(const QString& text);
  /// The key under the pointer (-1: none), for the piano legend.
  void keyChanged(int key);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void setOn(bool on);
  void watchView(pqView* view);
  void schedulePick();
  void pick();
  /// The mapping of the ray that names the notes, read again after the ray updates.
  bool readMapping(QString& why);
  /// The world point under display position (x, y) and the data it is in; false for none.
  bool findPoint(int x, int y, vtkSMSourceProxy*& input, int& port, double point[3]);
  /// `depth`: how far along the view ray from the near plane (0) to the far one (1).
  bool findInVolume(int x, int y, vtkSMSourceProxy*& input, int& port, double point[3], double& depth);
  bool findInImageSlice(int x, int y, vtkSMSourceProxy*& input, int& port, double point[3], double& depth);
  /// Fetches the probe's output to the client (rank 0).
  vtkDataSet* probe(vtkSMSourceProxy* input, int port, vtkSMProxy* geometry);
  void show(const QString& text);

  pqSonificationTransport* Transport;
  std::function<pqPipelineSource*()> MappingRay;
  QAction* Toggle = nullptr;
  QPointer<pqRenderView> View;
  QPointer<QObject> Watched;
  QPoint Position;
  bool Pending = false;
  bool Busy = false;
  QTimer Timer;
  QString LastText;
  int LastKey = -1;
  bool ShowsVolume = false; // a visible volume in the view (no hardware picking then)
  vtkNew<vtkSonicRecordedMapping> Mapping;
  QPointer<pqPipelineSource> MappedRay;
  bool MappingStale = true;
  // Kept between picks: the probe, its point and line sources, its mover.
  vtkSmartPointer<vtkSMSourceProxy> Probe;
  vtkSmartPointer<vtkSMProxy> PointSource;
  vtkSmartPointer<vtkSMProxy> LineSource;
  vtkSmartPointer<vtkSMProxy> Mover;
};

#endif
