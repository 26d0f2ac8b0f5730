"""State files keep what the Sonification dock sets: everything lives in proxy properties (the
ray's end points, scan duration, parallel rays, Muted, Solo, and the mapping). This builds the
pipeline the dock builds, saves a .pvsm, resets the session, loads it, and compares.
Usage: pvpython --dr test_dock_state.py PLUGIN.so WORKDIR"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403

LoadPlugin(sys.argv[1], remote=False, ns=globals())
work = sys.argv[2]
os.makedirs(work, exist_ok=True)
state = os.path.join(work, "dock_state.pvsm")

wavelet = Wavelet()
wavelet.UpdatePipeline()
ray = RaySonification(registrationName="Ray 1", Input=wavelet)
settings = {
    "Point1": [0.0, 0.0, -10.0], "Point2": [0.0, 0.0, 10.0], "TotalDuration": 1.25,
    "NumberOfRays": 3, "SweepVector": [4.0, 0.0, 0.0], "MatrixColumns": 64,
    "Muted": 1, "Solo": 1, "Scale": "Minor Pentatonic", "Octaves": 3,
}
for name, value in settings.items():
    setattr(ray, name, value)
ray.UpdatePipeline()
SaveState(state)
ResetSession()
if FindSource("Ray 1") is not None:
    print("FAIL: the session was not reset")
    sys.exit(1)
LoadState(state)
restored = FindSource("Ray 1")
if restored is None:
    print("FAIL: the state file did not restore the ray")
    sys.exit(1)
failures = 0
for name, value in settings.items():
    got = getattr(restored, name)
    got = list(got) if hasattr(got, "__len__") and not isinstance(got, str) else got
    if isinstance(value, str) and isinstance(got, list) and len(got) == 1:
        got = got[0]
    got = str(got) if isinstance(value, str) else got
    if got != value:
        print("FAIL: %s restored as %r, saved %r" % (name, got, value))
        failures += 1
sys.exit(1 if failures else 0)
