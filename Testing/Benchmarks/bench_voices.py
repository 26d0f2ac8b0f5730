r"""Voices along a ray (issue 16) as a pvpython user meets them: a ray move with 1 voice (the
field) against 3 voices (field, gradient magnitude, curvature along the ray) on 256^3.

    pvpython --dr Testing/Benchmarks/bench_voices.py --plugin SO [--size 256] [--runs 7]

A benchmark, not a test: it never fails on time. The field is bench_speed.py's float32
f = sin(2 pi u) cos(2 pi v) cos(pi w) (make_field_slabs), fed through a TrivialProducer. Each
case is time.perf_counter() (and time.process_time(), CPU of every thread) around
UpdatePipeline() after Point1 moved by a fraction of a voxel, TotalDuration 3 s, the diagonal
ray of bench_speed.py, otherwise defaults; one warm-up not counted; the two proxies alternate
within each round; medians (min..max) and the ratio of the medians.
"""
import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_speed  # noqa: E402  (make_field_slabs)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()

    from paraview.simple import LoadPlugin, TrivialProducer
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    LoadPlugin(args.plugin, remote=False, ns=globals())

    n = args.size
    values = bench_speed.make_field_slabs(n)
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    array = numpy_to_vtk(values, deep=0)
    array.SetName("Field")
    image.GetPointData().SetScalars(array)
    producer = TrivialProducer()
    producer.GetClientSideObject().SetOutput(image)
    producer.UpdatePipeline()

    rays = {}
    for voices in (1, 3):
        p = RaySonification(Input=producer)  # noqa: F821 (LoadPlugin)
        p.Scalars = ["POINTS", "Field"]
        p.Point1 = [0.1, 0.05, 0.025]
        p.Point2 = [n - 1.0, n - 1.3, n - 1.9]
        p.TimeMode = "Total Duration"
        p.TotalDuration = 3.0
        p.NumberOfVoices = voices
        p.VoiceQuantity = [1, 2, 0]
        p.UpdatePipeline()  # warm-up: the field's range, not counted
        rays[voices] = p
    wall = {1: [], 3: []}
    cpu = {1: [], 3: []}
    for r in range(args.runs):
        order = (1, 3) if r % 2 == 0 else (3, 1)
        for voices in order:
            d = 0.1 * ((r + 1) % 9 + 1) + 0.001 * r  # never the warm-up point, never twice the same
            rays[voices].Point1 = [d, 0.5 * d, 0.25 * d]
            t0, c0 = time.perf_counter(), time.process_time()
            rays[voices].UpdatePipeline()
            wall[voices].append(time.perf_counter() - t0)
            cpu[voices].append(time.process_time() - c0)

    from paraview import servermanager
    modes = {v: servermanager.Fetch(rays[v], idx=2).GetNumberOfRows() for v in (1, 3)}

    def cell(samples):
        return "%.2f (%.2f..%.2f)" % (1e3 * statistics.median(samples), 1e3 * min(samples),
                                      1e3 * max(samples))
    print("| voices | modes | ray move ms (wall) | CPU ms |")
    print("|---:|---:|---:|---:|")
    for voices in (1, 3):
        print("| %d | %d | %s | %s |" % (voices, modes[voices], cell(wall[voices]), cell(cpu[voices])))
    print("3 voices / 1 voice (medians): wall %.2fx, CPU %.2fx; load average %s"
          % (statistics.median(wall[3]) / statistics.median(wall[1]),
             statistics.median(cpu[3]) / statistics.median(cpu[1]),
             open("/proc/loadavg").read().split()[0]))


if __name__ == "__main__":
    main()
