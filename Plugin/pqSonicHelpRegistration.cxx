#include "pqSonicHelpRegistration.h"

#include "pqSonicParaViewCompat.h"

#include "pqApplicationCore.h"

#include <QFile>
#include <QHelpEngine>
#include <QTemporaryFile>
#include <cstdio> // the failure goes to stderr: the GUI's Output Messages may not exist yet

namespace
{
const char* const HelpResource = ":/SonicVolumeHelp/SonicVolume.qch";
}

pqSonicHelpRegistration::pqSonicHelpRegistration(QObject* parent)
  : Superclass(parent)
{
}

pqSonicHelpRegistration::~pqSonicHelpRegistration() = default;

const char* pqSonicHelpRegistration::helpNamespace()
{
  return "SonicVolume.org";
}

void pqSonicHelpRegistration::startup()
{
  QFile resource(HelpResource);
  if (!resource.exists() || !resource.open(QIODevice::ReadOnly))
  {
    return; // ParaView registers the help itself (Qt 5), see the class comment.
  }
  QHelpEngine* engine = pqApplicationCore::instance()->helpEngine();
  if (!engine || engine->registeredDocumentations().contains(helpNamespace()))
  {
    return;
  }
  // The help engine reads a file (an SQLite database), not a resource: a temporary copy that
  // lives as long as the plugin, as ParaView does for plugins' help.
  this->File = new QTemporaryFile(this);
  this->File->setFileTemplate(this->File->fileTemplate() + ".qch");
  if (!this->File->open() || this->File->write(resource.readAll()) <= 0)
  {
    std::fprintf(stderr, "SonicVolume: could not write its help file to a temporary folder\n");
    return;
  }
  this->File->flush();
  // Qt 6's help engine, as ParaView 5.13 leaves it, is read-only and registers nothing,
  // silently: writable first (pqSonicParaViewCompat).
  pqSonicParaViewCompat::PrepareHelpEngineForRegistration(engine);
  if (!engine->registerDocumentation(this->File->fileName()))
  {
    std::fprintf(stderr, "SonicVolume: ParaView's help did not take its pages (%s): %s\n",
      qPrintable(this->File->fileName()), qPrintable(engine->error()));
    return;
  }
  engine->setupData();
}

void pqSonicHelpRegistration::shutdown() {}
