"""pvpython test (issue 27): sonicvolume.apply_piano_legend on any source whose output carries
the mapping: a MIDI Field, a Slice of one, a reader of a saved MIDI Field output and a Slice
of that reader (the notes from the MIDI_Keys and MIDI_NoteNames field data, as the filter's
LegendAnnotations names them); and a clear message for a source without notes. Before, a
reader gave "the MIDI Field settings are invalid".
Usage: pvpython --dr test_piano_legend.py PLUGIN.so PYTHON_HELPERS OUTPUT_DIR"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403

plugin, helpers, out = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())
sys.path.insert(0, helpers)
import sonicvolume  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


os.makedirs(out, exist_ok=True)
# A minor scale from A3 over two octaves: keys and names no default would give.
midi = MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"], Scale="Natural Minor", Octaves=2,
                 TonicKey=57)
expected = sonicvolume.piano_annotations(midi)
check(len(expected) == 14 and expected[0] == (57, "A3") and expected[2] == (60, "C4"),
      "the MIDI Field's own notes: %s" % expected[:3])
path = os.path.join(out, "midi_minor.vti")
SaveData(path, proxy=midi)
reader = XMLImageDataReader(FileName=[path])
reader.UpdatePipeline()
reader_slice = Slice(Input=reader)
reader_slice.SliceType.Normal = [0, 0, 1]
reader_slice.UpdatePipeline()
midi_slice = Slice(Input=midi)
midi_slice.UpdatePipeline()

view = CreateView("RenderView")
reference = sonicvolume.apply_piano_legend(midi, view)
reference_points = list(reference.RGBPoints)
reference_annotations = list(reference.Annotations)
for name, source in (("a reader of the saved output", reader), ("a Slice of the reader", reader_slice),
                     ("a Slice of the MIDI Field", midi_slice)):
    try:
        notes = sonicvolume.piano_annotations(source)
        check(notes == expected, "%s: notes %s, expected %s" % (name, notes[:3], expected[:3]))
        lut = sonicvolume.apply_piano_legend(source, view)
        check(list(lut.Annotations) == reference_annotations, "%s: annotations %s" % (name, list(lut.Annotations)[:4]))
        check(list(lut.RGBPoints) == reference_points, "%s: other colours than the MIDI Field's" % name)
        display = GetDisplayProperties(source, view)
        check(display.ColorArrayName[1] == "MIDIKey", "%s: coloured by %s" % (name, display.ColorArrayName))
    except ValueError as error:
        check(False, "%s: %s" % (name, error))

# Sources without notes: a plain Wavelet, and one with a MIDIKey array but no mapping record.
for name, source, needle in (
        ("Wavelet", Wavelet(), "has no notes for a legend: apply_piano_legend needs a SonicVolume "
                               "filter upstream (MIDI Field, Ray Sonification, ...) or the "
                               "mapping's field data MIDI_Keys in the output"),
        ("a Calculator's MIDIKey", Calculator(Input=Wavelet(), ResultArrayName="MIDIKey",
                                              Function="60"), "has no notes for a legend")):
    source.UpdatePipeline()
    try:
        sonicvolume.apply_piano_legend(source, view)
        check(False, "%s: no error" % name)
    except ValueError as error:
        print("%s: %s" % (name, error))
        check(needle in str(error), "%s: the message %r" % (name, str(error)))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all piano-legend checks passed")
