"""Markdown tables from the JSON that run_benchmarks.sh writes (standard library only).

    python3 summarize.py RESULTS_DIR [--configs default stdthread ...]
"""
import argparse
import json
import os
import sys

GOAL = 2.0
# The 2x goal is judged against the memcpy of the field itself (64 MiB at 256^3): the issue's
# "memcpy of the same bytes". Memcpy/FilterBytes (every byte the filter reads or writes) is
# the generous reading; both ratios are printed.
STRICT = "Memcpy/Input/4"
GENEROUS = "Memcpy/FilterBytes/5"
FILTER = "MIDIField/Update"

ORDER = [
    "Memcpy/Input/4", "Memcpy/FilterBytes/5", "MemcpyFreshDst/Input/4",
    "MemcpyFreshDst/FilterBytes/5", "FirstTouch/Output/1", "Core/FiniteRange",
    "Core/Degree", "Core/Map", "Core/BulkKeys", "MIDIField/Update",
]
NOTES = {
    "Memcpy/Input/4": "memcpy of the 4 B/voxel field (pre-faulted destination)",
    "Memcpy/FilterBytes/5": "memcpy of 5 B/voxel = what the filter reads + writes",
    "MemcpyFreshDst/Input/4": "as Memcpy/Input, destination malloc'ed each iteration",
    "MemcpyFreshDst/FilterBytes/5": "as Memcpy/FilterBytes, destination malloc'ed each "
                                     "iteration",
    "FirstTouch/Output/1": "malloc 1 B/voxel, touch 1 byte per 4 KiB page, free",
    "Core/FiniteRange": "finite min/max, raw buffer, 1 thread (a range pass)",
    "Core/Degree": "ScaleMapping::Degree, raw buffer, 1 thread",
    "Core/Map": "ScaleMapping::Map to 3 pre-faulted buffers, 1 thread",
    "Core/BulkKeys": "BulkMapper keys only (the filter's loop), 1 thread",
    "MIDIField/Update": "vtkMIDIField Modified() + Update()",
}


def ms(x):
    """Milliseconds with three significant digits (tiny smoke-size runs stay readable)."""
    return "%.3g" % x if x < 100 else "%.0f" % x


def load(path):
    with open(path) as f:
        return json.load(f)


def cpp_medians(data):
    medians, stddevs = {}, {}
    for b in data["benchmarks"]:
        name = b["run_name"].replace("/real_time", "")
        if b.get("aggregate_name") == "median":
            medians[name] = b["real_time"]
        elif b.get("aggregate_name") == "stddev":
            stddevs[name] = b["real_time"]
    return medians, stddevs


def cpp_table(config, data):
    ctx = data["context"]
    medians, stddevs = cpp_medians(data)
    reps = next((b.get("repetitions") for b in data["benchmarks"] if "repetitions" in b), "?")
    lines = ["### C++ (`SonicVolumeBenchmarks`), configuration `%s`" % config, "",
             "vtkSMPTools backend **%s**, %s thread(s); field %s; median of %s repetitions; "
             "load average at start %s." % (
                 ctx.get("vtk_smp_backend"), ctx.get("vtk_smp_threads"), ctx.get("sv_field"),
                 reps, " ".join("%.2f" % x for x in ctx.get("load_avg", []))),
             "",
             "| Case | Median [ms] | Std dev [ms] | x Memcpy/Input | x Memcpy/FilterBytes | "
             "What |",
             "|---|---:|---:|---:|---:|---|"]
    for name in ORDER:
        if name not in medians:
            continue
        m = medians[name]
        lines.append("| %s | %s | %s | %.1f | %.2f | %s |" % (
            name, ms(m), ms(stddevs.get(name, float("nan"))), m / medians[STRICT],
            m / medians[GENEROUS], NOTES.get(name, "")))
    strict = medians[FILTER] / medians[STRICT]
    generous = medians[FILTER] / medians[GENEROUS]
    lines += ["",
              "Goal (MIDIField within %gx of memcpy of the 4 B/voxel field): **%s** -- %.1fx "
              "(%s). Against the memcpy of all 5 B/voxel the filter touches: %.2fx (%s)." % (
                  GOAL, "met" if strict <= GOAL else "missed", strict,
                  "%.1fx over the goal" % (strict / GOAL) if strict > GOAL else "within",
                  generous,
                  "within 2x" if generous <= GOAL else "%.1fx over 2x" % (generous / GOAL)),
              ""]
    return lines, medians


def py_table(config, data):
    lines = ["### pvpython (`bench_python_calculator.py`), configuration `%s`" % config, "",
             "vtkSMPTools backend **%s**, %d thread(s); %d^3 float32; median of %d runs; "
             "Python %s, numpy %s." % (data["smp_backend"], data["smp_threads"], data["size"],
                                       data["runs"], data["python"], data["numpy"]),
             "",
             "| Case | Median [ms] | Min..max [ms] | Ratio to MIDIField | Keys differing "
             "from MIDIField's |",
             "|---|---:|---:|---:|---:|"]
    base = data["median_s"]["MIDIField"]
    voxels = data["size"] ** 3
    for label, times in data["times_s"].items():
        m = data["median_s"][label]
        lines.append("| %s | %s | %s..%s | %.2f | %d of %d |" % (
            label, ms(m * 1e3), ms(min(times) * 1e3), ms(max(times) * 1e3), m / base,
            data["keys_differing_full_size"].get(label, -1), voxels))
    lines.append("")
    return lines


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("results")
    parser.add_argument("--configs", nargs="+", default=["default", "stdthread",
                                                         "stdthread+thp"])
    args = parser.parse_args()
    out = ["# SonicVolume benchmark results", ""]
    machine = os.path.join(args.results, "machine.txt")
    if os.path.exists(machine):
        out += ["```"] + open(machine).read().strip().splitlines() + ["```", ""]
    overview = ["## Overview (medians, ms)", "",
                "| Configuration | SMP backend, threads | Memcpy/Input | Memcpy/FilterBytes | "
                "MIDIField/Update | x Input (goal <= 2) | x FilterBytes | PythonCalculator "
                "(thresholds) / MIDIField (pvpython) |",
                "|---|---|---:|---:|---:|---:|---:|---:|"]
    body = []
    for config in args.configs:
        cpp_path = os.path.join(args.results, "cpp-%s.json" % config)
        py_path = os.path.join(args.results, "py-%s.json" % config)
        cpp = load(cpp_path) if os.path.exists(cpp_path) else None
        py = load(py_path) if os.path.exists(py_path) else None
        row = ["`%s`" % config]
        if cpp:
            lines, med = cpp_table(config, cpp)
            body += lines
            ctx = cpp["context"]
            row += ["%s, %s" % (ctx.get("vtk_smp_backend"), ctx.get("vtk_smp_threads")),
                    ms(med[STRICT]), ms(med[GENEROUS]), ms(med[FILTER]),
                    "%.1f" % (med[FILTER] / med[STRICT]),
                    "%.2f" % (med[FILTER] / med[GENEROUS])]
        else:
            row += ["-"] * 6
        if py:
            body += py_table(config, py)
            row.append("%.2f" % (py["median_s"]["PythonCalculator (thresholds)"]
                                 / py["median_s"]["MIDIField"]))
            if cpp:
                same = str(py["field_bitsum"]) == cpp["context"].get("sv_field_bitsum")
                body += ["Same field in C++ and pvpython (bit sum %s): **%s**." % (
                    py["field_bitsum"], "yes" if same else "NO"), ""]
        else:
            row.append("-")
        overview.append("| " + " | ".join(row) + " |")
    out += overview + [""] + body
    sys.stdout.write("\n".join(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
