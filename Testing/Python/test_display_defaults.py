"""How SonicVolume outputs are shown by default, through the proxies the GUI's Apply uses
(issue 27): a MIDI Field of a 3-D image opens as a Slice (the XML's RepresentationType hint),
its MIDI_* record arrays are hidden from the colour menu (the representation's ColorArrayName
domain) but still in the data, and a Spectrogram applied while a line chart is the active view
goes to a render view (the controller's ShowInPreferredView, what pqApplyBehavior calls).

    pvpython --dr test_display_defaults.py PLUGIN.so   (under an X server: it makes views)
"""
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

LoadPlugin(sys.argv[1], remote=False, ns=globals())
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


wavelet = Wavelet()
midi = MIDIField(Input=wavelet, Scalars=["POINTS", "RTData"])
midi.UpdatePipeline()
view = CreateRenderView()
rep = Show(midi, view)
check(rep.Representation == "Slice", "MIDI Field opens as %r, not Slice" % rep.Representation)

domain = rep.GetProperty("ColorArrayName").SMProperty.FindDomain("vtkSMArrayListDomain")
offered = [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]
print("colour menu:", offered)
check("MIDIKey" in offered and "RTData" in offered, "MIDIKey and RTData offered: %s" % offered)
check(not [a for a in offered if a.startswith("MIDI_")], "MIDI_* offered for colouring: %s" % offered)
recorded = [midi.FieldData.GetArray(i).GetName() for i in range(midi.FieldData.GetNumberOfArrays())]
check(len([a for a in recorded if a.startswith("MIDI_")]) >= 12,
      "the MIDI_* record arrays are still in the data: %s" % recorded)
data = servermanager.Fetch(midi)
check(data.GetFieldData().GetArray("MIDI_Keys") is not None, "MIDI_Keys in the fetched data")

# A non-image input keeps ParaView's default (Surface), coloured by the active scalars MIDIKey.
points = MIDIField(Input=Tetrahedralize(Input=wavelet), Scalars=["POINTS", "RTData"])
points.UpdatePipeline()
surface = Show(points, view)
check(surface.Representation == "Surface", "unstructured MIDI Field opens as %r" % surface.Representation)
check(surface.ColorArrayName[1] == "MIDIKey", "unstructured MIDI Field coloured by %r" % (surface.ColorArrayName,))

# The Spectrogram: preferred view RenderView even from a line chart.
ray = RaySonification(Input=wavelet, Scalars=["POINTS", "RTData"])
ray.UpdatePipeline()
chart = CreateView("XYChartView")
Show(OutputPort(ray, 0), chart)
spectrogram = Spectrogram(Input=OutputPort(ray, 0))
spectrogram.UpdatePipeline()
controller = servermanager.ParaViewPipelineController()
shown_in = controller.ShowInPreferredView(spectrogram.SMProxy, 0, chart.SMProxy)
check(shown_in is not None and shown_in.GetXMLName() == "RenderView",
      "Spectrogram from a line chart shown in %s" % (shown_in.GetXMLName() if shown_in else None))

if failures:
    sys.exit("%d failure(s)" % len(failures))
print("ok")
