#include "pqTransportPanel.h"
#include "ui_pqTransportPanel.h"

#include "pqSonificationMenu.h"
#include "pqSonificationPanelWidgets.h"
#include "pqSonificationTransport.h"

#include "pqActiveObjects.h"
#include "pqAnimationManager.h"
#include "pqAnimationScene.h"
#include "pqApplicationCore.h"
#include "pqPVApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "pqView.h"

#include "vtkCamera.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMTrace.h"

#include <QAction>
#include <QDoubleValidator>

#include <algorithm>

pqTransportPanel::pqTransportPanel(pqSonificationTransport* transport,
  std::function<QList<pqPipelineSource*>()> rays, std::function<pqPipelineSource*()> selected,
  QWidget* parent)
  : QGroupBox(parent)
  , Transport(transport)
  , Rays(std::move(rays))
  , Selected(std::move(selected))
  , Ui(new Ui::pqTransportPanel)
{
  this->Ui->setupUi(this);
  pqSonificationPanelWidgets::compactButtons(this);
  // Play reads "Resume" while paused: room for the longer text.
  this->Ui->Play->setMinimumWidth(this->Ui->Play->fontMetrics().horizontalAdvance(tr("Resume")) + 16);
  pqSonificationPanelWidgets::guardWheel(this->Ui->Gain);
  this->Ui->ScanDuration->setValidator(new QDoubleValidator(0.001, 1200.0, 6, this));

  auto action = [this](const char* name, const QString& text, const char* keys, const QString& tip) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    a->setShortcut(QKeySequence(keys));
    a->setToolTip(tr("%1 (%2)").arg(tip, QKeySequence(keys).toString(QKeySequence::NativeText)));
    pqSonificationMenu::addAction("Transport", a);
    return a;
  };
  this->PlayPauseAction = action("actionSonificationPlayPause", tr("Play/Pause"), "Ctrl+Shift+P",
    tr("Play the audible rays, or pause them while they play"));
  this->StopAction =
    action("actionSonificationStop", tr("Stop"), "Ctrl+Shift+S", tr("Stop playback"));
  this->NextModeAction = action("actionSonificationNextMode", tr("Next Mode"), "Ctrl+Shift+Right",
    tr("Hear the next mode of the selected ray"));
  this->PreviousModeAction = action("actionSonificationPreviousMode", tr("Previous Mode"),
    "Ctrl+Shift+Left", tr("Hear the previous mode of the selected ray"));
  // The buttons show the shortcut of their action.
  this->Ui->Play->setToolTip(tr("Play the audible rays (%1)").arg(this->PlayPauseAction->shortcut().toString(QKeySequence::NativeText)));
  this->Ui->Pause->setToolTip(this->PlayPauseAction->toolTip());
  this->Ui->Stop->setToolTip(this->StopAction->toolTip());
  this->Ui->NextMode->setToolTip(this->NextModeAction->toolTip());
  this->Ui->PreviousMode->setToolTip(this->PreviousModeAction->toolTip());

  QObject::connect(this->PlayPauseAction, &QAction::triggered, this,
    [this]() { this->Transport->isPlaying() ? this->pause() : this->play(); });
  QObject::connect(this->StopAction, &QAction::triggered, this, &pqTransportPanel::stop);
  QObject::connect(this->NextModeAction, &QAction::triggered, this, [this]() { this->stepMode(+1); });
  QObject::connect(this->PreviousModeAction, &QAction::triggered, this, [this]() { this->stepMode(-1); });
  QObject::connect(this->Ui->Play, &QPushButton::clicked, this, &pqTransportPanel::play);
  QObject::connect(this->Ui->Pause, &QPushButton::clicked, this, &pqTransportPanel::pause);
  QObject::connect(this->Ui->Stop, &QPushButton::clicked, this->StopAction, &QAction::trigger);
  QObject::connect(this->Ui->NextMode, &QPushButton::clicked, this->NextModeAction, &QAction::trigger);
  QObject::connect(this->Ui->PreviousMode, &QPushButton::clicked, this->PreviousModeAction, &QAction::trigger);
  QObject::connect(this->Ui->Loop, &QCheckBox::toggled, this->Transport, &pqSonificationTransport::setLoop);
  QObject::connect(this->Ui->Gain, &QSlider::valueChanged, this, [this](int v) {
    this->Ui->GainValue->setText(tr("%1 %").arg(v));
    this->Transport->setGain(v / 100.0);
  });
  // The slider's gain from the start, also for live sound before any Play.
  this->Transport->setGain(this->Ui->Gain->value() / 100.0);
  QObject::connect(this->Ui->ScanDuration, &pqLineEdit::textChangedAndEditingFinished, this,
    &pqTransportPanel::onDurationChanged);
  QObject::connect(this->Transport, &pqSonificationTransport::stateChanged, this,
    &pqTransportPanel::onTransportStateChanged);
  QObject::connect(this->Transport, &pqSonificationTransport::positionChanged, this, [this](double t) {
    const double total = this->Transport->scanSeconds();
    this->Ui->Position->setText(total > 0 ? tr("%1 s of %2 s").arg(t, 0, 'f', 2).arg(total, 0, 'f', 2)
                                          : tr("%1 s").arg(t, 0, 'f', 2));
  });
  // Rays come and go (the dock, the Pipeline Browser, undo): Play follows.
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::sourceAdded, this,
    &pqTransportPanel::updateEnabledState, Qt::QueuedConnection);
  QObject::connect(model, &pqServerManagerModel::sourceRemoved, this,
    &pqTransportPanel::updateEnabledState, Qt::QueuedConnection);
  this->followAnimationScene();
  this->setRay(this->Selected());
}

pqTransportPanel::~pqTransportPanel() = default;

QList<QAction*> pqTransportPanel::transportActions() const
{
  return { this->PlayPauseAction, this->StopAction, this->NextModeAction,
    this->PreviousModeAction };
}

void pqTransportPanel::installShortcuts(QWidget* window)
{
  for (QAction* a : this->transportActions())
  {
    a->setShortcutContext(Qt::ApplicationShortcut);
    window->addAction(a);
  }
}

void pqTransportPanel::setRay(pqPipelineSource* ray)
{
  this->Updating = true;
  if (ray)
  {
    this->Ui->ScanDuration->setTextAndResetCursor(
      QString::number(vtkSMPropertyHelper(ray->getProxy(), "TotalDuration").GetAsDouble(), 'g', 6));
  }
  else
  {
    this->Ui->ScanDuration->clear();
  }
  this->Ui->ScanDuration->setEnabled(ray != nullptr);
  this->CurrentMode = -1;
  this->Updating = false;
  this->updateEnabledState();
}

QList<pqPipelineSource*> pqTransportPanel::audibleRays() const
{
  QList<pqPipelineSource*> rays, solo;
  for (pqPipelineSource* ray : this->Rays())
  {
    vtkSMProxy* proxy = ray->getProxy();
    if (vtkSMPropertyHelper(proxy, "Solo").GetAsInt() != 0)
    {
      solo.push_back(ray);
    }
    else if (vtkSMPropertyHelper(proxy, "Muted").GetAsInt() == 0)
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
  return rays;
}

void pqTransportPanel::play()
{
  if (this->Transport->isPaused())
  {
    if (!this->Transport->resume())
    {
      Q_EMIT this->status(this->Transport->errorString());
    }
    return;
  }
  const QList<pqPipelineSource*> rays = this->audibleRays();
  if (this->Ui->ListenAtCamera->isChecked())
  {
    this->listenAtCamera(rays);
  }
  if (!this->Transport->play(rays, this->Ui->Loop->isChecked(), this->Ui->Gain->value() / 100.0))
  {
    Q_EMIT this->status(this->Transport->errorString());
    return;
  }
  Q_EMIT this->status(QString()); // an earlier failure is stale now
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
  bool ok = false;
  const double seconds = this->Ui->ScanDuration->text().toDouble(&ok);
  if (!ray || this->Updating || !ok ||
    vtkSMPropertyHelper(ray->getProxy(), "TotalDuration").GetAsDouble() == seconds)
  {
    return;
  }
  vtkSMProxy* proxy = ray->getProxy();
  {
    pqScopedUndoSet undo(tr("Change Scan Duration"));
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
    vtkSMPropertyHelper(proxy, "TotalDuration").Set(seconds);
    proxy->UpdateVTKObjects();
  }
  ray->updatePipeline();
  ray->setModifiedState(pqProxy::UNMODIFIED);
  if (pqView* view = pqActiveObjects::instance().activeView())
  {
    view->render();
  }
}

void pqTransportPanel::onTransportStateChanged()
{
  if (!this->Transport->isPlaying() && !this->Transport->isPaused())
  {
    this->Ui->Position->setText(tr("stopped"));
  }
  this->updateEnabledState();
}

void pqTransportPanel::updateEnabledState()
{
  const bool playing = this->Transport->isPlaying();
  const bool paused = this->Transport->isPaused();
  const bool hasRay = this->Selected() != nullptr;
  const bool canPlay = !playing && !this->audibleRays().isEmpty();
  this->Ui->Play->setEnabled(canPlay);
  this->Ui->Play->setText(paused ? tr("Resume") : tr("Play"));
  this->Ui->Pause->setEnabled(playing);
  this->Ui->Stop->setEnabled(playing || paused);
  this->PlayPauseAction->setEnabled(playing || canPlay);
  this->StopAction->setEnabled(playing || paused);
  this->NextModeAction->setEnabled(hasRay);
  this->PreviousModeAction->setEnabled(hasRay);
  this->Ui->NextMode->setEnabled(hasRay);
  this->Ui->PreviousMode->setEnabled(hasRay);
}

void pqTransportPanel::followAnimationScene()
{
  pqAnimationManager* manager = pqPVApplicationCore::instance()
    ? pqPVApplicationCore::instance()->animationManager()
    : nullptr;
  if (!manager)
  {
    return;
  }
  auto connectScene = [this](pqAnimationScene* scene) {
    if (scene)
    {
      QObject::connect(scene, &pqAnimationScene::animationTime, this,
        &pqTransportPanel::onAnimationTime, Qt::UniqueConnection);
    }
  };
  connectScene(manager->getActiveScene());
  QObject::connect(manager, &pqAnimationManager::activeSceneChanged, this, connectScene);
}

void pqTransportPanel::onAnimationTime(double time)
{
  auto* scene = qobject_cast<pqAnimationScene*>(this->sender());
  if (!this->Ui->FollowAnimationTime->isChecked() || !scene || this->Transport->isPlaying())
  {
    return;
  }
  // Data with time steps has its own meaning of time; the audio is not tied to it.
  if (!scene->getTimeSteps().isEmpty())
  {
    return;
  }
  pqPipelineSource* ray = this->Selected();
  if (!ray)
  {
    return;
  }
  // The cursor's path and duration come with the ray's audio.
  if (!this->Transport->isPaused() && !this->Transport->cue(ray))
  {
    Q_EMIT this->status(this->Transport->errorString());
    return;
  }
  const QPair<double, double> range = scene->getClockTimeRange();
  const double span = range.second - range.first;
  const double fraction = span > 0 ? (time - range.first) / span : 0.0;
  this->Transport->seek(fraction * this->Transport->scanSeconds());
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
  // One undo step for all rays, recorded by Python trace like a Properties-panel edit.
  pqScopedUndoSet undo(tr("Listen at the Camera"));
  for (pqPipelineSource* ray : rays)
  {
    vtkSMProxy* proxy = ray->getProxy();
    if (!proxy->GetProperty("ListenerMode") ||
      vtkSMPropertyHelper(proxy, "Spatialization").GetAsInt() == 0)
    {
      continue; // mono: nothing to place
    }
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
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
