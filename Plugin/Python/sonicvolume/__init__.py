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


def piano_annotations(midi_source):
    """[(key, name), ...] of every note of a MIDI Field's current mapping, low to high.

    Read from the filter's LegendAnnotations information property, so it needs no data
    transfer and is valid before the filter has run."""
    midi_source.UpdatePropertyInformation()
    text = midi_source.GetPropertyValue("LegendAnnotations")
    if not text:
        raise ValueError("the MIDI Field settings are invalid: no notes to show in a legend")
    items = text.split(";")
    return [(int(items[i]), items[i + 1]) for i in range(0, len(items), 2)]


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
    the lookup table is discretised so that each key is one flat band, and annotated."""
    from paraview import simple
    notes = piano_annotations(midi_source)
    keys = [k for k, _ in notes]
    if view is None:
        view = simple.GetActiveViewOrCreate("RenderView")
    display = simple.GetDisplayProperties(midi_source, view)
    association = "POINTS" if midi_source.PointData.GetArray(array) is not None else "CELLS"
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
