"""Audio read by an independent tool (sox), for the GUI checks that compare what the dock
played (OpenAL's wave-file backend) with the ray's own audio."""
import subprocess

import numpy as np


def rate_of(path):
    """The sample rate of `path`, as soxi reads it."""
    return int(subprocess.run(["soxi", "-r", path], check=True, capture_output=True,
                              text=True).stdout)


def samples(path, rate):
    """`path` as mono float64 samples at `rate` (sox -c 1 averages the channels)."""
    raw = subprocess.run(["sox", path, "-t", "f32", "-c", "1", "-r", str(rate), "-"],
                         check=True, capture_output=True).stdout
    return np.frombuffer(raw, dtype=np.float32).astype(np.float64)
