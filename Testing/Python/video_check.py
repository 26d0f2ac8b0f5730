"""Checks a video with sound written by sonicvolume.save_animation, with FFmpeg's own tools
(ffprobe reads the container, ffmpeg decodes): one video and one audio stream, the two of the
same duration within one frame, and the decoded audio equal to the filter's audio sample by
sample within the lossy codec's tolerance, with no time shift.

Tolerances (why these numbers):
- durations: within one frame period (1 / frame rate), the issue's sync requirement.
- time shift: the decoded audio is cross-correlated with the filter's over +-1 frame; the
  peak must be at lag 0 exactly (the AAC encoder's priming delay is removed by the MP4 edit
  list, Vorbis has none in WebM), so sound and picture start together.
- sample by sample, over the whole length: the signal-to-error ratio (rms of the filter's
  samples over rms of the difference) must be at least 30 dB overall (error rms at most 3.2 %
  of the signal's) and at least MIN_WINDOW_SNR_DB in every 0.1 s window that holds sound
  (rms above -60 dBFS), so a local glitch or a slow drift of the audio against the picture
  cannot hide in the average; and no sample may be off by more than 0.25 (-12 dBFS). Measured
  with AAC at 192 kb/s: 41-43 dB overall on Wavelet rays, 34.8 dB on the denser Fig. 5 ray
  (largest error 0.14, at mode onsets, where a perceptual codec smears the attack); Vorbis at
  192 kb/s 35-38 dB. A shift of one sample of the same audio reads about 17 dB, the audio of
  another ray about 0 dB.
"""
import json
import subprocess

import numpy as np

MIN_SNR_DB = 30.0
MIN_WINDOW_SNR_DB = 15.0
MAX_SAMPLE_ERROR = 0.25
WINDOW_SECONDS = 0.1


def probe(path):
    """{"video": [...], "audio": [...], "format": {...}} from ffprobe, frames counted."""
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_streams",
                          "-show_format", "-of", "json", path], check=True,
                         stdout=subprocess.PIPE, universal_newlines=True).stdout
    info = json.loads(out)
    streams = info.get("streams", [])
    return {"video": [s for s in streams if s.get("codec_type") == "video"],
            "audio": [s for s in streams if s.get("codec_type") == "audio"],
            "other": [s for s in streams if s.get("codec_type") not in ("video", "audio")],
            "format": info.get("format", {})}


def frame_rate(stream):
    num, den = stream["r_frame_rate"].split("/")
    return float(num) / float(den)


def decode_audio(path, rate, channels):
    """The first audio stream decoded by ffmpeg as float32 at `rate`, shape (n, channels)."""
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-map", "0:a:0", "-f", "f32le",
                          "-ac", str(channels), "-ar", str(rate), "-"], check=True,
                         stdout=subprocess.PIPE).stdout
    return np.frombuffer(raw, "<f4").reshape(-1, channels)


def decode_gray_frames(path, width=64, height=36):
    """Every video frame, scaled to width x height grey levels: shape (frames, height, width)."""
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-map", "0:v:0", "-vf",
                          "scale=%d:%d" % (width, height), "-f", "rawvideo", "-pix_fmt", "gray",
                          "-"], check=True, stdout=subprocess.PIPE).stdout
    return np.frombuffer(raw, np.uint8).reshape(-1, height, width).astype(float)


def window_snr(decoded, reference, window):
    """The smallest SNR (dB) over the windows of `window` samples whose reference rms is above
    -60 dBFS, or inf if none is."""
    n = reference.shape[0]
    d = decoded[:n].astype(float)
    worst = float("inf")
    for start in range(0, n - window + 1, window):
        r = reference[start:start + window].astype(float)
        signal = np.sqrt(np.mean(r ** 2))
        if signal < 1e-3:
            continue
        error = np.sqrt(np.mean((d[start:start + window] - r) ** 2))
        worst = min(worst, float("inf") if error == 0 else 20.0 * np.log10(signal / error))
    return worst


def compare_audio(decoded, reference, max_lag):
    """(lag of the cross-correlation peak within +-max_lag, SNR in dB, largest sample error)
    of the decoded audio against the reference, both (n, channels); compared over the
    reference's length (the decoder may add up to one codec frame of silence at the end)."""
    n = reference.shape[0]
    if decoded.shape[0] < n:
        raise AssertionError("the decoded audio has %d samples, the filter's %d"
                             % (decoded.shape[0], n))
    d = decoded[:n].astype(float)
    r = reference.astype(float)
    # Cross-correlation by FFT, summed over channels.
    size = 1 << int(np.ceil(np.log2(2 * n)))
    spectrum = np.zeros(size // 2 + 1, complex)
    for c in range(r.shape[1]):
        spectrum += np.fft.rfft(d[:, c], size) * np.conj(np.fft.rfft(r[:, c], size))
    corr = np.fft.irfft(spectrum, size)
    lags = np.concatenate([np.arange(0, max_lag + 1), np.arange(-max_lag, 0)])
    values = np.concatenate([corr[:max_lag + 1], corr[size - max_lag:]])
    lag = int(lags[int(np.argmax(values))])
    error = d - r
    signal_rms = np.sqrt(np.mean(r ** 2))
    error_rms = np.sqrt(np.mean(error ** 2))
    snr = float("inf") if error_rms == 0 else 20.0 * np.log10(signal_rms / error_rms)
    return lag, snr, float(np.abs(error).max())


def check_video(path, reference, rate, expect_fps=None):
    """Asserts everything the module docstring lists; returns the numbers measured."""
    info = probe(path)
    if len(info["video"]) != 1 or len(info["audio"]) != 1 or info["other"]:
        raise AssertionError("%s: %d video, %d audio and %d other streams (want 1, 1, 0)"
                             % (path, len(info["video"]), len(info["audio"]), len(info["other"])))
    video, audio = info["video"][0], info["audio"][0]
    fps = frame_rate(video)
    if expect_fps is not None and abs(fps - expect_fps) > 1e-6:
        raise AssertionError("%s: %g frames/s, asked for %g" % (path, fps, expect_fps))
    frames = int(video["nb_read_frames"])
    channels = int(audio["channels"])
    if channels != reference.shape[1]:
        raise AssertionError("%s: %d audio channels, the filter's audio has %d"
                             % (path, channels, reference.shape[1]))
    decoded = decode_audio(path, rate, channels)
    video_seconds = frames / fps
    audio_seconds = decoded.shape[0] / float(rate)
    if abs(video_seconds - audio_seconds) > 1.0 / fps:
        raise AssertionError("%s: video %.4f s (%d frames), audio %.4f s: more than a frame apart"
                             % (path, video_seconds, frames, audio_seconds))
    # The filter's audio padded with silence to the video's length, as save_animation does.
    padded = int(round(frames * rate / fps))
    ref = np.vstack([reference, np.zeros((max(0, padded - reference.shape[0]), channels))])
    lag, snr, max_error = compare_audio(decoded, ref, int(round(rate / fps)))
    if lag != 0:
        raise AssertionError("%s: the audio is shifted by %d samples against the filter's"
                             % (path, lag))
    worst = window_snr(decoded, ref, int(round(WINDOW_SECONDS * rate)))
    if snr < MIN_SNR_DB or worst < MIN_WINDOW_SNR_DB or max_error > MAX_SAMPLE_ERROR:
        raise AssertionError("%s: decoded audio %.1f dB from the filter's (worst 0.1 s window "
                             "%.1f dB), largest error %.4f (need >= %.0f dB, >= %.0f dB, <= %.2f)"
                             % (path, snr, worst, max_error, MIN_SNR_DB, MIN_WINDOW_SNR_DB,
                                MAX_SAMPLE_ERROR))
    return {"video_codec": video["codec_name"], "audio_codec": audio["codec_name"],
            "frames": frames, "fps": fps, "video_s": video_seconds, "audio_s": audio_seconds,
            "lag": lag, "snr_db": snr, "window_snr_db": worst, "max_error": max_error}
