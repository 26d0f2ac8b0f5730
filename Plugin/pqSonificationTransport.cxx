#include "pqSonificationTransport.h"

#include "AudioPlayer.h"
#include "ModalSynth.h"
#include "ScaleMapping.h"

#include "pqActiveObjects.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPVDataMover.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
// Left and right channels of an audio table: Left/Right when spatialised, else Mono twice.
bool Channels(vtkTable* table, std::vector<float>& left, std::vector<float>& right, double& rate)
{
  auto column = [table](const char* name) {
    return vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  };
  vtkDataArray* l = column("Left");
  vtkDataArray* r = column("Right");
  if (!l || !r)
  {
    l = r = column("Mono");
  }
  vtkDataArray* sr = vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("SampleRate"));
  if (!l || !sr)
  {
    return false;
  }
  rate = sr->GetTuple1(0);
  left.resize(l->GetNumberOfTuples());
  right.resize(r->GetNumberOfTuples());
  for (vtkIdType n = 0; n < l->GetNumberOfTuples(); ++n)
  {
    left[n] = static_cast<float>(l->GetTuple1(n));
    right[n] = static_cast<float>(r->GetTuple1(n));
  }
  return true;
}
} // namespace

pqSonificationTransport::pqSonificationTransport(QObject* parent)
  : QObject(parent)
{
  this->Timer.setInterval(33); // ~30 Hz cursor
  QObject::connect(&this->Timer, &QTimer::timeout, this, &pqSonificationTransport::tick);
}

pqSonificationTransport::~pqSonificationTransport()
{
  this->showCursor(false);
  if (this->Cursor)
  {
    this->Cursor->Delete();
    this->CursorSource->Delete();
  }
}

bool pqSonificationTransport::ensureDevice()
{
  if (this->Player && this->Player->IsOpen())
  {
    return true;
  }
  if (this->DeviceTried)
  {
    return false;
  }
  this->DeviceTried = true;
  this->Player.reset(new sonicvolume::AudioPlayer);
  std::string error;
  if (!this->Player->Open(sonicvolume::PlaybackDevice(), error))
  {
    this->Error = QString::fromStdString(error);
    return false;
  }
  return true;
}

bool pqSonificationTransport::isPlaying() const
{
  return this->Player && this->Player->IsPlaying();
}

vtkTable* pqSonificationTransport::fetchTable(pqPipelineSource* source, int port)
{
  if (!source)
  {
    return nullptr;
  }
  source->updatePipeline();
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
      if (vtkTable* table = vtkTable::SafeDownCast(data->GetDataSetAtIndex(i)))
      {
        table->Register(nullptr);
        return table;
      }
    }
  }
  return nullptr;
}

bool pqSonificationTransport::play(const QList<pqPipelineSource*>& rays, bool loop, double gain)
{
  if (rays.isEmpty())
  {
    this->Error = tr("No audible ray: create one, or unmute.");
    return false;
  }
  if (!this->ensureDevice())
  {
    return false;
  }
  // Mix the rays (each already limited below full scale) at 1/sqrt(n) to keep the sum bounded.
  std::vector<float> left, right;
  double rate = 0.0;
  const float scale = 1.0f / std::sqrt(static_cast<float>(rays.size()));
  for (int r = 0; r < rays.size(); ++r)
  {
    vtkSmartPointer<vtkTable> table;
    table.TakeReference(fetchTable(rays[r], 0));
    std::vector<float> l, rr;
    double rayRate = 0.0;
    if (!table || !Channels(table, l, rr, rayRate))
    {
      this->Error = tr("%1 has no audio.").arg(rays[r]->getSMName());
      return false;
    }
    if (r == 0)
    {
      rate = rayRate;
      left.assign(l.size(), 0.0f);
      right.assign(l.size(), 0.0f);
      // The cursor's path: the first ray's scan through the data.
      vtkSmartPointer<vtkTable> modes;
      modes.TakeReference(fetchTable(rays[r], 2));
      this->ScanSeconds = static_cast<double>(l.size()) / rayRate;
      vtkSMPropertyHelper p1(rays[r]->getProxy(), "Point1"), p2(rays[r]->getProxy(), "Point2");
      double a[3], b[3];
      p1.Get(a, 3);
      p2.Get(b, 3);
      const double length = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
        (b[2] - a[2]) * (b[2] - a[2]));
      double entry = 0.0, exit = length;
      vtkDataArray* d = modes ? vtkDataArray::SafeDownCast(modes->GetColumnByName("Distance")) : nullptr;
      vtkDataArray* len = modes ? vtkDataArray::SafeDownCast(modes->GetColumnByName("Length")) : nullptr;
      if (d && len && d->GetNumberOfTuples() > 0)
      {
        const vtkIdType last = d->GetNumberOfTuples() - 1;
        entry = d->GetTuple1(0);
        exit = d->GetTuple1(last) + len->GetTuple1(last);
      }
      for (int c = 0; c < 3; ++c)
      {
        this->Entry[c] = a[c] + (b[c] - a[c]) * (length > 0 ? entry / length : 0.0);
        this->Exit[c] = a[c] + (b[c] - a[c]) * (length > 0 ? exit / length : 0.0);
      }
    }
    else if (rayRate != rate)
    {
      this->Error = tr("Rays with different sample rates cannot be mixed.");
      return false;
    }
    if (l.size() > left.size())
    {
      left.resize(l.size(), 0.0f);
      right.resize(l.size(), 0.0f);
    }
    for (size_t n = 0; n < l.size(); ++n)
    {
      left[n] += scale * l[n];
      right[n] += scale * rr[n];
    }
  }
  std::string error;
  if (!this->Player->SetAudio(left, right, rate, error))
  {
    this->Error = QString::fromStdString(error);
    return false;
  }
  this->Player->SetLoop(loop);
  this->Player->SetGain(gain);
  this->StopAt = -1.0;
  if (!this->Player->Play(error))
  {
    this->Error = QString::fromStdString(error);
    return false;
  }
  this->View = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  this->showCursor(true);
  this->Timer.start();
  Q_EMIT this->stateChanged();
  return true;
}

void pqSonificationTransport::pause()
{
  if (this->Player)
  {
    this->Player->Pause();
    Q_EMIT this->stateChanged();
  }
}

void pqSonificationTransport::stop()
{
  if (this->Player)
  {
    this->Player->Stop();
  }
  this->Timer.stop();
  this->showCursor(false);
  Q_EMIT this->stateChanged();
}

void pqSonificationTransport::setLoop(bool loop)
{
  if (this->Player)
  {
    this->Player->SetLoop(loop);
  }
}

void pqSonificationTransport::setGain(double gain)
{
  if (this->Player)
  {
    this->Player->SetGain(gain);
  }
}

double pqSonificationTransport::position() const
{
  return this->Player ? this->Player->Position() : 0.0;
}

bool pqSonificationTransport::playNotes(const QVector<int>& keys, double seconds, double a4)
{
  if (!this->ensureDevice())
  {
    return false;
  }
  std::vector<sonicvolume::Mode> modes;
  for (int i = 0; i < keys.size(); ++i)
  {
    sonicvolume::Mode mode;
    mode.key = keys[i];
    mode.frequency = sonicvolume::KeyToFrequency(keys[i], a4);
    mode.onset = i * seconds;
    mode.duration = seconds;
    mode.amplitude = 0.5;
    modes.push_back(mode);
  }
  sonicvolume::SynthParameters params;
  params.sampleRate = 48000.0;
  std::vector<float> samples;
  sonicvolume::SynthReport report;
  std::string error;
  if (!sonicvolume::Synthesize(modes, seconds * keys.size(), params, samples, report, error) ||
    !this->Player->SetAudio(samples, {}, params.sampleRate, error) || !this->Player->Play(error))
  {
    this->Error = QString::fromStdString(error);
    return false;
  }
  this->StopAt = -1.0;
  return true;
}

int pqSonificationTransport::numberOfModes(pqPipelineSource* ray) const
{
  vtkSmartPointer<vtkTable> modes;
  modes.TakeReference(fetchTable(ray, 2));
  return modes ? static_cast<int>(modes->GetNumberOfRows()) : 0;
}

QString pqSonificationTransport::playMode(pqPipelineSource* ray, int index)
{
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
  const double onset = value("Onset"), duration = value("Duration"), distance = value("Distance");
  const int key = static_cast<int>(value("MIDIKey"));
  double a[3], b[3];
  vtkSMPropertyHelper(ray->getProxy(), "Point1").Get(a, 3);
  vtkSMPropertyHelper(ray->getProxy(), "Point2").Get(b, 3);
  const double length = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
    (b[2] - a[2]) * (b[2] - a[2]));
  double x[3];
  for (int c = 0; c < 3; ++c)
  {
    x[c] = a[c] + (b[c] - a[c]) * (length > 0 ? distance / length : 0.0);
  }
  QString text = tr("%1 at (%2, %3, %4), %5 s")
                   .arg(QString::fromStdString(sonicvolume::KeyName(key)))
                   .arg(x[0], 0, 'g', 4)
                   .arg(x[1], 0, 'g', 4)
                   .arg(x[2], 0, 'g', 4)
                   .arg(onset, 0, 'f', 2);
  // Hear it: the ray's audio from the mode's onset for its duration.
  if (this->ensureDevice() && this->play({ ray }, false, this->Player->GetGain()))
  {
    this->Player->Seek(onset);
    this->StopAt = onset + duration;
  }
  else
  {
    text += tr(" (no audio device)");
  }
  this->View = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  this->showCursor(true);
  this->placeCursor(this->ScanSeconds > 0 ? onset / this->ScanSeconds : 0.0);
  return text;
}

void pqSonificationTransport::tick()
{
  if (!this->Player)
  {
    return;
  }
  const double t = this->Player->Position();
  if (this->StopAt >= 0.0 && t >= this->StopAt)
  {
    this->Player->Pause();
    this->StopAt = -1.0;
  }
  if (this->ScanSeconds > 0)
  {
    this->placeCursor(t / this->ScanSeconds);
  }
  Q_EMIT this->positionChanged(t);
  if (!this->Player->IsPlaying() && this->StopAt < 0.0)
  {
    this->Timer.stop();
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

void pqSonificationTransport::placeCursor(double fraction)
{
  if (!this->View || !this->Cursor)
  {
    return;
  }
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
