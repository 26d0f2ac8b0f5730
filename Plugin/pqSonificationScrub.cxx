#include "pqSonificationScrub.h"

#include "pqSonificationLiveLine.h"
#include "pqSonificationMenu.h"
#include "pqSonificationTransport.h"

#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqSettings.h"
#include "pqUndoStack.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkPVDataMover.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"

#include <QAction>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

namespace
{
const char* const OnKey = "SonicVolume/ScrubWhileDragging";
const char* const ModeKey = "SonicVolume/ScrubPreview";
const char* const SecondsKey = "SonicVolume/ScrubSeconds";

QString PointsLabel(const double p[6])
{
  QStringList values;
  for (int i = 0; i < 6; ++i)
  {
    values.push_back(QString::number(p[i], 'g', 17)); // exact: the checks re-render these rays
  }
  return values.join(' ');
}

// Equal end points but for rounding (1e-9 of the coordinates' size).
bool SamePoints(const double a[6], const double b[6])
{
  for (int i = 0; i < 6; ++i)
  {
    if (std::abs(a[i] - b[i]) > 1e-9 * (1.0 + std::abs(a[i]) + std::abs(b[i])))
    {
      return false;
    }
  }
  return true;
}
} // namespace

pqSonificationScrub::pqSonificationScrub(pqSonificationTransport* transport, QObject* parent)
  : QObject(parent)
  , Transport(transport)
{
  pqSettings* settings = pqApplicationCore::instance()->settings();
  this->Toggle = new QAction(tr("Sound While Dragging"), this);
  this->Toggle->setObjectName("actionSonificationScrub");
  this->Toggle->setCheckable(true);
  this->Toggle->setChecked(settings->value(OnKey, true).toBool());
  this->Toggle->setShortcut(QKeySequence(tr("Ctrl+Shift+D")));
  this->Toggle->setShortcutContext(Qt::ApplicationShortcut);
  const QString tip = tr("While a ray's line is dragged, hear a short preview of the ray where it "
                         "is now, and see it re-marched (%1)")
                        .arg(this->Toggle->shortcut().toString(QKeySequence::NativeText));
  this->Toggle->setToolTip(tip);
  this->Toggle->setStatusTip(tip);
  pqSonificationMenu::addAction("Live sound", this->Toggle);
  QObject::connect(this->Toggle, &QAction::toggled, this, [](bool on) {
    pqApplicationCore::instance()->settings()->setValue(OnKey, on);
  });
  this->Mode = settings->value(ModeKey, static_cast<int>(Sweep)).toInt() == Chord ? Chord : Sweep;
  this->Seconds = std::min(std::max(settings->value(SecondsKey, 0.5).toDouble(), 0.2), 1.0);
  this->PreviewTimer.setSingleShot(true);
  this->MoveTimer.setSingleShot(true);
  QObject::connect(&this->PreviewTimer, &QTimer::timeout, this, &pqSonificationScrub::runPreview);
  QObject::connect(&this->MoveTimer, &QTimer::timeout, this, &pqSonificationScrub::runMove);
}

pqSonificationScrub::~pqSonificationScrub() = default;

void pqSonificationScrub::follow(pqSonificationLiveLine* line)
{
  this->Line = line;
  QObject::connect(line, &pqSonificationLiveLine::dragStarted, this, &pqSonificationScrub::dragStarted);
  QObject::connect(line, &pqSonificationLiveLine::dragMoved, this, &pqSonificationScrub::dragMoved);
  QObject::connect(line, &pqSonificationLiveLine::dragEnded, this, &pqSonificationScrub::dragEnded);
}

bool pqSonificationScrub::isOn() const
{
  return this->Toggle->isChecked();
}

void pqSonificationScrub::setPreviewMode(int mode)
{
  this->Mode = mode == Chord ? Chord : Sweep;
  pqApplicationCore::instance()->settings()->setValue(ModeKey, this->Mode);
}

void pqSonificationScrub::setPreviewSeconds(double seconds)
{
  this->Seconds = std::min(std::max(std::isfinite(seconds) ? seconds : 0.5, 0.2), 1.0);
  pqApplicationCore::instance()->settings()->setValue(SecondsKey, this->Seconds);
}

bool pqSonificationScrub::preparePreview(pqPipelineSource* ray)
{
  // The dock's own proxies, not the user's pipeline: no undo step, not registered (so not in
  // the Pipeline Browser, state files or traces).
  const pqScopedUndoExclude noUndo;
  vtkSMSessionProxyManager* pxm = ray->getProxy()->GetSessionProxyManager();
  this->Preview.TakeReference(
    vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "RaySonification")));
  if (!this->Preview)
  {
    Q_EMIT this->status(tr("Cannot sound the drag: no Ray Sonification proxy."));
    return false;
  }
  // Every setting of the ray (its input, array, mapping, sound), then a short single sweep.
  this->Preview->Copy(ray->getProxy());
  vtkSMPropertyHelper(this->Preview, "TimeMode").Set(1); // Total Duration
  vtkSMPropertyHelper(this->Preview, "TotalDuration").Set(this->Seconds);
  vtkSMPropertyHelper(this->Preview, "NumberOfRays").Set(1);
  vtkSMPropertyHelper(this->Preview, "AudioForEachRay").Set(0);
  this->Preview->UpdateVTKObjects();
  this->Mover = nullptr;
  this->MoverPort = -1;
  return true;
}

void pqSonificationScrub::releasePreview()
{
  this->Mover = nullptr;
  this->MoverPort = -1;
  this->Preview = nullptr;
}

void pqSonificationScrub::dragStarted(pqPipelineSource* ray)
{
  this->PreviewTimer.stop();
  this->MoveTimer.stop();
  this->PreviewWanted = false;
  this->MoveWanted = false;
  this->HasSounded = false;
  this->Updates = 0;
  this->Folded = 0;
  this->PreviewCostMs = 0;
  this->MoveCostMs = 0;
  this->LastPreview.invalidate();
  this->LastMove.invalidate();
  this->Ray = nullptr;
  if (!this->isOn() || !ray || !this->Line)
  {
    return;
  }
  if (this->Transport->isPlaying() || this->Transport->isPaused())
  {
    this->Transport->stop(); // the whole scan would sound over the previews
  }
  if (this->preparePreview(ray))
  {
    this->Ray = ray;
    this->DragCpu = std::clock();
    this->DragWall.start();
  }
}

void pqSonificationScrub::dragMoved(pqPipelineSource* ray)
{
  if (!this->Ray || ray != this->Ray)
  {
    return;
  }
  // The sample clock at this motion: the latency of the sound that answers it starts here.
  if (vtkSMProxy* player = this->Transport->player())
  {
    const pqScopedUndoExclude noUndo;
    player->InvokeCommand("MarkEvent");
  }
  if (this->PreviewWanted)
  {
    ++this->Folded; // the previous motion had not sounded yet: this one replaces it
  }
  this->PreviewWanted = true;
  this->schedulePreview();
}

void pqSonificationScrub::dragEnded(pqPipelineSource* ray)
{
  if (!this->Ray || ray != this->Ray)
  {
    return;
  }
  this->PreviewTimer.stop();
  this->MoveTimer.stop();
  double points[6];
  this->Line->draggedPoints(ray, points, points + 3);
  // The release point sounds if the last preview did not (the live line applies the ray).
  if (!this->Busy && (!this->HasSounded || !SamePoints(points, this->Sounded)))
  {
    this->soundPreview(points);
    ++this->Updates;
  }
  this->PreviewWanted = false;
  this->MoveWanted = false;
  Q_EMIT this->status(tr("%1 previews while dragging (%2 motions folded into newer ones).")
                        .arg(this->Updates)
                        .arg(this->Folded));
  if (std::getenv("SONICVOLUME_SCRUB_STATS"))
  {
    // For the benchmarks (Testing/Benchmarks/bench_live_gui.py): the process's CPU over the drag
    // (all its threads: the filters', OpenAL's, the player's), in cores.
    const double cpu = static_cast<double>(std::clock() - this->DragCpu) / CLOCKS_PER_SEC;
    const double wall = this->DragWall.elapsed() / 1000.0;
    std::printf("sonicvolume scrub: %d previews, %d motions folded, %.3f s CPU over %.3f s: %.2f cores\n",
      this->Updates, this->Folded, cpu, wall, wall > 0 ? cpu / wall : 0.0);
    std::fflush(stdout);
  }
  this->releasePreview();
  this->Ray = nullptr;
}

void pqSonificationScrub::schedulePreview()
{
  if (this->Busy || this->PreviewTimer.isActive())
  {
    return; // the wanted preview runs when the current work or the timer ends
  }
  // Not sooner than a crossfade (10 ms: the player could not start it anyway) or half the last
  // preview's cost after the last one.
  qint64 wait = 0;
  if (this->LastPreview.isValid())
  {
    wait = std::max<qint64>(10, this->PreviewCostMs / 2) - this->LastPreview.elapsed();
  }
  if (wait <= 0)
  {
    this->runPreview(); // now, inside the motion's own event: before the view redraws
  }
  else
  {
    this->PreviewTimer.start(static_cast<int>(wait));
  }
}

void pqSonificationScrub::runPreview()
{
  if (this->Busy || !this->PreviewWanted || !this->Ray || !this->Preview)
  {
    return;
  }
  this->Busy = true;
  this->PreviewWanted = false;
  QElapsedTimer cost;
  cost.start();
  double points[6];
  this->Line->draggedPoints(this->Ray, points, points + 3);
  if (this->HasSounded && SamePoints(points, this->Sounded))
  {
    // The line has not moved since the last preview (ParaView 5.13 announces every motion
    // twice, the second within rounding of the first): nothing new to hear.
    this->Busy = false;
    return;
  }
  this->soundPreview(points);
  ++this->Updates;
  this->PreviewCostMs = cost.elapsed();
  this->LastPreview.start();
  this->Busy = false;
  this->MoveWanted = true;
  this->scheduleMove();
  if (this->PreviewWanted)
  {
    this->schedulePreview();
  }
}

void pqSonificationScrub::scheduleMove()
{
  if (this->Busy || this->MoveTimer.isActive())
  {
    return;
  }
  // The ray's own update costs its whole scan (a Total Duration of audio synthesised again)
  // and a redraw, 40-100 ms here: at most every 100 ms, and never more than a third of the
  // time, so the previews (what is heard) keep the GUI thread. The line widget itself follows
  // the pointer at every motion.
  qint64 wait = 0;
  if (this->LastMove.isValid())
  {
    wait = std::max<qint64>(100, 2 * this->MoveCostMs) - this->LastMove.elapsed();
  }
  this->MoveTimer.start(static_cast<int>(std::max<qint64>(0, wait)));
}

void pqSonificationScrub::runMove()
{
  if (this->Busy || !this->MoveWanted || !this->Ray)
  {
    return;
  }
  this->Busy = true;
  this->MoveWanted = false;
  QElapsedTimer cost;
  cost.start();
  double points[6];
  this->Line->draggedPoints(this->Ray, points, points + 3);
  this->moveRayInPlace(points);
  this->MoveCostMs = cost.elapsed();
  this->LastMove.start();
  this->Busy = false;
  if (this->PreviewWanted)
  {
    this->schedulePreview();
  }
  if (this->MoveWanted)
  {
    this->scheduleMove();
  }
}

bool pqSonificationScrub::soundPreview(const double points[6])
{
  const pqScopedUndoExclude noUndo;
  vtkSMProxy* player = this->Transport->player();
  if (!player || !this->Preview)
  {
    return false;
  }
  vtkSMPropertyHelper(this->Preview, "Point1").Set(points, 3);
  vtkSMPropertyHelper(this->Preview, "Point2").Set(points + 3, 3);
  this->Preview->UpdateVTKObjects();
  this->Preview->UpdatePipeline();
  // The sweep's audio (output 0), or for a chord only the modes (output 2, a few rows).
  const int port = this->Mode == Chord ? 2 : 0;
  if (!this->Mover || this->MoverPort != port)
  {
    this->Mover.TakeReference(this->Preview->GetSessionProxyManager()->NewProxy("misc", "DataMover"));
    if (!this->Mover)
    {
      return false;
    }
    vtkSMPropertyHelper(this->Mover, "Producer").Set(this->Preview);
    vtkSMPropertyHelper(this->Mover, "PortNumber").Set(port);
    this->Mover->UpdateVTKObjects();
    this->MoverPort = port;
  }
  this->Mover->InvokeCommand("Execute");
  vtkDataObject* preview = nullptr;
  auto* moved = vtkPVDataMover::SafeDownCast(this->Mover->GetClientSideObject());
  for (int i = 0; moved && i < moved->GetNumberOfDataSets(); ++i)
  {
    if (moved->GetDataSetRank(i) == 0) // the filter gathers its result on the first rank
    {
      preview = moved->GetDataSetAtIndex(i);
    }
  }
  auto* algorithm = vtkAlgorithm::SafeDownCast(player->GetClientSideObject());
  if (!preview || !algorithm)
  {
    Q_EMIT this->status(tr("The preview of the dragged ray did not reach the client."));
    return false;
  }
  algorithm->SetInputDataObject(0, preview);
  vtkSMPropertyHelper(player, "PreviewDuration").Set(this->Seconds);
  vtkSMPropertyHelper(player, "StreamStart").Set(0.0);
  vtkSMPropertyHelper(player, "StreamLength").Set(-1.0);
  vtkSMPropertyHelper(player, "StreamLabel").Set(PointsLabel(points).toUtf8().data());
  player->UpdateVTKObjects();
  player->InvokeCommand(this->Mode == Chord ? "StreamChord" : "StreamAudio");
  player->UpdatePropertyInformation(player->GetProperty("LastError"));
  const QString error = vtkSMPropertyHelper(player, "LastError").GetAsString();
  std::copy(points, points + 6, this->Sounded);
  this->HasSounded = true;
  if (!error.isEmpty())
  {
    Q_EMIT this->status(error);
    return false;
  }
  return true;
}

void pqSonificationScrub::moveRayInPlace(const double points[6])
{
  if (!this->Ray)
  {
    return;
  }
  vtkSMProxy* proxy = this->Ray->getProxy();
  {
    // No undo step per motion: the end of the drag is the one (pqSonificationLiveLine).
    const pqScopedUndoExclude noUndo;
    vtkSMPropertyHelper(proxy, "Point1").Set(points, 3);
    vtkSMPropertyHelper(proxy, "Point2").Set(points + 3, 3);
    proxy->UpdateVTKObjects();
  }
  this->Ray->updatePipeline();
  this->Ray->renderAllViews();
}
