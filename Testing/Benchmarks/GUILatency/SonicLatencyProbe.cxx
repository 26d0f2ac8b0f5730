// A latency probe for the GUI benchmark (bench_gui_latency.py): a shared library that the
// benchmark preloads (LD_PRELOAD) into the real ParaView client while it plays a recorded
// QtTesting script. Not part of the plugin, never installed.
//
// For every event the script plays it writes one JSON line to $SONICVOLUME_LATENCY_LOG with
// what a user waits for after that action:
//   "sync_ms"    the event's own handler (button click, menu action, list selection), from
//                the moment the player starts it to the moment it returns;
//   "view_ms"    to the end of the last render of a render view before the next action (the
//                view updated), -1 when nothing was rendered;
//   "sound_ms"   to the first report of the dock's transport that the player is past
//                position 0 (the dock polls the player every 33 ms: that is the resolution),
//                -1 when nothing was heard;
//   "cpu_ms"     the CPU time the client used (all its threads, Mesa's included) from the
//                action to the end of that last render: the work, whatever else the machine
//                runs (view_ms also counts waiting for a core);
//   "sound_cpu_ms" the same to the first sound;
//   "renders"    how many renders ended in that window.
// A window lasts until the next event that is not a wait (process_events, pause, comment),
// so a script times an action by following it with a process_events event. The label is the
// event's object path's last two parts and its command, or the text of a preceding
// <pqevent object="" command="comment" arguments="label: ..."/>.
#include "SonicLatencyProbe.h"

#include "pqApplicationCore.h"
#include "pqEventPlayer.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "pqTestUtility.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkSMRenderViewProxy.h"

#include <QApplication>
#include <QFile>
#include <QStringList>
#include <QTextStream>
#include <QTimer>
#include <QWidget>

#include <algorithm>
#include <cstdlib>
#include <ctime>

SonicLatencyProbe::SonicLatencyProbe(const QString& logFile)
  : Log(new QFile(logFile))
{
  this->Clock.start();
  if (!this->Log->open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Text))
  {
    qWarning("SonicLatencyProbe: cannot write %s", qPrintable(logFile));
    this->Log.reset();
  }
}

SonicLatencyProbe::~SonicLatencyProbe() = default;

bool SonicLatencyProbe::IsWait(const QString& command)
{
  return command == "process_events" || command == "pause" || command == "comment";
}

double SonicLatencyProbe::ProcessCpuSeconds()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double SonicLatencyProbe::msSinceStart(qint64 t) const
{
  return t < 0 ? -1.0 : (t - this->Current.start) / 1e6;
}

bool SonicLatencyProbe::connectToParaView()
{
  pqApplicationCore* core = pqApplicationCore::instance();
  pqTestUtility* testing = core ? core->testUtility() : nullptr;
  if (!testing || !testing->eventPlayer())
  {
    return false;
  }
  QObject::connect(testing->eventPlayer(), &pqEventPlayer::eventAboutToBePlayed, this,
    &SonicLatencyProbe::onEventAboutToBePlayed);
  QObject::connect(testing->eventPlayer(), &pqEventPlayer::eventPlayed, this,
    &SonicLatencyProbe::onEventPlayed);
  QObject::connect(testing, QOverload<>::of(&pqTestUtility::playbackStopped), this,
    &SonicLatencyProbe::flush);
  pqServerManagerModel* model = core->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::viewAdded, this, &SonicLatencyProbe::watchView);
  for (pqView* view : model->findItems<pqView*>())
  {
    this->watchView(view);
  }
  return true;
}

void SonicLatencyProbe::onEventAboutToBePlayed(
  const QString& object, const QString& command, const QString& arguments)
{
  if (command == "comment" && arguments.startsWith("label: "))
  {
    this->NextLabel = arguments.mid(7);
    return;
  }
  if (IsWait(command))
  {
    return; // the timed action's window goes on
  }
  this->flush();
  this->watchTransport();
  const QStringList parts = object.split('/');
  this->Current.label = !this->NextLabel.isEmpty()
    ? this->NextLabel
    : QString("%1 %2 %3")
        .arg(parts.mid(std::max(0, static_cast<int>(parts.size()) - 2)).join('/'), command, arguments);
  this->NextLabel.clear();
  this->Current.cpuStart = ProcessCpuSeconds();
  this->Current.start = this->Clock.nsecsElapsed();
}

void SonicLatencyProbe::onEventPlayed(const QString&, const QString& command, const QString&)
{
  if (this->Current.start >= 0 && this->Current.played < 0 && !IsWait(command))
  {
    this->Current.played = this->Clock.nsecsElapsed();
  }
}

void SonicLatencyProbe::onPosition(double seconds)
{
  if (this->Current.start >= 0 && this->Current.firstSound < 0 && seconds > 0)
  {
    this->Current.firstSound = this->Clock.nsecsElapsed();
    this->Current.cpuAtSound = ProcessCpuSeconds();
  }
}

void SonicLatencyProbe::OnRenderEnd(vtkObject*, unsigned long, void* client, void*)
{
  auto* self = static_cast<SonicLatencyProbe*>(client);
  if (self->Current.start >= 0)
  {
    self->Current.lastRender = self->Clock.nsecsElapsed();
    self->Current.cpuAtView = ProcessCpuSeconds();
    ++self->Current.renders;
  }
}

void SonicLatencyProbe::watchView(pqView* view)
{
  auto* render = qobject_cast<pqRenderView*>(view);
  vtkRenderWindow* window = render ? render->getRenderViewProxy()->GetRenderWindow() : nullptr;
  if (!window || this->Watched.contains(window))
  {
    return;
  }
  this->Watched.insert(window);
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&SonicLatencyProbe::OnRenderEnd);
  callback->SetClientData(this);
  window->AddObserver(vtkCommand::EndEvent, callback);
}

void SonicLatencyProbe::watchTransport()
{
  // A string-based connection: the probe needs no header of the plugin.
  for (QWidget* top : QApplication::topLevelWidgets())
  {
    for (QObject* object : top->findChildren<QObject*>())
    {
      if (object->inherits("pqSonificationTransport") && !object->property("sonicLatencyProbe").toBool())
      {
        object->setProperty("sonicLatencyProbe", true);
        QObject::connect(object, SIGNAL(positionChanged(double)), this, SLOT(onPosition(double)));
      }
    }
  }
}

void SonicLatencyProbe::flush()
{
  if (this->Current.start < 0 || !this->Log)
  {
    this->Current = Window();
    return;
  }
  QString label = this->Current.label;
  label.replace('\\', "\\\\").replace('"', "\\\"");
  QTextStream out(this->Log.get());
  const double cpu =
    this->Current.cpuAtView < 0 ? -1.0 : 1e3 * (this->Current.cpuAtView - this->Current.cpuStart);
  const double soundCpu =
    this->Current.cpuAtSound < 0 ? -1.0 : 1e3 * (this->Current.cpuAtSound - this->Current.cpuStart);
  out << QString("{\"event\": \"%1\", \"sync_ms\": %2, \"view_ms\": %3, \"sound_ms\": %4, "
                 "\"cpu_ms\": %5, \"sound_cpu_ms\": %7, \"renders\": %6}\n")
           .arg(label)
           .arg(this->msSinceStart(this->Current.played), 0, 'f', 2)
           .arg(this->msSinceStart(this->Current.lastRender), 0, 'f', 2)
           .arg(this->msSinceStart(this->Current.firstSound), 0, 'f', 2)
           .arg(cpu, 0, 'f', 2)
           .arg(this->Current.renders)
           .arg(soundCpu, 0, 'f', 2);
  out.flush();
  this->Current = Window();
}

namespace
{
// Runs when the QApplication is constructed (the library is preloaded, so before ParaView
// makes its main window): waits for ParaView's test utility, then hooks it.
void StartProbe()
{
  const char* file = std::getenv("SONICVOLUME_LATENCY_LOG");
  if (!file || !*file)
  {
    return;
  }
  auto* probe = new SonicLatencyProbe(QString::fromLocal8Bit(file));
  probe->setParent(QCoreApplication::instance());
  auto* retry = new QTimer(probe);
  retry->setInterval(10);
  QObject::connect(retry, &QTimer::timeout, probe, [probe, retry]() {
    if (probe->connectToParaView())
    {
      retry->stop();
    }
  });
  retry->start();
}
// The client's own children (Open MPI's daemon for its singleton start) must not load the
// probe: it needs the client's libraries, and the daemon then fails to start. Runs when the
// library is loaded, before main.
struct ForgetPreload
{
  ForgetPreload() { unsetenv("LD_PRELOAD"); }
} TheForgetPreload;
} // namespace
Q_COREAPP_STARTUP_FUNCTION(StartProbe)
