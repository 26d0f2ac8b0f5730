#!/usr/bin/python3
"""Reads the WAV and MIDI files that SonicVolume::Core writes back with independent tools.

    check_exported_files.py <SonicVolumeWriteSampleFiles executable> <scratch directory>

Runs the helper to write known files (a 440 Hz sine as 16-bit and float WAV, mono and stereo,
and a MIDI file of known modes), then checks them with:
  - soxi: sample rate, channels, bit depth, encoding, sample count, file type;
  - ffprobe -show_streams: codec (pcm_s16le / pcm_f32le), sample rate, channels, bits,
    duration;
  - sox ... stat: peak and RMS amplitude of each channel;
  - sox ... -t raw -> numpy: every sample against the expected sine;
  - mido.MidiFile: type 0, ticks per beat, tempo, program change, note on/off keys in order,
    velocities, and absolute times in seconds (through the file's tempo) within one tick.
Exits non-zero with a message listing every mismatch. A missing tool is a failure, not a skip:
setup.sh installs sox, ffmpeg and python3-mido.

The expected content below must match the table in WriteSampleFiles.cxx.
"""
import json
import math
import os
import shutil
import subprocess
import sys

FAILURES = []


def fail(message):
    FAILURES.append(message)
    print("MISMATCH: " + message, file=sys.stderr)


def check(condition, message):
    if not condition:
        fail(message)
    return condition


def close(actual, expected, tolerance):
    return abs(actual - expected) <= tolerance


def require_tools():
    missing = []
    for tool, package in (("sox", "sox"), ("soxi", "sox"), ("ffprobe", "ffmpeg")):
        if shutil.which(tool) is None:
            missing.append("'%s' (Debian package %s)" % (tool, package))
    try:
        import mido  # noqa: F401
    except ImportError as e:
        missing.append("Python module 'mido' (Debian package python3-mido): %s" % e)
    try:
        import numpy  # noqa: F401
    except ImportError as e:
        missing.append("Python module 'numpy' (Debian package python3-numpy): %s" % e)
    if missing:
        print("FAIL: required tool(s) missing, cannot check the exported files: " +
              ", ".join(missing) + ". Run 'bash setup.sh deps' to install them.",
              file=sys.stderr)
        sys.exit(1)


def run(args):
    result = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if result.returncode != 0:
        raise RuntimeError("command %s failed with exit code %d: %s" % (
            " ".join(args), result.returncode, result.stderr.decode(errors="replace")))
    return result


# ---- WAV ----------------------------------------------------------------------------------

# name, encoding, rate, frames, amplitude per channel (same table as WriteSampleFiles.cxx)
WAVS = [
    ("sine_pcm16_mono.wav", "pcm16", 44100, 11025, [0.5]),
    ("sine_pcm16_stereo.wav", "pcm16", 48000, 24000, [0.5, 0.25]),
    ("sine_float_mono.wav", "float", 48000, 24000, [0.75]),
    ("sine_float_stereo.wav", "float", 44100, 22050, [0.5, 0.25]),
]


def expected_samples(rate, frames, amplitude):
    import numpy as np
    n = np.arange(frames, dtype=np.float64)
    # The helper computes in double and stores float32.
    return (amplitude * np.sin(2.0 * math.pi * 440.0 * n / rate)).astype(np.float32)


def soxi(path, flag):
    return run(["soxi", flag, path]).stdout.decode().strip()


def sox_stat(path, channel):
    """`sox file -n remix <channel> stat`: the statistics of one channel (1-based)."""
    out = run(["sox", path, "-n", "remix", str(channel), "stat"]).stderr.decode()
    stats = {}
    for line in out.splitlines():
        if ":" in line:
            key, value = line.split(":", 1)
            try:
                stats[" ".join(key.split())] = float(value)
            except ValueError:
                pass
    return stats


def sox_raw(path, encoding, channels):
    """The samples as decoded by sox, one numpy row per frame."""
    import numpy as np
    if encoding == "pcm16":
        args, dtype = ["-e", "signed-integer", "-b", "16"], "<i2"
    else:
        args, dtype = ["-e", "floating-point", "-b", "32"], "<f4"
    raw = run(["sox", path, "-t", "raw"] + args + ["-L", "-"]).stdout
    return np.frombuffer(raw, dtype=dtype).reshape(-1, channels)


def check_wav(directory, name, encoding, rate, frames, amplitudes):
    import numpy as np
    path = os.path.join(directory, name)
    channels = len(amplitudes)
    if not check(os.path.isfile(path), "%s was not written" % name):
        return

    # soxi (sox --i)
    check(soxi(path, "-t") == "wav", "%s: soxi type %r, expected wav" % (name, soxi(path, "-t")))
    check(soxi(path, "-r") == str(rate), "%s: soxi rate %s, expected %d" % (name, soxi(path, "-r"), rate))
    check(soxi(path, "-c") == str(channels),
          "%s: soxi channels %s, expected %d" % (name, soxi(path, "-c"), channels))
    bits = 16 if encoding == "pcm16" else 32
    check(soxi(path, "-b") == str(bits), "%s: soxi bits %s, expected %d" % (name, soxi(path, "-b"), bits))
    enc = "Signed Integer PCM" if encoding == "pcm16" else "Floating Point PCM"
    check(soxi(path, "-e") == enc, "%s: soxi encoding %r, expected %r" % (name, soxi(path, "-e"), enc))
    check(soxi(path, "-s") == str(frames),
          "%s: soxi sample count %s, expected %d" % (name, soxi(path, "-s"), frames))

    # ffprobe
    probe = json.loads(run(["ffprobe", "-v", "error", "-show_streams", "-of", "json", path]).stdout)
    streams = probe.get("streams", [])
    if check(len(streams) == 1, "%s: ffprobe found %d streams, expected 1" % (name, len(streams))):
        s = streams[0]
        codec = "pcm_s16le" if encoding == "pcm16" else "pcm_f32le"
        check(s.get("codec_name") == codec,
              "%s: ffprobe codec %r, expected %r" % (name, s.get("codec_name"), codec))
        check(s.get("sample_rate") == str(rate),
              "%s: ffprobe sample_rate %r, expected %d" % (name, s.get("sample_rate"), rate))
        check(s.get("channels") == channels,
              "%s: ffprobe channels %r, expected %d" % (name, s.get("channels"), channels))
        check(s.get("bits_per_sample") == bits,
              "%s: ffprobe bits_per_sample %r, expected %d" % (name, s.get("bits_per_sample"), bits))
        duration = float(s.get("duration", "nan"))
        check(close(duration, frames / rate, 1e-6),
              "%s: ffprobe duration %r s, expected %.6f" % (name, s.get("duration"), frames / rate))
        if "duration_ts" in s:
            check(s["duration_ts"] == frames,
                  "%s: ffprobe duration_ts %r, expected %d" % (name, s["duration_ts"], frames))

    # sox stat per channel: peak and RMS. sox scales 16-bit samples by 1/32768 while the
    # writer maps by 32767, so PCM16 values may differ by up to 1.5/32768; sox prints 6 digits.
    tolerance = 2.0 / 32768 if encoding == "pcm16" else 2e-6
    for c, amplitude in enumerate(amplitudes):
        expected = expected_samples(rate, frames, amplitude).astype(np.float64)
        stats = sox_stat(path, c + 1)
        check(stats.get("Samples read") == frames,
              "%s channel %d: sox stat read %s samples, expected %d" % (name, c, stats.get("Samples read"), frames))
        for key, value in (("Maximum amplitude", expected.max()), ("Minimum amplitude", expected.min()),
                           ("RMS amplitude", math.sqrt(float(np.mean(expected ** 2))))):
            got = stats.get(key)
            check(got is not None and close(got, value, tolerance),
                  "%s channel %d: sox stat %s %s, expected %.6f (+-%g)" % (name, c, key, got, value, tolerance))
        # And the amplitude itself (the peak of a sampled 440 Hz sine is within 1e-3 of it).
        check(close(stats.get("Maximum amplitude", 0.0), amplitude, 1e-3),
              "%s channel %d: peak %s, expected about %g" % (name, c, stats.get("Maximum amplitude"), amplitude))

    # Every sample, as decoded by sox.
    samples = sox_raw(path, encoding, channels)
    if not check(samples.shape == (frames, channels),
                 "%s: sox decoded %s samples, expected %s" % (name, samples.shape, (frames, channels))):
        return
    for c, amplitude in enumerate(amplitudes):
        expected = expected_samples(rate, frames, amplitude).astype(np.float64)
        if encoding == "pcm16":
            # round(x * 32767), half away from zero; 1 LSB of slack for libm differences.
            scaled = expected * 32767.0
            quantised = np.sign(scaled) * np.floor(np.abs(scaled) + 0.5)
            diff = np.abs(samples[:, c].astype(np.float64) - quantised)
            check(diff.max() <= 1.0, "%s channel %d: a 16-bit sample is off by %d LSB at frame %d" % (
                name, c, diff.max(), int(diff.argmax())))
        else:
            # sox passes floats through 32-bit integers: an error of about 2^-31.
            diff = np.abs(samples[:, c].astype(np.float64) - expected)
            check(diff.max() <= 1e-7, "%s channel %d: a float sample is off by %g at frame %d" % (
                name, c, diff.max(), int(diff.argmax())))


# ---- MIDI ---------------------------------------------------------------------------------

TICKS_PER_BEAT = 480
TEMPO_US = 600000  # 100 bpm
CHANNEL = 2
PROGRAM = 40
TICK_SECONDS = TEMPO_US / 1e6 / TICKS_PER_BEAT  # 1/800 s

# The modes of WriteSampleFiles.cxx, as the note events they must become, in file order:
# (type, key, velocity, absolute time in seconds). Velocity = clamp(round(127 a / max a), 10, 127)
# with max a = 1.0; note-offs carry 64. Silent mode at 0.5 s: no events. Key 67 has zero
# duration: one tick. The first 72 (1.3 s + 1.0 s) is cut where the second 72 starts (1.8 s);
# at equal times note-offs precede note-ons.
EXPECTED_NOTES = [
    ("note_on", 60, 127, 0.00),
    ("note_off", 60, 64, 0.50),
    ("note_on", 64, 64, 0.75),        # 127 * 0.5 = 63.5 -> 64
    ("note_off", 64, 64, 1.25),
    ("note_on", 67, 32, 1.25),        # 31.75 -> 32
    ("note_off", 67, 64, 1.25 + TICK_SECONDS),
    ("note_on", 72, 102, 1.30),       # 101.6 -> 102
    ("note_off", 72, 64, 1.80),
    ("note_on", 72, 76, 1.80),        # 76.2 -> 76
    ("note_off", 72, 64, 2.50),
    ("note_on", 60, 10, 2.50),        # 6.35 -> 6 -> minimum 10
    ("note_off", 60, 64, 2.80),
]


def check_midi(directory):
    import mido
    name = "modes.mid"
    path = os.path.join(directory, name)
    if not check(os.path.isfile(path), "%s was not written" % name):
        return
    mid = mido.MidiFile(path)
    check(mid.type == 0, "%s: MIDI file type %d, expected 0" % (name, mid.type))
    check(mid.ticks_per_beat == TICKS_PER_BEAT,
          "%s: ticks per beat %d, expected %d" % (name, mid.ticks_per_beat, TICKS_PER_BEAT))
    if not check(len(mid.tracks) == 1, "%s: %d tracks, expected 1" % (name, len(mid.tracks))):
        return

    # Absolute ticks from the track's delta times.
    events = []
    tick = 0
    for msg in mid.tracks[0]:
        tick += msg.time
        events.append((tick, msg))
    if not check(len(events) >= 3, "%s: only %d events" % (name, len(events))):
        return
    tick0, tempo = events[0]
    check(tempo.type == "set_tempo" and tempo.tempo == TEMPO_US and tick0 == 0,
          "%s: first event %s at tick %d, expected set_tempo %d at 0" % (name, tempo, tick0, TEMPO_US))
    check(mido.tempo2bpm(TEMPO_US) == 100, "tempo constant is not 100 bpm")
    tick1, program = events[1]
    check(program.type == "program_change" and program.program == PROGRAM and
          program.channel == CHANNEL and tick1 == 0,
          "%s: second event %s at tick %d, expected program_change %d on channel %d at 0" % (
              name, program, tick1, PROGRAM, CHANNEL))
    tick_end, end = events[-1]
    check(end.type == "end_of_track", "%s: last event %s, expected end_of_track" % (name, end))

    notes = [(t, m) for t, m in events[2:-1]]
    others = [m for t, m in notes if m.type not in ("note_on", "note_off")]
    check(not others, "%s: unexpected events %s" % (name, others))
    notes = [(t, m) for t, m in notes if m.type in ("note_on", "note_off")]
    if not check(len(notes) == len(EXPECTED_NOTES),
                 "%s: %d note events, expected %d: %s" % (name, len(notes), len(EXPECTED_NOTES),
                                                          [str(m) for t, m in notes])):
        return
    for i, ((t, msg), (kind, key, velocity, seconds)) in enumerate(zip(notes, EXPECTED_NOTES)):
        label = "%s: note event %d (%s)" % (name, i, msg)
        check(msg.type == kind, "%s: type %s, expected %s" % (label, msg.type, kind))
        check(msg.note == key, "%s: key %d, expected %d" % (label, msg.note, key))
        check(msg.velocity == velocity, "%s: velocity %d, expected %d" % (label, msg.velocity, velocity))
        check(msg.channel == CHANNEL, "%s: channel %d, expected %d" % (label, msg.channel, CHANNEL))
        got = mido.tick2second(t, mid.ticks_per_beat, tempo.tempo)
        check(close(got, seconds, TICK_SECONDS + 1e-9),
              "%s: at %.6f s, expected %.6f s (within one tick, %.6f s)" % (label, got, seconds, TICK_SECONDS))
    check(tick_end == notes[-1][0], "%s: end_of_track at tick %d, after the last note at %d" % (
        name, tick_end, notes[-1][0]))

    # mido's own playback timing (tempo applied by mido): the same absolute times.
    now = 0.0
    played = []
    for msg in mid:
        now += msg.time
        if msg.type in ("note_on", "note_off"):
            played.append(now)
    check(len(played) == len(EXPECTED_NOTES) and
          all(close(p, e[3], TICK_SECONDS + 1e-9) for p, e in zip(played, EXPECTED_NOTES)),
          "%s: mido playback times %s differ from %s" % (name, played, [e[3] for e in EXPECTED_NOTES]))
    check(close(mid.length, 2.80, TICK_SECONDS + 1e-9), "%s: length %.6f s, expected 2.8 s" % (name, mid.length))


def main():
    if len(sys.argv) != 3:
        print("usage: check_exported_files.py <SonicVolumeWriteSampleFiles> <scratch directory>",
              file=sys.stderr)
        return 2
    require_tools()
    helper, directory = sys.argv[1], sys.argv[2]
    if os.path.isdir(directory):
        shutil.rmtree(directory)
    os.makedirs(directory)
    try:
        print(run([helper, directory]).stdout.decode(), end="")
        for spec in WAVS:
            check_wav(directory, *spec)
        check_midi(directory)
    except Exception as e:  # a tool failing or a file unreadable is a failure too
        fail("%s: %s" % (type(e).__name__, e))
    if FAILURES:
        print("FAIL: %d mismatch(es) in the exported files (in %s):\n  %s" % (
            len(FAILURES), directory, "\n  ".join(FAILURES)), file=sys.stderr)
        return 1
    print("OK: %d WAV files and 1 MIDI file read back by soxi, ffprobe, sox stat, sox raw and mido"
          % len(WAVS))
    return 0


if __name__ == "__main__":
    sys.exit(main())
