"""Checks a server-only build (-DSONICVOLUME_BUILD_GUI=OFF): the plugin and its libraries link
no Qt, no ParaView GUI (pq) library, no OpenAL and no RtMidi (ldd), there is no player module,
and pvbatch can load the plugin and sonify a ray with it (the server's job), while the
embedded package knows the build has no player and refuses to create one.

Usage: python3 check_server_only.py BUILD_DIR PVBATCH     (run by `bash setup.sh server`)
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

build, pvbatch = sys.argv[1:3]
# <build>/SonicVolume links to lib/paraview-X.Y/plugins/SonicVolume (CMakeLists.txt).
folder = os.path.realpath(os.path.join(build, "SonicVolume"))
plugin = os.path.join(folder, "SonicVolume.so")
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


libraries = sorted(glob.glob(os.path.join(folder, "*.so")))
check(plugin in libraries, "the plugin %s exists" % plugin)
check(not os.path.exists(os.path.join(folder, "libSonicVolumePlayer.so")),
      "no player module (SonicVolume::Player) in a server-only build")
FORBIDDEN = re.compile(r"libQt|libpq[A-Z]|libopenal|librtmidi", re.I)
for library in libraries:
    linked = subprocess.run(["ldd", library], stdout=subprocess.PIPE, text=True,
                            check=True).stdout
    bad = sorted(set(m.group(0) for m in FORBIDDEN.finditer(linked)))
    count = len(linked.strip().splitlines())
    check(not bad, "%s links %d libraries, none of Qt/pq/OpenAL/RtMidi %s"
          % (os.path.basename(library), count, bad if bad else ""))

script = r'''
import sys
from paraview import servermanager
from paraview.simple import *
from vtkmodules.numpy_interface import dataset_adapter as dsa
import numpy as np
LoadPlugin(sys.argv[1], remote=False, ns=globals())
import sonicvolume
ray = RaySonification(Input=Wavelet(), Scalars=["POINTS", "RTData"],
                      Point1=[-10, 0, 0], Point2=[10, 0, 0], TotalDuration=0.2)
mono = np.asarray(dsa.WrapDataObject(servermanager.Fetch(ray, 0, idx=0)).RowData["Mono"])
try:
    sonicvolume.player()
    refused = "no"
except RuntimeError as error:
    refused = "yes" if "no player" in str(error) else "other"
print("samples", len(mono), "peak %.3f" % float(np.max(np.abs(mono))),
      "playback", sonicvolume.HAS_PLAYBACK, "refused", refused, "version", sonicvolume.__version__)
'''
with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
    f.write(script)
try:
    run = subprocess.run([pvbatch, "--dr", f.name, plugin], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, timeout=300)
finally:
    os.remove(f.name)
print(run.stdout[-2000:])
match = re.search(r"samples (\d+) peak ([0-9.]+) playback (\w+) refused (\w+)", run.stdout)
check(run.returncode == 0 and match is not None, "pvbatch ran a ray with the server-only plugin")
if match:
    # 0.2 s at the default 48 kHz; the Wavelet's ray is far from silent.
    check(int(match.group(1)) == 9600 and float(match.group(2)) > 0.01,
          "the ray's audio: %s samples, peak %s" % (match.group(1), match.group(2)))
    # The AudioPlayer's definition ships in every build (ParaView keeps definitions on the
    # server); its class does not, and the package says so instead of creating it.
    check(match.group(3) == "False" and match.group(4) == "yes",
          "the package knows there is no player and sonicvolume.player() refuses clearly")
print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
