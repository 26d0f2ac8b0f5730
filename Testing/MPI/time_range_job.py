"""One run of the distributed all-time-steps range check (issue 14). Serially:
pvbatch --dr time_range_job.py PLUGIN.so SERIES_DIR OUT_PREFIX; distributed: mpiexec -np 2
pvbatch --mpi --symmetric --dr time_range_job.py ... (every rank saves what it holds).
With OUT_PREFIX "write" it only writes the drift series into SERIES_DIR (serially, once).
Saved per rank: the MIDI Field's MIDI_Range and MIDI_RangeSource at step 3, the number of
points this rank holds, this rank's own finite range of f over every step (read here, to show
that the ranks' pieces differ), Ray Sonification's MIDI_Range on rank 0 and Note Pattern
Query's MIDI_Range on every rank."""
import glob
import os
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkParallelCore import vtkMultiProcessController

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import time_series  # noqa: E402

plugin, series, prefix = sys.argv[1:4]
STEPS, DRIFT, DIMS = 6, 0.01, (40, 4, 4)
if prefix == "write":
    time_series.write(series, STEPS, DIMS, DRIFT)
    sys.exit(0)

LoadPlugin(plugin, remote=False, ns=globals())
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
files = sorted(glob.glob(os.path.join(series, "drift_*.vti")))
reader = XMLImageDataReader(FileName=files)
midi = MIDIField(Input=reader, Scalars=["POINTS", "f"], RangeOverTime=1)
midi.UpdatePipeline(3)
out = midi.GetClientSideObject().GetOutputDataObject(0)
saved = {
    "range": np.array([out.GetFieldData().GetArray("MIDI_Range").GetValue(i) for i in range(2)]),
    "source": np.array([out.GetFieldData().GetAbstractArray("MIDI_RangeSource").GetValue(0)]),
    "points": np.array([out.GetNumberOfPoints()]),
}
own = [np.inf, -np.inf]
for t in range(STEPS):
    reader.UpdatePipeline(t)
    f = np.asarray(dsa.WrapDataObject(reader.GetClientSideObject().GetOutputDataObject(0)).PointData["f"])
    own = [min(own[0], f.min()), max(own[1], f.max())]
saved["own"] = np.array(own)
ray = RaySonification(Input=reader, Scalars=["POINTS", "f"], Point1=[0, 1.5, 1.5], Point2=[39, 1.5, 1.5],
                      RangeOverTime=1)
ray.UpdatePipeline(2)
audio = ray.GetClientSideObject().GetOutputDataObject(0)
ray_range = audio.GetFieldData().GetArray("MIDI_Range")
saved["ray_range"] = np.array([ray_range.GetValue(i) for i in range(2)]) if ray_range else np.zeros(0)
query = NotePatternQuery(Input=reader, Scalars=["POINTS", "f"], Pattern="C4 D4", RangeOverTime=1)
query.UpdatePipeline(4)
query_out = query.GetClientSideObject().GetOutputDataObject(0)
query_range = query_out.GetFieldData().GetArray("MIDI_Range")
saved["query_range"] = np.array([query_range.GetValue(i) for i in range(2)]) if query_range else np.zeros(0)
np.savez(prefix + "_rank%d.npz" % rank, **saved)
