// The dock's note-pattern query section: a pattern typed as text, clicked on the on-screen
// piano, played on a hardware MIDI keyboard (ALSA through RtMidi) or imported from a .mid
// file; Run applies a Note Pattern Query to the active field, shows the matched voxels over
// the field and lists the matches; selecting a match frames it in the view and plays its
// notes. A pattern the filter cannot parse shows the filter's own error under the field.
// The layout is pqNoteQueryPanel.ui; Run is also a QAction in the Sonification menu.
#ifndef pqNoteQueryPanel_h
#define pqNoteQueryPanel_h

#include <QGroupBox>
#include <QPointer>
#include <QTimer>

#include <memory>

class pqPipelineSource;
class pqSonificationTransport;
class QAction;

namespace Ui
{
class pqNoteQueryPanel;
}

class pqNoteQueryPanel : public QGroupBox
{
  Q_OBJECT
  /// Whether the query's matched voxels (its output 3) are visible in the active view, read
  /// from the view's representation. For the GUI tests (QtTesting checks).
  Q_PROPERTY(bool matchesInView READ matchesInView)
  /// The row of the match outlined in the view (-1: none), read from the view's renderer.
  Q_PROPERTY(int markedMatch READ markedMatch)
public:
  pqNoteQueryPanel(pqSonificationTransport* transport, QWidget* parent = nullptr);
  ~pqNoteQueryPanel() override;

  /// True while clicked piano keys are appended to the pattern.
  bool pianoInputEnabled() const;
  /// The "Run Note-Pattern Query" action (Sonification menu, section "Query").
  QAction* runAction() const { return this->RunAction; }
  bool matchesInView() const;
  int markedMatch() const;

public Q_SLOTS:
  /// Forgets the pattern, its error and the matches: the session was reset.
  void clear();
  /// Appends a key (from the on-screen piano or the MIDI keyboard) to the pattern text.
  void appendKey(int midi);
  /// Creates or updates the query on the active field and lists the matches.
  void run();
  void importMidiFile();

Q_SIGNALS:
  void status(const QString& text);
  /// Emitted (queued) from the MIDI input thread.
  void midiKeyReceived(int midi);

private Q_SLOTS:
  void onMatchSelected();
  void toggleMidiInput(bool on);
  /// Parses the pattern with the filter and shows its error (or hides the error line).
  bool validatePattern();
  void fillMatchModes();
  /// The count and the list say what the query in the pipeline found, and whether the
  /// pattern fields still describe it (else the list is greyed and the count says "stale").
  void showResultState();
  /// A search field changed: the listed matches are marked stale (or a "no search" cleared).
  void onFieldsEdited();
  /// The query or its highlight was deleted: its matches go from the dock.
  void forgetMatches();

protected:
  void showEvent(QShowEvent* event) override;

private:
  pqPipelineSource* fieldSource() const;
  /// The query's error for the current pattern fields ("" when it parses), asked of a
  /// Note Pattern Query proxy that is not part of the pipeline.
  QString patternError();
  void setPatternProperties(class vtkSMProxy* proxy);
  /// Shows the matched voxels (the query's output 3) over the field as a translucent slice,
  /// in place of the field.
  void showMatches(pqPipelineSource* field);
  /// The matched voxels' representation in `view` (nullptr: none).
  class vtkSMProxy* matchesRepresentation(class pqView* view) const;
  /// Hides the matched voxels in the views (a failed run: they are of another pattern).
  void hideMatches();
  /// The matched voxels in the active view as outlines (while one match is marked) or solid.
  void setMatchesOutlined(bool outlined);
  /// Removes the chosen match's mark and shows the matches solid again.
  void unmarkMatch();
  void listMatches();
  /// True when the dock's pattern fields are what the query in the pipeline searched.
  bool fieldsMatchQuery() const;

  pqSonificationTransport* Transport;
  std::unique_ptr<Ui::pqNoteQueryPanel> Ui;
  QAction* RunAction = nullptr;
  QTimer ValidateTimer;
  QString PatternFile;
  QPointer<pqPipelineSource> Query;
  /// True while the list holds the matches of Query's output (false after a failed run).
  bool Listed = false;
  bool Running = false;
  bool RelistQueued = false;
  /// The chosen match, outlined in the view (pqSonificationMatchMarker).
  class pqSonificationMatchMarker* Marker = nullptr;
  struct MidiIn;
  std::unique_ptr<MidiIn> Midi;
};

#endif
