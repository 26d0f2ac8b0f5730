"""The demo's audio is SonicVolume's own synthesis, so it must not depend on the ParaView, VTK,
compiler or libraries it was built with: every .wav and .mid the demo wrote on one Debian
release must be byte for byte the file it wrote on the other.

Usage: python3 compare_outputs.py OUT_A OUT_B   (run by .ci/run: bookworm's out/, trixie's)
"""
import hashlib
import os
import sys


def digests(folder):
    found = {}
    for name in sorted(os.listdir(folder)):
        if name.endswith((".wav", ".mid")):
            with open(os.path.join(folder, name), "rb") as f:
                found[name] = hashlib.sha256(f.read()).hexdigest()
    return found


a, b = (digests(folder) for folder in sys.argv[1:3])
failures = []
if not a:
    failures.append("no .wav or .mid in %s" % sys.argv[1])
for name in sorted(set(a) | set(b)):
    if name not in a or name not in b:
        failures.append("%s only in %s" % (name, sys.argv[1] if name in a else sys.argv[2]))
    elif a[name] != b[name]:
        failures.append("%s differs: %s against %s" % (name, a[name][:16], b[name][:16]))
    else:
        print("same  %s  %s" % (a[name][:16], name))
for failure in failures:
    print("FAIL  " + failure)
sys.exit(1 if failures else 0)
