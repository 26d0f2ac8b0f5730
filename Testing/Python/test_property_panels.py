"""The Properties panels as ParaView 5.11 draws them, checked from the loaded proxy definitions
(the XML as the server manager read it, exposed mapping properties included).

- At most 12 rows by default (gear off) per filter: a property is a row unless it is advanced,
  an input, information-only, or hidden by a visibility decorator at the default values; a
  group drawn by one panel widget (the interactive line) is one row.
- Every property has documentation; the mapping sits under the "MIDI Mapping" heading.
- Step Size shows only for March Method Fixed Step.
- Sample Rate draws a control: no choice list on a double property (5.11 draws a bare label),
  a slider over the common rates instead; a script setting 48000 (int) or 44100.0 (float)
  still gets audio at that rate.
- Ray Sonification and Note Pattern Query are not taken for readers (Information tab "File
  Properties"): vtkSMCoreUtilities finds no file-name property on them.
- No <Hints><PanelVisibility/> block in the XML sources (5.11 ignores it).

Usage: pvpython --dr test_property_panels.py PLUGIN.so XML_SOURCE_DIR GENERATED_XML_DIR"""
import glob
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa

LoadPlugin(sys.argv[1], remote=False, ns=globals())
xml_source_dir, xml_generated_dir = sys.argv[2], sys.argv[3]
failures = []

# The budget: a panel a user reads without scrolling at the default 1152x762 window.
MAX_DEFAULT_ROWS = 12


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def new_proxy(group, name):
    proxy = servermanager.ProxyManager().SMProxyManager.NewProxy(group, name)
    check(proxy is not None, "no proxy %s/%s" % (group, name))
    return proxy


def decorators(item):
    hints = item.GetHints()
    found = []
    if hints is None:
        return found
    for i in range(hints.GetNumberOfNestedElements()):
        element = hints.GetNestedElement(i)
        if (element.GetName() == "PropertyWidgetDecorator" and
                element.GetAttribute("type") == "GenericDecorator" and
                element.GetAttribute("mode") == "visibility"):
            found.append(element)
    return found


def shown_by_decorators(proxy, item, values=None):
    """GenericDecorator visibility of a property or a group widget as
    pqGenericPropertyWidgetDecorator evaluates it, with the controlling properties at their
    defaults (or at `values`, {name: int})."""
    for element in decorators(item):
        name = element.GetAttribute("property")
        if values and name in values:
            current = values[name]
        else:
            current = proxy.GetProperty(name).GetElement(0)
        wanted = element.GetAttribute("value") or element.GetAttribute("values")
        match = str(int(current)) in wanted.split()
        if element.GetAttribute("inverse") == "1":
            match = not match
        if not match:
            return False
    return True


def default_rows(proxy):
    """The labels of the rows the panel shows with the gear off."""
    widget_groups = {}
    for g in range(proxy.GetNumberOfPropertyGroups()):
        group = proxy.GetPropertyGroup(g)
        if group.GetPanelWidget():
            for i in range(group.GetNumberOfProperties()):
                widget_groups[group.GetProperty(i).GetXMLName()] = group
    rows, counted_groups = [], set()
    it = servermanager.vtkSMOrderedPropertyIterator()
    it.SetProxy(proxy)
    it.Begin()
    while not it.IsAtEnd():
        prop = it.GetProperty()
        name = it.GetKey()
        it.Next()
        group = widget_groups.get(prop.GetXMLName())
        if group is not None and prop.IsA("vtkSMInputProperty"):
            continue  # the line widget's Input function: part of the group's one row
        if group is not None:
            if (group.GetXMLLabel() not in counted_groups and
                    group.GetPanelVisibility() != "advanced" and shown_by_decorators(proxy, group)):
                counted_groups.add(group.GetXMLLabel())
                rows.append("[%s]" % group.GetXMLLabel())
            continue
        if (prop.GetInformationOnly() or prop.IsA("vtkSMInputProperty") or
                prop.GetPanelVisibility() in ("advanced", "never")):
            continue
        if shown_by_decorators(proxy, prop):
            rows.append(name)
    return rows


PANELS = [("filters", "MIDIField"), ("filters", "RaySonification"), ("filters", "SymmetryProbe"),
          ("filters", "NotePatternQuery"), ("filters", "VortexDetection"),
          ("sources", "VortexLattice"), ("writers", "SonicWAVWriter"),
          ("writers", "SonicMIDIFileWriter"), ("filters", "TemporalSonification")]
MAPPED = {"MIDIField", "RaySonification", "SymmetryProbe", "NotePatternQuery",
          "TemporalSonification"}
for group_name, proxy_name in PANELS:
    proxy = new_proxy(group_name, proxy_name)
    if proxy is None:
        continue
    rows = default_rows(proxy)
    print("%s: %d default rows: %s" % (proxy_name, len(rows), ", ".join(rows)))
    check(len(rows) <= MAX_DEFAULT_ROWS,
          "%s shows %d rows by default (at most %d)" % (proxy_name, len(rows), MAX_DEFAULT_ROWS))
    # The gear must do something on the sonification filters: some rows only when advanced.
    it = servermanager.vtkSMPropertyIterator()
    it.SetProxy(proxy)
    it.Begin()
    advanced = 0
    while not it.IsAtEnd():
        prop, name = it.GetProperty(), it.GetKey()
        it.Next()
        doc = prop.GetDocumentation()
        text = doc.GetDescription() if doc is not None else None
        check(text is not None and text.strip() != "",
              "%s.%s has no documentation" % (proxy_name, name))
        advanced += prop.GetPanelVisibility() == "advanced"
        check(not (prop.IsA("vtkSMDoubleVectorProperty") and
                   prop.FindDomain("vtkSMEnumerationDomain") is not None),
              "%s.%s: a choice list on a double property draws no control" % (proxy_name, name))
    if group_name != "writers":
        check(advanced > 0, "%s has no advanced property: the gear does nothing" % proxy_name)
    if proxy_name in MAPPED:
        labels = [proxy.GetPropertyGroup(g).GetXMLLabel()
                  for g in range(proxy.GetNumberOfPropertyGroups())]
        check("MIDI Mapping" in labels, "%s: no MIDI Mapping group (%s)" % (proxy_name, labels))
        mapping = (proxy.GetPropertyGroup(labels.index("MIDI Mapping"))
                   if "MIDI Mapping" in labels else None)
        names = [mapping.GetProperty(i).GetXMLName()
                 for i in range(mapping.GetNumberOfProperties())] if mapping else []
        check({"Scale", "Octaves", "TonicKey", "UseCustomRange"} <= set(names),
              "%s: MIDI Mapping group holds %s" % (proxy_name, names))
    if proxy_name in ("RaySonification", "NotePatternQuery"):
        # What the Information tab uses to list "File Properties" (a reader's file).
        pname = servermanager.vtkSMCoreUtilities.GetFileNameProperty(proxy)
        check(pname is None, "%s is taken for a reader of its %s" % (proxy_name, pname))
    proxy.UnRegister(None)

# Step Size: only with March Method Fixed Step (1), on Ray Sonification.
ray_proxy = new_proxy("filters", "RaySonification")
step = ray_proxy.GetProperty("StepSize")
check(not shown_by_decorators(ray_proxy, step, {"MarchMethod": 0}), "Step Size shown for Exact")
check(shown_by_decorators(ray_proxy, step, {"MarchMethod": 1}), "Step Size hidden for Fixed Step")
# The HRTF file keeps a file chooser (the plugin's widget) without the FileListDomain.
hrtf = ray_proxy.GetProperty("HRTFFile")
check(hrtf.GetPanelWidget() == "sonicvolume_file_chooser",
      "HRTF File panel widget %r" % hrtf.GetPanelWidget())
for proxy_name in ("RaySonification", "SymmetryProbe"):
    proxy = new_proxy("filters", proxy_name)
    rate = proxy.GetProperty("SampleRate")
    domain = rate.FindDomain("vtkSMDiscreteDoubleDomain")
    values = [domain.GetValues()[i] for i in range(len(domain.GetValues()))] if domain else []
    check({44100.0, 48000.0} <= set(values),
          "%s Sample Rate slider values %s" % (proxy_name, values))
    proxy.UnRegister(None)
ray_proxy.UnRegister(None)

# Scripts keep setting the rate as a number, int or float, and get audio at that rate.
wavelet = Wavelet(WholeExtent=[-10, 10, -3, 3, -3, 3])
for rate in (48000, 44100.0):
    ray = RaySonification(Input=wavelet, Scalars=["POINTS", "RTData"],
                          Point1=[-10, 0, 0], Point2=[10, 0, 0], TotalDuration=0.5)
    ray.SampleRate = rate
    audio = dsa.WrapDataObject(servermanager.Fetch(ray, idx=0))
    got = audio.FieldData["SampleRate"][0]
    samples = len(np.asarray(audio.RowData["Mono"]))
    check(got == rate, "SampleRate %r gave field data %r" % (rate, got))
    # The scan lasts exactly TotalDuration: round(0.5 s x rate) samples.
    check(samples == round(0.5 * rate), "SampleRate %r gave %d samples" % (rate, samples))
    Delete(ray)

# The ignored hint must not come back in the sources (nor in the generated XML).
for path in (glob.glob(os.path.join(xml_source_dir, "*.xml")) +
             glob.glob(os.path.join(xml_source_dir, "*.xml.in")) +
             glob.glob(os.path.join(xml_generated_dir, "*.xml"))):
    with open(path) as f:
        text = f.read()
    check("<PanelVisibility" not in text, "%s uses <PanelVisibility>, ignored by 5.11" % path)
    if path.endswith(".xml"):
        try:
            ET.fromstring(text)
        except ET.ParseError as error:
            check(False, "%s is not well-formed: %s" % (path, error))

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("all property panel checks passed")
