"""Writes planted.vti: a 24 x 24 field for the GUI query test. Values are scale degrees of
C major over two octaves (data range 0..13, so value n maps to degree n): the background is
2 (E4); along y in the columns x = 5 and 6 the pattern C5 E5 G5 (degrees 7, 9, 11) is planted
as runs of three voxels at y = 3..11. One voxel of 0 and one of 13 fix the range.
Usage: pvpython make_planted.py OUT.vti"""
import sys

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

n = 24
image = vtkImageData()
image.SetDimensions(n, n, 1)
values = vtkFloatArray()
values.SetName("field")
values.SetNumberOfTuples(n * n)
for j in range(n):
    for i in range(n):
        v = 2.0
        if i in (5, 6) and 3 <= j <= 11:
            v = (7.0, 9.0, 11.0)[(j - 3) // 3]
        values.SetValue(i + n * j, v)
values.SetValue(n * n - 1, 13.0)  # (23, 23)
values.SetValue(n - 1, 0.0)       # (23, 0)
image.GetPointData().SetScalars(values)
writer = vtkXMLImageDataWriter()
writer.SetFileName(sys.argv[1])
writer.SetInputData(image)
writer.Write()
