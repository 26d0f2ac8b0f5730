# Test-only: hides Python's pygments from the ParaView client of GUI.DockActionsAreTraced.
#
# Stop Trace opens ParaView's Python script editor, whose syntax highlighter imports pygments.
# In ParaView 5.13.2 on Python 3.13 (Debian trixie) that crashes the client whenever pygments is
# installed: after the optional import of pygments.formatters.redtabhtml fails, the highlighter
# imports pygments.formatters with that ImportError still pending, gets NULL and dereferences it
# (pqPythonSyntaxHighlighter.cxx). It happens without SonicVolume too (Stop Trace on an empty
# session), and Debian's clang pulls in python3-pygments. Without pygments the editor opens
# unhighlighted, which is all the test needs: it checks what the dock's actions put in the trace.
raise ImportError("pygments is hidden from this test's ParaView (Testing/GUI/NoPygments)")
