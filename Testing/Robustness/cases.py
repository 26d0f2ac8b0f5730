"""The bad-input suite (issue 11): one case per entry, each run in its own pvpython process by
run_case.py. A case is Python run by child.py (helpers: W, image, fetch, audio, modes, keys_of)
with the VTK errors and warnings it must produce (substrings, case-insensitive); a case that
names no error must produce none, and one that names no warning none either (unless it says
any_warning). Optional: address_space (RLIMIT_AS in bytes), env, timeout (s).

`python3 cases.py` lists the case names (CMake adds one ctest per name)."""
import textwrap

CASES = {}


def case(name, code, errors=(), warnings=(), **options):
    assert name not in CASES, name
    CASES[name] = dict(code=textwrap.dedent(code), errors=list(errors), warnings=list(warnings),
                       **options)


# ---- shared snippets ------------------------------------------------------------------------
OVERFLOW = 'c = Calculator(Input=Wavelet(), ResultArrayName="f", Function="(RTData-157)*1.4e306")\n'
DENORMAL = 'c = Calculator(Input=Wavelet(), ResultArrayName="f", Function="RTData*1e-300*1e-22")\n'
RAMP = 'c = Calculator(Input=Wavelet(WholeExtent=[-10, 10, -3, 3, -3, 3]), ResultArrayName="f", Function="coordsX + 10")\n'
NAN_FIELD = '''
v = np.fromfunction(lambda k, j, i: i + 0.5 * j, (6, 7, 8))
v[2, 3, 4] = np.nan; v[1, 1, 1] = np.inf; v[4, 5, 6] = -np.inf
src = image(v)
'''
RAY = 'ray = RaySonification(Input=c, Scalars=["POINTS", "f"], Point1=[-10, 0.1, 0.2], Point2=[10, 0.1, 0.2], TotalDuration=0.5)\n'


def ray_ok(extra=""):
    return RAMP + RAY + extra + '''
ray.UpdatePipeline()
a = audio(ray)
assert len(a["Mono" if "Mono" in a else "Left"]) > 0
'''


def query_case(name, pattern, **expect):
    """A Note Pattern Query case on the Wavelet: `pattern` is the Pattern as Python source."""
    case(name, '''
q = NotePatternQuery(Input=Wavelet(), Scalars=["POINTS", "RTData"], Pattern=%s)
q.UpdatePipeline()
''' % pattern, **expect)


# ---- MIDI Field -----------------------------------------------------------------------------
case("MIDIField.OverflowingRange", OVERFLOW + '''
m = MIDIField(Input=c, Scalars=["POINTS", "f"])
k = keys_of(m)
assert k.min() >= 0 and k.max() <= 127 and len(np.unique(k)) == 14, np.unique(k)
''')
case("MIDIField.DenormalRange", DENORMAL + '''
m = MIDIField(Input=c, Scalars=["POINTS", "f"])
k = keys_of(m)
assert k.min() >= 0 and k.max() <= 127 and len(np.unique(k)) > 1, np.unique(k)
''')
case("MIDIField.ExtremeCustomRange", '''
m = MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"], UseCustomRange=1, CustomRange=[-1.7e308, 1.7e308])
k = keys_of(m)
assert k.min() >= 0 and k.max() <= 127
''')
case("MIDIField.A4Is1e308", '''
m = MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"], A4Frequency=1e308, ComputeFrequency=1)
m.UpdatePipeline()
''', errors=["A4 frequency 1e+308 Hz"])
case("MIDIField.NaNAndInf", NAN_FIELD + '''
m = MIDIField(Input=src, Scalars=["POINTS", "f"], ComputeFrequency=1)
k = keys_of(m)
hz = keys_of(m, "Frequency")
assert k.min() >= 0 and np.all(np.isfinite(hz))
''', warnings=["3 NaN or Inf value(s)"])
case("MIDIField.AllNaN", '''
src = image(np.full((3, 4, 5), np.nan))
m = MIDIField(Input=src, Scalars=["POINTS", "f"])
k = keys_of(m)
assert np.all(k == 60), np.unique(k)
''', warnings=["has no finite value"])
case("MIDIField.Constant", '''
src = image(np.full((3, 4, 5), 2.5))
m = MIDIField(Input=src, Scalars=["POINTS", "f"])
assert np.all(keys_of(m) == 60)
''', warnings=["is constant"])
case("MIDIField.Empty", '''
m = MIDIField(Input=image(np.zeros((0, 0, 0))), Scalars=["POINTS", "f"])
m.UpdatePipeline()
''', warnings=["the input is empty"], any_error=True)
case("MIDIField.NoArray", '''
m = MIDIField(Input=Wavelet(), Scalars=["POINTS", "nosuch"])
m.UpdatePipeline()
''', errors=["no scalar array to map"])
case("MIDIField.InvertedCustomRange", '''
m = MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"], UseCustomRange=1, CustomRange=[5, 1])
m.UpdatePipeline()
''', errors=["the custom range must satisfy min < max"])
case("MIDIField.NaNCustomRange", '''
m = MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"], UseCustomRange=1, CustomRange=[float("nan"), 1])
m.UpdatePipeline()
''', errors=["the custom range must satisfy min < max"])
case("MIDIField.KeysPast127", '''
m = MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"], TonicKey=120, Octaves=2)
m.UpdatePipeline()
''', errors=["past MIDI key 127"])
case("MIDIField.TonicKey200", '''
m = MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"], TonicKey=200)
m.UpdatePipeline()
''', errors=["TonicKey must be a MIDI key from 0 to 127"])
case("MIDIField.MalformedCustomSteps", '''
m = MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"], Scale="Custom", CustomSteps="2 x 1")
m.UpdatePipeline()
''', errors=["custom scale step 'x'"])
case("MIDIField.MissingComponent", '''
g = Gradient(Input=Wavelet(), ScalarArray=["POINTS", "RTData"])
m = MIDIField(Input=g, Scalars=["POINTS", "Gradient"], VectorMode="Component", Component=7)
m.UpdatePipeline()
''', errors=["Component 7 does not exist"])
case("MIDIField.Wavelet128", '''
w = Wavelet(WholeExtent=[0, 127, 0, 127, 0, 127])
m = MIDIField(Input=w, Scalars=["POINTS", "RTData"])
k = keys_of(m)
assert k.size == 128 ** 3 and k.min() >= 60 and k.max() <= 83
''')

# ---- Ray Sonification -----------------------------------------------------------------------
case("Ray.OverflowingRange", OVERFLOW + '''
ray = RaySonification(Input=c, Scalars=["POINTS", "f"], Point1=[-10, 0, 0], Point2=[10, 0, 0], TotalDuration=0.5)
a = audio(ray)
assert len(modes(ray)["MIDIKey"]) > 1
''')
case("Ray.DenormalRange", DENORMAL + '''
ray = RaySonification(Input=c, Scalars=["POINTS", "f"], Point1=[-10, 0, 0], Point2=[10, 0, 0], TotalDuration=0.5)
a = audio(ray)
assert len(modes(ray)["MIDIKey"]) > 1
''')
case("Ray.ExtremeCustomRange", '''
ray = RaySonification(Input=Wavelet(), Scalars=["POINTS", "RTData"], Point1=[-10, 0, 0], Point2=[10, 0, 0], TotalDuration=0.5)
ray.UseCustomRange = 1
ray.CustomRange = [-1.7e308, 1.7e308]
a = audio(ray)
''')
case("Ray.A4Is1e308", RAMP + RAY + '''
ray.A4Frequency = 1e308
ray.UpdatePipeline()
''', errors=["A4 frequency 1e+308 Hz"])
case("Ray.Misses", RAMP + '''
ray = RaySonification(Input=c, Scalars=["POINTS", "f"], Point1=[100, 100, 100], Point2=[101, 100, 100], TotalDuration=0.5)
a = audio(ray)
assert np.all(a["Mono"] == 0)
''', warnings=["misses the data"])
case("Ray.MissesFixedStep", RAMP + '''
ray = RaySonification(Input=c, Scalars=["POINTS", "f"], Point1=[100, 100, 100], Point2=[101, 100, 100], TotalDuration=0.5, MarchMethod="Fixed Step")
a = audio(ray)
assert np.all(a["Mono"] == 0)
''', warnings=["misses the data"])
# Absorption from a far ray start (issue 27): every amplitude exp(-m D) = 0, which must be
# said, as a miss is.
case("Ray.AbsorptionFromFarRayStart", RAMP + RAY + '''
ray.Point1 = [-1e6, 0.1, 0.2]
ray.AbsorptionOrigin = "Ray Start"
a = audio(ray)
assert np.all(a["Mono"] == 0)
''', warnings=["Ray Sonification: absorption over D = 999990 at m = 0.05 (AbsorptionOrigin Ray Start: D from Point1 to the first note) leaves every amplitude below 1e-30, flushed to 0 (exp(-m D) is -434290 dB); the audio is silent. Lower Absorption (m D = 10 is -87 dB), move Point1 next to the data, or set AbsorptionOrigin to Data Entry."])
# Range Over All Time Steps with a step of NaN only (issue 27): the range (of the other steps) is
# finite, so nothing said the step was empty while the ray sounded a full-length tonic; MIDI
# Field warns. The warning names the time, the range and what the ray sounds.
case("Ray.AllNaNStepOverAllTimeSteps", '''
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
files = []
for step, values in enumerate((np.arange(9.0), np.full(9, np.nan), np.arange(9.0) - 1.0)):
    source = image(np.tile(values, (3, 3, 1)))
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(source.GetClientSideObject().GetOutputDataObject(0))
    files.append(os.path.join(W, "step_%d.vti" % step))
    writer.SetFileName(files[-1])
    writer.Write()
reader = XMLImageDataReader(FileName=files)
reader.UpdatePipelineInformation()
ray = RaySonification(Input=reader, Scalars=["POINTS", "f"], Point1=[0, 1, 1], Point2=[8, 1, 1], TotalDuration=0.5, RangeOverTime=1)
ray.UpdatePipeline(1.0)
m = modes(ray)
assert list(m["MIDIKey"]) == [60], m["MIDIKey"]
''', warnings=["Ray Sonification: 'f' has no finite value at time 1 (Range Over All Time Steps maps it over the other steps' range [-1, 8]); the ray sounds the tonic held for the whole scan (OutsideRange Tonic or Clamp: NaN is the tonic); set OutsideRange to Silent to hear nothing at such steps."])
case("Ray.EqualPoints", RAMP + '''
ray = RaySonification(Input=c, Scalars=["POINTS", "f"], Point1=[1, 1, 1], Point2=[1, 1, 1])
ray.UpdatePipeline()
''', errors=["Point1 and Point2 must be distinct finite points"])
case("Ray.NaNPoint", RAMP + '''
ray = RaySonification(Input=c, Scalars=["POINTS", "f"], Point1=[float("nan"), 0, 0], Point2=[1, 0, 0])
ray.UpdatePipeline()
''', errors=["Point1 and Point2 must be distinct finite points"])
case("Ray.NoArray", RAMP + '''
ray = RaySonification(Input=c, Scalars=["POINTS", "nosuch"], Point1=[-10, 0, 0], Point2=[10, 0, 0])
ray.UpdatePipeline()
''', errors=["no scalar array to sonify"])
case("Ray.NaNAndInf", NAN_FIELD + '''
ray = RaySonification(Input=src, Scalars=["POINTS", "f"], Point1=[0, 3, 2], Point2=[7, 3, 2], TotalDuration=0.5)
a = audio(ray)
assert np.all(np.isfinite(modes(ray)["Frequency"]))
''')
case("Ray.AllNaN", '''
src = image(np.full((3, 4, 5), np.nan))
ray = RaySonification(Input=src, Scalars=["POINTS", "f"], Point1=[0, 1, 1], Point2=[4, 1, 1], TotalDuration=0.5)
a = audio(ray)
''', warnings=["has no finite value"])
case("Ray.Constant", '''
src = image(np.full((3, 4, 5), 7.0))
ray = RaySonification(Input=src, Scalars=["POINTS", "f"], Point1=[0, 1, 1], Point2=[4, 1, 1], TotalDuration=0.5)
a = audio(ray)
assert len(modes(ray)["MIDIKey"]) == 1
''', any_warning=True)
case("Ray.Empty", '''
ray = RaySonification(Input=image(np.zeros((0, 0, 0))), Scalars=["POINTS", "f"], Point1=[0, 0, 0], Point2=[1, 0, 0])
ray.UpdatePipeline()
''', errors=["the input is empty"])
case("Ray.PointsWithoutCells", '''
mp = MaskPoints(Input=Wavelet(), OnRatio=3, GenerateVertices=0, MaximumNumberofPoints=100000)
ray = RaySonification(Input=mp, Scalars=["POINTS", "RTData"], Point1=[-10, 0, 0], Point2=[10, 0, 0], TotalDuration=0.5, MarchMethod="Fixed Step")
ray.UpdatePipeline()
a = audio(ray)
''', any_error=True, any_warning=True)
case("Ray.TooManyRays", RAMP + RAY + '''
ray.NumberOfRays = 20000
ray.AudioForEachRay = 1
ray.UpdatePipeline()
''', errors=["NumberOfRays must be in 1..4096"], address_space=8000000 * 1024)
case("Ray.ZeroRays", RAMP + RAY + '''
ray.NumberOfRays = 0
ray.UpdatePipeline()
''', errors=["NumberOfRays must be in 1..4096"])
case("Ray.TooManyMatrixColumns", RAMP + RAY + '''
ray.MatrixColumns = 100000
ray.UpdatePipeline()
''', errors=["MatrixColumns must be in 1..65536"])
# 20 minutes of audio per ray (230 MB of samples each) under a 2 GiB address space (pvpython
# itself takes about 1.1 GiB): the per-ray columns cannot all be had, first in the synthesis,
# then in the audio table. Rays that miss keep the synthesis cheap (silence).
case("Ray.AudioColumnsOutOfMemory", RAMP + RAY + '''
ray.Point1 = [100, 100, 100]
ray.Point2 = [101, 100, 100]
ray.NumberOfRays = 8
ray.SweepVector = [0, 1, 0]
ray.AudioForEachRay = 1
ray.TotalDuration = 1200
ray.UpdatePipeline()
''', errors=["memory"], any_warning=True, address_space=2 * 1024 ** 3)
case("Ray.AudioTableOutOfMemory", RAMP + RAY + '''
ray.Point1 = [100, 100, 100]
ray.Point2 = [101, 100, 100]
ray.NumberOfRays = 2
ray.SweepVector = [0, 1, 0]
ray.AudioForEachRay = 1
ray.TotalDuration = 1200
ray.UpdatePipeline()
''', errors=["memory"], any_warning=True, address_space=2 * 1024 ** 3)
case("Ray.MaximumDuration", RAMP + RAY + '''
ray.TotalDuration = 1e6
ray.UpdatePipeline()
''', errors=["more than the limit"])
case("Ray.NegativeDuration", RAMP + RAY + '''
ray.TotalDuration = -1
ray.UpdatePipeline()
''', any_error=True)
case("Ray.NyquistA4", RAMP + RAY + '''
ray.A4Frequency = 1e6
a = audio(ray)
assert np.all(a["Mono"] == 0)
''', warnings=["14 of 14 modes are at or above the Nyquist frequency"])
case("Ray.NyquistSampleRate7", RAMP + RAY + '''
ray.SampleRate = 7
a = audio(ray)
assert np.all(a["Mono"] == 0)
''', warnings=["14 of 14 modes are at or above the Nyquist frequency (3.5 Hz"])
case("Ray.SomeAboveNyquist", RAMP + RAY + '''
ray.SampleRate = 1000   # Nyquist 500 Hz: C4..B4 sound, C5 (523 Hz) and up do not
a = audio(ray)
assert np.max(np.abs(a["Mono"])) > 0.01
''', warnings=["7 of 14 modes are at or above the Nyquist frequency"])
case("Ray.CompositingWithoutFunction", RAMP + RAY + '''
ray.AmplitudeMode = "Compositing"
ray.UpdatePipeline()
''', errors=["Compositing needs a ScalarOpacityFunction"])
case("Ray.NegativeStep", RAMP + RAY + '''
ray.MarchMethod = "Fixed Step"
ray.StepSize = -1
ray.UpdatePipeline()
''', errors=["StepSize must be a positive length"])
case("Ray.DecayLevelZero", RAMP + RAY + '''
ray.DecayLevel = 0
ray.UpdatePipeline()
''', errors=["decay level must be in (0, 1)"])
case("Ray.PeakLevelTwo", RAMP + RAY + '''
ray.PeakLevel = 2
ray.UpdatePipeline()
''', errors=["peak level must be in (0, 1]"])
case("Ray.CellData", '''
src = image(np.fromfunction(lambda k, j, i: i * 1.0, (4, 4, 10)), cells=True)
ray = RaySonification(Input=src, Scalars=["CELLS", "f"], Point1=[0, 2, 2], Point2=[10, 2, 2], TotalDuration=0.5, StepSize=0.05)
a = audio(ray)
assert len(modes(ray)["MIDIKey"]) >= 9
''')
case("Ray.Unstructured", RAMP + '''
u = Tetrahedralize(Input=c)
ray = RaySonification(Input=u, Scalars=["POINTS", "f"], Point1=[-10, 0.1, 0.2], Point2=[10, 0.1, 0.2], TotalDuration=0.5, StepSize=0.02, MarchMethod="Fixed Step")
a = audio(ray)
assert 13 <= len(modes(ray)["MIDIKey"]) <= 14
''')
case("Ray.StereoPan", ray_ok('ray.Spatialization = "Stereo Pan"\n') + '''
assert "Left" in a and "Right" in a
''')
case("Ray.HRTFMissingFile", RAMP + RAY + '''
ray.Spatialization = "HRTF"
ray.HRTFFile = os.path.join(W, "missing.sofa")
ray.UpdatePipeline()
''', errors=["cannot open HRTF file"])
case("Ray.HRTFGarbageFile", RAMP + RAY + '''
path = os.path.join(W, "garbage.sofa")
open(path, "wb").write(b"\\x89HDF\\r\\n\\x1a\\n" + os.urandom(4000))
ray.Spatialization = "HRTF"
ray.HRTFFile = path
ray.UpdatePipeline()
''', errors=["cannot read HRTF file"])
case("Ray.HRTFEmptyFile", RAMP + RAY + '''
path = os.path.join(W, "empty.sofa")
open(path, "wb").close()
ray.Spatialization = "HRTF"
ray.HRTFFile = path
ray.UpdatePipeline()
''', errors=["HRTF file"])
case("Ray.HRTFDirectory", RAMP + RAY + '''
ray.Spatialization = "HRTF"
ray.HRTFFile = W
ray.UpdatePipeline()
''', errors=["is not a regular file"])
case("Ray.HRTFTruncatedKEMAR", RAMP + RAY + '''
data = open("/usr/share/libmysofa/default.sofa", "rb").read()
path = os.path.join(W, "truncated.sofa")
open(path, "wb").write(data[: len(data) // 3])
ray.Spatialization = "HRTF"
ray.HRTFFile = path
ray.UpdatePipeline()
''', errors=["HRTF file"])
case("Ray.DirectionMatrix", '''
# f = i on a 21 x 5 x 5 image; rotated 90 degrees about z its i axis points along +y. The
# same scan in the image's frame must give the same modes, exact and fixed-step alike.
v = np.fromfunction(lambda k, j, i: i * 1.0, (5, 5, 21))
rotation = [0, -1, 0, 1, 0, 0, 0, 0, 1]
def rotate(p):
    return [-p[1], p[0], p[2]]
plain, rotated = image(v), image(v, direction=rotation)
for p1, p2 in (([-1, 2.3, 1.7], [21, 2.3, 1.7]), ([-1, 0.5, 0.3], [21, 3.5, 3.9])):
    a = RaySonification(Input=plain, Scalars=["POINTS", "f"], Point1=p1, Point2=p2, TotalDuration=0.5)
    b = RaySonification(Input=rotated, Scalars=["POINTS", "f"], Point1=rotate(p1), Point2=rotate(p2), TotalDuration=0.5)
    f = RaySonification(Input=rotated, Scalars=["POINTS", "f"], Point1=rotate(p1), Point2=rotate(p2), TotalDuration=0.5, MarchMethod="Fixed Step", StepSize=0.01)
    ma, mb, mf = modes(a), modes(b), modes(f)
    assert len(ma["MIDIKey"]) == 14, ma["MIDIKey"]
    assert list(mb["MIDIKey"]) == list(ma["MIDIKey"]), (mb["MIDIKey"], ma["MIDIKey"])
    assert np.max(np.abs(mb["Distance"] - ma["Distance"])) < 1e-9, mb["Distance"] - ma["Distance"]
    assert np.max(np.abs(mb["Length"] - ma["Length"])) < 1e-9
    assert list(mf["MIDIKey"]) == list(ma["MIDIKey"]) and np.max(np.abs(mf["Distance"] - ma["Distance"])) < 0.02
    assert np.max(np.abs(audio(b)["Mono"] - audio(a)["Mono"])) < 1e-5
''')
case("Ray.DirectionMatrixStretched", '''
# A non-orthogonal direction (shear): exact and fixed-step still agree.
v = np.fromfunction(lambda k, j, i: i * 1.0 + j, (5, 5, 21))
shear = [1, 0.5, 0, 0, 1, 0, 0, 0, 1]
src = image(v, direction=shear)
e = RaySonification(Input=src, Scalars=["POINTS", "f"], Point1=[1.5, 2, 2], Point2=[20.5, 2, 2], TotalDuration=0.5)
f = RaySonification(Input=src, Scalars=["POINTS", "f"], Point1=[1.5, 2, 2], Point2=[20.5, 2, 2], TotalDuration=0.5, MarchMethod="Fixed Step", StepSize=0.005)
me, mf = modes(e), modes(f)
assert len(me["MIDIKey"]) > 5 and list(me["MIDIKey"]) == list(mf["MIDIKey"]), (me["MIDIKey"], mf["MIDIKey"])
assert np.max(np.abs(me["Distance"] - mf["Distance"])) < 0.01
''')
case("Ray.Wavelet128", '''
w = Wavelet(WholeExtent=[0, 127, 0, 127, 0, 127])
ray = RaySonification(Input=w, Scalars=["POINTS", "RTData"], Point1=[0, 10, 64], Point2=[127, 117, 64], TotalDuration=2, NumberOfRays=16, SweepVector=[0, 0, 40], AudioForEachRay=1)
a = audio(ray)
assert len(a) == 17 and len(modes(ray)["MIDIKey"]) > 16
''')

# Voices of a linear field (issue 27): the curvature of f = 1000 + 0.001 x is 0 up to +-1e-13
# of rounding, which played a melody across keys 84..95; judged against the rounding bound of
# the differences it is constant, the tonic, with no message. A real small curvature (the
# cubic's 6e-9 x) still plays the octave.
VOICES = '''
def voice_keys(function):
    c = Calculator(Input=Wavelet(), ResultArrayName="f", Function=function)
    c.UpdatePipeline()
    ray = RaySonification(Input=c, Scalars=["POINTS", "f"], Point1=[-10, 0.3, 0.2], Point2=[10, 0.3, 0.2])
    ray.NumberOfVoices = 3
    ray.VoiceQuantity = [1, 2, 0]
    ray.VoiceTonic = [36, 84, 48]
    ray.VoiceOctaves = [2, 1, 1]
    ray.VoiceScale = [0, 5, 0]
    m = modes(ray)
    return list(m["MIDIKey"][m["Voice"] == 2]), list(m["MIDIKey"][m["Voice"] == 3])
'''
case("Ray.LinearFieldVoices", VOICES + '''
gradient, curvature = voice_keys("1000 + 0.001*coordsX")
assert curvature == [84], "the curvature of a linear field is the tonic, got %s" % curvature
assert gradient == [36], "its gradient is constant, got %s" % gradient
gradient, curvature = voice_keys("1000 + 0.001*coordsX + 1e-9*coordsX^3")
assert len(set(curvature)) >= 10, "a real small curvature is heard, got %s" % curvature
''')

# ---- writers ---------------------------------------------------------------------------------
case("WAV.ThroughSymlink", ray_ok() + '''
target = os.path.join(W, "target.wav")
link = os.path.join(W, "link.wav")
open(target, "wb").write(b"old")
if os.path.lexists(link):
    os.remove(link)
os.symlink("target.wav", link)
SaveData(link, proxy=OutputPort(ray, 0))
assert os.path.islink(link), "the link was replaced by a file"
data = open(target, "rb").read()
assert data[:4] == b"RIFF" and len(data) > 1000, "the target was not written"
assert not [n for n in os.listdir(W) if n.startswith(".sonicvolume-")], "temporary file left"
''')
case("WAV.LongFileName", ray_ok() + '''
path = os.path.join(W, "a" * 250 + ".wav")
SaveData(path, proxy=OutputPort(ray, 0))
assert os.path.getsize(path) > 1000
''')
case("WAV.SampleRate1e7", RAMP + RAY + '''
ray.SampleRate = 1e7
ray.TotalDuration = 0.05
ray.UpdatePipeline()
SaveData(os.path.join(W, "fast.wav"), proxy=OutputPort(ray, 0))
assert not os.path.exists(os.path.join(W, "fast.wav"))
''', errors=["outside the range this writer accepts, 1 to 9999999 Hz"], absent=["not a whole number"])
case("WAV.ToDirectory", ray_ok() + '''
os.makedirs(os.path.join(W, "adir.wav"), exist_ok=True)
SaveData(os.path.join(W, "adir.wav"), proxy=OutputPort(ray, 0))
assert os.path.isdir(os.path.join(W, "adir.wav"))
''', errors=["is a directory"])
case("WAV.MissingFolder", ray_ok() + '''
SaveData(os.path.join(W, "no", "such", "x.wav"), proxy=OutputPort(ray, 0))
''', errors=["cannot create a temporary file"])
case("WAV.KeepsOldFileOnFailure", ray_ok() + '''
path = os.path.join(W, "old.wav")
open(path, "wb").write(b"keep")
ray.SampleRate = 1e7
ray.TotalDuration = 0.05
ray.UpdatePipeline()
SaveData(path, proxy=OutputPort(ray, 0))
assert open(path, "rb").read() == b"keep"
''', errors=["1 to 9999999 Hz"])
case("MIDI.RayIndexMissing", ray_ok() + '''
path = os.path.join(W, "ray5.mid")
if os.path.exists(path):  # left by an earlier run: the assertion is about this one
    os.remove(path)
SaveData(path, proxy=OutputPort(ray, 2), Tracks="One Ray", RayIndex=5)
assert not os.path.exists(path), "a file was written for a ray that does not exist"
''', errors=["RayIndex 5 does not exist"])
case("MIDI.RayIndexNegative", ray_ok() + '''
SaveData(os.path.join(W, "neg.mid"), proxy=OutputPort(ray, 2), Tracks="One Ray", RayIndex=-1)
''', errors=["RayIndex -1 does not exist"])
case("MIDI.SecondRay", ray_ok('ray.NumberOfRays = 3\nray.SweepVector = [0, 2, 0]\n') + '''
path = os.path.join(W, "ray2.mid")
SaveData(path, proxy=OutputPort(ray, 2), Tracks="One Ray", RayIndex=2)
assert open(path, "rb").read(4) == b"MThd"
''')
case("MIDI.ThroughSymlink", ray_ok() + '''
target = os.path.join(W, "target.mid")
link = os.path.join(W, "link.mid")
open(target, "wb").write(b"old")
if os.path.lexists(link):
    os.remove(link)
os.symlink(target, link)
SaveData(link, proxy=OutputPort(ray, 2))
assert os.path.islink(link) and open(target, "rb").read(4) == b"MThd"
''')

# A 0-row audio table (issue 27): every format writes a valid empty file, FLAC included (it
# wrote 0 bytes, which libsndfile, sox and ffprobe reject); sox and ffprobe read each back.
EMPTY_AUDIO = '''
import subprocess
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkTable
table = vtkTable()
for column, name in ((vtkDoubleArray(), "Time"), (vtkFloatArray(), "Mono")):
    column.SetName(name)
    table.AddColumn(column)
rate = vtkDoubleArray()
rate.SetName("SampleRate")
rate.InsertNextValue(48000)
table.GetFieldData().AddArray(rate)
producer = TrivialProducer()
producer.GetClientSideObject().SetOutput(table)
producer.UpdatePipeline()
def read_back(path, codec):
    assert os.path.getsize(path) > 0, "%s: 0 bytes" % path
    soxi = subprocess.run(["soxi", "-r", path], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    assert soxi.returncode == 0 and soxi.stdout.strip() == b"48000", soxi.stdout
    probe = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "stream=codec_name,channels",
                            "-of", "csv=p=0", path], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    assert probe.returncode == 0 and probe.stdout.strip() == (codec + ",1").encode(), probe.stdout
    raw = subprocess.run(["sox", path, "-t", "raw", "-e", "signed-integer", "-b", "16", "-"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert raw.returncode == 0 and raw.stdout == b"", (raw.returncode, len(raw.stdout), raw.stderr)
'''
for extension, codec in (("flac", "flac"), ("wav", "pcm_s16le"), ("ogg", "vorbis")):
    case("WAV.EmptyTableAs" + extension.upper(), EMPTY_AUDIO + '''
path = os.path.join(W, "empty.%s")
if os.path.exists(path):
    os.remove(path)
SaveData(path, proxy=producer)
read_back(path, "%s")
''' % (extension, codec))

# ---- Note Pattern Query ------------------------------------------------------------------------
case("Query.OverflowingRange", OVERFLOW + '''
q = NotePatternQuery(Input=c, Scalars=["POINTS", "f"], Pattern="C4 D4")
q.UpdatePipeline()
''', any_warning=True)
case("Query.DenormalRange", DENORMAL + '''
q = NotePatternQuery(Input=c, Scalars=["POINTS", "f"], Pattern="C4 D4")
q.UpdatePipeline()
''', any_warning=True)
case("Query.ExtremeCustomRange", '''
q = NotePatternQuery(Input=Wavelet(), Scalars=["POINTS", "RTData"], Pattern="C4 D4", UseCustomRange=1, CustomRange=[-1.7e308, 1.7e308])
q.UpdatePipeline()
''', any_warning=True)
case("Query.PointsWithoutCells", '''
mp = MaskPoints(Input=Wavelet(), OnRatio=3, GenerateVertices=0, MaximumNumberofPoints=100000)
q = NotePatternQuery(Input=mp, Scalars=["POINTS", "RTData"], Pattern="C4 E4 G4")
q.UpdatePipeline()
''', errors=["has points but no cells"])
query_case("Query.HugeNumber", '"99999999999999999999"', errors=["'99999999999999999999' at token 1 (character 1) is out of range 0..127"], absent=["1000000000"])
query_case("Query.KeyOutOfRange", '"60 200"', errors=["MIDI key 200 at token 2"])
query_case("Query.UnknownNote", '"C4 H4"', errors=["unknown note 'H4' at token 2"])
query_case("Query.NoOctave", '"C4 E"', errors=["has no octave"])
query_case("Query.EmptyPattern", '" ,; "', any_error=True)
query_case("Query.BinaryPattern", '"C4 \\x01\\xff\\xfe"', errors=["at token 2"])
query_case("Query.MixedAccidentals", '"C#b4"', errors=["mixes sharps and flats"])
query_case("Query.BoundsReversed", '"C4 E4{3,1}"', errors=["'{3,1}' of 'E4{3,1}' at token 2 (character 4): the minimum 3 exceeds the maximum 1"])
query_case("Query.BoundNegative", '"C4{-1}"', errors=["the bound '-1' is negative"])
query_case("Query.BoundNotANumber", '"C4{x}"', errors=["the bound 'x' is not a number of samples"])
query_case("Query.BoundUnclosed", '"C4{3, E4"', errors=["the '{' has no closing '}'"])
case("Query.HeldBoundsReversed", '''
q = NotePatternQuery(Input=Wavelet(), Scalars=["POINTS", "RTData"], Pattern="C4 D4", HeldAtLeast=9, HeldAtMost=4)
q.UpdatePipeline()
''', errors=["Held At Least (9) and Held At Most (4)"])
case("Query.BrokenMIDIFile", '''
path = os.path.join(W, "broken.mid")
open(path, "wb").write(b"MThd\\x00\\x00\\x00\\x06\\x00\\x00\\x00\\x01\\x03\\xc0MTrk\\xff\\xff\\xff\\xff")
q = NotePatternQuery(Input=Wavelet(), Scalars=["POINTS", "RTData"], PatternSource="MIDI File", PatternFile=path)
q.UpdatePipeline()
''', errors=["broken.mid"])
case("Query.NotAMIDIFile", '''
path = os.path.join(W, "text.mid")
open(path, "w").write("C4 E4 G4\\n")
q = NotePatternQuery(Input=Wavelet(), Scalars=["POINTS", "RTData"], PatternSource="MIDI File", PatternFile=path)
q.UpdatePipeline()
''', errors=["text.mid"])
case("Query.MissingMIDIFile", '''
q = NotePatternQuery(Input=Wavelet(), Scalars=["POINTS", "RTData"], PatternSource="MIDI File", PatternFile=os.path.join(W, "none.mid"))
q.UpdatePipeline()
''', errors=["cannot open the MIDI file"])
case("Query.PatternLongerThanRays", '''
q = NotePatternQuery(Input=Wavelet(WholeExtent=[0, 3, 0, 3, 0, 3]), Scalars=["POINTS", "RTData"], Pattern=" ".join(["C4", "D4"] * 20))
q.UpdatePipeline()
''', warnings=["but no ray has more than"])
case("Query.NaNField", NAN_FIELD + '''
q = NotePatternQuery(Input=src, Scalars=["POINTS", "f"], Pattern="C4 D4", ScanDirection="X")
q.UpdatePipeline()
''', any_warning=True)
case("Query.Empty", '''
q = NotePatternQuery(Input=image(np.zeros((0, 0, 0))), Scalars=["POINTS", "f"], Pattern="C4 D4")
q.UpdatePipeline()
''', any_error=True, any_warning=True)
case("Query.Wavelet128", '''
w = Wavelet(WholeExtent=[0, 127, 0, 127, 0, 127])
m = MIDIField(Input=w, Scalars=["POINTS", "RTData"])
q = NotePatternQuery(Input=m, Scalars=["POINTS", "MIDIKey"], Pattern="C4 D4 E4", MatchMode="Transposed")
q.UpdatePipeline()
t = fetch(q, 1)
assert t.GetNumberOfRows() > 0
''')

# ---- superconductor case study ----------------------------------------------------------------
case("Vortex.HugeRandomDisplacement", '''
v = VortexLattice(RandomDisplacement=1e6)
v.UpdatePipeline()
''', warnings=["have a non-finite psi2"], any_error=True)
case("Vortex.TooManyLayers", '''
v = VortexLattice(NumberOfLayers=5000, Dimensions=[4, 4], FitToUnitCells=0)
v.UpdatePipeline()
''', errors=["NumberOfLayers must be in 1..4096"])
case("Vortex.NegativeRelaxation", '''
v = VortexLattice(RelaxationSteps=-5)
v.UpdatePipeline()
''', errors=["RelaxationSteps must not be negative"])
case("Vortex.TooLarge", '''
v = VortexLattice(FitToUnitCells=0, Dimensions=[100000, 100000])
v.UpdatePipeline()
''', errors=["larger than the limit of 64 Mi points"])
case("Vortex.NaNField", '''
v = VortexLattice(MagneticField=float("nan"))
v.UpdatePipeline()
''', any_error=True, any_warning=True)
case("Vortex.RealSized", '''
v = VortexLattice(UnitCells=[16, 16], PointsPerCell=[16, 16], RelaxationSteps=20)
v.UpdatePipeline()
d = VortexDetection(Input=v)
d.UpdatePipeline()
assert fetch(d, 0).GetNumberOfPoints() == 256, fetch(d, 0).GetNumberOfPoints()
p = SymmetryProbe(Input=v, Pairs=OutputPort(d, 2), RayMode="From Pairs", PairIndex=0, TotalDuration=1, Scalars=["POINTS", "psi2"])
a = audio(p)
assert len(a) == 2
''', any_warning=True)
case("Vortex.DetectionOnConstant", '''
src = image(np.full((1, 8, 8), 1.0), name="psi2")
d = VortexDetection(Input=src)
d.UpdatePipeline()
''', any_error=True, any_warning=True)
case("SymmetryProbe.RayMisses", '''
v = VortexLattice()
v.UpdatePipeline()
p = SymmetryProbe(Input=v, Scalars=["POINTS", "psi2"], Point1=[1000, 1000, 0], Point2=[1001, 1000, 0])
p.UpdatePipeline()
''', errors=["misses the data"], any_warning=True)
case("SymmetryProbe.HugeResolution", '''
v = VortexLattice()
v.UpdatePipeline()
p = SymmetryProbe(Input=v, Scalars=["POINTS", "psi2"], Point1=[1, 5, 0], Point2=[18, 5, 0], RayMode="Mirror")
p.Resolution = 2000000000
p.UpdatePipeline()
''', errors=["Resolution must be in 1..1000000"])
case("SymmetryProbe.RotatedImage", '''
v = np.fromfunction(lambda k, j, i: np.cos(0.3 * i) + 0.2 * j, (1, 20, 40))
src = image(v, direction=[0, -1, 0, 1, 0, 0, 0, 0, 1])
p = SymmetryProbe(Input=src, Scalars=["POINTS", "f"], Point1=[-5, 1, 0], Point2=[-5, 38, 0], RayMode="Mirror")
p.UpdatePipeline()
a = audio(p)
''', any_warning=True)

case("SymmetryProbe.AboveNyquist", '''
v = VortexLattice()
v.UpdatePipeline()
p = SymmetryProbe(Input=v, Scalars=["POINTS", "psi2"], Point1=[1, 5, 0], Point2=[18, 5, 0], RayMode="Mirror", SampleRate=7)
p.UpdatePipeline()
a = audio(p)
''', warnings=["modes are at or above the Nyquist frequency (3.5 Hz"])

# ---- values past the XML's domains (issue 27): errors naming the property, never clamps -------
TIMBRES = "Timbre must be in 0..3 (0 Sine, 1 Harmonic (organ), 2 Bar (glockenspiel), 3 Bell), got "
case("Ray.Timbre99", RAMP + RAY + '''
ray.Timbre = 99
ray.UpdatePipeline()
assert fetch(ray, 0).GetNumberOfRows() == 0, "no audio for a refused Timbre"
''', errors=["Ray Sonification: " + TIMBRES + "99."])
case("Chords.Timbre50", RAMP + RAY + '''
ray.NumberOfRays = 4
ray.SweepVector = [0, 2, 0]
ray.UpdatePipeline()
chords = SoundMatrixChords(Input=OutputPort(ray, 3))
chords.Timbre = 50
chords.UpdatePipeline()
''', errors=["Sound Matrix Chords: " + TIMBRES + "50."])
case("Temporal.Timbre17", '''
ts = TemporalSonification(Input=Wavelet(), Scalars=["POINTS", "RTData"], Point1=[-10, 0, 0], Point2=[10, 0, 0])
ts.Timbre = 17
ts.UpdatePipeline()
''', errors=["Temporal Sonification: " + TIMBRES + "17."])
case("Temporal.AlarmThresholdNaN", '''
ts = TemporalSonification(Input=Wavelet(), Scalars=["POINTS", "RTData"], Point1=[-10, 0, 0], Point2=[10, 0, 0])
ts.AlarmChangedModes = 0
ts.AlarmThresholdCents = float("nan")
ts.UpdatePipeline()
''', errors=["Temporal Sonification: AlarmThresholdCents must be a finite number of cents (negative turns the rule off), got nan."])
case("Temporal.AlarmChangedModesMinus5", '''
ts = TemporalSonification(Input=Wavelet(), Scalars=["POINTS", "RTData"], Point1=[-10, 0, 0], Point2=[10, 0, 0])
ts.AlarmChangedModes = -5
ts.UpdatePipeline()
''', errors=["Temporal Sonification: AlarmChangedModes must be 0 (off) or a positive number of modes, got -5."])
for voices in (0, 5):
    case("Ray.NumberOfVoices%d" % voices, RAMP + RAY + '''
ray.NumberOfVoices = %d
ray.UpdatePipeline()
''' % voices, errors=["Ray Sonification: NumberOfVoices must be in 1..4 (the field and up to three more voices), got %d." % voices])
for program, name in ((200, "200"), (-5, "Minus5")):
    case("MIDI.Program" + name, ray_ok() + '''
path = os.path.join(W, "program.mid")
if os.path.exists(path):
    os.remove(path)
SaveData(path, proxy=OutputPort(ray, 2), Program=%d)
assert not os.path.exists(path), "a file was written with a refused Program"
''' % program, errors=["MIDI writer: Program must be in -1..127 (-1: the input's GMProgram; 0-127: a General MIDI program, 0-based), got %d. Nothing written." % program])

# sonicvolume.apply_piano_legend (issue 27) on a reader of a saved MIDI Field output: the notes
# from its MIDI_Keys field data (it said "MIDI Field settings are invalid"); on a source with
# no notes at all, a message saying what it needs.
case("Legend.OnAReader", '''
import sonicvolume
midi = MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"], Scale="Major", Octaves=2, TonicKey=60)
path = os.path.join(W, "midi.vti")
SaveData(path, proxy=midi)
reader = XMLImageDataReader(FileName=[path])
reader.UpdatePipeline()
lut = sonicvolume.apply_piano_legend(reader)
assert list(lut.Annotations)[:4] == ["60", "C4", "62", "D4"], list(lut.Annotations)[:4]
''')
case("Legend.WithoutNotes", '''
import sonicvolume
try:
    sonicvolume.apply_piano_legend(Wavelet())
    raise AssertionError("no error for a source without notes")
except ValueError as error:
    print("apply_piano_legend said:", error)
    assert str(error) == ("Wavelet has no notes for a legend: apply_piano_legend needs a SonicVolume "
                          "filter upstream (MIDI Field, Ray Sonification, ...) or the mapping's field "
                          "data MIDI_Keys in the output (MIDI Field writes it; a saved .vti keeps "
                          "it). Map the data with MIDI Field first."), str(error)
''')

# Sound Matrix Chords on what it cannot use (issue 27): the Filters menu no longer offers it on
# a plain Wavelet (its Input domain asks for a 2-D image with MIDIKey, checked as the menu asks
# it); scripted onto one anyway, a clear error.
case("Chords.NotOfferedOnAWavelet", '''
w = Wavelet()
w.UpdatePipeline()
ray = RaySonification(Input=w, Scalars=["POINTS", "RTData"], Point1=[-10, -10, 0], Point2=[10, -10, 0], NumberOfRays=4, SweepVector=[0, 20, 0])
ray.UpdatePipeline()
prop = servermanager.ProxyManager().SMProxyManager.GetPrototypeProxy("filters", "SoundMatrixChords").GetProperty("Input")
def offered(source, port):
    prop.RemoveAllUncheckedProxies()
    prop.AddUncheckedInputConnection(source.SMProxy, port)
    accepted = bool(prop.IsInDomains())
    prop.RemoveAllUncheckedProxies()
    return accepted
assert not offered(w, 0), "offered on a Wavelet"
assert offered(ray, 3), "not offered on the sound matrix"
''')
case("Chords.ScriptedOntoAWavelet", '''
chords = SoundMatrixChords(Input=Wavelet())
chords.UpdatePipeline()
''', errors=["Sound Matrix Chords: the input has no point array MIDIKey (one component). Connect the Sound Matrix output (port 3) of Ray Sonification."])
case("Chords.ScriptedOntoAVolume", '''
chords = SoundMatrixChords(Input=MIDIField(Input=Wavelet(), Scalars=["POINTS", "RTData"]))
chords.UpdatePipeline()
''', errors=["Sound Matrix Chords: the input is 21 x 21 x 21 points; a sound matrix is a 2-D image, columns along x and one row per ray along y."])

# ---- playback ----------------------------------------------------------------------------------
case("Playback.NoAudioDevice", ray_ok() + '''
import io
import sonicvolume
captured, saved = io.StringIO(), sys.stderr
sys.stderr = captured
try:
    player = sonicvolume.play(ray)
finally:
    sys.stderr = saved
print("play() said:", captured.getvalue())
assert player is None and captured.getvalue().strip()
''', env={"ALSOFT_CONF": "/dev/null", "ALSOFT_DRIVERS": "sonicvolume-no-such-backend"}, any_error=True, any_warning=True)

if __name__ == "__main__":
    print(";".join(CASES))
