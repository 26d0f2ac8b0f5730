"""pvpython test of the exact march as a ParaView user meets it, through the proxies: Ray
Sonification with its default settings on unstructured, curvilinear and composite inputs made
by ParaView's own filters and sources, the relative default step, and state files saved before
and after the StepSize default changed.
Ground truth: f = x + 10 (a Calculator on the Wavelet's points; linear and trilinear
interpolation reproduce it exactly), C major over two octaves on the custom range [0, 20], a
ray along x: the 13 inner boundaries are at x = -10 + 20 k / 14, a closed form.
Usage: pvpython --dr test_exact_march.py PLUGIN.so OUTDIR"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

LoadPlugin(sys.argv[1], remote=False, ns=globals())
outdir = sys.argv[2]
os.makedirs(outdir, exist_ok=True)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


wavelet = Wavelet(WholeExtent=[-10, 10, -3, 3, -3, 3])
ramp = Calculator(Input=wavelet, ResultArrayName="ramp", Function="coordsX + 10")
P1, P2 = [-12.0, 0.1, 0.2], [12.0, 0.1, 0.2]
EXPECTED = np.array([2.0 + 20.0 * k / 14.0 for k in range(1, 14)])  # distances from P1


def sonify(source, association="POINTS", **extra):
    ray = RaySonification(Input=source)
    ray.Scalars = [association, "ramp"]
    ray.Point1, ray.Point2 = P1, P2
    ray.UseCustomRange = 1
    ray.CustomRange = [0.0, 20.0]
    ray.TotalDuration = 0.5
    for name, value in extra.items():
        setattr(ray, name, value)
    modes = dsa.WrapDataObject(servermanager.Fetch(ray, idx=2))
    return ray, np.asarray(modes.RowData["Distance"], dtype=np.float64)


def boundary_error(starts):
    if len(starts) != 14:
        return float("inf")
    return float(np.max(np.abs(starts[1:] - EXPECTED)))


# Every grid a user may load, made by ParaView: the image, tetrahedra (Tetrahedralize), an
# unstructured grid of hexahedra (Clean to Grid), a curvilinear grid (Transform: a
# vtkStructuredGrid, here rotated by a few degrees about x, which keeps x), a multiblock
# (Group Datasets of the image and the tetrahedra).
tets = Tetrahedralize(Input=ramp)
hexes = CleantoGrid(Input=ramp)
curvilinear = Transform(Input=ramp)
curvilinear.Transform.Rotate = [7.0, 0.0, 0.0]
group = GroupDatasets(Input=[ramp, tets])
for name, source in (("image", ramp), ("tetrahedra", tets), ("hexahedra", hexes),
                     ("curvilinear", curvilinear), ("multiblock", group)):
    ray, starts = sonify(source)
    error = boundary_error(starts) / 24.0
    print("%s (%s): %d modes, max boundary error %.3g of the ray"
          % (name, source.GetDataInformation().GetDataSetTypeAsString(), len(starts), error))
    check(error < 1e-9, "%s: boundaries off by %.3g of the ray (or notes lost)" % (name, error))
    # Negative control: the old default (Fixed Step at 0.1 world units) on the same data.
    _, old = sonify(source, MarchMethod="Fixed Step", StepSize=0.1)
    check(boundary_error(old) / 24.0 > 1e-9, "%s: the old fixed step passed the exact check" % name)

# Cell data (of the image): the boundaries are faces x = -10 + i (cells of width 1). On
# tetrahedra the faces are diagonal too: Filters.ExactMarch checks those with VTK's weights.
cells = PointDatatoCellData(Input=ramp)
_, starts = sonify(cells, "CELLS")
faces = starts[1:] - 2.0
check(len(starts) > 5 and np.max(np.abs(faces - np.round(faces))) < 1e-9,
      "cell data: boundaries %s are not on the faces" % (faces,))

# AMR (ParaView's AMR Gaussian Pulse source, cell data on two levels) through the proxy: it
# sounds (Filters.ExactMarchBlocks checks which level sounds where).
amr = AMRGaussianPulseSource()
amr_ray = RaySonification(Input=amr)
amr_ray.Scalars = ["CELLS", "Gaussian-Pulse"]
amr_ray.Point1, amr_ray.Point2 = [-2.0, 0.1, 0.1], [2.0, 0.1, 0.1]
amr_modes = servermanager.Fetch(amr_ray, idx=2)
check(amr_modes.GetNumberOfRows() >= 3, "AMR: %d modes" % amr_modes.GetNumberOfRows())

# The relative default step: Fixed Step with StepSize left at 0 is a quarter of a cell (cells
# of width 1 along x here).
ray, _ = sonify(tets, MarchMethod="Fixed Step")
fields = servermanager.Fetch(ray, idx=0).GetFieldData()
check(fields.GetArray("MarchStepInCells") is not None and
      abs(fields.GetArray("MarchStepInCells").GetValue(0) - 0.25) < 1e-12,
      "the default fixed step is not a quarter of a cell")

# State files. A new state stores StepSize 0; an old one (made before the default changed)
# stores 0.1: loading it, the Fixed Step march keeps 0.1, and Exact does not use it.
ResetSession()
LoadPlugin(sys.argv[1], remote=False, ns=globals())
wavelet = Wavelet(WholeExtent=[-10, 10, -3, 3, -3, 3])
ramp = Calculator(Input=wavelet, ResultArrayName="ramp", Function="coordsX + 10")
ray = RaySonification(Input=Tetrahedralize(Input=ramp), Scalars=["POINTS", "ramp"])
ray.MarchMethod = "Fixed Step"
state = os.path.join(outdir, "new.pvsm")
SaveState(state)
text = open(state).read()
check('name="StepSize"' in text, "the state file has no StepSize")
old_state = os.path.join(outdir, "old.pvsm")
marker = text.index('name="StepSize"')
element = text.index('value="0"', marker)
open(old_state, "w").write(text[:element] + 'value="0.1"' + text[element + len('value="0"'):])
ResetSession()
LoadPlugin(sys.argv[1], remote=False, ns=globals())
LoadState(old_state)
loaded = FindSource("RaySonification1")
check(loaded is not None and abs(loaded.StepSize - 0.1) < 1e-15, "the old state's StepSize is lost")
if loaded is not None:
    loaded.Point1, loaded.Point2 = P1, P2
    step = servermanager.Fetch(loaded, idx=0).GetFieldData().GetArray("MarchStep")
    check(step is not None and abs(step.GetValue(0) - 0.1) < 1e-15,
          "the old state's Fixed Step march does not keep its 0.1 step")

print("failures: %d" % len(failures))
sys.exit(1 if failures else 0)
