#include "pqSymmetryPanel.h"

#include "ui_pqSymmetryPanel.h"

#include "pqSonificationTransport.h"
#include "pqSonificationPanelWidgets.h"

#include "pqActiveObjects.h"

#include "pqApplicationCore.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineFilter.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "pqView.h"

#include "vtkNew.h"
#include "vtkPVDataInformation.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTrace.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleValidator>
#include <QPushButton>

#include <algorithm>

pqSymmetryPanel::pqSymmetryPanel(pqSonificationTransport* transport,
  std::function<QList<pqPipelineSource*>()> rays, std::function<pqPipelineSource*()> selected,
  QWidget* parent)
  : QGroupBox(parent)
  , Transport(transport)
  , Rays(std::move(rays))
  , Selected(std::move(selected))
  , Ui(new Ui::pqSymmetryPanel)
{
  this->Ui->setupUi(this);
  pqSonificationPanelWidgets::compactButtons(this);
  this->Ui->RotationAngle->setValidator(new QDoubleValidator(-360.0, 360.0, 6, this));
  for (QWidget* w : { static_cast<QWidget*>(this->Ui->PairMode), static_cast<QWidget*>(this->Ui->OtherRay),
         static_cast<QWidget*>(this->Ui->MirrorAxis) })
  {
    pqSonificationPanelWidgets::guardWheel(w);
  }
  QObject::connect(this->Ui->PlayPair, &QPushButton::clicked, this, &pqSymmetryPanel::playPair);
  QObject::connect(this->Ui->PairMode, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    &pqSymmetryPanel::updateEnabledState);
  QObject::connect(this->Ui->ShowProbeRays, &QCheckBox::toggled, this, &pqSymmetryPanel::showProbeRays);
  // "Other ray" lists the rays as soon as they exist, under their current names.
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  for (auto signal : { &pqServerManagerModel::sourceAdded, &pqServerManagerModel::sourceRemoved })
  {
    // Queued: a removed source is still listed while its removal is announced.
    QObject::connect(model, signal, this, &pqSymmetryPanel::refreshRays, Qt::QueuedConnection);
  }
  QObject::connect(model, &pqServerManagerModel::nameChanged, this, &pqSymmetryPanel::refreshRays,
    Qt::QueuedConnection);
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::sourceChanged, this,
    &pqSymmetryPanel::updateEnabledState);
  // The summary is the probe's: re-read after it updates (undo, the Properties panel), marked
  // stale when a ray of the pair moves, gone with the probe.
  QObject::connect(model, &pqServerManagerModel::dataUpdated, this, [this](pqPipelineSource* s) {
    if (s && (s == this->Probe || s == this->PairRays[0] || s == this->PairRays[1]))
    {
      this->showSummary();
    }
  });
  QObject::connect(model, &pqServerManagerModel::sourceRemoved, this, [this](pqPipelineSource* s) {
    if (s && s == this->Probe)
    {
      this->Probe = nullptr;
      this->showSummary();
    }
  });
  this->refreshRays();
}

void pqSymmetryPanel::clear()
{
  this->Probe = nullptr;
  this->showSummary();
  Q_EMIT this->status(QString());
}

void pqSymmetryPanel::RayPoints(pqPipelineSource* ray, double points[6])
{
  vtkSMPropertyHelper(ray->getProxy(), "Point1").Get(points, 3);
  vtkSMPropertyHelper(ray->getProxy(), "Point2").Get(points + 3, 3);
}

void pqSymmetryPanel::showSummary()
{
  if (!this->Probe)
  {
    this->Ui->SymmetryResult->setText(tr("—"));
    return;
  }
  vtkSMProxy* probe = this->Probe->getProxy();
  probe->UpdatePropertyInformation(probe->GetProperty("Summary"));
  QString summary = vtkSMPropertyHelper(probe, "Summary").GetAsString();
  if (summary.isEmpty())
  {
    summary = tr("no comparison (do both rays cross the data?)");
  }
  QStringList moved;
  for (int r = 0; r < 2; ++r)
  {
    if (pqPipelineSource* ray = this->PairRays[r])
    {
      double now[6];
      RayPoints(ray, now);
      if (!std::equal(now, now + 6, this->PairPoints[r]))
      {
        moved.push_back(ray->getSMName());
      }
    }
  }
  this->Ui->SymmetryResult->setText(moved.isEmpty()
      ? summary
      : tr("stale: %1 moved since; Play pair to compare again. Then: %2").arg(moved.join(tr(" and ")), summary));
}

pqSymmetryPanel::~pqSymmetryPanel() = default;

void pqSymmetryPanel::refreshRays()
{
  const QString current = this->Ui->OtherRay->currentText();
  this->Ui->OtherRay->clear();
  for (pqPipelineSource* ray : this->Rays())
  {
    this->Ui->OtherRay->addItem(ray->getSMName());
  }
  const int keep = this->Ui->OtherRay->findText(current);
  if (keep >= 0)
  {
    this->Ui->OtherRay->setCurrentIndex(keep);
  }
  else if (pqPipelineSource* selected = this->Selected())
  {
    // A new list: offer a ray other than the selected one.
    for (int i = 0; i < this->Ui->OtherRay->count(); ++i)
    {
      if (this->Ui->OtherRay->itemText(i) != selected->getSMName())
      {
        this->Ui->OtherRay->setCurrentIndex(i);
        break;
      }
    }
  }
  this->updateEnabledState();
}

void pqSymmetryPanel::updateEnabledState()
{
  const int mode = this->Ui->PairMode->currentIndex();
  const int rays = this->Ui->OtherRay->count();
  this->Ui->OtherRay->setEnabled(mode == 0 && rays > 0);
  this->Ui->OtherRayLabel->setEnabled(mode == 0);
  this->Ui->MirrorAxis->setEnabled(mode != 0);
  this->Ui->MirrorAxisLabel->setEnabled(mode != 0);
  this->Ui->RotationAngle->setEnabled(mode == 2);
  this->Ui->RotationAngleLabel->setEnabled(mode == 2);
  // Two rays need two rays; a mirror or a rotation needs one.
  const bool can = mode == 0 ? rays >= 2 : rays >= 1;
  this->Ui->PlayPair->setEnabled(can);
  this->Ui->PlayPair->setToolTip(can ? tr("Left ear: the selected ray; right ear: its partner. A "
                                          "mistuned unison beats where the field breaks the symmetry.")
                                     : mode == 0 ? tr("Needs two rays: create another one (New Ray).")
                                                 : tr("Needs a ray: create one (New Ray)."));
}

void pqSymmetryPanel::showProbeRays(bool show)
{
  pqView* view = pqActiveObjects::instance().activeView();
  if (!this->Probe || !view)
  {
    return;
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  auto* probe = vtkSMSourceProxy::SafeDownCast(this->Probe->getProxy());
  if (show)
  {
    if (vtkSMProxy* repr = controller->Show(probe, 3, view->getViewProxy()))
    {
      vtkSMPropertyHelper(repr, "LineWidth").Set(3.0);
      repr->UpdateVTKObjects();
    }
  }
  else
  {
    controller->Hide(probe, 3, view->getViewProxy());
  }
  view->render();
}

void pqSymmetryPanel::playPair()
{
  pqPipelineSource* ray = this->Selected();
  auto* filter = qobject_cast<pqPipelineFilter*>(ray);
  pqPipelineSource* field = filter ? filter->getInput(0) : nullptr;
  if (!ray || !field)
  {
    Q_EMIT this->status(tr("Select a ray first: the pair starts from it."));
    return;
  }
  const int mode = this->Ui->PairMode->currentIndex();
  pqPipelineSource* other = nullptr;
  if (mode == 0)
  {
    for (pqPipelineSource* r : this->Rays())
    {
      other = r->getSMName() == this->Ui->OtherRay->currentText() ? r : other;
    }
    if (!other || other == ray)
    {
      Q_EMIT this->status(tr("Choose another ray for the pair."));
      return;
    }
  }
  {
    // Creating or updating the probe is one undo step, recorded by Python trace.
    pqScopedUndoSet undo(tr("Play Symmetry Pair"));
    auto* existing = qobject_cast<pqPipelineFilter*>(this->Probe.data());
    if (!existing || existing->getInput(0) != field)
    {
      this->Probe = pqApplicationCore::instance()->getObjectBuilder()->createFilter(
        "filters", "SymmetryProbe", field);
      if (!this->Probe)
      {
        Q_EMIT this->status(tr("Could not create a Symmetry Probe (is the plugin loaded?)."));
        return;
      }
    }
    vtkSMProxy* probe = this->Probe->getProxy();
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", probe);
    vtkSMProxy* a = ray->getProxy();
    double p1[3], p2[3];
    vtkSMPropertyHelper(a, "Point1").Get(p1, 3);
    vtkSMPropertyHelper(a, "Point2").Get(p2, 3);
    vtkSMPropertyHelper(probe, "Point1").Set(p1, 3);
    vtkSMPropertyHelper(probe, "Point2").Set(p2, 3);
    vtkSMPropertyHelper(probe, "TotalDuration").Set(vtkSMPropertyHelper(a, "TotalDuration").GetAsDouble());
    // Both rays read the same array as the selected ray.
    for (unsigned int i = 0; i < 5; ++i)
    {
      vtkSMPropertyHelper(probe, "SelectInputScalars")
        .Set(i, vtkSMPropertyHelper(a, "SelectInputScalars").GetAsString(i));
    }
    double bounds[6];
    field->getOutputPort(0)->getDataInformation()->GetBounds(bounds);
    const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    double axis[3] = { 0, 0, 0 };
    axis[this->Ui->MirrorAxis->currentIndex()] = 1.0;
    vtkSMPropertyHelper(probe, "RayMode").Set(mode);
    if (mode == 0)
    {
      double q1[3], q2[3];
      vtkSMPropertyHelper(other->getProxy(), "Point1").Get(q1, 3);
      vtkSMPropertyHelper(other->getProxy(), "Point2").Get(q2, 3);
      vtkSMPropertyHelper(probe, "Point3").Set(q1, 3);
      vtkSMPropertyHelper(probe, "Point4").Set(q2, 3);
    }
    else if (mode == 1)
    {
      vtkSMPropertyHelper(probe, "MirrorOrigin").Set(centre, 3);
      vtkSMPropertyHelper(probe, "MirrorNormal").Set(axis, 3);
    }
    else
    {
      vtkSMPropertyHelper(probe, "RotationCentre").Set(centre, 3);
      vtkSMPropertyHelper(probe, "RotationAxis").Set(axis, 3);
      vtkSMPropertyHelper(probe, "RotationAngle").Set(this->Ui->RotationAngle->text().toDouble());
    }
    probe->UpdateVTKObjects();
    this->Probe->updatePipeline();
    this->Probe->setModifiedState(pqProxy::UNMODIFIED);
    this->showProbeRays(this->Ui->ShowProbeRays->isChecked());
  }
  this->PairRays[0] = ray;
  this->PairRays[1] = other;
  for (int r = 0; r < 2; ++r)
  {
    if (this->PairRays[r])
    {
      RayPoints(this->PairRays[r], this->PairPoints[r]);
    }
  }
  this->showSummary();
  if (!this->Transport->play({ this->Probe }, false, 0.8))
  {
    Q_EMIT this->status(this->Transport->errorString());
    return;
  }
  Q_EMIT this->status(QString());
}
