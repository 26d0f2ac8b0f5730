"""Writes the synthetic time series of the Temporal Sonification tests: STEPS .vti files and a
.pvd over them, for ParaView's readers. Two point arrays on a 33 x 9 x 9 grid, x in [0, 16]:
  u: uniform in space, U0 for steps 0-4 and U0 + DU from step 5 on (the alarm's closed form);
  g: several notes along x that drift with the step (the agreement with Ray Sonification).
Plain VTK (pvpython's vtkmodules); no ParaView proxies."""
import os

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
from vtkmodules.util.numpy_support import numpy_to_vtk

import numpy as np

STEPS = 8
CHANGE_STEP = 5
U0, DU = 1.3, 0.4
TIMES = [0.5 * s for s in range(STEPS)]  # the .pvd's times
POINT1 = [0.0, 4.0, 4.0]
POINT2 = [16.0, 4.0, 4.0]


def values(step):
    x = np.arange(33) * 0.5
    u = np.full(x.shape, U0 + (DU if step >= CHANGE_STEP else 0.0))
    g = np.sin(0.45 * x + 0.3 * step) + 0.04 * x
    # x varies fastest in VTK's point order: tile over y and z.
    return np.tile(u, 81), np.tile(g, 81)


def write(folder):
    """The .vti files (in step order) and the .pvd path."""
    os.makedirs(folder, exist_ok=True)
    files = []
    for step in range(STEPS):
        image = vtkImageData()
        image.SetDimensions(33, 9, 9)
        image.SetSpacing(0.5, 1.0, 1.0)
        u, g = values(step)
        for name, array in (("u", u), ("g", g)):
            vtk_array = numpy_to_vtk(np.ascontiguousarray(array, dtype=np.float64), deep=1)
            vtk_array.SetName(name)
            image.GetPointData().AddArray(vtk_array)
        path = os.path.join(folder, "field_%d.vti" % step)
        writer = vtkXMLImageDataWriter()
        writer.SetFileName(path)
        writer.SetInputData(image)
        writer.Write()
        files.append(path)
    pvd = os.path.join(folder, "field.pvd")
    with open(pvd, "w") as out:
        out.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n')
        for time, path in zip(TIMES, files):
            out.write('<DataSet timestep="%r" part="0" file="%s"/>\n' % (time, os.path.basename(path)))
        out.write("</Collection>\n</VTKFile>\n")
    return files, pvd


def closed_form_cents():
    """C major over two octaves with a custom range [0, 4] and continuous pitch: the key is
    60 + 23 v / 4, so a uniform change DU is 100 * 23 DU / 4 cents."""
    return 100.0 * 23.0 * DU / 4.0
