r"""SonicVolume's speed goals as a pvpython user meets them, one field size at a time.

    pvpython Testing/Benchmarks/bench_speed.py [--plugin SO] [--sizes 64,128,256,512]
             [--with-1024] [--runs 7] [--runs-1024 3] [--check-max 256]
             [--smp-backend Sequential|STDThread|TBB] [--compute-all] [--json OUT.json]
             [--no-pipeline-cases] [--no-snapshot] [--pvpython EXE]

    e.g.  pvpython Testing/Benchmarks/bench_speed.py --sizes 64,128 --json /tmp/speed.json
          pvpython Testing/Benchmarks/bench_speed.py --with-1024 --no-pipeline-cases

A benchmark, not a test: it never fails on time (it fails only if a check fails). The command
above is the driver: it runs every size in its own `pvpython --dr` process (this file again,
with `--child N`), so that each size's peak RSS (getrusage ru_maxrss) is its own and one size's
heap cannot slow the next. The driver needs no ParaView, so `python3 bench_speed.py ...` works
too. The plugin defaults to <repo>/build/SonicVolume/SonicVolume.so;
the driver copies it (and libSonicVolumeFilters.so) once it has not changed for 10 s and runs
every size on that copy, so a rebuild during the run cannot mix builds (--no-snapshot: don't).

The field is the N^3 float32 f = sin(2 pi u) cos(2 pi v) cos(pi w) of bench_python_calculator.py
(make_field, bit for bit; built here slab by slab so that no N^3 float64 temporary inflates the
peak RSS), fed to the filters through a TrivialProducer (the vtkImageData shares the numpy
array's memory). The timed cases, each a time.perf_counter() around UpdatePipeline():

  copy          a.copy() of the float32 numpy field: the yardstick (several per round)
  midi_rerun    MIDI Field (Major, 2 octaves, tonic 60) re-run after TonicKey 60 -> 62, and
                after 62 -> 60 (both counted, so the other cases always see tonic 60)
  midi_first    a NEW MIDIField proxy on the same input, first UpdatePipeline, then Delete()
                (midi_create: the proxy's creation before it, timed apart)
  calc          Python Calculator with bench_python_calculator's THRESHOLDS expression (the
                same MIDI keys: checked against MIDIKey with servermanager.Fetch for sizes <=
                --check-max, before and after timing); skipped at 1024^3, where its float64
                temporaries would swap
  ray_move      Ray Sonification on the float field (not the MIDI output), TotalDuration 3 s,
                otherwise defaults: Point1 moved by a fraction of a voxel, UpdatePipeline on the
                filter; nothing is fetched
  ray_first     a NEW RaySonification proxy, first UpdatePipeline
  query         Note Pattern Query, ScanDirection Y, on a MIDI Field output's MIDIKey, re-run
                after the Pattern changes ("C4 D4 E4" <-> "D4 E4 F4")
  query_first   a NEW NotePatternQuery proxy, first UpdatePipeline
  midi_consumer MIDI Field re-run (TonicKey toggled) with the query downstream, which holds
                its previous output (a user's pipeline MIDI Field -> query): MIDI Field cannot
                reuse arrays someone else holds, and ParaView gathers the data information of
                a proxy with consumers after every UpdatePipeline (the consumers' array
                domains). This is why the query reads a second MIDI Field proxy: midi_rerun is
                MIDI Field with no consumer.
  query_after_midi  that query's re-run after the MIDI change (the pipeline's second half)
  midi_info     the data information alone after a MIDI Field re-run (once per round, after
                the first midi_rerun sample, outside its timer):
                midi.SMProxy.GetDataInformation(0), ranges of every array of the output
  overhead      MIDI Field re-run on a 2^3 field: pvpython's and ParaView's own cost of one
                property change + UpdatePipeline, which no filter can go below
  copy_warm     numpy.copyto into a buffer already touched: the copy without page faults

First runs do not pay for the field's range when the filter asks the array for it
(vtkDataArray::GetFiniteRange caches it on the array): ParaView gathered the producer's data
information, ranges included, when the first filter was created on it, as it does for any
source in pvpython or the GUI.

Every case runs once untimed (warm-up), then --runs rounds, the order of the cases rotated by
one every round so that all of them see the same machine noise. Tables quote medians with
min..max; ratios are ratios of medians. Persistent proxies are checked to have re-executed
(their output's MTime moved), so a number can never be the time of a no-op.

It runs with the plugin as it is today (MIDIKey int, ScaleDegree and Frequency always) and
with one whose MIDIKey is signed char and whose ScaleDegree/Frequency exist only when
ComputeScaleDegree/ComputeFrequency are on: those properties are looked up with
ListProperties() and left at their defaults unless --compute-all.
"""
import argparse
import hashlib
import json
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
DEFAULT_PLUGIN = os.path.join(REPO, "build", "SonicVolume", "SonicVolume.so")

# The goals, as ratios of medians (ray_move: absolute).
GOAL_RERUN = 2.0     # midi_rerun <= 2x copy
GOAL_FIRST = 5.0     # midi_first <= 5x copy
GOAL_CALC = 20.0     # calc >= 20x midi_rerun
GOAL_RAY_S = 0.005   # ray_move <= 5 ms
GOAL_QUERY = 4.0     # query <= 4x copy
GOAL_LARGE = 4.0     # at >= 512^3: midi_first, query and ray_first each <= 4x copy
LARGE = 512

PATTERNS = ("C4 D4 E4", "D4 E4 F4")  # both occur in this smooth field in C major
# Copies per round: many where they are cheap (the yardstick should be a solid median).
COPIES_PER_ROUND = {64: 15, 128: 9, 256: 5, 512: 3, 1024: 3}


# ---------------------------------------------------------------------------------------------
# Driver (no ParaView needed)

def machine_info(plugin):
    def run(*cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return "?"

    def read(path):
        try:
            with open(path) as f:
                return f.read().strip()
        except OSError:
            return "?"

    cpu = "?"
    for line in read("/proc/cpuinfo").splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    mem = "?"
    for line in read("/proc/meminfo").splitlines():
        if line.startswith("MemTotal:"):
            mem = "%.1f GiB" % (int(line.split()[1]) / 1048576.0)
    # The plugin may be built from uncommitted sources (someone rewriting the filters): say so.
    dirty = run("git", "-C", REPO, "status", "--porcelain", "--", "Filters", "Plugin", "XML")
    return {
        "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "uname": " ".join(platform.uname()[i] for i in (0, 2, 4)),
        "nproc": run("nproc"),
        "cpu": cpu,
        "memory": mem,
        "thp": read("/sys/kernel/mm/transparent_hugepage/enabled"),
        "git": run("git", "-C", REPO, "rev-parse", "--short", "HEAD"),
        "git_dirty_files_in_Filters_Plugin_XML": len([l for l in dirty.splitlines() if l.strip()])
                                                 if dirty != "?" else "?",
        "plugin": plugin,
        "plugin_mtime_utc": (time.strftime("%Y-%m-%dT%H:%M:%SZ",
                                           time.gmtime(os.path.getmtime(plugin)))
                             if os.path.exists(plugin) else "missing"),
        "env": {k: os.environ[k] for k in ("VTK_SMP_BACKEND_IN_USE", "VTK_SMP_MAX_THREADS",
                                           "GLIBC_TUNABLES", "OMP_NUM_THREADS")
                if k in os.environ},
        "load_avg_start": read("/proc/loadavg").split()[:3],
    }


def sha1(path):
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:12]


def snapshot_plugin(plugin, wait_s=600):
    """Copies SonicVolume.so and the libraries beside it (libSonicVolumeFilters.so) to a
    temporary directory, once the build has left them alone for 10 s, so that every size
    measures the same build even if the plugin is relinked meanwhile (a relink truncates the
    file: a pvpython starting then cannot load it). The children find the copied
    libSonicVolumeFilters.so through LD_LIBRARY_PATH, which the dynamic loader searches before
    the build tree's RUNPATH. Returns (directory, copied plugin, {file: sha1})."""
    src = os.path.dirname(os.path.abspath(plugin))
    names = [os.path.basename(plugin)] + sorted(
        f for f in os.listdir(src) if f.startswith("lib") and ".so" in f)
    deadline = time.time() + wait_s
    while True:
        paths = [os.path.join(src, f) for f in names]
        settled = all(os.path.getsize(p) > 0 and time.time() - os.path.getmtime(p) > 10
                      for p in paths if os.path.exists(p))
        if settled and os.path.exists(plugin):
            break
        if time.time() > deadline:
            sys.exit("the plugin in %s keeps changing (a build running?)" % src)
        print("waiting for the plugin build to settle ...", flush=True)
        time.sleep(10)
    tmp = tempfile.mkdtemp(prefix="sonicvolume-plugin-")
    for f in names:
        shutil.copy2(os.path.join(src, f), os.path.join(tmp, f))
    return tmp, os.path.join(tmp, names[0]), {f: sha1(os.path.join(tmp, f)) for f in names}


def driver(args):
    pvpython = args.pvpython or os.environ.get("PVPYTHON") or shutil.which("pvpython")
    if not pvpython:
        sys.exit("pvpython not found: pass --pvpython")
    if not os.path.exists(args.plugin):
        sys.exit("plugin not found: %s (build first)" % args.plugin)
    info = machine_info(args.plugin)
    env = dict(os.environ)
    plugin = args.plugin
    snapshot = None
    if not args.no_snapshot:
        snapshot, plugin, info["plugin_sha1"] = snapshot_plugin(args.plugin)
        env["LD_LIBRARY_PATH"] = snapshot + (":" + env["LD_LIBRARY_PATH"]
                                             if env.get("LD_LIBRARY_PATH") else "")
    sizes = list(args.sizes)
    if args.with_1024 and 1024 not in sizes:
        sizes.append(1024)
    if args.smp_backend:
        env["VTK_SMP_BACKEND_IN_USE"] = args.smp_backend  # read by vtkSMPTools at start-up
    info["env"].update({"VTK_SMP_BACKEND_IN_USE": args.smp_backend} if args.smp_backend else {})
    results = []
    for n in sizes:
        runs = args.runs_1024 if n >= 1024 else args.runs
        with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as tmp:
            result_path = tmp.name
        cmd = [pvpython, "--dr", os.path.abspath(__file__), "--child", str(n),
               "--result", result_path, "--plugin", plugin, "--runs", str(runs),
               "--check-max", str(args.check_max)]
        if args.compute_all:
            cmd.append("--compute-all")
        if not args.pipeline_cases:
            cmd.append("--no-pipeline-cases")
        print("### %d^3: %s" % (n, " ".join(cmd)), flush=True)
        rc = subprocess.call(cmd, env=env)
        try:
            with open(result_path) as f:
                result = json.load(f)
        except (OSError, ValueError):
            result = {"size": n, "failed": "pvpython exited with %d and wrote no result" % rc}
        os.unlink(result_path)
        result["exit_code"] = rc
        if rc != 0 and "failed" not in result:
            result.setdefault("notes", []).append("pvpython exited with %d (a check failed)" % rc)
        results.append(result)
    info["load_avg_end"] = open("/proc/loadavg").read().split()[:3]
    if snapshot:
        shutil.rmtree(snapshot, ignore_errors=True)

    print()
    print(report(info, results))
    if args.json:
        with open(args.json, "w") as out:
            json.dump({"machine": info, "goals": goals_text(), "sizes": results}, out, indent=1)
        print("\nJSON: %s" % args.json)
    return 1 if any(r["exit_code"] != 0 for r in results) else 0


# ---------------------------------------------------------------------------------------------
# Report

def stats(result, case):
    """(median, min, max) wall seconds of a case, or None if it was not run."""
    samples = result.get("cases", {}).get(case, {}).get("wall_s")
    if not samples:
        return None
    return statistics.median(samples), min(samples), max(samples)


def fmt_ms(seconds):
    ms = seconds * 1e3
    return "%.3g" % ms if ms < 10 else "%.1f" % ms if ms < 100 else "%.0f" % ms


def cell(result, case):
    s = stats(result, case)
    if s is None:
        return "skipped" if case in result.get("skipped", {}) else "—"
    return "%s (%s..%s)" % (fmt_ms(s[0]), fmt_ms(s[1]), fmt_ms(s[2]))


def ratio(result, num, den):
    a, b = stats(result, num), stats(result, den)
    return a[0] / b[0] if a and b and b[0] > 0 else None


def fmt_ratio(x):
    return "—" if x is None else ("%.2g×" % x if x < 10 else "%.0f×" % x)


def verdict(ok):
    return "—" if ok is None else ("yes" if ok else "**no**")


def goals_text():
    return {
        "midi_rerun": "MIDI Field re-run after a property change <= %gx copy" % GOAL_RERUN,
        "midi_first": "MIDI Field first run (new proxy) <= %gx copy" % GOAL_FIRST,
        "calc": "MIDI Field re-run >= %gx faster than the Python Calculator" % GOAL_CALC,
        "ray_move": "Ray Sonification after moving Point1 <= %g ms" % (GOAL_RAY_S * 1e3),
        "query": "Note Pattern Query re-run after a pattern change <= %gx copy" % GOAL_QUERY,
        "large": "at >= %d^3: MIDI first, query, ray first each <= %gx copy" % (LARGE, GOAL_LARGE),
    }


def goal_flags(r):
    def le(x, limit):
        return None if x is None else x <= limit

    calc = ratio(r, "calc", "midi_rerun")
    ray = stats(r, "ray_move")
    large = None
    if r["size"] >= LARGE:
        parts = [ratio(r, c, "copy") for c in ("midi_first", "query", "ray_first")]
        large = None if None in parts else all(p <= GOAL_LARGE for p in parts)
    return {
        "midi_rerun": le(ratio(r, "midi_rerun", "copy"), GOAL_RERUN),
        "midi_first": le(ratio(r, "midi_first", "copy"), GOAL_FIRST),
        "calc": None if calc is None else calc >= GOAL_CALC,
        "ray_move": None if ray is None else ray[0] <= GOAL_RAY_S,
        "query": le(ratio(r, "query", "copy"), GOAL_QUERY),
        "large": large,
    }


def report(info, results):
    lines = []
    add = lines.append
    add("## SonicVolume speed (bench_speed.py)")
    add("")
    add("- machine: %s, nproc %s, %s, %s RAM, THP %s" % (info["uname"], info["nproc"], info["cpu"],
                                                         info["memory"], info["thp"]))
    add("- load average: %s at start, %s at end" % (" ".join(info["load_avg_start"]),
                                                  " ".join(info["load_avg_end"])))
    add("- git %s (%s uncommitted file(s) in Filters/ Plugin/ XML/); plugin built %s, sha1 %s"
        % (info["git"], info["git_dirty_files_in_Filters_Plugin_XML"], info["plugin_mtime_utc"],
           ", ".join("%s %s" % kv for kv in info.get("plugin_sha1", {}).items()) or "not copied"))
    add("- environment: %s" % (", ".join("%s=%s" % kv for kv in info["env"].items()) or "none set"))
    for r in results:
        if "failed" in r:
            add("- %d^3: FAILED: %s" % (r["size"], r["failed"]))
            continue
        add("- %d³: vtkSMPTools %s, %d thread(s); %d timed rounds; MIDI Field output %s "
            "(%g B/voxel besides the field); load %s -> %s"
            % (r["size"], r["smp_backend"], r["smp_threads"], r["runs"],
               ", ".join("%s %s" % kv for kv in r["midi_arrays"].items()),
               r["midi_bytes_per_voxel"], " ".join(r["load_before"]), " ".join(r["load_after"])))
    ok = [r for r in results if "failed" not in r]
    add("")
    add("Median (min..max) wall ms of UpdatePipeline(); ×copy = median over the copy's median.")
    add("")
    add("| size | copy ms | MIDI first ms | ×copy | MIDI re-run ms | ×copy | Python Calc ms "
        "| ÷ MIDI re-run | ray move ms | query ms | ×copy | peak RSS MiB "
        "| re-run ≤%g× | first ≤%g× | calc ≥%g× | ray ≤%g ms | query ≤%g× | ≥%d³: first, query, ray first ≤%g× |"
        % (GOAL_RERUN, GOAL_FIRST, GOAL_CALC, GOAL_RAY_S * 1e3, GOAL_QUERY, LARGE, GOAL_LARGE))
    add("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|:-:|:-:|:-:|:-:|:-:|:-:|")
    for r in ok:
        g = goal_flags(r)
        add("| %d³ | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.0f | %s | %s | %s | %s | %s | %s |"
            % (r["size"], cell(r, "copy"), cell(r, "midi_first"),
               fmt_ratio(ratio(r, "midi_first", "copy")), cell(r, "midi_rerun"),
               fmt_ratio(ratio(r, "midi_rerun", "copy")), cell(r, "calc"),
               fmt_ratio(ratio(r, "calc", "midi_rerun")), cell(r, "ray_move"), cell(r, "query"),
               fmt_ratio(ratio(r, "query", "copy")), r["peak_rss_mib"],
               verdict(g["midi_rerun"]), verdict(g["midi_first"]), verdict(g["calc"]),
               verdict(g["ray_move"]), verdict(g["query"]),
               verdict(g["large"]) if r["size"] >= LARGE else "n/a"))
    add("")
    add("Other cases (same runs): a new ray / query proxy's first run, MIDI Field re-run while "
        "a query downstream holds its output, and a copy into an already-touched buffer.")
    add("")
    add("| size | ray first ms | ×copy | query first ms | ×copy | MIDI re-run, query downstream ms "
        "| ×copy | query after that MIDI change ms | data information after MIDI re-run ms "
        "| overhead: MIDI re-run on 2³ ms | new MIDIField proxy (creation only) ms "
        "| warm copy ms | keys = Python Calc | matches | ray: audio samples, modes |")
    add("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|:--|:--|:--|")
    for r in ok:
        kc = r.get("key_check")
        keys = ("not checked (> --check-max)" if not kc else
                "; ".join("%s: %d of %d differ" % (when, v, r["voxels"])
                          for when, v in kc.items()))
        add("| %d³ | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |"
            % (r["size"], cell(r, "ray_first"), fmt_ratio(ratio(r, "ray_first", "copy")),
               cell(r, "query_first"), fmt_ratio(ratio(r, "query_first", "copy")),
               cell(r, "midi_consumer"), fmt_ratio(ratio(r, "midi_consumer", "copy")),
               cell(r, "query_after_midi"), cell(r, "midi_info"), cell(r, "overhead"),
               cell(r, "midi_create"), cell(r, "copy_warm"), keys,
               ", ".join("%s: %s" % kv for kv in r.get("query_matches", {}).items()),
               "%s, %s" % (r.get("ray", {}).get("audio_samples"), r.get("ray", {}).get("modes"))))
    add("")
    add("CPU time of the process (time.process_time, all threads), median ms: less disturbed "
        "than wall time by other jobs on the machine.")
    add("")
    cpu_cases = ("copy", "midi_first", "midi_rerun", "calc", "ray_move", "ray_first", "query",
                 "midi_consumer", "overhead")
    add("| size | " + " | ".join(cpu_cases) + " |")
    add("|---:|" + "---:|" * len(cpu_cases))
    for r in ok:
        row = []
        for c in cpu_cases:
            cpu = r["cases"].get(c, {}).get("cpu_s")
            row.append(fmt_ms(statistics.median(cpu)) if cpu else "—")
        add("| %d³ | %s |" % (r["size"], " | ".join(row)))
    notes = [(r["size"], case, why) for r in ok for case, why in r.get("skipped", {}).items()]
    notes += [(r["size"], "note", n) for r in ok for n in r.get("notes", [])]
    if notes:
        add("")
        for n, case, why in notes:
            add("- %d³ %s: %s" % (n, case, why))
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# One size, inside pvpython

def make_field_slabs(n):
    """bench_python_calculator.make_field(n) bit for bit ((sx*cy)*cz in double, rounded to
    float32, x fastest), computed one z slab at a time: its N^3 float64 temporary would be 8 GiB
    at 1024^3 and would dominate the peak RSS."""
    u = [i / (n - 1) for i in range(n)]
    sx = np.array([math.sin(2.0 * math.pi * x) for x in u])
    cy = np.array([math.cos(2.0 * math.pi * x) for x in u])
    cz = np.array([math.cos(math.pi * x) for x in u])
    sxcy = sx[None, :] * cy[:, None]  # [j, i]
    f = np.empty((n, n, n), dtype=np.float32)
    for k in range(n):
        f[k] = sxcy * cz[k]  # double product, rounded to float32 on assignment
    return f.ravel()


def mem_available():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    return 0


def loadavg():
    with open("/proc/loadavg") as f:
        return f.read().split()[:3]


def child(args):
    import resource

    from paraview import servermanager
    from paraview.simple import Delete, LoadPlugin, PythonCalculator, TrivialProducer
    # Makes vtkPythonCalculator a known Python class. Without it, the first
    # GetClientSideObject() of the calculator (timed_update reads its output's MTime) wraps it
    # as a vtkProgrammableFilter, that wrapper is cached, and the calculator's own script then
    # gets it as `self` and fails on self.GetArrayAssociation().
    import paraview.modules.vtkPVVTKExtensionsFiltersPython  # noqa: F401
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkSMPTools
    from vtkmodules.vtkCommonDataModel import vtkImageData

    sys.path.insert(0, HERE)
    import bench_python_calculator as bpc  # make_field (for the check) and the expression

    n = args.child
    runs = args.runs
    result = {"size": n, "voxels": n ** 3, "runs": runs, "load_before": loadavg(),
              "cases": {}, "skipped": {}, "notes": []}

    # The plugin's proxies (MIDIField, RaySonification, NotePatternQuery, ...) become globals
    # of this module. (An empty dict would not do: LoadPlugin ignores a falsy ns.)
    LoadPlugin(args.plugin, remote=False, ns=globals())
    with open("/proc/self/maps") as f:  # which copy of the plugin's libraries is loaded
        result["loaded_libraries"] = sorted({line.split()[-1] for line in f
                                             if "SonicVolume" in line and line.rstrip().endswith(".so")})
    smp = vtkSMPTools()
    result["smp_backend"] = smp.GetBackend()
    result["smp_threads"] = smp.GetEstimatedNumberOfThreads()

    # --- the field, through a TrivialProducer as bench_python_calculator.py does
    m = min(n, 64)
    if not np.array_equal(make_field_slabs(m).view(np.uint32), bpc.make_field(m).view(np.uint32)):
        raise RuntimeError("make_field_slabs differs from bench_python_calculator.make_field")
    values = make_field_slabs(n)
    field_bytes = values.nbytes
    result["field_bitsum"] = bpc.bitsum(values)
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    array = numpy_to_vtk(values, deep=0)  # shares `values` (kept alive): no second 4 B/voxel
    array.SetName("Field")
    image.GetPointData().SetScalars(array)
    producer = TrivialProducer()
    producer.GetClientSideObject().SetOutput(image)
    producer.UpdatePipeline()
    print("%d^3 float32 field (%.0f MiB), bitsum %d; vtkSMPTools %s, %d thread(s)"
          % (n, field_bytes / 2**20, result["field_bitsum"], result["smp_backend"],
             result["smp_threads"]), flush=True)

    def fits(nbytes, what):
        # Leave room for the rest of the machine (it may be building at the same time).
        need = 1.2 * nbytes + 2**30
        if mem_available() < need:
            result["skipped"][what] = ("needs about %.1f GiB more than the %.1f GiB available"
                                       % (need / 2**30, mem_available() / 2**30))
            print("skipping %s: %s" % (what, result["skipped"][what]), flush=True)
            return False
        return True

    # --- proxies
    def new_midi(source=producer):
        p = MIDIField(Input=source)  # noqa: F821 (LoadPlugin)
        p.Scalars = ["POINTS", "Field"]
        p.Scale = "Major"
        p.Octaves = 2
        p.TonicKey = 60
        if args.compute_all:  # the upcoming plugin: ScaleDegree/Frequency only on request
            for name in ("ComputeScaleDegree", "ComputeFrequency"):
                if name in p.ListProperties():
                    setattr(p, name, 1)
        return p

    diagonal_end = [float(n - 1)] * 3
    ray_step = [0]

    def next_point1():
        # A small move each time (0.1..0.9 voxel along a fixed direction), never twice the same.
        ray_step[0] += 1
        d = 0.1 * (ray_step[0] % 9 + 1)
        return [d, 0.5 * d, 0.25 * d]

    def new_ray():
        p = RaySonification(Input=producer)  # noqa: F821
        p.Scalars = ["POINTS", "Field"]
        p.Point1 = next_point1()
        p.Point2 = diagonal_end
        if "ScanDuration" in p.ListProperties():
            p.ScanDuration = 3.0
        else:  # today's name: the part of the ray inside the data lasts TotalDuration seconds
            p.TimeMode = "Total Duration"
            p.TotalDuration = 3.0
        return p

    def new_query(midi_source):
        p = NotePatternQuery(Input=midi_source)  # noqa: F821
        p.Scalars = ["POINTS", "MIDIKey"]
        p.ScanDirection = "Y"
        p.Pattern = PATTERNS[0]
        return p

    def output(proxy, port=0):
        return proxy.GetClientSideObject().GetOutputDataObject(port)

    def timed_update(proxy, fresh=False):
        """(wall, cpu) seconds of proxy.UpdatePipeline(). For a persistent proxy, checks that
        it really re-executed: its output's MTime must move."""
        before = None if fresh else output(proxy).GetMTime()
        c0 = time.process_time()
        t0 = time.perf_counter()
        proxy.UpdatePipeline()
        wall = time.perf_counter() - t0
        cpu = time.process_time() - c0
        after = output(proxy)
        if before is not None and after.GetMTime() == before:
            raise RuntimeError("%s did not re-execute" % proxy.GetXMLName())
        items = (after.GetNumberOfPoints() if hasattr(after, "GetNumberOfPoints")
                 else after.GetNumberOfRows())  # a dataset, or Ray Sonification's audio table
        if not items:
            raise RuntimeError("%s produced an empty output" % proxy.GetXMLName())
        return wall, cpu

    def fetch_keys(proxy, name):
        return vtk_to_numpy(servermanager.Fetch(proxy).GetPointData().GetArray(name)).astype(np.int64)

    midi = new_midi()
    midi.UpdatePipeline()
    out = output(midi).GetPointData()
    result["midi_arrays"] = {out.GetArrayName(i): out.GetArray(i).GetDataTypeAsString()
                             for i in range(out.GetNumberOfArrays())
                             if out.GetArrayName(i) != "Field"}
    midi_bytes = sum(out.GetArray(i).GetActualMemorySize() * 1024
                     for i in range(out.GetNumberOfArrays()) if out.GetArrayName(i) != "Field")
    result["midi_bytes_per_voxel"] = round(midi_bytes / float(n ** 3), 2)
    result["midi_properties"] = {name: getattr(midi, name) for name in
                                 ("ComputeScaleDegree", "ComputeFrequency")
                                 if name in midi.ListProperties()}
    print("MIDI Field output: %s (%.2f B/voxel besides the field); properties %s"
          % (result["midi_arrays"], result["midi_bytes_per_voxel"], result["midi_properties"]),
          flush=True)
    del out  # hold nothing of MIDI Field's output here

    # The query reads its own MIDI Field proxy, for two reasons that would otherwise make
    # midi_rerun a different case: (1) the query's output keeps references to its input's
    # arrays, so MIDI Field cannot reuse them; (2) a proxy with a consumer pays ParaView's data
    # information after every UpdatePipeline (vtkSMSourceProxy::PostUpdateData -> the
    # consumer's ArrayListDomain -> vtkPVDataInformation: ComputeRange and ComputeFiniteRange
    # of every array), a pass over the output that has nothing to do with the filter.
    # (Even with no consumer, ParaView holds one more reference to the output arrays than plain
    # VTK: vtkSISourceProxy puts a vtkPVPostFilter behind every output port, and its output
    # shares them. A filter that reuses its arrays only when it holds the last reference never
    # does so under pvpython: their addresses change on every proxy UpdatePipeline(), not on
    # GetClientSideObject().Update().)
    if not args.pipeline_cases:
        midi_q = new_midi()  # costs 1x the MIDI output, not 2x: it never re-runs
        midi_q.UpdatePipeline()
    elif fits(2 * midi_bytes + field_bytes, "second MIDI Field for the query (midi_consumer)"):
        midi_q = new_midi()
        midi_q.UpdatePipeline()
    else:
        midi_q = midi
        result["notes"].append("the query reads `midi` itself: midi_rerun then has a consumer")
    query = new_query(midi_q)
    ray = new_ray()

    # pvpython's own cost of one UpdatePipeline: MIDI Field re-run on a 2^3 field.
    tiny_image = vtkImageData()
    tiny_image.SetDimensions(2, 2, 2)
    tiny_array = numpy_to_vtk(np.linspace(-1.0, 1.0, 8).astype(np.float32), deep=1)
    tiny_array.SetName("Field")
    tiny_image.GetPointData().SetScalars(tiny_array)
    tiny_producer = TrivialProducer()
    tiny_producer.GetClientSideObject().SetOutput(tiny_image)
    tiny_producer.UpdatePipeline()
    tiny = new_midi(tiny_producer)

    calc = None
    if n >= 1024:
        result["skipped"]["calc"] = ("not run at 1024^3: the calculator's float64 temporaries "
                                     "(about 24 B/voxel, 24 GiB) would swap")
    elif fits(24 * n ** 3, "calc"):
        calc = PythonCalculator(Input=producer)
        calc.Expression = bpc.EXPRESSIONS["THRESHOLDS"]
        calc.ArrayName = "PyMIDIKey"
        calc.ArrayAssociation = "Point Data"

    # --- the cases; each returns a list of (wall, cpu) samples
    copies = COPIES_PER_ROUND.get(n, 1)

    def case_copy():
        samples = []
        for _ in range(copies):
            c0, t0 = time.process_time(), time.perf_counter()
            b = values.copy()
            samples.append((time.perf_counter() - t0, time.process_time() - c0))
            del b
        return samples

    warm = None
    if n >= 1024:
        result["skipped"]["copy_warm"] = "not run at 1024^3: a second 4 GiB buffer for a side measure"
    elif fits(2 * field_bytes, "copy_warm"):
        warm = np.empty_like(values)
    if warm is not None:
        np.copyto(warm, values)  # touch every page once

    def case_copy_warm():
        c0, t0 = time.process_time(), time.perf_counter()
        np.copyto(warm, values)
        return [(time.perf_counter() - t0, time.process_time() - c0)]

    def case_midi_rerun():
        samples = []
        for key in (62, 60):  # ends at 60, so the key check and the other cases see tonic 60
            midi.TonicKey = key
            samples.append(timed_update(midi))
            if key == 62 and args.pipeline_cases:
                # midi_info, outside the timed run: what a consumer's domain (or the GUI's
                # Information panel) makes ParaView gather after this re-run.
                c0, t0 = time.process_time(), time.perf_counter()
                midi.SMProxy.GetDataInformation(0).GetNumberOfPoints()
                extra["midi_info"].append((time.perf_counter() - t0, time.process_time() - c0))
        return samples

    def case_overhead():
        samples = []
        for key in (62, 60):
            tiny.TonicKey = key
            samples.append(timed_update(tiny))
        return samples

    def case_midi_first():
        # Creating the proxy is not part of the first run, but is recorded (midi_create): it is
        # what pvpython charges before the filter runs (domains, registration; the input's
        # data information is gathered already, so its range is cached on the array).
        c0, t0 = time.process_time(), time.perf_counter()
        p = new_midi()
        extra["midi_create"].append((time.perf_counter() - t0, time.process_time() - c0))
        sample = timed_update(p, fresh=True)
        Delete(p)
        return [sample]

    def case_midi_consumer():
        samples = []
        for key in (62, 60):
            midi_q.TonicKey = key
            samples.append(timed_update(midi_q))
            # Untimed for this case: the query takes the new arrays, so that the next re-run
            # again finds its previous arrays held downstream (a user's pipeline after Apply).
            extra["query_after_midi"].append(timed_update(query))
        return samples

    def case_calc():
        # No property to change: mark the proxy and its VTK object modified, as
        # bench_python_calculator.py does.
        calc.SMProxy.MarkModified(calc.SMProxy)
        calc.GetClientSideObject().Modified()
        return [timed_update(calc)]

    def case_ray_move():
        samples = []
        for _ in range(3):
            ray.Point1 = next_point1()
            samples.append(timed_update(ray))
        return samples

    def case_ray_first():
        p = new_ray()
        sample = timed_update(p, fresh=True)
        Delete(p)
        return [sample]

    def case_query():
        samples = []
        for pattern in (PATTERNS[1], PATTERNS[0]):
            query.Pattern = pattern
            samples.append(timed_update(query))
        return samples

    def case_query_first():
        p = new_query(midi_q)
        sample = timed_update(p, fresh=True)
        Delete(p)
        return [sample]

    cases = [("copy", case_copy), ("midi_rerun", case_midi_rerun),
             ("midi_first", case_midi_first), ("ray_move", case_ray_move),
             ("ray_first", case_ray_first), ("query", case_query),
             ("query_first", case_query_first), ("overhead", case_overhead)]
    if calc is not None:
        cases.append(("calc", case_calc))
    if not args.pipeline_cases:
        result["skipped"]["midi_consumer"] = "--no-pipeline-cases"
    elif midi_q is not midi:
        cases.append(("midi_consumer", case_midi_consumer))
    else:
        result["skipped"]["midi_consumer"] = "no second MIDI Field (memory)"
    if warm is not None:
        cases.append(("copy_warm", case_copy_warm))
    if not fits(midi_bytes, "midi_first"):
        cases = [c for c in cases if c[0] != "midi_first"]

    extra = {"query_after_midi": [], "midi_create": [], "midi_info": []}
    for _, run in cases:  # warm-up: first executions, the calculator's imports, page-ins
        run()
    extra = {name: [] for name in extra}

    def key_check(when):
        if calc is None or n > args.check_max:
            return
        calc.UpdatePipeline()
        differing = int(np.count_nonzero(fetch_keys(midi, "MIDIKey") != fetch_keys(calc, "PyMIDIKey")))
        result.setdefault("key_check", {})[when] = differing
        if differing:
            failures.append("MIDI Field and Python Calculator keys differ (%s)" % when)
        print("keys of MIDI Field and Python Calculator (%s): %d of %d differ"
              % (when, differing, n ** 3), flush=True)

    failures = []
    key_check("before timing")

    samples = {name: [] for name, _ in cases}
    for r in range(runs):
        k = r % len(cases)
        for name, run in cases[k:] + cases[:k]:
            samples[name].extend(run())
        print("round %d/%d done, load %s" % (r + 1, runs, " ".join(loadavg())), flush=True)

    key_check("after timing")  # the re-runs (arrays reused) still give the checked keys

    for name, s in samples.items():
        result["cases"][name] = {"wall_s": [w for w, _ in s], "cpu_s": [c for _, c in s]}
    for name, s in extra.items():
        if s:
            result["cases"][name] = {"wall_s": [w for w, _ in s], "cpu_s": [c for _, c in s]}

    # Sanity of what was timed (read on this side, no copy: a builtin session).
    result["query_matches"] = {}
    for pattern in PATTERNS:
        query.Pattern = pattern
        query.UpdatePipeline()
        # An information property: the plugin's classes have no Python wrapping of their own.
        query.UpdatePropertyInformation()
        result["query_matches"][pattern] = int(query.GetPropertyValue("NumberOfMatches"))
    result["ray"] = {"audio_samples": output(ray, 0).GetNumberOfRows(),
                     "modes": output(ray, 2).GetNumberOfRows()}

    if not result["ray"]["audio_samples"]:
        failures.append("Ray Sonification produced no audio")
    if not all(result["query_matches"].values()):
        result["notes"].append("a pattern has no match: the query timed a search that found nothing")

    result["peak_rss_mib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    result["load_after"] = loadavg()
    result["python"] = platform.python_version()
    result["numpy"] = np.__version__

    summary = {name: "%s ms (%s..%s)" % tuple(fmt_ms(x) for x in stats(result, name))
               for name in result["cases"]}
    for name, text in summary.items():
        print("  %-17s %s" % (name, text))
    print("  peak RSS %.0f MiB" % result["peak_rss_mib"], flush=True)
    for failure in failures:
        print("CHECK FAILED: " + failure, flush=True)
    result["notes"].extend("CHECK FAILED: " + failure for failure in failures)
    with open(args.result, "w") as f:
        json.dump(result, f, indent=1)
    return 2 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", default=DEFAULT_PLUGIN, help="path of SonicVolume.so")
    parser.add_argument("--sizes", default=[64, 128, 256, 512],
                        type=lambda s: [int(x) for x in s.replace(" ", ",").split(",") if x],
                        help="comma-separated edges of the cubic field (default 64,128,256,512)")
    parser.add_argument("--with-1024", action="store_true",
                        help="also run 1024^3 (a 4 GiB field; the Python Calculator is skipped)")
    parser.add_argument("--runs", type=int, default=7, help="timed rounds per size (default 7)")
    parser.add_argument("--runs-1024", type=int, default=3,
                        help="timed rounds at 1024^3 (default 3)")
    parser.add_argument("--check-max", type=int, default=256,
                        help="compare Python Calculator and MIDI Field keys up to this size")
    parser.add_argument("--smp-backend", help="VTK_SMP_BACKEND_IN_USE for the pvpython processes")
    parser.add_argument("--compute-all", action="store_true",
                        help="turn on ComputeScaleDegree/ComputeFrequency where they exist")
    parser.add_argument("--json", help="write machine, goals and all samples here")
    parser.add_argument("--pvpython", help="pvpython to run the sizes with (default: on PATH)")
    parser.add_argument("--no-pipeline-cases", dest="pipeline_cases", action="store_false",
                        help="skip midi_consumer and midi_info (ParaView's data information: "
                        "the slowest cases at 512^3 and up)")
    parser.add_argument("--no-snapshot", action="store_true",
                        help="load the plugin where it is instead of a copy made at the start")
    parser.add_argument("--child", type=int, help=argparse.SUPPRESS)   # one size, in-process
    parser.add_argument("--result", help=argparse.SUPPRESS)            # where --child writes
    args = parser.parse_args()
    if args.runs < 1 or args.runs_1024 < 1:
        parser.error("--runs must be at least 1")
    if args.child:
        return child(args)
    return driver(args)


if __name__ == "__main__":
    sys.exit(main())
