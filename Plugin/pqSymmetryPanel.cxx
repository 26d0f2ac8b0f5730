#include "pqSymmetryPanel.h"

#include "pqSonificationTransport.h"

#include "pqApplicationCore.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineFilter.h"
#include "pqPipelineSource.h"

#include "vtkPVDataInformation.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

pqSymmetryPanel::pqSymmetryPanel(pqSonificationTransport* transport,
  std::function<QList<pqPipelineSource*>()> rays, std::function<pqPipelineSource*()> selected,
  QWidget* parent)
  : QGroupBox(tr("Symmetry"), parent)
  , Transport(transport)
  , Rays(std::move(rays))
  , Selected(std::move(selected))
{
  this->setObjectName("Symmetry");
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout();
  this->Mode = new QComboBox(this);
  this->Mode->setObjectName("PairMode");
  this->Mode->addItems({ tr("Selected ray and another ray"), tr("Selected ray and its mirror"),
    tr("Selected ray and its rotation") });
  form->addRow(tr("Pair"), this->Mode);
  this->RayB = new QComboBox(this);
  this->RayB->setObjectName("OtherRay");
  form->addRow(tr("Other ray"), this->RayB);
  this->Axis = new QComboBox(this);
  this->Axis->setObjectName("MirrorAxis");
  this->Axis->addItems({ "X", "Y", "Z" });
  this->Axis->setToolTip(tr("Mirror: the plane through the data centre normal to this axis. "
                            "Rotation: about this axis through the data centre."));
  form->addRow(tr("Axis"), this->Axis);
  this->Angle = new QDoubleSpinBox(this);
  this->Angle->setObjectName("RotationAngle");
  this->Angle->setRange(-360.0, 360.0);
  this->Angle->setValue(60.0);
  this->Angle->setSuffix(QString::fromUtf8("°"));
  form->addRow(tr("Rotation"), this->Angle);
  layout->addLayout(form);
  auto* play = new QPushButton(tr("Play pair"), this);
  play->setObjectName("PlayPair");
  play->setToolTip(tr("Left ear: the selected ray; right ear: its partner. A mistuned unison "
                      "beats where the field breaks the symmetry."));
  layout->addWidget(play);
  this->Result = new QLabel(tr("—"), this);
  this->Result->setObjectName("SymmetryResult");
  this->Result->setWordWrap(true);
  layout->addWidget(this->Result);
  QObject::connect(play, &QPushButton::clicked, this, &pqSymmetryPanel::playPair);
  this->refreshRays();
}

void pqSymmetryPanel::refreshRays()
{
  this->RayB->clear();
  for (pqPipelineSource* ray : this->Rays())
  {
    this->RayB->addItem(ray->getSMName());
  }
}

void pqSymmetryPanel::playPair()
{
  this->refreshRays();
  pqPipelineSource* ray = this->Selected();
  auto* filter = qobject_cast<pqPipelineFilter*>(ray);
  pqPipelineSource* field = filter ? filter->getInput(0) : nullptr;
  if (!ray || !field)
  {
    Q_EMIT this->status(tr("Select a ray first: the pair starts from it."));
    return;
  }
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
  vtkSMProxy* a = ray->getProxy();
  double p1[3], p2[3];
  vtkSMPropertyHelper(a, "Point1").Get(p1, 3);
  vtkSMPropertyHelper(a, "Point2").Get(p2, 3);
  vtkSMPropertyHelper(probe, "Point1").Set(p1, 3);
  vtkSMPropertyHelper(probe, "Point2").Set(p2, 3);
  vtkSMPropertyHelper(probe, "TotalDuration").Set(vtkSMPropertyHelper(a, "TotalDuration").GetAsDouble());
  // Both rays read the same array as the selected ray.
  vtkSMPropertyHelper(probe, "SelectInputScalars").Set(0, vtkSMPropertyHelper(a, "SelectInputScalars").GetAsString(0));
  vtkSMPropertyHelper(probe, "SelectInputScalars").Set(1, vtkSMPropertyHelper(a, "SelectInputScalars").GetAsString(1));
  vtkSMPropertyHelper(probe, "SelectInputScalars").Set(2, vtkSMPropertyHelper(a, "SelectInputScalars").GetAsString(2));
  vtkSMPropertyHelper(probe, "SelectInputScalars").Set(3, vtkSMPropertyHelper(a, "SelectInputScalars").GetAsString(3));
  vtkSMPropertyHelper(probe, "SelectInputScalars").Set(4, vtkSMPropertyHelper(a, "SelectInputScalars").GetAsString(4));
  double bounds[6];
  field->getOutputPort(0)->getDataInformation()->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  double axis[3] = { 0, 0, 0 };
  axis[this->Axis->currentIndex()] = 1.0;
  switch (this->Mode->currentIndex())
  {
    case 0:
    {
      pqPipelineSource* other = nullptr;
      for (pqPipelineSource* r : this->Rays())
      {
        other = r->getSMName() == this->RayB->currentText() ? r : other;
      }
      if (!other || other == ray)
      {
        Q_EMIT this->status(tr("Choose another ray for the pair."));
        return;
      }
      double q1[3], q2[3];
      vtkSMPropertyHelper(other->getProxy(), "Point1").Get(q1, 3);
      vtkSMPropertyHelper(other->getProxy(), "Point2").Get(q2, 3);
      vtkSMPropertyHelper(probe, "RayMode").Set(0);
      vtkSMPropertyHelper(probe, "Point3").Set(q1, 3);
      vtkSMPropertyHelper(probe, "Point4").Set(q2, 3);
      break;
    }
    case 1:
      vtkSMPropertyHelper(probe, "RayMode").Set(1);
      vtkSMPropertyHelper(probe, "MirrorOrigin").Set(centre, 3);
      vtkSMPropertyHelper(probe, "MirrorNormal").Set(axis, 3);
      break;
    default:
      vtkSMPropertyHelper(probe, "RayMode").Set(2);
      vtkSMPropertyHelper(probe, "RotationCentre").Set(centre, 3);
      vtkSMPropertyHelper(probe, "RotationAxis").Set(axis, 3);
      vtkSMPropertyHelper(probe, "RotationAngle").Set(this->Angle->value());
      break;
  }
  probe->UpdateVTKObjects();
  this->Probe->updatePipeline();
  this->Probe->setModifiedState(pqProxy::UNMODIFIED);
  probe->UpdatePropertyInformation();
  const QString summary = vtkSMPropertyHelper(probe, "Summary").GetAsString();
  this->Result->setText(summary.isEmpty() ? tr("no comparison (do both rays cross the data?)") : summary);
  if (!this->Transport->play({ this->Probe }, false, 0.8))
  {
    Q_EMIT this->status(this->Transport->errorString());
  }
}
