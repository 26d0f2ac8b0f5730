"""Checks the note the Sonification dock previewed (a piano-legend click) through the
AudioPlayer proxy's PlayNotes, as OpenAL's wave-file backend wrote it: one note of about 0.6 s
whose spectral peak (Hann window, zero-padded to 0.1 Hz bins) lies within 1 Hz of the
equal-temperament frequency of a key of the ray's legend (C major from C4 over two octaves,
the Ray Sonification defaults), at the level PlayNotes gives (peak 0.5 at gain 1).
Usage: pvpython --dr check_previewed_note.py PLAYED.wav"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from float_wav import read_float_wav  # noqa: E402

played = sys.argv[1]
if not os.path.exists(played):
    print("FAIL: the dock previewed nothing: %s does not exist" % played)
    sys.exit(1)
try:
    channels, rate, samples = read_float_wav(played)
except ValueError as error:
    print("FAIL: %s" % error)
    sys.exit(1)
left = samples[0::channels].astype(np.float64)
loud = np.flatnonzero(np.abs(left) > 1e-3)
if len(loud) == 0:
    print("FAIL: the previewed note is silent")
    sys.exit(1)
start, end = loud[0], loud[-1]
length = (end - start) / rate
segment = left[start:start + int(0.5 * rate)]
spectrum = np.abs(np.fft.rfft(segment * np.hanning(len(segment)), 10 * rate))
peak = np.argmax(spectrum) / 10.0
key = int(round(69 + 12 * np.log2(peak / 440.0)))
expected = 440.0 * 2.0 ** ((key - 69) / 12.0)
legend = [60 + 12 * o + s for o in (0, 1) for s in (0, 2, 4, 5, 7, 9, 11)] + [84]
level = float(np.max(np.abs(left)))
print("previewed: peak %.2f Hz, nearest key %d (%.2f Hz), %.2f s above -60 dB, level %.3f"
      % (peak, key, expected, length, level))
if abs(peak - expected) > 1.0 or key not in legend:
    print("FAIL: the peak is not at a key of the legend")
    sys.exit(1)
if not (0.3 < length < 0.7) or not (0.3 < level <= 0.5 + 1e-6):
    print("FAIL: not one note of about 0.6 s at PlayNotes' level")
    sys.exit(1)
print("the dock previewed the key through the player")
