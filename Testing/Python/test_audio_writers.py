"""pvpython test of the audio writers, the MIDI writer's tracks and the Spectrogram filter
(issue 13), through ParaView's SaveData and writer factory.

Usage: pvpython --dr test_audio_writers.py PLUGIN.so OUTDIR

  1. The writer factory offers the WAV, FLAC and Ogg writers for the Audio output (port 0)
     and not for the Modes table (port 2, no field data); saving the Modes table as .wav
     anyway is refused with a clear error and writes nothing.
  2. Three rays with Audio For Each Ray: 4 channels (Mono, Ray0..2). The WAV has the
     extensible header with channel mask 0; WAV, FLAC and Ogg have 4 channels and as many
     frames as the table has rows (soxi); the 16-bit WAV and the FLAC decode to the same
     samples (sox), both within half a 16-bit step of the table.
  3. The Modes table as .mid: a format-1 file (mido) with a tempo track and one track per
     ray holding as many notes as that ray has sounding modes.
  4. Spectrogram of the Audio output: the image is frames x bins, and so is the pipeline's
     whole extent (what ParaView's representations draw); in the middle of the
     longest mode of ray 0, the Ray0 column's peak lies within half a bin of that mode's
     Frequency; with no mapping keys in the audio table the note lines are the equal-tempered
     keys up to 4 kHz (keys 0..107).
  5. The preferred views of Ray Sonification's outputs (the XML hints): Audio in an
     XYChartView (line chart), Modes in a SpreadSheetView, the others none.
"""
import os
import struct
import subprocess
import sys

import numpy as np

plugin, outdir = sys.argv[1:3]
os.makedirs(outdir, exist_ok=True)

from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from paraview.vtk.numpy_interface import dataset_adapter as dsa  # noqa: E402
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow  # noqa: E402

LoadPlugin(plugin, remote=False, ns=globals())
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)
    return condition


wavelet = Wavelet(WholeExtent=[-10, 10, -5, 5, -5, 5])
ray = RaySonification(Input=wavelet, Scalars=["POINTS", "RTData"])
ray.Point1 = [-10.0, 0.1, 0.2]
ray.Point2 = [10.0, 0.1, 0.2]
ray.NumberOfRays = 3
ray.AudioForEachRay = 1
ray.TotalDuration = 2.0
ray.UpdatePipeline()

audio = dsa.WrapDataObject(servermanager.Fetch(ray, idx=0))
modes = dsa.WrapDataObject(servermanager.Fetch(ray, idx=2))
rate = int(audio.FieldData["SampleRate"][0])
rows = audio.GetNumberOfRows()
names = [audio.GetColumnName(i) for i in range(audio.GetNumberOfColumns())]
check(names[:5] == ["Time", "Mono", "Ray0", "Ray1", "Ray2"], "audio columns %s" % names)

# 1. What the writer factory offers, port by port.
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
offered0 = factory.GetSupportedFileTypes(ray.SMProxy, 0)
offered2 = factory.GetSupportedFileTypes(ray.SMProxy, 2)
for ext in ("*.wav", "*.flac", "*.ogg"):
    check(ext in offered0, "%s not offered for the Audio output: %s" % (ext, offered0))
    check(ext not in offered2, "%s offered for the Modes table: %s" % (ext, offered2))
check("*.mid" in offered2, "*.mid not offered for the Modes table: %s" % offered2)

# The factory would not make it for this port, so the writer proxy is made by name.
bad = os.path.join(outdir, "modes.wav")
if os.path.exists(bad):
    os.remove(bad)
writer = servermanager._getPyProxy(
    servermanager.ProxyManager().SMProxyManager.NewProxy("writers", "SonicWAVWriter"))
writer.Input = OutputPort(ray, 2)
writer.FileName = bad
window = vtkOutputWindow.GetInstance()
messages = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(messages)
try:
    writer.UpdatePipeline()
finally:
    vtkOutputWindow.SetInstance(window)
check("not an audio table" in messages.GetOutput(), "no clear error for the Modes table: %r"
      % messages.GetOutput()[-300:])
check(not os.path.exists(bad), "a WAV was written from the Modes table")

# 2. WAV, FLAC and Ogg of the 4-channel audio.
files = {}
for ext in ("wav", "flac", "ogg"):
    files[ext] = os.path.join(outdir, "rays.%s" % ext)
    SaveData(files[ext], proxy=OutputPort(ray, 0))
    check(os.path.isfile(files[ext]), "no %s written" % ext)
    soxi = lambda flag: subprocess.run(["soxi", flag, files[ext]], stdout=subprocess.PIPE,
                                       stderr=subprocess.DEVNULL).stdout.decode().strip()
    check(soxi("-c") == "4", "%s: %s channels, expected 4" % (ext, soxi("-c")))
    check(soxi("-r") == str(rate), "%s: rate %s, expected %d" % (ext, soxi("-r"), rate))
    check(soxi("-s") == str(rows), "%s: %s frames, expected %d" % (ext, soxi("-s"), rows))
with open(files["wav"], "rb") as f:
    head = f.read(44)
check(struct.unpack("<H", head[20:22])[0] == 0xFFFE and struct.unpack("<I", head[40:44])[0] == 0,
      "the 4-channel WAV has no extensible header with mask 0")


def decoded(path):
    raw = subprocess.run(["sox", path, "-t", "raw", "-e", "signed-integer", "-b", "16", "-L", "-"],
                         stdout=subprocess.PIPE, check=True).stdout
    return np.frombuffer(raw, dtype="<i2").reshape(-1, 4).astype(np.float64)


wav, flac = decoded(files["wav"]), decoded(files["flac"])
check(np.array_equal(wav, flac), "FLAC does not decode to the 16-bit WAV's samples")
table = np.column_stack([np.asarray(audio.RowData[n], dtype=np.float64) for n in names[1:5]])
# Half a step of x * 32767, plus float32 rounding of the table's samples.
check(np.abs(wav / 32767.0 - table).max() <= 0.5 / 32767 + 1e-6, "WAV samples off the table")

# 3. The modes as one track per ray.
import mido  # noqa: E402
mid_path = os.path.join(outdir, "rays.mid")
SaveData(mid_path, proxy=OutputPort(ray, 2))
mid = mido.MidiFile(mid_path)
check(mid.type == 1 and len(mid.tracks) == 4, "MIDI type %d with %d tracks, expected 1 and 4"
      % (mid.type, len(mid.tracks)))
ray_index = np.asarray(modes.RowData["RayIndex"])
keys = np.asarray(modes.RowData["MIDIKey"])
for r in range(3):
    notes = sum(1 for m in mid.tracks[r + 1] if m.type == "note_on" and m.velocity > 0)
    sounding = int(np.sum((ray_index == r) & (keys >= 0)))
    check(notes == sounding, "ray %d: %d notes in its track, %d sounding modes" % (r, notes, sounding))

# 4. The spectrogram of the audio.
spec = Spectrogram(Input=OutputPort(ray, 0))
spec.UpdatePipeline()
image = servermanager.Fetch(spec, idx=0)
lines = servermanager.Fetch(spec, idx=1)
dims = image.GetDimensions()
frames = (rows - 1) // 512 + 1
bin_hz = rate / 2048.0
check(dims[0] == frames and dims[1] == int(4000 // bin_hz) + 1,
      "spectrogram dimensions %s, expected %d x %d" % (dims, frames, int(4000 // bin_hz) + 1))
# The pipeline's whole extent is the image's (ParaView's slice and surface representations
# draw that extent; the executive's default would be the scanned Wavelet's, and nothing shows).
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline  # noqa: E402
whole = spec.GetClientSideObject().GetOutputInformation(0).Get(
    vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT())
check(tuple(whole) == tuple(image.GetExtent()), "whole extent %s, image extent %s"
      % (whole, image.GetExtent()))
ray0 = dsa.vtkDataArrayToVTKArray(image.GetPointData().GetArray("Ray0")).reshape(dims[1], dims[0])
onset = np.asarray(modes.RowData["Onset"])
duration = np.asarray(modes.RowData["Duration"])
hz = np.asarray(modes.RowData["Frequency"])
mine = np.where((ray_index == 0) & (keys >= 0))[0]
longest = mine[np.argmax(duration[mine])]
frame = int(round((onset[longest] + duration[longest] / 2) * rate / 512))
peak = int(np.argmax(ray0[:, frame]))
check(abs(peak * bin_hz - hz[longest]) <= bin_hz / 2,
      "spectrogram peak %.1f Hz at %.3f s, the mode sounds at %.1f Hz (bin %.2f Hz)"
      % (peak * bin_hz, frame * 512 / rate, hz[longest], bin_hz))
# Note lines at the mapping's keys: the ray's audio records its mapping (MIDI_Keys), so the
# lines are those keys up to 4 kHz, not every key of the band (108 lines, keys 0..107).
audio_keys = servermanager.Fetch(ray, idx=0).GetFieldData().GetArray("MIDI_Keys")
check(audio_keys is not None, "the ray's audio records no MIDI_Keys")
if audio_keys is not None:
    mapped = [int(audio_keys.GetTuple1(i)) for i in range(audio_keys.GetNumberOfTuples())]
    expected = [k for k in mapped if 440.0 * 2 ** ((k - 69) / 12.0) <= 4000.0]
    line_keys = sorted(set(int(lines.GetCellData().GetArray("MIDIKey").GetTuple1(c))
                           for c in range(lines.GetNumberOfCells())))
    check(0 < len(expected) < 108 and line_keys == sorted(set(expected)),
          "note lines at keys %s, the mapping's keys up to 4 kHz are %s" % (line_keys, expected))

# 5. The views the GUI opens after Apply (pqApplyBehavior asks the same controller): the
# audio in a line chart, the modes in a spreadsheet, the segments and matrix where the user is.
from paraview.modules.vtkRemotingViews import vtkSMParaViewPipelineControllerWithRendering  # noqa: E402
controller = vtkSMParaViewPipelineControllerWithRendering()
preferred = [controller.GetPreferredViewType(ray.SMProxy, port) for port in range(4)]
check(preferred == ["XYChartView", None, "SpreadSheetView", None],
      "preferred views of Ray Sonification's ports: %s" % preferred)

# The one-ray sound matrix (256 x 1 x 1) shown in a render view is a surface: the default Slice
# representation of an image logs "Incorrect dimensionality" for a one-row image on every render.
from paraview.vtk.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow  # noqa: E402
messages = vtkStringOutputWindow()
previous = vtkOutputWindow.GetInstance()
vtkOutputWindow.SetInstance(messages)
view = CreateRenderView()
matrix_display = Show(OutputPort(ray, 3), view)
Render(view)
vtkOutputWindow.SetInstance(previous)
check(matrix_display.Representation == "Surface" and "dimensionality" not in messages.GetOutput(),
      "sound matrix shown as %s, messages: %s" % (matrix_display.Representation, messages.GetOutput()))

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("OK")
