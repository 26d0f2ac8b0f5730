"""pvpython test (issue 27): where ParaView's Filters menu offers Sound Matrix Chords. The menu
enables a filter when its Input property's domains accept the selected output
(pqFiltersMenuReaction: unchecked input, IsInDomains); the same call is made here for each
output. Offered: Ray Sonification's sound matrix (port 3) and any 2-D image with a
one-component MIDIKey (a MIDI Field of a one-slice Wavelet), and on each of those the filter
runs without an error. Not offered: a plain Wavelet (it was), Ray Sonification's other
outputs, the 3-D MIDI Field of a Wavelet (the filter refuses volumes), a 2-D Wavelet without
MIDIKey.
Usage: pvpython --dr test_chords_input_domain.py PLUGIN.so"""
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

LoadPlugin(sys.argv[1], remote=False, ns=globals())
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def offered(source, port=0):
    """What the Filters menu asks: is `source`'s output `port` in the Input domains?"""
    prototype = servermanager.ProxyManager().SMProxyManager.GetPrototypeProxy(
        "filters", "SoundMatrixChords")
    prop = prototype.GetProperty("Input")
    prop.RemoveAllUncheckedProxies()
    prop.AddUncheckedInputConnection(source.SMProxy, port)
    accepted = bool(prop.IsInDomains())
    prop.RemoveAllUncheckedProxies()
    return accepted


wavelet = Wavelet()
wavelet.UpdatePipeline()
ray = RaySonification(Input=wavelet, Scalars=["POINTS", "RTData"], Point1=[-10, -10, 0],
                      Point2=[10, -10, 0], NumberOfRays=8, SweepVector=[0, 20, 0], TotalDuration=1)
ray.UpdatePipeline()
volume = MIDIField(Input=wavelet, Scalars=["POINTS", "RTData"])
volume.UpdatePipeline()
flat = Wavelet(WholeExtent=[-10, 10, -10, 10, 0, 0])
flat.UpdatePipeline()
flat_midi = MIDIField(Input=flat, Scalars=["POINTS", "RTData"])
flat_midi.UpdatePipeline()

check(not offered(wavelet), "offered on a plain Wavelet")
check(not offered(flat), "offered on a 2-D Wavelet without MIDIKey")
check(not offered(volume), "offered on a 3-D MIDI Field (the filter refuses volumes)")
for port in (0, 1, 2):
    check(not offered(ray, port), "offered on Ray Sonification's output %d" % port)
check(offered(ray, 3), "not offered on Ray Sonification's sound matrix (output 3)")
check(offered(flat_midi), "not offered on a 2-D image with MIDIKey")

# Where it is offered, it runs: no error, audio.
for name, source, port in (("the sound matrix", ray, 3), ("a 2-D MIDI Field", flat_midi, 0)):
    log = vtkStringOutputWindow()  # VTK's messages of this run (Python's errors too)
    saved = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(log)
    try:
        chords = SoundMatrixChords(Input=OutputPort(source, port))
        chords.UpdatePipeline()
        audio = servermanager.Fetch(chords, idx=0)
    finally:
        vtkOutputWindow.SetInstance(saved)
    check("ERR" not in log.GetOutput() and "ERROR" not in log.GetOutput(),
          "%s: errors %s" % (name, log.GetOutput()[:300]))
    check(audio.GetNumberOfRows() > 0, "%s: no audio" % name)
    Delete(chords)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all Sound Matrix Chords input-domain checks passed")
