// Errors and warnings of each ray's last update, for the dock's status next to the rays. The
// filter reports them with vtkErrorMacro/vtkWarningMacro (a ray that misses the data, equal
// points, a missing array), which reach ParaView's output window; this observes that window
// (events ErrorEvent and WarningEvent, so the Output Messages window still gets them),
// attributes a message to the ray whose filter object it names, and keeps, per ray, the
// messages of its last update: an update without messages clears them.
#ifndef pqSonificationRayMessages_h
#define pqSonificationRayMessages_h

#include <QMap>
#include <QObject>
#include <QPointer>
#include <QStringList>

class pqPipelineSource;
class vtkObject;

class pqSonificationRayMessages : public QObject
{
  Q_OBJECT
public:
  explicit pqSonificationRayMessages(QObject* parent);
  ~pqSonificationRayMessages() override;

  /// The messages of `ray`'s last update, one a line ("" when it had none).
  QString messages(pqPipelineSource* ray) const;

Q_SIGNALS:
  /// `ray`'s messages changed (after one of its updates).
  void changed(pqPipelineSource* ray);

private:
  void onMessage(vtkObject* window, unsigned long event, void* text);
  void onDataUpdated(pqPipelineSource* source);

  // Messages arrive during an update, before the source's dataUpdated.
  QMap<pqPipelineSource*, QStringList> Pending;
  QMap<pqPipelineSource*, QStringList> Shown;
  unsigned long Observers[2] = { 0, 0 };
};

#endif
