"""Live sound for pvpython: scrubbing a ray, as the Sonification dock does while it is dragged,
and striking the note of a value, as its "listen at the pointer" does.

    import sonicvolume
    scrub = sonicvolume.Scrubber(ray, preview="sweep", seconds=0.5, device="loopback")
    for p1, p2 in positions:
        scrub.move(p1, p2)       # re-marches the ray in place and streams a preview of it
        scrub.listen(0.05)       # loopback: renders 50 ms of the stream; else waits 50 ms
    audio = scrub.audio()        # numpy (frames, 2): what the stream played (loopback devices)
    renders = scrub.renders()    # one dict per preview: id, event/start/output frames, label
    scrub.close()

    result = sonicvolume.scrub(ray, positions, interval=0.05)   # the same in one call

Each move sounds a short preview of the ray where it is now, on the AudioPlayer proxy's live
stream: "sweep" plays the ray's modes in `seconds` (a hidden copy of the ray with that Total
Duration: the same march and sound as the ray, only faster), "chord" every key its modes sound,
struck together. A preview replaces the one sounding with a crossfade; one that could not start
before the next move is dropped, never queued. The ray itself is moved too (move_ray=False
leaves it alone). In a client-server session the copy runs on the server and only its preview
comes to this client.

Devices: "loopback" renders nothing until listen() asks (headless tests: exact and faster than
real time); "loopback-realtime" renders in real time into a capture (latency on its sample
clock); "" the default sound card.
"""
import time

__all__ = ["Scrubber", "scrub", "strike_note"]


def _numpy():
    import numpy
    from vtkmodules.util import numpy_support
    return numpy, numpy_support


class Scrubber(object):
    """Streams previews of `ray` (a Ray Sonification) as it moves. See the module docstring."""

    def __init__(self, ray, preview="sweep", seconds=0.5, device="loopback", move_ray=True,
                 crossfade=None):
        from paraview import servermanager
        from .audio import player
        if preview not in ("sweep", "chord"):
            raise ValueError("preview must be 'sweep' or 'chord', not %r" % (preview,))
        if not 0.2 <= float(seconds) <= 1.0:
            raise ValueError("seconds must be in [0.2, 1] (a quick preview), not %r" % (seconds,))
        self.ray = ray
        self.preview = preview
        self.seconds = float(seconds)
        self.move_ray = move_ray
        self.player = player()
        sm = self.player.SMProxy
        sm.GetProperty("Device").SetElement(0, device or "")
        if crossfade is not None:
            sm.GetProperty("CrossfadeTime").SetElement(0, float(crossfade))
        sm.GetProperty("PreviewDuration").SetElement(0, self.seconds)
        sm.GetProperty("StreamStart").SetElement(0, 0.0)
        sm.GetProperty("StreamLength").SetElement(0, -1.0)
        sm.UpdateVTKObjects()
        self._object = sm.GetClientSideObject()
        pxm = servermanager.ProxyManager().SMProxyManager
        # The hidden copy that sounds the previews (not registered: no pipeline browser entry).
        self._copy = pxm.NewProxy("filters", "RaySonification")
        if self._copy is None:
            raise RuntimeError("the SonicVolume plugin is not loaded (sonicvolume.load_plugin())")
        self._copy.Copy(ray.SMProxy)
        for name, value in (("TimeMode", 1), ("TotalDuration", self.seconds),
                            ("NumberOfRays", 1), ("AudioForEachRay", 0)):
            self._copy.GetProperty(name).SetElement(0, value)
        self._copy.UpdateVTKObjects()
        self._mover = pxm.NewProxy("misc", "DataMover")
        self._mover.GetProperty("Producer").SetProxy(0, self._copy)
        self._mover.GetProperty("PortNumber").SetElement(0, 2 if preview == "chord" else 0)
        self._mover.UpdateVTKObjects()
        self._device = device or ""
        self._pieces = []
        # The loopback clock when this scrub began: audio()[0] is that device frame.
        self._command("MarkEvent")
        sm.UpdatePropertyInformation()
        rate = self._rate()
        self.start_frame = sm.GetProperty("StreamClock").GetElement(0) * rate
        self._first_id = sm.GetProperty("LastRenderId").GetElement(0) + 1

    def _log(self):
        """The player's render log (a vtkTable, its output 1)."""
        self._command("UpdateRenderLog")
        return self._object.GetOutputDataObject(1)

    def _rate(self):
        array = self._log().GetFieldData().GetArray("ClockRate")
        rate = array.GetValue(0) if array is not None else 0.0
        return rate if rate > 0 else 48000.0

    @staticmethod
    def _stereo(table):
        numpy, numpy_support = _numpy()
        left = numpy_support.vtk_to_numpy(table.GetColumnByName("Left"))
        right = numpy_support.vtk_to_numpy(table.GetColumnByName("Right"))
        return numpy.stack([left, right], axis=1).astype(numpy.float32)

    def _command(self, name):
        sm = self.player.SMProxy
        sm.InvokeCommand(name)
        sm.UpdatePropertyInformation(sm.GetProperty("LastError"))
        error = sm.GetProperty("LastError").GetElement(0)
        if error:
            raise RuntimeError("AudioPlayer %s: %s" % (name, error))

    def clock(self):
        """The player's sample clock now, seconds (the loopback device's frames / rate)."""
        sm = self.player.SMProxy
        sm.UpdatePropertyInformation(sm.GetProperty("StreamClock"))
        return sm.GetProperty("StreamClock").GetElement(0)

    def move(self, point1, point2, event_clock=None):
        """Moves the scan to point1 -> point2 and streams its preview; returns the render id.
        The latency of its sound counts from now, or from `event_clock` (seconds on clock()):
        when the motion it answers happened earlier."""
        sm = self.player.SMProxy
        if event_clock is None:
            self._command("MarkEvent")  # the latency of this move's sound starts now
        else:
            sm.GetProperty("EventClock").SetElement(0, float(event_clock))
            sm.UpdateVTKObjects()
            self._command("MarkEventAt")
        self._copy.GetProperty("Point1").SetElements3(*map(float, point1))
        self._copy.GetProperty("Point2").SetElements3(*map(float, point2))
        self._copy.UpdateVTKObjects()
        self._copy.UpdatePipeline()
        self._mover.InvokeCommand("Execute")
        moved = self._mover.GetClientSideObject()
        data = None
        for i in range(moved.GetNumberOfDataSets()):
            if moved.GetDataSetRank(i) == 0:  # the filter gathers its result on rank 0
                data = moved.GetDataSetAtIndex(i)
        if data is None:
            raise RuntimeError("the preview of the ray did not reach this client")
        self._object.SetInputDataObject(0, data)
        label = " ".join("%.17g" % v for v in list(point1) + list(point2))
        sm.GetProperty("StreamLabel").SetElement(0, label)
        sm.UpdateVTKObjects()
        self._command("StreamChord" if self.preview == "chord" else "StreamAudio")
        if self.move_ray:
            self.ray.Point1 = list(point1)
            self.ray.Point2 = list(point2)
            self.ray.UpdatePipeline()
        sm.UpdatePropertyInformation(sm.GetProperty("LastRenderId"))
        return sm.GetProperty("LastRenderId").GetElement(0)

    def listen(self, seconds):
        """Lets `seconds` of the stream play: renders them on the loopback device (at once),
        else waits that long."""
        if self._device == "loopback":
            sm = self.player.SMProxy
            sm.GetProperty("LoopbackFrames").SetElement(0, int(round(seconds * self._rate())))
            sm.UpdateVTKObjects()
            self._command("RenderLoopbackToOutput")
            self._pieces.append(self._stereo(self._object.GetOutputDataObject(0)))
        else:
            time.sleep(seconds)

    def audio(self):
        """numpy float32 (frames, 2) of what the stream played since this scrub began, on a
        loopback device (None on a sound card)."""
        numpy, _ = _numpy()
        if self._device == "loopback":
            if not self._pieces:
                return numpy.zeros((0, 2), numpy.float32)
            return numpy.concatenate(self._pieces)
        if self._device == "loopback-realtime":
            self._command("CaptureToOutput")
            return self._stereo(self._object.GetOutputDataObject(0))[int(self.start_frame):]
        return None

    def renders(self):
        """The previews of this scrub, oldest first: dicts with id, event_frame, submit_frame,
        start_frame, output_frame (-1: not yet), frames, dropped, label, and latency (seconds
        from the move to its first sample on the clock, None when unknown). Event and output
        frames count from audio()[0]; submit and start frames are the stream's own clock."""
        log = self._log()
        rate = log.GetFieldData().GetArray("ClockRate").GetValue(0)
        columns = ["Id", "EventFrame", "SubmitFrame", "StartFrame", "OutputFrame", "Frames", "Dropped"]
        out = []
        for r in range(log.GetNumberOfRows()):
            values = [log.GetColumnByName(c).GetValue(r) for c in columns]
            if values[0] < self._first_id:
                continue
            event = values[1] - self.start_frame if values[1] >= 0 else -1.0
            output = values[4] - self.start_frame if values[4] >= 0 else -1.0
            out.append({
                "id": int(values[0]), "event_frame": event, "submit_frame": int(values[2]),
                "start_frame": int(values[3]), "output_frame": output, "frames": int(values[5]),
                "dropped": bool(values[6]), "label": log.GetColumnByName("Label").GetValue(r),
                "latency": (output - event) / rate if output >= 0 and event >= 0 else None})
        return out

    def close(self):
        """Fades the stream out and releases the hidden copy of the ray."""
        self.player.SMProxy.InvokeCommand("FadeOutStream")
        self._mover = None
        self._copy = None


def scrub(ray, positions, interval=0.05, preview="sweep", seconds=0.5, device="loopback",
          move_ray=True, tail=None):
    """Moves `ray` through `positions` (pairs of end points), one every `interval` seconds,
    streaming a preview of each (see Scrubber); then lets `tail` seconds more play (default
    the preview's length). Returns (audio, renders): audio as Scrubber.audio(), renders as
    Scrubber.renders()."""
    s = Scrubber(ray, preview=preview, seconds=seconds, device=device, move_ray=move_ray)
    try:
        for p1, p2 in positions:
            s.move(p1, p2)
            s.listen(interval)
        s.listen(seconds if tail is None else tail)
        return s.audio(), s.renders()
    finally:
        s.close()


def strike_note(key, a4=440.0, seconds=1.0, interval=0.05, device=None):
    """Strikes MIDI `key` on the live stream, as the dock's "listen at the pointer" does for
    the note under the pointer: not again while the same key still sounds, never sooner than
    `interval` s after the last strike; -1 releases. Returns the AudioPlayer proxy."""
    from .audio import player
    p = player()
    sm = p.SMProxy
    if device is not None:
        sm.GetProperty("Device").SetElement(0, device)
    sm.GetProperty("StreamNoteKey").SetElement(0, int(key))
    sm.GetProperty("NoteA4Frequency").SetElement(0, float(a4))
    sm.GetProperty("StreamNoteDuration").SetElement(0, float(seconds))
    sm.GetProperty("StrikeInterval").SetElement(0, float(interval))
    sm.UpdateVTKObjects()
    sm.InvokeCommand("StreamNote")
    sm.UpdatePropertyInformation(sm.GetProperty("LastError"))
    error = sm.GetProperty("LastError").GetElement(0)
    if error:
        raise RuntimeError("cannot strike the note: %s" % error)
    return p
