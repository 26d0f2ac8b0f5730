"""Reads the 32-bit float WAV files that tests check (SonicVolume's own float export and
OpenAL Soft's wave-file backend), parsed here from the RIFF chunks so that no audio library
under test is trusted. Shared by the pvpython tests and the GUI checks."""
import struct

import numpy as np

# WAVE_FORMAT_IEEE_FLOAT, and WAVE_FORMAT_EXTENSIBLE (what OpenAL's wave backend writes).
FLOAT_TAGS = (3, 0xFFFE)


def read_float_wav(path):
    """(channels, rate, interleaved float32 samples) of a RIFF/WAVE file of 32-bit floats.
    A data chunk cut short (a writer stopped mid-sample) keeps its whole samples. Raises
    ValueError for anything that is not such a file."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"RIFF" or data[8:12] != b"WAVE":
        raise ValueError("%s is not a WAV file" % path)
    at, fmt = 12, None
    while at + 8 <= len(data):
        tag, size = data[at:at + 4], struct.unpack("<I", data[at + 4:at + 8])[0]
        body = data[at + 8:at + 8 + size]
        if tag == b"fmt ":
            fmt = struct.unpack("<HHIIHH", body[:16])
        elif tag == b"data" and fmt:
            if fmt[0] not in FLOAT_TAGS or fmt[5] != 32:
                raise ValueError("%s is not a 32-bit float WAV file" % path)
            return fmt[1], fmt[2], np.frombuffer(body[:len(body) // 4 * 4], dtype="<f4")
        at += 8 + size + (size & 1)
    raise ValueError("%s has no data chunk" % path)
