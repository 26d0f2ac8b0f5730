"""Writes ramp.vti: f = x on a 15 x 15 x 15 grid of unit spacing from the origin, for the GUI
test of listening at the pointer. Its range 0..14 over C major's two octaves gives degrees one
unit wide: the value v has degree floor(v) (13 for v = 14), so the note under the pointer is
known in closed form from the point's x, and trilinear interpolation of f = x is exact.
Usage: pvpython make_ramp.py OUT.vti"""
import sys

from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

n = 15
image = vtkImageData()
image.SetDimensions(n, n, n)
values = vtkFloatArray()
values.SetName("f")
values.SetNumberOfTuples(n * n * n)
for k in range(n):
    for j in range(n):
        for i in range(n):
            values.SetValue(i + n * (j + n * k), float(i))
image.GetPointData().SetScalars(values)
writer = vtkXMLImageDataWriter()
writer.SetFileName(sys.argv[1])
writer.SetInputData(image)
writer.Write()
