#include "pqSonificationTransport.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkMIDIMapping.h"
#include "vtkNew.h"
#include "vtkPVDataMover.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// Left and right channels of an audio table: Left/Right when spatialised, else Mono twice.
bool Channels(vtkTable* table, vtkDataArray*& left, vtkDataArray*& right, double& rate)
{
  auto column = [table](const char* name) {
    return vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  };
  left = column("Left");
  right = column("Right");
  if (!left || !right)
  {
    left = right = column("Mono");
  }
  vtkDataArray* sr = vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("SampleRate"));
  if (!left || !sr || sr->GetNumberOfTuples() < 1)
  {
    return false;
  }
  rate = sr->GetTuple1(0);
  return true;
}

// The player reports its failures in LastError, which the dock shows in its status line; an
// observer keeps them out of ParaView's output window, as before the proxy played.
void IgnoreError(vtkObject*, unsigned long, void*, void*) {}
} // namespace

pqSonificationTransport::pqSonificationTransport(QObject* parent)
  : QObject(parent)
{
  this->Timer.setInterval(33); // ~30 Hz cursor
  QObject::connect(&this->Timer, &QTimer::timeout, this, &pqSonificationTransport::tick);
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(),
    &pqServerManagerModel::preServerRemoved, this, &pqSonificationTransport::forgetPlayer);
}

pqSonificationTransport::~pqSonificationTransport()
{
  this->showCursor(false);
  if (this->Cursor)
  {
    this->Cursor->Delete();
    this->CursorSource->Delete();
  }
  // Releasing the proxy deletes the vtkSonicAudioPlayer, which stops and closes the device.
}

vtkSMProxy* pqSonificationTransport::player()
{
  const pqScopedUndoExclude noUndo; // the dock's own proxy: no undo step
  if (this->Player)
  {
    return this->Player;
  }
  pqServer* server = pqActiveObjects::instance().activeServer();
  if (!server)
  {
    this->Error = tr("No session to play in.");
    return nullptr;
  }
  this->Player.TakeReference(server->proxyManager()->NewProxy("sonicvolume_players", "AudioPlayer"));
  if (!this->Player)
  {
    this->Error = tr("The AudioPlayer proxy is missing (is the SonicVolume plugin loaded?).");
    return nullptr;
  }
  vtkSMPropertyHelper(this->Player, "Gain").Set(this->Gain); // the dock's gain, also for live sound
  this->Player->UpdateVTKObjects();
  if (auto* object = vtkObject::SafeDownCast(this->Player->GetClientSideObject()))
  {
    vtkNew<vtkCallbackCommand> ignore;
    ignore->SetCallback(&IgnoreError);
    // Lives as long as the player object (it goes with the proxy): never removed.
    object->AddObserver(vtkCommand::ErrorEvent, ignore);
  }
  return this->Player;
}

void pqSonificationTransport::forgetPlayer(pqServer*)
{
  if (this->Player)
  {
    this->Timer.stop();
    this->Player->InvokeCommand("Close");
    this->Player = nullptr;
  }
}

bool pqSonificationTransport::command(const char* name)
{
  const pqScopedUndoExclude noUndo; // the dock's own proxy: no undo step
  vtkSMProxy* p = this->player();
  if (!p)
  {
    return false;
  }
  p->InvokeCommand(name);
  p->UpdatePropertyInformation(p->GetProperty("LastError"));
  const QString error = vtkSMPropertyHelper(p, "LastError").GetAsString();
  if (!error.isEmpty())
  {
    this->Error = error;
    return false;
  }
  return true;
}

bool pqSonificationTransport::isPlaying()
{
  if (!this->Player)
  {
    return false;
  }
  this->Player->UpdatePropertyInformation(this->Player->GetProperty("Playing"));
  return vtkSMPropertyHelper(this->Player, "Playing").GetAsInt() != 0;
}

double pqSonificationTransport::position()
{
  if (!this->Player)
  {
    return 0.0;
  }
  this->Player->UpdatePropertyInformation(this->Player->GetProperty("Position"));
  return vtkSMPropertyHelper(this->Player, "Position").GetAsDouble();
}

vtkDataObject* pqSonificationTransport::fetchData(pqPipelineSource* source, int port, bool update)
{
  // The player and the data movers are the dock's own proxies, not the user's pipeline: their
  // property changes are no undo steps.
  const pqScopedUndoExclude noUndo;
  if (!source)
  {
    return nullptr;
  }
  if (update)
  {
    source->updatePipeline();
  }
  vtkSMSessionProxyManager* pxm = source->getProxy()->GetSessionProxyManager();
  vtkSmartPointer<vtkSMProxy> mover;
  mover.TakeReference(pxm->NewProxy("misc", "DataMover"));
  if (!mover)
  {
    return nullptr;
  }
  vtkSMPropertyHelper(mover, "Producer").Set(source->getProxy());
  vtkSMPropertyHelper(mover, "PortNumber").Set(port);
  mover->UpdateVTKObjects();
  mover->InvokeCommand("Execute");
  auto* data = vtkPVDataMover::SafeDownCast(mover->GetClientSideObject());
  for (int i = 0; data && i < data->GetNumberOfDataSets(); ++i)
  {
    if (data->GetDataSetRank(i) == 0)
    {
      if (vtkDataObject* object = data->GetDataSetAtIndex(i))
      {
        object->Register(nullptr);
        return object;
      }
    }
  }
  return nullptr;
}

vtkTable* pqSonificationTransport::fetchTable(pqPipelineSource* source, int port)
{
  vtkSmartPointer<vtkDataObject> data;
  data.TakeReference(fetchData(source, port, true));
  vtkTable* table = vtkTable::SafeDownCast(data);
  if (table)
  {
    table->Register(nullptr);
  }
  return table;
}

QVector<double> pqSonificationTransport::fetchThresholds(pqPipelineSource* ray)
{
  vtkSmartPointer<vtkDataObject> segments;
  segments.TakeReference(fetchData(ray, 1, false));
  auto* thresholds = segments
    ? vtkDataArray::SafeDownCast(segments->GetFieldData()->GetAbstractArray("MIDI_Thresholds"))
    : nullptr;
  QVector<double> values;
  for (vtkIdType i = 0; thresholds && i < thresholds->GetNumberOfTuples(); ++i)
  {
    values.push_back(thresholds->GetTuple1(i));
  }
  return values;
}

bool pqSonificationTransport::readScan(vtkTable* audio)
{
  vtkFieldData* fd = audio ? audio->GetFieldData() : nullptr;
  auto array = [fd](const char* name, int components) {
    vtkDataArray* a = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
    return a && a->GetNumberOfComponents() == components && a->GetNumberOfTuples() > 0 ? a : nullptr;
  };
  vtkDataArray* entry = array("ScanEntry", 3);
  vtkDataArray* exit = array("ScanExit", 3);
  vtkDataArray* duration = array("ScanDuration", 1);
  this->HasScan = entry && exit && duration;
  if (this->HasScan)
  {
    entry->GetTuple(0, this->Entry);
    exit->GetTuple(0, this->Exit);
    this->ScanSeconds = duration->GetTuple1(0);
  }
  return this->HasScan;
}

bool pqSonificationTransport::play(const QList<pqPipelineSource*>& rays, bool loop, double gain)
{
  const pqScopedUndoExclude noUndo; // the dock's own proxy: no undo step
  if (rays.isEmpty())
  {
    this->Error = tr("No audible ray: create one, or unmute.");
    return false;
  }
  vtkSMProxy* p = this->player();
  if (!p)
  {
    return false;
  }
  // One ray plays its own table; several are mixed here at 1/sqrt(n) (each is already limited
  // below full scale) to keep the sum bounded, into a table with the first ray's field data.
  vtkSmartPointer<vtkTable> audio;
  vtkSmartPointer<vtkFloatArray> left, right;
  double rate = 0.0;
  const float scale = 1.0f / std::sqrt(static_cast<float>(rays.size()));
  for (int r = 0; r < rays.size(); ++r)
  {
    vtkSmartPointer<vtkTable> table;
    table.TakeReference(fetchTable(rays[r], 0));
    vtkDataArray *l = nullptr, *rr = nullptr;
    double rayRate = 0.0;
    if (!table || !Channels(table, l, rr, rayRate))
    {
      this->Error = tr("%1 has no audio.").arg(rays[r]->getSMName());
      return false;
    }
    if (r == 0)
    {
      rate = rayRate;
      this->readScan(table); // the cursor's path: the first ray's sound source
      this->readModes(rays[r]);
      if (rays.size() == 1)
      {
        audio = table;
        break;
      }
      audio = vtkSmartPointer<vtkTable>::New();
      audio->GetFieldData()->ShallowCopy(table->GetFieldData());
      left = vtkSmartPointer<vtkFloatArray>::New();
      right = vtkSmartPointer<vtkFloatArray>::New();
      left->SetName("Left");
      right->SetName("Right");
      audio->AddColumn(left);
      audio->AddColumn(right);
    }
    else if (rayRate != rate)
    {
      this->Error = tr("Rays with different sample rates cannot be mixed.");
      return false;
    }
    const vtkIdType n = l->GetNumberOfTuples();
    for (vtkIdType i = left->GetNumberOfTuples(); i < n; ++i)
    {
      left->InsertNextValue(0.0f);
      right->InsertNextValue(0.0f);
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      left->SetValue(i, left->GetValue(i) + scale * static_cast<float>(l->GetTuple1(i)));
      right->SetValue(i, right->GetValue(i) + scale * static_cast<float>(rr->GetTuple1(i)));
    }
  }
  vtkSMPropertyHelper(p, "Loop").Set(loop ? 1 : 0);
  vtkSMPropertyHelper(p, "Gain").Set(gain);
  p->UpdateVTKObjects();
  // The player lives on the client (processes="client"), where the fetched table is.
  auto* algorithm = vtkAlgorithm::SafeDownCast(p->GetClientSideObject());
  if (!algorithm)
  {
    this->Error = tr("The AudioPlayer proxy has no client-side player.");
    return false;
  }
  algorithm->SetInputDataObject(0, audio);
  if (!this->command("Play"))
  {
    return false;
  }
  this->Paused = false;
  this->View = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  this->showCursor(this->HasScan);
  this->Timer.start();
  Q_EMIT this->stateChanged();
  return true;
}

void pqSonificationTransport::pause()
{
  if (this->Player)
  {
    this->command("Pause");
    this->Paused = true;
    Q_EMIT this->stateChanged();
  }
}

bool pqSonificationTransport::resume()
{
  // The player keeps its table: Play on the same table continues from its position.
  if (!this->Paused || !this->command("Play"))
  {
    return false;
  }
  this->Paused = false;
  this->showCursor(this->HasScan);
  this->Timer.start();
  Q_EMIT this->stateChanged();
  return true;
}

void pqSonificationTransport::stop()
{
  if (this->Player)
  {
    this->command("Stop");
  }
  this->Timer.stop();
  this->Paused = false;
  this->showCursor(false);
  this->setSoundingKey(-1);
  Q_EMIT this->stateChanged();
}

void pqSonificationTransport::seek(double seconds)
{
  const pqScopedUndoExclude noUndo; // the dock's own proxy: no undo step
  if (!this->HasScan)
  {
    return;
  }
  seconds = std::min(std::max(seconds, 0.0), this->ScanSeconds);
  if (this->Player && (this->isPlaying() || this->Paused))
  {
    vtkSMPropertyHelper(this->Player, "Seek").Set(seconds);
    this->Player->UpdateProperty("Seek", 1); // forced: seeking twice to the same time works
  }
  if (!this->View)
  {
    this->View = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  }
  this->showCursor(true);
  this->placeCursor(seconds);
  this->updateSoundingKey(seconds);
  Q_EMIT this->positionChanged(seconds);
}

bool pqSonificationTransport::cue(pqPipelineSource* ray)
{
  vtkSmartPointer<vtkTable> audio;
  audio.TakeReference(fetchTable(ray, 0));
  if (!this->readScan(audio))
  {
    this->Error = tr("%1 has no audio.").arg(ray ? ray->getSMName() : QString());
    return false;
  }
  this->readModes(ray);
  return true;
}

void pqSonificationTransport::readModes(pqPipelineSource* ray)
{
  this->ModeOnsets.clear();
  this->ModeEnds.clear();
  this->ModeKeys.clear();
  vtkSmartPointer<vtkTable> modes;
  modes.TakeReference(fetchTable(ray, 2));
  auto column = [&modes](const char* name) {
    return modes ? vtkDataArray::SafeDownCast(modes->GetColumnByName(name)) : nullptr;
  };
  vtkDataArray* onset = column("Onset");
  vtkDataArray* duration = column("Duration");
  vtkDataArray* key = column("MIDIKey");
  if (!onset || !duration || !key)
  {
    return;
  }
  for (vtkIdType i = 0; i < modes->GetNumberOfRows(); ++i)
  {
    this->ModeOnsets.push_back(onset->GetTuple1(i));
    this->ModeEnds.push_back(onset->GetTuple1(i) + duration->GetTuple1(i));
    this->ModeKeys.push_back(static_cast<int>(key->GetTuple1(i)));
  }
}

void pqSonificationTransport::updateSoundingKey(double seconds)
{
  // The last mode begun by `seconds` that has not ended (modes are in onset order).
  const auto begun = std::upper_bound(this->ModeOnsets.begin(), this->ModeOnsets.end(), seconds);
  const int i = static_cast<int>(begun - this->ModeOnsets.begin()) - 1;
  this->setSoundingKey(i >= 0 && seconds < this->ModeEnds[i] ? this->ModeKeys[i] : -1);
}

void pqSonificationTransport::setSoundingKey(int midi)
{
  if (midi != this->SoundingKey)
  {
    this->SoundingKey = midi; // else the last key stayed lit: -1 never differed
    Q_EMIT this->soundingKeyChanged(midi);
  }
}

void pqSonificationTransport::setLoop(bool loop)
{
  const pqScopedUndoExclude noUndo; // the dock's own proxy: no undo step
  if (this->Player)
  {
    vtkSMPropertyHelper(this->Player, "Loop").Set(loop ? 1 : 0);
    this->Player->UpdateVTKObjects();
  }
}

void pqSonificationTransport::setGain(double gain)
{
  const pqScopedUndoExclude noUndo; // the dock's own proxy: no undo step
  this->Gain = gain;
  if (this->Player)
  {
    vtkSMPropertyHelper(this->Player, "Gain").Set(gain);
    this->Player->UpdateVTKObjects();
  }
}

bool pqSonificationTransport::playNotes(const QVector<int>& keys, double seconds, double a4)
{
  const pqScopedUndoExclude noUndo; // the dock's own proxy: no undo step
  vtkSMProxy* p = this->player();
  if (!p)
  {
    return false;
  }
  vtkSMPropertyHelper(p, "NoteKeys").Set(keys.data(), static_cast<unsigned int>(keys.size()));
  vtkSMPropertyHelper(p, "NoteDuration").Set(seconds);
  vtkSMPropertyHelper(p, "NoteA4Frequency").Set(a4);
  p->UpdateVTKObjects();
  return this->command("PlayNotes");
}

int pqSonificationTransport::numberOfModes(pqPipelineSource* ray) const
{
  vtkSmartPointer<vtkTable> modes;
  modes.TakeReference(fetchTable(ray, 2));
  return modes ? static_cast<int>(modes->GetNumberOfRows()) : 0;
}

QString pqSonificationTransport::playMode(pqPipelineSource* ray, int index)
{
  const pqScopedUndoExclude noUndo; // the dock's own proxy: no undo step
  vtkSmartPointer<vtkTable> modes;
  modes.TakeReference(fetchTable(ray, 2));
  if (!modes || index < 0 || index >= modes->GetNumberOfRows())
  {
    return QString();
  }
  auto value = [&](const char* name) {
    vtkDataArray* a = vtkDataArray::SafeDownCast(modes->GetColumnByName(name));
    return a ? a->GetTuple1(index) : 0.0;
  };
  const double onset = value("Onset"), duration = value("Duration");
  const int key = static_cast<int>(value("MIDIKey"));
  // Hear it: the part of the ray's audio from the mode's onset for its duration, on the
  // player's live stream, so successive steps crossfade into each other without a click and
  // a step pressed before the last one ended replaces it. The audio's field data place the
  // cursor even when there is no device.
  vtkSmartPointer<vtkTable> audio;
  audio.TakeReference(fetchTable(ray, 0));
  this->readScan(audio);
  vtkSMProxy* p = this->player();
  bool heard = false;
  if (p && audio)
  {
    if (this->isPlaying() || this->Paused)
    {
      this->stop(); // the whole scan would sound over the step
    }
    if (auto* algorithm = vtkAlgorithm::SafeDownCast(p->GetClientSideObject()))
    {
      algorithm->SetInputDataObject(0, audio);
      vtkSMPropertyHelper(p, "StreamStart").Set(onset);
      vtkSMPropertyHelper(p, "StreamLength").Set(duration);
      vtkSMPropertyHelper(p, "StreamLabel").Set(QString("mode %1").arg(index).toUtf8().data());
      p->UpdateVTKObjects();
      heard = this->command("StreamAudio");
    }
  }
  QString where;
  if (this->HasScan)
  {
    // The sound source at the mode's onset: linear from ScanEntry to ScanExit in time.
    const double f = this->ScanSeconds > 0 ? std::min(std::max(onset / this->ScanSeconds, 0.0), 1.0) : 0.0;
    double x[3];
    for (int c = 0; c < 3; ++c)
    {
      x[c] = this->Entry[c] + f * (this->Exit[c] - this->Entry[c]);
    }
    where = tr(" at (%1, %2, %3)").arg(x[0], 0, 'g', 4).arg(x[1], 0, 'g', 4).arg(x[2], 0, 'g', 4);
  }
  QString text = tr("%1%2, %3 s")
                   .arg(QString::fromStdString(vtkMIDIMapping::KeyName(key)))
                   .arg(where)
                   .arg(onset, 0, 'f', 2);
  if (!heard)
  {
    text += tr(" (no audio device)");
  }
  this->View = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  this->showCursor(this->HasScan);
  this->placeCursor(onset);
  this->setSoundingKey(key);
  // The key stays lit while the mode sounds (a newer step takes over).
  const int step = ++this->Step;
  QTimer::singleShot(static_cast<int>(std::ceil(duration * 1000.0)), this, [this, step]() {
    if (step == this->Step && !this->isPlaying())
    {
      this->setSoundingKey(-1);
    }
  });
  return text;
}

void pqSonificationTransport::tick()
{
  if (!this->Player)
  {
    this->Timer.stop();
    return;
  }
  const double t = this->position();
  this->placeCursor(t);
  this->updateSoundingKey(t);
  Q_EMIT this->positionChanged(t);
  if (!this->isPlaying())
  {
    this->Timer.stop();
    this->setSoundingKey(-1);
    Q_EMIT this->stateChanged();
  }
}

void pqSonificationTransport::showCursor(bool show)
{
  if (!this->Cursor)
  {
    this->CursorSource = vtkSphereSource::New();
    this->CursorSource->SetThetaResolution(16);
    this->CursorSource->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(this->CursorSource->GetOutputPort());
    this->Cursor = vtkActor::New();
    this->Cursor->SetMapper(mapper);
    this->Cursor->GetProperty()->SetColor(1.0, 0.85, 0.1);
    this->Cursor->PickableOff();
  }
  if (!this->View)
  {
    return;
  }
  vtkRenderer* renderer = this->View->getRenderViewProxy()->GetRenderer();
  if (show && !renderer->HasViewProp(this->Cursor))
  {
    renderer->AddActor(this->Cursor);
  }
  else if (!show && renderer->HasViewProp(this->Cursor))
  {
    renderer->RemoveActor(this->Cursor);
  }
  this->View->render();
}

void pqSonificationTransport::placeCursor(double seconds)
{
  if (!this->View || !this->Cursor || !this->HasScan)
  {
    return;
  }
  // The sound source moves linearly from ScanEntry (t = 0) to ScanExit (t = ScanDuration).
  double fraction = this->ScanSeconds > 0 ? seconds / this->ScanSeconds : 0.0;
  fraction = std::min(std::max(fraction, 0.0), 1.0);
  double x[3], length2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    x[c] = this->Entry[c] + fraction * (this->Exit[c] - this->Entry[c]);
    length2 += (this->Exit[c] - this->Entry[c]) * (this->Exit[c] - this->Entry[c]);
  }
  this->CursorSource->SetCenter(x);
  this->CursorSource->SetRadius(std::max(0.015 * std::sqrt(length2), 1e-6));
  this->View->render();
}
