#!/usr/bin/python3
"""Reads the libsndfile formats of issue 13 back with independent tools.

    check_audio_formats.py <SonicVolumeWriteSampleFiles executable> <scratch directory>

The helper writes (same table as WriteSampleFiles.cxx) a 440 Hz sine per channel as:
  - a 4-channel 16-bit and a 6-channel float WAV: soxi/ffprobe channels, rate, frames, and the
    WAVE_FORMAT_EXTENSIBLE header with channel mask 0 (ffprobe: layout "unknown"; libsndfile
    alone would have written quad and 5.1, routing rays to surround speakers);
  - a stereo FLAC: lossless, every sample decoded by sox equal to round(x * 32767);
  - a stereo Ogg Vorbis at quality 0.9: frames exact, samples within a stated tolerance;
  - empty.wav, empty.flac, empty.ogg: 0 frames, mono, 48 kHz: soxi and ffprobe open each and
    report its rate and channel, and sox decodes no sample (a 0-byte FLAC was rejected by all);
  - rays.mid, three rays as a format-1 file: mido reads a tempo track and one named track per
    ray, with notes, channels and times.
A missing tool is a failure, not a skip (setup.sh installs sox, ffmpeg, python3-mido).
"""
import json
import math
import os
import shutil
import struct
import subprocess
import sys

import numpy as np

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("MISMATCH: " + message, file=sys.stderr)
    return condition


def run(args):
    result = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if result.returncode != 0:
        raise RuntimeError("%s failed (%d): %s" % (" ".join(args), result.returncode,
                                                   result.stderr.decode(errors="replace")))
    return result


def sine(rate, frames, amplitude):
    n = np.arange(frames, dtype=np.float64)
    return (amplitude * np.sin(2.0 * math.pi * 440.0 * n / rate)).astype(np.float32).astype(np.float64)


def quantised(x):
    scaled = x * 32767.0
    return np.sign(scaled) * np.floor(np.abs(scaled) + 0.5)


def probe(path):
    streams = json.loads(run(["ffprobe", "-v", "error", "-show_streams", "-of", "json", path]).stdout)["streams"]
    check(len(streams) == 1, "%s: ffprobe found %d streams" % (path, len(streams)))
    return streams[0]


def soxi(path, flag):
    return run(["soxi", flag, path]).stdout.decode().strip()


def sox_raw(path, encoding, channels):
    args, dtype = ((["-e", "signed-integer", "-b", "16"], "<i2") if encoding == "s16"
                   else (["-e", "floating-point", "-b", "32"], "<f4"))
    raw = run(["sox", path, "-t", "raw"] + args + ["-L", "-"]).stdout
    return np.frombuffer(raw, dtype=dtype).reshape(-1, channels).astype(np.float64)


def check_common(path, codec, rate, frames, channels):
    name = os.path.basename(path)
    check(soxi(path, "-r") == str(rate), "%s: soxi rate %s, expected %d" % (name, soxi(path, "-r"), rate))
    check(soxi(path, "-c") == str(channels), "%s: soxi channels %s, expected %d" % (name, soxi(path, "-c"), channels))
    check(soxi(path, "-s") == str(frames), "%s: soxi frames %s, expected %d" % (name, soxi(path, "-s"), frames))
    s = probe(path)
    check(s.get("codec_name") == codec, "%s: ffprobe codec %r, expected %r" % (name, s.get("codec_name"), codec))
    check(s.get("sample_rate") == str(rate), "%s: ffprobe rate %r" % (name, s.get("sample_rate")))
    check(s.get("channels") == channels, "%s: ffprobe channels %r" % (name, s.get("channels")))
    check(s.get("duration_ts") == frames, "%s: ffprobe duration_ts %r, expected %d" % (name, s.get("duration_ts"), frames))
    return s


def check_wavex(directory, name, encoding, rate, frames, amplitudes):
    path = os.path.join(directory, name)
    channels = len(amplitudes)
    s = check_common(path, "pcm_s16le" if encoding == "s16" else "pcm_f32le", rate, frames, channels)
    # No speaker layout: ffprobe reports none (its JSON leaves the key out for mask 0; the
    # compact output says "unknown"), not quad / 5.1.
    check(s.get("channel_layout") in (None, "unknown"),
          "%s: ffprobe channel_layout %r, expected 'unknown' (mask 0)" % (name, s.get("channel_layout")))
    with open(path, "rb") as f:
        head = f.read(68)
    tag, cb_size, mask = struct.unpack("<H", head[20:22])[0], struct.unpack("<H", head[36:38])[0], \
        struct.unpack("<I", head[40:44])[0]
    check(head[12:16] == b"fmt " and tag == 0xFFFE and cb_size == 22,
          "%s: not a WAVE_FORMAT_EXTENSIBLE header (tag 0x%X, cbSize %d)" % (name, tag, cb_size))
    check(mask == 0, "%s: channel mask 0x%X, expected 0" % (name, mask))
    sub = struct.unpack("<H", head[44:46])[0]
    check(sub == (1 if encoding == "s16" else 3), "%s: sub-format %d" % (name, sub))
    samples = sox_raw(path, encoding, channels)
    for c, a in enumerate(amplitudes):
        expected = sine(rate, frames, a)
        if encoding == "s16":
            # sox returns the stored integers: exactly the writer's quantisation.
            diff = np.abs(samples[:, c] - quantised(expected)).max()
            check(diff == 0, "%s channel %d: off by %g LSB" % (name, c, diff))
        else:
            # sox passes floats through 32-bit integers: about 2^-31.
            diff = np.abs(samples[:, c] - expected).max()
            check(diff <= 1e-7, "%s channel %d: off by %g" % (name, c, diff))


def check_flac(directory):
    path = os.path.join(directory, "sine_stereo.flac")
    s = check_common(path, "flac", 48000, 24000, 2)
    check(s.get("sample_fmt") == "s16", "FLAC: ffprobe sample_fmt %r, expected s16" % s.get("sample_fmt"))
    samples = sox_raw(path, "s16", 2)
    for c, a in enumerate([0.5, 0.25]):
        # Lossless: every decoded sample equals the writer's round(x * 32767).
        diff = np.abs(samples[:, c] - quantised(sine(48000, 24000, a))).max()
        check(diff == 0, "FLAC channel %d: not sample-exact, off by %g LSB" % (c, diff))


def check_ogg(directory):
    path = os.path.join(directory, "sine_stereo.ogg")
    check_common(path, "vorbis", 44100, 44100, 2)
    samples = sox_raw(path, "f32", 2)
    for c, a in enumerate([0.5, 0.25]):
        expected = sine(44100, 44100, a)
        # Vorbis is a perceptual codec: it keeps the spectrum, not the waveform. Measured with
        # libvorbis 1.3.7 at quality 0.9 on this sine: error RMS 0.92 % of the signal RMS
        # (-41 dB), peak error 0.0075. Tolerances: 2 % (-34 dB) and 0.02 of full scale, room
        # for another libvorbis; the RMS level itself within 1 %.
        err = math.sqrt(np.mean((samples[:, c] - expected) ** 2)) / math.sqrt(np.mean(expected ** 2))
        check(err < 0.02, "Ogg channel %d: error RMS %.4f of the signal, expected < 0.02" % (c, err))
        peak = np.abs(samples[:, c] - expected).max()
        check(peak < 0.02, "Ogg channel %d: peak error %.4f, expected < 0.02" % (c, peak))
        level = math.sqrt(np.mean(samples[:, c] ** 2)) / math.sqrt(np.mean(expected ** 2))
        check(abs(level - 1) < 0.01, "Ogg channel %d: RMS level ratio %.4f" % (c, level))


def check_empty(directory):
    for name, codec in (("empty.wav", "pcm_s16le"), ("empty.flac", "flac"), ("empty.ogg", "vorbis")):
        path = os.path.join(directory, name)
        check(os.path.getsize(path) > 0, "%s: 0 bytes" % name)
        check(soxi(path, "-r") == "48000", "%s: soxi rate %s" % (name, soxi(path, "-r")))
        check(soxi(path, "-c") == "1", "%s: soxi channels %s" % (name, soxi(path, "-c")))
        # soxi -s: 0 for WAV and Ogg; FLAC's STREAMINFO cannot tell 0 samples from "unknown",
        # which soxi also prints as 0.
        check(soxi(path, "-s") == "0", "%s: soxi frames %s, expected 0" % (name, soxi(path, "-s")))
        s = probe(path)
        check(s.get("codec_name") == codec, "%s: ffprobe codec %r, expected %r" % (name, s.get("codec_name"), codec))
        check(s.get("sample_rate") == "48000", "%s: ffprobe rate %r" % (name, s.get("sample_rate")))
        check(s.get("channels") == 1, "%s: ffprobe channels %r" % (name, s.get("channels")))
        samples = sox_raw(path, "s16", 1)
        check(samples.shape[0] == 0, "%s: sox decoded %d samples, expected none" % (name, samples.shape[0]))


def check_rays_midi(directory):
    import mido
    mid = mido.MidiFile(os.path.join(directory, "rays.mid"))
    check(mid.type == 1, "rays.mid: type %d, expected 1" % mid.type)
    if not check(len(mid.tracks) == 4, "rays.mid: %d tracks, expected 4 (tempo + 3 rays)" % len(mid.tracks)):
        return
    tempo = [m for m in mid.tracks[0]]
    check([m.type for m in tempo] == ["set_tempo", "end_of_track"] and tempo[0].tempo == 600000,
          "rays.mid: track 0 is %s, expected the tempo alone" % tempo)
    # Ray r on channel 2 + r (the writer's channel 2, then the next ones; 9 is skipped).
    base = [(60, 0.00, 0.50), (64, 0.75, 1.25), (67, 1.25, 1.25 + 1 / 800), (72, 1.30, 1.80),
            (72, 1.80, 2.50), (60, 2.50, 2.80)]
    for r, (shift, count) in enumerate([(0, 6), (7, 6), (0, 0)]):
        track = mid.tracks[r + 1]
        check(track.name == "Ray %d" % r, "rays.mid track %d: name %r" % (r + 1, track.name))
        tick, notes, on = 0, [], {}
        for m in track:
            tick += m.time
            if m.type in ("note_on", "note_off"):
                check(m.channel == 2 + r, "rays.mid ray %d: a note on channel %d" % (r, m.channel))
                seconds = mido.tick2second(tick, mid.ticks_per_beat, 600000)
                if m.type == "note_on" and m.velocity > 0:
                    on[m.note] = seconds
                else:
                    notes.append((m.note, on.pop(m.note), seconds))
        notes.sort(key=lambda n: (n[1], n[0]))
        expected = [(k + shift, t0, t1) for k, t0, t1 in base][:count]
        ok = len(notes) == len(expected) and all(
            a[0] == b[0] and abs(a[1] - b[1]) <= 1 / 800 and abs(a[2] - b[2]) <= 1 / 800
            for a, b in zip(notes, expected))  # one tick: 1/800 s at 480 ticks, 100 bpm
        check(ok, "rays.mid ray %d: notes %s, expected %s" % (r, notes, expected))


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    for tool in ("sox", "soxi", "ffprobe"):
        if shutil.which(tool) is None:
            print("FAIL: %s missing (bash setup.sh deps)" % tool, file=sys.stderr)
            return 1
    helper, directory = sys.argv[1], sys.argv[2]
    shutil.rmtree(directory, ignore_errors=True)
    os.makedirs(directory)
    try:
        run([helper, directory])
        check_wavex(directory, "sine_pcm16_4ch.wav", "s16", 48000, 4800, [0.5, 0.4, 0.3, 0.2])
        check_wavex(directory, "sine_float_6ch.wav", "f32", 44100, 4410, [0.6, 0.5, 0.4, 0.3, 0.2, 0.1])
        check_flac(directory)
        check_ogg(directory)
        check_empty(directory)
        check_rays_midi(directory)
    except Exception as e:  # a tool failing or a file unreadable is a failure too
        check(False, "%s: %s" % (type(e).__name__, e))
    if FAILURES:
        print("FAIL: %d mismatch(es)" % len(FAILURES), file=sys.stderr)
        return 1
    print("OK: WAVEX (4 and 6 channels, mask 0), FLAC sample-exact, Ogg within tolerance, "
          "empty WAV/FLAC/Ogg, format-1 MIDI read back by soxi, ffprobe, sox and mido")
    return 0


if __name__ == "__main__":
    sys.exit(main())
