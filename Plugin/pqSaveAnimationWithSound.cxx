#include "pqSaveAnimationWithSound.h"

#include "pqSonificationMenu.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqFileDialog.h"
#include "pqPVApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqPythonManager.h"
#include "pqRenderView.h"
#include "vtkSMProxy.h"

#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

namespace
{
// The sources whose audio says where the sound is (a cursor) or which sound a time series.
bool IsAnimatable(pqPipelineSource* source)
{
  const char* name = source ? source->getProxy()->GetXMLName() : nullptr;
  const QString xml = name ? QString(name) : QString();
  return xml == "RaySonification" || xml == "SymmetryProbe" || xml == "TemporalSonification";
}

// A Python string literal of `text` (the file name may hold quotes or backslashes).
QByteArray PythonString(const QString& text)
{
  QByteArray out = "'";
  for (const QChar c : text)
  {
    if (c == '\\' || c == '\'')
    {
      out += '\\';
    }
    out += QString(c).toUtf8();
  }
  return out + "'";
}
}

pqSaveAnimationWithSound::pqSaveAnimationWithSound(QObject* parent)
  : Superclass(parent)
{
}

void pqSaveAnimationWithSound::startup()
{
  this->Action = new QAction(tr("Save Animation With Sound..."), this);
  this->Action->setObjectName("actionSaveAnimationWithSound");
  pqSonificationMenu::addAction("Share", this->Action);
  QObject::connect(this->Action, &QAction::triggered, this, &pqSaveAnimationWithSound::save);
  pqActiveObjects& active = pqActiveObjects::instance();
  QObject::connect(&active, &pqActiveObjects::sourceChanged, this,
    &pqSaveAnimationWithSound::updateEnabled);
  QObject::connect(&active, &pqActiveObjects::viewChanged, this,
    &pqSaveAnimationWithSound::updateEnabled);
  this->updateEnabled();
}

void pqSaveAnimationWithSound::shutdown() {}

void pqSaveAnimationWithSound::updateEnabled()
{
  if (!this->Action)
  {
    return;
  }
  pqActiveObjects& active = pqActiveObjects::instance();
  QString why;
  if (!pqPVApplicationCore::instance() || !pqPVApplicationCore::instance()->pythonManager())
  {
    why = tr("This ParaView has no Python: use sonicvolume.save_animation in pvpython.");
  }
  else if (!IsAnimatable(active.activeSource()))
  {
    why = tr("Select a Ray Sonification, Symmetry Probe or Temporal Sonification.");
  }
  else if (!qobject_cast<pqRenderView*>(active.activeView()))
  {
    why = tr("Make a render view active: its animation is what the video shows.");
  }
  this->Action->setEnabled(why.isEmpty());
  this->Action->setToolTip(why.isEmpty()
      ? tr("Write the active view's animation with the sound as one video (MP4 or WebM)")
      : why);
  this->Action->setStatusTip(this->Action->toolTip());
}

QByteArray pqSaveAnimationWithSound::pythonCode(const QString& filename)
{
  // paraview.simple first: it connects ParaView's Python to this session and installs the
  // importer of the plugins' embedded Python packages, sonicvolume among them.
  return "import paraview.simple\n"
         "import sonicvolume\n"
         "sonicvolume.save_animation(" +
    PythonString(filename) + ")\n";
}

void pqSaveAnimationWithSound::save()
{
  pqPythonManager* python =
    pqPVApplicationCore::instance() ? pqPVApplicationCore::instance()->pythonManager() : nullptr;
  if (!python || !this->Action->isEnabled())
  {
    return;
  }
  pqFileDialog dialog(nullptr, pqCoreUtilities::mainWidget(), tr("Save Animation With Sound"),
    QString(), tr("MP4 video (H.264 + AAC) (*.mp4);;WebM video (VP9 + Vorbis) (*.webm)"));
  dialog.setObjectName("SaveAnimationWithSoundDialog");
  dialog.setFileMode(pqFileDialog::AnyFile);
  if (dialog.exec() != QDialog::Accepted || dialog.getSelectedFiles().isEmpty())
  {
    return;
  }
  QString filename = dialog.getSelectedFiles()[0];
  if (QFileInfo(filename).suffix().isEmpty())
  {
    filename += ".mp4";
  }
  // ffmpeg may fall back to WebM: either file, whichever is new, is the result.
  const QString webm = QFileInfo(filename).path() + "/" + QFileInfo(filename).completeBaseName() +
    ".webm";
  QFile::remove(filename);
  if (filename.endsWith(".mp4"))
  {
    QFile::remove(webm);
  }
  auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget());
  if (window)
  {
    window->statusBar()->showMessage(tr("Saving the animation with sound to %1 ...").arg(filename));
  }
  QApplication::setOverrideCursor(Qt::WaitCursor);
  // Errors of the helper (no ffmpeg, no audio, ...) are Python exceptions: ParaView shows
  // them in its Output Messages window.
  python->executeCode(pqSaveAnimationWithSound::pythonCode(filename));
  QApplication::restoreOverrideCursor();
  const QString written = QFileInfo::exists(filename) ? filename
    : (QFileInfo::exists(webm) && filename.endsWith(".mp4") ? webm : QString());
  if (written.isEmpty())
  {
    QMessageBox::warning(pqCoreUtilities::mainWidget(), tr("Save Animation With Sound"),
      tr("No video was written to %1: the reason is in the Output Messages window.")
        .arg(filename));
    if (window)
    {
      window->statusBar()->clearMessage();
    }
    return;
  }
  if (window)
  {
    window->statusBar()->showMessage(tr("Saved %1").arg(written), 10000);
  }
}
