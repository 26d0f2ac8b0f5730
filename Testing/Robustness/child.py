"""The pvpython side of one robustness case (run by run_case.py): loads the plugin, gives the
case a few helpers and runs its code. The last line, ROBUSTNESS-CASE-OK, says the case ran to
its end; any failed assertion is a Python error (exit status 1).

Helpers: W (this case's scratch folder), image(values, ...) (a vtkImageData source from a numpy
array), fetch(proxy, idx), audio(proxy) (every audio column, asserted finite and within full
scale), modes(ray) (output 2 as numpy arrays), keys_of(proxy) (the MIDIKey array of output 0)."""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData

plugin, helpers, W, name = sys.argv[1:5]
sys.path.insert(0, helpers)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
LoadPlugin(plugin, remote=False, ns=globals())
import cases  # noqa: E402


def fetch(proxy, idx=0):
    return servermanager.Fetch(proxy, idx=idx)


def image(values, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), direction=None, name="f",
          cells=False):
    """values[k, j, i]: point (or cell) data of an image of the matching dimensions."""
    v = np.asarray(values, dtype=np.float64)
    nz, ny, nx = v.shape
    data = vtkImageData()
    if cells:
        data.SetDimensions(nx + 1, ny + 1, nz + 1)
    else:
        data.SetDimensions(nx, ny, nz)
    data.SetSpacing(*spacing)
    data.SetOrigin(*origin)
    if direction is not None:
        data.SetDirectionMatrix(*direction)
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(v.ravel()), deep=1)
    array.SetName(name)
    attributes = data.GetCellData() if cells else data.GetPointData()
    attributes.AddArray(array)
    attributes.SetActiveScalars(name)
    producer = TrivialProducer()
    producer.GetClientSideObject().SetOutput(data)
    producer.UpdatePipeline()
    return producer


def audio(proxy, idx=0):
    table = fetch(proxy, idx)
    columns = {}
    for c in range(table.GetNumberOfColumns()):
        column_name = table.GetColumnName(c)
        array = table.GetColumn(c)
        if column_name == "Time" or array.GetDataType() not in (10, 11):  # VTK_FLOAT, VTK_DOUBLE
            continue
        samples = numpy_support.vtk_to_numpy(array)
        assert np.all(np.isfinite(samples)), "audio column %s has NaN/Inf" % column_name
        peak = float(np.max(np.abs(samples))) if samples.size else 0.0
        assert peak <= 1.0, "audio column %s exceeds full scale: peak %g" % (column_name, peak)
        columns[column_name] = samples
    return columns


def modes(ray):
    table = fetch(ray, 2)
    return {table.GetColumnName(c): numpy_support.vtk_to_numpy(table.GetColumn(c))
            for c in range(table.GetNumberOfColumns()) if table.GetColumnName(c) != "Note"}


def keys_of(proxy, name="MIDIKey"):
    data = fetch(proxy, 0)
    array = data.GetPointData().GetArray(name) or data.GetCellData().GetArray(name)
    assert array is not None, "no %s array in the output" % name
    return numpy_support.vtk_to_numpy(array)


exec(compile(cases.CASES[name]["code"], "case " + name, "exec"), globals())
print("ROBUSTNESS-CASE-OK")
