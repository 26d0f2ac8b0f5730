#include "vtkSoundMatrixChords.h"

#include "ModalSynth.h"
#include "ScaleMapping.h"
#include "SonicFieldAccess.h"
#include "SonicScanParallel.h"
#include "SonicTimbreFields.h"
#include "SoundMatrixChords.h"
#include "Timbre.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSoundMatrixChords);

vtkSoundMatrixChords::vtkSoundMatrixChords()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(3);
}

int vtkSoundMatrixChords::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkSoundMatrixChords::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
  return 1;
}

vtkTypeBool vtkSoundMatrixChords::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputs, outputs);
  }
  return this->Superclass::ProcessRequest(request, inputs, outputs);
}

namespace
{
using sonicvolume::ChordFrame;
using sonicvolume::KeyMatrix;
using sonicvolume::Mode;

// The key matrix of the image: columns along x, one row per ray along y. False with a message.
bool ReadMatrix(vtkImageData* image, KeyMatrix& matrix, std::string& error)
{
  auto* keys = image ? vtkDataArray::SafeDownCast(image->GetPointData()->GetAbstractArray("MIDIKey")) : nullptr;
  if (!keys || keys->GetNumberOfComponents() != 1)
  {
    error = "the input has no point array MIDIKey (one component). Connect the Sound Matrix "
            "output (port 3) of Ray Sonification";
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[2] != 1 || dims[0] < 1 || dims[1] < 1)
  {
    std::ostringstream s;
    s << "the input is " << dims[0] << " x " << dims[1] << " x " << dims[2]
      << " points; a sound matrix is a 2-D image, columns along x and one row per ray along y";
    error = s.str();
    return false;
  }
  matrix.columns = dims[0];
  matrix.rays = dims[1];
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1];
  if (keys->GetNumberOfTuples() != count)
  {
    error = "the MIDIKey array does not have one value per point of the image";
    return false;
  }
  matrix.keys.resize(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double k = keys->GetTuple1(i);
    matrix.keys[static_cast<std::size_t>(i)] = std::isfinite(k) ? static_cast<int>(std::lround(k)) : 1000;
  }
  return true;
}

// MIDI_A4Frequency and MIDI_Keys of the mapping the matrix records (440 and none without them).
double RecordedA4(vtkFieldData* fd, bool& found)
{
  auto* a = vtkDataArray::SafeDownCast(fd ? fd->GetAbstractArray("MIDI_A4Frequency") : nullptr);
  found = a && a->GetNumberOfTuples() > 0 && a->GetTuple1(0) > 0.0;
  return found ? a->GetTuple1(0) : 440.0;
}

std::vector<int> RecordedDegreeKeys(vtkFieldData* fd)
{
  std::vector<int> keys;
  if (auto* a = vtkDataArray::SafeDownCast(fd ? fd->GetAbstractArray("MIDI_Keys") : nullptr))
  {
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      keys.push_back(static_cast<int>(a->GetTuple1(i)));
    }
  }
  return keys;
}

// The input's MIDI_* arrays, so the outputs say which mapping made them (Spectrogram's note
// lines read MIDI_Keys and MIDI_A4Frequency from the audio).
void PassMapping(vtkFieldData* from, vtkFieldData* to)
{
  for (int i = 0; from && i < from->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = from->GetAbstractArray(i);
    if (a && a->GetName() && std::string(a->GetName()).rfind("MIDI_", 0) == 0)
    {
      to->AddArray(a);
    }
  }
}

template <typename ArrayT>
vtkSmartPointer<ArrayT> Column(vtkTable* table, const char* name)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  table->AddColumn(a);
  return a;
}

// Output 1: one row per frame.
void WriteChordTable(vtkTable* table, const std::vector<ChordFrame>& frames, double columnSeconds)
{
  auto column = Column<vtkIntArray>(table, "Column");
  auto onset = Column<vtkDoubleArray>(table, "Onset");
  auto duration = Column<vtkDoubleArray>(table, "Duration");
  auto count = Column<vtkIntArray>(table, "NumberOfNotes");
  auto keys = Column<vtkStringArray>(table, "Keys");
  auto notes = Column<vtkStringArray>(table, "Notes");
  auto rays = Column<vtkStringArray>(table, "Rays");
  for (const ChordFrame& f : frames)
  {
    std::string k, n, r;
    for (const sonicvolume::ChordVoice& v : f.voices)
    {
      const char* sep = k.empty() ? "" : " ";
      k += sep + std::to_string(v.key);
      n += sep + sonicvolume::KeyName(v.key);
      r += sep + std::to_string(v.ray);
    }
    column->InsertNextValue(f.column);
    onset->InsertNextValue(f.column * columnSeconds);
    duration->InsertNextValue(columnSeconds);
    count->InsertNextValue(static_cast<int>(f.voices.size()));
    keys->InsertNextValue(k);
    notes->InsertNextValue(n);
    rays->InsertNextValue(r);
  }
}

// Output 2: Ray Sonification's mode-table layout.
void WriteModeTable(vtkTable* table, const std::vector<sonicvolume::ChordNote>& notes,
  const std::vector<Mode>& modes)
{
  auto ray = Column<vtkIntArray>(table, "RayIndex");
  auto distance = Column<vtkDoubleArray>(table, "Distance");
  auto length = Column<vtkDoubleArray>(table, "Length");
  auto onset = Column<vtkDoubleArray>(table, "Onset");
  auto duration = Column<vtkDoubleArray>(table, "Duration");
  auto degree = Column<vtkIntArray>(table, "ScaleDegree");
  auto key = Column<vtkIntArray>(table, "MIDIKey");
  auto hz = Column<vtkDoubleArray>(table, "Frequency");
  auto amplitude = Column<vtkDoubleArray>(table, "Amplitude");
  auto note = Column<vtkStringArray>(table, "Note");
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const Mode& m = modes[i];
    ray->InsertNextValue(notes[i].ray);
    distance->InsertNextValue(m.distance);
    length->InsertNextValue(m.length);
    onset->InsertNextValue(m.onset);
    duration->InsertNextValue(m.duration);
    degree->InsertNextValue(m.degree);
    key->InsertNextValue(m.key);
    hz->InsertNextValue(m.frequency);
    amplitude->InsertNextValue(m.amplitude);
    note->InsertNextValue(sonicvolume::KeyName(m.key));
  }
}

// Output 0: Time and Mono, field data SampleRate. False when the memory cannot be had.
bool WriteAudio(vtkTable* audio, const std::vector<float>& samples, double rate)
{
  vtkNew<vtkDoubleArray> time;
  time->SetName("Time");
  vtkNew<vtkFloatArray> mono;
  mono->SetName("Mono");
  const vtkIdType n = static_cast<vtkIdType>(samples.size());
  if (!sonicvolume::adapter::AllocateTuples(time, n) || !sonicvolume::adapter::AllocateTuples(mono, n))
  {
    return false;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    time->SetValue(i, static_cast<double>(i) / rate);
  }
  std::copy(samples.begin(), samples.end(), mono->GetPointer(0));
  audio->AddColumn(time);
  audio->AddColumn(mono);
  vtkNew<vtkDoubleArray> sampleRate;
  sampleRate->SetName("SampleRate");
  sampleRate->InsertNextValue(rate);
  audio->GetFieldData()->AddArray(sampleRate);
  return true;
}
// The filter's properties as the core's settings.
sonicvolume::ChordSettings ChordsOf(vtkSoundMatrixChords* self)
{
  sonicvolume::ChordSettings settings;
  settings.choice = static_cast<sonicvolume::RayChoice>(self->GetRaySelection());
  settings.stride = self->GetRayStride();
  settings.voiceLimit = self->GetVoiceLimit();
  settings.priority = static_cast<sonicvolume::VoicePriority>(self->GetVoicePriority());
  settings.holdNotes = self->GetHoldNotes();
  return settings;
}

sonicvolume::SynthParameters SynthesisOf(vtkSoundMatrixChords* self)
{
  sonicvolume::SynthParameters synth;
  synth.sampleRate = self->GetSampleRate();
  synth.timbre = sonicvolume::MakeTimbre(self->GetTimbre());
  synth.envelope = static_cast<sonicvolume::SynthParameters::Envelope>(self->GetEnvelope());
  synth.decayLevel = self->GetDecayLevel();
  synth.attack = self->GetAttack();
  synth.release = self->GetRelease();
  synth.normalization = static_cast<sonicvolume::SynthParameters::Normalization>(self->GetNormalization());
  synth.peakLevel = self->GetPeakLevel();
  synth.maxSamples = static_cast<std::int64_t>(
    std::min(9e18, std::max(0.0, self->GetMaximumDuration() * self->GetSampleRate())));
  return synth;
}
} // namespace

int vtkSoundMatrixChords::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkTable* audio = vtkTable::GetData(outputVector, 0);
  vtkTable* chords = vtkTable::GetData(outputVector, 1);
  vtkTable* modeTable = vtkTable::GetData(outputVector, 2);
  // Distributed (pvbatch under MPI): Ray Sonification holds the matrix whole on the first rank
  // and leaves it empty on the others, whose outputs then stay empty without a word.
  vtkMultiProcessController* controller = sonicvolume::adapter::ParallelController();
  if (controller && controller->GetLocalProcessId() != 0 && input && input->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  std::string error = sonicvolume::adapter::TimbreError(this->Timbre);
  if (!error.empty())
  {
    vtkErrorMacro("Sound Matrix Chords: " << error << ".");
    return 0;
  }
  KeyMatrix matrix;
  if (!ReadMatrix(input, matrix, error))
  {
    vtkErrorMacro("Sound Matrix Chords: " << error << ".");
    return 0;
  }
  if (std::all_of(matrix.keys.begin(), matrix.keys.end(), [](int k) { return k == sonicvolume::SilentKey; }))
  {
    vtkErrorMacro("Sound Matrix Chords: the sound matrix is silent (every MIDIKey is -1): the "
                  "rays miss the data or every value maps to Silent. Move the rays into the data.");
    return 0;
  }
  if (matrix.rays == 1)
  {
    vtkWarningMacro("Sound Matrix Chords: the matrix has one row, one ray: that is a melody, not "
                    "a chord. Set NumberOfRays > 1 on Ray Sonification for chords.");
  }
  const double columnSeconds = this->TimeMode == TOTAL_DURATION
    ? this->TotalDuration / matrix.columns : this->ColumnDuration;
  if (!(columnSeconds > 0.0) || !std::isfinite(columnSeconds))
  {
    vtkErrorMacro("Sound Matrix Chords: "
      << (this->TimeMode == TOTAL_DURATION ? "TotalDuration " : "ColumnDuration ")
      << (this->TimeMode == TOTAL_DURATION ? this->TotalDuration : this->ColumnDuration)
      << " s must be positive.");
    return 0;
  }

  sonicvolume::ChordSettings settings = ChordsOf(this);
  if (this->RaySelection == RAY_LIST && !sonicvolume::ParseRayList(this->RayList, settings.rayList, error))
  {
    vtkErrorMacro("Sound Matrix Chords: " << error << ".");
    return 0;
  }
  std::vector<ChordFrame> frames;
  if (!sonicvolume::BuildChordFrames(matrix, settings, frames, error))
  {
    vtkErrorMacro("Sound Matrix Chords: " << error << ".");
    return 0;
  }
  if (sonicvolume::SoundingFrames(frames) == 0)
  {
    vtkErrorMacro("Sound Matrix Chords: the chosen rays are silent at every column; choose "
                  "rays that cross the data (RaySelection, RayStride, RayList).");
    return 0;
  }
  this->UpdateProgress(0.05);

  vtkFieldData* fd = input->GetFieldData();
  bool hasA4 = false;
  sonicvolume::ChordTiming timing;
  timing.columnSeconds = columnSeconds;
  timing.columnDistance = input->GetSpacing()[0];
  timing.amplitude = this->NoteAmplitude;
  timing.a4Hz = RecordedA4(fd, hasA4);
  if (!hasA4)
  {
    vtkWarningMacro("Sound Matrix Chords: the input records no MIDI_A4Frequency; tuning to A4 = 440 Hz.");
  }
  const auto notes = sonicvolume::ChordNotes(frames, this->HoldNotes);
  const auto modes = sonicvolume::ChordModes(notes, timing, RecordedDegreeKeys(fd));

  const sonicvolume::SynthParameters synth = SynthesisOf(this);
  sonicvolume::NyquistCount nyquist;
  sonicvolume::CountAboveNyquist(modes, this->SampleRate, nyquist, synth.timbre);
  const std::string nyquistText = sonicvolume::NyquistMessage(nyquist, this->SampleRate);
  if (!nyquistText.empty())
  {
    vtkWarningMacro("Sound Matrix Chords: " << nyquistText << ". Raise SampleRate.");
  }
  std::vector<float> samples;
  sonicvolume::SynthReport report;
  auto progress = [this](double done)
  {
    this->UpdateProgress(0.05 + 0.9 * done);
    return !this->GetAbortExecute();
  };
  if (!sonicvolume::Synthesize(modes, matrix.columns * columnSeconds, synth, samples, report, error, progress))
  {
    vtkErrorMacro("Sound Matrix Chords: " << error << ".");
    return 0;
  }
  if (report.aborted)
  {
    return 0;
  }
  if (!WriteAudio(audio, samples, this->SampleRate))
  {
    vtkErrorMacro("Sound Matrix Chords: no memory for " << samples.size() << " audio samples.");
    audio->Initialize();
    return 0;
  }
  WriteChordTable(chords, frames, columnSeconds);
  WriteModeTable(modeTable, notes, modes);
  sonicvolume::adapter::RecordTimbre(synth.timbre, audio->GetFieldData());
  sonicvolume::adapter::RecordProgramColumn(synth.timbre, modeTable);
  for (vtkTable* t : { audio, chords, modeTable })
  {
    PassMapping(fd, t->GetFieldData());
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSoundMatrixChords::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TimeMode: " << (this->TimeMode == TOTAL_DURATION ? "TOTAL_DURATION" : "COLUMN_DURATION") << "\n";
  os << indent << "ColumnDuration: " << this->ColumnDuration << "\n";
  os << indent << "TotalDuration: " << this->TotalDuration << "\n";
  os << indent << "RaySelection: " << this->RaySelection << "\n";
  os << indent << "RayStride: " << this->RayStride << "\n";
  os << indent << "RayList: " << this->RayList << "\n";
  os << indent << "VoiceLimit: " << this->VoiceLimit << "\n";
  os << indent << "VoicePriority: " << (this->VoicePriority == EVEN_SPREAD ? "EVEN_SPREAD" : "RAY_ORDER") << "\n";
  os << indent << "HoldNotes: " << this->HoldNotes << "\n";
  os << indent << "NoteAmplitude: " << this->NoteAmplitude << "\n";
  os << indent << "SampleRate: " << this->SampleRate << "\n";
  os << indent << "Envelope: " << this->Envelope << "\n";
  os << indent << "DecayLevel: " << this->DecayLevel << "\n";
  os << indent << "Attack: " << this->Attack << "\n";
  os << indent << "Release: " << this->Release << "\n";
  os << indent << "Normalization: " << (this->Normalization == PEAK ? "PEAK" : "LIMIT") << "\n";
  os << indent << "PeakLevel: " << this->PeakLevel << "\n";
  os << indent << "MaximumDuration: " << this->MaximumDuration << "\n";
  os << indent << "Timbre: " << this->Timbre << "\n";
}
