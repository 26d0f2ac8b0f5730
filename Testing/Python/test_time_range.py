"""pvpython test of the range over all time steps (issue 14, the mapping's RangeOverTime):
a drift series on disk (time_series.py: a ramp of width 1 plus 0.004 per step, 12 steps)
read as one reader with time steps, then MIDI Field and Ray Sonification at every step:
  1. per-step ranges (default): the same notes at every step (the drift is inaudible);
  2. Range Over All Time Steps: MIDI_Range is the exact min/max over the files, the keys
     follow the closed form over that range, so the drift changes notes (non-zero change);
     MIDI_RangeSource says AllTimeSteps;
  3. a .pvsm state keeps RangeOverTime, and the loaded filter maps over all steps again.
Usage: pvpython --dr test_time_range.py PLUGIN.so WORKDIR"""
import os
import shutil
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import time_series  # noqa: E402

LoadPlugin(sys.argv[1], remote=False, ns=globals())
work = sys.argv[2]
shutil.rmtree(work, ignore_errors=True)

STEPS, DRIFT, DIMS = 12, 0.004, (29, 3, 1)
MAJOR2 = [60, 62, 64, 65, 67, 69, 71, 72, 74, 76, 77, 79, 81, 83]
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def expected(values, lo, hi):
    """Closed form of the mapping: degree floor((f - lo) / ((hi - lo) / 14)), top one closed."""
    degree = np.clip(np.floor((values - lo) / ((hi - lo) / 14.0)).astype(int), 0, 13)
    return np.array(MAJOR2)[degree]


def output_at(proxy, t):
    proxy.UpdatePipeline(t)
    return dsa.WrapDataObject(proxy.GetClientSideObject().GetOutputDataObject(0))


files = time_series.write(work, STEPS, DIMS, DRIFT)
reader = XMLImageDataReader(registrationName="Drift", FileName=files)
reader.UpdatePipelineInformation()
check(list(reader.TimestepValues) == list(range(STEPS)), "the reader has time steps 0..%d" % (STEPS - 1))
all_values = np.concatenate([time_series.values(DIMS, DRIFT, t) for t in range(STEPS)])
lo, hi = all_values.min(), all_values.max()

# 1. Per-step ranges: one set of keys for every step.
midi = MIDIField(registrationName="DriftMIDI", Input=reader, Scalars=["POINTS", "f"])
per_step = [np.array(output_at(midi, t).PointData["MIDIKey"]) for t in range(STEPS)]
check(all(np.array_equal(k, per_step[0]) for k in per_step), "per-step ranges: the same notes at every step")

# 2. Over all steps: exact range, closed-form keys, changed notes.
midi.RangeOverTime = 1
changed = 0
for t in range(STEPS):
    out = output_at(midi, t)
    rng = np.array(out.FieldData["MIDI_Range"])
    # Exact: a min/max of the same doubles, no arithmetic.
    check(rng[0] == lo and rng[1] == hi, "step %d: MIDI_Range %r = [%r, %r]" % (t, rng, lo, hi))
    source = out.GetFieldData().GetAbstractArray("MIDI_RangeSource")
    check(source is not None and source.GetValue(0) == "AllTimeSteps", "step %d: range source AllTimeSteps" % t)
    keys = np.array(out.PointData["MIDIKey"])
    check(np.array_equal(keys, expected(time_series.values(DIMS, DRIFT, t), lo, hi)),
          "step %d: keys follow the closed form over the all-steps range" % t)
    changed += int(np.count_nonzero(keys != per_step[0]))
# The drift is 0.044 over the series, dd = 1.044 / 14 = 0.0746: about 0.59 degree, so most
# points move by one degree somewhere in the series; the exact count is the closed form's.
expected_changed = sum(int(np.count_nonzero(expected(time_series.values(DIMS, DRIFT, t), lo, hi) !=
                                             expected(time_series.values(DIMS, DRIFT, 0), 0.0, 1.0)))
                       for t in range(STEPS))
check(changed > 0 and changed == expected_changed,
      "over all steps the drift changes %d keys (closed form %d)" % (changed, expected_changed))

ray = RaySonification(registrationName="DriftRay", Input=reader, Scalars=["POINTS", "f"],
                      Point1=[0, 1, 0], Point2=[28, 1, 0], RangeOverTime=1)
ray.UpdatePipeline(5)
audio = ray.GetClientSideObject().GetOutputDataObject(0)
ray_range = [audio.GetFieldData().GetArray("MIDI_Range").GetValue(i) for i in range(2)]
check(ray_range == [lo, hi], "Ray Sonification maps over all steps: %r" % ray_range)

# 3. The state file keeps the option.
state = os.path.join(work, "time_range.pvsm")
SaveState(state)
ResetSession()
LoadState(state)
restored = FindSource("DriftMIDI")
check(restored is not None and restored.RangeOverTime == 1,
      "the state restores RangeOverTime = 1 (%r)" % (restored.RangeOverTime if restored else None))
if restored is not None:
    rng = np.array(output_at(restored, 3).FieldData["MIDI_Range"])
    check(rng[0] == lo and rng[1] == hi, "the restored filter maps over all steps: %r" % rng)
restored_ray = FindSource("DriftRay")
check(restored_ray is not None and restored_ray.RangeOverTime == 1, "the state restores the ray's RangeOverTime")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all time-range checks passed")
