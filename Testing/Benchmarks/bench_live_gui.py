"""Latency and CPU of live sound in the real ParaView client (issue 26), under Xvfb.

For each size n (a Wavelet of n^3 points saved as .vti here, then opened in the client):
- drag: New Ray, Snap X, the Point1 handle dragged up in 60 motions (16 ms pauses) with Sound
  while dragging on. Latency per preview: from the motion (the player's MarkEvent, in the
  motion's own event) to the first sample of its preview on the real-time loopback device's
  sample clock. CPU: the client's CPU seconds over the drag's wall seconds (all its threads),
  printed by the client at the drag's end (SONICVOLUME_SCRUB_STATS).
- pointer: Listen at the pointer on, 40 hovers over the field shown as its middle Slice, as
  Surface (image data both: the dock intersects the view ray with the plane or the box), and
  over Extract Surface of it (polydata: ParaView's hardware picking). Latency per note: from the
  motion to the first sample of its note.
QtTesting plays an event only once the client is idle, so a motion never waits behind the
previous one here: these are the latencies of one motion, not of a queue (bench_scrub.py
measures a drag at 60 Hz, where motions do wait).

Usage: python3 bench_live_gui.py BUILD_DIR [--sizes 256 512] [--json out.json]
(needs Xvfb, pvpython, paraview; the script makes its data in a temporary folder)"""
import argparse
import csv
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

parser = argparse.ArgumentParser()
parser.add_argument("build")
parser.add_argument("--sizes", type=int, nargs="+", default=[256, 512])
parser.add_argument("--json")
args = parser.parse_args()
here = os.path.dirname(os.path.abspath(__file__))
build = os.path.abspath(args.build)
plugins = os.path.join(build, "SonicVolume")
with_xvfb = [os.path.join(here, "..", "run_with_xvfb.sh"), "Xvfb"]
VIEW = ("pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/"
        "MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport")
BODY = "pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body"
OPEN = ('  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />\n'
        '  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="%s" />\n'
        '  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />\n')


def event(obj, command, arguments=""):
    return '  <pqevent object="%s" command="%s" arguments="%s" />\n' % (obj, command, arguments)


def drag_script(path):
    xml = OPEN % path
    xml += event(BODY + "/RaysSection/NewRay", "activate") + event(BODY + "/RaysSection/SnapX", "activate")
    xml += event(VIEW, "mouseMove", "(0.22,0.497,0,0,0)") + event(VIEW, "mousePress", "(0.22,0.497,1,1,0)")
    for k in range(1, 61):
        xml += event(VIEW, "mouseMove", "(0.22,%.4f,1,1,0)" % (0.497 - 0.004 * k))
        xml += event("pqClientMainWindow", "pause", "16")
    xml += event(VIEW, "mouseRelease", "(0.22,%.4f,1,0,0)" % (0.497 - 0.004 * 60))
    xml += event("pqClientMainWindow", "pause", "800")
    return xml


def pointer_script(path, shown):
    """40 hovers over the field shown as `shown`: "Slice" or "Surface" (image data: the dock
    intersects the view ray with the slice's plane or the block's box), or "Extract Surface"
    (polydata: ParaView's hardware picking)."""
    xml = OPEN % path
    combo = "pqClientMainWindow/representationToolbar/displayRepresentation/comboBox"
    if shown == "Extract Surface":
        xml += event("pqClientMainWindow/menubar", "activate", "menuFilters")
        xml += event("pqClientMainWindow/menubar/menuFilters/Alphabetical", "activate", "DataSetSurfaceFilter")
        xml += event("pqClientMainWindow/propertiesDock/propertiesPanel/Accept", "activate")
    else:
        xml += event(combo, "activated", shown)
    xml += event(BODY + "/RaysSection/NewRay", "activate")
    xml += event(BODY + "/LiveSection/LiveSound/Pointer", "set_boolean", "true")
    for k in range(40):
        xml += event(VIEW, "mouseMove", "(%.4f,0.30,0,0,0)" % (0.25 + 0.012 * k))
        xml += event("pqClientMainWindow", "pause", "120")
    xml += event("pqClientMainWindow", "pause", "500")
    return xml


def run(script, work, name):
    xml = os.path.join(work, name + ".xml")
    capture = os.path.join(work, name + ".wav")
    with open(xml, "w") as f:
        f.write('<?xml version="1.0" ?>\n<pqevents>\n' + script + "</pqevents>\n")
    env = dict(os.environ, ALSOFT_CONF="/dev/null", SONICVOLUME_AUDIO_DEVICE="loopback-realtime",
               SONICVOLUME_AUDIO_CAPTURE=capture, SONICVOLUME_SCRUB_STATS="1")
    out = subprocess.run(with_xvfb + ["paraview", "--dr", "--plugin-search-paths=" + plugins,
                                      "--plugins=SonicVolume", "--test-script=" + xml, "--exit"],
                         env=env, capture_output=True, text=True, timeout=1800)
    if out.returncode != 0:
        sys.stderr.write(out.stdout + out.stderr)
        raise RuntimeError("the client failed on " + name)
    rows = list(csv.DictReader(open(capture + ".renders.csv")))
    return rows, out.stdout


def latencies(rows):
    values = sorted((float(r["OutputFrame"]) - float(r["EventFrame"])) / float(r["ClockRate"]) * 1000
                    for r in rows if float(r["OutputFrame"]) >= 0)
    if not values:
        return {"n": 0}
    p95 = values[min(len(values) - 1, int(round(0.95 * (len(values) - 1))))]
    return {"n": len(values), "median_ms": round(statistics.median(values), 1),
            "p95_ms": round(p95, 1), "max_ms": round(values[-1], 1)}


results = []
with tempfile.TemporaryDirectory() as work:
    for n in args.sizes:
        data = os.path.join(work, "wavelet%d.vti" % n)
        half = n // 2
        subprocess.run(["pvpython", "--dr", "-c",
                        "from paraview.simple import *; w = Wavelet(WholeExtent=[%d, %d] * 3); "
                        "SaveData(%r, proxy=w)" % (-half, half - 1, data)], check=True)
        rows, stdout = run(drag_script(data), work, "drag%d" % n)
        stats = re.search(r"sonicvolume scrub: (\d+) previews, (\d+) motions folded, .*: ([0-9.]+) cores", stdout)
        drag = dict(latencies(rows), kind="drag", points="%d^3" % n)
        if stats:
            drag.update(previews=int(stats.group(1)), folded=int(stats.group(2)), cores=float(stats.group(3)))
        print(json.dumps(drag))
        for shown, kind in (("Slice", "pointer on image data shown as Slice (its plane)"),
                            ("Surface", "pointer on image data shown as Surface (its box)"),
                            ("Extract Surface", "pointer on Extract Surface (ParaView's hardware picking)")):
            rows, _ = run(pointer_script(data, shown), work, "pointer%d" % n)
            row = dict(latencies(rows), kind=kind, points="%d^3" % n)
            print(json.dumps(row))
            sys.stdout.flush()
            results.append(row)
        results.append(drag)
        sys.stdout.flush()
if args.json:
    with open(args.json, "w") as f:
        json.dump(results, f, indent=1)
