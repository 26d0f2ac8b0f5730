"""Job of test_chords_distributed.py: Ray Sonification (8 rays over the Wavelet) and Sound
Matrix Chords, the chords' outputs fetched to the client and saved as PREFIX.npz.
Usage: pvbatch [--mpi] --dr chords_distributed_job.py PLUGIN.so PREFIX"""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

LoadPlugin(sys.argv[1], remote=False, ns=globals())
ray = RaySonification(Input=Wavelet(), Scalars=["POINTS", "RTData"], Point1=[-10, -10, 0],
                      Point2=[10, -10, 0], NumberOfRays=8, SweepVector=[0, 20, 0])
chords = SoundMatrixChords(Input=OutputPort(ray, 3))
chords.UpdatePipeline()
audio = dsa.WrapDataObject(servermanager.Fetch(chords, idx=0))
table = servermanager.Fetch(chords, idx=1)
modes = dsa.WrapDataObject(servermanager.Fetch(chords, idx=2))
keys = table.GetColumnByName("Keys")
np.savez(sys.argv[2] + ".npz",
         mono=np.asarray(audio.RowData["Mono"]),
         keys=np.array([keys.GetValue(i) for i in range(keys.GetNumberOfValues())]),
         modes=np.column_stack([np.asarray(modes.RowData[n], dtype=np.float64)
                                for n in ("RayIndex", "Onset", "Duration", "MIDIKey")]))
