"""SonicVolume temporal demo (issue 14): a vortex approaching a scan ray, heard as one sequence,
with an alarm at the step whose change passes the threshold.

Data/vortex_series.pvd (10 steps written by Data/make_vortex_series.py: one vortex of a
triangular Abrikosov lattice moves 0.01 xi per step towards a horizontal ray) is read, and
Temporal Sonification marches the same ray at every step with the mapping over all time steps
(Range Over All Time Steps: the same value is the same note at every step), compares each step
with the previous one and puts the alarm earcon at the start of each alarmed step's slot.
Writes into OUTDIR (default ./out):
  temporal_demo.wav        the whole sequence (steps, markers, earcons), 16-bit PCM
  temporal_demo_steps.csv  the steps table (notes, changes, Alarm) of each step
and checks (exit 1 otherwise) that the alarm fires at TRUTH_STEP of make_vortex_series.py (the
first step whose notes change on the ray, by the closed form written there) and at no step
before it.

Run:  pvpython --dr Data/temporal_demo.py [OUTDIR] --plugin PATH
"""
import argparse
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from paraview.simple import *  # noqa: E402,F401,F403
import make_vortex_series as series  # noqa: E402

SERIES = os.path.join(HERE, "vortex_series.pvd")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("outdir", nargs="?", default="out")
    parser.add_argument("--plugin", required=True, help="SonicVolume.so")
    args = parser.parse_args()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    os.makedirs(args.outdir, exist_ok=True)

    reader = PVDReader(registrationName="VortexSeries", FileName=SERIES)
    reader.UpdatePipelineInformation()
    point1, point2 = series.ray_points()
    temporal = TemporalSonification(registrationName="Temporal", Input=reader, Scalars=["POINTS", "psi2"],
                                    Point1=point1, Point2=point2, RangeOverTime=1, Scale="Major",
                                    Octaves=2, TonicKey=60, TotalDuration=20.0, AlarmChangedModes=1,
                                    AlarmAgainst="Previous Step")
    # By its XML name (the label "Alarm Threshold (cents)" gives Python no clean attribute).
    temporal.GetProperty("AlarmThresholdCents").SetData(50.0)
    temporal.UpdatePipeline()
    wav = os.path.join(args.outdir, "temporal_demo.wav")
    csv_path = os.path.join(args.outdir, "temporal_demo_steps.csv")
    SaveData(wav, proxy=OutputPort(temporal, 0))
    SaveData(csv_path, proxy=OutputPort(temporal, 1))

    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    alarms = [int(float(r["Alarm"])) for r in rows]
    print("step  time  modes  added  removed  cents  alarm")
    for r in rows:
        print("%4s %5s %6s %6s %8s %6s %6s" % (r["Step"], r["Time"], r["NumberOfModes"], r["AddedFromPrevious"],
                                              r["RemovedFromPrevious"], r["MaxCentsFromPrevious"], r["Alarm"]))
    first = alarms.index(1) if 1 in alarms else None
    truth = series.TRUTH_STEP
    problems = []
    if len(rows) != series.STEPS:
        problems.append("%d steps in the table, expected %d" % (len(rows), series.STEPS))
    if first != truth:
        problems.append("the first alarm is at step %r, the truth is step %d" % (first, truth))
    if any(alarms[:truth]):
        problems.append("alarms before step %d: %r" % (truth, alarms[:truth]))
    temporal.UpdatePropertyInformation()
    times = [float(t) for t in str(temporal.GetPropertyValue("AlarmTimesInfo")).split()]
    if not times or times[0] != float(rows[truth]["Time"]):
        problems.append("AlarmTimesInfo %r does not start at step %d's time" % (times, truth))
    if not os.path.getsize(wav) > 44:
        problems.append("%s is empty" % wav)
    if problems:
        for p in problems:
            print("FAIL:", p)
        sys.exit(1)
    print("temporal demo: the alarm fires at step %d (t = %s), the known truth, and at no step before; wrote %s, %s"
          % (truth, rows[truth]["Time"], wav, csv_path))


if __name__ == "__main__":
    main()
