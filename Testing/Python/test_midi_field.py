"""pvpython test: load the plugin, apply MIDIField to ParaView's Wavelet source and check the
arrays fetched through servermanager.Fetch against the documented formula, evaluated here
independently with numpy; the compact default output (1-byte MIDIKey only), the opt-in
ScaleDegree and Frequency, and a state file keeping ComputeFrequency.
Usage: pvpython --dr test_midi_field.py PLUGIN.so"""
import os
import shutil
import sys
import tempfile

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

LoadPlugin(sys.argv[1], remote=False, ns=globals())

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def class_name(attributes, name):
    """VTK class of a point or cell array, None when the array is absent."""
    array = attributes.GetAbstractArray(name)
    return array.GetClassName() if array is not None else None


def expected_keys(values, lo, hi, steps, octaves, tonic):
    """Degree n = floor((f - lo) / ((hi - lo) / N)), the top one closed; key by steps."""
    n_degrees = len(steps) * octaves
    keys = [tonic]
    for i in range(n_degrees - 1):
        keys.append(keys[-1] + steps[i % len(steps)])
    degree = np.floor((values - lo) / ((hi - lo) / n_degrees)).astype(int)
    degree = np.clip(degree, 0, n_degrees - 1)
    return np.asarray(keys)[degree], degree


# 0. The default output: MIDIKey as 1-byte signed char, no ScaleDegree, no Frequency.
wavelet = Wavelet(WholeExtent=[-10, 10, -10, 10, -10, 10])
midi = MIDIField(Input=wavelet)
midi.Scalars = ["POINTS", "RTData"]
check(midi.ComputeScaleDegree == 0 and midi.ComputeFrequency == 0,
      "ComputeScaleDegree and ComputeFrequency default to off")
data = servermanager.Fetch(midi)
check(class_name(data.GetPointData(), "MIDIKey") == "vtkSignedCharArray",
      "default MIDIKey is a vtkSignedCharArray (got %s)" % class_name(data.GetPointData(), "MIDIKey"))
check(class_name(data.GetPointData(), "ScaleDegree") is None, "no ScaleDegree by default")
check(class_name(data.GetPointData(), "Frequency") is None, "no Frequency by default")
default_keys = np.asarray(dsa.WrapDataObject(data).PointData["MIDIKey"])
check(default_keys.dtype.itemsize == 1, "default MIDIKey is 1 byte (dtype %s)" % default_keys.dtype)

# 1. Point data, default mapping (C major, 2 octaves, tonic C4), degree and Hz switched on.
midi.ComputeScaleDegree = 1
midi.ComputeFrequency = 1
out = dsa.WrapDataObject(servermanager.Fetch(midi))
rt = np.asarray(out.PointData["RTData"], dtype=np.float64)
keys, degrees = expected_keys(rt, rt.min(), rt.max(), [2, 2, 1, 2, 2, 2, 1], 2, 60)
got = np.asarray(out.PointData["MIDIKey"]).astype(np.int64)
check(np.array_equal(got, default_keys), "MIDIKey changes when ScaleDegree/Frequency are on")
check(class_name(out.GetPointData(), "ScaleDegree") == "vtkSignedCharArray",
      "ScaleDegree is a vtkSignedCharArray when on (got %s)" % class_name(out.GetPointData(), "ScaleDegree"))
check(class_name(out.GetPointData(), "Frequency") == "vtkDoubleArray",
      "Frequency is a vtkDoubleArray when on (got %s)" % class_name(out.GetPointData(), "Frequency"))
# Values within 1e-9 of a threshold may round differently in float64 here and in the filter.
t = (rt - rt.min()) / (rt.max() - rt.min()) * 14
clear = np.abs(t - np.round(t)) > 1e-9
check(np.array_equal(got[clear], keys[clear]), "MIDIKey differs from the formula on Wavelet")
check(np.array_equal(np.asarray(out.PointData["ScaleDegree"])[clear], degrees[clear]),
      "ScaleDegree differs")
hz = np.asarray(out.PointData["Frequency"])
check(np.allclose(hz, 440.0 * 2.0 ** ((got - 69) / 12.0), rtol=1e-12), "Frequency is not 12-TET")
table = np.asarray(out.FieldData["MIDI_Keys"]).astype(np.int64)
check(np.array_equal(table[np.asarray(out.PointData["ScaleDegree"]).astype(np.int64)], got),
      "MIDIKey is not MIDI_Keys[ScaleDegree]")
check(set(np.unique(got)) == set(keys), "not every note of the scale is used")
names = out.FieldData["MIDI_NoteNames"]
check(names.GetValue(0) == "C4" and names.GetValue(13) == "B5", "MIDI_NoteNames wrong")
check(tuple(out.FieldData["MIDI_Range"]) == (rt.min(), rt.max()), "MIDI_Range is not the data range")

# 2. Other settings through the proxy: pentatonic minor, 3 octaves, tonic A3 (57).
midi.Scale = "Minor Pentatonic"
midi.Octaves = 3
midi.TonicKey = 57
out = dsa.WrapDataObject(servermanager.Fetch(midi))
keys, _ = expected_keys(rt, rt.min(), rt.max(), [3, 2, 2, 3, 2], 3, 57)
t = (rt - rt.min()) / (rt.max() - rt.min()) * 15
clear = np.abs(t - np.round(t)) > 1e-9
check(np.array_equal(np.asarray(out.PointData["MIDIKey"])[clear], keys[clear]),
      "minor pentatonic mapping differs")
midi.UpdatePropertyInformation()
legend = midi.GetPropertyValue("LegendAnnotations").split(";")
check(legend[:4] == ["57", "A3", "60", "C4"], "LegendAnnotations: %s" % legend[:4])

# 3. Cell data on the same field.
cells = PointDatatoCellData(Input=wavelet)
midi_cells = MIDIField(Input=cells)
midi_cells.Scalars = ["CELLS", "RTData"]
out = dsa.WrapDataObject(servermanager.Fetch(midi_cells))
rc = np.asarray(out.CellData["RTData"], dtype=np.float64)
keys, _ = expected_keys(rc, rc.min(), rc.max(), [2, 2, 1, 2, 2, 2, 1], 2, 60)
t = (rc - rc.min()) / (rc.max() - rc.min()) * 14
clear = np.abs(t - np.round(t)) > 1e-9
check(np.array_equal(np.asarray(out.CellData["MIDIKey"])[clear], keys[clear]), "cell MIDIKey differs")

# 4. A bad setting gives a clear VTK error, not a crash.
# pvpython prints through the output window too, so restore it before checking.
original_window = vtkOutputWindow.GetInstance()
messages = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(messages)
bad = MIDIField(Input=wavelet)
bad.Scalars = ["POINTS", "RTData"]
bad.Octaves = 6
bad.UpdatePipeline()
vtkOutputWindow.SetInstance(original_window)
text = messages.GetOutput()
check("past MIDI key 127" in text, "no clear error for keys past 127: %r" % text[-300:])

# 5. A state file keeps ComputeFrequency = 1 (and ComputeScaleDegree off), and the loaded
# filter produces Frequency again.
state_midi = MIDIField(registrationName="StateMIDI", Input=wavelet)
state_midi.Scalars = ["POINTS", "RTData"]
state_midi.ComputeFrequency = 1
state_midi.UpdatePipeline()
state_dir = tempfile.mkdtemp(prefix="sonicvolume_midi_state_")
state = os.path.join(state_dir, "midi_state.pvsm")
SaveState(state)
ResetSession()
check(FindSource("StateMIDI") is None, "the session was not reset")
LoadState(state)
restored = FindSource("StateMIDI")
check(restored is not None, "the state file did not restore the MIDI Field")
if restored is not None:
    check(restored.ComputeFrequency == 1, "ComputeFrequency restored as %r" % restored.ComputeFrequency)
    check(restored.ComputeScaleDegree == 0, "ComputeScaleDegree restored as %r" % restored.ComputeScaleDegree)
    restored_data = servermanager.Fetch(restored)
    restored_hz = restored_data.GetPointData().GetArray("Frequency")
    check(restored_hz is not None and restored_hz.GetNumberOfTuples() == restored_data.GetNumberOfPoints(),
          "the restored MIDI Field produces Frequency")
    check(class_name(restored_data.GetPointData(), "ScaleDegree") is None,
          "the restored MIDI Field has no ScaleDegree")
shutil.rmtree(state_dir, ignore_errors=True)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all MIDIField pvpython checks passed")
