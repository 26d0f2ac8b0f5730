"""The demos' three videos with sound, after the paper's videos of Figs. 5-7, written by
sonicvolume.save_animation (MP4: H.264 + AAC) into the demo's output folder:
  fig5-query.mp4         the Fig. 5 query's matches over the demo lattice, and a ray along y
                         through two vortex cores: E4 D4 C4 is heard as the cursor enters each
  fig6-colour-check.mp4  a ray across the vortex slice, coloured by note: each colour is heard
                         as the cursor passes it (the colour-mapping check of Fig. 6)
  fig7-scan.mp4          the displaced probe pair of Fig. 7 over the slice (left = ray A,
                         right = ray B): the detuning is heard as beats
Called by Data/demo.py (fig5_video) and Data/vortex_demo.py (fig6_video, fig7_video), each
passing the namespace the plugin's proxy constructors were loaded into (ns). With
SONICVOLUME_CHECK_VIDEOS=1 in the environment each video is checked right after it is written
against the filter's own audio (Testing/Python/video_check.py: ffprobe streams and durations,
the decoded audio sample by sample; ctest -R Python.DemoVideos).
"""
import os

from paraview import simple
import sonicvolume

SIZE = [640, 360]
SQUARE = [480, 480]
FRAME_RATE = 24
QUALITY = 30  # x264's constant rate factor: small files for a figure of flat colours


def _view(size):
    view = simple.CreateView("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.Background = [0.08, 0.08, 0.1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.CameraParallelProjection = 1
    return view


def _lift(display, dz):
    """Draw an overlay just above the slice (ParaView 5.13 renamed Position to Translation)."""
    name = "Translation" if display.GetProperty("Translation") is not None else "Position"
    setattr(display, name, [0.0, 0.0, dz])


def _title(view, text):
    title = simple.Text(Text=text)
    display = simple.Show(title, view)
    display.WindowLocation = "Upper Left Corner"
    display.FontSize = 14


def _top(view, bounds, z, margin=1.05):
    cx, cy = 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3])
    view.CameraFocalPoint = [cx, cy, z]
    view.CameraPosition = [cx, cy, z + 100.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    aspect = view.ViewSize[0] / float(view.ViewSize[1])
    view.CameraParallelScale = 0.5 * margin * max(bounds[3] - bounds[2],
                                                  (bounds[1] - bounds[0]) / aspect)


def _save(name, source, view, outdir):
    path = sonicvolume.save_animation(os.path.join(outdir, name), source, view,
                                      frame_rate=FRAME_RATE, quality=QUALITY)
    print("  %s (%d bytes)" % (path, os.path.getsize(path)))
    if os.environ.get("SONICVOLUME_CHECK_VIDEOS"):
        import sys
        sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                                        "Testing", "Python"))
        import video_check
        from sonicvolume import video
        reference, rate, _ = video._audio_of(source)
        n = video_check.check_video(path, reference, rate, expect_fps=FRAME_RATE)
        print("  checked: %s + %s, %d frames, video %.3f s, audio %.3f s, lag %d, %.1f dB (worst window %.1f dB)"
              % (n["video_codec"], n["audio_codec"], n["frames"], n["video_s"], n["audio_s"],
                 n["lag"], n["snr_db"], n["window_snr_db"]))
    return path


def fig5_video(ns, midi, matched_surface, outdir, core_x=9.0, height=5.0):
    """The matches of the Fig. 5 query (its contour surface) over the MIDI Field's layer at
    `height`, and a ray along y at x = core_x, which crosses two vortex cores of the demo
    lattice (at y = 5.2 and 15.6)."""
    info = midi.GetDataInformation()
    bounds = info.GetBounds()
    spacing = (bounds[5] - bounds[4]) / max(1, info.GetExtent()[5] - info.GetExtent()[4])
    view = _view(SIZE)
    layer = simple.Show(midi, view)
    layer.SetRepresentationType("Slice")
    layer.SliceMode = "XY Plane"
    layer.Slice = int(round((height - bounds[4]) / spacing))
    sonicvolume.apply_piano_legend(midi, view)
    layer.Opacity = 0.6
    surface = simple.Show(matched_surface, view)
    surface.ColorArrayName = ["POINTS", ""]
    surface.AmbientColor = surface.DiffuseColor = [1.0, 0.15, 0.85]
    ray = ns["RaySonification"](registrationName="Fig5VideoRay", Input=midi,
                                 Scalars=["POINTS", "psi2"], Point1=[core_x, bounds[2], height],
                                 Point2=[core_x, bounds[3], height], TotalDuration=5.0)
    segments = simple.Show(simple.OutputPort(ray, 1), view)
    simple.ColorBy(segments, None)
    segments.AmbientColor = segments.DiffuseColor = [1.0, 1.0, 1.0]
    segments.LineWidth = 3.0
    _title(view, "Fig. 5: E4 D4 C4 along y (magenta); the ray enters two cores")
    _top(view, bounds, height)
    return _save("fig5-query.mp4", ray, view, outdir)


def fig6_video(ns, midi, slice_, row_y, outdir):
    """A ray along x at y = row_y across the slice coloured by note (piano legend)."""
    bounds = slice_.GetDataInformation().GetBounds()
    view = _view(SQUARE)
    layer = simple.Show(midi, view)
    layer.SetRepresentationType("Slice")
    sonicvolume.apply_piano_legend(midi, view)
    ray = ns["RaySonification"](registrationName="Fig6VideoRay", Input=slice_,
                                 Scalars=["POINTS", "psi2"], Point1=[bounds[0], row_y, bounds[4]],
                                 Point2=[bounds[1], row_y, bounds[4]], Scale="Major", Octaves=2,
                                 TotalDuration=6.0)
    segments = simple.Show(simple.OutputPort(ray, 1), view)
    simple.ColorBy(segments, None)
    segments.AmbientColor = segments.DiffuseColor = [1.0, 1.0, 1.0]
    segments.LineWidth = 2.0
    _lift(segments, 0.1)
    _title(view, "Fig. 6: each colour heard as the cursor passes")
    _top(view, bounds, bounds[4])
    return _save("fig6-colour-check.mp4", ray, view, outdir)


def fig7_video(ns, midi, slice_, roi_outline, probe, outdir):
    """The probe pair (output 3: its two rays) over the slice and the ROI outlines; the audio
    is the pair in stereo, the cursor on ray A."""
    bounds = slice_.GetDataInformation().GetBounds()
    view = _view(SQUARE)
    layer = simple.Show(midi, view)
    layer.SetRepresentationType("Slice")
    sonicvolume.apply_piano_legend(midi, view, show_bar=False)
    roi = simple.Show(roi_outline, view)
    roi.ColorArrayName = ["POINTS", ""]
    roi.AmbientColor = roi.DiffuseColor = [1.0, 1.0, 1.0]
    _lift(roi, 0.05)
    pair = simple.Show(simple.OutputPort(probe, 3), view)
    pair.ColorArrayName = ["POINTS", ""]
    pair.AmbientColor = pair.DiffuseColor = [1.0, 0.25, 0.2]
    pair.LineWidth = 4.0
    _lift(pair, 0.1)
    _title(view, "Fig. 7: the pair at the displaced vortex (left A, right B)")
    _top(view, bounds, bounds[4], margin=0.6)
    # Zoom on the pair: its rays' bounds.
    pb = simple.OutputPort(probe, 3).GetDataInformation().GetBounds()
    cx, cy = 0.5 * (pb[0] + pb[1]), 0.5 * (pb[2] + pb[3])
    view.CameraFocalPoint = [cx, cy, bounds[4]]
    view.CameraPosition = [cx, cy, bounds[4] + 100.0]
    view.CameraParallelScale = 0.7 * max(pb[1] - pb[0], pb[3] - pb[2])
    return _save("fig7-scan.mp4", probe, view, outdir)
