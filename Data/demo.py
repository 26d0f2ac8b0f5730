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
  fig5-query.mp4       a video with sound of the query and a ray through two cores
                       (Data/demo_videos.py; --no-video skips it)
  demo_fig5.png        the paper's Fig. 5: a Note Pattern Query along y for the notes a scan
                       hears as it descends into a vortex core (E4 D4 C4), a) the pattern on a
                       piano strip, b) the matched voxels over the field's bottom slice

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
sys.path.insert(0, HERE)

from paraview import simple  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
import sonicvolume  # noqa: E402


LATTICE_CONSTANT = 6.0  # in coherence lengths


def core_centres(x_max, y_max, a=LATTICE_CONSTANT):
    """(x, y) of the vortex cores of the demo's triangular lattice that shape [0, x_max] x
    [0, y_max], including the ring just outside it."""
    centres = []
    for i in range(-1, int(x_max / a) + 3):
        for j in range(-1, int(y_max / (a * math.sqrt(3) / 2)) + 3):
            centres.append((i * a + (j % 2) * a / 2, j * a * math.sqrt(3) / 2))
    return centres


def demo_field(n=(96, 96, 40), spacing=0.25):
    """|psi|^2 of a triangular vortex lattice (lattice constant 6 xi) as a product of Clem
    core profiles r^2/(r^2 + 2), times 1 - 0.3 cos(2 pi z / Lz) so that the volume varies
    along z. Lengths in units of the coherence length xi."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk

    nx, ny, nz = n
    x = np.arange(nx) * spacing
    y = np.arange(ny) * spacing
    X, Y = np.meshgrid(x, y, indexing="ij")
    psi2 = np.ones_like(X)
    for cx, cy in core_centres(x[-1], y[-1]):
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


# Fig. 5 of the paper: a pattern played on the keyboard (a) and the field areas that sound it
# along y (b). A y-scan through the demo lattice hears each vortex core as a descent through
# the lowest notes of the scale to the tonic C4 (|psi|^2 ~ 0 on the core's axis) and a climb
# back out, e.g. "... G4 F4 E4 D4 C4 D4 E4 ..." (the MIDIKey runs along any x through a core).
# The pattern is the last three notes of that descent, E4 D4 C4. Tolerance 1: the core's edge
# is steep, and a scan sampled every 0.25 xi sometimes jumps from F4 (a semitone above E4 in C
# major) straight to D4; with the tolerance every core is found at every height, without it
# 101 of the 640 (core, height) pairs are lost to that sampling. The climb out (C4 D4 E4) is
# another pattern, so the highlight runs from the -y side into each core, not out of it.
FIG5_PATTERN = "E4 D4 C4"
FIG5_TOLERANCE = 1
HIGHLIGHT = [1.0, 0.15, 0.85]  # magenta: not a colour of the piano legend's blue-to-red ramp


def check_fig5_matches(query, midi, nz):
    """Checks the query against the lattice it searched, not against a stored count: every
    match ends in a vortex core (within 1 xi of a core's axis: the C4 area's radius is under
    0.5 xi), every core a y-scan can descend into (axis inside the data and not on the y = 0
    edge, where the scans start) is found at every height, and no C4 area entered along y ends
    two matches. So the count is at least cores x heights and at most the number of C4 areas
    entered along y (counted here from MIDIKey). Returns those numbers."""
    from paraview import servermanager
    from vtkmodules.util.numpy_support import vtk_to_numpy
    table = servermanager.Fetch(query, idx=1)
    n = table.GetNumberOfRows()
    if n == 0:
        raise RuntimeError("the Fig. 5 query found no match")
    ends = np.array([table.GetColumnByName("End").GetTuple3(r) for r in range(n)]).reshape(-1, 3)
    image = servermanager.Fetch(midi)
    x0, x1, y0, y1, z0, z1 = image.GetBounds()
    nx, ny, _ = image.GetDimensions()
    centres = np.array(core_centres(x1, y1))
    d = np.hypot(ends[:, None, 0] - centres[None, :, 0], ends[:, None, 1] - centres[None, :, 1])
    nearest = d.argmin(axis=1)
    far = d.min(axis=1) > 1.0
    if far.any():
        raise RuntimeError("%d of %d matches of %s do not end in a vortex core"
                           % (far.sum(), n, FIG5_PATTERN))
    heights = np.round((ends[:, 2] - z0) / ((z1 - z0) / (nz - 1))).astype(int)
    found = set(zip(nearest.tolist(), heights.tolist()))
    inside = [i for i, (cx, cy) in enumerate(centres) if x0 <= cx <= x1 and y0 < cy <= y1]
    missed = [(i, z) for i in inside for z in range(nz) if (i, z) not in found]
    if missed:
        raise RuntimeError("%s missed %d of the %d (core, height) pairs"
                           % (FIG5_PATTERN, len(missed), len(inside) * nz))
    keys = vtk_to_numpy(image.GetPointData().GetArray("MIDIKey")).reshape(nz, ny, nx)
    tonic = keys.min()
    entered = int(((keys[:, 1:, :] == tonic) & (keys[:, :-1, :] != tonic)).sum())
    if not len(inside) * nz <= n <= entered:
        raise RuntimeError("%d matches, outside [%d, %d]" % (n, len(inside) * nz, entered))
    return {"matches": n, "cores": len(inside), "heights": nz, "entered": entered}


def piano_strip(keys, pattern_keys, width=1.0, height=4.0):
    """A keyboard of the mapping's notes (paper Fig. 5a) as coloured polygons: the pattern's
    keys pressed (highlight colour, numbered in the order they are played), white keys labelled
    with their note names."""
    from vtkmodules.vtkCommonCore import vtkPoints, vtkUnsignedCharArray
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
    from vtkmodules.vtkRenderingFreeType import vtkVectorText

    parts = vtkAppendPolyData()

    def add(poly, rgb):
        colours = vtkUnsignedCharArray()
        colours.SetName("rgb")
        colours.SetNumberOfComponents(3)
        for _ in range(poly.GetNumberOfCells()):
            colours.InsertNextTuple3(*[int(255 * c) for c in rgb])
        poly.GetCellData().SetScalars(colours)
        parts.AddInputData(poly)

    def rect(x, y, w, h, z, rgb):
        pts = vtkPoints()
        for px, py in ((x, y), (x + w, y), (x + w, y + h), (x, y + h)):
            pts.InsertNextPoint(px, py, z)
        cells = vtkCellArray()
        cells.InsertNextCell(4, [0, 1, 2, 3])
        poly = vtkPolyData()
        poly.SetPoints(pts)
        poly.SetPolys(cells)
        add(poly, rgb)

    def text(label, x, y, size, z, rgb):
        source = vtkVectorText()
        source.SetText(label)
        source.Update()
        b = source.GetOutput().GetBounds()
        t = vtkTransform()
        t.Translate(x - size * (b[0] + b[1]) / 2, y, z)
        t.Scale(size, size, 1)
        move = vtkTransformPolyDataFilter()
        move.SetTransform(t)
        move.SetInputConnection(source.GetOutputPort())
        move.Update()
        poly = vtkPolyData()
        poly.DeepCopy(move.GetOutput())
        add(poly, rgb)

    order = {k: i + 1 for i, k in enumerate(pattern_keys)}
    lo = keys[0] - keys[0] % 12
    white = [k for k in range(lo, keys[-1] + 1) if (k % 12) in (0, 2, 4, 5, 7, 9, 11)]
    for i, k in enumerate(white):
        pressed = k in order
        rect(i * width + 0.04, 0.0, width - 0.08, height, 0.0,
             HIGHLIGHT if pressed else [0.93, 0.93, 0.9])
        text(sonicvolume.key_name(k), (i + 0.5) * width, 0.3, 0.33, 0.02,
             [1, 1, 1] if pressed else [0.15, 0.15, 0.15])
        if pressed:
            text(str(order[k]), (i + 0.5) * width, 1.3, 0.6, 0.02, [1, 1, 1])
        if (k % 12) in (0, 2, 5, 7, 9) and k + 1 <= keys[-1]:  # a black key to its right
            black_pressed = (k + 1) in order
            rect((i + 0.68) * width, height * 0.38, 0.64 * width, height * 0.62, 0.01,
                 HIGHLIGHT if black_pressed else [0.08, 0.08, 0.08])
    parts.Update()
    return parts.GetOutput()


def scan_arrow(x, y0, y1, z, label="scan along y"):
    """An arrow from (x, y0, z) to (x, y1, z) with its label beside it, in the z plane."""
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
    from vtkmodules.vtkFiltersSources import vtkArrowSource
    from vtkmodules.vtkRenderingFreeType import vtkVectorText

    length = y1 - y0
    parts = vtkAppendPolyData()
    for source, place in ((vtkArrowSource(), lambda t: (t.Translate(x, y0, z), t.RotateZ(90),
                                                         t.Scale(length, length, length))),
                          (vtkVectorText(), lambda t: (t.Translate(x - 0.8, y0, z), t.RotateZ(90),
                                                        t.Scale(0.8, 0.8, 0.8)))):
        if isinstance(source, vtkVectorText):
            source.SetText(label)
        else:
            source.SetShaftRadius(0.02)
            source.SetTipRadius(0.06)
        t = vtkTransform()
        place(t)
        move = vtkTransformPolyDataFilter()
        move.SetTransform(t)
        move.SetInputConnection(source.GetOutputPort())
        parts.AddInputConnection(move.GetOutputPort())
    parts.Update()
    return parts.GetOutput()


def fig5(midi, outdir):
    """Note Pattern Query along y on the MIDI Field output, rendered like the paper's Fig. 5:
    the matched voxels as a magenta surface over the field's bottom slice, coloured by note,
    with the pattern on a piano strip above. Returns check_fig5_matches' numbers."""
    query = NotePatternQuery(registrationName="Fig5Query", Input=midi)
    query.Scalars = ["POINTS", "MIDIKey"]
    query.ScanDirection = "Y"
    query.Pattern = FIG5_PATTERN
    query.MatchMode = "Exact"
    query.Tolerance = FIG5_TOLERANCE
    query.UpdatePipeline()
    query.UpdatePropertyInformation()
    info = midi.GetDataInformation()
    extent = info.GetExtent()
    found = check_fig5_matches(query, midi, extent[5] - extent[4] + 1)

    view = dark_view([1024, 614])
    # The field: its bottom slice (z = 0) coloured by note with the piano legend, translucent.
    bottom = Show(midi, view)
    bottom.SetRepresentationType("Slice")
    bottom.SliceMode = "XY Plane"
    bottom.Slice = 0
    sonicvolume.apply_piano_legend(midi, view)
    bottom.Opacity = 0.8
    Show(Outline(Input=midi), view).DiffuseColor = [0.6, 0.6, 0.65]

    # The matched voxels (PatternMatch > 0) as one surface: the match ids differ, so contour a
    # 0/1 copy of them.
    matched = Calculator(registrationName="Fig5Matched", Input=query)
    matched.ResultArrayName = "Matched"
    matched.Function = "min(PatternMatch, 1)"
    surface = Contour(registrationName="Fig5Surface", Input=matched)
    surface.ContourBy = ["POINTS", "Matched"]
    surface.Isosurfaces = [0.5]
    surface.ComputeScalars = 0
    surface_display = Show(surface, view)
    surface_display.ColorArrayName = ["POINTS", ""]
    surface_display.AmbientColor = surface_display.DiffuseColor = HIGHLIGHT
    surface_display.Ambient = 0.3
    surface_display.Specular = 0.3
    arrow = simple.TrivialProducer(registrationName="Fig5ScanArrow")
    bounds = info.GetBounds()
    arrow.GetClientSideObject().SetOutput(scan_arrow(bounds[0] - 2.0, bounds[2],
                                                     bounds[2] + 10.0, bounds[4]))
    arrow_display = Show(arrow, view)
    arrow_display.ColorArrayName = ["POINTS", ""]
    arrow_display.AmbientColor = arrow_display.DiffuseColor = [1.0, 1.0, 1.0]

    title = Text(registrationName="Fig5Title")
    title.Text = ("b) Note Pattern Query along y: %s, Exact, Tolerance %d\n"
                  "%d matches (magenta): all %d vortex cores a y-scan descends into,\n"
                  "at every height; the field's bottom slice coloured by note"
                  % (FIG5_PATTERN, FIG5_TOLERANCE, found["matches"], found["cores"]))
    title_display = Show(title, view)
    title_display.WindowLocation = "Upper Left Corner"
    title_display.FontSize = 20
    view.CameraPosition = [11.0, -16.0, 36.0]
    view.CameraFocalPoint = [11.0, 11.0, 3.0]
    view.CameraViewUp = [0.0, 0.77, 0.63]
    view.ResetCamera()
    view.GetActiveCamera().Dolly(1.2)

    # a) the pattern on a keyboard of the mapping's notes.
    keys = [k for k, _ in sonicvolume.piano_annotations(midi)]
    pattern_keys = [int(k) for k in query.GetPropertyValue("PatternKeys").split()]
    piano = simple.TrivialProducer(registrationName="Fig5Piano")
    piano.GetClientSideObject().SetOutput(piano_strip(keys, pattern_keys))
    piano_view = CreateView("RenderView")
    piano_view.ViewSize = [1024, 154]
    piano_view.OrientationAxesVisibility = 0
    piano_view.Background = [0.08, 0.08, 0.1]
    try:
        piano_view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    piano_display = Show(piano, piano_view)
    ColorBy(piano_display, ("CELLS", "rgb"))
    piano_display.MapScalars = 0
    piano_display.Ambient = 1.0
    piano_display.Diffuse = 0.0
    label = Text(registrationName="Fig5PianoLabel")
    label.Text = "a) the pattern on the keyboard:\n%s (1, 2, 3), \u00b1%d semitone" % (
        FIG5_PATTERN, FIG5_TOLERANCE)
    label_display = Show(label, piano_view)
    label_display.WindowLocation = "Upper Left Corner"
    label_display.FontSize = 20
    piano_view.CameraParallelProjection = 1
    # The keyboard (14 keys wide) right of the label: the view is 30 keys wide.
    piano_view.CameraPosition = [4.5, 2.0, 10.0]
    piano_view.CameraFocalPoint = [4.5, 2.0, 0.0]
    piano_view.CameraViewUp = [0.0, 1.0, 0.0]
    piano_view.CameraParallelScale = 2.3

    layout = CreateLayout("Fig5")
    layout.SetSize(1024, 768)
    layout.SplitVertical(0, 0.2)
    layout.AssignView(1, piano_view)
    layout.AssignView(2, view)
    Render(view)
    Render(piano_view)
    SaveScreenshot(os.path.join(outdir, "demo_fig5.png"), layout, ImageResolution=[1024, 768],
                   SeparatorWidth=0)
    return found


def dark_view(size):
    """A render view of the given size on the demo's dark background, no orientation axes."""
    view = CreateView("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.Background = [0.08, 0.08, 0.1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir", nargs="?", default="out")
    parser.add_argument("--plugin", default=None, help="path of SonicVolume.so")
    parser.add_argument("--no-video", action="store_true", help="skip fig5-query.mp4")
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
    ray.TotalDuration = 6.0  # the default Absorption (0.05 per unit) ends this ray 10 dB down
    SaveData(os.path.join(args.outdir, "demo_ray.wav"), proxy=OutputPort(ray, 0))
    SaveData(os.path.join(args.outdir, "demo_ray.mid"), proxy=OutputPort(ray, 2))

    view = dark_view([1024, 768])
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
    found = fig5(midi, args.outdir)
    print("SonicVolume demo wrote:")
    if not args.no_video:
        import demo_videos
        demo_videos.fig5_video(globals(), midi, FindSource("Fig5Surface"), args.outdir)
    for name in ("demo_field.vti", "demo_midi.vti", "demo_volume.png", "demo_ray.wav",
                 "demo_ray.mid", "demo_fig5.png"):
        path = os.path.join(args.outdir, name)
        print("  %s (%d bytes)" % (path, os.path.getsize(path)))
    print("Note Pattern Query along y, %s with Tolerance %d: %d matches, each ending in a "
          "vortex core, all %d cores found at all %d heights (so at least %d; at most %d, the C4 "
          "areas entered along y)"
          % (FIG5_PATTERN, FIG5_TOLERANCE, found["matches"], found["cores"], found["heights"],
             found["cores"] * found["heights"], found["entered"]))


if __name__ == "__main__":
    main()
