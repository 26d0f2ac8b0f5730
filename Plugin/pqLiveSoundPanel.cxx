#include "pqLiveSoundPanel.h"
#include "ui_pqLiveSoundPanel.h"

#include "pqSonificationPanelWidgets.h"
#include "pqSonificationPointer.h"
#include "pqSonificationScrub.h"

#include <QAction>
#include <QSignalBlocker>

namespace
{
// A check box that shows and drives a checkable action (the menu's), tool tip included.
void Mirror(QCheckBox* box, QAction* action)
{
  box->setChecked(action->isChecked());
  box->setToolTip(action->toolTip());
  QObject::connect(box, &QCheckBox::toggled, action, [action](bool on) {
    if (action->isChecked() != on)
    {
      action->setChecked(on);
    }
  });
  QObject::connect(action, &QAction::toggled, box, [box](bool on) {
    const QSignalBlocker block(box);
    box->setChecked(on);
  });
}
} // namespace

pqLiveSoundPanel::pqLiveSoundPanel(
  pqSonificationScrub* scrub, pqSonificationPointer* pointer, QWidget* parent)
  : QGroupBox(parent)
  , Ui(new Ui::pqLiveSoundPanel)
{
  this->Ui->setupUi(this);
  pqSonificationPanelWidgets::guardWheel(this->Ui->Length);
  pqSonificationPanelWidgets::guardWheel(this->Ui->Preview);
  Mirror(this->Ui->Scrub, scrub->toggleAction());
  Mirror(this->Ui->Pointer, pointer->toggleAction());
  this->Ui->Preview->setCurrentIndex(scrub->previewMode());
  this->Ui->Length->setValue(scrub->previewSeconds());
  auto enable = [this](bool on) {
    this->Ui->Preview->setEnabled(on);
    this->Ui->Length->setEnabled(on);
  };
  enable(scrub->isOn());
  QObject::connect(scrub->toggleAction(), &QAction::toggled, this, enable);
  QObject::connect(this->Ui->Preview, QOverload<int>::of(&QComboBox::currentIndexChanged), scrub,
    &pqSonificationScrub::setPreviewMode);
  QObject::connect(this->Ui->Length, QOverload<double>::of(&QDoubleSpinBox::valueChanged), scrub,
    &pqSonificationScrub::setPreviewSeconds);
  QObject::connect(scrub, &pqSonificationScrub::status, this, &pqLiveSoundPanel::status);
  this->Ui->PointerNote->setVisible(false);
  QObject::connect(pointer, &pqSonificationPointer::noteText, this, [this](const QString& text) {
    this->Ui->PointerNote->setText(text);
    this->Ui->PointerNote->setVisible(!text.isEmpty());
  });
}

pqLiveSoundPanel::~pqLiveSoundPanel() = default;
