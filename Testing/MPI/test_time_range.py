"""Distributed = serial for the range over all time steps (issue 14): a drift series split over
2 ranks (each holds half of the x ramp, so each rank's own range over the steps is narrower)
gives every rank the same MIDI_Range as the serial run, exactly (a min/max reduction).
Usage: python3 test_time_range.py PVBATCH MPIEXEC PLUGIN.so WORKDIR"""
import os
import shutil
import subprocess
import sys

import numpy as np

pvbatch, mpiexec, plugin, work = sys.argv[1:5]
job = os.path.join(os.path.dirname(os.path.abspath(__file__)), "time_range_job.py")
shutil.rmtree(work, ignore_errors=True)
series = os.path.join(work, "series")
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def run(ranks):
    prefix = os.path.join(work, "np%d" % ranks)
    command = [pvbatch, "--dr", job, plugin, series, prefix]
    if ranks > 1:
        command = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), pvbatch, "--mpi",
                   "--symmetric", "--dr", job, plugin, series, prefix]
    subprocess.run(command, check=True, timeout=300)
    return [dict(np.load(prefix + "_rank%d.npz" % r, allow_pickle=False)) for r in range(ranks)]


subprocess.run([pvbatch, "--dr", job, plugin, series, "write"], check=True, timeout=120)
serial = run(1)[0]
pieces = run(2)
check(serial["source"][0] == "AllTimeSteps", "serial: range source %s" % serial["source"][0])
check(np.array_equal(serial["range"], serial["own"]), "serial: the range %r is the series' min/max %r"
      % (serial["range"], serial["own"]))
# Precondition: the data was split, and a rank alone would see a narrower range.
check(all(p["points"][0] < serial["points"][0] for p in pieces), "each rank holds a piece")
check(any(not np.array_equal(p["own"], serial["own"]) for p in pieces), "a rank's own range differs")
for r, p in enumerate(pieces):
    check(np.array_equal(p["range"], serial["range"]), "rank %d: MIDI_Range %r = serial %r"
          % (r, p["range"], serial["range"]))
    check(p["source"][0] == "AllTimeSteps", "rank %d: range source %s" % (r, p["source"][0]))
check(np.array_equal(pieces[0]["ray_range"], serial["ray_range"]) and serial["ray_range"].size == 2,
      "Ray Sonification on rank 0: %r = serial %r" % (pieces[0]["ray_range"], serial["ray_range"]))
for r, p in enumerate(pieces):
    check(np.array_equal(p["query_range"], serial["query_range"]) and serial["query_range"].size == 2,
          "Note Pattern Query on rank %d: %r = serial %r" % (r, p["query_range"], serial["query_range"]))
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("distributed all-steps range = serial")
