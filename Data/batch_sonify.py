"""Batch sonification with pvbatch, serial or under MPI (the user's guide, tutorial 5).

Reads the shipped vortex field (Data/vortex_field.vti), casts 16 parallel scan rays across its
middle layer (Ray Sonification: one audio of the first ray, the sound matrix of all 16), and
writes into OUTDIR:
  batch_rays.wav            the first ray's audio (16-bit PCM)
  batch_rays.mid            the modes of every ray, one MIDI track per ray
  t5_batch_result.pvsm      a ParaView state of the scene: open it in the GUI (--state)
Under MPI every rank reads and marches its piece and rank 0 gathers the modal areas, so the
files equal a serial run's.

Run:  pvbatch Data/batch_sonify.py OUTDIR --plugin PATH
      mpiexec -np 4 pvbatch --mpi Data/batch_sonify.py OUTDIR --plugin PATH
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Plugin", "Python"))

from paraview.simple import *  # noqa: E402,F401,F403
import sonicvolume  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir")
    parser.add_argument("--plugin", default=None, help="SonicVolume.so (default: $SONICVOLUME_PLUGIN)")
    args = parser.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    sonicvolume.load_plugin(args.plugin, ns=globals())

    field = XMLImageDataReader(registrationName="VortexField",
                               FileName=[os.path.join(HERE, "vortex_field.vti")])
    field.UpdatePipeline()
    x0, x1, y0, y1, z0, z1 = field.GetDataInformation().GetBounds()
    z = 0.5 * (z0 + z1)
    rays = RaySonification(registrationName="BatchRays", Input=field, Scalars=["POINTS", "psi2"],
                           Point1=[x0, y0 + 0.05 * (y1 - y0), z], Point2=[x1, y0 + 0.05 * (y1 - y0), z],
                           NumberOfRays=16, SweepVector=[0.0, 0.9 * (y1 - y0), 0.0],
                           TotalDuration=4.0)
    SaveData(os.path.join(args.outdir, "batch_rays.wav"), proxy=OutputPort(rays, 0))
    SaveData(os.path.join(args.outdir, "batch_rays.mid"), proxy=OutputPort(rays, 2))

    # A view in a layout of its own, so that the GUI shows it when it loads the state.
    view = CreateView("RenderView")
    AssignViewToLayout(view=view, layout=CreateLayout("Batch"), hint=0)
    layer = Show(field, view)
    layer.SetRepresentationType("Slice")
    ColorBy(layer, ("POINTS", "psi2"))
    segments = Show(OutputPort(rays, 1), view)
    ColorBy(segments, ("CELLS", "MIDIKey"))
    segments.LineWidth = 3.0
    view.CameraPosition = [0.5 * (x0 + x1), 0.5 * (y0 + y1), z + 100.0]
    view.CameraFocalPoint = [0.5 * (x0 + x1), 0.5 * (y0 + y1), z]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera()
    SaveState(os.path.join(args.outdir, "t5_batch_result.pvsm"))
    print("batch_sonify wrote %s: batch_rays.wav, batch_rays.mid, t5_batch_result.pvsm"
          % args.outdir)


if __name__ == "__main__":
    main()
