#include "pqNoteQueryPanel.h"

#include "pqSonificationTransport.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqObjectBuilder.h"
#include "pqPipelineFilter.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqView.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

#if SONICVOLUME_HAVE_RTMIDI
#include <RtMidi.h>
#endif

// The hardware keyboard: RtMidi's ALSA input, note-on events forwarded to the GUI thread.
struct pqNoteQueryPanel::MidiIn
{
#if SONICVOLUME_HAVE_RTMIDI
  std::unique_ptr<RtMidiIn> In;
#endif
};

namespace
{
bool IsQuery(pqPipelineSource* s)
{
  return s && QString(s->getProxy()->GetXMLName()) == "NotePatternQuery";
}

#if SONICVOLUME_HAVE_RTMIDI
void OnMidiMessage(double, std::vector<unsigned char>* message, void* user)
{
  // Note on (0x9n) with a velocity > 0.
  if (message && message->size() >= 3 && ((*message)[0] & 0xF0) == 0x90 && (*message)[2] > 0)
  {
    auto* panel = static_cast<pqNoteQueryPanel*>(user);
    Q_EMIT panel->midiKeyReceived(static_cast<int>((*message)[1]));
  }
}
#endif

// Number of MIDI input ports, or -1 when RtMidi is missing or the ALSA sequencer is not there.
int MidiPortCount(QString& why)
{
#if SONICVOLUME_HAVE_RTMIDI
  try
  {
    RtMidiIn probe(RtMidi::LINUX_ALSA);
    const int n = static_cast<int>(probe.getPortCount());
    if (n == 0)
    {
      why = QObject::tr("No MIDI keyboard found (no ALSA MIDI input port).");
    }
    return n;
  }
  catch (const RtMidiError& e)
  {
    why = QObject::tr("No MIDI input: %1").arg(QString::fromStdString(e.getMessage()));
    return -1;
  }
#else
  why = QObject::tr("Built without RtMidi: no hardware MIDI keyboard input.");
  return -1;
#endif
}
} // namespace

pqNoteQueryPanel::pqNoteQueryPanel(pqSonificationTransport* transport, QWidget* parent)
  : QGroupBox(tr("Note-pattern query"), parent)
  , Transport(transport)
  , Midi(new MidiIn)
{
  this->setObjectName("NoteQuery");
  auto* layout = new QVBoxLayout(this);
  this->Pattern = new QLineEdit(this);
  this->Pattern->setObjectName("PatternText");
  this->Pattern->setPlaceholderText(tr("C4 E4 G4   or   60 64 67"));
  layout->addWidget(this->Pattern);

  auto* inputs = new QHBoxLayout();
  this->PianoInput = new QCheckBox(tr("Piano adds notes"), this);
  this->PianoInput->setObjectName("PianoInput");
  this->PianoInput->setToolTip(tr("Clicked keys of the piano legend are appended to the pattern."));
  this->MidiInput = new QCheckBox(tr("MIDI keyboard"), this);
  this->MidiInput->setObjectName("MidiInput");
  QString why;
  if (MidiPortCount(why) <= 0)
  {
    this->MidiInput->setEnabled(false);
    this->MidiInput->setToolTip(why);
  }
  else
  {
    this->MidiInput->setToolTip(tr("Notes played on the keyboard are appended to the pattern."));
  }
  auto* import = new QPushButton(tr("Import .mid"), this);
  import->setObjectName("ImportMidi");
  auto* clear = new QPushButton(tr("Clear"), this);
  clear->setObjectName("ClearPattern");
  inputs->addWidget(this->PianoInput);
  inputs->addWidget(this->MidiInput);
  inputs->addWidget(import);
  inputs->addWidget(clear);
  layout->addLayout(inputs);

  auto* form = new QFormLayout();
  this->Mode = new QComboBox(this);
  this->Mode->setObjectName("MatchMode");
  this->Mode->addItems({ tr("Exact"), tr("Transposed"), tr("Tolerance") });
  form->addRow(tr("Match"), this->Mode);
  this->Tolerance = new QSpinBox(this);
  this->Tolerance->setObjectName("Tolerance");
  this->Tolerance->setRange(0, 24);
  this->Tolerance->setSuffix(tr(" semitones"));
  form->addRow(tr("Tolerance"), this->Tolerance);
  this->MinimumRun = new QSpinBox(this);
  this->MinimumRun->setObjectName("MinimumRunLength");
  this->MinimumRun->setRange(1, 1000);
  form->addRow(tr("Minimum run"), this->MinimumRun);
  this->Direction = new QComboBox(this);
  this->Direction->setObjectName("ScanDirection");
  this->Direction->addItems({ "X", "Y", "Z" });
  this->Direction->setCurrentIndex(1); // the paper scans along y
  form->addRow(tr("Scan along"), this->Direction);
  layout->addLayout(form);

  auto* runButton = new QPushButton(tr("Run query"), this);
  runButton->setObjectName("RunQuery");
  layout->addWidget(runButton);
  this->Matches = new QListWidget(this);
  this->Matches->setObjectName("Matches");
  this->Matches->setMaximumHeight(120);
  layout->addWidget(this->Matches);

  QObject::connect(runButton, &QPushButton::clicked, this, &pqNoteQueryPanel::run);
  QObject::connect(import, &QPushButton::clicked, this, &pqNoteQueryPanel::importMidiFile);
  QObject::connect(clear, &QPushButton::clicked, this, [this]() {
    this->Pattern->clear();
    this->PatternFile.clear();
  });
  QObject::connect(this->Pattern, &QLineEdit::returnPressed, this, &pqNoteQueryPanel::run);
  QObject::connect(this->Matches, &QListWidget::itemSelectionChanged, this,
    &pqNoteQueryPanel::onMatchSelected);
  QObject::connect(this->MidiInput, &QCheckBox::toggled, this, &pqNoteQueryPanel::toggleMidiInput);
  QObject::connect(this, &pqNoteQueryPanel::midiKeyReceived, this, &pqNoteQueryPanel::appendKey,
    Qt::QueuedConnection);
}

pqNoteQueryPanel::~pqNoteQueryPanel() = default;

bool pqNoteQueryPanel::pianoInputEnabled() const
{
  return this->PianoInput->isChecked();
}

void pqNoteQueryPanel::appendKey(int midi)
{
  // Typed names stay readable: append the key as its note name.
  static const char* const names[12] = { "C", "C#", "D", "D#", "E", "F", "F#", "G", "G#", "A",
    "A#", "B" };
  const QString name = QString("%1%2").arg(names[midi % 12]).arg(midi / 12 - 1);
  this->PatternFile.clear();
  this->Pattern->setText((this->Pattern->text().trimmed() + " " + name).trimmed());
}

void pqNoteQueryPanel::toggleMidiInput(bool on)
{
#if SONICVOLUME_HAVE_RTMIDI
  try
  {
    if (on)
    {
      this->Midi->In.reset(new RtMidiIn(RtMidi::LINUX_ALSA));
      this->Midi->In->setCallback(&OnMidiMessage, this);
      this->Midi->In->openPort(0);
      Q_EMIT this->status(tr("Listening to MIDI input %1.")
                            .arg(QString::fromStdString(this->Midi->In->getPortName(0))));
    }
    else
    {
      this->Midi->In.reset();
    }
  }
  catch (const RtMidiError& e)
  {
    this->Midi->In.reset();
    this->MidiInput->setChecked(false);
    Q_EMIT this->status(tr("MIDI input failed: %1").arg(QString::fromStdString(e.getMessage())));
  }
#else
  Q_UNUSED(on);
#endif
}

void pqNoteQueryPanel::importMidiFile()
{
  const QString file = QFileDialog::getOpenFileName(
    this, tr("Import a pattern"), QString(), tr("MIDI files (*.mid *.midi)"));
  if (!file.isEmpty())
  {
    this->PatternFile = file;
    this->Pattern->setText(tr("(from %1)").arg(QFileInfo(file).fileName()));
  }
}

pqPipelineSource* pqNoteQueryPanel::fieldSource() const
{
  pqPipelineSource* source = pqActiveObjects::instance().activeSource();
  // A ray or a query is not a field: use what it reads.
  while (source && (IsQuery(source) || QString(source->getProxy()->GetXMLName()) == "RaySonification"))
  {
    auto* filter = qobject_cast<pqPipelineFilter*>(source);
    source = filter ? filter->getInput(0) : nullptr;
  }
  return source;
}

void pqNoteQueryPanel::run()
{
  pqPipelineSource* field = this->fieldSource();
  if (!field)
  {
    Q_EMIT this->status(tr("Select the field to search first."));
    return;
  }
  if (this->Pattern->text().trimmed().isEmpty() && this->PatternFile.isEmpty())
  {
    Q_EMIT this->status(tr("Type, click or play a pattern first."));
    return;
  }
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  auto* existing = qobject_cast<pqPipelineFilter*>(this->Query.data());
  if (!existing || existing->getInput(0) != field)
  {
    this->Query = builder->createFilter("filters", "NotePatternQuery", field);
    if (!this->Query)
    {
      Q_EMIT this->status(tr("Could not create a Note Pattern Query (is the plugin loaded?)."));
      return;
    }
  }
  vtkSMProxy* proxy = this->Query->getProxy();
  if (!this->PatternFile.isEmpty())
  {
    vtkSMPropertyHelper(proxy, "PatternSource").Set(1);
    vtkSMPropertyHelper(proxy, "PatternFile").Set(this->PatternFile.toUtf8().data());
  }
  else
  {
    vtkSMPropertyHelper(proxy, "PatternSource").Set(0);
    vtkSMPropertyHelper(proxy, "Pattern").Set(this->Pattern->text().toUtf8().data());
  }
  vtkSMPropertyHelper(proxy, "MatchMode").Set(this->Mode->currentIndex());
  vtkSMPropertyHelper(proxy, "Tolerance").Set(this->Tolerance->value());
  vtkSMPropertyHelper(proxy, "MinimumRunLength").Set(this->MinimumRun->value());
  vtkSMPropertyHelper(proxy, "ScanDirection").Set(this->Direction->currentIndex());
  proxy->UpdateVTKObjects();
  this->Query->updatePipeline();
  this->Query->setModifiedState(pqProxy::UNMODIFIED);

  // Show the highlighted field, coloured by PatternMatch, in place of the field.
  if (pqView* view = pqActiveObjects::instance().activeView())
  {
    vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
    vtkSMProxy* repr =
      controller->Show(vtkSMSourceProxy::SafeDownCast(proxy), 0, view->getViewProxy());
    controller->Hide(vtkSMSourceProxy::SafeDownCast(field->getProxy()), 0, view->getViewProxy());
    if (repr)
    {
      vtkSMPVRepresentationProxy::SetScalarColoring(repr, "PatternMatch", vtkDataObject::POINT);
      vtkSMPVRepresentationProxy::RescaleTransferFunctionToDataRange(repr, false, false);
    }
    view->render();
  }

  // The matches.
  this->Matches->clear();
  vtkSmartPointer<vtkTable> table;
  table.TakeReference(pqSonificationTransport::fetchTable(this->Query, 1));
  const vtkIdType rows = table ? table->GetNumberOfRows() : 0;
  auto* notes = table ? vtkStringArray::SafeDownCast(table->GetColumnByName("Notes")) : nullptr;
  auto* start = table ? vtkDataArray::SafeDownCast(table->GetColumnByName("Start")) : nullptr;
  auto* end = table ? vtkDataArray::SafeDownCast(table->GetColumnByName("End")) : nullptr;
  auto* keys = table ? vtkStringArray::SafeDownCast(table->GetColumnByName("Keys")) : nullptr;
  for (vtkIdType r = 0; r < rows; ++r)
  {
    double a[3] = { 0, 0, 0 }, b[3] = { 0, 0, 0 };
    if (start && end)
    {
      start->GetTuple(r, a);
      end->GetTuple(r, b);
    }
    auto* item = new QListWidgetItem(tr("%1: %2  (%3, %4, %5) → (%6, %7, %8)")
                                       .arg(r + 1)
                                       .arg(notes ? QString::fromStdString(notes->GetValue(r)) : QString())
                                       .arg(a[0], 0, 'g', 4).arg(a[1], 0, 'g', 4).arg(a[2], 0, 'g', 4)
                                       .arg(b[0], 0, 'g', 4).arg(b[1], 0, 'g', 4).arg(b[2], 0, 'g', 4),
      this->Matches);
    item->setData(Qt::UserRole, QVariantList{ a[0], a[1], a[2], b[0], b[1], b[2] });
    item->setData(Qt::UserRole + 1, keys ? QString::fromStdString(keys->GetValue(r)) : QString());
  }
  Q_EMIT this->status(tr("%n match(es).", "", static_cast<int>(rows)));
}

void pqNoteQueryPanel::onMatchSelected()
{
  const QList<QListWidgetItem*> items = this->Matches->selectedItems();
  if (items.isEmpty())
  {
    return;
  }
  const QVariantList p = items[0]->data(Qt::UserRole).toList();
  if (auto* view = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView()))
  {
    // Frame the match: its segment's box, padded so that a segment along an axis has volume.
    double bounds[6];
    double pad = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(p[a].toDouble(), p[a + 3].toDouble());
      bounds[2 * a + 1] = std::max(p[a].toDouble(), p[a + 3].toDouble());
      pad = std::max(pad, bounds[2 * a + 1] - bounds[2 * a]);
    }
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] -= 0.25 * pad;
      bounds[2 * a + 1] += 0.25 * pad;
    }
    view->getRenderViewProxy()->ResetCamera(bounds);
    view->render();
  }
  // Hear it: its notes, one after the other.
  QVector<int> keys;
  for (const QString& k : items[0]->data(Qt::UserRole + 1).toString().split(' ', Qt::SkipEmptyParts))
  {
    keys.push_back(k.toInt());
  }
  if (!keys.isEmpty() && !this->Transport->playNotes(keys, 0.3))
  {
    Q_EMIT this->status(this->Transport->errorString());
  }
}
