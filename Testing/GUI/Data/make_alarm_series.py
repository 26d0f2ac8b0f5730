"""Writes alarm_series.pvd and alarm_series_<n>.vti: four time steps (t = 10, 20, 30, 40) of
a 9 x 9 x 9 field for the GUI alarm tests, with one known alarm. Steps 0 and 1 are the ramp
f = (x + y + z) / 3 over the unit cube; steps 2 and 3 hold f = 0.95 in the middle third of
the cube (1/3 < f < 2/3), so the ray along the data's diagonal hears one high note there
instead of the middle of the scale from step 2 on (other notes, fewer modes). Against the previous step only step 2 changes: the one alarm is t = 30.
Every step keeps f = 0 and f = 1 at the corners, so the mapped range, and the notes outside
the middle, stay the same. Usage: pvpython make_alarm_series.py OUT_DIR"""
import os
import sys

from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

out = sys.argv[1]
n = 9
times = (10.0, 20.0, 30.0, 40.0)
datasets = []
for step, time in enumerate(times):
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetSpacing(1.0 / (n - 1), 1.0 / (n - 1), 1.0 / (n - 1))
    values = vtkFloatArray()
    values.SetName("field")
    values.SetNumberOfTuples(n * n * n)
    for k in range(n):
        for j in range(n):
            for i in range(n):
                f = (i + j + k) / (3.0 * (n - 1))
                if step >= 2 and 1.0 / 3.0 < f < 2.0 / 3.0:
                    f = 0.95
                values.SetValue(i + n * (j + n * k), f)
    image.GetPointData().SetScalars(values)
    name = "alarm_series_%d.vti" % step
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(os.path.join(out, name))
    writer.SetInputData(image)
    writer.Write()
    datasets.append('    <DataSet timestep="%g" part="0" file="%s"/>' % (time, name))
with open(os.path.join(out, "alarm_series.pvd"), "w") as pvd:
    pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
    pvd.write("\n".join(datasets) + "\n  </Collection>\n</VTKFile>\n")
