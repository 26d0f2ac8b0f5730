"""Client-server test driver: starts a pvserver on a free local port (one rank, or mpiexec -np 2),
waits until it listens, runs cs_client.py against it and compares with a builtin session.

Usage: python3 run_client_server.py PVSERVER PVPYTHON MPIEXEC PLUGIN.so WORKDIR RANKS [clientonly]
With SONICVOLUME_SERVER_PLUGIN set (bash setup.sh server), the server loads that plugin (a
server-only build) and the client PLUGIN.so, as a deployment with two builds does.

Tolerance of the comparison, sample for sample, of the server's audio with the builtin one:
- 1 rank: bit-identical. The server runs the same plugin binary on the same data on the same
  machine as the builtin session; only the process differs, and nothing in the filter depends
  on it. Any difference would be a real bug (a different input, a lost setting, a bad fetch).
- 2 ranks: within 1e-6 of full scale, as the pvbatch distributed test. Each rank marches the ray
  through its own piece and rank 0 gathers the modal areas: an area's boundary computed in a
  piece comes from the same cell values but the clipped ray segment starts elsewhere, so its
  parameter can differ in the last bits, and the synthesis (float samples) carries that into
  sample values a few float ulps apart. 1e-6 is far below the 16-bit quantum (3e-5) and far
  above float rounding of these sums.
The played file (OpenAL's wave-file backend on the client) must hold the fetched buffer bit for
bit in every case: playback is untouched (AL_SOFT_direct_channels) float output.

The pvserver is always killed at exit (its whole process group), pass or fail.
"""
import os
import signal
import subprocess
import sys
import time

import numpy as np

pvserver, pvpython, mpiexec, plugin, work, ranks = sys.argv[1:7]
ranks = int(ranks)
negative = len(sys.argv) > 7 and sys.argv[7] == "clientonly"
here = os.path.dirname(os.path.abspath(__file__))
client = os.path.join(here, "cs_client.py")
sys.path.insert(0, os.path.join(here, "..", "Python"))
from float_wav import read_float_wav  # noqa: E402
from pvserver_port import free_port, listening  # noqa: E402
os.makedirs(work, exist_ok=True)

TOLERANCE = 0.0 if ranks == 1 else 1e-6


def start_server(log):
    """(process, port) of a pvserver listening on a free port; retried on a lost port race."""
    for attempt in range(3):
        port = free_port()
        command = [pvserver, "--dr", "--server-port=%d" % port]
        if ranks > 1:
            command = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
                       command[0], "--mpi"] + command[1:]
        server = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                                  start_new_session=True)
        deadline = time.time() + 120
        while time.time() < deadline and server.poll() is None:
            if listening(port):
                return server, port
            time.sleep(0.1)
        stop_server(server)
        print("pvserver did not listen on port %d (attempt %d)" % (port, attempt + 1))
    raise RuntimeError("no pvserver could be started")


def stop_server(server):
    """Kills the server's process group (mpiexec and its ranks with it) and reaps it."""
    if server.poll() is None:
        try:
            os.killpg(server.pid, signal.SIGTERM)
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
            server.wait()
        except ProcessLookupError:
            pass


server_plugin = os.environ.get("SONICVOLUME_SERVER_PLUGIN", "")


def run_client(mode, port, env=None):
    extra = [server_plugin] if server_plugin and mode == "remote" else []
    return subprocess.run([pvpython, "--dr", client, plugin, work, mode, str(port)] + extra,
                          timeout=300, env=env).returncode


failures = []
played = os.path.join(work, "played.wav")
conf = os.path.join(work, "alsoft-wave.conf")
with open(conf, "w") as f:
    f.write("[general]\ndrivers=wave\nchannels=stereo\nsample-type=float32\nfrequency=48000\n"
            "hrtf=false\n[wave]\nfile=%s\n" % played)
client_env = dict(os.environ, ALSOFT_CONF=conf)

if not negative:
    if run_client("builtin", 0) != 0:
        failures.append("the builtin session failed")

with open(os.path.join(work, "pvserver.log"), "w") as log:
    server, port = start_server(log)
    try:
        print("pvserver (%d rank(s)) listening on port %d" % (ranks, port))
        if os.path.exists(played):
            os.remove(played)
        code = run_client("clientonly" if negative else "remote", port, client_env)
        if code != 0:
            failures.append("the client failed (exit %d)" % code)
    finally:
        stop_server(server)

if not negative and not failures:
    reference = np.load(os.path.join(work, "builtin.npy"))
    remote = np.load(os.path.join(work, "remote.npy"))
    served_ranks = int(np.load(os.path.join(work, "ranks.npy"))[0])
    if served_ranks != ranks:
        failures.append("the server had %d rank(s), not %d" % (served_ranks, ranks))
    if reference.shape != remote.shape:
        failures.append("shapes: builtin %s, server %s" % (reference.shape, remote.shape))
    else:
        error = float(np.max(np.abs(reference.astype(np.float64) - remote)))
        same = int(np.count_nonzero(reference == remote))
        print("server audio against builtin: %d of %d samples identical, max |difference| %.3g "
              "(tolerance %g)" % (same, reference.size, error, TOLERANCE))
        if error > TOLERANCE:
            failures.append("the server's audio differs from the builtin one by %.3g" % error)
    channels, rate, samples = read_float_wav(played)
    nonzero = np.flatnonzero(samples)
    start = nonzero[0] - nonzero[0] % 2 if len(nonzero) else 0
    heard = samples[start:start + remote.size]
    if channels != 2 or rate != 48000 or len(heard) != remote.size:
        failures.append("played file: %d channels, %d Hz, %d of %d samples"
                        % (channels, rate, len(heard), remote.size))
    elif not (np.array_equal(heard[0::2], remote[0]) and np.array_equal(heard[1::2], remote[1])):
        failures.append("the client played something else than the fetched audio")
    else:
        print("client played the fetched audio bit for bit (from frame %d)" % (start // 2))

for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
