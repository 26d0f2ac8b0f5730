#include "pqNoteQueryPanel.h"
#include "ui_pqNoteQueryPanel.h"

#include "pqSonicParaViewCompat.h"
#include "pqSonificationMatchMarker.h"
#include "pqSonificationMenu.h"
#include "pqSonificationPanelWidgets.h"

#include "pqSonificationTransport.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqObjectBuilder.h"
#include "pqPipelineFilter.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "pqView.h"

#include "vtkDataArray.h"
#include "vtkPVDataInformation.h"
#include "vtkNew.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMProperty.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMTrace.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMRepresentationProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QSpinBox>

#include <algorithm>
#include <string>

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
// The query's output of matched voxels (vtkNotePatternQuery: one box per match).
constexpr int MatchedVoxelsPort = 3;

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
  : QGroupBox(parent)
  , Transport(transport)
  , Ui(new Ui::pqNoteQueryPanel)
  , Midi(new MidiIn)
{
  this->Ui->setupUi(this);
  this->Marker = new pqSonificationMatchMarker(this);
  // A match's text wraps to the dock's width instead of running off its right edge.
  this->Ui->Matches->setWordWrap(true);
  this->Ui->Matches->setResizeMode(QListView::Adjust);
  this->Ui->Matches->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  pqSonificationPanelWidgets::compactButtons(this);
  this->Ui->PatternError->hide();
  for (QWidget* w : { static_cast<QWidget*>(this->Ui->Matches), static_cast<QWidget*>(this->Ui->MatchMode),
         static_cast<QWidget*>(this->Ui->Tolerance), static_cast<QWidget*>(this->Ui->MinimumRunLength),
         static_cast<QWidget*>(this->Ui->ScanDirection) })
  {
    pqSonificationPanelWidgets::guardWheel(w);
  }
  QString why;
  if (MidiPortCount(why) <= 0)
  {
    this->Ui->MidiInput->setEnabled(false);
    this->Ui->MidiInput->setToolTip(why);
  }
  else
  {
    this->Ui->MidiInput->setToolTip(tr("Notes played on the keyboard are appended to the pattern."));
  }
  this->fillMatchModes();
  // The dock may come before the session, or before the plugin's proxies are registered.
  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::serverChanged, this,
    &pqNoteQueryPanel::fillMatchModes);

  this->RunAction = new QAction(tr("Run Note-Pattern Query"), this);
  this->RunAction->setObjectName("actionSonificationRunQuery");
  this->RunAction->setToolTip(tr("Search the pattern in the active field"));
  pqSonificationMenu::addAction("Query", this->RunAction);
  QObject::connect(this->RunAction, &QAction::triggered, this, &pqNoteQueryPanel::run);
  QObject::connect(this->Ui->RunQuery, &QPushButton::clicked, this->RunAction, &QAction::trigger);
  QObject::connect(this->Ui->ImportMidi, &QPushButton::clicked, this, &pqNoteQueryPanel::importMidiFile);
  QObject::connect(this->Ui->ClearPattern, &QPushButton::clicked, this, [this]() {
    this->Ui->PatternText->clear();
    this->PatternFile.clear();
    this->onFieldsEdited();
  });
  QObject::connect(this->Ui->PatternText, &QLineEdit::returnPressed, this, &pqNoteQueryPanel::run);
  // Typing checks the pattern with the filter's parser after a short pause.
  this->ValidateTimer.setSingleShot(true);
  this->ValidateTimer.setInterval(400);
  QObject::connect(&this->ValidateTimer, &QTimer::timeout, this, &pqNoteQueryPanel::validatePattern);
  QObject::connect(this->Ui->PatternText, &QLineEdit::textChanged, this, [this]() {
    this->onFieldsEdited();
    this->ValidateTimer.start();
  });
  // Any other search setting changed: the listed matches are of other settings.
  QObject::connect(this->Ui->MatchMode, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    &pqNoteQueryPanel::onFieldsEdited);
  QObject::connect(this->Ui->ScanDirection, QOverload<int>::of(&QComboBox::currentIndexChanged),
    this, &pqNoteQueryPanel::onFieldsEdited);
  QObject::connect(this->Ui->Tolerance, QOverload<int>::of(&QSpinBox::valueChanged), this,
    &pqNoteQueryPanel::onFieldsEdited);
  QObject::connect(this->Ui->MinimumRunLength, QOverload<int>::of(&QSpinBox::valueChanged), this,
    &pqNoteQueryPanel::onFieldsEdited);
  // The list is the query's output: re-read after each of its updates (an upstream change,
  // undo, the Properties panel), and forgotten with the query.
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::dataUpdated, this, [this](pqPipelineSource* s) {
    if (s && s == this->Query && this->Listed && !this->Running && !this->RelistQueued)
    {
      this->RelistQueued = true; // queued: fetching updates the pipeline, which announces this
      QMetaObject::invokeMethod(this, [this]() {
        this->RelistQueued = false;
        if (this->Query && this->Listed)
        {
          this->listMatches();
        }
      }, Qt::QueuedConnection);
    }
  });
  QObject::connect(model, &pqServerManagerModel::sourceRemoved, this, [this](pqPipelineSource* s) {
    if (s && s == this->Query)
    {
      this->forgetMatches();
    }
  });
  QObject::connect(this->Ui->Matches, &QListWidget::itemSelectionChanged, this,
    &pqNoteQueryPanel::onMatchSelected);
  QObject::connect(this->Ui->MidiInput, &QCheckBox::toggled, this, &pqNoteQueryPanel::toggleMidiInput);
  QObject::connect(this, &pqNoteQueryPanel::midiKeyReceived, this, &pqNoteQueryPanel::appendKey,
    Qt::QueuedConnection);
}

pqNoteQueryPanel::~pqNoteQueryPanel() = default;

void pqNoteQueryPanel::showEvent(QShowEvent* event)
{
  this->fillMatchModes();
  QGroupBox::showEvent(event);
}

bool pqNoteQueryPanel::pianoInputEnabled() const
{
  return this->Ui->PianoInput->isChecked();
}

void pqNoteQueryPanel::fillMatchModes()
{
  // The proxy's own Match Mode entries, with their enum values: nothing the proxy lacks.
  pqServer* server = pqActiveObjects::instance().activeServer();
  vtkSMProxy* prototype =
    server ? server->proxyManager()->GetPrototypeProxy("filters", "NotePatternQuery") : nullptr;
  vtkSMProperty* mode = prototype ? prototype->GetProperty("MatchMode") : nullptr;
  auto* domain = mode ? mode->FindDomain<vtkSMEnumerationDomain>() : nullptr;
  if (!domain || this->Ui->MatchMode->count() > 0)
  {
    return;
  }
  for (unsigned int i = 0; i < domain->GetNumberOfEntries(); ++i)
  {
    this->Ui->MatchMode->addItem(tr(domain->GetEntryText(i)), domain->GetEntryValue(i));
  }
}

void pqNoteQueryPanel::appendKey(int midi)
{
  // Typed names stay readable: append the key as its note name.
  static const char* const names[12] = { "C", "C#", "D", "D#", "E", "F", "F#", "G", "G#", "A",
    "A#", "B" };
  const QString name = QString("%1%2").arg(names[midi % 12]).arg(midi / 12 - 1);
  this->PatternFile.clear();
  this->Ui->PatternText->setText((this->Ui->PatternText->text().trimmed() + " " + name).trimmed());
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
      Q_EMIT this->status(QString());
    }
  }
  catch (const RtMidiError& e)
  {
    this->Midi->In.reset();
    this->Ui->MidiInput->setChecked(false);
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
    this->Ui->PatternText->setText(tr("(from %1)").arg(QFileInfo(file).fileName()));
    this->PatternFile = file; // after setText: typing a pattern clears it (appendKey, Clear)
    this->validatePattern();
  }
}

pqPipelineSource* pqNoteQueryPanel::fieldSource() const
{
  pqPipelineSource* source = pqActiveObjects::instance().activeSource();
  // A ray, a query or the query's highlight is not a field: use what it reads.
  while (source &&
    (IsQuery(source) ||
      QString(source->getProxy()->GetXMLName()) == "RaySonification"))
  {
    auto* filter = qobject_cast<pqPipelineFilter*>(source);
    source = filter ? filter->getInput(0) : nullptr;
  }
  return source;
}

void pqNoteQueryPanel::setPatternProperties(vtkSMProxy* proxy)
{
  if (!this->PatternFile.isEmpty())
  {
    vtkSMPropertyHelper(proxy, "PatternSource").Set(1);
    vtkSMPropertyHelper(proxy, "PatternFile").Set(this->PatternFile.toUtf8().data());
  }
  else
  {
    vtkSMPropertyHelper(proxy, "PatternSource").Set(0);
    vtkSMPropertyHelper(proxy, "Pattern").Set(this->Ui->PatternText->text().toUtf8().data());
  }
  vtkSMPropertyHelper(proxy, "MatchMode").Set(this->Ui->MatchMode->currentData().toInt());
  vtkSMPropertyHelper(proxy, "Tolerance").Set(this->Ui->Tolerance->value());
  vtkSMPropertyHelper(proxy, "MinimumRunLength").Set(this->Ui->MinimumRunLength->value());
}

QString pqNoteQueryPanel::patternError()
{
  pqServer* server = pqActiveObjects::instance().activeServer();
  if (!server)
  {
    return QString();
  }
  // A query outside the pipeline (no input, never executed): the filter parses the pattern
  // where it runs, so the message is the parser's, in client-server too.
  const pqScopedUndoExclude noUndo; // not the user's pipeline: no undo step
  vtkSmartPointer<vtkSMProxy> probe;
  probe.TakeReference(server->proxyManager()->NewProxy("filters", "NotePatternQuery"));
  if (!probe)
  {
    return tr("The Note Pattern Query proxy is missing (is the plugin loaded?).");
  }
  this->setPatternProperties(probe);
  probe->UpdateVTKObjects();
  probe->UpdatePropertyInformation(probe->GetProperty("PatternError"));
  return QString::fromUtf8(vtkSMPropertyHelper(probe, "PatternError").GetAsString());
}

bool pqNoteQueryPanel::validatePattern()
{
  this->ValidateTimer.stop();
  const bool empty = this->Ui->PatternText->text().trimmed().isEmpty() && this->PatternFile.isEmpty();
  const QString error = empty ? QString() : this->patternError();
  this->Ui->PatternError->setText(error);
  this->Ui->PatternError->setVisible(!error.isEmpty());
  return error.isEmpty();
}

void pqNoteQueryPanel::run()
{
  this->fillMatchModes(); // in case the session came after the dock
  pqPipelineSource* field = this->fieldSource();
  if (!field)
  {
    Q_EMIT this->status(tr("Select the field to search first."));
    return;
  }
  if (this->Ui->PatternText->text().trimmed().isEmpty() && this->PatternFile.isEmpty())
  {
    Q_EMIT this->status(tr("Type, click or play a pattern first."));
    return;
  }
  if (!this->validatePattern())
  {
    // Shown under the pattern. The matches of the last run are of another pattern: they go
    // from the list and from the view (the query keeps its last good settings).
    this->hideMatches();
    this->Listed = false;
    this->unmarkMatch();
    this->Ui->Matches->clear();
    this->Ui->MatchCount->setText(tr("no search"));
    Q_EMIT this->status(QString());
    return;
  }
  {
    // Creating (or updating) the query and showing its matches is one undo step.
    pqScopedUndoSet undo(tr("Run Note-Pattern Query"));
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
    {
      SM_SCOPED_TRACE(PropertiesModified).arg("proxy", proxy);
      this->setPatternProperties(proxy);
      vtkSMPropertyHelper(proxy, "ScanDirection").Set(this->Ui->ScanDirection->currentIndex());
      proxy->UpdateVTKObjects();
    }
    this->Running = true;
    this->Query->updatePipeline();
    this->Query->setModifiedState(pqProxy::UNMODIFIED);
    this->showMatches(field);
    this->Running = false;
  }
  this->listMatches();
  pqActiveObjects::instance().setActiveSource(this->Query);
  Q_EMIT this->status(QString());
}

void pqNoteQueryPanel::showMatches(pqPipelineSource* field)
{
  pqView* view = pqActiveObjects::instance().activeView();
  if (!view)
  {
    return;
  }
  auto* query = vtkSMSourceProxy::SafeDownCast(this->Query->getProxy());
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMViewProxy* viewProxy = view->getViewProxy();
  controller->Hide(vtkSMSourceProxy::SafeDownCast(field->getProxy()), 0, viewProxy);
  // The field as a translucent slice coloured by the searched array, for context; by MIDIKey
  // with the note legend (the field's own, hidden with it, was that legend).
  if (vtkSMProxy* slice = controller->Show(query, 0, viewProxy))
  {
    vtkSMPropertyHelper(slice, "Representation").Set("Slice");
    vtkSMPropertyHelper(slice, "Opacity").Set(0.35);
    const int association = vtkSMPropertyHelper(query, "SelectInputScalars").GetAsInt(3);
    const char* searched = vtkSMPropertyHelper(query, "SelectInputScalars").GetAsString(4);
    pqSonicParaViewCompat::SetScalarColoring(slice, searched, association);
    slice->UpdateVTKObjects();
    if (searched && std::string(searched) == "MIDIKey")
    {
      pqSonicParaViewCompat::SetScalarBarVisibility(slice, viewProxy, true);
    }
  }
  // The matched voxels (the query's output 3, a box per match: a threshold of PatternMatch
  // gives the same cells but reads every cell of the field, 11 s on 256^3), solid magenta as
  // in the paper's Fig. 5.
  if (vtkSMProxy* matches = controller->Show(query, MatchedVoxelsPort, viewProxy))
  {
    vtkSMPropertyHelper(matches, "Representation").Set("Surface");
    pqSonicParaViewCompat::SetScalarColoring(matches, nullptr, vtkDataObject::POINT);
    const double magenta[3] = { 1.0, 0.0, 1.0 };
    vtkSMPropertyHelper(matches, "DiffuseColor").Set(magenta, 3);
    vtkSMPropertyHelper(matches, "AmbientColor").Set(magenta, 3);
    matches->UpdateVTKObjects();
  }
  view->resetDisplay();
  view->render();
}

vtkSMProxy* pqNoteQueryPanel::matchesRepresentation(pqView* view) const
{
  return view && this->Query
    ? view->getViewProxy()->FindRepresentation(
        vtkSMSourceProxy::SafeDownCast(this->Query->getProxy()), MatchedVoxelsPort)
    : nullptr;
}

void pqNoteQueryPanel::hideMatches()
{
  if (!this->Query)
  {
    return;
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  for (pqView* view : pqApplicationCore::instance()->getServerManagerModel()->findItems<pqView*>())
  {
    if (this->matchesRepresentation(view))
    {
      const pqScopedUndoExclude noUndo; // the result of a failed run, not a user's edit
      controller->Hide(vtkSMSourceProxy::SafeDownCast(this->Query->getProxy()), MatchedVoxelsPort,
        view->getViewProxy());
      view->render();
    }
  }
}

void pqNoteQueryPanel::setMatchesOutlined(bool outlined)
{
  pqView* view = pqActiveObjects::instance().activeView();
  vtkSMProxy* repr = this->matchesRepresentation(view);
  const char* representation = outlined ? "Wireframe" : "Surface";
  if (repr && std::string(vtkSMPropertyHelper(repr, "Representation").GetAsString()) != representation)
  {
    const pqScopedUndoExclude noUndo; // the dock's own highlight, following the selection
    vtkSMPropertyHelper(repr, "Representation").Set(representation);
    repr->UpdateVTKObjects();
    view->render();
  }
}

void pqNoteQueryPanel::unmarkMatch()
{
  if (this->Marker->isShown())
  {
    this->Marker->hide();
    this->setMatchesOutlined(false);
  }
}

int pqNoteQueryPanel::markedMatch() const
{
  const QList<QListWidgetItem*> items = this->Ui->Matches->selectedItems();
  return this->Marker->isShown() && !items.isEmpty() ? this->Ui->Matches->row(items[0]) : -1;
}

bool pqNoteQueryPanel::matchesInView() const
{
  vtkSMProxy* repr = this->matchesRepresentation(pqActiveObjects::instance().activeView());
  return repr && vtkSMPropertyHelper(repr, "Visibility").GetAsInt() != 0;
}

bool pqNoteQueryPanel::fieldsMatchQuery() const
{
  if (!this->Query)
  {
    return false;
  }
  vtkSMProxy* query = this->Query->getProxy();
  const bool fromFile = !this->PatternFile.isEmpty();
  if (vtkSMPropertyHelper(query, "PatternSource").GetAsInt() != (fromFile ? 1 : 0))
  {
    return false;
  }
  const QString pattern = QString::fromUtf8(vtkSMPropertyHelper(query, fromFile ? "PatternFile" : "Pattern").GetAsString());
  return pattern == (fromFile ? this->PatternFile : this->Ui->PatternText->text()) &&
    vtkSMPropertyHelper(query, "MatchMode").GetAsInt() == this->Ui->MatchMode->currentData().toInt() &&
    vtkSMPropertyHelper(query, "Tolerance").GetAsInt() == this->Ui->Tolerance->value() &&
    vtkSMPropertyHelper(query, "MinimumRunLength").GetAsInt() == this->Ui->MinimumRunLength->value() &&
    vtkSMPropertyHelper(query, "ScanDirection").GetAsInt() == this->Ui->ScanDirection->currentIndex();
}

void pqNoteQueryPanel::showResultState()
{
  if (!this->Listed)
  {
    return;
  }
  const int count = this->Ui->Matches->count();
  const bool current = this->fieldsMatchQuery();
  // Stale: the list and the view still show what the query in the pipeline found, for the
  // settings it ran with, not the ones now in the fields.
  this->Ui->MatchCount->setText(current
      ? tr("%n match(es)", "", count)
      : tr("stale: %n match(es) of the last run; Run query for this pattern", "", count));
  this->Ui->Matches->setEnabled(current);
  this->Ui->Matches->setToolTip(current
      ? tr("Select a match to frame it in the view and hear its notes")
      : tr("These matches are of the pattern last run (%1); Run query to search the pattern above.")
          .arg(QString::fromUtf8(vtkSMPropertyHelper(this->Query->getProxy(), "Pattern").GetAsString())));
}

void pqNoteQueryPanel::onFieldsEdited()
{
  if (this->Listed)
  {
    this->showResultState();
  }
  else
  {
    this->Ui->MatchCount->clear(); // "no search" was for another pattern
  }
}

void pqNoteQueryPanel::forgetMatches()
{
  this->Listed = false;
  this->unmarkMatch();
  this->Ui->Matches->clear();
  this->Ui->Matches->setEnabled(true);
  this->Ui->MatchCount->clear();
}

void pqNoteQueryPanel::clear()
{
  this->forgetMatches();
  this->Query = nullptr;
  this->PatternFile.clear();
  this->Ui->PatternText->clear();
  this->ValidateTimer.stop();
  this->Ui->PatternError->clear();
  this->Ui->PatternError->hide();
  this->Ui->MatchCount->clear();
  Q_EMIT this->status(QString());
}

void pqNoteQueryPanel::listMatches()
{
  this->unmarkMatch();
  this->Ui->Matches->clear();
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
    // Wrapped at the spaces to the list's width (see the constructor): no horizontal scrolling.
    const QString text = tr("%1: %2 from (%3, %4, %5) to (%6, %7, %8)")
                           .arg(r + 1)
                           .arg(notes ? QString::fromStdString(notes->GetValue(r)) : QString())
                           .arg(a[0], 0, 'g', 4).arg(a[1], 0, 'g', 4).arg(a[2], 0, 'g', 4)
                           .arg(b[0], 0, 'g', 4).arg(b[1], 0, 'g', 4).arg(b[2], 0, 'g', 4);
    auto* item = new QListWidgetItem(text, this->Ui->Matches);
    item->setToolTip(text);
    item->setData(Qt::UserRole, QVariantList{ a[0], a[1], a[2], b[0], b[1], b[2] });
    item->setData(Qt::UserRole + 1, keys ? QString::fromStdString(keys->GetValue(r)) : QString());
  }
  this->Listed = true;
  this->showResultState();
}

void pqNoteQueryPanel::onMatchSelected()
{
  const QList<QListWidgetItem*> items = this->Ui->Matches->selectedItems();
  if (items.isEmpty() || !this->Ui->Matches->isEnabled())
  {
    this->unmarkMatch();
    return;
  }
  const QVariantList p = items[0]->data(Qt::UserRole).toList();
  double a[3], b[3];
  for (int c = 0; c < 3; ++c)
  {
    a[c] = p[c].toDouble();
    b[c] = p[c + 3].toDouble();
  }
  if (auto* view = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView()))
  {
    auto* filter = qobject_cast<pqPipelineFilter*>(this->Query.data());
    pqPipelineSource* field = filter ? filter->getInput(0) : nullptr;
    double data[6] = { 0, 0, 0, 0, 0, 0 };
    double pad = 0.0;
    if (vtkPVDataInformation* info = field ? field->getOutputPort(0)->getDataInformation() : nullptr)
    {
      info->GetBounds(data);
      // About one voxel: the data's side over its points along that side, for image data.
      const int* extent = info->GetExtent();
      for (int c = 0; c < 3; ++c)
      {
        const int cells = extent[2 * c + 1] - extent[2 * c];
        pad = std::max(pad, cells > 0 ? (data[2 * c + 1] - data[2 * c]) / cells : 0.0);
      }
      if (pad <= 0.0) // no grid: a hundredth of the data's largest side
      {
        pad = 0.01 * std::max({ data[1] - data[0], data[3] - data[2], data[5] - data[4] });
      }
    }
    // Outlined (a box one voxel around the matched segment, unlike the other matches) and
    // framed with its surroundings: the view spans at least half of the field, so the
    // neighbouring matches and the field slice stay in sight.
    this->Marker->show(view, a, b, pad);
    // The other matches as outlines (not translucent: depth peeling thousands of boxes costs
    // seconds a frame in software rendering), so the box shows among them.
    this->setMatchesOutlined(true);
    double frame[6];
    pqSonificationMatchMarker::contextBounds(a, b, data, frame);
    const pqScopedUndoExclude noUndo; // a camera move: Camera Undo's, not an undo step
    view->getRenderViewProxy()->ResetCamera(frame);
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
