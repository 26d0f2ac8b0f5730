"""The temporal demo's series with a known truth (issue 14): a 2D triangular Abrikosov lattice
(Vortex Lattice source, lowest Landau level, b = 0.5, 4 x 4 unit cells, 16 points per cell side:
65 x 65 points, psi2 only, float, zlib) written as Data/vortex_series/vortex_NN.vti, time
t = NN, and Data/vortex_series.pvd listing them.

The construction. One vortex V (the one at VORTEX, chosen with DisplaceNearPoint) moves towards
the scan ray by APPROACH = 0.01 xi per step (displacement (0, 0.01 k) at step k); the ray is the
horizontal line y = VORTEX_y + RAY_OFFSET (0.8 xi above V at step 0) across the whole grid. The
dip of psi2 where the ray passes V deepens step by step, and at some step the profile there
crosses a degree threshold: that step is the first whose change passes the alarm threshold (any new
note is at least a semitone, 100 cents, over the default 50; a new or lost note also counts
for AlarmChangedModes = 1).

The truth, by a closed form independent of the filters: along a grid row direction the
bilinear field is linear in x between grid columns, so the exact march's modal areas are the
degrees the piecewise-linear profile passes through, in order (runs merged). With the mapping
of the demo (C major, two octaves: 14 degrees, degree floor((f - lo) / ((hi - lo) / 14)), the
top value on the top degree) over the range over all time steps [lo, hi] of the files, the
note sequence of each step is computed here from the written values, and TRUTH_STEP is the
first step whose sequence differs from the previous step's: step 6 (45 notes at steps 0-5,
47 from step 6 on). write_series() asserts it.
Run once (the files are shipped):
    pvpython --dr Data/make_vortex_series.py --plugin PATH [--out DIR]
"""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403

HERE = os.path.dirname(os.path.abspath(__file__))
import numpy as np  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402

STEPS = 10
TRUTH_STEP = 6  # the first step whose notes change on the ray (the closed form above)
VORTEX = (4.948362, 6.666190)  # the moving vortex (its row also holds the vortex at x = 11.54)
RAY_OFFSET = 0.8
APPROACH = 0.01
GRID_WIDTH = 13.195633  # 4 unit cells of d = 3.2989 (b = 0.5)
DEGREES = 14  # C major over two octaves


def ray_points():
    """Point1 and Point2 of the scan ray: the whole width of the grid at y = VORTEX_y + 0.6."""
    y = VORTEX[1] + RAY_OFFSET
    return [0.0, y, 0.0], [GRID_WIDTH, y, 0.0]


def displacement(step):
    return [0.0, APPROACH * step]


def ray_profile(image):
    """psi2 at the grid columns along the ray (bilinear between the two rows around it): the
    vertices of the piecewise-linear profile the exact march follows."""
    nx, ny, _ = image.GetDimensions()
    origin, spacing = image.GetOrigin(), image.GetSpacing()
    values = np.asarray(dsa.WrapDataObject(image).PointData["psi2"], dtype=np.float64).reshape(ny, nx)
    y = (ray_points()[0][1] - origin[1]) / spacing[1]
    j = int(np.floor(y))
    w = y - j
    return (1.0 - w) * values[j] + w * values[j + 1]


def note_sequence(profile, lo, hi):
    """The degrees the piecewise-linear profile passes through, in order, runs merged."""
    degree = lambda f: min(DEGREES - 1, int(np.floor((f - lo) / ((hi - lo) / DEGREES))))  # noqa: E731
    sequence = [degree(profile[0])]
    for a, b in zip(profile[:-1], profile[1:]):
        da, db = degree(a), degree(b)
        for d in (range(da + 1, db + 1) if db > da else range(da - 1, db - 1, -1)):
            sequence.append(d)
    return [d for i, d in enumerate(sequence) if i == 0 or d != sequence[i - 1]]


def first_change(profiles, lo, hi):
    """The first step whose note sequence differs from the previous step's (None if none)."""
    sequences = [note_sequence(p, lo, hi) for p in profiles]
    for k in range(1, len(sequences)):
        if sequences[k] != sequences[k - 1]:
            return k, sequences
    return None, sequences


def write_series(out_dir):
    series = os.path.join(out_dir, "vortex_series")
    os.makedirs(series, exist_ok=True)
    entries, profiles, lo, hi = [], [], np.inf, -np.inf
    for step in range(STEPS):
        source = VortexLattice(MagneticField=0.5, UnitCells=[4, 4], PointsPerCell=[16, 16],
                               NumberOfLayers=1, DisplaceNearPoint=1,
                               DisplacedVortexPoint=list(VORTEX), Displacement=displacement(step),
                               DoublePrecision=0)
        source.UpdatePipeline()
        image = source.GetClientSideObject().GetOutputDataObject(0)
        psi2 = image.GetPointData().GetArray("psi2").GetRange()
        lo, hi = min(lo, psi2[0]), max(hi, psi2[1])
        profiles.append(ray_profile(image))
        name = "vortex_%02d.vti" % step
        SaveData(os.path.join(series, name), proxy=OutputPort(source, 0), ChooseArraysToWrite=1,
                 PointDataArrays=["psi2"], CompressorType="ZLib", CompressionLevel="9")
        Delete(source)
        entries.append('    <DataSet timestep="%d" part="0" file="vortex_series/%s"/>' % (step, name))
    with open(os.path.join(out_dir, "vortex_series.pvd"), "w") as pvd:
        pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        pvd.write("\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")
    truth, sequences = first_change(profiles, lo, hi)
    for k, sequence in enumerate(sequences):
        print("step %d: %d notes, lowest degree %d" % (k, len(sequence), min(sequence)))
    assert truth == TRUTH_STEP, "the closed form puts the first change at step %r, not %r" % (truth, TRUTH_STEP)
    return truth


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True, help="SonicVolume.so")
    parser.add_argument("--out", default=HERE, help="folder for vortex_series.pvd (default Data/)")
    args = parser.parse_args()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    truth = write_series(args.out)
    print("wrote %d steps; the first alarm belongs at step %d" % (STEPS, truth))
