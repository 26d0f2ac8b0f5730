"""pvpython test of Ray Sonification: the proxy, its outputs through servermanager.Fetch, and
the WAV and MIDI exports through SaveData, read back with independent tools (sox, ffprobe,
mido). Usage: pvpython --dr test_ray_sonification.py PLUGIN.so OUTDIR"""
import json
import os
import subprocess
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

LoadPlugin(sys.argv[1], remote=False, ns=globals())
outdir = sys.argv[2]
os.makedirs(outdir, exist_ok=True)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


# A linear ramp f = x + 10 on x in [-10, 10]: RTData is not linear, so build it with a
# Calculator; the C major mapping over two octaves has thresholds every 20/14 in x.
wavelet = Wavelet(WholeExtent=[-10, 10, -3, 3, -3, 3])
ramp = Calculator(Input=wavelet, ResultArrayName="ramp", Function="coordsX + 10")
ray = RaySonification(Input=ramp)
ray.Scalars = ["POINTS", "ramp"]
ray.Point1 = [-10.0, 0.1, 0.2]
ray.Point2 = [10.0, 0.1, 0.2]
ray.TotalDuration = 1.4
ray.SampleRate = 44100

modes = dsa.WrapDataObject(servermanager.Fetch(ray, idx=2))
distance = np.asarray(modes.RowData["Distance"])
keys = np.asarray(modes.RowData["MIDIKey"])
check(len(distance) == 14, "expected 14 modes, got %d" % len(distance))
expected = np.arange(14) * 20.0 / 14
check(np.max(np.abs(distance - expected)) < 1e-9, "mode distances: %s" % (distance - expected))
check(list(keys) == [60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83], "keys %s" % keys)
onset = np.asarray(modes.RowData["Onset"])
check(np.allclose(onset, np.arange(14) * 0.1, atol=1e-12), "onsets %s" % onset)

audio = dsa.WrapDataObject(servermanager.Fetch(ray, idx=0))
mono = np.asarray(audio.RowData["Mono"])
check(len(mono) == round(1.4 * 44100), "audio length %d" % len(mono))
check(np.all(np.isfinite(mono)) and np.max(np.abs(mono)) <= 0.8911, "audio finite and limited")
rate = audio.FieldData["SampleRate"][0]
check(rate == 44100, "SampleRate field data %s" % rate)

segments = dsa.WrapDataObject(servermanager.Fetch(ray, idx=1))
check(segments.GetNumberOfCells() == 14, "14 modal segments")
check(np.array_equal(np.asarray(segments.CellData["MIDIKey"]), keys), "segment keys")

# WAV through SaveData (File > Save Data uses the same writer factory), 16-bit and float.
for encoding, codec, bits in (("PCM 16-bit", "pcm_s16le", "16"), ("Float 32-bit", "pcm_f32le", "32")):
    path = os.path.join(outdir, "ray_%s.wav" % bits)
    if os.path.exists(path):
        os.remove(path)
    SaveData(path, proxy=OutputPort(ray, 0), Encoding=encoding)
    check(os.path.exists(path), "SaveData wrote no %s" % path)
    probe = json.loads(subprocess.run(
        ["ffprobe", "-v", "error", "-show_streams", "-of", "json", path],
        check=True, capture_output=True, text=True).stdout)["streams"][0]
    check(probe["codec_name"] == codec, "%s codec %s" % (path, probe["codec_name"]))
    check(int(probe["sample_rate"]) == 44100 and int(probe["channels"]) == 1, "%s format" % path)
    samples = int(subprocess.run(["soxi", "-s", path], check=True, capture_output=True,
                                 text=True).stdout)
    check(samples == len(mono), "%s has %d samples, expected %d" % (path, samples, len(mono)))
    raw = subprocess.run(["sox", path, "-t", "f32", "-"], check=True, capture_output=True).stdout
    decoded = np.frombuffer(raw, dtype=np.float32)
    # 16-bit: half an LSB of rounding, plus up to one LSB because readers divide by 32768
    # while the writer scales by 32767 (so that +1 and -1 are symmetric).
    tolerance = 1.5 / 32767 if bits == "16" else 0.0
    check(np.max(np.abs(decoded - mono)) <= tolerance + 1e-7,
          "%s decoded by sox differs by %g" % (path, np.max(np.abs(decoded - mono))))

# MIDI through SaveData on the mode table.
mid = os.path.join(outdir, "ray.mid")
SaveData(mid, proxy=OutputPort(ray, 2))
check(os.path.exists(mid), "SaveData wrote no MIDI file")
reader = subprocess.run(
    ["/usr/bin/python3", "-c",  # Debian's python, where python3-mido is installed
     "import mido,sys,json; f=mido.MidiFile(sys.argv[1]); t=0; out=[]\n"
     "for m in f:\n    t+=m.time\n    (m.type=='note_on' and m.velocity>0) and out.append([m.note,t])\n"
     "print(json.dumps(out))", mid], check=True, capture_output=True, text=True)
notes = json.loads(reader.stdout)
check([n for n, _ in notes] == list(keys), "MIDI note order %s" % notes)
check(max(abs(t - o) for (_, t), o in zip(notes, onset)) < 1.0 / 960, "MIDI note times")

# Changing only an audio setting re-renders without a new march.
ray.UpdatePipeline()
ray.Absorption = 0.2  # not the default (0.05)
ray.UpdatePipeline()
audio2 = dsa.WrapDataObject(servermanager.Fetch(ray, idx=0))
check(not np.array_equal(np.asarray(audio2.RowData["Mono"]), mono), "absorption changed nothing")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all RaySonification pvpython checks passed")
