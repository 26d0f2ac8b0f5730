#include "pqSonificationRayMessages.h"

#include "pqSonificationRayActions.h"

#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"

#include "vtkCommand.h"
#include "vtkOutputWindow.h"
#include "vtkSMProxy.h"

#include <QRegularExpression>

pqSonificationRayMessages::pqSonificationRayMessages(QObject* parent)
  : QObject(parent)
{
  vtkOutputWindow* window = vtkOutputWindow::GetInstance();
  this->Observers[0] =
    window->AddObserver(vtkCommand::ErrorEvent, this, &pqSonificationRayMessages::onMessage);
  this->Observers[1] =
    window->AddObserver(vtkCommand::WarningEvent, this, &pqSonificationRayMessages::onMessage);
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::dataUpdated, this, &pqSonificationRayMessages::onDataUpdated);
  QObject::connect(model, &pqServerManagerModel::sourceRemoved, this, [this](pqPipelineSource* s) {
    this->Pending.remove(s);
    this->Shown.remove(s);
  });
}

pqSonificationRayMessages::~pqSonificationRayMessages()
{
  vtkOutputWindow* window = vtkOutputWindow::GetInstance();
  for (unsigned long id : this->Observers)
  {
    window->RemoveObserver(id);
  }
}

QString pqSonificationRayMessages::messages(pqPipelineSource* ray) const
{
  return this->Shown.value(ray).join('\n');
}

void pqSonificationRayMessages::onMessage(vtkObject*, unsigned long event, void* data)
{
  const QString text = QString::fromUtf8(static_cast<const char*>(data));
  // vtkErrorMacro writes "ERROR: In <file>, line <n>\n<class> (<address>): <message>".
  static const QRegularExpression origin("vtkRaySonification \\((0x[0-9a-fA-F]+)\\): (.*)",
    QRegularExpression::DotMatchesEverythingOption);
  const QRegularExpressionMatch match = origin.match(text);
  if (!match.hasMatch())
  {
    return;
  }
  const QString address = match.captured(1);
  for (pqPipelineSource* ray : pqSonificationRayActions::allRays())
  {
    // The filter object lives on the client in a built-in session; in client-server its
    // address is the server's and the message stays in the output window only.
    vtkObjectBase* filter = ray->getProxy()->GetClientSideObject();
    if (filter && QString::asprintf("%p", static_cast<void*>(filter)) == address)
    {
      const QString kind = event == vtkCommand::ErrorEvent ? tr("Error") : tr("Warning");
      this->Pending[ray].push_back(kind + ": " + match.captured(2).trimmed());
      return;
    }
  }
}

void pqSonificationRayMessages::onDataUpdated(pqPipelineSource* source)
{
  if (!pqSonificationRayActions::isRay(source))
  {
    return;
  }
  const QStringList messages = this->Pending.take(source);
  if (messages != this->Shown.value(source))
  {
    this->Shown[source] = messages;
    Q_EMIT this->changed(source);
  }
}
