"""Run-length (gradient) queries distributed = serial, with runs cut by the piece border.

Usage: python3 run_length_distributed.py PVBATCH MPIEXEC PLUGIN.so WORKDIR
(itself re-run as the pvbatch job: pvbatch --dr run_length_distributed.py job PLUGIN OUT_PREFIX)

The field: a 9 x 9 x 41 Wavelet grid (ParaView splits the longest axis, z, at z = 0 over two
ranks, both pieces holding the layer z = 0), keys made by a Python Calculator and scanned along
Z. Rays with x >= 0 hold a slow ramp C4 D4 E4, 8 samples per note (z = -12 .. 11); rays with
x < 0 a fast one, 2 samples per note (z = -3 .. 2); elsewhere keys 50 and 51 alternate (runs of
one sample). Both ramps' D4 runs straddle z = 0: each piece holds only part of them (5 + 4 and
2 + 1 samples), so "D4{6,}" can only match once the parts are joined. Checked: the serial
matches are the planted ones (rays, first and last samples, RunLengths "8 8 8" / "2 2 2"),
and the two ranks' matches, counts and PatternMatch equal the serial ones exactly (integer
keys and lengths: no tolerance)."""
import os
import subprocess
import sys

import numpy as np

# The pattern and the proxy properties of each query: per-note bounds, and the same slow and
# fast queries through Held At Least / Held At Most (so the XML wires them).
QUERIES = {"slow": ("C4{6,} D4{6,} E4{6,}", {}), "fast": ("C4{,3} D4{,3} E4{,3}", {}),
           "heldslow": ("C4 D4 E4", {"HeldAtLeast": 6}), "heldfast": ("C4 D4 E4", {"HeldAtMost": 3})}
KEYS = ("where(inputs[0].PointData['x'] >= 0,"
        " where((inputs[0].PointData['z'] >= -12) & (inputs[0].PointData['z'] < 12),"
        "  60 + 2*floor((inputs[0].PointData['z'] + 12) / 8), 50 + mod(inputs[0].PointData['z'] + 20, 2)),"
        " where((inputs[0].PointData['z'] >= -3) & (inputs[0].PointData['z'] < 3),"
        "  60 + 2*floor((inputs[0].PointData['z'] + 3) / 2), 50 + mod(inputs[0].PointData['z'] + 20, 2)))")


def job(plugin, prefix):
    from paraview.simple import Calculator, LoadPlugin, Wavelet, PythonCalculator
    from vtkmodules.numpy_interface import dataset_adapter as dsa
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    LoadPlugin(plugin, remote=False, ns=globals())
    controller = vtkMultiProcessController.GetGlobalController()
    rank = controller.GetLocalProcessId() if controller else 0
    # Image data has no Points array in numpy_interface here: the coordinates as arrays first.
    x = Calculator(Input=Wavelet(WholeExtent=[-4, 4, -4, 4, -20, 20]), Function="coordsX", ResultArrayName="x")
    z = Calculator(Input=x, Function="coordsZ", ResultArrayName="z")
    keys = PythonCalculator(Input=z, Expression=KEYS, ArrayName="k")  # doubles: keys rounded (a warning)
    saved = {}
    for name, (pattern, properties) in QUERIES.items():
        query = globals()["NotePatternQuery"](Input=keys, Scalars=["POINTS", "k"], KeySource="Existing Keys",
                                              Pattern=pattern, ScanDirection="Z", ReportRunLengths=1,
                                              **properties)
        query.UpdatePipeline()
        field = query.GetClientSideObject().GetOutputDataObject(0)
        table = query.GetClientSideObject().GetOutputDataObject(1)
        saved[name + "/extent"] = np.array(field.GetExtent())
        saved[name + "/PatternMatch"] = np.asarray(dsa.WrapDataObject(field).PointData["PatternMatch"])
        for c in ("RayIndex", "FirstSample", "LastSample"):
            saved[name + "/" + c] = np.asarray(dsa.WrapDataObject(table).RowData[c]).astype(np.int64) \
                if table.GetNumberOfRows() else np.zeros(0, dtype=np.int64)
        lengths = table.GetColumnByName("RunLengths")
        saved[name + "/RunLengths"] = np.array([lengths.GetValue(i) for i in range(table.GetNumberOfRows())]) \
            if lengths is not None and table.GetNumberOfRows() else np.zeros(0, dtype="<U1")
        query.UpdatePropertyInformation()
        saved[name + "/count"] = np.array([query.GetPropertyValue("NumberOfMatches")])
    np.savez(prefix + "_rank%d.npz" % rank, **saved)


def main(pvbatch, mpiexec, plugin, work):
    os.makedirs(work, exist_ok=True)
    failures = []

    def check(condition, message):
        print(("ok   " if condition else "FAIL ") + message)
        if not condition:
            failures.append(message)

    def run(ranks):
        prefix = os.path.join(work, "runlength_np%d" % ranks)
        command = [pvbatch, "--dr", os.path.abspath(__file__), "job", plugin, prefix]
        if ranks > 1:
            command = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), pvbatch, "--mpi",
                       "--symmetric", "--dr", os.path.abspath(__file__), "job", plugin, prefix]
        for r in range(ranks):
            if os.path.exists(prefix + "_rank%d.npz" % r):
                os.remove(prefix + "_rank%d.npz" % r)
        subprocess.run(command, check=True, timeout=300)
        return [dict(np.load(prefix + "_rank%d.npz" % r, allow_pickle=False)) for r in range(ranks)]

    serial, pieces = run(1)[0], run(2)
    # Rays along Z: index = (x + 4) + 9 (y + 4). Sample index along the ray = z + 20.
    xs = np.arange(81) % 9 - 4
    expected = {"slow": (np.flatnonzero(xs >= 0), -12 + 20, 11 + 20, "8 8 8"),
                "fast": (np.flatnonzero(xs < 0), -3 + 20, 2 + 20, "2 2 2")}
    expected["heldslow"], expected["heldfast"] = expected["slow"], expected["fast"]
    for name, (rays, first, last, lengths) in expected.items():
        check(np.array_equal(serial[name + "/RayIndex"], rays),
              "%s: serially the %d planted rays match, no other (%d matches)"
              % (name, len(rays), len(serial[name + "/RayIndex"])))
        check(np.all(serial[name + "/FirstSample"] == first) and np.all(serial[name + "/LastSample"] == last),
              "%s: every match covers samples %d .. %d" % (name, first, last))
        check(np.all(serial[name + "/RunLengths"] == lengths), "%s: RunLengths are '%s'" % (name, lengths))
        # The border cuts the D4 run: rank 0 ends, rank 1 starts, inside it (z = -4 .. 3 slow).
        extents = [p[name + "/extent"] for p in pieces]
        check(extents[0][5] >= -4 and extents[0][5] < 3 and extents[1][4] > -4 and extents[1][4] <= 3,
              "%s: the piece border (z %d | %d) cuts the D4 runs" % (name, extents[0][5], extents[1][4]))
        # Rank 0 holds every match record (as serially); every rank knows the count.
        for c in ("RayIndex", "FirstSample", "LastSample", "RunLengths"):
            parts = [p[name + "/" + c] for p in pieces if p[name + "/" + c].size]
            joined = np.concatenate(parts) if parts else np.zeros(0)
            check(np.array_equal(joined, serial[name + "/" + c]), "%s/%s: 2 ranks equal serial" % (name, c))
        for r, p in enumerate(pieces):
            check(int(p[name + "/count"][0]) == len(rays), "%s: rank %d NumberOfMatches %d" %
                  (name, r, int(p[name + "/count"][0])))
            # This rank's PatternMatch equals the serial one on its extent (z slices).
            e = p[name + "/extent"]
            whole = serial[name + "/PatternMatch"].reshape(41, 9, 9)
            mine = p[name + "/PatternMatch"].reshape(e[5] - e[4] + 1, 9, 9)
            check(np.array_equal(mine, whole[e[4] + 20:e[5] + 21]),
                  "%s: rank %d PatternMatch equals the serial one on z %d .. %d" % (name, r, e[4], e[5]))
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "job":
        job(sys.argv[2], sys.argv[3])
    else:
        sys.exit(main(*sys.argv[1:5]))
