"""Plays a recorded GUI script in the real client connected to a pvserver on this machine (the
live-sound tests against a server): starts `pvserver` on a free local port under its own Xvfb
(remote rendering needs an X server, and without one the client waits on a warning dialog),
both sides loading the plugin, waits until it listens, runs the client with the script, and
exits with the client's status. The server is killed at exit (its whole process group).
Usage: python3 run_gui_against_pvserver.py RUN_WITH_XVFB XVFB PVSERVER PARAVIEW PLUGIN_DIR
       SCRIPT.xml DATA_DIR TEST_DIR"""
import os
import signal
import subprocess
import sys
import time
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "ClientServer"))
from pvserver_port import free_port, listening  # noqa: E402

with_xvfb, xvfb, pvserver, paraview, plugins, script, data, tests = sys.argv[1:9]


plugin_args = ["--plugin-search-paths=" + plugins, "--plugins=SonicVolume"]
server, port = None, None
for attempt in range(3):
    port = free_port()
    server = subprocess.Popen([with_xvfb, xvfb, pvserver, "--dr", "--server-port=%d" % port] + plugin_args,
                              stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, start_new_session=True)
    deadline = time.time() + 120
    while time.time() < deadline and server.poll() is None and not listening(port):
        time.sleep(0.1)
    if listening(port):
        break
    os.killpg(server.pid, signal.SIGKILL)
    server = None
if server is None:
    print("no pvserver listening")
    sys.exit(1)
try:
    code = subprocess.call([with_xvfb, xvfb, paraview, "--dr", "--enable-bt"] + plugin_args +
                           ["--server-url=cs://localhost:%d" % port, "--test-script=" + script,
                            "--data-directory=" + data, "--test-directory=" + tests, "--exit"])
finally:
    os.killpg(server.pid, signal.SIGTERM)
    try:
        server.wait(timeout=10)
    except subprocess.TimeoutExpired:
        os.killpg(server.pid, signal.SIGKILL)
sys.exit(code)
