"""Sound Matrix Chords through ParaView's proxies, as the README's example runs it: Ray
Sonification with 8 rays over the Wavelet, its sound matrix as chords, saved as WAV and MIDI.

- Default properties: every chord (port 1) has exactly the distinct keys of its matrix column
  (port 3 of Ray Sonification), and the audio lasts Total Duration.
- Voice Limit 4 with Even Spread: no chord has more than 4 keys, and they are the column's.
- The WAV file is mono at the table's rate with the table's length; the MIDI file is format 1
  with a tempo track and one track per ray holding that ray's notes (mido reads it).
- Every property of the proxy is documented.

Usage: pvpython --dr test_sound_matrix_chords.py PLUGIN.so OUTPUT_DIR"""
import os
import sys
import wave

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


field = Wavelet()
ray = RaySonification(Input=field, Scalars=["POINTS", "RTData"], Point1=[-10, -10, 0],
                      Point2=[10, -10, 0], NumberOfRays=8, SweepVector=[0, 20, 0])
chords = SoundMatrixChords(Input=OutputPort(ray, 3))
chords.UpdatePipeline()

matrix = servermanager.Fetch(ray, idx=3)
columns, rows = matrix.GetDimensions()[0], matrix.GetDimensions()[1]
keys = np.asarray(dsa.WrapDataObject(matrix).PointData["MIDIKey"]).reshape(rows, columns)
check((columns, rows) == (256, 8), "matrix %d x %d, expected 256 x 8" % (columns, rows))


def chord_keys(table):
    array = table.GetColumnByName("Keys")
    return [[int(k) for k in array.GetValue(i).split()] for i in range(array.GetNumberOfValues())]


def column_keys(c):
    return sorted(set(int(k) for k in keys[:, c] if k >= 0))


frames = chord_keys(servermanager.Fetch(chords, idx=1))
check(len(frames) == columns, "%d chords for %d columns" % (len(frames), columns))
mismatched = [c for c in range(min(len(frames), columns)) if frames[c] != column_keys(c)]
check(not mismatched, "chords differ from their matrix columns at %s" % mismatched[:10])
# The Wavelet varies across the sweep: real chords, not one note doubled by every ray.
check(max(len(f) for f in frames) >= 3, "no chord of 3 notes or more: %s" % frames[:4])

audio = dsa.WrapDataObject(servermanager.Fetch(chords, idx=0))
mono = np.asarray(audio.RowData["Mono"])
rate = float(audio.FieldData["SampleRate"][0])
check(len(mono) == round(5.0 * rate), "%d samples, expected 5 s at %g Hz" % (len(mono), rate))
# Limit normalisation: the summed chords peak at -1 dBFS at most (0.891 in float32).
check(0.1 < np.abs(mono).max() <= np.float32(0.891), "peak %g" % np.abs(mono).max())

# Voice limit with an even spread over the rays.
chords.VoiceLimit = 4
chords.VoicePriority = "Even Spread"
limited = chord_keys(servermanager.Fetch(chords, idx=1))
check(all(len(f) <= 4 for f in limited), "a chord has more than 4 keys")
check(all(set(f) <= set(column_keys(c)) for c, f in enumerate(limited)),
      "a limited chord has a key its column does not")
check(sum(len(f) == 4 for f in limited) > 0, "the limit is never reached: the check is void")

# Export: WAV (mono, 16-bit PCM) and MIDI (a track per ray).
wav_path, mid_path = os.path.join(outdir, "chords.wav"), os.path.join(outdir, "chords.mid")
for path in (wav_path, mid_path):
    if os.path.exists(path):
        os.remove(path)
SaveData(wav_path, proxy=OutputPort(chords, 0))
SaveData(mid_path, proxy=OutputPort(chords, 2))
limited_audio = servermanager.Fetch(chords, idx=0)
with wave.open(wav_path, "rb") as w:
    check(w.getnchannels() == 1, "WAV has %d channels" % w.getnchannels())
    check(w.getframerate() == int(rate), "WAV rate %d" % w.getframerate())
    check(w.getnframes() == limited_audio.GetNumberOfRows(),
          "WAV has %d frames, the table %d" % (w.getnframes(), limited_audio.GetNumberOfRows()))

import mido  # noqa: E402
mid = mido.MidiFile(mid_path)
check(mid.type == 1 and len(mid.tracks) == 9, "MIDI type %d with %d tracks, expected 1 and 9"
      % (mid.type, len(mid.tracks)))
modes = dsa.WrapDataObject(servermanager.Fetch(chords, idx=2))
ray_index = np.asarray(modes.RowData["RayIndex"])
for r in range(min(8, len(mid.tracks) - 1)):
    notes = sum(1 for m in mid.tracks[r + 1] if m.type == "note_on" and m.velocity > 0)
    check(notes == int(np.sum(ray_index == r)),
          "ray %d: %d notes in its track, %d modes" % (r, notes, int(np.sum(ray_index == r))))

# Every property documented (the panel's help).
it = servermanager.vtkSMPropertyIterator()
it.SetProxy(chords.SMProxy)
it.Begin()
while not it.IsAtEnd():
    doc = it.GetProperty().GetDocumentation()
    check(doc is not None and doc.GetDescription().strip() != "", "%s has no documentation" % it.GetKey())
    it.Next()

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("all Sound Matrix Chords checks passed: %d chords, largest %d notes" %
      (len(frames), max(len(f) for f in frames)))
