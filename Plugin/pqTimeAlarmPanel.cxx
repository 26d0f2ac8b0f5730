#include "pqTimeAlarmPanel.h"
#include "ui_pqTimeAlarmPanel.h"

#include "pqSonificationPanelWidgets.h"
#include "pqSonificationTransport.h"
#include "pqTransportPanel.h"

#include "pqActiveObjects.h"
#include "pqAnimationManager.h"
#include "pqAnimationScene.h"
#include "pqApplicationCore.h"
#include "pqPVApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqTimeKeeper.h"
#include "pqUndoStack.h"

#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMTrace.h"

#include <QListWidget>

#include <algorithm>
#include <cmath>

namespace
{
pqAnimationScene* ActiveScene()
{
  pqAnimationManager* manager =
    pqPVApplicationCore::instance() ? pqPVApplicationCore::instance()->animationManager() : nullptr;
  return manager ? manager->getActiveScene() : nullptr;
}

pqTimeKeeper* ActiveTimeKeeper()
{
  pqServer* server = pqActiveObjects::instance().activeServer();
  return server ? server->getTimeKeeper() : nullptr;
}

// Two times name the same step when they agree to 1e-9 of their size: the filter prints its
// times with %.17g (exact), but a time keeper may have gone through a text field.
bool SameTime(double a, double b)
{
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}
} // namespace

pqTimeAlarmPanel::pqTimeAlarmPanel(
  pqSonificationTransport* transport, pqTransportPanel* transportPanel, QWidget* parent)
  : QGroupBox(parent)
  , Transport(transport)
  , TransportPanel(transportPanel)
  , Ui(new Ui::pqTimeAlarmPanel)
{
  this->Ui->setupUi(this);
  pqSonificationPanelWidgets::guardWheel(this->Ui->AlarmList);
  this->ReplayTimer.setSingleShot(true);
  QObject::connect(&this->ReplayTimer, &QTimer::timeout, this, &pqTimeAlarmPanel::replay);
  // A click (also on the item already selected) or a keyboard move in the list.
  QObject::connect(this->Ui->AlarmList, &QListWidget::itemClicked, this, &pqTimeAlarmPanel::onAlarmChosen);
  QObject::connect(this->Ui->AlarmList, &QListWidget::currentItemChanged, this,
    [this](QListWidgetItem* item) { this->onAlarmChosen(item); });
  QObject::connect(this->Ui->SoundWhileAnimating, &QCheckBox::toggled, this, [this](bool on) {
    this->LastStepHeard = -1;
    if (!on)
    {
      this->ReplayTimer.stop();
    }
  });

  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::dataUpdated, this, [this](pqPipelineSource* source) {
    if (isTemporalSonification(source))
    {
      this->refresh();
    }
  });
  // Queued: the model still lists a source while it announces its removal.
  QObject::connect(model, &pqServerManagerModel::sourceAdded, this, &pqTimeAlarmPanel::refresh,
    Qt::QueuedConnection);
  QObject::connect(model, &pqServerManagerModel::sourceRemoved, this, &pqTimeAlarmPanel::refresh,
    Qt::QueuedConnection);
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::sourceChanged, this,
    [this](pqPipelineSource* source) {
      if (isTemporalSonification(source) && source != this->Source)
      {
        this->refresh();
      }
    });
  this->followAnimationScene();
  this->refresh();
}

pqTimeAlarmPanel::~pqTimeAlarmPanel() = default;

bool pqTimeAlarmPanel::isTemporalSonification(pqPipelineSource* source)
{
  return source && source->getProxy() &&
    QString(source->getProxy()->GetXMLName()) == "TemporalSonification";
}

int pqTimeAlarmPanel::stepAt(double time)
{
  pqTimeKeeper* keeper = ActiveTimeKeeper();
  const QList<double> steps = keeper ? keeper->getTimeSteps() : QList<double>();
  int step = steps.isEmpty() ? -1 : 0;
  for (int i = 0; i < steps.size(); ++i)
  {
    if (steps[i] <= time || SameTime(steps[i], time))
    {
      step = i; // the readers show the last step at or before the time
    }
  }
  return step;
}

void pqTimeAlarmPanel::refresh()
{
  // The active Temporal Sonification, else the one listed before, else the first there is.
  pqPipelineSource* active = pqActiveObjects::instance().activeSource();
  QList<pqPipelineSource*> all;
  for (pqPipelineSource* source :
    pqApplicationCore::instance()->getServerManagerModel()->findItems<pqPipelineSource*>())
  {
    if (isTemporalSonification(source))
    {
      all.push_back(source);
    }
  }
  if (isTemporalSonification(active))
  {
    this->Source = active;
  }
  else if (!all.contains(this->Source))
  {
    this->Source = all.isEmpty() ? nullptr : all.front();
  }

  this->AlarmTimes.clear();
  QString why;
  if (!this->Source)
  {
    why = tr("No Temporal Sonification: add one (Filters > Sonification) on data with time "
             "steps to list the steps whose sound changes.");
  }
  else
  {
    vtkSMProxy* proxy = this->Source->getProxy();
    this->Ui->AlarmSource->setText(tr("Alarms of %1").arg(this->Source->getSMName()));
    proxy->UpdatePropertyInformation(proxy->GetProperty("AlarmTimesInfo"));
    const QStringList words = QString(vtkSMPropertyHelper(proxy, "AlarmTimesInfo").GetAsString())
                                .split(' ', Qt::SkipEmptyParts);
    for (const QString& word : words)
    {
      bool ok = false;
      const double t = word.toDouble(&ok);
      if (ok)
      {
        this->AlarmTimes.push_back(t);
      }
    }
    if (this->AlarmTimes.isEmpty())
    {
      why = this->Source->modifiedState() == pqProxy::UNINITIALIZED
        ? tr("%1 has not run yet: Apply it.").arg(this->Source->getSMName())
        : tr("No alarm: no step of %1 changed by more than %2 cents or %3 modes.")
            .arg(this->Source->getSMName())
            .arg(vtkSMPropertyHelper(proxy, "AlarmThresholdCents").GetAsDouble())
            .arg(vtkSMPropertyHelper(proxy, "AlarmChangedModes").GetAsInt());
    }
  }

  this->Updating = true;
  this->Ui->AlarmList->clear();
  for (double t : this->AlarmTimes)
  {
    const int step = stepAt(t);
    const QString text = step >= 0 ? tr("t = %1 (step %2)").arg(t, 0, 'g', 6).arg(step)
                                   : tr("t = %1").arg(t, 0, 'g', 6);
    auto* item = new QListWidgetItem(text, this->Ui->AlarmList);
    item->setData(Qt::UserRole, t);
  }
  this->Updating = false;
  this->Ui->AlarmSource->setVisible(this->Source != nullptr);
  // As tall as its rows, up to five (then it scrolls): the dock has little height to spare.
  QListWidget* list = this->Ui->AlarmList;
  if (list->count() > 0)
  {
    list->setFixedHeight(std::min(list->count(), 5) * list->sizeHintForRow(0) + 2 * list->frameWidth());
  }
  list->setVisible(!this->AlarmTimes.isEmpty());
  this->Ui->AlarmEmpty->setText(why);
  this->Ui->AlarmEmpty->setVisible(!why.isEmpty());
}

void pqTimeAlarmPanel::onAlarmChosen(QListWidgetItem* item)
{
  pqAnimationScene* scene = ActiveScene();
  if (!item || this->Updating || !scene)
  {
    return;
  }
  const double t = item->data(Qt::UserRole).toDouble();
  vtkSMProxy* proxy = scene->getProxy();
  if (SameTime(vtkSMPropertyHelper(proxy, "AnimationTime").GetAsDouble(), t))
  {
    return; // already there: no undo step
  }
  // One undo step named after the jump, and AnimationTime in a Python trace.
  SCOPED_UNDO_SET(tr("Go to Alarm at t = %1").arg(t, 0, 'g', 6));
  SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
  scene->setAnimationTime(t);
}

void pqTimeAlarmPanel::followAnimationScene()
{
  pqAnimationManager* manager =
    pqPVApplicationCore::instance() ? pqPVApplicationCore::instance()->animationManager() : nullptr;
  if (!manager)
  {
    return;
  }
  auto connectScene = [this](pqAnimationScene* scene) {
    if (scene)
    {
      QObject::connect(scene, &pqAnimationScene::animationTime, this,
        &pqTimeAlarmPanel::onAnimationTime, Qt::UniqueConnection);
    }
  };
  connectScene(manager->getActiveScene());
  QObject::connect(manager, &pqAnimationManager::activeSceneChanged, this, connectScene);
}

void pqTimeAlarmPanel::onAnimationTime(double time)
{
  if (!this->Ui->SoundWhileAnimating->isChecked())
  {
    return;
  }
  // Queued and coalesced: while the user scrubs, only the time reached is heard, after the
  // views have updated to it (the rays' audio is their output at the time keeper's time).
  // A new time also cancels a cue still sounding for an earlier one.
  this->PendingTime = time;
  this->CueDone = false;
  this->ReplayTimer.start(0);
}

double pqTimeAlarmPanel::playAlarmCue()
{
  const pqScopedUndoExclude noUndo; // the dock's own player: no undo step
  vtkSMProxy* player = this->Transport->player();
  if (!player)
  {
    Q_EMIT this->status(this->Transport->errorString());
    return -1.0;
  }
  player->InvokeCommand("PlayAlarmCue");
  player->UpdatePropertyInformation();
  const QString error = vtkSMPropertyHelper(player, "LastError").GetAsString();
  if (!error.isEmpty())
  {
    Q_EMIT this->status(error);
    return -1.0;
  }
  return vtkSMPropertyHelper(player, "Duration").GetAsDouble();
}

void pqTimeAlarmPanel::replay()
{
  if (!this->Ui->SoundWhileAnimating->isChecked())
  {
    return;
  }
  const int step = stepAt(this->PendingTime);
  bool alarmed = false;
  for (double t : this->AlarmTimes)
  {
    alarmed = alarmed || (step >= 0 ? stepAt(t) == step : SameTime(t, this->PendingTime));
  }
  // The cue marks entering an alarmed step: once, not again while the time stays in it.
  if (alarmed && !this->CueDone && step != this->LastStepHeard)
  {
    this->CueDone = true;
    this->LastStepHeard = step;
    Q_EMIT this->status(tr("Alarm at t = %1").arg(this->PendingTime, 0, 'g', 6));
    const double seconds = this->playAlarmCue();
    if (seconds > 0)
    {
      // The rays follow when the cue has been heard; the player streams it meanwhile.
      this->ReplayTimer.start(static_cast<int>(std::ceil(1000.0 * seconds)));
      return;
    }
  }
  if (!alarmed)
  {
    Q_EMIT this->status(QString()); // the last alarm's message is stale now
  }
  this->LastStepHeard = step;
  this->TransportPanel->stop();
  this->TransportPanel->play();
}
