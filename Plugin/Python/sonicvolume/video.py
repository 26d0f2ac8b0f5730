"""Videos with sound: ParaView's animation and the sonification's audio in one file.

    import sonicvolume
    ray = RaySonification(Input=..., Point1=..., Point2=...)
    Show(ray); Render()
    sonicvolume.save_animation("ray.mp4", ray)      # the cursor moves along the ray as it sounds
    ts = TemporalSonification(Input=reader, ...)
    sonicvolume.save_animation("series.mp4", ts)    # the time steps, each during its slot

Two kinds of animation, chosen by the source:
- a Ray Sonification or Symmetry Probe: a cursor (a sphere) moves along the ray from the
  audio's ScanEntry (t = 0) to ScanExit (t = ScanDuration), where the sound source is, the
  same cursor the Sonification dock draws while it plays;
- a Temporal Sonification: the animation time is the time step whose slot of the sequence is
  sounding (the steps table's SequenceOnset), with a label naming the step and its alarm.

The frames are the view rendered by SaveScreenshot; the ffmpeg program encodes them and the
audio (the filter's own samples, as float32) into MP4 (H.264 + AAC) or, where ffmpeg lacks
those encoders or the name ends in .webm, WebM (VP9 + Vorbis). The audio is padded with
silence to the video's whole number of frames, so the two streams last the same time; frame k
shows time k / frame_rate.
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile

__all__ = ["save_animation", "video_encoders"]


def _say(message):
    sys.stderr.write("sonicvolume: %s\n" % message)
    sys.stderr.flush()


def _ffmpeg():
    path = shutil.which("ffmpeg")
    if path is None:
        raise RuntimeError("save_animation needs the ffmpeg program (Debian package ffmpeg), "
                           "which is not on PATH")
    return path


def video_encoders(ffmpeg=None):
    """The names of the encoders this machine's ffmpeg offers (libx264, aac, libvpx-vp9, ...)."""
    out = subprocess.run([ffmpeg or _ffmpeg(), "-hide_banner", "-encoders"], check=True,
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                         universal_newlines=True).stdout
    names = set()
    for line in out.splitlines():
        parts = line.split()
        # "V....D libx264   libx264 H.264 ...": flags, then the name.
        if len(parts) >= 2 and len(parts[0]) == 6 and parts[0][0] in "VAS":
            names.add(parts[1])
    return names


# (extension, video encoder and options, audio encoder and options), best first.
_CODECS = {
    "mp4": ("libx264", ["-preset", "medium", "-pix_fmt", "yuv420p", "-movflags", "+faststart"],
            "aac", []),
    "webm": ("libvpx-vp9", ["-b:v", "0", "-pix_fmt", "yuv420p", "-row-mt", "1"],
             "libvorbis", []),
}


def _container(filename, container, encoders):
    """(path, container): the container asked for by `container` or the file's extension; MP4
    falls back to WebM (same name, .webm) when ffmpeg has no H.264 or AAC encoder."""
    root, ext = os.path.splitext(filename)
    wanted = (container or ext.lstrip(".") or "mp4").lower()
    if wanted not in _CODECS:
        raise ValueError("save_animation writes .mp4 or .webm, not %r" % wanted)
    for name in ([wanted] + [c for c in ("mp4", "webm") if c != wanted]):
        video, _, audio, _ = _CODECS[name]
        if video in encoders and audio in encoders:
            if name != wanted:
                _say("ffmpeg has no %s/%s encoder: writing %s (%s + %s) instead"
                     % (_CODECS[wanted][0], _CODECS[wanted][2], name, video, audio))
                filename = root + "." + name
            return filename, name
    raise RuntimeError("this ffmpeg can write neither MP4 (libx264 + aac) nor WebM "
                       "(libvpx-vp9 + libvorbis)")


def _audio_of(source):
    """(samples as a float32 array of shape (n, channels), sample rate, field data) of output 0
    of `source`, fetched from the first rank, as the player plays it: Left and Right when
    present, else Mono."""
    import numpy as np
    from paraview import servermanager
    from vtkmodules.util.numpy_support import vtk_to_numpy
    table = servermanager.Fetch(source, 0, idx=0)
    if table is None or not table.IsA("vtkTable") or table.GetNumberOfRows() == 0:
        raise RuntimeError("%s has no audio (output 0 is empty)" % source.GetXMLLabel())
    rate_array = table.GetFieldData().GetArray("SampleRate")
    if rate_array is None:
        raise RuntimeError("%s's output 0 is not an audio table (no SampleRate field data)"
                           % source.GetXMLLabel())
    names = ["Left", "Right"] if table.GetColumnByName("Left") is not None else ["Mono"]
    columns = []
    for name in names:
        column = table.GetColumnByName(name)
        if column is None:
            raise RuntimeError("%s's audio has no %s column" % (source.GetXMLLabel(), name))
        columns.append(vtk_to_numpy(column).astype(np.float32))
    return np.stack(columns, axis=1), int(round(rate_array.GetTuple1(0))), table.GetFieldData()


def _field_tuple(field_data, name, components):
    array = field_data.GetArray(name)
    if array is None or array.GetNumberOfComponents() != components or array.GetNumberOfTuples() == 0:
        return None
    return list(array.GetTuple(0))


def _steps_of(source):
    """[(onset s, time, step, alarm), ...] of a Temporal Sonification's steps table."""
    from paraview import servermanager
    table = servermanager.Fetch(source, 0, idx=1)
    steps = []
    for row in range(table.GetNumberOfRows()):
        def value(name, default=0.0):
            column = table.GetColumnByName(name)
            return column.GetTuple1(row) if column is not None else default
        steps.append((value("SequenceOnset"), value("Time"), int(value("Step", row)),
                      int(value("Alarm"))))
    if not steps:
        raise RuntimeError("the Temporal Sonification has no steps table")
    return steps


def _step_at(steps, seconds):
    current = steps[0]
    for step in steps:
        if step[0] <= seconds + 1e-9:
            current = step
    return current


def _even(n):
    return max(2, int(n) // 2 * 2)


def save_animation(filename, source=None, view=None, frame_rate=24, resolution=None,
                   container=None, quality=23, audio_bitrate=None, cursor_color=(1.0, 1.0, 1.0),
                   label=True, keep_frames=None):
    """Writes the animation of `view` (default: the active view) together with the audio of
    `source` (default: the active source) as one video file with an audio track, and returns
    its path (which ends in .webm if MP4 was asked for and ffmpeg cannot encode it).

    source: a Ray Sonification or Symmetry Probe (the cursor moves along the ray while it
    sounds) or a Temporal Sonification (the time steps, each shown while its slot sounds).
    frame_rate: frames per second; the video has ceil(duration * frame_rate) frames and the
    audio is padded with silence to exactly that length. resolution: [width, height] of the
    frames (default the view's size), rounded down to even numbers (H.264 needs them).
    container: "mp4" or "webm" (default from the file name). quality: the encoder's constant
    rate factor (lower is better and larger; 23 is x264's default). audio_bitrate: for AAC or
    Vorbis; default 192k for mono and 320k for two channels (a probe's pair differs between
    left and right by a small detuning, which 192k for both channels codes 30 dB down at best,
    320k 36 dB). label: show the time in a corner (for a series: the step's time, index and
    alarm, so that the picture changes only when the step does).
    keep_frames: a folder to keep the frames in (PNG), for inspection."""
    import numpy as np
    from paraview import simple

    source = source if source is not None else simple.GetActiveSource()
    if source is None:
        raise RuntimeError("no source: pass source= (a Ray Sonification, Symmetry Probe or "
                           "Temporal Sonification)")
    view = view if view is not None else simple.GetActiveView()
    if view is None or not hasattr(view, "ViewSize"):
        raise RuntimeError("no render view to animate: pass view=")
    if frame_rate <= 0:
        raise ValueError("frame_rate must be positive, got %r" % (frame_rate,))
    ffmpeg = _ffmpeg()
    filename, name = _container(os.path.abspath(filename), container, video_encoders(ffmpeg))

    samples, rate, field_data = _audio_of(source)
    temporal = source.GetXMLName() == "TemporalSonification"
    steps = _steps_of(source) if temporal else None
    entry = _field_tuple(field_data, "ScanEntry", 3)
    exit_ = _field_tuple(field_data, "ScanExit", 3)
    scan = _field_tuple(field_data, "ScanDuration", 1)
    if not temporal and (entry is None or exit_ is None or scan is None):
        raise RuntimeError("%s's audio says nowhere where the sound is (no ScanEntry/ScanExit/"
                           "ScanDuration): save_animation animates a Ray Sonification, a "
                           "Symmetry Probe or a Temporal Sonification" % source.GetXMLLabel())

    duration = samples.shape[0] / float(rate)
    frames = max(1, int(math.ceil(duration * frame_rate - 1e-9)))
    padded = int(round(frames * rate / float(frame_rate)))
    if padded > samples.shape[0]:
        samples = np.vstack([samples, np.zeros((padded - samples.shape[0], samples.shape[1]),
                                               np.float32)])
    if audio_bitrate is None:
        audio_bitrate = "192k" if samples.shape[1] == 1 else "320k"
    size = list(resolution) if resolution else list(view.ViewSize)
    size = [_even(size[0]), _even(size[1])]

    time_keeper = simple.GetTimeKeeper()
    old_time = time_keeper.Time
    added = []
    cursor = None
    if not temporal:
        length = math.sqrt(sum((b - a) ** 2 for a, b in zip(entry, exit_)))
        cursor = simple.Sphere(registrationName="SonicVideoCursor", Radius=max(0.015 * length, 1e-6),
                               ThetaResolution=24, PhiResolution=24, Center=entry)
        display = simple.Show(cursor, view)
        display.ColorArrayName = ["POINTS", ""]
        display.AmbientColor = display.DiffuseColor = list(cursor_color)
        display.Ambient = 0.4
        added.append(cursor)
    text = None
    if label:
        text = simple.Text(registrationName="SonicVideoLabel", Text="")
        text_display = simple.Show(text, view)
        text_display.WindowLocation = "Upper Right Corner"
        text_display.FontSize = max(10, size[1] // 30)
        added.append(text)

    work = tempfile.mkdtemp(prefix="sonicvolume-video-")
    frame_dir = keep_frames or work
    os.makedirs(frame_dir, exist_ok=True)
    for old in os.listdir(frame_dir):  # a kept folder's frames of an earlier, longer video
        if old.startswith("frame_") and old.endswith(".png"):
            os.remove(os.path.join(frame_dir, old))
    try:
        last_step = None
        for k in range(frames):
            seconds = k / float(frame_rate)
            if temporal:
                onset, time, step, alarm = _step_at(steps, seconds)
                if step != last_step:
                    time_keeper.Time = time
                if text is not None and step != last_step:
                    text.Text = "t = %g (step %d)%s" % (time, step, "  ALARM" if alarm else "")
                last_step = step
            else:
                fraction = min(max(seconds / scan[0], 0.0), 1.0) if scan[0] > 0 else 0.0
                cursor.Center = [a + fraction * (b - a) for a, b in zip(entry, exit_)]
                if text is not None:
                    text.Text = "%.2f s" % seconds
            simple.SaveScreenshot(os.path.join(frame_dir, "frame_%06d.png" % k), view,
                                  ImageResolution=size)
            if frames >= 20 and (k + 1) % max(1, frames // 5) == 0:
                _say("save_animation: %d of %d frames" % (k + 1, frames))
        audio_file = os.path.join(work, "audio.f32")
        samples.astype("<f4").tofile(audio_file)
        video, video_options, audio, audio_options = _CODECS[name]
        command = [ffmpeg, "-hide_banner", "-loglevel", "error", "-y",
                   "-framerate", str(frame_rate), "-i", os.path.join(frame_dir, "frame_%06d.png"),
                   "-f", "f32le", "-ar", str(rate), "-ac", str(samples.shape[1]), "-i", audio_file,
                   "-map", "0:v:0", "-map", "1:a:0",
                   "-c:v", video] + video_options + ["-crf", str(quality),
                   "-c:a", audio, "-b:a", audio_bitrate] + audio_options + [filename]
        result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                universal_newlines=True)
        if result.returncode != 0:
            raise RuntimeError("ffmpeg could not write %s: %s" % (filename, result.stderr.strip()))
    finally:
        for proxy in added:
            simple.Hide(proxy, view)
            simple.Delete(proxy)
        time_keeper.Time = old_time
        shutil.rmtree(work, ignore_errors=True)
        simple.Render(view)
    return filename
