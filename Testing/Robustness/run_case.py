"""Runs one bad-input case of cases.py in its own pvpython process and judges it from outside:
the exit status (a signal or a non-zero status fails), the VTK error and warning messages the
case expects (and no error it does not expect), and the case's own assertions (audio finite and
within full scale, outputs as stated), which child.py reports with a final marker line.

pvpython runs with --no-mpi: the cases are serial, and MPI start-up would double their time.

Usage: python3 run_case.py PVPYTHON PLUGIN.so PYTHON_HELPERS WORKDIR CASE"""
import os
import re
import resource
import signal
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import cases  # noqa: E402

pvpython, plugin, helpers, workdir, name = sys.argv[1:6]
case = cases.CASES[name]
workdir = os.path.join(workdir, name)
os.makedirs(workdir, exist_ok=True)

env = dict(os.environ)
env.update(case.get("env", {}))
env.setdefault("ALSOFT_CONF", "/dev/null")


def limit():
    if case.get("address_space"):
        resource.setrlimit(resource.RLIMIT_AS, (case["address_space"], case["address_space"]))


proc = subprocess.run(
    [pvpython, "--dr", "--no-mpi", os.path.join(here, "child.py"), plugin, helpers, workdir, name],
    env=env, preexec_fn=limit, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
    timeout=case.get("timeout", 100))
# Without colour codes, one line per message.
text = re.sub(r"\x1b\[[0-9;]*m", "", proc.stdout.decode("utf-8", "replace"))
print(text)

failures = []
if proc.returncode < 0:
    failures.append("pvpython was killed by signal %s" % signal.Signals(-proc.returncode).name)
elif proc.returncode != 0:
    failures.append("pvpython exited with status %d" % proc.returncode)
if "ROBUSTNESS-CASE-OK" not in text:
    failures.append("the case did not run to its end (no ROBUSTNESS-CASE-OK)")

# VTK's messages in pvpython: "... ERR| vtkClass (0x...): text" and "... WARN| ...".
errors = [l for l in text.splitlines() if " ERR| " in l or l.startswith("ERROR:")]
warnings = [l for l in text.splitlines() if " WARN| " in l or l.startswith("Warning:")]
# The executive's follow-up to a failed request is not a message of its own.
errors_own = [l for l in errors if "returned failure for request" not in l]


def found(lines, needle):
    return any(needle.lower() in l.lower() for l in lines)


for needle in case.get("errors", []):
    if not found(errors, needle):
        failures.append("expected an error containing %r" % needle)
for needle in case.get("warnings", []):
    if not found(warnings, needle):
        failures.append("expected a warning containing %r" % needle)
for needle in case.get("absent", []):
    if needle.lower() in text.lower():
        failures.append("the output must not contain %r" % needle)
if not case.get("errors") and not case.get("any_error") and errors_own:
    failures.append("unexpected error(s): %s" % errors_own[:3])
if not case.get("warnings") and not case.get("errors") and not case.get("any_warning") and warnings:
    failures.append("unexpected warning(s): %s" % warnings[:3])

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
