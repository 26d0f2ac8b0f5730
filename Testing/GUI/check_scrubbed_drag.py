"""Checks GUI.DockScrubsWhileDragging: sound while dragging a ray's handle.

What the client's real-time loopback device played (CAPTURE, float WAV at 48 kHz) and its render
log (CAPTURE.renders.csv: one row per preview with the ray's end points as label, where its
first sample came out on the device's sample clock) against ground truth computed here:
- the previews follow the drag: at least 10 for the 20 motions, Point1's y rising from the
  snapped 0 by more than 2 units, x and Point2 unchanged, no position sounded twice in a row;
- each preview sounds, between the crossfades, as the offline render of its ray (a Ray
  Sonification with the saved ray's settings at those points and the dock's preview length,
  0.5 s) times the dock's gain (80 %), within 1e-6 (float rounding of the gain);
- no click: at every crossfade the sample-to-sample jump stays within the bound the raised
  cosine guarantees from the two renders (max(|da|, |db|) + pi / (2 C) max |a - b|, times the
  gain); a hard switch breaks it several times over (Python.Scrub's negative control);
- the drag is one undo step: one Edit > Undo after it puts the ray back on the snapped ray
  (-10, 0, 0) -> (10, 0, 0) (a drag of several steps would stop on the way, an unrecorded one
  would undo the snap).
The saved state after the Undo also gives the ray's settings for the offline renders.
Usage: pvpython --dr check_scrubbed_drag.py PLUGIN.so STATE_PREFIX CAPTURE.wav"""
import csv
import math
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

plugin, prefix, capture = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())
sys.path.insert(0, __file__.rsplit("/", 1)[0])
from sox_audio import rate_of, samples  # noqa: E402

GAIN = 0.8
SECONDS = 0.5
C = 480
failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def ray_points(state):
    ResetSession()
    LoadState(state)
    ray = FindSource("Ray 1")
    return [float(v) for v in ray.Point1] + [float(v) for v in ray.Point2]


undone = ray_points(prefix + ".undo1.pvsm")
check(np.allclose(undone, [-10, 0, 0, 10, 0, 0]), "one Undo: back on the snapped ray %s" % undone)
ray = FindSource("Ray 1")

rows = list(csv.DictReader(open(capture + ".renders.csv")))
labels = [[float(v) for v in r["Label"].split()] for r in rows]
check(len(rows) >= 10, "%d previews for 20 motions" % len(rows))
check(not any(int(r["Dropped"]) for r in rows), "no preview dropped")
ys = [p[1] for p in labels]
# Point1 rises with the handle (ParaView 5.13 announces every motion twice, within rounding:
# the dock sounds it once).
check(all(b >= a - 1e-9 for a, b in zip(ys, ys[1:])) and ys[-1] - ys[0] > 2.0,
      "Point1's y rises with the drag: %s" % ", ".join("%.2f" % y for y in ys))
check(all(not np.allclose(a, b, rtol=0, atol=1e-8) for a, b in zip(labels, labels[1:])),
      "no position sounded twice in a row")
check(all(abs(p[0] + 10) < 1e-6 and abs(p[2]) < 1.0 and np.allclose(p[3:], [10, 0, 0])
          for p in labels), "Point1 moves up in the view, Point2 stays")

# The offline render of each preview: the saved ray's settings, the preview's length.
pxm = servermanager.ProxyManager().SMProxyManager
copy = pxm.NewProxy("filters", "RaySonification")
copy.Copy(ray.SMProxy)
for name, value in (("TimeMode", 1), ("TotalDuration", SECONDS), ("NumberOfRays", 1),
                    ("AudioForEachRay", 0)):
    copy.GetProperty(name).SetElement(0, value)
offline = servermanager._getPyProxy(copy)
references = []
for p in labels:
    offline.Point1 = p[:3]
    offline.Point2 = p[3:]
    table = servermanager.Fetch(offline, idx=0)
    mono = table.GetColumnByName("Mono")
    references.append(GAIN * np.array([mono.GetValue(i) for i in range(mono.GetNumberOfTuples())]))

rate = rate_of(capture)
check(rate == 48000, "the capture is at 48 kHz")
heard = samples(capture, rate)
starts = [int(round(float(r["OutputFrame"]))) for r in rows]
worst, compared = 0.0, 0
for k, start in enumerate(starts):
    ref = references[k]
    stop = min(starts[k + 1] if k + 1 < len(starts) else start + len(ref), start + len(ref) - C)
    if stop > start + C:
        worst = max(worst, float(np.max(np.abs(heard[start + C:stop] - ref[C:stop - start]))))
        compared += stop - start - C
check(compared > 0 and worst <= 1e-6, "each preview sounds as its offline render times the gain "
      "between crossfades (%d samples, largest difference %.2g)" % (compared, worst))


def at(ref, n):
    out = np.zeros(len(n))
    inside = (n >= 0) & (n < len(ref))
    out[inside] = ref[n[inside]]
    return out


ratio = 0.0
for k in range(1, len(starts)):
    n = np.arange(starts[k] - 1, starts[k] + C + 1)
    a, b = at(references[k - 1], n - starts[k - 1]), at(references[k], n - starts[k])
    bound = (max(np.max(np.abs(np.diff(a))), np.max(np.abs(np.diff(b)))) +
             math.pi / (2 * C) * np.max(np.abs(a - b)) + 1e-6)
    ratio = max(ratio, float(np.max(np.abs(np.diff(heard[n])))) / bound)
check(ratio <= 1.0, "no click: every crossfade's jump within its bound (largest jump / bound %.3f)" % ratio)
latencies = [(float(r["OutputFrame"]) - float(r["EventFrame"])) / rate * 1000 for r in rows]
print("motion -> first sample: median %.1f ms, max %.1f ms (not asserted: see the benchmarks)"
      % (float(np.median(latencies)), max(latencies)))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("the previews followed the drag without a click, and the drag is one undo step")
