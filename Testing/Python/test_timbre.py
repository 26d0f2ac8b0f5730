"""pvpython test of the Timbre property (issue 16) as a user sets it: the combo-box text on Ray
Sonification, Temporal Sonification and Sound Matrix Chords, the FFT of the audio through the
whole pipeline (every Bell partial within 1 cent, on each of the three filters), the field
data, and the MIDI export's Program Change (from the input, and the writer's Program
override), checked in the file's bytes.
Usage: pvpython --dr test_timbre.py PLUGIN.so OUTDIR"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

LoadPlugin(sys.argv[1], remote=False, ns=globals())
outdir = sys.argv[2]
os.makedirs(outdir, exist_ok=True)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def field_value(table, name):
    array = table.GetFieldData().GetAbstractArray(name)
    return None if array is None else array.GetVariantValue(0).ToString()


# A short ray inside one degree's interval of a ramp: a single mode (its frequency read from
# the mode table) sounding for the whole audio, so its partials are long, clean peaks. (That a
# timbre change does not re-march is tested on the filter: Filters.Timbre.*.)
wavelet = Wavelet(WholeExtent=[-10, 10, -3, 3, -3, 3])
ramp = Calculator(Input=wavelet, ResultArrayName="ramp", Function="coordsX + 10")
ray = RaySonification(Input=ramp)
ray.Scalars = ["POINTS", "ramp"]
ray.Point1 = [-10.0, 0.1, 0.2]
ray.Point2 = [-9.5, 0.1, 0.2]   # inside the first degree's interval: a single mode
ray.TotalDuration = 3.0
ray.Envelope = "Paper"          # the paper's envelope decays over the ray's short length
check(ray.Timbre == "Sine", "default Timbre %s" % ray.Timbre)
ray.UpdatePipeline()

ray.Timbre = "Bell"
ray.UpdatePipeline()
modes = dsa.WrapDataObject(servermanager.Fetch(ray, idx=2))
frequencies = np.asarray(modes.RowData["Frequency"])
check(len(frequencies) == 1, "one mode expected, got %d" % len(frequencies))
audio_object = servermanager.Fetch(ray, idx=0)
check(field_value(audio_object, "Timbre") == "Bell", "audio Timbre %s" % field_value(audio_object, "Timbre"))
check(field_value(audio_object, "GMProgram") == "14", "audio GMProgram %s" % field_value(audio_object, "GMProgram"))
check(list(np.asarray(modes.RowData["GMProgram"])) == [14], "modes GMProgram column")

# FFT of the audio: Hann window, zero padding to 2^20 (bins of 0.046 Hz at 48 kHz), Gaussian
# (log-parabolic) interpolation; 1 cent at the lowest partial (the hum, f/2 >= 130 Hz) is
# 0.075 Hz or more, i.e. >= 1.6 bins, and the interpolation errs by < 0.01 bin. Each peak must
# also be a partial, not the floor of a sine's spectrum (a sine's audio reads below -95 dB
# at the Bell's other ratios): within 60 dB of the strongest (the weakest Bell partial, the
# duodeciem, amplitude 0.25 decaying 3.5/s faster, reads -26 to -38 dB here).
rate = 48000.0
BELL_RATIOS = (0.5, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0)


def check_bell_partials(what, mono, f0):
    padded = 1 << 20
    spectrum = np.abs(np.fft.rfft(mono * np.hanning(len(mono)), padded))
    log_spectrum = np.log(spectrum + 1e-300)
    strongest = spectrum.max()
    worst, weakest = 0.0, 0.0
    for ratio in BELL_RATIOS:
        hz = f0 * ratio
        lo, hi = int(hz * 2 ** (-30 / 1200) * padded / rate), int(hz * 2 ** (30 / 1200) * padded / rate)
        k = lo + int(np.argmax(spectrum[lo:hi + 1]))
        a, b, c = log_spectrum[k - 1], log_spectrum[k], log_spectrum[k + 1]
        found = (k + 0.5 * (a - c) / (a - 2 * b + c)) * rate / padded
        cents = 1200 * np.log2(found / hz)
        level = 20 * np.log10(spectrum[k] / strongest + 1e-300)
        worst, weakest = max(worst, abs(cents)), min(weakest, level)
        check(abs(cents) < 1.0, "%s: Bell partial %.3f x %.2f Hz found at %.4f Hz (%.3f cent)" % (what, ratio, f0, found, cents))
        check(level > -60.0, "%s: Bell partial %.3f x %.2f Hz only %.1f dB" % (what, ratio, f0, level))
    print("Bell %s: worst partial error %.4f cent, weakest partial %.1f dB" % (what, worst, weakest))


mono = np.asarray(dsa.WrapDataObject(audio_object).RowData["Mono"], dtype=np.float64)
f0 = float(frequencies[0]) if len(frequencies) else 0.0
check_bell_partials("through the pipeline", mono, f0)

# MIDI: the writer's default Program (-1) takes the input's GMProgram; Program overrides it.
def program_changes(path):
    data = open(path, "rb").read()
    return [data[i + 2] for i in range(22, len(data) - 2)
            if data[i] == 0 and (data[i + 1] & 0xF0) == 0xC0 and data[i + 2] < 0x80]


bell_mid = os.path.join(outdir, "bell.mid")
SaveData(bell_mid, proxy=OutputPort(ray, 2))
check(program_changes(bell_mid) == [14], "bell.mid programs %s" % program_changes(bell_mid))
flute_mid = os.path.join(outdir, "flute.mid")
SaveData(flute_mid, proxy=OutputPort(ray, 2), Program=73)
check(program_changes(flute_mid) == [73], "flute.mid programs %s" % program_changes(flute_mid))
ray.Timbre = "Harmonic (organ)"
organ_mid = os.path.join(outdir, "organ.mid")
SaveData(organ_mid, proxy=OutputPort(ray, 2))
check(program_changes(organ_mid) == [19], "organ.mid programs %s" % program_changes(organ_mid))

# Temporal Sonification (issue 16: the Timbre on every filter that sounds): the same ray, one
# step (the Wavelet has no time steps: scanned once, with a warning) of 3 s after its 0.2 s
# marker. The step's scan is the single mode of the ray above: its Bell partials within 1 cent.
temporal = TemporalSonification(Input=ramp)
temporal.Scalars = ["POINTS", "ramp"]
temporal.Point1 = ray.Point1
temporal.Point2 = ray.Point2
temporal.TotalDuration = 3.2
temporal.MarkerDuration = 0.2
check(temporal.Timbre == "Sine", "Temporal default Timbre %s" % temporal.Timbre)
temporal.Timbre = "Bell"
temporal.UpdatePipeline()
temporal_audio = servermanager.Fetch(temporal, idx=0)
steps = servermanager.Fetch(temporal, idx=1)
check(steps.GetColumnByName("Notes").GetValue(0) == modes.RowData["Note"].GetValue(0),
      "Temporal step notes %s" % steps.GetColumnByName("Notes").GetValue(0))
check(field_value(temporal_audio, "Timbre") == "Bell", "Temporal audio Timbre %s" % field_value(temporal_audio, "Timbre"))
check(field_value(temporal_audio, "GMProgram") == "14", "Temporal audio GMProgram %s" % field_value(temporal_audio, "GMProgram"))
temporal_mono = np.asarray(dsa.WrapDataObject(temporal_audio).RowData["Mono"], dtype=np.float64)
check(len(temporal_mono) == int(3.2 * rate), "Temporal audio of %d samples" % len(temporal_mono))
check_bell_partials("Temporal Sonification step", temporal_mono[int(0.2 * rate):], f0)

# Sound Matrix Chords: two parallel rays 0.5 apart in y through the same degree interval (the
# ramp depends on x only), so every chord is the one key of the ray above, held for the 5 s.
pair = RaySonification(Input=ramp)
pair.Scalars = ["POINTS", "ramp"]
pair.Point1 = ray.Point1
pair.Point2 = ray.Point2
pair.NumberOfRays = 2
pair.SweepVector = [0.0, 0.5, 0.0]
chords = SoundMatrixChords(Input=OutputPort(pair, 3))
check(chords.Timbre == "Sine", "Chords default Timbre %s" % chords.Timbre)
chords.Timbre = "Bell"
chords.UpdatePipeline()
chords_audio = servermanager.Fetch(chords, idx=0)
notes = dsa.WrapDataObject(servermanager.Fetch(chords, idx=2))
check(set(np.asarray(notes.RowData["Frequency"])) == {f0}, "Chords notes %s" % list(np.asarray(notes.RowData["Frequency"])))
check(list(set(np.asarray(notes.RowData["GMProgram"]))) == [14], "Chords GMProgram column")
check(field_value(chords_audio, "Timbre") == "Bell", "Chords audio Timbre %s" % field_value(chords_audio, "Timbre"))
check(field_value(chords_audio, "GMProgram") == "14", "Chords audio GMProgram %s" % field_value(chords_audio, "GMProgram"))
check_bell_partials("Sound Matrix Chords", np.asarray(dsa.WrapDataObject(chords_audio).RowData["Mono"], dtype=np.float64), f0)
chords_mid = os.path.join(outdir, "bell-chords.mid")
SaveData(chords_mid, proxy=OutputPort(chords, 2))
# The key both rays hold sounds once, from ray 0: one track, one Program Change.
check(program_changes(chords_mid) == [14], "bell-chords.mid programs %s" % program_changes(chords_mid))

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("timbre: all checks passed")
