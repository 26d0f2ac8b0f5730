"""Distributed Temporal Sonification: under mpiexec -np 2 pvbatch, with each time step of a
.pvd series split across the ranks, the steps table must equal the serial one (numbers to
1e-9, notes exactly) and the audio within 1e-6, as Ray Sonification's distributed test asks.
Usage: python3 test_temporal_distributed.py PVBATCH MPIEXEC PLUGIN.so WORKDIR PYTHON_TEST_DIR"""
import os
import subprocess
import sys

import numpy as np

pvbatch, mpiexec, plugin, work, python_tests = sys.argv[1:6]
os.makedirs(work, exist_ok=True)
job = os.path.join(os.path.dirname(os.path.abspath(__file__)), "temporal_distributed_job.py")
folder = os.path.join(work, "series")
failures = 0
for method in ("Exact", "FixedStep"):
    serial = os.path.join(work, "serial_" + method)
    parallel = os.path.join(work, "mpi_" + method)
    arguments = [job, plugin, None, folder, python_tests, method]
    subprocess.run([pvbatch, "--dr"] + [serial if a is None else a for a in arguments],
                   check=True, timeout=300)
    subprocess.run([mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", "2", pvbatch,
                    "--mpi", "--dr"] + [parallel if a is None else a for a in arguments],
                   check=True, timeout=300)
    ranks, points = np.load(parallel + "_points.npy")
    if ranks != 2 or points <= 33 * 9 * 9:
        print("FAIL %s: the data was not split across 2 ranks (ranks %d, points %d)"
              % (method, ranks, points))
        failures += 1
    a, b = np.load(serial + "_steps.npy"), np.load(parallel + "_steps.npy")
    sa, sb = np.load(serial + "_audio.npy"), np.load(parallel + "_audio.npy")
    with open(serial + "_notes.txt") as f1, open(parallel + "_notes.txt") as f2:
        na, nb = f1.read(), f2.read()
    if a.shape != b.shape or sa.shape != sb.shape:
        print("FAIL %s: shapes serial %s/%s vs mpi %s/%s" % (method, a.shape, sa.shape, b.shape, sb.shape))
        failures += 1
        continue
    table_error = float(np.max(np.abs(a - b)))
    audio_error = float(np.max(np.abs(sa - sb)))
    alarms = int(a[:, 4].sum())
    print("%s: %d steps, %d alarms, %d samples, max |table difference| %.3g, "
          "max |audio difference| %.3g, notes %s"
          % (method, len(a), alarms, sa.size, table_error, audio_error,
             "equal" if na == nb else "differ"))
    if len(a) != 8 or alarms == 0 or len(na.split()) < 8 * 3:
        print("FAIL %s: too little output to compare" % method)
        failures += 1
    if table_error > 1e-9 or audio_error > 1e-6 or na != nb:
        print("FAIL %s: distributed result differs from the serial one" % method)
        failures += 1
sys.exit(1 if failures else 0)
