"""All-time-steps range benchmark (issue 14): the cost of MIDI Field's Range Over All Time Steps
on a 20-step 128^3 float32 .vti series (written once into a temp folder, uncompressed, so the
reads come from the page cache after the first round) against reading the series.

    pvpython --dr Testing/Benchmarks/bench_time_range.py PLUGIN.so [ROUNDS] [STEPS] [SIZE]

Prints the median and range over ROUNDS (default 5) of:
  read      a plain XML image reader (no filter on it), UpdatePipeline at every step after
            the reader was modified (the series read once);
  sweep     MIDI Field with RangeOverTime after the reader was modified: the sweep (every step
            read and its range taken) plus the mapping of the requested step;
  cached    the same MIDI Field at another step once the range is cached (one read + one map);
  per-step  MIDI Field at one step with the default per-step range (one read + one map).
"""
import os
import shutil
import statistics
import sys
import tempfile
import time

import numpy as np
from paraview.simple import *  # noqa: F401,F403

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import time_series  # noqa: E402

plugin = sys.argv[1]
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
steps = int(sys.argv[3]) if len(sys.argv) > 3 else 20
size = int(sys.argv[4]) if len(sys.argv) > 4 else 128
LoadPlugin(plugin, remote=False, ns=globals())

folder = tempfile.mkdtemp(prefix="sonicvolume_time_range_bench_")
try:
    files = time_series.write(folder, steps, (size, size, size), 0.001, dtype=np.float32)

    def timed(run):
        samples = []
        for r in range(rounds):
            start = time.perf_counter()
            run(r)
            samples.append(1000.0 * (time.perf_counter() - start))
        return statistics.median(samples), min(samples), max(samples)

    reader = XMLImageDataReader(FileName=files)
    reader.UpdatePipelineInformation()
    plain = reader.GetClientSideObject()

    def read_all(r):
        plain.Modified()
        for t in range(steps):
            reader.UpdatePipeline(t)

    # Each timed pipeline has its own reader: a filter proxy on the plain reader would make
    # ParaView gather the reader's data information (array ranges, bounds) after every
    # UpdatePipeline for the filter's array domain, ~180 ms a step here, which is not reading.
    sweep_reader = XMLImageDataReader(FileName=files)
    midi = MIDIField(Input=sweep_reader, Scalars=["POINTS", "f"], RangeOverTime=1)
    step_reader = XMLImageDataReader(FileName=files)
    per_step = MIDIField(Input=step_reader, Scalars=["POINTS", "f"])

    def sweep(r):
        sweep_reader.GetClientSideObject().Modified()
        midi.UpdatePipeline(0)

    def cached(r):
        midi.UpdatePipeline(1 + r % (steps - 1))

    def one_step(r):
        step_reader.GetClientSideObject().Modified()
        per_step.UpdatePipeline(1 + r % (steps - 1))

    read_all(0)  # warm the page cache
    results = [("read", timed(read_all)), ("sweep", timed(sweep)), ("cached", timed(cached)),
               ("per-step", timed(one_step))]
    rng = [midi.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray("MIDI_Range").GetValue(i)
           for i in range(2)]
    print("%d steps of %d^3 float32, %d rounds; all-steps range %r" % (steps, size, rounds, rng))
    read_ms = results[0][1][0]
    for name, (median, lo, hi) in results:
        print("%-9s %9.1f ms (%.1f..%.1f)  %.2fx read" % (name, median, lo, hi, median / read_ms))
finally:
    shutil.rmtree(folder, ignore_errors=True)
