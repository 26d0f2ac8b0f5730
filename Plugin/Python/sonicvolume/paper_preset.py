"""The paper's choices in one step (issue 17).

The paper (sections 3.4.1-3.4.2) maps values to a major scale with values outside the range
sent to the tonic and f = f_max to the closing octave note (n = floor(f / dd)), decays each
mode as env_i = exp(dur_i (D_i - d)) in distance along the ray, absorbs the impulse as
A_i = A_ini exp(-m D_i) with D_i from the ray's start, and spatialises the sound with an HRTF.
SonicVolume's defaults differ where a ParaView user is better served (equal-width degrees,
modes that do not overlap, the first mode at full level, mono); apply_paper_preset sets every
one of those choices to the paper's on the proxies given. The settings are ordinary
properties, so a state file keeps them.
"""

# Property -> value, in the order they are set. Values are the XML enumeration texts.
PAPER_SETTINGS = (
    ("Scale", "Major"),
    ("OutsideRange", "Tonic"),
    ("TopNote", "Closing Octave"),
    ("ContinuousPitch", 0),
    ("Envelope", "Paper"),
    ("AmplitudeMode", "Absorption"),
    ("AbsorptionOrigin", "Ray Start"),
    ("Spatialization", "HRTF"),
)


def apply_paper_preset(*proxies):
    """Sets the paper's choices on each proxy (MIDI Field, Ray Sonification, Note Pattern
    Query, Symmetry Probe: each gets the settings it has). Returns, per proxy, the list of
    (property, value) set. Raises ValueError for a proxy that has none of them."""
    applied = []
    for proxy in proxies:
        names = set(proxy.ListProperties())
        done = []
        for name, value in PAPER_SETTINGS:
            if name in names:
                proxy.SetPropertyWithName(name, value)
                done.append((name, value))
        if not done:
            raise ValueError("apply_paper_preset: %s has none of the paper's settings (%s)"
                             % (proxy.GetXMLLabel(), ", ".join(n for n, _ in PAPER_SETTINGS)))
        applied.append(done)
    return applied


def _text(value):
    # Enumeration values come back as their text (quoted by some ParaView versions), booleans
    # and ints as numbers: compare them as plain text.
    return str(value).strip("'\"")


def is_paper_preset(proxy):
    """True when every paper setting the proxy has holds the paper's value."""
    names = set(proxy.ListProperties())
    return all(_text(proxy.GetPropertyValue(n)) == _text(v) for n, v in PAPER_SETTINGS if n in names)
