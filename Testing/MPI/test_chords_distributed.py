"""Sound Matrix Chords distributed = serial: the job (chords_distributed_job.py) under serial
pvbatch and under mpiexec -np 2 pvbatch --mpi. Ray Sonification holds the sound matrix whole
on rank 0 and leaves it empty on rank 1; the chords filter must then leave rank 1's outputs
empty without an error (an empty matrix elsewhere is an error), so the fetched audio, chords
and modes equal the serial ones bit for bit (the same arithmetic on the same matrix: no
tolerance), and no rank reports an error.
Usage: python3 test_chords_distributed.py PVBATCH MPIEXEC PLUGIN.so WORKDIR"""
import os
import subprocess
import sys

import numpy as np

pvbatch, mpiexec, plugin, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
job = os.path.join(os.path.dirname(os.path.abspath(__file__)), "chords_distributed_job.py")
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def run(ranks):
    prefix = os.path.join(work, "chords_np%d" % ranks)
    if os.path.exists(prefix + ".npz"):
        os.remove(prefix + ".npz")
    command = [pvbatch, "--dr", job, plugin, prefix]
    if ranks > 1:
        command = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), pvbatch,
                   "--mpi", "--dr", job, plugin, prefix]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=400)
    output = done.stdout.decode(errors="replace")
    check(done.returncode == 0, "%d rank(s): pvbatch exit code %d" % (ranks, done.returncode))
    check("ERR|" not in output and "Error" not in output,
          "%d rank(s): no error reported%s" % (ranks, "" if "ERR|" not in output else ":\n" + output[-2000:]))
    return dict(np.load(prefix + ".npz", allow_pickle=False))


serial, distributed = run(1), run(2)
for name in ("mono", "keys", "modes"):
    a, b = serial[name], distributed[name]
    check(a.shape == b.shape and np.array_equal(a, b),
          "%s: distributed %s equals serial %s" % (name, b.shape, a.shape))
check(serial["keys"].size == 256 and serial["mono"].size == 240000,
      "serial: %d chords, %d samples" % (serial["keys"].size, serial["mono"].size))
if failures:
    sys.exit(1)
