"""GUI latency benchmark (issue 27): what a user waits for in the real ParaView client, from
an action to the view updated (or the first sound), against a built-in action of the same kind
(adding a Slice) in the same run.

    pvpython --no-mpi --dr Testing/Benchmarks/bench_gui_latency.py BUILD FOLDER [--size 256] [--rounds 5]

BUILD is the build folder (its SonicVolume plugin and lib/libSonicLatencyProbe.so, the probe
this script preloads into the client: Testing/Benchmarks/GUILatency). FOLDER keeps the data it
writes (a SIZE^3 Wavelet as field.vti, a four-step SIZE^3 series with one alarm at t = 30 as
alarm_series.pvd) for later runs. Each round starts a fresh client on its own Xvfb (1280x1024
screen, default window size, through Testing/run_with_xvfb.sh) with OpenAL's wave-file backend
as the sound device, and plays two QtTesting scripts:
  field:  open field.vti; New Ray; Play (first sound); Run query "G4 A4 B4", Exact with
          Tolerance 1 (Note Pattern Query on the field, its matches shown); select the first
          match.
  slice:  the yardstick, on the same freshly opened field: Filters > Alphabetical > Slice,
          and Apply.
  alarms: open alarm_series.pvd; Temporal Sonification; the built-in yardstick of a time
          change, Next Frame (t = 10 -> 20: ParaView reads the step and its data information);
          select the alarm in the dock's Time section (t = 20 -> 30, the same work).
Every timed action is followed by a wait in which the client runs freely (process_events);
the probe reports, per action, the end of its last render (view_ms) and the first position
report of the player (sound_ms, 33 ms resolution), from the moment the script plays the action.
Prints a table of medians (min..max) over the rounds and the ratios to the Slice, for the wall
time a user waits and for the client's CPU time in the same window (the work, whatever else
runs on the machine; the load average is printed too).
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

import numpy as np

from paraview.simple import SaveData, Wavelet, Delete  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
from vtkmodules.util.numpy_support import numpy_to_vtk

HERE = os.path.dirname(os.path.abspath(__file__))
DOCK = "pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body"
ACCEPT = "pqClientMainWindow/propertiesDock/propertiesPanel/Accept"

parser = argparse.ArgumentParser()
parser.add_argument("build")
parser.add_argument("folder")
parser.add_argument("--size", type=int, default=256)
parser.add_argument("--rounds", type=int, default=5)
parser.add_argument("--json", help="write the per-round numbers here")
args = parser.parse_args()
build = os.path.abspath(args.build)
folder = os.path.abspath(args.folder)
os.makedirs(folder, exist_ok=True)
probe = os.path.join(build, "lib", "libSonicLatencyProbe.so")
if not os.path.exists(probe):
    sys.exit("no %s: build the GUI first" % probe)


def write_image(path, values, n):
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetSpacing(1.0 / (n - 1), 1.0 / (n - 1), 1.0 / (n - 1))
    array = numpy_to_vtk(values.ravel(), deep=1)
    array.SetName("field")
    image.GetPointData().SetScalars(array)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    writer.SetCompressorTypeToNone()
    writer.Write()


n = args.size
field = os.path.join(folder, "field_%d.vti" % n)
if not os.path.exists(field):
    wavelet = Wavelet(WholeExtent=[0, n - 1, 0, n - 1, 0, n - 1])
    SaveData(field, proxy=wavelet, DataMode="Appended", EncodeAppendedData=0, CompressorType="None")
    Delete(wavelet)
series = os.path.join(folder, "alarm_series_%d.pvd" % n)
if not os.path.exists(series):
    # make_alarm_series.py's field at SIZE^3: the ramp (x + y + z) / 3, and from step 2 on 0.95
    # in its middle third, so the diagonal ray's notes change at t = 30 only.
    axis = np.linspace(0.0, 1.0, n, dtype=np.float32)
    z, y, x = np.meshgrid(axis, axis, axis, indexing="ij")
    ramp = (x + y + z) / 3.0
    entries = []
    for step, time in enumerate((10.0, 20.0, 30.0, 40.0)):
        values = ramp.copy()
        if step >= 2:
            values[(ramp > 1.0 / 3.0) & (ramp < 2.0 / 3.0)] = 0.95
        name = "alarm_series_%d_%d.vti" % (n, step)
        write_image(os.path.join(folder, name), values.astype(np.float32), n)
        entries.append('    <DataSet timestep="%g" part="0" file="%s"/>' % (time, name))
    with open(series, "w") as pvd:
        pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        pvd.write("\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")


def event(obj, command, arguments=""):
    return '  <pqevent object="%s" command="%s" arguments="%s" />\n' % (obj, command, arguments)


def timed(label, obj, command, arguments="", wait=2000):
    return (event("", "comment", "label: " + label) + event(obj, command, arguments) +
            event("pqClientMainWindow", "process_events", str(wait)))


def open_file(path):
    return (event("pqClientMainWindow/MainControlsToolbar/actionOpenData", "activate") +
            event("pqClientMainWindow/FileOpenDialog", "filesSelected", path) +
            event(ACCEPT, "activate") + event("pqClientMainWindow", "process_events", "1000"))


field_script = ("<?xml version=\"1.0\" ?>\n<pqevents>\n" + open_file(field) +
                timed("New Ray", DOCK + "/RaysSection/NewRay", "activate") +
                timed("Play", DOCK + "/TransportSection/Transport/Play", "activate", wait=1500) +
                event(DOCK + "/TransportSection/Transport/Stop", "activate") +
                event(DOCK + "/QuerySection/NoteQuery/PatternText", "set_string", "G4 A4 B4") +
                event(DOCK + "/QuerySection/NoteQuery/MatchMode", "set_string", "Exact") +
                event(DOCK + "/QuerySection/NoteQuery/Tolerance", "set_int", "1") +
                timed("Run query", DOCK + "/QuerySection/NoteQuery/RunQuery", "activate", wait=4000) +
                timed("Select match", DOCK + "/QuerySection/NoteQuery/Matches", "setCurrent", "0.0") +
                "</pqevents>\n")
# The yardstick in a client of its own, on the same field as New Ray sees it (nothing else
# shown yet), so that what the other actions leave in the view does not slow it.
slice_script = ("<?xml version=\"1.0\" ?>\n<pqevents>\n" + open_file(field) +
                timed("Slice (menu)", "pqClientMainWindow/menubar/menuFilters/Alphabetical",
                      "activate", "Cut") +
                timed("Slice (Apply)", ACCEPT, "activate", wait=3000) +
                "</pqevents>\n")
alarm_script = ("<?xml version=\"1.0\" ?>\n<pqevents>\n" + open_file(series) +
                event("pqClientMainWindow/menubar", "activate", "menuFilters") +
                event("pqClientMainWindow/menubar/menuFilters/Sonification", "activate",
                      "TemporalSonification") +
                event(ACCEPT, "activate") + event("pqClientMainWindow", "process_events", "2000") +
                timed("Next Frame", "pqClientMainWindow/VCRToolbar/actionVCRNextFrame", "activate",
                      wait=3000) +
                timed("Jump to alarm", DOCK + "/TimeSection/TimeAlarm/AlarmList", "setCurrent", "0.0",
                      wait=3000) +
                "</pqevents>\n")


def run_client(script_text, name, work):
    script = os.path.join(work, name + ".xml")
    with open(script, "w") as f:
        f.write(script_text)
    log = os.path.join(work, name + ".jsonl")
    if os.path.exists(log):
        os.remove(log)
    conf = os.path.join(work, "alsoft.conf")
    with open(conf, "w") as f:
        f.write("[general]\ndrivers=wave\n[wave]\nfile=%s\n" % os.path.join(work, "played.wav"))
    # Not the driver's MPI session (pvpython's Open MPI variables would make the client a
    # singleton of it).
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    env["ALSOFT_CONF"] = conf
    # The probe is preloaded into the client only (not Xvfb or the shell around it).
    command = [os.path.join(HERE, "..", "run_with_xvfb.sh"), shutil.which("Xvfb"), "env",
               "LD_PRELOAD=" + probe, "SONICVOLUME_LATENCY_LOG=" + log,
               shutil.which("paraview"), "--dr", "--plugin-search-paths=%s" % os.path.join(build, "SonicVolume"),
               "--plugins=SonicVolume", "--test-script=%s" % script, "--exit"]
    result = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, timeout=900)
    if result.returncode != 0 or not os.path.exists(log):
        sys.exit("%s failed (exit %d):\n%s" % (name, result.returncode, result.stdout[-4000:]))
    with open(log) as f:
        return [json.loads(line) for line in f]


labels = ["New Ray", "Play", "Run query", "Select match", "Jump to alarm", "Next Frame",
          "Slice (menu)", "Slice (Apply)"]
SLICE = "Slice (menu + Apply)"
wall = {label: [] for label in labels + [SLICE]}
cpu = {label: [] for label in labels + [SLICE]}
loads = []
work = tempfile.mkdtemp(prefix="bench-gui-latency-")
try:
    for r in range(args.rounds):
        loads.append(os.getloadavg()[0])
        records = (run_client(field_script, "field", work) + run_client(slice_script, "slice", work) +
                   run_client(alarm_script, "alarms", work))
        by_label = {rec["event"]: rec for rec in records}
        for label in labels:
            rec = by_label.get(label)
            if rec is None:
                sys.exit("the probe reported no %r: %s" % (label, records))
            # Play: to the first sound; the rest: to the view updated.
            wall[label].append(rec["sound_ms"] if label == "Play" else rec["view_ms"])
            cpu[label].append(rec["sound_cpu_ms"] if label == "Play" else rec["cpu_ms"])
        for table in (wall, cpu):
            table[SLICE].append(table["Slice (menu)"][-1] + table["Slice (Apply)"][-1])
        print("round %d (load %.1f): %s" % (r + 1, loads[-1], ", ".join(
            "%s %.0f" % (k, v[-1]) for k, v in wall.items())), flush=True)
finally:
    shutil.rmtree(work, ignore_errors=True)


def summary(values):
    return statistics.median(values), min(values), max(values)


slice_wall = statistics.median(wall[SLICE])
slice_cpu = statistics.median(cpu[SLICE])
print("\n%d rounds, %d³, load average %.1f..%.1f (1 min, at each round's start)" % (
    args.rounds, n, min(loads), max(loads)))
print("| action | waited ms, median (min..max) | ÷ Slice | CPU ms, median | ÷ Slice | ≤ 300 ms | ≤ 1.5× Slice |")
print("|---|---:|---:|---:|---:|:-:|:-:|")
for label in wall:
    m, lo, hi = summary(wall[label])
    c = statistics.median(cpu[label])
    print("| %s | %.0f (%.0f..%.0f) | %.2f | %.0f | %.2f | %s | %s |" % (
        label, m, lo, hi, m / slice_wall, c, c / slice_cpu, "yes" if m <= 300 else "no",
        "yes" if m <= 1.5 * slice_wall else "no"))
jump, frame = statistics.median(wall["Jump to alarm"]), statistics.median(wall["Next Frame"])
print("\nJump to alarm ÷ Next Frame (the built-in time change): %.2f (CPU %.2f)" % (
    jump / frame, statistics.median(cpu["Jump to alarm"]) / statistics.median(cpu["Next Frame"])))
if args.json:
    with open(args.json, "w") as f:
        json.dump({"size": n, "rounds": args.rounds, "load": loads, "wall_ms": wall, "cpu_ms": cpu},
                  f, indent=1)
