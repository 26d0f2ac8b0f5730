// The dock's note-pattern query section: a pattern typed as text, clicked on the on-screen
// piano, played on a hardware MIDI keyboard (ALSA through RtMidi) or imported from a .mid
// file; Run applies a Note Pattern Query to the active field and lists its matches; selecting
// a match frames it in the view and plays its notes.
#ifndef pqNoteQueryPanel_h
#define pqNoteQueryPanel_h

#include <QGroupBox>
#include <QPointer>

#include <memory>

class pqPipelineSource;
class pqSonificationTransport;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

class pqNoteQueryPanel : public QGroupBox
{
  Q_OBJECT
public:
  pqNoteQueryPanel(pqSonificationTransport* transport, QWidget* parent = nullptr);
  ~pqNoteQueryPanel() override;

  /// True while clicked piano keys are appended to the pattern.
  bool pianoInputEnabled() const;

public Q_SLOTS:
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

private:
  pqPipelineSource* fieldSource() const;

  pqSonificationTransport* Transport;
  QLineEdit* Pattern = nullptr;
  QCheckBox* PianoInput = nullptr;
  QCheckBox* MidiInput = nullptr;
  QComboBox* Mode = nullptr;
  QSpinBox* Tolerance = nullptr;
  QSpinBox* MinimumRun = nullptr;
  QComboBox* Direction = nullptr;
  QListWidget* Matches = nullptr;
  QString PatternFile;
  QPointer<pqPipelineSource> Query;
  struct MidiIn;
  std::unique_ptr<MidiIn> Midi;
};

#endif
