"""pvpython test of Temporal Sonification on ParaView's readers: a .vti file series and a .pvd
(temporal_series.py writes them into OUTDIR), the alarm at the step that changes with its
closed-form cents, the per-step notes and audio against Ray Sonification of each step alone,
and AlarmTimesInfo. Usage: pvpython --dr test_temporal_sonification.py PLUGIN.so OUTDIR"""
import os
import sys
import wave

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import temporal_series as series  # noqa: E402

LoadPlugin(sys.argv[1], remote=False, ns=globals())
outdir = sys.argv[2]
files, pvd = series.write(outdir)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def column(table, name):
    return np.asarray(table.RowData[name])


def notes_of(table):
    array = table.VTKObject.GetColumnByName("Notes")
    return [array.GetValue(i) for i in range(array.GetNumberOfValues())]


def temporal(reader, array):
    ts = TemporalSonification(Input=reader)
    ts.Scalars = ["POINTS", array]
    ts.Point1 = series.POINT1
    ts.Point2 = series.POINT2
    ts.TotalDuration = 8.0  # 1 s slots: 0.2 s marker, 0.8 s scan
    ts.SampleRate = 16000
    return ts


readers = {
    "vti series": XMLImageDataReader(FileName=files),
    "pvd": PVDReader(FileName=pvd),
}
tables = {}
for label, reader in readers.items():
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    check(len(times) == series.STEPS, "%s: %d time steps" % (label, len(times)))

    # The alarm: constant steps 0-4, a uniform change at 5 with continuous pitch.
    ts = temporal(reader, "u")
    ts.ContinuousPitch = 1
    ts.UseCustomRange = 1
    ts.CustomRange = [0.0, 4.0]
    steps = dsa.WrapDataObject(servermanager.Fetch(ts, idx=1))
    alarm = column(steps, "Alarm")
    expected_alarm = [1 if s == series.CHANGE_STEP else 0 for s in range(series.STEPS)]
    check(list(alarm) == expected_alarm, "%s: alarms %s" % (label, list(alarm)))
    cents = column(steps, "MaxCentsFromPrevious")
    # 0.1 cent: the product's requirement.
    check(abs(cents[series.CHANGE_STEP] - series.closed_form_cents()) < 0.1,
          "%s: change %.6f cents, closed form %.6f" % (label, cents[series.CHANGE_STEP],
                                                       series.closed_form_cents()))
    check(np.all(np.delete(cents, series.CHANGE_STEP) == 0.0), "%s: cents %s" % (label, cents))
    check(list(column(steps, "Time")) == times, "%s: Time column %s" % (label, column(steps, "Time")))
    ts.UpdatePropertyInformation()
    alarm_times = ts.GetProperty("AlarmTimesInfo").GetElement(0)
    check(alarm_times == "%.17g" % times[series.CHANGE_STEP],
          "%s: AlarmTimesInfo %r" % (label, alarm_times))

    # Agreement with Ray Sonification on each step alone (ForceTime pins the step).
    ts_g = temporal(reader, "g")
    steps_g = dsa.WrapDataObject(servermanager.Fetch(ts_g, idx=1))
    audio = dsa.WrapDataObject(servermanager.Fetch(ts_g, idx=0))
    mono = column(audio, "Mono")
    check(len(mono) == 8 * 16000, "%s: sequence of %d samples" % (label, len(mono)))
    # The sequence through the WAV writer, as Ray Sonification's audio (16-bit PCM mono).
    path = os.path.join(outdir, "sequence_%s.wav" % label.replace(" ", "_"))
    SaveData(path, proxy=OutputPort(ts_g, 0))
    with wave.open(path) as sound:
        check((sound.getnframes(), sound.getframerate(), sound.getnchannels()) == (len(mono), 16000, 1),
              "%s: WAV %d frames at %d Hz, %d channels" % (label, sound.getnframes(),
                                                          sound.getframerate(), sound.getnchannels()))
    onsets = column(steps_g, "SequenceOnset")
    notes = notes_of(steps_g)
    tables[label] = (notes, column(steps_g, "Alarm"), column(steps_g, "MaxCentsFromPrevious"),
                     column(steps_g, "AddedFromPrevious"), column(steps_g, "RemovedFromPrevious"))
    for s, time in enumerate(times):
        pinned = ForceTime(Input=reader, ForcedTime=time, IgnorePipelineTime=1)
        ray = RaySonification(Input=pinned, Scalars=["POINTS", "g"], Point1=series.POINT1,
                              Point2=series.POINT2, TotalDuration=0.8, SampleRate=16000)
        modes = dsa.WrapDataObject(servermanager.Fetch(ray, idx=2))
        keys = column(modes, "MIDIKey")
        names = modes.VTKObject.GetColumnByName("Note")
        expected = " ".join(names.GetValue(i) for i in range(len(keys)) if keys[i] >= 0)
        check(notes[s] == expected, "%s step %d: notes %r, Ray Sonification %r"
              % (label, s, notes[s], expected))
        ray_mono = column(dsa.WrapDataObject(servermanager.Fetch(ray, idx=0)), "Mono")
        start = int(round((onsets[s] + 0.2) * 16000))
        n = min(len(ray_mono), (s + 1) * 16000 - start)
        # Exact: the same core march, modes and synthesis on the same values.
        difference = float(np.max(np.abs(mono[start:start + n] - ray_mono[:n])))
        check(n >= 0.8 * 16000 - 1 and difference == 0.0,
              "%s step %d: %d samples, max |difference| %g" % (label, s, n, difference))
        Delete(ray)
        Delete(pinned)
    check(len(notes[0].split()) > 2, "%s: the field gives several notes: %r" % (label, notes[0]))

# The contract's pvpython names (the labels give them: "Alarm Threshold (cents)" would not).
ts = temporal(readers["pvd"], "g")
for name in ("AlarmThresholdCents", "AlarmChangedModes", "AlarmAgainst", "ReferenceStep",
             "MarkerDuration", "TotalDuration", "SampleRate", "MarchMethod", "StepSize"):
    check(hasattr(ts, name), "no pvpython property %s" % name)

# The animation time, as ParaView's views ask for it, does not re-run the sweep.
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
view = CreateView("SpreadSheetView")
Show(OutputPort(ts, 1), view)
Render(view)


def sweeps():
    ts.UpdatePropertyInformation()
    return ts.GetProperty("NumberOfSweepsInfo").GetElement(0)


before = sweeps()
for time in series.TIMES[1:4]:
    scene.AnimationTime = time
    Render(view)
check(before == 1 and sweeps() == 1,
      "sweeps %d then %d after three animation times" % (before, sweeps()))
# A sound setting re-sounds the cached steps; a change of the ray sweeps again.
ts.MarkerDuration = 0.1
Render(view)
check(sweeps() == 1, "a MarkerDuration change re-sounds the cache: %d sweep(s)" % sweeps())
ts.Point2 = [ts.Point2[0] * 0.9, ts.Point2[1], ts.Point2[2]]
Render(view)
check(sweeps() == 2, "a Point2 change gives a new sweep: %d" % sweeps())

# The two readers give the same table (times aside: the file series numbers its steps).
a, b = tables["vti series"], tables["pvd"]
check(a[0] == b[0] and all(np.array_equal(x, y) for x, y in zip(a[1:], b[1:])),
      "the .vti series and the .pvd disagree")
print("alarms at", list(np.nonzero(a[1])[0]), "notes", a[0][:2])
sys.exit(1 if failures else 0)
