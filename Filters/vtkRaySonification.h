/**
 * @class   vtkRaySonification
 * @brief   Marches scan rays through a field and renders the paper's modal model to sound.
 *
 * Paper section 3.4.2 and Fig. 4. The scalar field is mapped to notes along the ray (the same
 * vtkMIDIMapping as MIDI Field; only the values the ray needs are mapped), the ray is cut into
 * modal areas (runs of constant key) and each area becomes a decaying sine mode:
 *
 *   I(t) = sum_i A_i sin(w_i (t - t_i)) env_i(t)
 *
 * Modal areas (MarchMethod EXACT, the default): the crossings of the degree thresholds by
 * each cell's own interpolation, on every input (SonicFieldMarch.h): image point data (the
 * trilinear interpolant, a cubic along the ray), rectilinear grids, and any other dataset
 * through a cached cell locator (tetrahedra and triangles in closed form, parallelepipeds and
 * prisms as a cubic, other hexahedra, wedges, pyramids and quads iso-parametrically with a
 * certified root finder); cell data is constant per cell, so its boundaries are the faces the
 * ray crosses; composite inputs (multiblock, partitioned, AMR) leaf by leaf, the finest AMR
 * level where levels overlap. Cells the core cannot solve (higher-order) are sampled every
 * quarter of their size, with a warning naming their type. FIXED_STEP samples every StepSize
 * through the same cells (boundaries within StepSize/2); StepSize 0 (the default) is a
 * quarter of the mean size of the cells along the ray.
 *
 * Rays: Point1 -> Point2 (ParaView's line widget), clipped to the data bounds; time 0 of the
 * audio is where the ray enters the data. With NumberOfRays > 1, ray j is offset by
 * j/(N-1) * SweepVector (the paper's "sound matrix", Fig. 6b/6d).
 *
 * Outputs:
 *  0  audio, vtkTable: Time (double, s) and float channel columns (Mono = ray 0; Ray<j> per
 *     ray with AudioForEachRay); field data SampleRate. With Spatialization STEREO_PAN or
 *     HRTF, Left and Right (ray 0 spatialised) replace Mono, so a WAV export is stereo; field
 *     data Spatialization, ScanEntry, ScanExit (world points) and ScanDuration (s): the sound
 *     source moves linearly from ScanEntry at t = 0 to ScanExit at ScanDuration (a cursor).
 *  1  the rays as polydata, one line per modal area, cell data MIDIKey, ScaleDegree,
 *     Frequency, Onset, Duration, Amplitude, RayIndex; field data MIDI_* (the mapping).
 *  2  the modes, vtkTable: RayIndex, Distance, Length, Onset, Duration, ScaleDegree, MIDIKey,
 *     Frequency, Amplitude, Note, Voice (1 = the field; 2-4 see NumberOfVoices; output 1 has
 *     Voice as cell data too, and both record voices 2-4 as Voice<n>_* field data),
 *     GMProgram (the Timbre's General MIDI program).
 *  3  the sound matrix, vtkImageData MatrixColumns x NumberOfRays, point data MIDIKey (-1
 *     outside the data): column c is the key at distance (c + 1/2)/C * |Point2 - Point1|.
 *
 * Skipping work: with a custom value range and one piece, only the sub-extent of image data
 * that the rays cross is requested upstream (with the data's own range the whole extent is
 * needed to know that range). Changing only audio settings (time, amplitude, envelope,
 * sample rate, timbre, normalisation) re-synthesises from the cached modal areas without re-marching.
 *
 * Spatialisation (paper section 3.3): the source sits at the scan position on ray 0 as time
 * advances; the listener is ListenerPosition/Forward/Up (ListenerMode EXPLICIT, e.g. the
 * camera, see sonicvolume.listen_from_camera) or, by default (AUTOMATIC), where ParaView's
 * default camera would be: on the +z side of the data centre at the distance that fits the
 * bounding sphere in a 30 degree view (radius / sin 15 deg), looking down -z with +y up, so
 * what is left on screen sounds left. STEREO_PAN pans at constant power; HRTF convolves with
 * HRTFFile (a SOFA file, default the MIT KEMAR file libmysofa ships, opened once per file and
 * rate for the whole process). Both apply the distance gain ReferenceDistance / r (0: the
 * distance from the listener to the middle of the scan, so that point has gain 1), then the
 * stereo pair is normalised together like the mono signal. These are audio settings: they
 * do not re-march. HRTF work is skipped in MONO.
 *
 * Distributed (pvbatch under MPI): each rank marches its piece; the modal areas are gathered
 * on rank 0 through the global vtkMultiProcessController, merged, and synthesised there.
 */
#ifndef vtkRaySonification_h
#define vtkRaySonification_h

#include "SonicVolumeFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <memory> // for std::unique_ptr

class vtkDataSet;
class vtkMIDIMapping;
namespace sonicvolume
{
namespace adapter
{
class MappingHolder;
}
}
class vtkPiecewiseFunction;

class SONICVOLUMEFILTERS_EXPORT vtkRaySonification : public vtkAlgorithm
{
public:
  static vtkRaySonification* New();
  vtkTypeMacro(vtkRaySonification, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MarchMethods
  {
    EXACT = 0,
    FIXED_STEP = 1
  };
  enum TimeModes
  {
    SCAN_SPEED = 0,
    TOTAL_DURATION = 1
  };
  enum AmplitudeModes
  {
    ABSORPTION = 0,
    COMPOSITING = 1
  };
  enum Envelopes
  {
    EXPONENTIAL_IN_TIME = 0, // exp(-dur_i (t - t_i)), seconds (formerly named Paper)
    NON_OVERLAPPING = 1,
    PAPER = 2 // the paper's exp(dur_i (D_i - d)), dur_i and d along the ray in world units
  };
  enum AbsorptionOrigins
  {
    DATA_ENTRY = 0, // D_i from where the ray enters the data
    RAY_START = 1   // D_i from Point1, as the paper
  };
  enum Normalizations
  {
    PEAK = 0,
    LIMIT = 1
  };
  enum Spatializations
  {
    MONO = 0,
    STEREO_PAN = 1,
    HRTF = 2
  };
  enum ListenerModes
  {
    AUTOMATIC = 0,
    EXPLICIT = 1
  };

  ///@{
  /// The mapping settings, shared with MIDI Field. Never null.
  void SetMapping(vtkMIDIMapping* mapping);
  vtkMIDIMapping* GetMapping();
  ///@}

  /// Sets the input dataset directly (without a pipeline connection).
  void SetInputData(vtkDataObject* input) { this->SetInputDataInternal(0, input); }

  /// "key;name;..." of the current mapping's notes, for the legend (forwards to the mapping).
  const char* GetLegendAnnotations();

  // ---- the march (changing these re-marches the rays) ----
  ///@{
  /// The scan ray, in world coordinates.
  void SetPoint1(double x, double y, double z);
  void SetPoint1(const double p[3]) { this->SetPoint1(p[0], p[1], p[2]); }
  vtkGetVector3Macro(Point1, double);
  void SetPoint2(double x, double y, double z);
  void SetPoint2(const double p[3]) { this->SetPoint2(p[0], p[1], p[2]); }
  vtkGetVector3Macro(Point2, double);
  ///@}

  ///@{
  /// EXACT (default; every input) or FIXED_STEP with StepSize in world units (0, the default:
  /// a quarter of the cells' mean size along the ray; negative is an error).
  void SetMarchMethod(int method);
  vtkGetMacro(MarchMethod, int);
  void SetStepSize(double step);
  vtkGetMacro(StepSize, double);
  ///@}

  ///@{
  /// Parallel rays: NumberOfRays (default 1) spread over SweepVector; MatrixColumns time steps
  /// of the sound matrix (default 256).
  void SetNumberOfRays(int n);
  vtkGetMacro(NumberOfRays, int);
  void SetSweepVector(double x, double y, double z);
  vtkGetVector3Macro(SweepVector, double);
  void SetMatrixColumns(int n);
  vtkGetMacro(MatrixColumns, int);
  ///@}

  // ---- the audio (changing these re-synthesises only) ----
  ///@{
  /// SCAN_SPEED: seconds = distance / ScanSpeed (world units per second); TOTAL_DURATION
  /// (default): the part of the ray inside the data lasts TotalDuration seconds.
  vtkSetClampMacro(TimeMode, int, SCAN_SPEED, TOTAL_DURATION);
  vtkGetMacro(TimeMode, int);
  vtkSetMacro(ScanSpeed, double);
  vtkGetMacro(ScanSpeed, double);
  vtkSetMacro(TotalDuration, double);
  vtkGetMacro(TotalDuration, double);
  ///@}

  ///@{
  /// Output sample rate in Hz (44100 or 48000; default 48000).
  vtkSetMacro(SampleRate, double);
  vtkGetMacro(SampleRate, double);
  ///@}

  ///@{
  /// The instrument every mode sounds as (Filters/Core/Timbre.h): SINE (default, the paper's
  /// decaying sine), HARMONIC (organ-like), BAR (struck free-free bar), BELL (church bell).
  /// Field data Timbre and GMProgram on output 0 and a GMProgram column on output 2 (the
  /// modes; what the MIDI writer writes) record it.
  enum Timbres
  {
    SINE = 0,
    HARMONIC = 1,
    BAR = 2,
    BELL = 3
  };
  vtkSetMacro(Timbre, int); // checked by RequestData: other values are an error
  vtkGetMacro(Timbre, int);
  ///@}

  ///@{
  /// ABSORPTION (default): A_i = InitialAmplitude * exp(-Absorption * D_i), D_i from the entry
  /// (AbsorptionOrigin DATA_ENTRY, default) or from Point1 (RAY_START, the paper's). Default
  /// Absorption 0.05 per world unit: audible on the demo field (its 24-unit ray ends 10 dB down).
  /// COMPOSITING: front-to-back compositing of ScalarOpacityFunction (the kind of function
  /// ParaView's volume rendering uses; share it to make sound and image agree) per
  /// OpacityUnitDistance.
  vtkSetClampMacro(AmplitudeMode, int, ABSORPTION, COMPOSITING);
  vtkGetMacro(AmplitudeMode, int);
  vtkSetMacro(InitialAmplitude, double);
  vtkGetMacro(InitialAmplitude, double);
  vtkSetMacro(Absorption, double);
  vtkGetMacro(Absorption, double);
  vtkSetClampMacro(AbsorptionOrigin, int, DATA_ENTRY, RAY_START);
  vtkGetMacro(AbsorptionOrigin, int);
  void SetScalarOpacityFunction(vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetScalarOpacityFunction();
  vtkSetMacro(OpacityUnitDistance, double);
  vtkGetMacro(OpacityUnitDistance, double);
  ///@}

  ///@{
  /// Envelope: NON_OVERLAPPING (default): each mode has decayed to DecayLevel by the next onset;
  /// PAPER: the paper's exp(dur_i (D_i - d)) along the ray in world units; EXPONENTIAL_IN_TIME:
  /// exp(-dur_i (t - t_i)) in seconds. Attack and Release ramps in seconds.
  vtkSetClampMacro(Envelope, int, EXPONENTIAL_IN_TIME, PAPER);
  vtkGetMacro(Envelope, int);
  vtkSetMacro(DecayLevel, double);
  vtkGetMacro(DecayLevel, double);
  vtkSetMacro(Attack, double);
  vtkGetMacro(Attack, double);
  vtkSetMacro(Release, double);
  vtkGetMacro(Release, double);
  ///@}

  ///@{
  /// LIMIT (default): scale down only if the peak would exceed PeakLevel; PEAK: scale so the
  /// peak is PeakLevel. Default PeakLevel 0.891 (-1 dBFS).
  vtkSetClampMacro(Normalization, int, PEAK, LIMIT);
  vtkGetMacro(Normalization, int);
  vtkSetMacro(PeakLevel, double);
  vtkGetMacro(PeakLevel, double);
  ///@}

  ///@{
  /// Memory bound of the audio, in seconds (default 1200): a longer scan is a clear error.
  vtkSetMacro(MaximumDuration, double);
  vtkGetMacro(MaximumDuration, double);
  ///@}

  ///@{
  /// One audio column per ray (Ray0, Ray1, ...) besides Mono (default off).
  vtkSetMacro(AudioForEachRay, bool);
  vtkGetMacro(AudioForEachRay, bool);
  vtkBooleanMacro(AudioForEachRay, bool);
  ///@}

  ///@{
  /// Playback state of this ray in the Sonification dock: Muted rays are left out of the mix,
  /// and when any ray is Solo only the Solo rays are heard. They change nothing the filter
  /// computes (so they do not mark it modified); they live here so that state files and
  /// Python trace keep them.
  void SetMuted(bool muted) { this->Muted = muted; }
  bool GetMuted() const { return this->Muted; }
  void SetSolo(bool solo) { this->Solo = solo; }
  bool GetSolo() const { return this->Solo; }
  ///@}

  // ---- spatialisation (audio settings: they re-render, never re-march) ----
  ///@{
  /// MONO (default: the Mono column), STEREO_PAN or HRTF (Left and Right columns).
  vtkSetClampMacro(Spatialization, int, MONO, HRTF);
  vtkGetMacro(Spatialization, int);
  ///@}

  ///@{
  /// The SOFA file for HRTF (default /usr/share/libmysofa/default.sofa, MIT KEMAR). A missing
  /// or invalid file is an error naming it.
  vtkSetStringMacro(HRTFFile);
  vtkGetStringMacro(HRTFFile);
  ///@}

  ///@{
  /// AUTOMATIC (default): ParaView's default camera for the data bounds (see the class
  /// notes). EXPLICIT: ListenerPosition, ListenerForward and ListenerUp (world coordinates;
  /// defaults (0, 0, 10), (0, 0, -1), (0, 1, 0)).
  vtkSetClampMacro(ListenerMode, int, AUTOMATIC, EXPLICIT);
  vtkGetMacro(ListenerMode, int);
  vtkSetVector3Macro(ListenerPosition, double);
  vtkGetVector3Macro(ListenerPosition, double);
  vtkSetVector3Macro(ListenerForward, double);
  vtkGetVector3Macro(ListenerForward, double);
  vtkSetVector3Macro(ListenerUp, double);
  vtkGetVector3Macro(ListenerUp, double);
  ///@}

  ///@{
  /// Distance (world units) at which the distance gain ReferenceDistance / r is 1; 0 (the
  /// default): the listener's distance to the middle of the scan.
  vtkSetMacro(ReferenceDistance, double);
  vtkGetMacro(ReferenceDistance, double);
  ///@}

  ///@{
  /// Voices (issue 16): up to four voices along the same rays, mixed into one audio. Voice 1 is
  /// the field with the Mapping subproxy; voices 2-4 (index 0-2 of the Voice* vectors) each say
  /// a VoiceQuantity (FIELD, GRADIENT_MAGNITUDE, CURVATURE = the second derivative along the
  /// ray, POINT_ARRAY = the array Voice<n>Array, component VoiceComponent, -1 magnitude) with
  /// its own VoiceScale (a built-in Scale value), VoiceTonic (MIDI key), VoiceOctaves and
  /// range: VoiceCustomRange (min, max per voice) when VoiceUseCustomRange, else the finite
  /// range of its values along the rays. A4, OutsideRange, continuous pitch and top note
  /// follow the Mapping. VoiceGain multiplies each voice's amplitudes (voices 1-4). Derived
  /// quantities come from the trilinear interpolant's node closed forms (RayVoices.h) on
  /// image point data, computed only in the crossed cells; on other inputs the field and
  /// arrays are voiced by the field's march (exact, or the fixed step) and derived ones warn
  /// (use ParaView's Gradient filter upstream). One voice
  /// (the default) gives the audio of the field alone; NumberOfVoices > 1 under MPI is an error
  /// message, and the audio is the field voice alone. NumberOfVoices outside 1..4 is an error.
  enum VoiceQuantities
  {
    FIELD = 0,
    GRADIENT_MAGNITUDE = 1,
    CURVATURE = 2,
    POINT_ARRAY = 3
  };
  vtkSetMacro(NumberOfVoices, int); // 1..4, checked by RequestData
  vtkGetMacro(NumberOfVoices, int);
  vtkSetVector4Macro(VoiceGain, double);
  vtkGetVector4Macro(VoiceGain, double);
  vtkSetVector3Macro(VoiceQuantity, int);
  vtkGetVector3Macro(VoiceQuantity, int);
  vtkSetStringMacro(Voice2Array);
  vtkGetStringMacro(Voice2Array);
  vtkSetStringMacro(Voice3Array);
  vtkGetStringMacro(Voice3Array);
  vtkSetStringMacro(Voice4Array);
  vtkGetStringMacro(Voice4Array);
  vtkSetVector3Macro(VoiceComponent, int);
  vtkGetVector3Macro(VoiceComponent, int);
  vtkSetVector3Macro(VoiceScale, int);
  vtkGetVector3Macro(VoiceScale, int);
  vtkSetVector3Macro(VoiceTonic, int);
  vtkGetVector3Macro(VoiceTonic, int);
  vtkSetVector3Macro(VoiceOctaves, int);
  vtkGetVector3Macro(VoiceOctaves, int);
  vtkSetVector3Macro(VoiceUseCustomRange, int);
  vtkGetVector3Macro(VoiceUseCustomRange, int);
  vtkSetVector6Macro(VoiceCustomRange, double);
  vtkGetVector6Macro(VoiceCustomRange, double);
  ///@}

  /// How many times the rays were marched (a test hook: audio-only changes must not march).
  vtkGetMacro(NumberOfMarches, int);
  /// How many times a cell locator was built for the input (a test hook: moving the ray over
  /// unchanged data builds none).
  int GetNumberOfLocatorBuilds();

  vtkMTimeType GetMTime() override;

  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

protected:
  vtkRaySonification();
  ~vtkRaySonification() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

private:
  vtkRaySonification(const vtkRaySonification&) = delete;
  void operator=(const vtkRaySonification&) = delete;

  void MarchModified();
  bool March(vtkDataObject* input, vtkInformationVector** inputVector);
  bool DataBounds(vtkDataObject* input, vtkInformationVector** inputVector, double bounds[6]);

  // The mapping, held as in every mapped filter (SonicMappingHolder.h).
  std::unique_ptr<sonicvolume::adapter::MappingHolder> Mapping;
  double Point1[3] = { 0.0, 0.0, 0.0 };
  double Point2[3] = { 1.0, 0.0, 0.0 };
  int MarchMethod = EXACT;
  double StepSize = 0.0;
  int NumberOfRays = 1;
  double SweepVector[3] = { 0.0, 1.0, 0.0 };
  int MatrixColumns = 256;

  int TimeMode = TOTAL_DURATION;
  double ScanSpeed = 1.0;
  double TotalDuration = 5.0;
  double SampleRate = 48000.0;
  int Timbre = SINE;
  int AmplitudeMode = ABSORPTION;
  double InitialAmplitude = 1.0;
  double Absorption = 0.05;
  int AbsorptionOrigin = DATA_ENTRY;
  vtkSmartPointer<vtkPiecewiseFunction> ScalarOpacityFunction;
  double OpacityUnitDistance = 1.0;
  int Envelope = NON_OVERLAPPING;
  double DecayLevel = 1e-3;
  double Attack = 0.005;
  double Release = 0.005;
  int Normalization = LIMIT;
  double PeakLevel = 0.891;
  double MaximumDuration = 1200.0;
  bool AudioForEachRay = false;
  bool Muted = false;
  bool Solo = false;
  int Spatialization = MONO;
  char* HRTFFile = nullptr;
  int ListenerMode = AUTOMATIC;
  double ListenerPosition[3] = { 0.0, 0.0, 10.0 };
  double ListenerForward[3] = { 0.0, 0.0, -1.0 };
  double ListenerUp[3] = { 0.0, 1.0, 0.0 };
  double ReferenceDistance = 0.0;

  // Voices 2-4 (see NumberOfVoices): a bass gradient, a high curvature, the field again.
  int NumberOfVoices = 1;
  double VoiceGain[4] = { 1.0, 0.5, 0.5, 0.5 };
  int VoiceQuantity[3] = { GRADIENT_MAGNITUDE, CURVATURE, FIELD };
  char* Voice2Array = nullptr;
  char* Voice3Array = nullptr;
  char* Voice4Array = nullptr;
  int VoiceComponent[3] = { 0, 0, 0 };
  int VoiceScale[3] = { 0, 0, 0 };
  int VoiceTonic[3] = { 36, 84, 48 };
  int VoiceOctaves[3] = { 2, 1, 1 };
  int VoiceUseCustomRange[3] = { 0, 0, 0 };
  double VoiceCustomRange[6] = { 0.0, 1.0, 0.0, 1.0, 0.0, 1.0 };

  int NumberOfMarches = 0;
  vtkTimeStamp MarchParametersTime;
  vtkTimeStamp LastMarchTime;
  vtkMTimeType LastInputMTime = 0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
