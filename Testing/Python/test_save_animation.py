"""sonicvolume.save_animation: videos with sound, checked with FFmpeg's own tools
(video_check.py: one video and one audio stream, durations within a frame, the decoded audio
equal to the filter's sample by sample within the codec's tolerance, no shift).

Cases:
  ray-mp4    a Ray Sonification of the Wavelet, H.264 + AAC, mono
  ray-webm   the same ray with Stereo Pan, WebM (VP9 + Vorbis), two channels
  series     a Temporal Sonification of Data/vortex_series.pvd, its label naming the step (so
             the picture changes only when the time step does): besides the checks above, the
             video's picture must change exactly at the frames where the steps table's
             SequenceOnset puts each new step (frame ceil(onset * fps)), and nowhere else: the
             time series is in sync with the sequence that sounds.
Usage: pvpython --dr test_save_animation.py PLUGIN OUTDIR DATA_DIR   (under an X server)
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "Plugin", "Python"))

from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
import video_check  # noqa: E402


def main():
    plugin, outdir, data_dir = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(outdir, exist_ok=True)
    LoadPlugin(plugin, remote=False, ns=globals())
    import sonicvolume
    from sonicvolume import video

    view = CreateView("RenderView")
    view.ViewSize = [320, 240]
    wavelet = Wavelet()
    wavelet.UpdatePipeline()
    ray = RaySonification(Input=wavelet, Scalars=["POINTS", "RTData"], Point1=[-10, -3, 0],
                          Point2=[10, 3, 0], TotalDuration=1.3)
    Show(wavelet, view).SetRepresentationType("Outline")
    Show(OutputPort(ray, 1), view)
    ResetCamera(view)
    failures = []

    def check(name, path, source, fps):
        reference, rate, _ = video._audio_of(source)
        try:
            numbers = video_check.check_video(path, reference, rate, expect_fps=fps)
        except AssertionError as error:
            failures.append("%s: %s" % (name, error))
            return None
        print("%-9s %s + %s, %d frames at %g/s: video %.4f s, audio %.4f s, lag %d, %.1f dB "
              "(worst window %.1f dB), largest error %.4f" % (name, numbers["video_codec"], numbers["audio_codec"],
                                      numbers["frames"], numbers["fps"], numbers["video_s"],
                                      numbers["audio_s"], numbers["lag"], numbers["snr_db"], numbers["window_snr_db"],
                                      numbers["max_error"]))
        return numbers

    path = sonicvolume.save_animation(os.path.join(outdir, "ray.mp4"), ray, view, frame_rate=24)
    numbers = check("ray-mp4", path, ray, 24)
    if numbers and (numbers["video_codec"], numbers["audio_codec"]) != ("h264", "aac"):
        failures.append("ray-mp4: %s + %s, not H.264 + AAC" % (numbers["video_codec"],
                                                               numbers["audio_codec"]))
    if numbers and numbers["frames"] != math.ceil(1.3 * 24):
        failures.append("ray-mp4: %d frames for 1.3 s at 24/s" % numbers["frames"])

    ray.Spatialization = "Stereo Pan"
    path = sonicvolume.save_animation(os.path.join(outdir, "ray-stereo.webm"), ray, view,
                                      frame_rate=20)
    numbers = check("ray-webm", path, ray, 20)
    if numbers and (numbers["video_codec"], numbers["audio_codec"]) != ("vp9", "vorbis"):
        failures.append("ray-webm: %s + %s, not VP9 + Vorbis" % (numbers["video_codec"],
                                                                 numbers["audio_codec"]))

    # A time series: Temporal Sonification over the shipped vortex series.
    sys.path.insert(0, data_dir)
    import make_vortex_series as series
    reader = PVDReader(FileName=os.path.join(data_dir, "vortex_series.pvd"))
    reader.UpdatePipelineInformation()
    point1, point2 = series.ray_points()
    temporal = TemporalSonification(Input=reader, Scalars=["POINTS", "psi2"], Point1=point1,
                                    Point2=point2, RangeOverTime=1, TotalDuration=5.0)
    temporal.UpdatePipeline()
    series_view = CreateView("RenderView")
    series_view.ViewSize = [320, 240]
    display = Show(reader, series_view)
    ColorBy(display, ("POINTS", "psi2"))
    display.RescaleTransferFunctionToDataRange(True)
    series_view.CameraPosition = [0, 0, 100]
    ResetCamera(series_view)
    fps = 10
    path = sonicvolume.save_animation(os.path.join(outdir, "series.mp4"), temporal, series_view,
                                      frame_rate=fps)
    numbers = check("series", path, temporal, fps)
    if numbers:
        steps = servermanager.Fetch(temporal, 0, idx=1)
        onsets = [steps.GetColumnByName("SequenceOnset").GetTuple1(r)
                  for r in range(steps.GetNumberOfRows())]
        expected = sorted({int(math.ceil(t * fps - 1e-9)) for t in onsets[1:]})
        frames = video_check.decode_gray_frames(path, *series_view.ViewSize)
        # A new step rewrites the label ("t = 3 (step 3)") and moves a vortex: hundreds of
        # pixels change by more than 40 grey levels; a frame of the same step is encoded as
        # a skipped copy (no pixel changes by that much; 20 allows for encoder noise).
        change = (np.abs(np.diff(frames, axis=0)) > 40).sum(axis=(1, 2))
        changed = [k + 1 for k, c in enumerate(change) if c > 20]
        print("series: frames where the picture changes %s; where the steps start %s"
              % (changed, expected))
        if changed != expected:
            failures.append("series: the picture changes at frames %s, the steps start at %s"
                            % (changed, expected))

    # Bad input: a source without audio, an unknown container.
    for bad, kwargs, text in ((wavelet, {}, "no audio"), (ray, {"container": "avi"}, ".mp4 or .webm")):
        try:
            sonicvolume.save_animation(os.path.join(outdir, "bad.mp4"), bad, view, **kwargs)
            failures.append("save_animation accepted %s" % text)
        except (RuntimeError, ValueError) as error:
            print("rejected as expected (%s): %s" % (text, error))

    if failures:
        for f in failures:
            print("FAIL:", f)
        sys.exit(1)
    print("save_animation: every video passed")


if __name__ == "__main__":
    main()
