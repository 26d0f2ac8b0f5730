"""The data of the guide's screenshots, written into OUTDIR: the demo lattice of Data/demo.py
(demo_field.vti, tutorials 1-2) and a copy of the four-step alarm series of the GUI tests
(alarm_series.pvd and its steps, tutorial 4). Usage: pvpython --dr make_shot_data.py SOURCE OUTDIR"""
import glob
import os
import shutil
import sys

source, outdir = sys.argv[1], sys.argv[2]
os.makedirs(outdir, exist_ok=True)
sys.path.insert(0, os.path.join(source, "Data"))
import demo  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter  # noqa: E402

writer = vtkXMLImageDataWriter()
writer.SetInputData(demo.demo_field())
writer.SetFileName(os.path.join(outdir, "demo_field.vti"))
if not writer.Write():
    sys.exit("could not write demo_field.vti")
for path in glob.glob(os.path.join(source, "Testing", "GUI", "Data", "alarm_series*")):
    target = os.path.join(outdir, os.path.basename(path))
    if os.path.isdir(path):
        shutil.rmtree(target, ignore_errors=True)
        shutil.copytree(path, target)
    else:
        shutil.copy(path, target)
print("shot data in", outdir)
