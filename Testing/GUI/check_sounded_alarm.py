"""Checks what the dock's background mode ("Sound while animating") played through OpenAL's
wave-file backend while the GUI test DockSoundsWhileAnimating stepped the animation of
Data/alarm_series.pvd from t = 20 (no alarm) to t = 30 (the alarmed step): the ray's audio at
t = 20, then the alarm cue, then the ray's audio at t = 30, in that order, each once.

References, made here independently of the dock: the ray's audio at each time (Ray
Sonification on the series with the test's 0.5 s, computed by pvpython at that animation time)
and the cue as the AudioPlayer proxy's PlayAlarmCue plays it through the same wave backend.
OpenAL resamples and adds latency, so each reference is found by normalised cross-correlation
(FFT) at the played rate. Usage: pvpython --dr check_sounded_alarm.py PLUGIN.so PLAYED.wav WORKDIR"""
import os
import shutil
import subprocess
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from sox_audio import rate_of, samples  # noqa: E402

plugin, played, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
failures = []


def check(ok, message):
    print(("ok: " if ok else "FAIL: ") + message)
    if not ok:
        failures.append(message)


if not os.path.exists(played):
    print("FAIL: the dock played nothing: %s does not exist" % played)
    sys.exit(1)

if len(sys.argv) == 4:
    # The cue is recorded by a child pvpython with its own ALSOFT_CONF (OpenAL reads it once).
    cue_wave = os.path.join(work, "cue.wav")
    conf = os.path.join(work, "alsoft-cue.conf")
    with open(conf, "w") as f:
        f.write("[general]\ndrivers=wave\n[wave]\nfile=%s\n" % cue_wave)
    if os.path.exists(cue_wave):
        os.remove(cue_wave)
    # pvpython's sys.executable names vtkpython, which Debian does not ship: pvpython by name.
    subprocess.run([shutil.which("pvpython"), "--dr", os.path.abspath(__file__), plugin, played, work,
                    "record-cue"], check=True, env=dict(os.environ, ALSOFT_CONF=conf))
else:
    LoadPlugin(plugin, remote=False, ns=globals())
    import time
    import sonicvolume
    player = sonicvolume.player().SMProxy
    player.InvokeCommand("PlayAlarmCue")
    player.UpdatePropertyInformation()
    print("cue: %g s, error '%s'" % (player.GetProperty("Duration").GetElement(0),
                                     player.GetProperty("LastError").GetElement(0)))
    time.sleep(player.GetProperty("Duration").GetElement(0) + 0.5)
    player.InvokeCommand("Close")  # closing the device finalises the file
    sys.exit(0)

LoadPlugin(plugin, remote=False, ns=globals())
series = PVDReader(FileName=os.path.join(here, "Data", "alarm_series.pvd"))
series.UpdatePipeline(10.0)
ray = RaySonification(Input=series)
ray.TotalDuration = 0.5
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
references = {}
for t in (20.0, 30.0):
    scene.AnimationTime = t
    ray.UpdatePipeline(t)  # SaveData alone wrote the audio of the last update
    path = os.path.join(work, "ray_t%g.wav" % t)
    SaveData(path, proxy=OutputPort(ray, 0), Encoding="Float 32-bit")
    references[t] = path

rate = rate_of(played)
heard = samples(played, rate)
ray20, ray30 = samples(references[20.0], rate), samples(references[30.0], rate)
cue = samples(cue_wave, rate)
cue = cue[np.flatnonzero(np.abs(cue) > 1e-4)[0]:]  # without the recording's latency
cue = cue[:np.flatnonzero(np.abs(cue) > 1e-4)[-1] + 1]


def matches(signal, reference):
    """Normalised cross-correlation of `reference` at every lag of `signal` (FFT)."""
    n = len(reference)
    size = 1 << int(np.ceil(np.log2(len(signal) + n)))
    raw = np.fft.irfft(np.fft.rfft(signal, size) * np.conj(np.fft.rfft(reference, size)), size)
    raw = raw[:len(signal) - n + 1]
    energy = np.concatenate(([0.0], np.cumsum(signal * signal)))
    local = energy[n:] - energy[:-n]
    reference_energy = float(np.dot(reference, reference))
    # Windows of near silence (below 1 % of the reference's energy, e.g. the wave file's
    # silence between plays) score 0: their normalised correlation is rounding noise.
    score = raw / np.sqrt(np.maximum(local, 1e-30) * reference_energy)
    score[local < 0.01 * reference_energy] = 0.0
    return score


def found(reference, name, threshold):
    """Lags where `reference` is heard (each peak above `threshold`, 0.1 s apart at least)."""
    score = matches(heard, reference)
    lags = []
    for lag in np.argsort(score)[::-1]:
        if score[lag] < threshold:
            break
        if all(abs(lag - other) > 0.1 * rate for other in lags):
            lags.append(int(lag))
    best = float(np.max(score))
    print("%s: best correlation %.4f, heard at %s s" % (name, best, [round(l / rate, 3) for l in lags]))
    return sorted(lags)


# The two times must sound different, or hearing "the audio at t = 30" would prove nothing.
apart = float(np.dot(ray20, ray30) / (np.linalg.norm(ray20) * np.linalg.norm(ray30)))
check(apart < 0.9, "the ray at t = 20 and at t = 30 differ (correlation %.3f < 0.9)" % apart)
# 0.95 as check_played_wave.py (OpenAL's resampling keeps the shape to ~0.99 here); the cue
# is short and high, where resampling costs more: 0.9.
at20 = found(ray20, "ray at t = 20", 0.95)
at30 = found(ray30, "ray at t = 30", 0.95)
cues = found(cue, "alarm cue", 0.9)
check(len(at20) == 1, "the ray's audio at t = 20 was played once")
check(len(at30) == 1, "the ray's audio at t = 30 was played once")
check(len(cues) == 1, "the alarm cue was played once (only on entering the alarmed step)")
if len(at20) == 1 and len(at30) == 1 and len(cues) == 1:
    check(at20[0] < cues[0] < at30[0], "order: t = 20, the cue, then t = 30")
    # The rays follow the cue once it has been heard (the dock waits its Duration).
    check(cues[0] + len(cue) <= at30[0] + int(0.01 * rate),
          "the cue ended before the audio of t = 30 began")
if failures:
    sys.exit(1)
print("background mode played the rays at each new time, and the cue at the alarmed step")
