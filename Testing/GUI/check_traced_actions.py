"""Checks GUI.DockActionsAreTraced: the Python trace recorded while the dock's Snap Z and Solo
were used holds their property changes on the ray (ParaView traces a property change as
`<proxy>.<Property> = <value>`). Snap Z on the Wavelet (bounds -10..10, focal point at the
origin) puts the ray from (0, 0, -10) to (0, 0, 10).
Usage: python3 check_traced_actions.py TRACE.py"""
import re
import sys

trace = open(sys.argv[1]).read()
expected = {
    "Point1": r"\.Point1 = \[0\.0, 0\.0, -10\.0\]",
    "Point2": r"\.Point2 = \[0\.0, 0\.0, 10\.0\]",
    "Solo": r"\.Solo = 1",
}
missing = [name for name, pattern in expected.items() if not re.search(pattern, trace)]
if missing:
    print("FAIL: the trace does not record %s; it reads:\n%s" % (", ".join(missing), trace))
    sys.exit(1)
print("the trace records the snap and the solo")
