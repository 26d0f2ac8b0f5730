"""pvpython side of the client-server tests (run by run_client_server.py).

Usage: pvpython --dr cs_client.py PLUGIN.so OUTDIR MODE [PORT [SERVER_PLUGIN.so]]
  builtin     the reference: a builtin session sonifies the ray; OUTDIR/builtin.npy
  remote      connects to the pvserver on localhost:PORT, loads the plugin on both sides with
              sonicvolume.load_plugin(), sonifies the ray on the server, fetches the audio
              (OUTDIR/remote.npy), plays it on this client through OpenAL's loopback device,
              then through the wave-file backend (ALSOFT_CONF) into OUTDIR/played.wav
  clientonly  negative control: connected, the plugin loaded on this client only; the server
              reports it missing, no filter is defined (the constructors do not exist), and
              sonicvolume.load_plugin with a server path that does not exist raises an error
              naming the server

The sonicvolume package is imported from the plugin (PYTHON_MODULES), never from sys.path.
"""
import os
import sys

import numpy as np

plugin, outdir, mode = sys.argv[1:4]
port = int(sys.argv[4]) if len(sys.argv) > 4 else 0
server_plugin = sys.argv[5] if len(sys.argv) > 5 else None  # default: the client's file
os.makedirs(outdir, exist_ok=True)

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def finish():
    print("%d failure(s)" % len(failures))
    sys.exit(1 if failures else 0)


if mode != "builtin":
    Connect("localhost", port)
    check(servermanager.ActiveConnection.IsRemote(), "the connection is not remote")

# The client's copy: after it, `import sonicvolume` is served from the plugin.
LoadPlugin(plugin, remote=False, ns=globals())
import sonicvolume  # noqa: E402
check(getattr(sonicvolume, "__loader__", None).__class__.__name__ == "ParaViewLoader",
      "sonicvolume was not imported from the plugin (loader %r)"
      % (getattr(sonicvolume, "__loader__", None),))

if mode == "clientonly":
    # The filters' proxies are known to the client, but the server has no vtkRaySonification.
    pm = servermanager.vtkSMProxyManager.GetProxyManager()
    info = pm.GetPluginManager().GetRemoteInformation(servermanager.ActiveConnection.Session)
    on_server = [info.GetPluginLoaded(i) for i in range(info.GetNumberOfPlugins())
                 if info.GetPluginName(i) == "SonicVolume"]
    check(on_server in ([], [False]), "the server reports SonicVolume loaded: %s" % on_server)
    # ParaView keeps proxy definitions on the server: a client-only load defines no filter
    # (in a script, RaySonification is a NameError; in the GUI, no menu entry).
    check("RaySonification" not in globals() and "MIDIField" not in globals(),
          "the filters' constructors exist though the server lacks the plugin")
    try:
        sonicvolume.load_plugin(plugin, ns=globals(),
                                server_path="/nonexistent/SonicVolume/SonicVolume.so")
        check(False, "load_plugin with a missing server file raised nothing")
    except RuntimeError as error:
        text = str(error)
        print("load_plugin refused: %s" % text)
        check("not on the server" in text and "localhost" in text,
              "the error does not name the server side: %s" % text)
    finish()

sonicvolume.load_plugin(ns=globals(), server_path=server_plugin)  # the server too, if connected

plm = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
infos = [("client", plm.GetLocalInformation())]
if mode == "remote":
    infos.append(("server", plm.GetRemoteInformation(servermanager.ActiveConnection.Session)))
for side, info in infos:
    index = [i for i in range(info.GetNumberOfPlugins()) if info.GetPluginName(i) == "SonicVolume"]
    check(len(index) == 1 and info.GetPluginLoaded(index[0]), "not loaded on the %s" % side)
    if index:
        i = index[0]
        check(info.GetRequiredOnServer(i) and info.GetRequiredOnClient(i),
              "%s: RequiredOnServer %s, RequiredOnClient %s"
              % (side, info.GetRequiredOnServer(i), info.GetRequiredOnClient(i)))
        check(info.GetPluginVersion(i) == sonicvolume.__version__,
              "%s: plugin version %s, package %s"
              % (side, info.GetPluginVersion(i), sonicvolume.__version__))

# A diagonal ray through a Wavelet that a 2-rank server splits between its ranks; HRTF, so the
# server also reads the SOFA file and the client plays Left and Right untouched.
wavelet = Wavelet(WholeExtent=[-20, 20, -20, 20, -20, 20])
ray = RaySonification(Input=wavelet)
ray.Scalars = ["POINTS", "RTData"]
ray.Point1 = [-20.0, -15.0, -10.0]
ray.Point2 = [20.0, 15.0, 10.0]
ray.TotalDuration = 0.3
ray.Spatialization = "HRTF"
ray.UpdatePipeline()

if mode == "remote":
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    print("server ranks: %d" % ranks)
    np.save(os.path.join(outdir, "ranks.npy"), np.array([ranks]))

# What the client's player is given: Ray Sonification gathers the audio on the first rank.
audio = dsa.WrapDataObject(servermanager.Fetch(ray, 0, idx=0))
left = np.asarray(audio.RowData["Left"], dtype=np.float32)
right = np.asarray(audio.RowData["Right"], dtype=np.float32)
check(len(left) == round(0.3 * 48000), "audio length %d" % len(left))
check(float(np.max(np.abs(left))) > 0.01, "the audio is silent")
np.save(os.path.join(outdir, mode + ".npy"), np.stack([left, right]))

if mode == "remote":
    player = sonicvolume.play(ray, device="loopback")
    check(player is not None, "play(device='loopback') returned None")
    if player is not None:
        sm = player.SMProxy
        sm.UpdatePropertyInformation()
        check(sm.GetProperty("Channels").GetElement(0) == "Left,Right",
              "loopback channels %s" % sm.GetProperty("Channels").GetElement(0))
        check(abs(sm.GetProperty("Duration").GetElement(0) - len(left) / 48000.0) < 1e-9,
              "loopback duration %g" % sm.GetProperty("Duration").GetElement(0))
        check(sm.GetProperty("LastError").GetElement(0) == "",
              "loopback error %s" % sm.GetProperty("LastError").GetElement(0))
    sonicvolume.close()
    # The same through the default device, which ALSOFT_CONF makes OpenAL's wave-file
    # writer: what the client really played, compared by the driver (0.3 s in real time).
    player = sonicvolume.play(ray, wait=True)
    check(player is not None, "play() through the wave backend returned None")
    sonicvolume.close()  # closing the device finalises the file

finish()
