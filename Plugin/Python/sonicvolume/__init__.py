"""pvpython helpers for the SonicVolume plugin.

The package ships inside the plugin: once ParaView has loaded SonicVolume (PV_PLUGIN_PATH, the
plugin manager, or LoadPlugin), `import sonicvolume` works with no sys.path edit, and
load_plugin() loads it on the server too when this client is connected to a pvserver:

    # PV_PLUGIN_PATH=<prefix>/lib/paraview-X.Y/plugins pvpython  (or LoadPlugin(path) first)
    from paraview.simple import *
    import sonicvolume
    sonicvolume.load_plugin(ns=globals())      # also on the server when connected to one
    midi = MIDIField(Input=Wavelet(), Scalars=['POINTS', 'RTData'])
    Show(midi)
    sonicvolume.apply_piano_legend(midi)       # MIDIKey as a piano-scale legend with note names

(tested as written by Testing/Install: ctest -R Install.Tree)
"""
import colorsys
import os
import re

__all__ = ["load_plugin", "piano_annotations", "piano_colors", "apply_piano_legend",
           "__version__", "HAS_PLAYBACK"]

PLUGIN_NAME = "SonicVolume"


def _checkout_version():
    """project(VERSION) of the source checkout this package is imported from."""
    cmake = os.path.join(os.path.dirname(__file__), "..", "..", "..", "CMakeLists.txt")
    with open(cmake) as f:
        match = re.search(r"project\(SonicVolume VERSION ([0-9.]+)", f.read())
    if match is None:
        raise RuntimeError("no project(SonicVolume VERSION ...) in %s" % cmake)
    return match.group(1)


try:
    # Configured by CMake: the copy the plugin embeds knows its build.
    from ._build import HAS_PLAYBACK, __version__
except ImportError:
    # Imported from the source tree (Plugin/Python on sys.path, as the tests and demos do,
    # with the full build): the checkout's project(VERSION).
    __version__ = _checkout_version()
    HAS_PLAYBACK = True

_NOTE_NAMES = ["C", "C#", "D", "D#", "E", "F", "F#", "G", "G#", "A", "A#", "B"]


def key_name(key):
    """Scientific pitch name of a MIDI key (60 -> 'C4'), as the C++ core writes it."""
    key = int(key)
    if key < 0 or key > 127:
        return "-"
    return "%s%d" % (_NOTE_NAMES[key % 12], key // 12 - 1)


def _plugin_index(info):
    """Index of SonicVolume in a vtkPVPluginsInformation, or None."""
    for i in range(info.GetNumberOfPlugins()):
        if info.GetPluginName(i) == PLUGIN_NAME:
            return i
    return None


def _loaded_file(info):
    """The file of the SonicVolume plugin a process has loaded, or None."""
    i = _plugin_index(info)
    if i is not None and info.GetPluginLoaded(i):
        return info.GetPluginFileName(i)
    return None


def load_plugin(path=None, ns=None, server_path=None):
    """Loads the SonicVolume plugin on both sides of the session: on this client (the player,
    the dock, the proxies' definitions) and, when connected to a pvserver, on the server,
    where the filters run. In a builtin session both sides are this process.

    path: the plugin file (SonicVolume.so); default $SONICVOLUME_PLUGIN, else the copy this
    client has already loaded (PV_PLUGIN_PATH, the plugin manager, LoadPlugin).
    server_path: the plugin file as the server sees it; default the copy the server has
    already loaded (its PV_PLUGIN_PATH), else `path` (same machine or shared file system).
    ns receives the new proxy constructors (MIDIField, ...), default paraview.simple's
    namespace. Returns the client's path; raises RuntimeError naming the side that failed."""
    from paraview import servermanager, simple
    ns = ns if ns is not None else vars(simple)
    connection = servermanager.ActiveConnection
    if connection is None:
        raise RuntimeError("no ParaView session: Connect() (or start pvpython) first")
    plm = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
    path = path or os.environ.get("SONICVOLUME_PLUGIN") or _loaded_file(plm.GetLocalInformation())
    if not path or not os.path.exists(path):
        raise RuntimeError(
            "SonicVolume plugin not found: pass its path or set SONICVOLUME_PLUGIN "
            "(got %r)" % (path,))
    path = os.path.abspath(path)  # the server's working folder is not this one
    simple.LoadPlugin(path, remote=False, ns=ns)
    if connection.IsRemote():
        remote_info = plm.GetRemoteInformation(connection.Session)
        server_path = server_path or _loaded_file(remote_info) or path
        try:
            simple.LoadPlugin(server_path, remote=True, ns=ns)
        except RuntimeError as error:
            raise RuntimeError(
                "the SonicVolume plugin loaded on this client but not on the server %s "
                "(%s): its filters run there. Pass server_path= as the server sees the file."
                % (connection.GetURI(), error))
    return path


def _input_of(proxy):
    """The proxy feeding `proxy`'s first input, or None (a source, a reader)."""
    if "Input" not in proxy.ListProperties():
        return None
    upstream = proxy.Input
    if isinstance(upstream, (list, tuple)):
        upstream = upstream[0] if upstream else None
    # An OutputPort (OutputPort(ray, 3)) stands for its proxy.
    return getattr(upstream, "Proxy", upstream) if upstream is not None else None


def _note_source(source):
    """The SonicVolume filter that made `source`'s notes: the first proxy with a
    LegendAnnotations property going up the first inputs (a Slice of a MIDI Field has the MIDI
    Field's notes), as the GUI's note legend finds it; None when there is none (a reader)."""
    proxy = getattr(source, "Proxy", source)  # an OutputPort
    for _ in range(64):  # a bound, in case of a cycle in a broken pipeline
        if proxy is None:
            return None
        if "LegendAnnotations" in proxy.ListProperties():
            return proxy
        proxy = _input_of(proxy)
    return None


def _recorded_notes(source):
    """[(key, name), ...] from the MIDI_Keys (and MIDI_NoteNames) field data the mapping
    records in its output, kept by a saved .vti; [] without them. Only those two arrays are
    fetched (PassArrays), not the data."""
    from paraview import servermanager, simple
    if "MIDI_Keys" not in source.FieldData.keys():
        return []
    arrays = [a for a in ("MIDI_Keys", "MIDI_NoteNames") if a in source.FieldData.keys()]
    only = simple.PassArrays(Input=source, PointDataArrays=[], CellDataArrays=[],
                             FieldDataArrays=arrays)
    try:
        data = servermanager.Fetch(only)
    finally:
        simple.Delete(only)
    field = data.GetFieldData() if data is not None else None
    keys = field.GetAbstractArray("MIDI_Keys") if field is not None else None
    if keys is None:
        return []
    names = field.GetAbstractArray("MIDI_NoteNames")
    notes = []
    for i in range(keys.GetNumberOfValues()):
        key = int(keys.GetVariantValue(i).ToInt())
        name = names.GetVariantValue(i).ToString() if names is not None and \
            i < names.GetNumberOfValues() else key_name(key)
        notes.append((key, name))
    return sorted(notes)


def piano_annotations(midi_source):
    """[(key, name), ...] of every note of the mapping that made `midi_source`'s MIDIKey, low
    to high.

    From the LegendAnnotations information property of the SonicVolume filter that made it
    (`midi_source` itself or the first one up its first inputs), so it needs no data transfer
    and is valid before the filter has run; for any other source whose output carries the
    mapping's field data (a reader of a saved MIDI Field output), from MIDI_Keys and
    MIDI_NoteNames. Raises ValueError saying what is needed otherwise."""
    source = _note_source(midi_source)
    if source is not None:
        source.UpdatePropertyInformation()
        text = source.GetPropertyValue("LegendAnnotations")
        if not text:
            raise ValueError("the settings of %s are invalid: its mapping has no notes to show "
                             "in a legend" % source.GetXMLLabel())
        items = text.split(";")
        return [(int(items[i]), items[i + 1]) for i in range(0, len(items), 2)]
    notes = _recorded_notes(midi_source)
    if not notes:
        raise ValueError(
            "%s has no notes for a legend: apply_piano_legend needs a SonicVolume filter "
            "upstream (MIDI Field, Ray Sonification, ...) or the mapping's field data MIDI_Keys "
            "in the output (MIDI Field writes it; a saved .vti keeps it). Map the data with "
            "MIDI Field first." % midi_source.GetXMLLabel())
    return notes


def piano_colors(keys):
    """One RGB colour per key, low to high: a hue ramp from blue to red over the scale, with
    black-key notes (sharps) drawn darker, so the legend reads like a coloured keyboard."""
    keys = list(keys)
    colors = []
    for i, key in enumerate(keys):
        t = i / max(1, len(keys) - 1)
        hue = (2.0 / 3.0) * (1.0 - t)  # blue -> cyan -> green -> yellow -> red
        value = 0.65 if "#" in key_name(key) else 0.95
        colors.append(colorsys.hsv_to_rgb(hue, 0.85, value))
    return colors


def apply_piano_legend(midi_source, view=None, array="MIDIKey", show_bar=True):
    """Colours `array` of a MIDI Field output with one colour per note and shows a legend
    labelled with note names (paper Fig. 6a). Works for surface and volume representations:
    the lookup table is discretised so that each key is one flat band, and annotated.
    `midi_source` is any source whose output holds MIDIKey and whose notes piano_annotations
    finds: a SonicVolume filter, what is downstream of one, or a reader of a saved output."""
    from paraview import simple
    notes = piano_annotations(midi_source)
    keys = [k for k, _ in notes]
    if view is None:
        view = simple.GetActiveViewOrCreate("RenderView")
    if midi_source.PointData.GetArray(array) is not None:
        association = "POINTS"
    elif midi_source.CellData.GetArray(array) is not None:
        association = "CELLS"
    else:
        raise ValueError("%s has no point or cell array %s to colour by note" %
                         (midi_source.GetXMLLabel(), array))
    display = simple.GetDisplayProperties(midi_source, view)
    simple.ColorBy(display, (association, array))
    lut = simple.GetColorTransferFunction(array)
    lut.InterpretValuesAsCategories = 0
    lut.AutomaticRescaleRangeMode = "Never"
    # Near-constant bands: key k is flat over [k - 0.25, k + 0.25] (wider flat parts would make
    # the volume mapper ask for a huge colour texture), one colour per note, so volume
    # rendering (which samples the function continuously) shows the same colours as surfaces.
    lo, hi = keys[0] - 0.5, keys[-1] + 0.5
    points = []
    for key, rgb in zip(keys, piano_colors(keys)):
        for x in (key - 0.25, key + 0.25):
            points.extend([min(max(x, lo), hi)] + list(rgb))
    points[0], points[-4] = lo, hi
    lut.ColorSpace = "RGB"
    lut.RGBPoints = points
    lut.Annotations = [str(v) for kv in notes for v in kv]
    if show_bar:
        display.SetScalarBarVisibility(view, True)
        bar = simple.GetScalarBar(lut, view)
        bar.Title = "Note"
        bar.ComponentTitle = ""
        bar.DrawTickLabels = 0
        bar.DrawTickMarks = 0
        bar.AddRangeLabels = 0
        bar.DrawAnnotations = 1
    return lut



# Playback on the client and the camera as listener (sonicvolume/audio.py).
from .audio import (close, listen_from_camera, pause, play, play_notes, player, playing,  # noqa: E402
                    position, resume, seek, stop)
__all__ += ["play", "play_notes", "stop", "pause", "resume", "seek", "position", "playing", "player", "close",
            "listen_from_camera"]

# Live sound: scrubbing a ray and striking the note of a value (sonicvolume/scrub.py).
from .scrub import Scrubber, scrub, strike_note  # noqa: E402
__all__ += ["Scrubber", "scrub", "strike_note"]

# The paper's choices in one step (sonicvolume/paper_preset.py).
from .paper_preset import PAPER_SETTINGS, apply_paper_preset, is_paper_preset  # noqa: E402
__all__ += ["PAPER_SETTINGS", "apply_paper_preset", "is_paper_preset"]

# Videos with sound (sonicvolume/video.py).
from .video import save_animation, video_encoders  # noqa: E402
__all__ += ["save_animation", "video_encoders"]
