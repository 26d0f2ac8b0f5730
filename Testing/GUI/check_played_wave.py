"""Checks what the Sonification dock played through OpenAL's wave-file backend against the
ray's own audio, computed here again with pvpython (same Wavelet, same default ray, 0.5 s).
OpenAL resamples to its device rate and starts after some latency, so the reference is
resampled with sox and aligned by cross-correlation; the played signal must match it in shape
(normalised correlation >= 0.95) and in level (the dock's default gain 0.8, within 10 %).
Usage: pvpython --dr check_played_wave.py PLUGIN.so PLAYED.wav WORKDIR"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sox_audio import rate_of, samples  # noqa: E402

plugin, played, work = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())
os.makedirs(work, exist_ok=True)
if not os.path.exists(played):
    print("FAIL: the dock played nothing: %s does not exist" % played)
    sys.exit(1)

# Update the source first, as the GUI's Apply did, so the ray's defaults (the array, and the
# data's diagonal from Point1 to Point2) come from the data, as they did in the dock.
wavelet = Wavelet()
wavelet.UpdatePipeline()
ray = RaySonification(Input=wavelet)
ray.TotalDuration = 0.5
reference = os.path.join(work, "reference.wav")
SaveData(reference, proxy=OutputPort(ray, 0), Encoding="Float 32-bit")


rate = rate_of(played)
# The played file is stereo with the mono ray in both channels: sox -c 1 averages them.
heard = samples(played, rate)
expected = samples(reference, rate)
if np.max(np.abs(heard)) == 0.0:
    print("FAIL: the played file is silent")
    sys.exit(1)
n = len(expected)
correlation = np.correlate(heard, expected, mode="valid") if len(heard) >= n else np.array([0.0])
lag = int(np.argmax(correlation))
segment = heard[lag:lag + n]
shape = float(np.dot(segment, expected) / (np.linalg.norm(segment) * np.linalg.norm(expected)))
level = float(np.dot(segment, expected) / np.dot(expected, expected))
print("played %d samples at %d Hz; latency %.1f ms; correlation %.4f; level %.3f"
      % (len(heard), rate, 1000.0 * lag / rate, shape, level))
if shape < 0.95 or abs(level - 0.8) > 0.08:
    print("FAIL: the played audio does not match the ray's audio")
    sys.exit(1)
print("the dock played the ray's audio")
