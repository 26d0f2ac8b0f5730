"""Latency of sound while dragging a ray (issue 26), from pvpython: a builtin session or a
pvserver on this machine (--server), on a Wavelet of n^3 points.

A drag is simulated as the dock's scrubbing does it: motion events due every 1/--rate s (60 Hz,
a mouse), the ray's Point1 sliding across the field; whenever the client is free it answers the
newest due motion (older ones are folded, as the dock folds them) with a preview (a hidden copy
of the ray with a 0.5 s Total Duration, marched and streamed: sonicvolume.Scrubber), and moves
the ray itself in place at most every 100 ms and a third of the time (the dock's rule). The player runs on the real-time
loopback device, a sound card's clock without a sound card: latency is from the motion's due
time to the first sample of its preview in the device's output, on that clock. Reported: the
median, 95th percentile and maximum, motions folded, previews dropped by the player, stream
underruns, and the CPU used while dragging (this process, and the pvserver's: cores = CPU
seconds / wall seconds).

Usage: pvpython bench_scrub.py --plugin SonicVolume.so [--sizes 256 512] [--server]
       [--seconds 10] [--rate 60] [--json out.json]
"""
import argparse
import json
import os
import socket
import subprocess
import sys
import time

import numpy as np

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--sizes", type=int, nargs="+", default=[256, 512])
parser.add_argument("--server", action="store_true", help="on a pvserver started here")
parser.add_argument("--seconds", type=float, default=10.0, help="length of each drag")
parser.add_argument("--rate", type=float, default=60.0, help="motion events per second")
parser.add_argument("--json")
args = parser.parse_args()

from paraview.simple import *  # noqa: E402,F401,F403


def cpu_seconds(pid):
    """User + system CPU seconds of a process, all its threads (from /proc)."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


server = None
if args.server:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = dict(os.environ, PV_PLUGIN_PATH="")
    server = subprocess.Popen(["pvserver", "--dr", "--server-port=%d" % port],
                              stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, env=env,
                              start_new_session=True)
    for _ in range(600):
        try:
            Connect("localhost", port)
            break
        except Exception:  # noqa: BLE001 (not listening yet)
            time.sleep(0.1)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(args.plugin))))
LoadPlugin(args.plugin, remote=False, ns=globals())
import sonicvolume  # noqa: E402
sonicvolume.load_plugin(args.plugin, ns=globals())

results = []
for n in args.sizes:
    half = n // 2
    wavelet = Wavelet(WholeExtent=[-half, half - 1] * 3)
    t = time.time()
    wavelet.UpdatePipeline()
    ray = RaySonification(Input=wavelet, Scalars=["POINTS", "RTData"],
                          Point1=[-half, -half / 2.0, 0.0], Point2=[half - 1, 0.0, 0.0])
    ray.UpdatePipeline()  # the field's range, once
    setup = time.time() - t
    scrub = sonicvolume.Scrubber(ray, preview="sweep", seconds=0.5, device="loopback-realtime",
                                 move_ray=False)

    def point1(k):
        # Point1 slides across half the field's height and back, like a dragged handle.
        u = (k / (args.rate * 2.0)) % 2.0
        y = (u if u < 1.0 else 2.0 - u) * half - half / 2.0
        return [-half, y, 0.3 * y]

    for k in range(5):  # warm-up: the copy's first march, the stream's start
        scrub.move(point1(k), ray.Point2)
        scrub.listen(0.05)
    first_id = len(scrub.renders())
    folded = 0
    moves = int(args.seconds * args.rate)
    start_clock = scrub.clock() + 0.05
    last_ray, ray_cost = -1.0, 0.0
    move_costs, ray_costs = [], []
    wall0, cpu0 = time.time(), time.process_time()
    server_cpu0 = cpu_seconds(server.pid) if server else 0.0
    k = 0
    while k < moves:
        now = scrub.clock()
        due = start_clock + k / args.rate
        if now < due:
            time.sleep(min(due - now, 0.005))
            continue
        newest = min(moves - 1, int((now - start_clock) * args.rate))
        folded += newest - k
        k = newest
        t = time.perf_counter()
        scrub.move(point1(k), ray.Point2, event_clock=start_clock + k / args.rate)
        move_costs.append(time.perf_counter() - t)
        if now - last_ray >= max(0.1, 2 * ray_cost):  # the ray itself, as the dock does
            t = time.perf_counter()
            ray.Point1 = point1(k)
            ray.UpdatePipeline()
            ray_cost = time.perf_counter() - t
            ray_costs.append(ray_cost)
            last_ray = scrub.clock()
        k += 1
    wall = time.time() - wall0
    cpu = time.process_time() - cpu0
    server_cpu = cpu_seconds(server.pid) - server_cpu0 if server else 0.0
    scrub.listen(0.6)
    renders = scrub.renders()[first_id:]
    latencies = np.array([r["latency"] for r in renders if r["latency"] is not None]) * 1000
    player = sonicvolume.player().SMProxy
    player.UpdatePropertyInformation()
    row = {
        "session": "pvserver (localhost)" if server else "builtin",
        "points": "%d^3" % n, "setup_s": round(setup, 1),
        "motions": moves, "previews": len(renders), "folded": folded,
        "dropped": sum(r["dropped"] for r in renders),
        "underruns": player.GetProperty("StreamUnderruns").GetElement(0),
        "median_ms": round(float(np.median(latencies)), 1),
        "p95_ms": round(float(np.percentile(latencies, 95)), 1),
        "max_ms": round(float(np.max(latencies)), 1),
        "client_cores": round(cpu / wall, 2), "server_cores": round(server_cpu / wall, 2),
        # What a latency is made of: a preview's own cost (march the copy, fetch, stream), the
        # queue ahead of it (at most 3 x 256 frames, 16 ms), and waiting for the ray's update.
        "preview_cost_ms": round(1000 * float(np.median(move_costs)), 1),
        "ray_update_ms": round(1000 * float(np.median(ray_costs)), 1) if ray_costs else None,
    }
    print(json.dumps(row))
    sys.stdout.flush()
    results.append(row)
    scrub.close()
    Delete(ray)
    Delete(wavelet)
    del scrub, ray, wavelet

if args.json:
    with open(args.json, "w") as f:
        json.dump(results, f, indent=1)
if server:
    Disconnect()
    server.terminate()
    server.wait()
