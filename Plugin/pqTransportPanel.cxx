#include "pqTransportPanel.h"

#include "pqSonificationTransport.h"

#include "pqActiveObjects.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqView.h"

#include "vtkCamera.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>

pqTransportPanel::pqTransportPanel(pqSonificationTransport* transport,
  std::function<QList<pqPipelineSource*>()> rays, std::function<pqPipelineSource*()> selected,
  QWidget* parent)
  : QGroupBox(tr("Transport"), parent)
  , Transport(transport)
  , Rays(std::move(rays))
  , Selected(std::move(selected))
{
  this->setObjectName("Transport");
  auto* layout = new QVBoxLayout(this);
  auto* buttons = new QHBoxLayout();
  this->PlayButton = new QPushButton(tr("Play"), this);
  this->PlayButton->setObjectName("Play");
  this->PauseButton = new QPushButton(tr("Pause"), this);
  this->PauseButton->setObjectName("Pause");
  this->StopButton = new QPushButton(tr("Stop"), this);
  this->StopButton->setObjectName("Stop");
  this->Loop = new QCheckBox(tr("Loop"), this);
  this->Loop->setObjectName("Loop");
  this->ListenAtCamera = new QCheckBox(tr("Listen at the camera"), this);
  this->ListenAtCamera->setObjectName("ListenAtCamera");
  this->ListenAtCamera->setChecked(true);
  this->ListenAtCamera->setToolTip(tr("On Play, spatialised rays (Stereo Pan, HRTF) hear the scan "
                                      "from the active view's camera: position, focal direction and "
                                      "view-up go into their Listener properties."));
  for (QWidget* w : { static_cast<QWidget*>(this->PlayButton), static_cast<QWidget*>(this->PauseButton),
         static_cast<QWidget*>(this->StopButton), static_cast<QWidget*>(this->Loop) })
  {
    buttons->addWidget(w);
  }
  layout->addLayout(buttons);
  layout->addWidget(this->ListenAtCamera);
  auto* form = new QFormLayout();
  this->Gain = new QSlider(Qt::Horizontal, this);
  this->Gain->setObjectName("Gain");
  this->Gain->setRange(0, 100);
  this->Gain->setValue(80);
  form->addRow(tr("Gain"), this->Gain);
  this->Duration = new QDoubleSpinBox(this);
  this->Duration->setObjectName("ScanDuration");
  this->Duration->setRange(0.001, 1200.0);
  this->Duration->setDecimals(3);
  this->Duration->setSuffix(" s");
  this->Duration->setToolTip(tr("Total Duration of the selected ray's scan (its proxy property)"));
  form->addRow(tr("Scan duration"), this->Duration);
  layout->addLayout(form);
  this->PositionLabel = new QLabel(tr("stopped"), this);
  this->PositionLabel->setObjectName("Position");
  layout->addWidget(this->PositionLabel);
  auto* hint = new QLabel(tr("Keys: Ctrl+Shift+P play/pause, Ctrl+Shift+S stop, Ctrl+Shift+Right/Left "
                             "next/previous mode."),
    this);
  hint->setWordWrap(true);
  layout->addWidget(hint);

  QObject::connect(this->PlayButton, &QPushButton::clicked, this, &pqTransportPanel::play);
  QObject::connect(this->PauseButton, &QPushButton::clicked, this, &pqTransportPanel::pause);
  QObject::connect(this->StopButton, &QPushButton::clicked, this, &pqTransportPanel::stop);
  QObject::connect(this->Loop, &QCheckBox::toggled, this->Transport, &pqSonificationTransport::setLoop);
  QObject::connect(this->Gain, &QSlider::valueChanged, this,
    [this](int v) { this->Transport->setGain(v / 100.0); });
  QObject::connect(this->Duration, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this](double) { this->onDurationChanged(); });
  QObject::connect(this->Transport, &pqSonificationTransport::stateChanged, this,
    &pqTransportPanel::onTransportStateChanged);
  QObject::connect(this->Transport, &pqSonificationTransport::positionChanged, this,
    [this](double t) { this->PositionLabel->setText(tr("%1 s").arg(t, 0, 'f', 2)); });
}

void pqTransportPanel::installShortcuts(QWidget* window)
{
  auto shortcut = [this, window](const char* keys, std::function<void()> f) {
    auto* s = new QShortcut(QKeySequence(tr(keys)), window);
    s->setContext(Qt::ApplicationShortcut);
    QObject::connect(s, &QShortcut::activated, this, f);
  };
  shortcut("Ctrl+Shift+P", [this]() { this->Transport->isPlaying() ? this->pause() : this->play(); });
  shortcut("Ctrl+Shift+S", [this]() { this->stop(); });
  shortcut("Ctrl+Shift+Right", [this]() { this->stepMode(+1); });
  shortcut("Ctrl+Shift+Left", [this]() { this->stepMode(-1); });
}

void pqTransportPanel::setRay(pqPipelineSource* ray)
{
  this->Updating = true;
  if (ray)
  {
    this->Duration->setValue(vtkSMPropertyHelper(ray->getProxy(), "TotalDuration").GetAsDouble());
  }
  this->Duration->setEnabled(ray != nullptr);
  this->CurrentMode = -1;
  this->Updating = false;
}

void pqTransportPanel::play()
{
  // Audible rays: the soloed ones if any, else every ray that is not muted.
  QList<pqPipelineSource*> rays, solo;
  for (pqPipelineSource* ray : this->Rays())
  {
    vtkSMProxy* proxy = ray->getProxy();
    const bool muted = vtkSMPropertyHelper(proxy, "Muted").GetAsInt() != 0;
    const bool soloed = vtkSMPropertyHelper(proxy, "Solo").GetAsInt() != 0;
    if (soloed)
    {
      solo.push_back(ray);
    }
    else if (!muted)
    {
      rays.push_back(ray);
    }
  }
  if (!solo.isEmpty())
  {
    rays = solo;
  }
  // The selected ray leads: the cursor follows it.
  if (pqPipelineSource* selected = this->Selected())
  {
    if (rays.removeOne(selected))
    {
      rays.prepend(selected);
    }
  }
  if (this->ListenAtCamera->isChecked())
  {
    this->listenAtCamera(rays);
  }
  if (!this->Transport->play(rays, this->Loop->isChecked(), this->Gain->value() / 100.0))
  {
    Q_EMIT this->status(this->Transport->errorString());
  }
}

void pqTransportPanel::pause()
{
  this->Transport->pause();
}

void pqTransportPanel::stop()
{
  this->Transport->stop();
  this->CurrentMode = -1;
}

void pqTransportPanel::stepMode(int direction)
{
  pqPipelineSource* ray = this->Selected();
  if (!ray)
  {
    Q_EMIT this->status(tr("Select a ray to step through its modes."));
    return;
  }
  const int count = this->Transport->numberOfModes(ray);
  if (count == 0)
  {
    Q_EMIT this->status(tr("%1 has no modes.").arg(ray->getSMName()));
    return;
  }
  this->CurrentMode = std::min(std::max(this->CurrentMode + direction, 0), count - 1);
  const QString text = this->Transport->playMode(ray, this->CurrentMode);
  Q_EMIT this->status(tr("Mode %1 of %2: %3").arg(this->CurrentMode + 1).arg(count).arg(text));
}

void pqTransportPanel::onDurationChanged()
{
  pqPipelineSource* ray = this->Selected();
  if (ray && !this->Updating &&
    vtkSMPropertyHelper(ray->getProxy(), "TotalDuration").GetAsDouble() != this->Duration->value())
  {
    vtkSMPropertyHelper(ray->getProxy(), "TotalDuration").Set(this->Duration->value());
    ray->getProxy()->UpdateVTKObjects();
    ray->updatePipeline();
    ray->setModifiedState(pqProxy::UNMODIFIED);
    if (pqView* view = pqActiveObjects::instance().activeView())
    {
      view->render();
    }
  }
}

void pqTransportPanel::onTransportStateChanged()
{
  const bool playing = this->Transport->isPlaying();
  this->PlayButton->setEnabled(!playing);
  this->PauseButton->setEnabled(playing);
  if (!playing)
  {
    this->PositionLabel->setText(tr("stopped"));
  }
}

void pqTransportPanel::listenAtCamera(const QList<pqPipelineSource*>& rays)
{
  auto* view = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView());
  if (!view)
  {
    return;
  }
  vtkCamera* camera = view->getRenderViewProxy()->GetActiveCamera();
  double position[3], forward[3], up[3];
  camera->GetPosition(position);
  camera->GetDirectionOfProjection(forward);
  camera->GetViewUp(up);
  for (pqPipelineSource* ray : rays)
  {
    vtkSMProxy* proxy = ray->getProxy();
    if (!proxy->GetProperty("ListenerMode") ||
      vtkSMPropertyHelper(proxy, "Spatialization").GetAsInt() == 0)
    {
      continue; // mono: nothing to place
    }
    // An audio-only change: the ray re-synthesises without re-marching.
    vtkSMPropertyHelper(proxy, "ListenerMode").Set(1);
    vtkSMPropertyHelper(proxy, "ListenerPosition").Set(position, 3);
    vtkSMPropertyHelper(proxy, "ListenerForward").Set(forward, 3);
    vtkSMPropertyHelper(proxy, "ListenerUp").Set(up, 3);
    proxy->UpdateVTKObjects();
    ray->updatePipeline();
    ray->setModifiedState(pqProxy::UNMODIFIED);
  }
}
