"""pvpython/pvbatch test of playback and the listener helpers of the sonicvolume package.

Usage: pvpython --dr test_audio_playback.py PLUGIN.so PYTHONDIR OUTDIR MODE
  MODE wave      (ALSOFT_CONF selects OpenAL's wave-file backend writing OUTDIR/played.wav):
                 listen_from_camera sets the listener; sonicvolume.play(ray, wait=True) plays
                 the HRTF audio in real time (0.3 s); the file must hold the fetched Left and
                 Right columns bit for bit.
  MODE nodevice  (no usable OpenAL backend): play() prints a clear message and returns None,
                 without crashing; SaveData still writes the WAV file.
  MODE batch     (run by pvbatch): play() says pvbatch plays no sound; SaveData still works.
"""
import os
import sys

import numpy as np

plugin, pythondir, outdir, mode = sys.argv[1:5]
sys.path.insert(0, pythondir)
os.makedirs(outdir, exist_ok=True)

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402

import sonicvolume  # noqa: E402
from float_wav import read_float_wav  # noqa: E402  (beside this script)

sonicvolume.load_plugin(plugin, ns=globals())
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)

# A ray through a Wavelet, 0.3 s of HRTF audio.
wavelet = Wavelet(WholeExtent=[-10, 10, -3, 3, -3, 3])
ray = RaySonification(Input=wavelet)
ray.Scalars = ["POINTS", "RTData"]
ray.Point1 = [-10.0, 0.0, 0.0]
ray.Point2 = [10.0, 0.0, 0.0]
ray.TotalDuration = 0.3
ray.Spatialization = "HRTF"


class FakeCamera:
    def GetPosition(self):
        return (0.0, -40.0, 0.0)

    def GetFocalPoint(self):
        return (0.0, 0.0, 0.0)

    def GetViewUp(self):
        return (0.0, 0.0, 1.0)


class FakeView:
    """Stands in for a render view (pvpython cannot render without an X server here)."""

    def GetActiveCamera(self):
        return FakeCamera()


forward = sonicvolume.listen_from_camera(ray, FakeView())
check(list(forward) == [0.0, 40.0, 0.0], "forward %s" % (forward,))
check(ray.ListenerMode == "Explicit", "listener mode %s" % ray.ListenerMode)
check(list(ray.ListenerPosition) == [0.0, -40.0, 0.0], "position %s" % list(ray.ListenerPosition))
check(list(ray.ListenerUp) == [0.0, 0.0, 1.0], "up %s" % list(ray.ListenerUp))

audio = dsa.WrapDataObject(servermanager.Fetch(ray, idx=0))
left = np.asarray(audio.RowData["Left"], dtype=np.float32)
right = np.asarray(audio.RowData["Right"], dtype=np.float32)
check(len(left) == round(0.3 * 48000), "audio length %d" % len(left))
check(np.max(np.abs(left)) > 0.01, "the audio is not silent")

# WAV export works whatever the audio device does.
wav = os.path.join(outdir, "ray_%s.wav" % mode)
if os.path.exists(wav):
    os.remove(wav)
SaveData(wav, proxy=OutputPort(ray, 0), Encoding="Float 32-bit")
check(os.path.exists(wav), "SaveData wrote no WAV")
channels, rate, samples = read_float_wav(wav)
check(channels == 2 and rate == 48000, "exported WAV: %d channels at %d Hz" % (channels, rate))
check(np.array_equal(samples[0::2], left) and np.array_equal(samples[1::2], right),
      "the exported WAV holds Left and Right")

if mode == "wave":
    played = os.path.join(outdir, "played.wav")
    player = sonicvolume.play(ray, wait=True)
    check(player is not None, "play() returned None with the wave backend")
    if player is not None:
        player.SMProxy.UpdatePropertyInformation()
        check(player.SMProxy.GetProperty("Channels").GetElement(0) == "Left,Right", "channels")
        check(player.SMProxy.GetProperty("DeviceName").GetElement(0) == "Wave File Writer",
              "device %s" % player.SMProxy.GetProperty("DeviceName").GetElement(0))
        check(not sonicvolume.playing(), "still playing after wait=True")
        check(abs(sonicvolume.position() - len(left) / 48000.0) < 1e-9,
              "position at the end %g" % sonicvolume.position())
    sonicvolume.close()  # closes the device: the wave backend finalises the file
    channels, rate, samples = read_float_wav(played)
    check(channels == 2 and rate == 48000, "played file: %d channels at %d Hz" % (channels, rate))
    nonzero = np.flatnonzero(samples)
    start = nonzero[0] - nonzero[0] % 2 if len(nonzero) else 0
    heard = samples[start:start + 2 * len(left)]
    check(len(heard) == 2 * len(left), "the played file is too short")
    if len(heard) == 2 * len(left):
        check(np.array_equal(heard[0::2], left) and np.array_equal(heard[1::2], right),
              "the played file differs from the buffer (max %g)" %
              max(np.max(np.abs(heard[0::2] - left)), np.max(np.abs(heard[1::2] - right))))
        print("played file: the buffer bit for bit from frame %d" % (start // 2))
elif mode in ("nodevice", "batch"):
    import io
    captured, saved = io.StringIO(), sys.stderr
    sys.stderr = captured
    try:
        player = sonicvolume.play(ray)
    finally:
        sys.stderr = saved
    message = captured.getvalue()
    print("play() said:", message.strip())
    check(player is None, "play() claims to play without a device")
    check(not sonicvolume.playing(), "playing without a device")
    expected = ("pvbatch plays no sound" if mode == "batch"
                else "could not open an audio output device")
    check(expected in message, "the message does not say why: %r" % message)
    check("SaveData(" in message, "the message does not point to the WAV export: %r" % message)
else:
    check(False, "unknown mode %s" % mode)

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("OK")
