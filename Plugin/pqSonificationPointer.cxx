#include "pqSonificationPointer.h"

#include "pqSonificationMenu.h"
#include "pqSonificationRayActions.h"
#include "pqSonificationTransport.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqRepresentation.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"

#include "vtkCollection.h"
#include "vtkDataArray.h"
#include "vtkType.h"
#include "vtkDataSet.h"
#include "vtkMIDIMapping.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataMover.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSMInputProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMRepresentationProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSonicRecordedMapping.h"

#include <QAction>
#include <QMainWindow>
#include <QMouseEvent>
#include <QStatusBar>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace
{
// Samples along the view ray through a volume: the first visible one is the hit. 512 keep
// the step under a voxel for fields up to 512 along the ray's path through the box.
constexpr int VolumeSamples = 512;

// The world point at display (x, y) and depth z (0 near, 1 far).
void DisplayToWorld(vtkRenderer* renderer, int x, int y, double z, double world[3])
{
  renderer->SetDisplayPoint(x, y, z);
  renderer->DisplayToWorld();
  const double* w = renderer->GetWorldPoint();
  for (int i = 0; i < 3; ++i)
  {
    world[i] = w[i] / w[3];
  }
}

// The part of the segment a -> b inside the box, as fractions [t0, t1]; false if it misses.
bool ClipToBox(const double a[3], const double b[3], const double bounds[6], double& t0, double& t1)
{
  t0 = 0.0;
  t1 = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    const double d = b[i] - a[i];
    if (std::abs(d) < 1e-300)
    {
      if (a[i] < bounds[2 * i] || a[i] > bounds[2 * i + 1])
      {
        return false;
      }
      continue;
    }
    double lo = (bounds[2 * i] - a[i]) / d, hi = (bounds[2 * i + 1] - a[i]) / d;
    if (lo > hi)
    {
      std::swap(lo, hi);
    }
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return t0 <= t1;
}
} // namespace

pqSonificationPointer::pqSonificationPointer(pqSonificationTransport* transport,
  std::function<pqPipelineSource*()> mappingRay, QObject* parent)
  : QObject(parent)
  , Transport(transport)
  , MappingRay(std::move(mappingRay))
{
  this->Toggle = new QAction(tr("Listen at the Pointer"), this);
  this->Toggle->setObjectName("actionSonificationListenAtPointer");
  this->Toggle->setCheckable(true);
  this->Toggle->setShortcut(QKeySequence(tr("Ctrl+Shift+H")));
  this->Toggle->setShortcutContext(Qt::ApplicationShortcut);
  const QString tip = tr("Hear the note of the field under the mouse pointer in the render "
                         "view, with its name and value beside the pointer (%1)")
                        .arg(this->Toggle->shortcut().toString(QKeySequence::NativeText));
  this->Toggle->setToolTip(tip);
  this->Toggle->setStatusTip(tip);
  pqSonificationMenu::addAction("Live sound", this->Toggle);
  QObject::connect(this->Toggle, &QAction::toggled, this, &pqSonificationPointer::setOn);
  this->Timer.setSingleShot(true);
  QObject::connect(&this->Timer, &QTimer::timeout, this, &pqSonificationPointer::pick);
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::viewChanged, this,
    [this](pqView* view) {
      if (this->Toggle->isChecked())
      {
        this->watchView(view);
      }
    });
  // The notes follow the ray's mapping: read it again after the ray updates.
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(),
    &pqServerManagerModel::dataUpdated, this, [this](pqPipelineSource* source) {
      if (source == this->MappedRay)
      {
        this->MappingStale = true;
      }
    });
}

pqSonificationPointer::~pqSonificationPointer()
{
  this->watchView(nullptr);
}

void pqSonificationPointer::setOn(bool on)
{
  this->watchView(on ? pqActiveObjects::instance().activeView() : nullptr);
  this->MappingStale = true;
  if (!on)
  {
    this->Timer.stop();
    this->Pending = false;
    QToolTip::hideText();
    this->LastKey = -1;
    Q_EMIT this->keyChanged(-1);
    this->show(QString());
  }
  else if (!this->View)
  {
    this->show(tr("Listen at the pointer works in a render view: make one active."));
  }
}

void pqSonificationPointer::watchView(pqView* view)
{
  if (this->Watched)
  {
    this->Watched->removeEventFilter(this);
  }
  this->View = qobject_cast<pqRenderView*>(view);
  this->Watched = this->View ? this->View->widget() : nullptr;
  if (this->Watched)
  {
    // Mouse moves without a button held arrive only when the widget tracks the mouse.
    if (auto* widget = qobject_cast<QWidget*>(this->Watched.data()))
    {
      widget->setMouseTracking(true);
    }
    this->Watched->installEventFilter(this);
  }
}

bool pqSonificationPointer::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == this->Watched && event->type() == QEvent::MouseMove)
  {
    auto* mouse = static_cast<QMouseEvent*>(event);
    if (mouse->buttons() == Qt::NoButton)
    {
      // The sample clock at this motion: the latency of the note that answers it starts here.
      if (vtkSMProxy* player = this->Transport->player())
      {
        const pqScopedUndoExclude noUndo;
        player->InvokeCommand("MarkEvent");
      }
      this->Position = mouse->pos();
      this->Pending = true;
      this->schedulePick();
    }
  }
  else if (watched == this->Watched && event->type() == QEvent::Leave)
  {
    QToolTip::hideText();
  }
  return false; // the view handles the event as usual
}

void pqSonificationPointer::schedulePick()
{
  if (!this->Busy && !this->Timer.isActive())
  {
    this->Timer.start(0); // after the events already queued: the newest position wins
  }
}

bool pqSonificationPointer::readMapping(QString& why)
{
  pqPipelineSource* ray = this->MappingRay ? this->MappingRay() : nullptr;
  if (!ray)
  {
    const QList<pqPipelineSource*> rays = pqSonificationRayActions::allRays();
    ray = rays.isEmpty() ? nullptr : rays.front();
  }
  if (!ray)
  {
    why = tr("Create a ray on the field first: its mapping names the notes.");
    return false;
  }
  if (ray == this->MappedRay && !this->MappingStale && this->Mapping->IsValid())
  {
    return true;
  }
  this->MappedRay = ray;
  this->MappingStale = false;
  // The ray's modal segments (output 1) carry its mapping as field data: a few kilobytes.
  vtkSmartPointer<vtkSMProxy> mover;
  mover.TakeReference(ray->getProxy()->GetSessionProxyManager()->NewProxy("misc", "DataMover"));
  vtkSMPropertyHelper(mover, "Producer").Set(ray->getProxy());
  vtkSMPropertyHelper(mover, "PortNumber").Set(1);
  mover->UpdateVTKObjects();
  mover->InvokeCommand("Execute");
  auto* moved = vtkPVDataMover::SafeDownCast(mover->GetClientSideObject());
  vtkDataObject* segments = nullptr;
  for (int i = 0; moved && i < moved->GetNumberOfDataSets(); ++i)
  {
    if (moved->GetDataSetRank(i) == 0)
    {
      segments = moved->GetDataSetAtIndex(i);
    }
  }
  if (!segments || !this->Mapping->ReadFieldData(segments->GetFieldData()))
  {
    why = tr("%1 has no mapping yet (apply it).").arg(ray->getSMName());
    return false;
  }
  return true;
}

bool pqSonificationPointer::findInImageSlice(
  int x, int y, vtkSMSourceProxy*& input, int& port, double point[3], double& depth)
{
  // Image data shown as Slice (a texture ParaView's hardware picking does not see) or as Surface
  // (its box): the view ray meets the slice's plane or the box, computed here.
  vtkRenderer* renderer = this->View->getRenderViewProxy()->GetRenderer();
  double nearPoint[3], farPoint[3];
  DisplayToWorld(renderer, x, y, 0.0, nearPoint);
  DisplayToWorld(renderer, x, y, 1.0, farPoint);
  bool found = false;
  for (pqRepresentation* r : this->View->getRepresentations())
  {
    vtkSMProxy* rep = r->getProxy();
    vtkSMInputProperty* in = vtkSMInputProperty::SafeDownCast(rep->GetProperty("Input"));
    auto* source = in ? vtkSMSourceProxy::SafeDownCast(in->GetProxy(0)) : nullptr;
    const QString type = rep->GetProperty("Representation")
      ? QString(vtkSMPropertyHelper(rep, "Representation").GetAsString())
      : QString();
    const bool asSlice = type == "Slice" && rep->GetProperty("SliceMode");
    const bool surface = type == "Surface" || type == "Surface With Edges";
    if (!r->isVisible() || !source || (!asSlice && !surface))
    {
      continue;
    }
    const int sourcePort = static_cast<int>(in->GetOutputPortForConnection(0));
    vtkPVDataInformation* info = source->GetDataInformation(sourcePort);
    if (info->GetDataSetType() != VTK_IMAGE_DATA && info->GetDataSetType() != VTK_UNIFORM_GRID)
    {
      continue;
    }
    double bounds[6];
    int extent[6];
    info->GetBounds(bounds);
    info->GetExtent(extent);
    if (surface)
    {
      // The surface of image data is its box: where the view ray enters it (exact, and free of
      // the hardware picking's passes, which take seconds on a software renderer for a 256^3
      // block's 393 216 faces).
      double t0 = 0.0, t1 = 1.0;
      if (ClipToBox(nearPoint, farPoint, bounds, t0, t1) && (!found || t0 < depth))
      {
        found = true;
        depth = t0;
        input = source;
        port = sourcePort;
        for (int i = 0; i < 3; ++i)
        {
          point[i] = nearPoint[i] + t0 * (farPoint[i] - nearPoint[i]);
        }
      }
      continue;
    }
    // Slice Direction: XY Plane (5), YZ Plane (6), XZ Plane (7): the normal's axis.
    const int mode = vtkSMPropertyHelper(rep, "SliceMode").GetAsInt();
    const int axis = mode == 6 ? 0 : mode == 7 ? 1 : 2;
    const int cells = extent[2 * axis + 1] - extent[2 * axis];
    const int slice = std::min(std::max(vtkSMPropertyHelper(rep, "Slice").GetAsInt(), 0), std::max(cells, 0));
    const double plane = cells > 0
      ? bounds[2 * axis] + slice * (bounds[2 * axis + 1] - bounds[2 * axis]) / cells
      : bounds[2 * axis];
    const double d = farPoint[axis] - nearPoint[axis];
    if (std::abs(d) < 1e-300)
    {
      continue;
    }
    const double t = (plane - nearPoint[axis]) / d;
    double hit[3];
    bool inside = t >= 0.0 && t <= 1.0 && (!found || t < depth);
    for (int i = 0; i < 3 && inside; ++i)
    {
      hit[i] = i == axis ? plane : nearPoint[i] + t * (farPoint[i] - nearPoint[i]);
      inside = hit[i] >= bounds[2 * i] && hit[i] <= bounds[2 * i + 1];
    }
    if (inside)
    {
      found = true;
      depth = t;
      input = source;
      port = sourcePort;
      std::copy(hit, hit + 3, point);
    }
  }
  return found;
}

bool pqSonificationPointer::findInVolume(
  int x, int y, vtkSMSourceProxy*& input, int& port, double point[3], double& depth)
{
  // The first visible volume of the view, if any: ParaView's picking has no depth in a volume.
  vtkSMProxy* volume = nullptr;
  for (pqRepresentation* r : this->View->getRepresentations())
  {
    vtkSMProxy* rep = r->getProxy();
    if (r->isVisible() && rep->GetProperty("Representation") &&
      QString(vtkSMPropertyHelper(rep, "Representation").GetAsString()) == "Volume")
    {
      volume = rep;
      break;
    }
  }
  this->ShowsVolume = volume != nullptr;
  if (!volume)
  {
    return false;
  }
  vtkSMInputProperty* in = vtkSMInputProperty::SafeDownCast(volume->GetProperty("Input"));
  input = in ? vtkSMSourceProxy::SafeDownCast(in->GetProxy(0)) : nullptr;
  port = in ? static_cast<int>(in->GetOutputPortForConnection(0)) : 0;
  if (!input)
  {
    return false;
  }
  double bounds[6];
  input->GetDataInformation(port)->GetBounds(bounds);
  double nearPoint[3], farPoint[3], t0 = 0.0, t1 = 1.0;
  vtkRenderer* renderer = this->View->getRenderViewProxy()->GetRenderer();
  DisplayToWorld(renderer, x, y, 0.0, nearPoint);
  DisplayToWorld(renderer, x, y, 1.0, farPoint);
  if (!ClipToBox(nearPoint, farPoint, bounds, t0, t1))
  {
    return false;
  }
  double a[3], b[3];
  for (int i = 0; i < 3; ++i)
  {
    a[i] = nearPoint[i] + t0 * (farPoint[i] - nearPoint[i]);
    b[i] = nearPoint[i] + t1 * (farPoint[i] - nearPoint[i]);
  }
  vtkSMSessionProxyManager* pxm = input->GetSessionProxyManager();
  if (!this->LineSource)
  {
    this->LineSource.TakeReference(pxm->NewProxy("extended_sources", "HighResLineSource"));
  }
  vtkSMPropertyHelper(this->LineSource, "Point1").Set(a, 3);
  vtkSMPropertyHelper(this->LineSource, "Point2").Set(b, 3);
  vtkSMPropertyHelper(this->LineSource, "Resolution").Set(VolumeSamples - 1);
  this->LineSource->UpdateVTKObjects();
  vtkDataSet* line = this->probe(input, port, this->LineSource);
  if (!line)
  {
    return false;
  }
  // Front to back: the first sample inside the data that the opacity function shows.
  auto* opacity = vtkPiecewiseFunction::SafeDownCast(
    vtkSMPropertyHelper(volume, "ScalarOpacityFunction").GetAsProxy()
      ? vtkSMPropertyHelper(volume, "ScalarOpacityFunction").GetAsProxy()->GetClientSideObject()
      : nullptr);
  const char* colorArray = vtkSMPropertyHelper(volume, "ColorArrayName").GetAsString(4);
  vtkDataArray* colors = colorArray ? line->GetPointData()->GetArray(colorArray) : nullptr;
  vtkDataArray* valid = line->GetPointData()->GetArray("vtkValidPointMask");
  for (vtkIdType i = 0; i < line->GetNumberOfPoints(); ++i)
  {
    if (valid && valid->GetTuple1(i) == 0.0)
    {
      continue;
    }
    if (!opacity || !colors || opacity->GetValue(colors->GetTuple1(i)) > 0.0)
    {
      line->GetPoint(i, point);
      depth = t0 + (t1 - t0) * static_cast<double>(i) / (VolumeSamples - 1);
      return true;
    }
  }
  return false;
}

bool pqSonificationPointer::findPoint(
  int x, int y, vtkSMSourceProxy*& input, int& port, double point[3])
{
  // What the view shows that ParaView's picking does not see: volumes, image slices. The
  // nearer of the two wins.
  vtkSMSourceProxy* sliced = nullptr;
  int slicedPort = 0;
  double slicePoint[3], sliceDepth = 2.0, volumeDepth = 2.0;
  const bool inSlice = this->findInImageSlice(x, y, sliced, slicedPort, slicePoint, sliceDepth);
  const bool inVolume = this->findInVolume(x, y, input, port, point, volumeDepth);
  if (inSlice && (!inVolume || sliceDepth < volumeDepth))
  {
    input = sliced;
    port = slicedPort;
    std::copy(slicePoint, slicePoint + 3, point);
    return true;
  }
  if (inVolume || this->ShowsVolume)
  {
    return inVolume; // hardware picking would render the volume again for every pick
  }
  // ParaView's own picking: the cell under the pointer, then the exact point on it.
  vtkSMRenderViewProxy* view = this->View->getRenderViewProxy();
  const int region[4] = { x, y, x, y };
  vtkNew<vtkCollection> representations, selections;
  if (!view->SelectSurfaceCells(region, representations, selections, false) ||
    representations->GetNumberOfItems() == 0 || selections->GetNumberOfItems() == 0)
  {
    return false;
  }
  auto* rep = vtkSMRepresentationProxy::SafeDownCast(representations->GetItemAsObject(0));
  auto* selection = vtkSMSourceProxy::SafeDownCast(selections->GetItemAsObject(0));
  vtkSMInputProperty* in = rep ? vtkSMInputProperty::SafeDownCast(rep->GetProperty("Input")) : nullptr;
  input = in ? vtkSMSourceProxy::SafeDownCast(in->GetProxy(0)) : nullptr;
  port = in ? static_cast<int>(in->GetOutputPortForConnection(0)) : 0;
  if (!input || !selection)
  {
    return false;
  }
  double nearPoint[3], farPoint[3];
  DisplayToWorld(view->GetRenderer(), x, y, 0.0, nearPoint);
  DisplayToWorld(view->GetRenderer(), x, y, 1.0, farPoint);
  vtkSmartPointer<vtkSMProxy> helper;
  helper.TakeReference(input->GetSessionProxyManager()->NewProxy("misc", "PickingHelper"));
  vtkSMPropertyHelper(helper, "Input").Set(input);
  vtkSMPropertyHelper(helper, "Selection").Set(selection);
  vtkSMPropertyHelper(helper, "PointA").Set(nearPoint, 3);
  vtkSMPropertyHelper(helper, "PointB").Set(farPoint, 3);
  vtkSMPropertyHelper(helper, "SnapOnMeshPoint").Set(0);
  helper->UpdateVTKObjects();
  helper->UpdateProperty("Update", 1);
  vtkSMPropertyHelper(helper, "Intersection").UpdateValueFromServer();
  vtkSMPropertyHelper(helper, "Intersection").Get(point, 3);
  return true;
}

vtkDataSet* pqSonificationPointer::probe(vtkSMSourceProxy* input, int port, vtkSMProxy* geometry)
{
  vtkSMSessionProxyManager* pxm = input->GetSessionProxyManager();
  if (!this->Probe)
  {
    this->Probe.TakeReference(vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "ProbePoint")));
    this->Mover.TakeReference(pxm->NewProxy("misc", "DataMover"));
    if (!this->Probe || !this->Mover)
    {
      return nullptr;
    }
    vtkSMPropertyHelper(this->Mover, "Producer").Set(this->Probe);
    vtkSMPropertyHelper(this->Mover, "PortNumber").Set(0);
    this->Mover->UpdateVTKObjects();
  }
  vtkSMPropertyHelper(this->Probe, "Input").Set(input, port);
  vtkSMPropertyHelper(this->Probe, "Source").Set(geometry);
  this->Probe->UpdateVTKObjects();
  this->Probe->UpdatePipeline();
  this->Mover->InvokeCommand("Execute");
  auto* moved = vtkPVDataMover::SafeDownCast(this->Mover->GetClientSideObject());
  for (int i = 0; moved && i < moved->GetNumberOfDataSets(); ++i)
  {
    if (moved->GetDataSetRank(i) == 0)
    {
      return vtkDataSet::SafeDownCast(moved->GetDataSetAtIndex(i));
    }
  }
  return nullptr;
}

void pqSonificationPointer::pick()
{
  if (this->Busy || !this->Pending || !this->View || !this->Toggle->isChecked())
  {
    return;
  }
  this->Busy = true;
  this->Pending = false;
  // The dock's own proxies (probe, picking, player): no undo steps.
  const pqScopedUndoExclude noUndo;
  QWidget* widget = this->View->widget();
  const double ratio = widget->devicePixelRatioF();
  const QPoint where = this->Position;
  const int x = static_cast<int>(where.x() * ratio);
  const int y = static_cast<int>((widget->height() - 1 - where.y()) * ratio);
  QString why;
  vtkSMSourceProxy* input = nullptr;
  int port = 0;
  double point[3] = { 0, 0, 0 };
  QString text;
  int key = -1;
  double value = 0.0;
  if (!this->readMapping(why))
  {
    text = why;
  }
  else if (!this->findPoint(x, y, input, port, point))
  {
    text = QString(); // nothing under the pointer: the held note decays
  }
  else
  {
    if (!this->PointSource)
    {
      this->PointSource.TakeReference(
        input->GetSessionProxyManager()->NewProxy("extended_sources", "FixedRadiusPointSource"));
      vtkSMPropertyHelper(this->PointSource, "NumberOfPoints").Set(1);
      vtkSMPropertyHelper(this->PointSource, "Radius").Set(0.0);
    }
    vtkSMPropertyHelper(this->PointSource, "Center").Set(point, 3);
    this->PointSource->UpdateVTKObjects();
    vtkDataSet* probed = this->probe(input, port, this->PointSource);
    const char* name = this->Mapping->GetSourceArray();
    vtkDataArray* array = probed ? probed->GetPointData()->GetArray(name) : nullptr;
    vtkDataArray* valid = probed ? probed->GetPointData()->GetArray("vtkValidPointMask") : nullptr;
    if (!array || (valid && valid->GetTuple1(0) == 0.0))
    {
      text = tr("No %1 under the pointer.").arg(name);
    }
    else
    {
      value = this->Mapping->ValueOf(array, 0);
      key = this->Mapping->MapToKey(value);
      text = tr("%1  %2 = %3")
               .arg(key >= 0 ? QString::fromStdString(vtkMIDIMapping::KeyName(key)) : tr("silent"))
               .arg(name)
               .arg(value, 0, 'g', 5);
    }
  }
  if (key >= 0)
  {
    if (vtkSMProxy* player = this->Transport->player())
    {
      vtkSMPropertyHelper(player, "StreamNoteKey").Set(key);
      vtkSMPropertyHelper(player, "NoteA4Frequency").Set(this->Mapping->GetA4Frequency());
      vtkSMPropertyHelper(player, "StreamLabel")
        .Set(QString("%1 %2 %3 %4 %5")
               .arg(point[0], 0, 'g', 9)
               .arg(point[1], 0, 'g', 9)
               .arg(point[2], 0, 'g', 9)
               .arg(value, 0, 'g', 12)
               .arg(key)
               .toUtf8()
               .data());
      player->UpdateVTKObjects();
      player->InvokeCommand("StreamNote");
    }
  }
  if (key != this->LastKey)
  {
    this->LastKey = key;
    Q_EMIT this->keyChanged(key);
  }
  if (!text.isEmpty())
  {
    QToolTip::showText(widget->mapToGlobal(where + QPoint(16, 16)), text, widget);
  }
  else
  {
    QToolTip::hideText();
  }
  this->show(text);
  this->Busy = false;
  if (this->Pending)
  {
    this->schedulePick();
  }
}

void pqSonificationPointer::show(const QString& text)
{
  if (text != this->LastText)
  {
    this->LastText = text;
    Q_EMIT this->noteText(text);
  }
  if (auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget()))
  {
    if (text.isEmpty())
    {
      window->statusBar()->clearMessage();
    }
    else
    {
      window->statusBar()->showMessage(text, 3000);
    }
  }
}
