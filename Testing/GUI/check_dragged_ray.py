"""Checks GUI.DockDragMovesRay: after the drag of the ray's Point1 handle (no Apply), the state
saved by the client holds the moved Point1, and what the dock played through OpenAL's
wave-file backend is the moved ray's sound, not the snapped ray's.

The state is loaded here in pvpython; the ray's audio is computed again for its saved points
(the moved ray) and for Point1 put back where Snap X left it, (-10, 0, 0) (the snapped ray).
OpenAL resamples and starts after some latency, so both references are resampled with sox
and aligned with the played signal by cross-correlation (as check_played_wave.py does).
Thresholds: the played sound must match the moved ray in shape (normalised correlation
>= 0.95, the bar check_played_wave.py uses for the same path) and match the snapped ray
clearly worse (by at least 0.1 below the moved ray's correlation), so a drag that did not
reach the audio fails.
Usage: pvpython --dr check_dragged_ray.py PLUGIN.so STATE.pvsm PLAYED.wav WORKDIR"""
import os
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sox_audio import rate_of, samples  # noqa: E402

plugin, state, played, work = sys.argv[1:5]
LoadPlugin(plugin, remote=False, ns=globals())
os.makedirs(work, exist_ok=True)
for path in (state, played):
    if not os.path.exists(path):
        print("FAIL: %s does not exist" % path)
        sys.exit(1)

LoadState(state)
ray = FindSource("Ray 1")
if ray is None:
    print("FAIL: no 'Ray 1' in the saved state")
    sys.exit(1)
moved = list(ray.Point1)
snapped = [-10.0, 0.0, 0.0]
# The drag moved the handle up by a fifth of the view's height: several world units on the
# 20-unit Wavelet. 2 units is far above any rounding and far below the drag.
distance = float(np.linalg.norm(np.subtract(moved, snapped)))
print("Point1 after the drag: %s (%.2f from the snapped point)" % (moved, distance))
if distance < 2.0:
    print("FAIL: Point1 did not move with the drag")
    sys.exit(1)


def reference(name):
    path = os.path.join(work, name)
    SaveData(path, proxy=OutputPort(ray, 0), Encoding="Float 32-bit")
    return path


moved_wav = reference("moved.wav")
ray.Point1 = snapped
snapped_wav = reference("snapped.wav")


rate = rate_of(played)
heard = samples(played, rate)
if np.max(np.abs(heard)) == 0.0:
    print("FAIL: the played file is silent")
    sys.exit(1)


def match(expected):
    # The client plays the ray's 5 s scan (its default Total Duration) for 2 s: compare the
    # first second of each reference, which the played part holds even after OpenAL's latency.
    expected = expected[:rate]
    n = len(expected)
    if len(heard) < n:
        return 0.0
    correlation = np.correlate(heard, expected, mode="valid")
    lag = int(np.argmax(np.abs(correlation)))
    segment = heard[lag:lag + n]
    return float(np.dot(segment, expected) / (np.linalg.norm(segment) * np.linalg.norm(expected)))


moved_shape = match(samples(moved_wav, rate))
snapped_shape = match(samples(snapped_wav, rate))
print("correlation with the moved ray %.4f, with the snapped ray %.4f" % (moved_shape, snapped_shape))
if moved_shape < 0.95 or snapped_shape > moved_shape - 0.1:
    print("FAIL: the played sound is not the moved ray's")
    sys.exit(1)
print("the drag reached the ray and its sound")
