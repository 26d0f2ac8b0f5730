"""One run of the distributed check: sonify a ray through ParaView's Wavelet and save the audio
and modes as .npy. Run serially with pvbatch, or under mpiexec -np 2 pvbatch --mpi, where the
Wavelet is split into pieces across the ranks. Usage: pvbatch [--mpi] ray_distributed_job.py
PLUGIN.so OUT_PREFIX METHOD   (METHOD: Exact, FixedStep, or, marched exactly through the
cells of each piece: Tetrahedra (the Wavelet tetrahedralized piece by piece), TetraCells (their
cell data) or ImageCells (the Wavelet's cell data))"""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

LoadPlugin(sys.argv[1], remote=False, ns=globals())
prefix, method = sys.argv[2], sys.argv[3]

wavelet = Wavelet(WholeExtent=[-20, 20, -20, 20, -20, 20])
field, association = wavelet, "POINTS"
if method in ("Tetrahedra", "TetraCells"):
    field = Tetrahedralize(Input=wavelet)  # each rank's piece: its own tetrahedra
if method in ("TetraCells", "ImageCells"):
    field, association = PointDatatoCellData(Input=field), "CELLS"
ray = RaySonification(Input=field)
ray.Scalars = [association, "RTData"]
# Oblique, so it crosses every piece boundary whichever axis the pieces are split along.
ray.Point1 = [-20.0, -17.3, -19.1]
ray.Point2 = [20.0, 18.2, 19.7]
ray.MarchMethod = "Fixed Step" if method == "FixedStep" else "Exact"
ray.StepSize = 0.05
ray.TotalDuration = 2.0
ray.Octaves = 3
ray.Scale = "Chromatic"

audio = dsa.WrapDataObject(servermanager.Fetch(ray, idx=0))
modes = dsa.WrapDataObject(servermanager.Fetch(ray, idx=2))
np.save(prefix + "_audio.npy", np.asarray(audio.RowData["Mono"], dtype=np.float64))
np.save(prefix + "_modes.npy", np.column_stack([np.asarray(modes.RowData[c], dtype=np.float64)
                                               for c in ("Distance", "MIDIKey", "Amplitude")]))
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
# Pieces share a layer of points, so the points summed over ranks exceed 41^3 when split.
points = wavelet.GetDataInformation().GetNumberOfPoints()
np.save(prefix + "_points.npy", np.array([ranks, points]))
print("ranks %d: %d points over all ranks, %d samples, %d modes"
      % (ranks, points, audio.GetNumberOfRows(), modes.GetNumberOfRows()))
