"""pvpython test (issue 17): the Paper preset sets the paper's choices, they act through the
pipeline, and a state file keeps them.

  1. apply_paper_preset on MIDI Field and Ray Sonification: every paper setting holds; a new
     Ray Sonification is not the preset (the check can fail).
  2. Through the pipeline: MIDI Field maps the field's maximum (and only it) to the closing
     octave key C6 = 84; the ray, which starts outside the data, has amplitudes
     A_ini exp(-m D_i) with D_i from its start point (Modes table), and HRTF audio.
  3. SaveState, ResetSession, LoadState: the restored proxies are still the preset and render
     the same audio, sample for sample.
Usage: pvpython --dr test_paper_preset.py PLUGIN.so PYTHONDIR OUTDIR"""
import os
import sys

import numpy as np

plugin, pythondir, outdir = sys.argv[1:4]
sys.path.insert(0, pythondir)
os.makedirs(outdir, exist_ok=True)

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402

import sonicvolume  # noqa: E402

LoadPlugin(plugin, remote=False, ns=globals())
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def audio_of(ray):
    table = dsa.WrapDataObject(servermanager.Fetch(ray, idx=0))
    return {name: np.array(table.RowData[name]) for name in ("Left", "Right")
            if name in table.RowData.keys()}


wavelet = Wavelet(registrationName="Field")  # -10..10 in each axis, RTData ~ 37..277
midi = MIDIField(registrationName="PaperMIDI", Input=wavelet)
midi.Scalars = ["POINTS", "RTData"]
ray = RaySonification(registrationName="PaperRay", Input=wavelet)
ray.Scalars = ["POINTS", "RTData"]
ray.Point1 = [-16.0, 0.5, 0.5]  # 6 units before the data
ray.Point2 = [12.0, 0.5, 0.5]
ray.TimeMode = "Total Duration"
ray.TotalDuration = 2.0
ray.SampleRate = 44100.0

# 1. The preset.
check(not sonicvolume.is_paper_preset(RaySonification(Input=wavelet)),
      "a new Ray Sonification already counts as the paper preset")
applied = sonicvolume.apply_paper_preset(midi, ray)
check(len(applied[1]) == len(sonicvolume.PAPER_SETTINGS),
      "Ray Sonification got %d of %d paper settings" % (len(applied[1]), len(sonicvolume.PAPER_SETTINGS)))
check(sonicvolume.is_paper_preset(midi) and sonicvolume.is_paper_preset(ray), "preset not applied")
try:
    sonicvolume.apply_paper_preset(wavelet)
    check(False, "a Wavelet source was accepted by apply_paper_preset")
except ValueError:
    pass

# 2. Through the pipeline: the top note ...
midi.UpdatePipeline()
image = dsa.WrapDataObject(servermanager.Fetch(midi))
keys = np.asarray(image.PointData["MIDIKey"]).astype(int)
values = np.asarray(image.PointData["RTData"])
top = values == values.max()
check(np.all(keys[top] == 84), "f_max maps to %s, not C6 = 84" % np.unique(keys[top]))
check(np.all(keys[~top] <= 83), "a value below f_max maps to C6")
# ... the absorption from the ray start ...
ray.UpdatePipeline()
modes = dsa.WrapDataObject(servermanager.Fetch(ray, idx=2))
distance = np.asarray(modes.RowData["Distance"])
amplitude = np.asarray(modes.RowData["Amplitude"])
sounding = amplitude > 0
m, a0 = ray.Absorption[0] if hasattr(ray.Absorption, "__len__") else ray.Absorption, ray.InitialAmplitude
expected = a0 * np.exp(-m * distance)
check(distance.min() >= 6.0 - 1e-9, "the first mode is at %g, not at the data entry 6" % distance.min())
check(np.allclose(amplitude[sounding], expected[sounding], rtol=1e-12, atol=0),
      "amplitudes are not A_ini exp(-m D_i) from the ray start: worst %g"
      % np.max(np.abs(amplitude[sounding] - expected[sounding])))
# ... and HRTF audio.
before = audio_of(ray)
check(sorted(before) == ["Left", "Right"], "no binaural channels: %s" % sorted(before))
check(all(np.max(np.abs(x)) > 0.01 for x in before.values()), "silent audio")

# 3. A state file keeps the preset.
state = os.path.join(outdir, "paper_preset.pvsm")
SaveState(state)
ResetSession()
check(FindSource("PaperRay") is None, "the session was not reset")
LoadState(state)
ray2, midi2 = FindSource("PaperRay"), FindSource("PaperMIDI")
check(ray2 is not None and midi2 is not None, "the state lost the proxies")
if ray2 is not None and midi2 is not None:
    check(sonicvolume.is_paper_preset(ray2) and sonicvolume.is_paper_preset(midi2),
          "the restored proxies are not the paper preset: %s"
          % [(n, str(ray2.GetPropertyValue(n))) for n, _ in sonicvolume.PAPER_SETTINGS
             if n in ray2.ListProperties()])
    after = audio_of(ray2)
    check(sorted(after) == sorted(before) and all(np.array_equal(after[c], before[c]) for c in before),
          "the restored ray sounds different")

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("paper preset: all checks passed")
