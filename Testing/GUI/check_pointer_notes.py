"""Checks GUI.DockListensAtPointer: the note of the field under the pointer.

The field is Data/ramp.vti, f = x (float) on [0, 14]^3; the ray's mapping is C major over two
octaves from C4 of the range 0..14, so degree n covers n <= f < n + 1 (13 also takes f = 14):
the key of a value is known in closed form. From the client's render log (CAPTURE.renders.csv:
one row per struck note, labelled "x y z value key" by the dock) and what its real-time loopback
device played (CAPTURE):
- every strike's value is f at its point (f = x, within 1e-5: float data, interpolated),
- its key is the closed form's for that value,
- the eleven hovers over the slice (z = 7) struck eight notes (three hovers stayed in a degree:
  not struck again), the two over the block shown as Surface (z = 14: its box) two, the four
  over Extract Surface (z = 14, ParaView's hardware picking) four, the keys rising with the
  pointer,
- two hovers over the block shown as Volume strike where the view ray enters it (z = 14);
- a burst of three hovers without pauses ends on its last key; no note heard repeats the key
  heard before it, and notes start at least the player's 50 ms apart,
- each note sounds at its key's pitch: the DFT peak of 100 ms after its fade-in (or up to the
  next note) within 2 Hz of
  440 * 2^((key - 69) / 12) (a semitone here is 15 Hz or more).
Usage: pvpython --dr check_pointer_notes.py CAPTURE.wav (numpy is pvpython's)"""
import csv
import math
import sys

import numpy as np

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from sox_audio import rate_of, samples  # noqa: E402

capture = sys.argv[1]
MAJOR = [60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83]
failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


rows = list(csv.DictReader(open(capture + ".renders.csv")))
strikes = []
for r in rows:
    x, y, z, value, key = r["Label"].split()
    strikes.append((float(x), float(y), float(z), float(value), int(key), r))
for x, y, z, value, key, _ in strikes:
    expected = MAJOR[min(int(math.floor(value)), 13)]
    check(abs(value - x) <= 1e-5 and key == expected,
          "at (%.3f, %.3f, %.0f): f = %.5f, key %d (closed form %d)" % (x, y, z, value, key, expected))
paced, burst = strikes[:14], strikes[14:]
on_slice = [s for s in paced if abs(s[2] - 7.0) < 1e-6]
on_box = [s for s in paced[8:10] if abs(s[2] - 14.0) < 1e-6]
on_surface = [s for s in paced[10:] if abs(s[2] - 14.0) < 1e-6]
check(len(on_slice) == 8 and len(on_box) == 2 and len(on_surface) == 4,
      "8 strikes for 11 hovers over the slice, 2 for 2 over the block's Surface, 4 for 4 over "
      "Extract Surface (%d, %d, %d)" % (len(on_slice), len(on_box), len(on_surface)))
keys = [s[4] for s in strikes]
check(keys[:8] == MAJOR[:8], "the slice's keys rise with the pointer: %s" % keys[:8])
check(not any(int(s[5]["Dropped"]) for s in paced), "no paced strike dropped (hovers 150 ms apart)")
# The last two strikes: over the volume, where the view ray enters the block (the first
# sample whose opacity is not 0; the probe may mark the exact boundary point outside and take
# the next sample, a 511th of the way in).
volume, burst = burst[-2:], burst[:-2]
check(len(volume) == 2 and all(13.9 <= s[2] <= 14.0 for s in volume) and
      [s[4] for s in volume] == [65, 71], "2 strikes over the volume at its front face, keys 65 "
      "and 71 (%s)" % [(round(s[2], 3), s[4]) for s in volume])
# The burst back over 69, 65, 64 without pauses: the last key sounds; one passed over within the
# strike interval may have been replaced unheard, but every note that sounded started at least
# 50 ms after the one before it.
check(1 <= len(burst) <= 3 and burst[-1][4] == 64 and float(burst[-1][5]["StartFrame"]) >= 0,
      "the burst ends on the last key hovered, 64 (struck: %s)" % [s[4] for s in burst])
started = [s for s in strikes if float(s[5]["StartFrame"]) >= 0]
check(all(a[4] != b[4] for a, b in zip(started, started[1:])), "no note repeats the key just heard")
starts = [float(s[5]["StartFrame"]) for s in started]
gaps = [b - a for a, b in zip(starts, starts[1:])]
check(min(gaps) >= 2400, "notes start at least 50 ms apart (closest %.0f frames)" % min(gaps))
burst_gaps = [float(b[5]["SubmitFrame"]) - float(a[5]["SubmitFrame"]) for a, b in zip(burst, burst[1:])]
print("burst: %d keys asked for %s frames apart, %d dropped"
      % (len(burst), burst_gaps, sum(int(s[5]["Dropped"]) for s in burst)))

rate = rate_of(capture)
heard = samples(capture, rate)


def peak(x, lo, hi):
    w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(len(x)) / (len(x) - 1))
    t = np.arange(len(x)) / rate
    grid = np.arange(lo, hi, 0.1)
    power = [abs(np.sum(w * x * np.exp(-2j * np.pi * f * t))) for f in grid]
    return grid[int(np.argmax(power))]


# The window ends where the next note's crossfade begins: in the burst the notes are 48-58 ms
# apart, and 100 ms would hear the next key too (a peak pulled 6 Hz off, seen on OpenAL 1.24).
outputs = [int(round(float(s[5]["OutputFrame"]))) for s in started]
for k, (x, y, z, value, key, r) in enumerate(started):
    start = outputs[k] + 480
    stop = min(start + rate // 10, outputs[k + 1] if k + 1 < len(outputs) else len(heard))
    hz = 440.0 * 2 ** ((key - 69) / 12.0)
    found = peak(heard[start:stop], hz - 30, hz + 30)
    check(abs(found - hz) <= 2.0, "key %d sounds at %.1f Hz (expected %.1f Hz)" % (key, found, hz))
latencies = [(float(r["OutputFrame"]) - float(r["EventFrame"])) / rate * 1000 for r in rows
             if float(r["OutputFrame"]) >= 0]
print("motion -> first sample: median %.1f ms, max %.1f ms (not asserted: see the benchmarks)"
      % (float(np.median(latencies)), max(latencies)))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("the pointer played the notes of the field under it")
