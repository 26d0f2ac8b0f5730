"""One run of a distributed check: build one filter's pipeline and save what this rank's pieces
hold (image pieces with their extents, tables and point sets as they are) to
OUT_PREFIX_rank<r>.npz. Serially: pvbatch --dr distributed_job.py PLUGIN.so OUT_PREFIX CASE;
distributed: mpiexec -np 2 pvbatch --mpi --symmetric --dr distributed_job.py ... (--symmetric:
every rank runs this script, so every rank can save its own piece; no Fetch).
CASE: midi | query-<X|Y|Z|Local|Arbitrary|Cells|Unstructured> | probe | detection | lattice |
lattice-relaxed | time-query | time-query-z | time-lattice (medians for the README)"""
import sys
import time

import numpy as np
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkParallelCore import vtkMultiProcessController

LoadPlugin(sys.argv[1], remote=False, ns=globals())
prefix, case = sys.argv[2], sys.argv[3]
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
saved = {"ranks": np.array([ranks])}


def local(proxy, port=0):
    proxy.UpdatePipeline()
    return proxy.GetClientSideObject().GetOutputDataObject(port)


def save_image(name, proxy, arrays, port=0, cells=False):
    data = local(proxy, port)
    saved[name + "/extent"] = np.array(data.GetExtent())
    wrapped = dsa.WrapDataObject(data)
    attributes = wrapped.CellData if cells else wrapped.PointData
    for a in arrays:
        values = attributes[a]
        saved[name + "/" + a] = np.asarray(values) if not isinstance(values, dsa.VTKNoneArray) else np.zeros(0)


def save_rows(name, proxy, port, columns=None):
    """A table's columns, or a point set's points and point data, as this rank holds them."""
    data = local(proxy, port)
    wrapped = dsa.WrapDataObject(data)
    if data.IsA("vtkTable"):
        names = columns or [data.GetColumnName(i) for i in range(data.GetNumberOfColumns())]
        for c in names:
            column = data.GetColumnByName(c)
            if column is not None and column.IsA("vtkDataArray"):
                saved[name + "/" + c] = np.asarray(wrapped.RowData[c], dtype=np.float64)
            elif column is not None:
                saved[name + "/" + c] = np.array([column.GetValue(i) for i in range(column.GetNumberOfValues())])
    else:
        saved[name + "/points"] = np.asarray(wrapped.Points, dtype=np.float64).reshape(-1, 3) \
            if data.GetNumberOfPoints() else np.zeros((0, 3))
        for c in columns or []:
            saved[name + "/" + c] = np.asarray(wrapped.PointData[c], dtype=np.float64) \
                if data.GetNumberOfPoints() else np.zeros(0)


def planted_field(extent=20, long_axis=2):
    """A Wavelet with a ramp along x + y + z added: along every axis the notes climb, so a
    pattern of consecutive notes sits on every ray, and on many rays across the middle of the
    data, where ParaView's pieces meet. ParaView splits the longest axis (z of a cube), so the
    scan's axis is made twice as long: its rays then cross the border."""
    whole = [-extent, extent] * 3
    whole[2 * long_axis:2 * long_axis + 2] = [-2 * extent, 2 * extent]
    wavelet = Wavelet(WholeExtent=whole)
    return Calculator(Input=wavelet, ResultArrayName="f", Function="RTData*0.05 + 2*(coordsX+coordsY+coordsZ)")


def query_case(kind):
    # Local: a cube, split along z, scanned along y: every ray lies whole in a piece (those on
    # the layer the pieces share in both), so it is matched where it lies.
    field = planted_field(20, "XYZ".index(kind) if kind in ("X", "Y", "Z") else 2) if kind != "Local" \
        else Calculator(Input=Wavelet(WholeExtent=[-20, 20] * 3), ResultArrayName="f",
                        Function="RTData*0.05 + 2*(coordsX+coordsY+coordsZ)")
    midi = MIDIField(Input=field, Scalars=["POINTS", "f"], Scale="Major", Octaves=3, TonicKey=48)
    direction = kind if kind in ("X", "Y", "Z") else "Y"
    query = NotePatternQuery(Input=midi, Scalars=["POINTS", "MIDIKey"], Pattern="E4 F4 G4 A4",
                             ScanDirection=direction)
    if kind == "Arbitrary":
        # Mapped on the fly and interpolated, oblique: crosses any split of the image.
        query.Input = field
        query.Scalars = ["POINTS", "f"]
        query.Scale, query.Octaves, query.TonicKey = "Major", 3, 48
        query.ScanDirection = "Arbitrary"
        query.Direction = [0.3, 0.4, 1.0]
        query.StepSize, query.RaySpacing = 0.5, 1.5
        query.MatchMode, query.Tolerance, query.MinimumRunLength = "Transposed", 1, 2
    if kind == "Cells":
        cells = PointDatatoCellData(Input=field)
        query.Input = cells
        query.Scalars = ["CELLS", "f"]
        query.Scale, query.Octaves, query.TonicKey = "Major", 3, 48
        query.ScanDirection = "Z"
        query.MinimumRunLength = 2
    if kind == "Unstructured":
        # Another dataset type: its pieces are whatever the pipeline gives, probed by a locator.
        grid = Tetrahedralize(Input=planted_field(8))
        query.Input = grid
        query.Scalars = ["POINTS", "f"]
        query.Scale, query.Octaves, query.TonicKey = "Chromatic", 2, 48
        query.Pattern = "60 61 62"
        query.ScanDirection = "Arbitrary"
        query.Direction = [0.2, 0.3, 1.0]
        query.StepSize, query.RaySpacing = 0.4, 1.0
    return query


if case == "midi":
    midi = MIDIField(Input=Wavelet(WholeExtent=[-20, 20] * 3), Scalars=["POINTS", "RTData"], Scale="Chromatic",
                     Octaves=3, ComputeScaleDegree=1, ComputeFrequency=1)
    save_image("field", midi, ["MIDIKey", "ScaleDegree", "Frequency"])
elif case.startswith("query-"):
    kind = case.split("-", 1)[1]
    query = query_case(kind)
    if kind == "Unstructured":
        save_rows("marked", query, 0, ["PatternMatch"])
    else:
        save_image("field", query, ["PatternMatch"], cells=(kind == "Cells"))
    save_rows("matches", query, 1, ["MatchId", "RayIndex", "FirstSample", "LastSample", "Start", "End", "Keys"])
    save_rows("segments", query, 2)
    query.UpdatePropertyInformation()
    record = local(query).GetFieldData().GetArray("NotePattern_NumberOfMatches")
    saved["counts"] = np.array([query.GetPropertyValue("NumberOfMatches"), record.GetValue(0)])
elif case in ("lattice", "lattice-relaxed"):
    src = VortexLattice(MagneticField=0.5, UnitCells=[6, 6], PointsPerCell=[24, 24], NumberOfLayers=3,
                        Displacement=[0.12, 0.06], RandomDisplacement=0.05)
    if case == "lattice-relaxed":
        src.RelaxationSteps = 20
    save_image("field", src, ["psi2", "phase", "psi", "J", "JMagnitude"])
    save_rows("truth", src, 1, ["Winding"])
    src.UpdatePropertyInformation()
    saved["generated"] = np.array([src.GetPropertyValue("GeneratedPoints")])
elif case == "detection":
    src = VortexLattice(MagneticField=0.5, UnitCells=[6, 6], PointsPerCell=[24, 24], NumberOfLayers=2,
                        Displacement=[0.12, 0.06])
    det = VortexDetection(Input=src)
    det.OrderParameter = ["POINTS", "psi"]
    save_rows("vortices", det, 0, ["Coordination", "Psi6"])
    save_rows("pairs", det, 2)
elif case == "probe":
    src = VortexLattice(MagneticField=0.5, UnitCells=[4, 4], PointsPerCell=[24, 24], Displacement=[0.12, 0.06])
    src.UpdatePipeline()
    probe = SymmetryProbe(Input=src, Point1=[2.0, 2.0, 0.0], Point2=[12.0, 9.0, 0.0], RayMode="Mirror",
                          TotalDuration=0.5, SampleRate=44100)
    probe.MirrorOrigin = [6.6, 7.6, 0.0]  # named: the default comes from data bounds, per rank here
    probe.Scalars = ["POINTS", "psi2"]
    save_rows("audio", probe, 0)
    save_rows("notes", probe, 1)
elif case in ("time-query", "time-query-z", "time-lattice"):
    # The cost of one update, median of five (the first also builds the input).
    if case.startswith("time-query"):
        # Along y every ray lies in one piece (ParaView splits z); along z every ray crosses.
        field = Wavelet(WholeExtent=[-63, 64] * 3)
        midi = MIDIField(Input=field, Scalars=["POINTS", "RTData"], Scale="Major", Octaves=2)
        midi.UpdatePipeline()
        proxy = NotePatternQuery(Input=midi, Scalars=["POINTS", "MIDIKey"], Pattern="E4 D4 C4",
                                 ScanDirection="Z" if case == "time-query-z" else "Y")
    else:
        proxy = VortexLattice(MagneticField=0.5, UnitCells=[16, 16], PointsPerCell=[32, 32])
    times = []
    for run in range(5):
        # A change, so that the timed update runs the filter again.
        if case.startswith("time-query"):
            proxy.Pattern = "E4 D4 C4" if run % 2 else "E4 D4 C4 B3"
        else:
            proxy.Shear = 0.001 * run
        if controller:
            controller.Barrier()
        start = time.perf_counter()
        proxy.UpdatePipeline()
        if controller:
            controller.Barrier()
        times.append(time.perf_counter() - start)
    saved["times"] = np.array(times)
else:
    raise SystemExit("unknown case " + case)

np.savez(prefix + "_rank%d.npz" % rank, **saved)
print("rank %d of %d: %s saved" % (rank, ranks, case))
