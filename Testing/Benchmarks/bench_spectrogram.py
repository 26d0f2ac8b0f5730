"""Spectrogram benchmark (issue 13): the Spectrogram filter on a 10 s stereo 44.1 kHz audio
table (float32 Left and Right, a double Time column, field data SampleRate), against a deep
copy of the same table (the same bytes), in the builtin session.

    pvpython --dr Testing/Benchmarks/bench_spectrogram.py PLUGIN.so [ROUNDS]

Prints the median and range over ROUNDS (default 7) of: the copy, the Spectrogram at its
defaults (window 2048, hop 512, Hann, up to 4 kHz), and the ratio.
"""
import statistics
import sys
import time

import numpy as np

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkCommonDataModel import vtkTable
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.util.numpy_support import numpy_to_vtk

plugin = sys.argv[1]
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 7
LoadPlugin(plugin, remote=False, ns=globals())

rate, seconds = 44100, 10.0
n = int(rate * seconds)
t = np.arange(n) / rate
table = vtkTable()
for name, values in (("Time", t),
                     ("Left", (0.5 * np.sin(2 * np.pi * 440 * t)).astype(np.float32)),
                     ("Right", (0.3 * np.sin(2 * np.pi * (220 + 40 * t) * t)).astype(np.float32))):
    column = numpy_to_vtk(values, deep=1)
    column.SetName(name)
    table.AddColumn(column)
sample_rate = vtkDoubleArray()
sample_rate.SetName("SampleRate")
sample_rate.InsertNextValue(rate)
table.GetFieldData().AddArray(sample_rate)

source = PVTrivialProducer()
source.GetClientSideObject().SetOutput(table)
spec = Spectrogram(Input=source)
spec.UpdatePipeline()
algorithm = spec.GetClientSideObject()


def timed(run):
    samples = []
    for _ in range(rounds):
        start = time.perf_counter()
        run()
        samples.append((time.perf_counter() - start) * 1e3)
    return statistics.median(samples), min(samples), max(samples)


def copy():
    vtkTable().DeepCopy(table)


def spectrogram():
    algorithm.Modified()
    algorithm.Update()


c = timed(copy)
s = timed(spectrogram)
image = algorithm.GetOutputDataObject(0)
print("table: %d rows, %.1f MB; image %s" % (n, (8 + 4 + 4) * n / 1e6, image.GetDimensions()))
print("copy        %.2f ms (%.2f..%.2f)" % c)
print("spectrogram %.2f ms (%.2f..%.2f)" % s)
print("ratio       %.1fx the copy" % (s[0] / c[0]))
