"""pvpython test of Note Pattern Query: the proxy and its properties, its three outputs
through servermanager.Fetch, a pattern from a .mid file written by mido (an independent
writer), MIDI Field upstream, and the error for a malformed pattern.

The field is built here with numpy: a chromatic mapping of four octaves from key 48 over the
custom range [0, 48] maps the value key - 48 + 0.5 to `key`; the background key is
50 + (i + j + k) mod 3, which holds no C4 E4 G4 (60 64 67) in any mode used here. The
expected PatternMatch array is the set of planted voxels, written down independently of the
filter. Usage: pvpython --dr test_note_pattern_query.py PLUGIN.so OUTDIR"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

LoadPlugin(sys.argv[1], remote=False, ns=globals())
outdir = sys.argv[2]
os.makedirs(outdir, exist_ok=True)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


nx, ny, nz = 10, 14, 8
i, j, k = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
keys = 50 + (i + j + k) % 3
planted = np.zeros(keys.shape, dtype=int)
# Match 1: ray (i=2, k=1) along y, samples 3..8 (C4 C4 E4 E4 E4 G4: three runs).
keys[2, 3:9, 1] = [60, 60, 64, 64, 64, 67]
planted[2, 3:9, 1] = 1
# Transposed copy (D4 F#4 A4) on ray (i=7, k=5), samples 6..8.
keys[7, 6:9, 5] = [62, 66, 69]
transposed = np.zeros(keys.shape, dtype=int)
transposed[7, 6:9, 5] = 1
values = (keys - 48 + 0.5).astype(np.float32)

image = vtkImageData()
image.SetDimensions(nx, ny, nz)
image.SetSpacing(0.5, 0.25, 1.0)
image.SetOrigin(-1.0, 0.0, 2.0)
# VTK point order: x fastest, so flatten in Fortran order of (i, j, k).
f = numpy_to_vtk(values.flatten(order="F"), deep=1)
f.SetName("f")
image.GetPointData().AddArray(f)
path = os.path.join(outdir, "planted.vti")
writer = vtkXMLImageDataWriter()
writer.SetFileName(path)
writer.SetInputData(image)
check(writer.Write() == 1, "could not write %s" % path)


def flat(a):
    return a.flatten(order="F")


reader = XMLImageDataReader(FileName=[path])
query = NotePatternQuery(Input=reader)
query.Scalars = ["POINTS", "f"]
query.Pattern = "C4 E4 G4"
query.ScanDirection = "Y"
query.Scale = "Chromatic"
query.Octaves = 4
query.TonicKey = 48
query.UseCustomRange = 1
query.CustomRange = [0.0, 48.0]

out = dsa.WrapDataObject(servermanager.Fetch(query, idx=0))
marks = np.asarray(out.PointData["PatternMatch"])
check(np.array_equal(marks, flat(planted)), "PatternMatch is not exactly the planted voxels")
table = dsa.WrapDataObject(servermanager.Fetch(query, idx=1))
check(table.GetNumberOfRows() == 1, "expected 1 match, got %d" % table.GetNumberOfRows())
check(int(table.RowData["RayIndex"][0]) == 2 + nx * 1, "RayIndex %s" % table.RowData["RayIndex"][0])
start = np.asarray(table.RowData["Start"])[0]
end = np.asarray(table.RowData["End"])[0]
check(np.allclose(start, [-1.0 + 2 * 0.5, 3 * 0.25, 2.0 + 1.0]), "Start %s" % start)
check(np.allclose(end, [-1.0 + 2 * 0.5, 8 * 0.25, 2.0 + 1.0]), "End %s" % end)
row = table.GetRowData()
check(row.GetAbstractArray("Keys").GetValue(0) == "60 64 67", "Keys column")
check(row.GetAbstractArray("Notes").GetValue(0) == "C4 E4 G4", "Notes column")
segments = dsa.WrapDataObject(servermanager.Fetch(query, idx=2))
check(segments.GetNumberOfCells() == 1, "one matched segment")
query.UpdatePropertyInformation()
check(query.GetPropertyValue("NumberOfMatches") == 1, "NumberOfMatches information property")
check(query.GetPropertyValue("PatternKeys") == "60 64 67", "PatternKeys information property")

# Transposed: the copy on D4 is found too; ids follow the ray index (ray 12 < ray 57).
query.MatchMode = "Transposed"
out = dsa.WrapDataObject(servermanager.Fetch(query, idx=0))
marks = np.asarray(out.PointData["PatternMatch"])
check(np.array_equal(marks, flat(planted + 2 * transposed)), "Transposed PatternMatch")

# Scanning along x or z crosses the plants: nothing.
query.MatchMode = "Exact"
for axis in ("X", "Z"):
    query.ScanDirection = axis
    table = dsa.WrapDataObject(servermanager.Fetch(query, idx=1))
    check(table.GetNumberOfRows() == 0, "scan %s found %d matches" % (axis, table.GetNumberOfRows()))
query.ScanDirection = "Y"

# The pattern from a MIDI file written by mido (type 1: a tempo track and a note track with
# note-offs as note_on velocity 0 and running status, as mido writes them).
import mido  # noqa: E402

mid = mido.MidiFile(type=1, ticks_per_beat=96)
tempo = mido.MidiTrack()
tempo.append(mido.MetaMessage("set_tempo", tempo=500000, time=0))
mid.tracks.append(tempo)
notes = mido.MidiTrack()
for n in (60, 64, 67):
    notes.append(mido.Message("note_on", note=n, velocity=80, time=0))
    notes.append(mido.Message("note_on", note=n, velocity=0, time=96))
mid.tracks.append(notes)
mid_path = os.path.join(outdir, "triad.mid")
mid.save(mid_path)
query.PatternSource = "MIDI File"
query.PatternFile = mid_path
out = dsa.WrapDataObject(servermanager.Fetch(query, idx=0))
check(np.array_equal(np.asarray(out.PointData["PatternMatch"]), flat(planted)),
      "PatternMatch from the .mid pattern")
query.UpdatePropertyInformation()
check(query.GetPropertyValue("PatternKeys") == "60 64 67", "keys read from the .mid file")
query.PatternSource = "Text"

# MIDI Field upstream: the query on its MIDIKey (used as keys, Key Source Auto) agrees.
midi = MIDIField(Input=reader, Scalars=["POINTS", "f"], Scale="Chromatic", Octaves=4,
                 TonicKey=48, UseCustomRange=1, CustomRange=[0.0, 48.0])
on_keys = NotePatternQuery(Input=midi, Scalars=["POINTS", "MIDIKey"], Pattern="60 64 67")
out = dsa.WrapDataObject(servermanager.Fetch(on_keys, idx=0))
check(np.array_equal(np.asarray(out.PointData["PatternMatch"]), flat(planted)),
      "PatternMatch on MIDI Field's MIDIKey")

# A malformed token: a clear error naming it and its position.
original_window = vtkOutputWindow.GetInstance()
messages = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(messages)
query.Pattern = "C4 H4 G4"
query.UpdatePipeline()
vtkOutputWindow.SetInstance(original_window)
text = messages.GetOutput()
check("unknown note 'H4' at token 2" in text, "no clear error for H4: %r" % text[-300:])

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all NotePatternQuery pvpython checks passed")
