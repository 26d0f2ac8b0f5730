#include "pqSonicFileChooserPropertyWidget.h"

#include <pqApplicationCore.h>
#include <pqFileChooserWidget.h>
#include <pqServerManagerModel.h>
#include <vtkPVXMLElement.h>
#include <vtkSMProperty.h>
#include <vtkSMProxy.h>

#include <QRegularExpression>
#include <QStringList>
#include <QVBoxLayout>

namespace
{
/// "SOFA HRTF files (*.sofa);;..." from the property's <FileChooser> hints, as ParaView's own
/// file chooser reads them.
QString ExtensionFilters(vtkPVXMLElement* hints)
{
  QStringList filters;
  for (unsigned int i = 0; hints && i < hints->GetNumberOfNestedElements(); ++i)
  {
    vtkPVXMLElement* hint = hints->GetNestedElement(i);
    if (!hint->GetName() || QString(hint->GetName()) != "FileChooser")
    {
      continue;
    }
    const char* extensions = hint->GetAttribute("extensions");
    const char* description = hint->GetAttribute("file_description");
    if (extensions && description)
    {
      const QStringList list =
        QString(extensions).split(QRegularExpression("\\s+"), Qt::SkipEmptyParts);
      filters << QString("%1 (*.%2)").arg(description, list.join(" *."));
    }
  }
  return filters.join(";;");
}
}

pqSonicFileChooserPropertyWidget::pqSonicFileChooserPropertyWidget(
  vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent)
  : Superclass(proxy, parent)
{
  auto* chooser = new pqFileChooserWidget(this);
  chooser->setObjectName("FileChooser");
  chooser->setForceSingleFile(true);
  const QString filters = ExtensionFilters(property->GetHints());
  if (!filters.isEmpty())
  {
    chooser->setExtension(filters);
  }
  // The server's file system: in a client-server session the filter opens the file there.
  chooser->setServer(
    pqApplicationCore::instance()->getServerManagerModel()->findServer(proxy->GetSession()));

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(chooser);

  this->addPropertyLink(chooser, "singleFilename", SIGNAL(filenameChanged(QString)), property);
  this->setChangeAvailableAsChangeFinished(true);
}
