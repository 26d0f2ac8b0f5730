#ifndef pqSonicKeyLegendBehavior_h
#define pqSonicKeyLegendBehavior_h

#include <QColor>
#include <QObject>

#include <string>
#include <vector>

class pqDataRepresentation;
class pqRepresentation;
class vtkSMProxy;

/**
 * The piano legend of MIDIKey in the GUI, without Python: whenever a representation is
 * coloured by an array named MIDIKey that comes from a SonicVolume filter (MIDI Field, a ray's
 * Modal Segments, or anything downstream of them), its lookup table gets one colour per note
 * and a categorical scalar bar titled "Note" with the note names, as
 * sonicvolume.apply_piano_legend does in pvpython (same colours, same bands, same bar).
 *
 * The notes come from the filter's LegendAnnotations (the keys of its current scale), named
 * by vtkMIDIMapping::KeyName. The lookup table is set only when it does not name these notes
 * yet (a new MIDIKey colouring, or other notes after Apply: another scale or octave count), so
 * a user's own colour edits, and the colours of a loaded state file, stay.
 *
 * A MIDI Field's output shown in a render view for the first time (Apply, Show in the Python
 * shell; not a state file or undo) is coloured by MIDIKey, so it opens with the legend (the
 * XML makes it a Slice of a 3-D image).
 *
 * Started by the plugin (paraview_plugin_add_auto_start in Plugin/CMakeLists.txt).
 */
class pqSonicKeyLegendBehavior : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  explicit pqSonicKeyLegendBehavior(QObject* parent = nullptr);
  ~pqSonicKeyLegendBehavior() override = default;

  // Called by the auto-start interface when the plugin loads and when ParaView exits.
  void startup();
  void shutdown();

  /// The legend's colour of note `index` of `count` (low to high) named `name`: a hue ramp from
  /// blue to red, sharps darker (sonicvolume.piano_colors). The dock's piano uses it too.
  static QColor noteColor(size_t index, size_t count, const std::string& name);
  /// True when `lut` (a lookup-table proxy) already names exactly the notes `keys` (set by
  /// this behaviour, apply_piano_legend or a state file): its colours are then the legend's.
  static bool namesNotes(vtkSMProxy* lut, const std::vector<int>& keys);

private Q_SLOTS:
  void onRepresentationAdded(pqRepresentation* representation);
  // The colour array, the lookup table or the data of the sending representation changed.
  void onColoringChanged();

private:
  // Defers to the end of the current event: ParaView sets the colour array first and the
  // lookup table (and its range) afterwards, within one call.
  void schedule(pqDataRepresentation* representation);
  static void apply(pqDataRepresentation* representation);
  /// Colours a MIDI Field's representation in a render view by MIDIKey (once, when it is
  /// first shown).
  static void colorByKey(pqDataRepresentation* representation);
};

#endif
