"""pvpython test of the note preview through the AudioPlayer proxy (the path the Sonification
dock's piano keys and matched patterns take): properties NoteKeys, NoteDuration and
NoteA4Frequency, command PlayNotes, information Duration/Channels/LastError, and
sonicvolume.play_notes.

Usage: pvpython --dr test_play_notes.py PLUGIN.so PYTHONDIR OUTDIR
ALSOFT_CONF selects OpenAL's wave-file backend writing OUTDIR/notes.wav (real time, 0.6 s).
The played file must hold A4 (440 Hz) then E5 (659.26 Hz): the peak of each 0.3 s slot's
Hann-windowed spectrum (zero-padded to 0.1 Hz bins) within 1 Hz of the key's frequency.
"""
import os
import sys

import numpy as np

plugin, pythondir, outdir = sys.argv[1:4]
sys.path.insert(0, pythondir)
os.makedirs(outdir, exist_ok=True)

from paraview.simple import *  # noqa: E402,F401,F403

import sonicvolume  # noqa: E402
from float_wav import read_float_wav  # noqa: E402  (beside this script)

sonicvolume.load_plugin(plugin, ns=globals())
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)

def info(sm, name):
    sm.UpdatePropertyInformation()
    return sm.GetProperty(name).GetElement(0)


# Errors come back through LastError: a key outside MIDI.
p = sonicvolume.player()
sm = p.SMProxy
sm.GetProperty("NoteKeys").SetNumberOfElements(1)
sm.GetProperty("NoteKeys").SetElement(0, 200)
sm.UpdateVTKObjects()
sm.InvokeCommand("PlayNotes")
check("outside MIDI" in info(sm, "LastError"), "LastError %r" % info(sm, "LastError"))

keys, seconds = [69, 76], 0.3
player = sonicvolume.play_notes(keys, seconds=seconds, wait=True)
check(player is not None, "play_notes returned None with the wave backend")
check(info(sm, "LastError") == "", "LastError %r" % info(sm, "LastError"))
check(info(sm, "Channels") == "Notes", "channels %r" % info(sm, "Channels"))
check(abs(info(sm, "Duration") - 2 * seconds) < 1e-4, "duration %g" % info(sm, "Duration"))
check(not sonicvolume.playing(), "still playing after wait=True")
sonicvolume.close()  # the wave backend finalises the file

channels, rate, samples = read_float_wav(os.path.join(outdir, "notes.wav"))
check(channels == 2, "played file: %d channels" % channels)
left = samples[0::2].astype(np.float64)
nonzero = np.flatnonzero(np.abs(left) > 1e-6)
check(len(nonzero) > 0, "the played file is silent")
if len(nonzero):
    start = nonzero[0]
    slot = int(round(seconds * rate))
    for n, key in enumerate(keys):
        x = left[start + n * slot + rate // 100:start + (n + 1) * slot - rate // 100]
        expected = 440.0 * 2.0 ** ((key - 69) / 12.0)
        size = 10 * rate  # 0.1 Hz bins
        spectrum = np.abs(np.fft.rfft(x * np.hanning(len(x)), size))
        peak = np.argmax(spectrum) * rate / size
        print("note %d: key %d, peak %.2f Hz, expected %.2f Hz, level %.3f"
              % (n, key, peak, expected, np.max(np.abs(x))))
        check(abs(peak - expected) < 1.0, "key %d peaks at %.2f Hz, not %.2f" % (key, peak, expected))
        check(0.1 < np.max(np.abs(x)) <= 0.5 + 1e-6, "key %d level %g" % (key, np.max(np.abs(x))))

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("OK")
