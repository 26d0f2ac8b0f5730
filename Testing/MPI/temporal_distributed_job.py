"""One run of the distributed Temporal Sonification check: the series of temporal_series.py
(written here when absent, by the serial run) read with ParaView's .pvd reader, swept along an
oblique ray, the steps table and the audio saved as .npy. Run serially with pvbatch, or under
mpiexec -np 2 pvbatch --mpi, where the reader splits each step into pieces across the ranks.
Usage: pvbatch [--mpi] temporal_distributed_job.py PLUGIN.so OUT_PREFIX SERIES_DIR
       PYTHON_TEST_DIR METHOD   (METHOD: Exact or FixedStep)"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

plugin, prefix, folder, python_tests, method = sys.argv[1:6]
sys.path.insert(0, python_tests)
import temporal_series as series  # noqa: E402

LoadPlugin(plugin, remote=False, ns=globals())
pvd = os.path.join(folder, "field.pvd")
if not os.path.exists(pvd):
    series.write(folder)
reader = PVDReader(FileName=pvd)
ts = TemporalSonification(Input=reader)
ts.Scalars = ["POINTS", "g"]
# Oblique, so it crosses the piece boundary whichever axis the pieces are split along.
ts.Point1 = [0.0, 0.3, 0.7]
ts.Point2 = [16.0, 7.9, 7.2]
ts.MarchMethod = "Exact" if method == "Exact" else "Fixed Step"
ts.StepSize = 0.05
ts.TotalDuration = 8.0
ts.SampleRate = 16000
ts.AlarmAgainst = "Reference Step"

steps = dsa.WrapDataObject(servermanager.Fetch(ts, idx=1))
audio = dsa.WrapDataObject(servermanager.Fetch(ts, idx=0))
numbers = ["Step", "Time", "SequenceOnset", "NumberOfModes", "Alarm"] + [
    name + against for against in ("FromPrevious", "FromReference")
    for name in ("MaxCents", "Added", "Removed", "MaxOnsetShift")]
np.save(prefix + "_steps.npy", np.column_stack(
    [np.asarray(steps.RowData[c], dtype=np.float64) for c in numbers]))
notes = steps.VTKObject.GetColumnByName("Notes")
with open(prefix + "_notes.txt", "w") as out:
    out.write("\n".join(notes.GetValue(i) for i in range(notes.GetNumberOfValues())))
np.save(prefix + "_audio.npy", np.asarray(audio.RowData["Mono"], dtype=np.float64))
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
# Pieces share a layer of points, so the points summed over ranks exceed 33 x 9 x 9 when split.
points = reader.GetDataInformation().GetNumberOfPoints()
np.save(prefix + "_points.npy", np.array([ranks, points]))
print("ranks %d: %d points over all ranks, %d steps, %d samples"
      % (ranks, points, steps.GetNumberOfRows(), audio.GetNumberOfRows()))
