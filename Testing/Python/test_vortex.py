"""pvpython test of the superconductor case study: the Vortex Lattice source, Vortex Detection
and Symmetry Probe proxies through paraview.simple, their outputs through servermanager.Fetch,
and the probe's pair saved as a WAV file (read back with soxi).
Usage: pvpython --dr test_vortex.py PLUGIN.so OUTDIR
       pvpython --dr test_vortex.py PLUGIN.so OUTDIR DATA_DIR   (under X: only loads the demo
       state DATA_DIR/vortex_demo.pvsm with the plugin and checks its pipeline)"""
import os
import subprocess
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

LoadPlugin(sys.argv[1], remote=False, ns=globals())
outdir = sys.argv[2]
data_dir = sys.argv[3] if len(sys.argv) > 3 else None
os.makedirs(outdir, exist_ok=True)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)



def check_state(data_dir):
    """The demo state loads (its data path is relative to the repository's Data folder)."""
    state = os.path.join(data_dir, "vortex_demo.pvsm")
    check(os.path.exists(state), "Data/vortex_demo.pvsm exists")
    if not os.path.exists(state):
        return
    LoadState(state, data_directory=data_dir)
    names = [name for name, _ in GetSources().keys()]
    for needed in ("VortexField", "Slice", "Notes", "Detection", "SoundMatrix", "SymmetricPair", "DisplacedPair"):
        check(needed in names, "the demo state has %s (has %s)" % (needed, names))
    readings = {}
    for name in ("SymmetricPair", "DisplacedPair"):
        pair = FindSource(name)
        if pair is not None:
            pair.UpdatePipeline()
            pair.UpdatePropertyInformation()
            readings[name] = pair.GetPropertyValue("MaximumCents")
    print("demo state readings:", readings)
    if len(readings) == 2:
        check(readings["SymmetricPair"] < 10.0, "the demo's symmetric pair reads under 10 cents")
        check(readings["DisplacedPair"] > 5.0 * readings["SymmetricPair"], "the displaced pair reads more")


if data_dir:
    check_state(data_dir)
    if failures:
        print("%d failure(s)" % len(failures))
        sys.exit(1)
    print("vortex demo state test passed")
    sys.exit(0)

# --- the source: whole unit cells, so the periodic average gives the Abrikosov ratio ---------
for lattice, beta, peak in (("Triangular", 1.159595, 1.4610), ("Square", 1.180341, 1.6693)):
    src = VortexLattice(LatticeType=lattice, MagneticField=0.5, UnitCells=[3, 3], PointsPerCell=[48, 48])
    image = dsa.WrapDataObject(servermanager.Fetch(src))
    nx, ny, nz = image.GetDimensions()
    check((nx, ny, nz) == (145, 145, 1), "%s dimensions %s" % (lattice, (nx, ny, nz)))
    psi2 = np.asarray(image.PointData["psi2"]).reshape(ny, nx)[:-1, :-1]  # whole periods
    m2, m4 = psi2.mean(), (psi2 ** 2).mean()
    check(abs(m4 / m2 ** 2 - beta) < 1e-4, "%s beta_A %.6f" % (lattice, m4 / m2 ** 2))
    check(abs(psi2.max() / m2 - peak) < 1e-4, "%s peak ratio %.5f" % (lattice, psi2.max() / m2))
    truth = servermanager.Fetch(src, idx=1)
    check(truth.GetNumberOfPoints() == 9, "%s: 9 vortices in 3 x 3 cells" % lattice)

# --- detection against the truth --------------------------------------------------------------
src = VortexLattice(MagneticField=0.5, UnitCells=[8, 8], PointsPerCell=[24, 24], LatticeOffset=[0.1, 0.2],
                    NumberOfLayers=4)
src.UpdatePipeline()  # so that the array domains see the arrays (as after Apply in the GUI)
det = VortexDetection(Input=src)
check(det.OrderParameter[1] == "psi", "Order Parameter defaults to psi (got %s)" % det.OrderParameter)
found = dsa.WrapDataObject(servermanager.Fetch(det, idx=0))
truth = dsa.WrapDataObject(servermanager.Fetch(src, idx=1))
p, q = np.asarray(found.Points)[:, :2], np.asarray(truth.Points)[:, :2]
check(len(p) == len(q) == 64, "64 vortices detected (got %d of %d)" % (len(p), len(q)))
errors = np.min(np.linalg.norm(q[:, None, :] - p[None, :, :], axis=2), axis=1)
check(errors.max() < 0.05, "positions within 0.05 xi (worst %.3g)" % errors.max())
check(np.all(np.asarray(found.PointData["Winding"]) == 1), "every winding is +1")
check(abs(found.FieldData["SymmetryAngle"][0] - 60.0) < 1e-9, "triangular symmetry angle 60")
roi = dsa.WrapDataObject(servermanager.Fetch(det, idx=1))
check(roi.GetDimensions()[2] == 1 and roi.PointData["ROI"] is not None, "ROI layer with the mask")
rays = dsa.WrapDataObject(servermanager.Fetch(det, idx=2))
check(rays.GetNumberOfCells() == 2 * 64 or rays.GetNumberOfCells() > 20, "suggested ray pairs: %d rays" % rays.GetNumberOfCells())

# --- the probe: a suggested pair on the undistorted lattice, then with a displaced vortex --------
probe = SymmetryProbe(Input=src, Pairs=OutputPort(det, 2), RayMode="From Pairs", PairIndex=0, TotalDuration=1.5,
                      SampleRate=44100)
probe.Scalars = ["POINTS", "psi2"]
probe.UpdatePipeline()
probe.UpdatePropertyInformation()
symmetric = probe.GetPropertyValue("MaximumCents")
summary = probe.GetPropertyValue("Summary")
check(summary.startswith("symmetric within"), "summary text: %r" % summary)
# The bound of the filter test at 24 points per cell is about 40 cents; the reading is a few.
check(symmetric < 10.0, "undistorted pair reads %.3f cents" % symmetric)
audio = servermanager.Fetch(probe, idx=0)
left = dsa.WrapDataObject(audio).RowData["Left"]
check(left is not None and len(left) == round(1.5 * 44100), "stereo audio of 1.5 s")

src.Displacement = [0.3, 0.1]
probe.UpdatePipeline()
probe.UpdatePropertyInformation()
displaced = probe.GetPropertyValue("MaximumCents")
print("undistorted %.3f cents, displaced %.3f cents: %s" % (symmetric, displaced, probe.GetPropertyValue("Summary")))
# Pair 0 is centred on the vortex nearest the centre, the one displaced by 0.32 xi.
check(displaced > 10.0 * max(symmetric, 1.0), "a displaced vortex reads more: %.3f vs %.3f" % (displaced, symmetric))

# The pair as a stereo WAV through File > Save Data's writer, read back by soxi.
wav = os.path.join(outdir, "vortex_pair.wav")
SaveData(wav, proxy=OutputPort(probe, 0))
channels = subprocess.run(["soxi", "-c", wav], capture_output=True, text=True, check=True).stdout.strip()
rate = subprocess.run(["soxi", "-r", wav], capture_output=True, text=True, check=True).stdout.strip()
check(channels == "2" and rate == "44100", "WAV has 2 channels at 44100 Hz (got %s, %s)" % (channels, rate))
probe.PlayMode = "Mixed"
SaveData(os.path.join(outdir, "vortex_mix.wav"), proxy=OutputPort(probe, 0))
channels = subprocess.run(["soxi", "-c", os.path.join(outdir, "vortex_mix.wav")], capture_output=True, text=True,
                          check=True).stdout.strip()
check(channels == "1", "mixed WAV has 1 channel (got %s)" % channels)

# Continuous pitch is exposed on MIDI Field and Ray Sonification (default off).
midi = MIDIField(Input=src, Scalars=["POINTS", "psi2"])
check(midi.ContinuousPitch == 0, "MIDI Field's Continuous Pitch defaults to off")
midi.ContinuousPitch = 1
midi.ComputeFrequency = 1  # MIDI Field's Frequency array is opt-in
hz = np.asarray(dsa.WrapDataObject(servermanager.Fetch(midi)).PointData["Frequency"])
check(len(np.unique(np.round(hz, 6))) > 100, "continuous frequencies take many values")

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("vortex pvpython test passed")
