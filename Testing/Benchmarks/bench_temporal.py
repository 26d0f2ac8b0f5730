"""Temporal Sonification benchmark (issue 14): the cost per time step of a Temporal
Sonification sweep against one Ray Sonification update on the same step, both reading a .vti
file series through ParaView's reader, in the builtin session.

    pvpython --dr Testing/Benchmarks/bench_temporal.py PLUGIN.so FOLDER [SIZE] [STEPS] [ROUNDS]

Writes STEPS (default 20) float32 .vti files of SIZE^3 points (default 128) into FOLDER (kept
for later runs), then times:
  ray:      Ray Sonification updated at each time step in turn (reads the step, resolves the
            data's range, marches, synthesises), one sample per step;
  temporal: a whole Temporal Sonification sweep (a property change forces it; reads every step,
            same work per step, then the comparison and the sequence), divided by STEPS, one
            sample per round (ROUNDS, default 5).
The Ray Sonification scan lasts what each step's scan lasts in the sequence (its slot minus
the marker), so both synthesise the same audio per step. Prints medians, ranges and the ratio.
"""
import os
import statistics
import sys
import time

import numpy as np

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
from vtkmodules.util.numpy_support import numpy_to_vtk

plugin, folder = sys.argv[1], sys.argv[2]
size = int(sys.argv[3]) if len(sys.argv) > 3 else 128
steps = int(sys.argv[4]) if len(sys.argv) > 4 else 20
rounds = int(sys.argv[5]) if len(sys.argv) > 5 else 5
LoadPlugin(plugin, remote=False, ns=globals())
os.makedirs(folder, exist_ok=True)

files = []
axis = np.linspace(0.0, 1.0, size)
z, y, x = np.meshgrid(axis, axis, axis, indexing="ij")  # x fastest, as VTK orders points
for step in range(steps):
    path = os.path.join(folder, "bench_%d_%d.vti" % (size, step))
    files.append(path)
    if os.path.exists(path):
        continue
    values = (np.sin(6.0 * x + 0.2 * step) * np.cos(4.0 * y) + z).astype(np.float32)
    image = vtkImageData()
    image.SetDimensions(size, size, size)
    image.SetSpacing(1.0 / (size - 1), 1.0 / (size - 1), 1.0 / (size - 1))
    array = numpy_to_vtk(values.ravel(), deep=1)
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.SetCompressorTypeToNone()
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    writer.Write()

reader = XMLImageDataReader(FileName=files)
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
point1, point2 = [0.0, 0.1, 0.2], [1.0, 0.9, 0.7]  # an oblique ray through the cube
total, marker = 20.0, 0.2
scan = total / steps - marker

ray = RaySonification(Input=reader, Scalars=["POINTS", "f"], Point1=point1, Point2=point2,
                      TotalDuration=scan)
ray.UpdatePipeline(times[-1])  # warm: plugin code paths and the reader's first open
ray_ms = []
for t in times:
    start = time.perf_counter()
    ray.UpdatePipeline(t)
    ray_ms.append((time.perf_counter() - start) * 1e3)
Delete(ray)

temporal = TemporalSonification(Input=reader, Scalars=["POINTS", "f"], Point1=point1,
                                Point2=point2, TotalDuration=total, MarkerDuration=marker)
temporal.UpdatePipeline()  # warm
sweep_ms = []
for r in range(rounds):
    temporal.AlarmThresholdCents = 50.0 + (r + 1) * 0.5  # a property change: a new sweep
    start = time.perf_counter()
    temporal.UpdatePipeline()
    sweep_ms.append((time.perf_counter() - start) * 1e3 / steps)

ray_median, temporal_median = statistics.median(ray_ms), statistics.median(sweep_ms)
print("%d steps of %d^3 float32, scan %.2f s per step" % (steps, size, scan))
print("| case | median ms per step | range ms |")
print("| --- | ---: | ---: |")
print("| Ray Sonification, one update per step | %.1f | %.1f..%.1f |"
      % (ray_median, min(ray_ms), max(ray_ms)))
print("| Temporal Sonification, sweep / steps | %.1f | %.1f..%.1f |"
      % (temporal_median, min(sweep_ms), max(sweep_ms)))
print("ratio temporal / ray: %.2f" % (temporal_median / ray_median))
