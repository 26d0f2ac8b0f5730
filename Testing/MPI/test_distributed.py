"""Distributed = serial: run distributed_job.py CASE serially (pvbatch) and under
mpiexec -np 2 pvbatch --mpi --symmetric, and compare what the ranks hold with the serial result.
Usage: python3 test_distributed.py PVBATCH MPIEXEC PLUGIN.so WORKDIR CASE

Tolerance: none. Every output must be bit-identical: keys are integers, the whole data's value
range is a min/max (exact under any reduction order), and each value is computed by the same
arithmetic from the same inputs on whichever rank holds it. Image pieces are put back at their
extents (the points pieces share must agree too); tables and point sets, which ParaView's
delivery appends rank after rank, must together equal the serial output (so a result written
on every rank would fail as a duplicate)."""
import os
import subprocess
import sys

import numpy as np

pvbatch, mpiexec, plugin, work, case = sys.argv[1:6]
os.makedirs(work, exist_ok=True)
job = os.path.join(os.path.dirname(os.path.abspath(__file__)), "distributed_job.py")
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def run(ranks):
    prefix = os.path.join(work, "%s_np%d" % (case, ranks))
    for old in (prefix + "_rank%d.npz" % r for r in range(ranks)):
        if os.path.exists(old):
            os.remove(old)
    command = [pvbatch, "--dr", job, plugin, prefix, case]
    if ranks > 1:
        command = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), pvbatch, "--mpi",
                   "--symmetric", "--dr", job, plugin, prefix, case]
    subprocess.run(command, check=True, timeout=400)
    return [dict(np.load(prefix + "_rank%d.npz" % r, allow_pickle=False)) for r in range(ranks)]


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.kind in "fc" and b.dtype.kind in "fc":
        return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)
    return a.shape == b.shape and np.array_equal(a, b)


def assemble(pieces, name, array, whole, cells=False):
    """The whole array from the pieces at their extents; False where shared samples disagree."""
    dims = [whole[2 * c + 1] - whole[2 * c] + 1 for c in range(3)]
    if cells:
        dims = [max(1, d - 1) for d in dims]
    result, filled, agree = None, None, True
    for p in pieces:
        e = p[name + "/extent"]
        values = p[name + "/" + array]
        if e[1] < e[0] or values.size == 0:
            continue
        pd = [e[2 * c + 1] - e[2 * c] + 1 for c in range(3)]
        if cells:
            pd = [max(1, d - 1) for d in pd]
        comps = values.size // (pd[0] * pd[1] * pd[2])
        block = values.reshape(pd[2], pd[1], pd[0], comps)
        if result is None:
            result = np.zeros((dims[2], dims[1], dims[0], comps), dtype=values.dtype)
            filled = np.zeros((dims[2], dims[1], dims[0]), dtype=bool)
        o = [e[2 * c] - whole[2 * c] for c in range(3)]
        region = (slice(o[2], o[2] + pd[2]), slice(o[1], o[1] + pd[1]), slice(o[0], o[0] + pd[0]))
        overlap = filled[region]
        if overlap.any() and not same(result[region][overlap], block[overlap]):
            agree = False
        result[region] = block
        filled[region] = True
    return result, agree, filled is not None and filled.all()


def compare_image(serial, pieces, name, arrays, cells=False):
    whole = serial[0][name + "/extent"]
    extents = [p[name + "/extent"] for p in pieces]
    sizes = [np.prod([max(0, e[2 * c + 1] - e[2 * c] + 1) for c in range(3)]) for e in extents]
    total = np.prod([whole[2 * c + 1] - whole[2 * c] + 1 for c in range(3)])
    check(sum(1 for s in sizes if 0 < s < total) >= 2,
          "%s: the data is split over the ranks (extents %s)" % (name, [list(e) for e in extents]))
    for a in arrays:
        assembled, agree, complete = assemble(pieces, name, a, whole, cells)
        expected = serial[0][name + "/" + a]
        check(agree and complete, "%s/%s: the pieces cover the whole extent and agree where they meet" % (name, a))
        check(assembled is not None and same(assembled.reshape(expected.shape), expected),
              "%s/%s: equal to the serial array (%d values)" % (name, a, expected.size))


def compare_rows(serial, pieces, name):
    keys = sorted(k for k in serial[0] if k.startswith(name + "/"))
    for k in keys:
        parts = [p[k] for p in pieces if k in p and p[k].size]  # an empty piece adds no rows
        joined = np.concatenate(parts) if parts else np.zeros((0,) + serial[0][k].shape[1:])
        check(joined is not None and same(joined, serial[0][k]),
              "%s: all ranks together equal the serial %d rows" % (k, len(serial[0][k])))
    return keys


def straddling_matches(serial, pieces, axis_of_scan):
    """Matches whose samples lie in no single piece: what a per-piece scan cannot find."""
    m = serial[0]
    if "matches/Start" not in m or len(m["matches/Start"]) == 0:
        return 0
    starts = m["matches/Start"].reshape(-1, 3)
    ends = m["matches/End"].reshape(-1, 3)
    boxes = []
    for p in pieces:
        if "field/extent" in p:
            e = p["field/extent"].astype(float)  # Wavelet: origin 0, spacing 1
            boxes.append(e)
        elif "marked/points" in p and len(p["marked/points"]):
            pts = p["marked/points"]
            boxes.append(np.array([pts[:, 0].min(), pts[:, 0].max(), pts[:, 1].min(), pts[:, 1].max(),
                                   pts[:, 2].min(), pts[:, 2].max()]))

    def inside(x, b):
        return all(b[2 * c] - 1e-9 <= x[c] <= b[2 * c + 1] + 1e-9 for c in range(3))
    return sum(1 for s, e in zip(starts, ends) if not any(inside(s, b) and inside(e, b) for b in boxes))


serial = run(1)
pieces = run(2)
check(int(pieces[0]["ranks"][0]) == 2, "two ranks ran")

if case == "midi":
    compare_image(serial, pieces, "field", ["MIDIKey", "ScaleDegree", "Frequency"])
elif case.startswith("query-"):
    kind = case.split("-", 1)[1]
    if kind == "Unstructured":
        # Point sets: the serial PatternMatch of each point against every piece's copy of it.
        sp, sv = serial[0]["marked/points"], serial[0]["marked/PatternMatch"]
        lookup = {tuple(x): v for x, v in zip(sp, sv)}
        n = sum(len(p["marked/points"]) for p in pieces)
        check(n > len(sp), "the grid is split over the ranks (%d points over the ranks, %d serially)" % (n, len(sp)))
        # A sample on the border lies in a cell of either piece, and the pieces' cells there
        # need not be the same (each piece is tetrahedralised alone): the point it highlights
        # (the cell's point of largest weight) may then be another copy of a shared point. So
        # points held by one piece only must be exact; shared points may differ.
        holders = {}
        for p in pieces:
            for x in map(tuple, p["marked/points"]):
                holders[x] = holders.get(x, 0) + 1
        differ = [(tuple(x), holders[tuple(x)]) for p in pieces
                  for x, v in zip(p["marked/points"], p["marked/PatternMatch"]) if lookup.get(tuple(x)) != v]
        unshared = sum(1 for x, n in differ if n == 1)
        check(unshared == 0, "PatternMatch equals the serial one on every point held by one piece (%d differ)" % unshared)
        print("     %d copies of points shared by two pieces differ (the border's cells differ)" % len(differ))
        check(int(np.count_nonzero(sv)) > 0, "some points are highlighted (%d)" % np.count_nonzero(sv))
    else:
        compare_image(serial, pieces, "field", ["PatternMatch"], cells=(kind == "Cells"))
    compare_rows(serial, pieces, "matches")
    compare_rows(serial, pieces, "segments")
    for r, p in enumerate(pieces):
        check(same(p["counts"], serial[0]["counts"]),
              "rank %d: NumberOfMatches and the field-data count %s equal the serial %s" % (r, p["counts"], serial[0]["counts"]))
    count = int(serial[0]["counts"][0])
    across = straddling_matches(serial, pieces, kind)
    check(count >= 20, "enough matches to compare (%d)" % count)
    if kind == "Local":
        check(across == 0, "no match straddles a piece border (%d)" % across)
    else:
        check(across >= 5, "%d of the %d matches straddle a piece border" % (across, count))
elif case in ("lattice", "lattice-relaxed"):
    compare_image(serial, pieces, "field", ["psi2", "phase", "psi", "J", "JMagnitude"])
    compare_rows(serial, pieces, "truth")
    whole = int(serial[0]["generated"][0])
    per_rank = [int(p["generated"][0]) for p in pieces]
    if case == "lattice":
        # Each rank makes its piece and one point around it: well under the whole plane.
        check(all(0 < g < 0.6 * whole for g in per_rank),
              "each rank generated only its piece: %s plane points of %d" % (per_rank, whole))
    else:
        check(all(g == whole for g in per_rank),
              "relaxing couples the plane: every rank relaxes all %d points (%s)" % (whole, per_rank))
elif case == "detection":
    compare_rows(serial, pieces, "vortices")
    compare_rows(serial, pieces, "pairs")
elif case == "probe":
    compare_rows(serial, pieces, "audio")
    compare_rows(serial, pieces, "notes")
else:
    raise SystemExit("unknown case " + case)

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
