"""Playback and the listener, for pvpython (client side).

    import sonicvolume
    ray = RaySonification(Input=..., Spatialization='HRTF')
    sonicvolume.listen_from_camera(ray)      # the listener is the active view's camera
    sonicvolume.play(ray)                    # plays the Audio output on this machine
    sonicvolume.position()                   # seconds being heard now (a cursor)
    sonicvolume.stop()
    sonicvolume.play_notes([60, 64, 67])     # previews MIDI keys (what the dock's piano does)

The sound plays on the client, where the listener is: play() fetches the audio table from the
server (in client-server sessions too) and hands it to a client-only AudioPlayer proxy
(vtkSonicAudioPlayer: OpenAL Soft, streamed on a worker thread, so nothing blocks). Under
pvbatch, or with no audio device, play() prints why and returns None; saving the audio as a
WAV file (SaveData('ray.wav', proxy=OutputPort(ray, 0))) works either way.
"""
import math
import sys
import time

__all__ = ["play", "play_notes", "stop", "pause", "resume", "seek", "position", "playing", "player", "close",
           "listen_from_camera"]

_PLAYER = None


def _say(message):
    sys.stderr.write("sonicvolume: %s\n" % message)
    sys.stderr.flush()


def _wav_hint(source_name="ray"):
    return ("the audio can still be saved as a WAV file: SaveData('%s.wav', "
            "proxy=OutputPort(%s, 0))." % (source_name, source_name))


def player():
    """The session's AudioPlayer proxy (created on first use; client side only)."""
    global _PLAYER
    from paraview import servermanager
    from . import HAS_PLAYBACK
    if not HAS_PLAYBACK:
        # The proxy is defined (its XML ships in every build) but its class is not built in.
        raise RuntimeError("this SonicVolume build has no player (a server-only build, "
                           "SONICVOLUME_BUILD_PLAYBACK=OFF): play on a client with the full plugin")
    if _PLAYER is None:
        pxm = servermanager.ProxyManager()
        sm = pxm.SMProxyManager.NewProxy("sonicvolume_players", "AudioPlayer")
        if sm is None:
            raise RuntimeError("the SonicVolume plugin is not loaded (sonicvolume.load_plugin())")
        _PLAYER = servermanager._getPyProxy(sm)
        sm.UpdateVTKObjects()
    return _PLAYER


def _info(name):
    p = player()
    p.SMProxy.UpdatePropertyInformation()
    return p.SMProxy.GetProperty(name).GetElement(0)


def _command(name):
    p = player()
    p.SMProxy.InvokeCommand(name)
    error = _info("LastError")
    return error


def play(source, port=0, loop=False, gain=1.0, wait=False, device="", timeout=None):
    """Plays the audio table of `source` (output `port`, default 0: Ray Sonification's Audio)
    on this client: Left and Right untouched when present (HRTF or Stereo Pan), else Mono.

    loop, gain: playback settings; wait: return only when the sound has ended (not with
    loop); device: an OpenAL device name ("" the default, "loopback" renders nowhere).
    Returns the AudioPlayer proxy, or None after printing why nothing plays (pvbatch, no
    audio device, no audio column)."""
    from paraview import servermanager
    pm = servermanager.vtkProcessModule
    if pm.GetProcessType() == pm.PROCESS_BATCH:
        _say("pvbatch plays no sound (batch runs have no listener); " + _wav_hint())
        return None
    from . import HAS_PLAYBACK
    if not HAS_PLAYBACK:
        _say("this SonicVolume build has no player (server-only); " + _wav_hint())
        return None
    # The filter gathers its result on the first rank: fetch that rank's output.
    table = servermanager.Fetch(source, 0, idx=port)
    p = player()
    sm = p.SMProxy
    sm.GetProperty("Device").SetElement(0, device or "")
    sm.GetProperty("Loop").SetElement(0, 1 if loop else 0)
    sm.GetProperty("Gain").SetElement(0, float(gain))
    sm.UpdateVTKObjects()
    sm.GetClientSideObject().SetInputDataObject(0, table)
    error = _command("Play")
    if error:
        _say("cannot play: %s In pvpython: SaveData('ray.wav', proxy=OutputPort(ray, 0))."
             % error)
        return None
    if wait and not loop:
        duration = _info("Duration")
        deadline = time.time() + (timeout if timeout is not None else duration + 5.0)
        while _info("Playing") and time.time() < deadline:
            time.sleep(0.02)
    return p


def play_notes(keys, seconds=0.6, a4=440.0, wait=False, device=""):
    """Plays MIDI `keys` one after the other, `seconds` each (A4 = `a4` Hz), synthesised by the
    AudioPlayer proxy's PlayNotes: the same preview the Sonification dock plays for a piano
    key or a matched pattern. Returns the AudioPlayer proxy, or None after printing why
    nothing plays (pvbatch, no audio device, a key outside 0..127)."""
    from paraview import servermanager
    pm = servermanager.vtkProcessModule
    if pm.GetProcessType() == pm.PROCESS_BATCH:
        _say("pvbatch plays no sound (batch runs have no listener).")
        return None
    from . import HAS_PLAYBACK
    if not HAS_PLAYBACK:
        _say("this SonicVolume build has no player (server-only).")
        return None
    p = player()
    sm = p.SMProxy
    sm.GetProperty("Device").SetElement(0, device or "")
    keys = [int(k) for k in keys]
    prop = sm.GetProperty("NoteKeys")
    prop.SetNumberOfElements(len(keys))
    for i, k in enumerate(keys):
        prop.SetElement(i, k)
    sm.GetProperty("NoteDuration").SetElement(0, float(seconds))
    sm.GetProperty("NoteA4Frequency").SetElement(0, float(a4))
    sm.UpdateVTKObjects()
    error = _command("PlayNotes")
    if error:
        _say("cannot play the notes: %s" % error)
        return None
    if wait:
        deadline = time.time() + float(seconds) * len(keys) + 5.0
        while _info("Playing") and time.time() < deadline:
            time.sleep(0.02)
    return p


def close():
    """Stops and closes the audio device (the next play() opens it again)."""
    if _PLAYER is not None:
        _command("Close")


def stop():
    """Stops playing and rewinds."""
    if _PLAYER is not None:
        _command("Stop")


def pause():
    """Pauses; resume() continues from the same position."""
    if _PLAYER is not None:
        _command("Pause")


def resume():
    """Resumes after pause() (or plays again from the start after the end)."""
    if _PLAYER is not None:
        error = _command("Play")
        if error:
            _say("cannot play: " + error)
            return False
    return _PLAYER is not None


def seek(seconds):
    """Moves the playing position to `seconds` from the start."""
    p = player()
    p.SMProxy.GetProperty("Seek").SetElement(0, float(seconds))
    p.SMProxy.UpdateProperty("Seek", 1)  # forced: seeking twice to the same time works


def position():
    """The position being heard, seconds from the start of the audio (0 before play())."""
    return _info("Position") if _PLAYER is not None else 0.0


def playing():
    """True while the audio plays."""
    return bool(_info("Playing")) if _PLAYER is not None else False


def _camera(view):
    """(position, focal point, view up) of a view: its vtkCamera when it has one, else its
    Camera* properties."""
    camera = view.GetActiveCamera() if hasattr(view, "GetActiveCamera") else None
    if camera is not None:
        return (list(camera.GetPosition()), list(camera.GetFocalPoint()),
                list(camera.GetViewUp()))
    return (list(view.CameraPosition), list(view.CameraFocalPoint), list(view.CameraViewUp))


def listen_from_camera(ray, view=None):
    """Puts the listener of a Ray Sonification where the camera of `view` (default: the
    active view) is: Listener Mode Explicit, Listener Position = camera position, Listener
    Forward = focal point - position, Listener Up = view-up. Call it again after moving the
    camera (the GUI dock can do this on every camera change). Returns the forward vector."""
    if view is None:
        from paraview import simple
        view = simple.GetActiveView()
    if view is None:
        raise RuntimeError("there is no active view to listen from; pass view=")
    position, focal, up = _camera(view)
    forward = [f - p for f, p in zip(focal, position)]
    if math.sqrt(sum(f * f for f in forward)) == 0.0:
        raise ValueError("the camera's focal point equals its position: no direction to face")
    ray.ListenerMode = "Explicit"
    ray.ListenerPosition = position
    ray.ListenerForward = forward
    ray.ListenerUp = up
    return forward
