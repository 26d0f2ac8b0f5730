// The note-pattern match chosen in the dock's list, marked in the render view: its voxels as
// one opaque yellow box with dark edges, unlike the magenta of the other matches (which the
// query panel shows as outlines meanwhile, so the box shows among them). A client-side
// actor, like the playback cursor: it is a selection, not part of the pipeline, so no state
// file or undo step holds it.
#ifndef pqSonificationMatchMarker_h
#define pqSonificationMatchMarker_h

#include <QObject>
#include <QPointer>

class pqRenderView;
class vtkActor;
class vtkCubeSource;

class pqSonificationMatchMarker : public QObject
{
  Q_OBJECT
public:
  explicit pqSonificationMatchMarker(QObject* parent);
  ~pqSonificationMatchMarker() override;

  /// Marks the match from `a` to `b` (its first and last sample) in `view`; `pad` is how far
  /// the box reaches past the segment (about a voxel: the matched voxels touch the segment).
  void show(pqRenderView* view, const double a[3], const double b[3], double pad);
  /// Removes the mark (a new list, a failed run, the query deleted).
  void hide();
  bool isShown() const;

  /// What to frame for the match from `a` to `b` in data of bounds `data`: the segment's box
  /// grown to span at least half of the data's largest side on every axis, so the match
  /// is seen with its surroundings.
  static void contextBounds(const double a[3], const double b[3], const double data[6], double out[6]);

private:
  QPointer<pqRenderView> View;
  vtkCubeSource* Box = nullptr;
  vtkActor* Actor = nullptr;
};

#endif
