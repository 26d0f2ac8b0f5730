#include "pqSonicKeyLegendBehavior.h"
#include "pqSonicParaViewCompat.h"

#include "vtkMIDIMapping.h"

#include <pqApplicationCore.h>
#include <pqDataRepresentation.h>
#include <pqOutputPort.h>
#include <pqPipelineFilter.h>
#include <pqPipelineSource.h>
#include <pqServerManagerModel.h>
#include <pqUndoStack.h>
#include <pqView.h>
#include <vtkDataObject.h>
#include <vtkPVDataInformation.h>
#include <vtkSMRenderViewProxy.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>
#include <vtkSMTransferFunctionManager.h>
#include <vtkSMTransferFunctionProxy.h>

#include <QColor>
#include <QPointer>
#include <QStringList>
#include <QTimer>
#include <QVariant>

#include <algorithm>

#include <string>
#include <vector>

namespace
{
const char* const KeyArray = "MIDIKey";
// Set on a MIDI Field representation just shown, until it is coloured by its keys.
const char* const ColorByKeyProperty = "sonicvolumeColorByKey";

/// The SonicVolume filter that made the representation's data: the first proxy with a
/// LegendAnnotations property found going up the first inputs (a Slice of a MIDI Field shows
/// the MIDI Field's notes). Null when there is none.
vtkSMProxy* NoteSource(pqDataRepresentation* representation)
{
  pqOutputPort* port = representation->getOutputPortFromInput();
  pqPipelineSource* source = port ? port->getSource() : nullptr;
  // A bound on the walk, in case of a cycle in a broken pipeline.
  for (int depth = 0; source && depth < 64; ++depth)
  {
    if (source->getProxy()->GetProperty("LegendAnnotations"))
    {
      return source->getProxy();
    }
    auto* filter = qobject_cast<pqPipelineFilter*>(source);
    source = filter && filter->getInputCount() > 0 ? filter->getInput(0) : nullptr;
  }
  return nullptr;
}

/// The keys of the filter's current scale, low to high ("60;C4;62;D4;..." read as 60, 62, ...).
std::vector<int> NoteKeys(vtkSMProxy* source)
{
  source->UpdatePropertyInformation();
  const QStringList items =
    QString(vtkSMPropertyHelper(source, "LegendAnnotations").GetAsString()).split(';');
  std::vector<int> keys;
  for (int i = 0; i + 1 < items.size(); i += 2)
  {
    bool ok = false;
    const int key = items[i].toInt(&ok);
    if (ok)
    {
      keys.push_back(key);
    }
  }
  return keys;
}

std::vector<std::string> Annotations(const std::vector<int>& keys)
{
  std::vector<std::string> annotations;
  for (int key : keys)
  {
    annotations.push_back(std::to_string(key));
    annotations.push_back(vtkMIDIMapping::KeyName(key));
  }
  return annotations;
}

/// The scalar bar as apply_piano_legend sets it: titled Note, the note names as labels, no
/// numeric ticks or range labels.
void ConfigureBar(vtkSMProxy* bar)
{
  vtkSMPropertyHelper(bar, "Title").Set("Note");
  vtkSMPropertyHelper(bar, "ComponentTitle").Set("");
  vtkSMPropertyHelper(bar, "DrawTickLabels").Set(0);
  vtkSMPropertyHelper(bar, "DrawTickMarks").Set(0);
  vtkSMPropertyHelper(bar, "AddRangeLabels").Set(0);
  vtkSMPropertyHelper(bar, "DrawAnnotations").Set(1);
  bar->UpdateVTKObjects();
}
}

QColor pqSonicKeyLegendBehavior::noteColor(size_t index, size_t count, const std::string& name)
{
  // sonicvolume.piano_colors: blue (lowest note) to red (highest), sharps darker so that the
  // legend reads like a coloured keyboard.
  const double t = static_cast<double>(index) / static_cast<double>(count > 1 ? count - 1 : 1);
  const double hue = (2.0 / 3.0) * (1.0 - t);
  const double value = name.find('#') != std::string::npos ? 0.65 : 0.95;
  return QColor::fromHsvF(hue, 0.85, value);
}

bool pqSonicKeyLegendBehavior::namesNotes(vtkSMProxy* lut, const std::vector<int>& keys)
{
  if (!lut || !lut->GetProperty("Annotations"))
  {
    return false;
  }
  vtkSMPropertyHelper helper(lut, "Annotations");
  std::vector<std::string> current;
  for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
  {
    current.emplace_back(helper.GetAsString(i));
  }
  return current == Annotations(keys);
}

pqSonicKeyLegendBehavior::pqSonicKeyLegendBehavior(QObject* parent)
  : Superclass(parent)
{
}

void pqSonicKeyLegendBehavior::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  this->connect(model, &pqServerManagerModel::representationAdded, this,
    &pqSonicKeyLegendBehavior::onRepresentationAdded);
  // Representations that exist already (the plugin loaded after data was shown).
  for (pqDataRepresentation* representation : model->findItems<pqDataRepresentation*>())
  {
    this->onRepresentationAdded(representation);
  }
}

void pqSonicKeyLegendBehavior::shutdown()
{
  this->disconnect();
}

void pqSonicKeyLegendBehavior::onRepresentationAdded(pqRepresentation* added)
{
  auto* representation = qobject_cast<pqDataRepresentation*>(added);
  if (!representation || !representation->getProxy()->GetProperty("ColorArrayName"))
  {
    return;
  }
  // A MIDI Field just shown (Apply, the Python shell's Show) opens coloured by its notes; one
  // restored by a state file or by undo/redo keeps the colouring it had.
  pqApplicationCore* core = pqApplicationCore::instance();
  pqUndoStack* undo = core->getUndoStack();
  pqOutputPort* port = representation->getOutputPortFromInput();
  if (port && port->getPortNumber() == 0 && port->getSource() &&
    std::string(port->getSource()->getProxy()->GetXMLName()) == "MIDIField" &&
    !core->isLoadingState() && !(undo && (undo->getInUndo() || undo->getInRedo())))
  {
    representation->setProperty(ColorByKeyProperty, true);
  }
  this->connect(representation, &pqDataRepresentation::colorArrayNameModified, this,
    &pqSonicKeyLegendBehavior::onColoringChanged, Qt::UniqueConnection);
  this->connect(representation, &pqDataRepresentation::colorTransferFunctionModified, this,
    &pqSonicKeyLegendBehavior::onColoringChanged, Qt::UniqueConnection);
  // After an Apply: the filter's notes may have changed (another scale or octave count).
  this->connect(representation, &pqDataRepresentation::dataUpdated, this,
    &pqSonicKeyLegendBehavior::onColoringChanged, Qt::UniqueConnection);
  this->schedule(representation);
}

void pqSonicKeyLegendBehavior::onColoringChanged()
{
  this->schedule(qobject_cast<pqDataRepresentation*>(this->sender()));
}

void pqSonicKeyLegendBehavior::schedule(pqDataRepresentation* representation)
{
  if (!representation)
  {
    return;
  }
  QPointer<pqDataRepresentation> guarded(representation);
  QTimer::singleShot(0, this, [guarded]() {
    if (guarded)
    {
      if (guarded->property(ColorByKeyProperty).toBool())
      {
        guarded->setProperty(ColorByKeyProperty, false);
        pqSonicKeyLegendBehavior::colorByKey(guarded);
      }
      pqSonicKeyLegendBehavior::apply(guarded);
    }
  });
}

void pqSonicKeyLegendBehavior::colorByKey(pqDataRepresentation* representation)
{
  vtkSMProxy* proxy = representation->getProxy();
  pqOutputPort* port = representation->getOutputPortFromInput();
  vtkPVDataInformation* info = port ? port->getDataInformation() : nullptr;
  if (!info || !representation->getView() ||
    !vtkSMRenderViewProxy::SafeDownCast(representation->getView()->getProxy()))
  {
    return;
  }
  const char* current = vtkSMPropertyHelper(proxy, "ColorArrayName").GetInputArrayNameToProcess();
  if (current && std::string(current) == KeyArray && pqSonicParaViewCompat::UsingScalarColoring(proxy))
  {
    return;
  }
  for (int association : { vtkDataObject::POINT, vtkDataObject::CELL })
  {
    if (info->GetArrayInformation(KeyArray, association))
    {
      pqSonicParaViewCompat::SetScalarColoring(proxy, KeyArray, association);
      proxy->UpdateVTKObjects();
      representation->renderViewEventually();
      return;
    }
  }
}

void pqSonicKeyLegendBehavior::apply(pqDataRepresentation* representation)
{
  vtkSMProxy* proxy = representation->getProxy();
  if (!proxy->GetProperty("ColorArrayName") || !proxy->GetProperty("LookupTable") ||
    !pqSonicParaViewCompat::UsingScalarColoring(proxy))
  {
    return;
  }
  const char* array = vtkSMPropertyHelper(proxy, "ColorArrayName").GetInputArrayNameToProcess();
  vtkSMProxy* lut = vtkSMPropertyHelper(proxy, "LookupTable").GetAsProxy();
  vtkSMProxy* source = NoteSource(representation);
  if (!array || std::string(array) != KeyArray || !lut || !source)
  {
    return;
  }
  const std::vector<int> keys = NoteKeys(source);
  if (keys.empty())
  {
    return; // invalid mapping settings: the filter reports them; keep the colours as they are
  }

  const std::vector<std::string> annotations = Annotations(keys);
  vtkSMPropertyHelper annotationHelper(lut, "Annotations");
  // The lookup table already names these notes (set here before, by apply_piano_legend, or
  // restored from a state file): leave its colours, which the user may have edited, alone.
  const bool notesChanged = !namesNotes(lut, keys);
  vtkSMProxy* view = representation->getView() ? representation->getView()->getProxy() : nullptr;
  if (!notesChanged)
  {
    // Only a scalar bar still at ParaView's defaults (titled MIDIKey, e.g. in a second view)
    // is made the note legend.
    vtkSMProxy* bar =
      view ? vtkSMTransferFunctionProxy::FindScalarBarRepresentation(lut, view) : nullptr;
    const char* title = bar ? vtkSMPropertyHelper(bar, "Title").GetAsString() : nullptr;
    if (title && std::string(title) == KeyArray)
    {
      ConfigureBar(bar);
      representation->renderViewEventually();
    }
    return;
  }

  // Near-constant bands as apply_piano_legend draws them: key k is flat over [k - 0.25,
  // k + 0.25] (wider flat parts would make the volume mapper ask for a huge colour texture),
  // so volume rendering, which samples the function continuously, shows the surfaces' colours.
  const double lo = keys.front() - 0.5;
  const double hi = keys.back() + 0.5;
  std::vector<double> points;
  for (size_t i = 0; i < keys.size(); ++i)
  {
    const QColor color = noteColor(i, keys.size(), vtkMIDIMapping::KeyName(keys[i]));
    for (double x : { keys[i] - 0.25, keys[i] + 0.25 })
    {
      const double clamped = std::min(std::max(x, lo), hi);
      points.insert(points.end(), { clamped, color.redF(), color.greenF(), color.blueF() });
    }
  }
  points.front() = lo;
  points[points.size() - 4] = hi;

  vtkSMPropertyHelper(lut, "IndexedLookup").Set(0); // "Interpret Values As Categories": off
  vtkSMPropertyHelper(lut, "AutomaticRescaleRangeMode").Set(vtkSMTransferFunctionManager::NEVER);
  vtkSMPropertyHelper(lut, "ColorSpace").Set(0); // RGB
  vtkSMPropertyHelper(lut, "RGBPoints")
    .Set(points.data(), static_cast<unsigned int>(points.size()));
  annotationHelper.SetNumberOfElements(static_cast<unsigned int>(annotations.size()));
  for (size_t i = 0; i < annotations.size(); ++i)
  {
    annotationHelper.Set(static_cast<unsigned int>(i), annotations[i].c_str());
  }
  lut->UpdateVTKObjects();

  if (view)
  {
    pqSonicParaViewCompat::SetScalarBarVisibility(proxy, view, true);
    if (vtkSMProxy* bar = vtkSMTransferFunctionProxy::FindScalarBarRepresentation(lut, view))
    {
      ConfigureBar(bar);
    }
  }
  representation->renderViewEventually();
}
