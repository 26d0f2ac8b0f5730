"""Scrubbing against a pvserver (issue 26): starts a pvserver on a free local port, runs
Testing/Python/test_scrub.py as its client (the previews marched on the server, fetched and
streamed on the client through OpenAL's loopback device) and passes its verdict on: the
streamed audio equals the offline renders of the same rays, made on the server too, outside
the crossfades (bit for bit: the same plugin on the same machine), no crossfade over its jump
bound, no preview dropped.

The pvserver is always killed at exit (its whole process group), pass or fail.
Usage: python3 run_scrub_server.py PVSERVER PVPYTHON PLUGIN.so WORKDIR"""
import os
import signal
import subprocess
import sys
import time
from pvserver_port import free_port, listening  # noqa: E402

pvserver, pvpython, plugin, work = sys.argv[1:5]
here = os.path.dirname(os.path.abspath(__file__))
client = os.path.join(here, "..", "Python", "test_scrub.py")
os.makedirs(work, exist_ok=True)


log = open(os.path.join(work, "pvserver.log"), "w")
server, port = None, None
for attempt in range(3):
    port = free_port()
    server = subprocess.Popen([pvserver, "--dr", "--server-port=%d" % port], stdout=log,
                              stderr=subprocess.STDOUT, start_new_session=True)
    deadline = time.time() + 120
    while time.time() < deadline and server.poll() is None and not listening(port):
        time.sleep(0.1)
    if listening(port):
        break
    server.kill()
    server = None
if server is None:
    print("FAIL: no pvserver listening")
    sys.exit(1)
try:
    env = dict(os.environ, ALSOFT_CONF="/dev/null")
    result = subprocess.run([pvpython, "--dr", client, plugin, "--server", "localhost:%d" % port],
                            env=env, timeout=300)
    code = result.returncode
finally:
    os.killpg(server.pid, signal.SIGKILL)
    server.wait()
sys.exit(code)
