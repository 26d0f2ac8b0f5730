"""Distributed Ray Sonification: under mpiexec -np 2 pvbatch, with the Wavelet split across the
ranks, the audio must equal the serial result within 1e-6 (and the modes must agree to 1e-9:
exact crossings straddling pieces equal the serial ones), on image point data, at a fixed step,
and through the cells of unstructured pieces (tetrahedra, their cell data, image cell data).
Usage: python3 test_ray_distributed.py PVBATCH MPIEXEC PLUGIN.so WORKDIR"""
import os
import subprocess
import sys

import numpy as np

pvbatch, mpiexec, plugin, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
job = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ray_distributed_job.py")
failures = 0
for method in ("Exact", "FixedStep", "Tetrahedra", "TetraCells", "ImageCells"):
    serial = os.path.join(work, "serial_" + method)
    parallel = os.path.join(work, "mpi_" + method)
    subprocess.run([pvbatch, "--dr", job, plugin, serial, method], check=True, timeout=300)
    subprocess.run([mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", "2", pvbatch,
                    "--mpi", "--dr", job, plugin, parallel, method], check=True, timeout=300)
    ranks, points = np.load(parallel + "_points.npy")
    if ranks != 2 or points <= 41 ** 3:
        print("FAIL %s: the data was not split across 2 ranks (ranks %d, points %d)"
              % (method, ranks, points))
        failures += 1
    a, b = np.load(serial + "_audio.npy"), np.load(parallel + "_audio.npy")
    ma, mb = np.load(serial + "_modes.npy"), np.load(parallel + "_modes.npy")
    if a.shape != b.shape or ma.shape != mb.shape:
        print("FAIL %s: shapes serial %s/%s vs mpi %s/%s" % (method, a.shape, ma.shape, b.shape, mb.shape))
        failures += 1
        continue
    audio_error = float(np.max(np.abs(a - b))) if a.size else 0.0
    mode_error = float(np.max(np.abs(ma - mb))) if ma.size else 0.0
    print("%s: %d samples, %d modes, max |audio difference| %.3g, max mode difference %.3g"
          % (method, a.size, len(ma), audio_error, mode_error))
    if a.size == 0 or len(ma) < 5:
        print("FAIL %s: too little output to compare" % method)
        failures += 1
    if audio_error > 1e-6 or mode_error > 1e-9:
        print("FAIL %s: distributed result differs from the serial one" % method)
        failures += 1
sys.exit(1 if failures else 0)
