"""Checks the video that Sonification > Save Animation With Sound wrote from the GUI
(SaveAnimationWithSound.xml) as Python.SaveAnimation checks its videos
(Testing/Python/video_check.py), against the ray's audio computed here again with pvpython:
the same Wavelet, the same default ray, 1 s. Usage: pvpython --dr check_saved_video.py PLUGIN VIDEO"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Python"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Plugin", "Python"))
from paraview.simple import *  # noqa: E402,F401,F403
import video_check  # noqa: E402

plugin, path = sys.argv[1:3]
LoadPlugin(plugin, remote=False, ns=globals())
from sonicvolume import video  # noqa: E402
if not os.path.exists(path):
    print("FAIL: the menu action wrote no %s" % path)
    sys.exit(1)
wavelet = Wavelet()
wavelet.UpdatePipeline()
ray = RaySonification(Input=wavelet, TotalDuration=1.0)
reference, rate, _ = video._audio_of(ray)
try:
    n = video_check.check_video(path, reference, rate, expect_fps=24)
except AssertionError as error:
    print("FAIL:", error)
    sys.exit(1)
print("the GUI wrote %s: %s + %s, %d frames, video %.3f s, audio %.3f s, lag %d, %.1f dB (worst window %.1f dB)"
      % (path, n["video_codec"], n["audio_codec"], n["frames"], n["video_s"], n["audio_s"],
         n["lag"], n["snr_db"], n["window_snr_db"]))
