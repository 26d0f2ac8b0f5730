"""Headless scrubbing from pvpython (sonicvolume.scrub) through OpenAL's loopback device.

A ray on the Wavelet is moved through 12 positions, one every 0.1 s of the stream, each sounding
a 0.3 s sweep. The offline renders of the same rays (Ray Sonification at each position with
Total Duration 0.3 s, fetched as data) are the ground truth: between its fade-in and the next
render's start (or its own end fade) the streamed audio must equal render k sample for sample,
placed at the frame the player's log gives. Crossfades aside: the first 10 ms of each render
(fading in over the previous) and the last 10 ms before its end (the end fade). The bound on
every crossfade's sample-to-sample jump is checked too: the two renders' own largest jump in
that window plus pi/(2C) times their largest difference there; a hard switch (no crossfade)
breaks it (the negative control in the commit that added this test).
Then a chord scrub: each streamed chord sounds exactly the keys of its ray's modes (DFT levels).
Also: the ray itself ends at the last position (moved in place), no render was dropped (every
move waited 0.1 s), every render came out within the queue bound on the sample clock, and the
stream's clock never ran dry.
Usage: pvpython --dr test_scrub.py PLUGIN.so [--server HOST:PORT]"""
import math
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

if len(sys.argv) > 3 and sys.argv[2] == "--server":
    # Client-server (Testing/ClientServer/run_scrub_server.py): the filters, the hidden copy
    # and the offline renders run on the pvserver; the player on this client.
    host, port = sys.argv[3].rsplit(":", 1)
    Connect(host, int(port))
LoadPlugin(sys.argv[1], remote=False, ns=globals())
import sonicvolume  # noqa: E402
sonicvolume.load_plugin(sys.argv[1], ns=globals())

failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


wavelet = Wavelet()
wavelet.UpdatePipeline()
ray = RaySonification(Input=wavelet, Scalars=["POINTS", "RTData"])
ray.Point1 = [-10.0, -8.0, 0.0]
ray.Point2 = [10.0, -8.0, 0.0]
ray.UpdatePipeline()

RATE = 48000
SECONDS = 0.3
INTERVAL = 0.1
C = 480  # the player's default crossfade, 10 ms at 48 kHz
positions = [([-10.0, y, 0.5 * y], [10.0, -0.3 * y, 2.0]) for y in np.linspace(-8.0, 8.0, 12)]

audio, renders = sonicvolume.scrub(ray, positions, interval=INTERVAL, preview="sweep",
                                   seconds=SECONDS, device="loopback")
check(len(renders) == len(positions), "one render per move (%d)" % len(renders))
check(not any(r["dropped"] for r in renders), "no render dropped when each move waits 0.1 s")
check(all(r["output_frame"] >= 0 for r in renders), "every render came out")
player = sonicvolume.player().SMProxy
player.UpdatePropertyInformation()
check(player.GetProperty("StreamUnderruns").GetElement(0) == 0, "the stream never ran dry")
# The sample-clock latency of each move: what was queued ahead of it (3 periods of 256) plus
# the period rendering then, at most 4 * 256 frames.
latencies = [r["output_frame"] - r["event_frame"] for r in renders]
check(max(latencies) <= 4 * 256, "each render out within the queue bound (max %d frames)" % max(latencies))
check(list(ray.Point1) == positions[-1][0] and list(ray.Point2) == positions[-1][1],
      "the ray was moved in place to the last position")

# The offline renders of the same rays.
offline = RaySonification(Input=wavelet, Scalars=["POINTS", "RTData"], TotalDuration=SECONDS)
references = []
for p1, p2 in positions:
    offline.Point1 = p1
    offline.Point2 = p2
    table = servermanager.Fetch(offline, idx=0)
    mono = table.GetColumnByName("Mono")
    references.append(np.array([mono.GetValue(i) for i in range(mono.GetNumberOfTuples())],
                               dtype=np.float32))

worst = 0.0
compared = 0
for k, r in enumerate(renders):
    start = int(r["output_frame"])
    ref = references[k]
    check(r["frames"] == len(ref), "render %d has the offline render's length (%d)" % (k, len(ref)))
    stop = int(renders[k + 1]["output_frame"]) if k + 1 < len(renders) else start + len(ref)
    stop = min(stop, start + len(ref) - C)
    segment = audio[start + C:stop]
    expected = ref[C:stop - start]
    for channel in (0, 1):
        worst = max(worst, float(np.max(np.abs(segment[:, channel] - expected))))
    compared += len(segment)
check(worst == 0.0, "the stream equals the offline renders outside the crossfades, bit for bit "
      "(%d frames compared, largest difference %.3g)" % (compared, worst))


def at(ref, n):
    """Samples n (an index array, may run past either end) of a render, 0 outside it."""
    out = np.zeros(len(n))
    inside = (n >= 0) & (n < len(ref))
    out[inside] = ref[n[inside]]
    return out


# At crossfade k, y = (1 - g) a + g b with a the previous render, b the new one and g the raised
# cosine over C frames, so |dy| <= max(|da|, |db|) + |dg| |a - b| with |dg| <= pi / (2 C): a
# bound from the two renders' own samples in that window. A hard switch jumps by |a - b| there.
worst_ratio = 0.0
for k in range(1, len(renders)):
    o_new, o_old = int(renders[k]["output_frame"]), int(renders[k - 1]["output_frame"])
    n = np.arange(o_new - 1, o_new + C + 1)
    a = at(references[k - 1], n - o_old)
    b = at(references[k], n - o_new)
    bound = (max(np.max(np.abs(np.diff(a))), np.max(np.abs(np.diff(b)))) +
             math.pi / (2 * C) * np.max(np.abs(a - b)) + 1e-6)
    jump = float(np.max(np.abs(np.diff(audio[n, 0].astype(np.float64)))))
    worst_ratio = max(worst_ratio, jump / bound)
check(worst_ratio <= 1.0, "every crossfade's sample-to-sample jump within its bound "
      "(largest jump / bound %.3f)" % worst_ratio)
end = int(renders[-1]["output_frame"]) + len(references[-1])
check(float(np.max(np.abs(audio[end:]))) == 0.0, "silence after the last preview")

# The chord preview: each streamed chord sounds the keys of its ray's modes, and no other key
# of the scale.
def level(x, hz):
    n = len(x)
    w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / (n - 1))
    t = np.arange(n) / RATE
    return 2 * abs(np.sum(w * x * np.exp(-2j * np.pi * hz * t))) / np.sum(w)


chord_positions = positions[::4]
audio, renders = sonicvolume.scrub(ray, chord_positions, interval=0.4, preview="chord",
                                   seconds=0.5, device="loopback", move_ray=False)
scale = [60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83]
for k, (p1, p2) in enumerate(chord_positions):
    offline.Point1 = p1
    offline.Point2 = p2
    modes = servermanager.Fetch(offline, idx=2)
    keys = sorted(set(int(modes.GetColumnByName("MIDIKey").GetValue(i))
                      for i in range(modes.GetNumberOfRows())))
    start = int(renders[k]["output_frame"]) + C
    x = audio[start:start + int(0.3 * RATE), 0].astype(np.float64)
    heard = [key for key in scale if level(x, 440.0 * 2 ** ((key - 69) / 12.0)) > 0.004]
    check(heard == keys, "chord %d sounds the ray's keys %s (heard %s)" % (k, keys, heard))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("scripted scrub equals the offline renders")
