"""SonicVolume demo: the main job of the README.

Makes a demo field (a small vortex lattice of a type-II superconductor: |psi|^2 of a
triangular lattice of Clem vortex cores, with a slow modulation along z), maps it to notes
with MIDI Field, and writes into OUTDIR (default ./out):
  demo_field.vti       the field
  demo_midi.vti        the field with MIDIKey (1 byte per voxel) and the MIDI_* mapping
                       record (ScaleDegree and Frequency are opt-in, not needed here)
  demo_volume.png      a volume rendering coloured by note, with the piano legend and the
                       scan ray
  demo_ray.wav         the scan ray through the vortex row, sonified (16-bit PCM, 48 kHz)
  demo_ray.mid         the same scan's modes as a Standard MIDI File

Run:  xvfb-run -a pvpython Data/demo.py [OUTDIR]   (with SONICVOLUME_PLUGIN set, or
      --plugin PATH).  setup.sh demo does all of this.
"""
import argparse
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Plugin", "Python"))

from paraview import simple  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
import sonicvolume  # noqa: E402


def demo_field(n=(96, 96, 40), spacing=0.25):
    """|psi|^2 of a triangular vortex lattice (lattice constant 6 xi) as a product of Clem
    core profiles r^2/(r^2 + 2), times 1 - 0.3 cos(2 pi z / Lz) so that the volume varies
    along z. Lengths in units of the coherence length xi."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk

    nx, ny, nz = n
    a = 6.0
    x = np.arange(nx) * spacing
    y = np.arange(ny) * spacing
    X, Y = np.meshgrid(x, y, indexing="ij")
    psi2 = np.ones_like(X)
    for i in range(-1, int(x[-1] / a) + 3):
        for j in range(-1, int(y[-1] / (a * math.sqrt(3) / 2)) + 3):
            cx = i * a + (j % 2) * a / 2
            cy = j * a * math.sqrt(3) / 2
            r2 = (X - cx) ** 2 + (Y - cy) ** 2
            psi2 *= r2 / (r2 + 2.0)
    z = np.arange(nz) * spacing
    modulation = 1.0 - 0.3 * np.cos(2 * math.pi * z / (z[-1] + spacing))
    field = psi2[:, :, None] * modulation[None, None, :]
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(spacing, spacing, spacing)
    # VTK's point order is x fastest: transpose to (z, y, x) before flattening.
    values = numpy_to_vtk(np.ascontiguousarray(field.transpose(2, 1, 0)).ravel().astype(np.float32),
                          deep=1)
    values.SetName("psi2")
    image.GetPointData().SetScalars(values)
    return image


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir", nargs="?", default="out")
    parser.add_argument("--plugin", default=None, help="path of SonicVolume.so")
    args = parser.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    sonicvolume.load_plugin(args.plugin, ns=globals())

    field = simple.TrivialProducer(registrationName="DemoField")
    field.GetClientSideObject().SetOutput(demo_field())
    field.UpdatePipeline()
    SaveData(os.path.join(args.outdir, "demo_field.vti"), proxy=field)

    midi = MIDIField(registrationName="MIDIField", Input=field)
    midi.Scalars = ["POINTS", "psi2"]
    midi.Scale = "Major"
    midi.Octaves = 2
    midi.UpdatePipeline()
    SaveData(os.path.join(args.outdir, "demo_midi.vti"), proxy=midi)

    # A scan ray along the front row of vortex cores (y = 0), at mid height: each core is heard as
    # a dip to the low notes, the superconducting bulk between them as the high ones.
    ray = RaySonification(registrationName="ScanRay", Input=field)
    ray.Scalars = ["POINTS", "psi2"]
    ray.Point1 = [0.0, 0.0, 5.0]
    ray.Point2 = [23.75, 0.0, 5.0]
    ray.TotalDuration = 6.0
    ray.Absorption = 0.02
    SaveData(os.path.join(args.outdir, "demo_ray.wav"), proxy=OutputPort(ray, 0))
    SaveData(os.path.join(args.outdir, "demo_ray.mid"), proxy=OutputPort(ray, 2))

    view = CreateView("RenderView")
    view.ViewSize = [1024, 768]
    view.OrientationAxesVisibility = 0
    view.Background = [0.08, 0.08, 0.1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    display = Show(midi, view)
    display.SetRepresentationType("Volume")
    lut = sonicvolume.apply_piano_legend(midi, view)
    # Vortex cores are the low notes: make them opaque and the superconducting bulk faint.
    keys = [k for k, _ in sonicvolume.piano_annotations(midi)]
    opacity = GetOpacityTransferFunction("MIDIKey")
    opacity.Points = [keys[0] - 0.5, 0.9, 0.5, 0.0,
                      keys[3] + 0.5, 0.25, 0.5, 0.0,
                      keys[-1] + 0.5, 0.01, 0.5, 0.0]
    # The scan ray, drawn as a white tube (its modal segments carry MIDIKey for colouring too).
    ray_display = Show(OutputPort(ray, 1), view)
    ColorBy(ray_display, None)
    ray_display.AmbientColor = ray_display.DiffuseColor = [1.0, 1.0, 1.0]
    ray_display.LineWidth = 5.0
    ray_display.RenderLinesAsTubes = 1
    view.CameraPosition = [12.0, -26.0, 30.0]
    view.CameraFocalPoint = [12.0, 12.0, 5.0]
    view.CameraViewUp = [0.0, 0.5, 0.85]
    view.ResetCamera()
    Render(view)
    png = os.path.join(args.outdir, "demo_volume.png")
    SaveScreenshot(png, view, ImageResolution=[1024, 768])
    print("SonicVolume demo wrote:")
    for name in ("demo_field.vti", "demo_midi.vti", "demo_volume.png", "demo_ray.wav",
                 "demo_ray.mid"):
        path = os.path.join(args.outdir, name)
        print("  %s (%d bytes)" % (path, os.path.getsize(path)))


if __name__ == "__main__":
    main()
