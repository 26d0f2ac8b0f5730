"""A drift series on disk for the all-time-steps range tests and benchmark: .vti files whose
point array "f" is base + drift * t at step t, read back by ParaView as one reader with time
steps 0, 1, ..., n-1 (a file series).

base(i, j, k) = i / (nx - 1) along x (one ramp from 0 to 1), so every step has a range of width 1
and per-step normalisation hides the drift; over all steps the range is [0, 1 + drift (n - 1)]."""
import os

import numpy as np
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
from vtkmodules.util.numpy_support import numpy_to_vtk


def values(dims, drift, t):
    """Point values of step t in VTK order (x fastest)."""
    nx, ny, nz = dims
    ramp = np.arange(nx, dtype=np.float64) / (nx - 1)
    return np.tile(ramp, ny * nz) + drift * t


def write(folder, steps, dims, drift, dtype=np.float64, compress=False):
    """Writes steps files drift_NN.vti into folder; returns their paths."""
    os.makedirs(folder, exist_ok=True)
    paths = []
    for t in range(steps):
        image = vtkImageData()
        image.SetDimensions(*dims)
        array = numpy_to_vtk(values(dims, drift, t).astype(dtype), deep=1)
        array.SetName("f")
        image.GetPointData().SetScalars(array)
        writer = vtkXMLImageDataWriter()
        path = os.path.join(folder, "drift_%02d.vti" % t)
        writer.SetFileName(path)
        writer.SetInputData(image)
        if not compress:
            writer.SetCompressorTypeToNone()
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
        writer.Write()
        paths.append(path)
    return paths
