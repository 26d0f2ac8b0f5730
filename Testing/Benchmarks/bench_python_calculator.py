r"""MIDI Field against ParaView's Python Calculator computing the same MIDI keys.

    pvpython --dr bench_python_calculator.py PLUGIN.so [--size 256] [--runs 7]
             [--check-size 64] [--json OUT.json]

A benchmark, not a test. Builds the N^3 float32 field of BenchMIDIField.cxx in pvpython
(numpy -> vtkImageData -> TrivialProducer; the same bytes, shown by the printed bit sum, which
SonicVolumeBenchmarks prints too), then times, rotating the order in every round so all cases
see the same machine noise:

  MIDIField                     Major, 2 octaves, tonic 60 (the defaults): MIDIKey only (1 B/voxel
                                of output, signed char; ScaleDegree and Frequency are off).
  PythonCalculator (thresholds) MIDIKey only (4 B/voxel), with ScaleMapping's thresholds: its
                                keys equal MIDIField's exactly (checked). The fair comparison.
  PythonCalculator (floor)      MIDIKey only, degree = clip(floor((f-min)/(max-min)*14), 0, 13):
                                the textbook formula; a few keys differ (counted, see below).
  numpy alone (...)             the same expressions evaluated on the raw numpy array without
                                ParaView: the calculator's time minus its pipeline overhead.

A timed run is: mark the proxy and its VTK object modified, then time.perf_counter() around
UpdatePipeline(). One warm-up run of each is not counted. Before timing, the keys of both
calculators are compared with MIDIField's MIDIKey (servermanager.Fetch) on a --check-size^3
field of the same formula; after timing, again on the full-size outputs.
"""
import argparse
import json
import math
import platform
import statistics
import sys
import time

import numpy as np

from paraview import servermanager
from paraview.simple import LoadPlugin, PythonCalculator, TrivialProducer, Delete
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkCommonDataModel import vtkImageData

# Major scale (2 2 1 2 2 2 1) over two octaves from MIDI 60: the 14 keys of degrees 0..13.
KEYS = [60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83]
DEGREES = len(KEYS)

# Two expressions for vtkPythonCalculator (paraview/detail/calculator.py: numpy is `np` there,
# the point array is visible by its name, and an expression must not contain the word " and ",
# on which the calculator splits). A lambda binds the range so min and max are computed once.
#
# FLOOR: the textbook formula, degree = clip(floor((f - min) / (max - min) * 14), 0, 13).
#   It rounds (f - min) before comparing, so a value a few ulps below a degree threshold can
#   land one degree up; MIDIField compares against its thresholds exactly. Its keys therefore
#   differ from MIDIField's on values within rounding of a threshold (counted and reported).
# THRESHOLDS: the same thresholds as ScaleMapping (t_n = min + (max - min) * n / 14 in double,
#   degree n iff t_n <= f < t_(n+1), f = max in the top degree) via np.searchsorted. Its keys
#   must equal MIDIField's exactly; this is the like-for-like comparison.
KEY_TABLE = "np.array(%r, dtype=np.int32)" % (KEYS,)
RANGE_ARGS = "(Field, float(np.min(Field)), float(np.max(Field)))"
EXPRESSIONS = {
    "FLOOR": (
        "(lambda f, lo, hi: np.take(%s, np.clip(np.floor((f.astype(np.float64) - lo) "
        "/ (hi - lo) * %d.0), 0, %d).astype(np.intp)))%s"
        % (KEY_TABLE, DEGREES, DEGREES - 1, RANGE_ARGS)),
    "THRESHOLDS": (
        "(lambda f, lo, hi: np.take(%s, np.searchsorted(lo + (hi - lo) * np.arange(1.0, %d.0) "
        "/ %d.0, f, side='right')))%s"
        % (KEY_TABLE, DEGREES, DEGREES, RANGE_ARGS)),
}


def make_field(n):
    """The field of BenchMIDIField.cxx, bit for bit: f = sin(2 pi u) cos(2 pi v) cos(pi w) in
    double (libm sin/cos on the 1-D factors, product (sx*cy)*cz), rounded to float32, x fastest."""
    u = [i / (n - 1) for i in range(n)]
    sx = np.array([math.sin(2.0 * math.pi * x) for x in u])
    cy = np.array([math.cos(2.0 * math.pi * x) for x in u])
    cz = np.array([math.cos(math.pi * x) for x in u])
    f = (sx[None, None, :] * cy[None, :, None]) * cz[:, None, None]  # [k, j, i]
    return np.ascontiguousarray(f.astype(np.float32).ravel())


def bitsum(values):
    return int(np.sum(values.view(np.uint32), dtype=np.uint64))


def make_producer(n, values):
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    array = numpy_to_vtk(values, deep=1)
    array.SetName("Field")
    image.GetPointData().SetScalars(array)
    producer = TrivialProducer()
    producer.GetClientSideObject().SetOutput(image)
    producer.UpdatePipeline()
    return producer, image


def make_filters(producer):
    """MIDIField and one PythonCalculator per expression, all on the same producer."""
    midi = MIDIField(Input=producer)  # noqa: F821 (defined by LoadPlugin into globals())
    midi.Scalars = ["POINTS", "Field"]
    midi.Scale = "Major"
    midi.Octaves = 2
    midi.TonicKey = 60
    calcs = {}
    for name, expression in EXPRESSIONS.items():
        calc = PythonCalculator(Input=producer)
        calc.Expression = expression
        calc.ArrayName = "PyMIDIKey"
        calc.ArrayAssociation = "Point Data"
        calcs[name] = calc
    return midi, calcs


def point_array(proxy, name):
    data = servermanager.Fetch(proxy)
    array = data.GetPointData().GetArray(name)
    if array is None:
        raise RuntimeError("no point array %s in the fetched output" % name)
    return vtk_to_numpy(array)


def count_differing(a, b):
    return int(np.count_nonzero(np.asarray(a).astype(np.int64) != np.asarray(b).astype(np.int64)))


def check_keys(n):
    values = make_field(n)
    producer, _ = make_producer(n, values)
    midi, calcs = make_filters(producer)
    midi.UpdatePipeline()
    midi_keys = point_array(midi, "MIDIKey")
    result = {"size": n, "voxels": int(values.size),
              "distinct_keys": sorted(np.unique(midi_keys).tolist()), "differing": {}}
    for name, calc in calcs.items():
        calc.UpdatePipeline()
        calc_keys = point_array(calc, "PyMIDIKey")
        result["differing"][name] = count_differing(midi_keys, calc_keys)
        result["calc_dtype_" + name] = str(calc_keys.dtype)
    result["midi_dtype"] = str(midi_keys.dtype)
    for proxy in list(calcs.values()) + [midi, producer]:
        Delete(proxy)
    return result


def time_update(proxy):
    # Both are needed: the proxy skips UpdatePipeline() unless marked modified, and the VTK
    # pipeline skips RequestData() unless the algorithm is modified.
    proxy.SMProxy.MarkModified(proxy.SMProxy)
    proxy.GetClientSideObject().Modified()
    t0 = time.perf_counter()
    proxy.UpdatePipeline()
    return time.perf_counter() - t0


def time_numpy(expression, values):
    t0 = time.perf_counter()
    keys = eval(expression, {"np": np}, {"Field": values})
    return time.perf_counter() - t0, keys


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("plugin", help="path of SonicVolume.so")
    parser.add_argument("--size", type=int, default=256, help="edge of the cubic field")
    parser.add_argument("--runs", type=int, default=7, help="timed runs of each (>= 5)")
    parser.add_argument("--check-size", type=int, default=64,
                        help="edge of the field on which the keys are compared first")
    parser.add_argument("--json", help="write the results here as JSON")
    args = parser.parse_args()
    if args.runs < 5:
        parser.error("--runs must be at least 5")

    LoadPlugin(args.plugin, remote=False, ns=globals())
    backend = vtkSMPTools.GetBackend()
    threads = vtkSMPTools.GetEstimatedNumberOfThreads()

    check = check_keys(args.check_size)
    print("Key check on %d^3 (%d voxels): keys differing from MIDIField's: %s"
          % (check["size"], check["voxels"],
             ", ".join("%s %d" % kv for kv in check["differing"].items())))
    if check["differing"]["THRESHOLDS"] != 0:
        print("ERROR: the thresholds expression must reproduce MIDIField's keys exactly.")
        return 1

    n = args.size
    values = make_field(n)
    field_bitsum = bitsum(values)
    print("Field %d^3 float32: bitsum %d, range %.9g %.9g"
          % (n, field_bitsum, float(values.min()), float(values.max())))
    producer, _ = make_producer(n, values)
    midi, calcs = make_filters(producer)
    proxies = [("MIDIField", midi)] + [
        ("PythonCalculator (%s)" % name.lower(), calc) for name, calc in calcs.items()]

    for _, proxy in proxies:  # warm-up: first execution, the calculator's imports
        time_update(proxy)
    times = {label: [] for label, _ in proxies}
    numpy_keys = {}
    for name in EXPRESSIONS:
        times["numpy alone (%s)" % name.lower()] = []
    for r in range(args.runs):
        k = r % len(proxies)
        for label, proxy in proxies[k:] + proxies[:k]:
            times[label].append(time_update(proxy))
        for name, expression in EXPRESSIONS.items():
            elapsed, numpy_keys[name] = time_numpy(expression, values)
            times["numpy alone (%s)" % name.lower()].append(elapsed)

    midi_keys = point_array(midi, "MIDIKey")
    differing = {}
    for name, calc in calcs.items():
        differing["PythonCalculator (%s)" % name.lower()] = count_differing(
            midi_keys, point_array(calc, "PyMIDIKey"))
        differing["numpy alone (%s)" % name.lower()] = count_differing(
            midi_keys, numpy_keys[name])
    differing["MIDIField"] = 0

    medians = {k: statistics.median(v) for k, v in times.items()}
    base = medians["MIDIField"]
    print()
    print("MIDI keys of a %d^3 float32 field: median of %d timed runs each; vtkSMPTools "
          "backend %s, %d thread(s)" % (n, args.runs, backend, threads))
    print()
    print("| Case | Median [ms] | Min..max [ms] | Ratio to MIDIField | Keys differing from "
          "MIDIField |")
    print("|---|---:|---:|---:|---:|")
    for label, v in times.items():
        print("| %s | %.1f | %.1f..%.1f | %.2f | %d of %d |"
              % (label, medians[label] * 1e3, min(v) * 1e3, max(v) * 1e3,
                 medians[label] / base, differing[label], values.size))

    if args.json:
        with open(args.json, "w") as out:
            json.dump({
                "size": n,
                "runs": args.runs,
                "field_bitsum": field_bitsum,
                "field_range": [float(values.min()), float(values.max())],
                "smp_backend": backend,
                "smp_threads": threads,
                "python": platform.python_version(),
                "numpy": np.__version__,
                "expressions": EXPRESSIONS,
                "key_check": check,
                "keys_differing_full_size": differing,
                "times_s": times,
                "median_s": medians,
            }, out, indent=1)
    return 0 if differing["PythonCalculator (thresholds)"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
