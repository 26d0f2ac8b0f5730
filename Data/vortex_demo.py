"""SonicVolume superconductor demo: the scenario of the paper's Figs. 6-7.

A triangular Abrikosov vortex lattice (lowest Landau level, b = 0.5, extruded along z) with
one vortex displaced by delta = (0.12, 0.06) xi (3.5% of the lattice constant) is shipped as Data/vortex_field.vti (made by
the Vortex Lattice source; --regenerate remakes it, with the true positions in
Data/vortex_truth.vtp). The demo
  - takes the middle z slice and maps it to notes (MIDI Field, C major, two octaves) with the
    piano legend;
  - finds the vortices (Vortex Detection): the ROI around each core, the Delaunay bonds and the
    suggested scan-ray pairs (a bond and the bond rotated by 60 degrees about its vortex);
  - casts 24 parallel rays across the slice (Ray Sonification: the sound matrix);
  - probes two pairs with Symmetry Probe (continuous pitch, Left = ray A, Right = ray B): a
    symmetric pair far from the defect and the displaced pair centred on it;
and writes into OUTDIR (default ./out):
  vortex_fig7.png         the slice with the ROI, the vortices, the suggested rays, the two pairs
  vortex_fig6.png         the parallel rays over the slice and the sound matrix, piano legend
  vortex_cents.png        cents between ray A and ray B against time, for both pairs
  vortex_symmetric_pair.wav, vortex_displaced_pair.wav   stereo pairs (L = A, R = B)
  vortex_symmetric_mix.wav, vortex_displaced_mix.wav     mono mixes (the detuning beats)
  vortex_sound_matrix.wav the first parallel ray
  vortex_demo.pvsm        the ParaView state of the whole scene (with --state, default on)
  fig6-colour-check.mp4, fig7-scan.mp4   videos with sound (Data/demo_videos.py; --no-video
                          skips them)
With --data-out DIR the pictures, the pair sounds and the state are also copied into DIR
(Data/ for the README).

Run:  xvfb-run -a -s "-screen 0 1280x1024x24" pvpython Data/vortex_demo.py [OUTDIR] --plugin PATH
"""
import argparse
import os
import re
import shutil
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Plugin", "Python"))
sys.path.insert(0, HERE)

from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402
import sonicvolume  # noqa: E402

FIELD = os.path.join(HERE, "vortex_field.vti")
TRUTH = os.path.join(HERE, "vortex_truth.vtp")
DISPLACEMENT = [0.12, 0.06]


def make_field():
    """The shipped field: 8 x 8 unit cells (64 vortices, 64 flux quanta), 24 points per cell side,
    4 layers, float precision, zlib-compressed."""
    source = VortexLattice(registrationName="Generator", MagneticField=0.5, UnitCells=[8, 8],
                           PointsPerCell=[24, 24], NumberOfLayers=4, Displacement=DISPLACEMENT,
                           DoublePrecision=0)
    source.UpdatePipeline()
    SaveData(FIELD, proxy=OutputPort(source, 0), CompressorType="ZLib", CompressionLevel="9")
    SaveData(TRUTH, proxy=OutputPort(source, 1), CompressorType="ZLib", CompressionLevel="9")
    Delete(source)


def dark_view(size):
    view = CreateView("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [0.08, 0.08, 0.1]
    view.CameraParallelProjection = 1
    return view


def solid(display, rgb):
    """A display in one colour (no array colouring)."""
    display.ColorArrayName = ["POINTS", ""]
    display.AmbientColor = display.DiffuseColor = rgb


def lift(display, dz=0.05):
    """Draw an overlay just above the slice (towards the camera), so it is not hidden in it."""
    # ParaView 5.13 renamed the representation's Position to Translation.
    name = "Translation" if display.GetProperty("Translation") is not None else "Position"
    setattr(display, name, [0.0, 0.0, dz])


def top_camera(view, bounds, zoom=1.0):
    cx, cy = 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3])
    view.CameraFocalPoint = [cx, cy, 0.0]
    view.CameraPosition = [cx, cy, 100.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelScale = 0.55 * max(bounds[1] - bounds[0], bounds[3] - bounds[2]) / zoom


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir", nargs="?", default="out")
    parser.add_argument("--plugin", default=None, help="path of SonicVolume.so")
    parser.add_argument("--regenerate", action="store_true", help="remake Data/vortex_field.vti")
    parser.add_argument("--data-out", default=None, help="also copy pictures, sounds, state here")
    parser.add_argument("--no-state", action="store_true", help="do not write the .pvsm state")
    parser.add_argument("--no-video", action="store_true", help="skip the Fig. 6 and 7 videos")
    args = parser.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    sonicvolume.load_plugin(args.plugin, ns=globals())
    if args.regenerate or not os.path.exists(FIELD):
        make_field()

    # The field, its middle layer, and the layer's notes.
    field = XMLImageDataReader(registrationName="VortexField", FileName=[FIELD])
    field.UpdatePipeline()
    extent = field.GetDataInformation().GetExtent()
    layer = (extent[4] + extent[5]) // 2
    slice_ = ExtractSubset(registrationName="Slice", Input=field)
    slice_.VOI = [extent[0], extent[1], extent[2], extent[3], layer, layer]
    slice_.UpdatePipeline()
    bounds = slice_.GetDataInformation().GetBounds()
    midi = MIDIField(registrationName="Notes", Input=slice_, Scalars=["POINTS", "psi2"], Scale="Major",
                     Octaves=2, TonicKey=60)
    midi.UpdatePipeline()

    # Vortices, ROI, bonds and the suggested pairs.
    detection = VortexDetection(registrationName="Detection", Input=slice_)
    detection.OrderParameter = ["POINTS", "psi"]
    detection.ROIRadius = 0.3
    detection.MaximumNumberOfPairs = 96
    detection.UpdatePipeline()
    vortices = dsa.WrapDataObject(servermanager.Fetch(detection, idx=0))
    rays = dsa.WrapDataObject(servermanager.Fetch(detection, idx=2))
    positions = np.asarray(vortices.Points)[:, :2]
    # The displaced vortex, from the shipped truth; pair 0 is centred on the vortex nearest the
    # data's centre, which is it. The symmetric pair: the one whose rays stay farthest from it.
    truth = XMLPolyDataReader(registrationName="TrueVortices", FileName=[TRUTH])
    truth_data = dsa.WrapDataObject(servermanager.Fetch(truth))
    moved = np.linalg.norm(np.asarray(truth_data.PointData["Displacement"])[:, :2], axis=1) > 0
    defect = np.asarray(truth_data.Points)[moved][0, :2]
    Delete(truth)
    centres = np.asarray(rays.CellData["CentreVortex"])[::2]
    displaced_pair = int(np.argmin(np.linalg.norm(positions[centres] - defect, axis=1)))
    ends = np.asarray(rays.Points)[:, :2].reshape(-1, 2, 2)  # ray, end, xy

    def segment_distance(p, s):
        d = s[1] - s[0]
        t = np.clip(np.dot(p - s[0], d) / np.dot(d, d), 0.0, 1.0)
        return np.linalg.norm(s[0] + t * d - p)

    clearance = [min(segment_distance(defect, ends[2 * k]), segment_distance(defect, ends[2 * k + 1]))
                 for k in range(len(centres))]
    symmetric_pair = int(np.argmax(clearance))
    print("defect at (%.2f, %.2f); displaced pair %d, symmetric pair %d (%.2f xi from the defect)"
          % (defect[0], defect[1], displaced_pair, symmetric_pair, clearance[symmetric_pair]))

    probes = {}
    for name, index in (("SymmetricPair", symmetric_pair), ("DisplacedPair", displaced_pair)):
        probe = SymmetryProbe(registrationName=name, Input=slice_, Pairs=OutputPort(detection, 2))
        probe.Scalars = ["POINTS", "psi2"]
        probe.RayMode = "From Pairs"
        probe.PairIndex = index
        probe.TotalDuration = 2.5
        probe.SampleRate = 44100
        probe.UpdatePipeline()
        probe.UpdatePropertyInformation()
        probes[name] = probe
        stem = "vortex_symmetric" if name == "SymmetricPair" else "vortex_displaced"
        SaveData(os.path.join(args.outdir, stem + "_pair.wav"), proxy=OutputPort(probe, 0))
        probe.PlayMode = "Mixed"
        SaveData(os.path.join(args.outdir, stem + "_mix.wav"), proxy=OutputPort(probe, 0))
        probe.PlayMode = "Pair"
        probe.UpdatePipeline()
        print("%s (pair %d): %s" % (name, index, probe.GetPropertyValue("Summary")))

    # The sound matrix: 24 parallel rays along x, swept over the slice in y.
    margin = 0.02 * (bounds[3] - bounds[2])
    matrix = RaySonification(registrationName="SoundMatrix", Input=slice_)
    matrix.Scalars = ["POINTS", "psi2"]
    matrix.Scale = "Major"
    matrix.Octaves = 2
    matrix.Point1 = [bounds[0], bounds[2] + margin, bounds[4]]
    matrix.Point2 = [bounds[1], bounds[2] + margin, bounds[4]]
    matrix.NumberOfRays = 24
    matrix.SweepVector = [0.0, bounds[3] - bounds[2] - 2 * margin, 0.0]
    matrix.MatrixColumns = 256
    matrix.TotalDuration = 6.0
    matrix.UpdatePipeline()
    SaveData(os.path.join(args.outdir, "vortex_sound_matrix.wav"), proxy=OutputPort(matrix, 0))

    # --- Fig. 7: the slice with the ROI, the vortices and the suggested directions ----------
    view = dark_view([900, 900])
    # In a layout of its own, so that the saved state shows it in the GUI as a tab beside Fig6.
    AssignViewToLayout(view=view, layout=CreateLayout("Fig7"), hint=0)
    midi_display = Show(midi, view)
    midi_display.SetRepresentationType("Slice")
    sonicvolume.apply_piano_legend(midi, view)
    roi_outline = Contour(registrationName="ROIOutline", Input=OutputPort(detection, 1))
    roi_outline.ContourBy = ["POINTS", "ROI"]
    roi_outline.Isosurfaces = [0.5]
    roi_display = Show(roi_outline, view)
    solid(roi_display, [1.0, 1.0, 1.0])
    lift(roi_display)
    roi_display.LineWidth = 2.0
    vortex_display = Show(OutputPort(detection, 0), view)
    solid(vortex_display, [0.05, 0.05, 0.05])
    lift(vortex_display, 0.1)
    vortex_display.SetRepresentationType("Points")
    vortex_display.PointSize = 7.0
    vortex_display.RenderPointsAsSpheres = 0
    rays_display = Show(OutputPort(detection, 2), view)
    solid(rays_display, [0.9, 0.9, 0.9])
    lift(rays_display)
    rays_display.Opacity = 0.6
    rays_display.LineWidth = 1.0
    for name, rgb in (("SymmetricPair", [0.2, 1.0, 0.3]), ("DisplacedPair", [1.0, 0.25, 0.2])):
        d = Show(OutputPort(probes[name], 3), view)
        solid(d, rgb)
        lift(d, 0.15)
        # Wide lines, not tubes: VTK 9.3 (ParaView 5.13) draws line tubes behind the opaque
        # slice whatever their translation; lines are drawn over it on both versions.
        d.LineWidth = 6.0
    top_camera(view, bounds)
    Render(view)
    SaveScreenshot(os.path.join(args.outdir, "vortex_fig7.png"), view, ImageResolution=[900, 900])

    # --- Fig. 6c/d: the parallel rays over the slice, and the sound matrix --------------------
    layout = CreateLayout("Fig6")
    left = dark_view([800, 700])
    right = dark_view([800, 700])
    AssignViewToLayout(view=left, layout=layout, hint=0)
    layout.SplitHorizontal(0, 0.5)
    layout.AssignView(2, right)
    slice_display = Show(midi, left)
    slice_display.SetRepresentationType("Slice")
    ColorBy(slice_display, ("POINTS", "MIDIKey"))
    slice_display.Opacity = 0.45
    segments = Show(OutputPort(matrix, 1), left)
    ColorBy(segments, ("CELLS", "MIDIKey"))
    segments.LineWidth = 4.0
    segments.RenderLinesAsTubes = 1
    lift(segments)
    top_camera(left, bounds)
    matrix_display = Show(OutputPort(matrix, 3), right)
    ColorBy(matrix_display, ("POINTS", "MIDIKey"))
    matrix_display.SetRepresentationType("Slice")
    matrix_display.MapScalars = 1
    midi_lut = GetColorTransferFunction("MIDIKey")
    matrix_display.LookupTable = midi_lut
    matrix_display.SetScalarBarVisibility(right, True)
    bar = GetScalarBar(midi_lut, right)
    bar.Title = "Note"
    bar.ComponentTitle = ""
    bar.DrawTickLabels = 0
    bar.DrawTickMarks = 0
    bar.AddRangeLabels = 0
    bar.DrawAnnotations = 1
    right.ResetCamera()
    mb = servermanager.Fetch(matrix, idx=3).GetBounds()
    top_camera(right, mb, zoom=1.0)
    Render(left)
    Render(right)
    SaveScreenshot(os.path.join(args.outdir, "vortex_fig6.png"), layout, ImageResolution=[1600, 700])

    # --- cents between the two rays of each pair, against time ----------------------------------
    chart_layout = CreateLayout("Cents")
    chart = CreateView("XYChartView")
    AssignViewToLayout(view=chart, layout=chart_layout, hint=0)
    chart.ViewSize = [900, 400]
    chart.LeftAxisTitle = "cents (ray B - ray A)"
    chart.BottomAxisTitle = "time (s)"
    for name, rgb in (("SymmetricPair", ["0.1", "0.7", "0.2"]), ("DisplacedPair", ["0.85", "0.15", "0.1"])):
        d = Show(OutputPort(probes[name], 1), chart)
        d.UseIndexForXAxis = 0
        d.XArrayName = "Time"
        d.SeriesVisibility = ["Cents"]
        d.SeriesLabel = ["Cents", name]
        d.SeriesColor = ["Cents"] + rgb
        d.SeriesLineThickness = ["Cents", "3"]
    Render(chart)
    SaveScreenshot(os.path.join(args.outdir, "vortex_cents.png"), chart_layout, ImageResolution=[900, 400])

    SetActiveView(view)
    written = ["vortex_fig7.png", "vortex_fig6.png", "vortex_cents.png", "vortex_symmetric_pair.wav",
               "vortex_displaced_pair.wav", "vortex_symmetric_mix.wav", "vortex_displaced_mix.wav",
               "vortex_sound_matrix.wav"]
    if not args.no_state:
        state = os.path.join(args.outdir, "vortex_demo.pvsm")
        SaveState(state)
        # The field's path relative to the repository root, so the state travels with Data/
        # (load it from the repository root, or with LoadState(..., data_directory="Data")).
        with open(state) as f:
            text = f.read()
        text = re.sub(re.escape(FIELD), "Data/vortex_field.vti", text)
        with open(state, "w") as f:
            f.write(text)
        written.append("vortex_demo.pvsm")
    # The videos last: their scenes are not part of the saved state.
    videos = []
    if not args.no_video:
        import demo_videos
        print("videos:")
        videos = [demo_videos.fig6_video(globals(), midi, slice_, defect[1], args.outdir),
                  demo_videos.fig7_video(globals(), midi, slice_, roi_outline, probes["DisplacedPair"],
                                         args.outdir)]

    print("SonicVolume vortex demo wrote:")
    for name in written:
        path = os.path.join(args.outdir, name)
        print("  %s (%d bytes)" % (path, os.path.getsize(path)))
        if args.data_out and name != "vortex_sound_matrix.wav":
            shutil.copy(path, os.path.join(args.data_out, name))


if __name__ == "__main__":
    main()
