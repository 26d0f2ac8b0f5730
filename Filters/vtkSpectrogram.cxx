#include "vtkSpectrogram.h"

#include "Spectrogram.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSpectrogram);

vtkSpectrogram::vtkSpectrogram()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

int vtkSpectrogram::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

int vtkSpectrogram::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

vtkTypeBool vtkSpectrogram::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputs, vtkInformationVector* outputs)
{
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputs, outputs);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(inputs, outputs);
  }
  return this->Superclass::ProcessRequest(request, inputs, outputs);
}

namespace
{
// Frames of a table of `rows` samples (as the core counts them), and the bins shown up to maxHz.
int FrameCount(vtkIdType rows, int hop)
{
  return rows > 0 ? static_cast<int>((rows - 1) / hop + 1) : 0;
}

int ShownBins(double rate, int windowLength, double maxHz)
{
  return std::min(windowLength / 2 + 1, static_cast<int>(std::floor(maxHz * windowLength / rate)) + 1);
}

double ShownMaximum(double maximumFrequency, double rate)
{
  return maximumFrequency > 0.0 ? std::min(maximumFrequency, rate / 2.0) : rate / 2.0;
}

// The note lines: keys from the mapping recorded in the field data, or every key of the band.
// The positive SampleRate an audio table carries in its field data (false when it has none):
// RequestInformation sizes the image with it, RequestData refuses a table without it.
bool AudioSampleRate(vtkTable* table, double& hz)
{
  auto* rate = table
    ? vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("SampleRate"))
    : nullptr;
  if (!rate || rate->GetNumberOfTuples() < 1 || !(rate->GetTuple1(0) > 0.0))
  {
    return false;
  }
  hz = rate->GetTuple1(0);
  return true;
}

void WriteNoteLines(vtkPolyData* lines, vtkFieldData* fd, int mode, double t0, double t1,
  double maxHz)
{
  if (mode == vtkSpectrogram::NO_LINES)
  {
    return;
  }
  double a4 = 440.0;
  if (auto* a = vtkDataArray::SafeDownCast(fd ? fd->GetAbstractArray("MIDI_A4Frequency") : nullptr))
  {
    a4 = a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : a4;
  }
  std::vector<int> keys;
  auto* mapped = vtkDataArray::SafeDownCast(fd ? fd->GetAbstractArray("MIDI_Keys") : nullptr);
  if (mode == vtkSpectrogram::MAPPING_KEYS && mapped)
  {
    for (vtkIdType i = 0; i < mapped->GetNumberOfTuples(); ++i)
    {
      keys.push_back(static_cast<int>(mapped->GetTuple1(i)));
    }
  }
  else
  {
    for (int k = 0; k <= 127; ++k)
    {
      keys.push_back(k);
    }
  }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> key;
  key->SetName("MIDIKey");
  vtkNew<vtkDoubleArray> hz;
  hz->SetName("Frequency");
  // Slightly in front of the image (the default camera looks down -z), so lines over it are
  // not hidden in the depth test.
  const double z = 1e-3 * std::max(t1 - t0, 1e-3);
  for (int k : keys)
  {
    const double f = sonicvolume::EqualTemperedHz(k, a4);
    if (k < 0 || k > 127 || f > maxHz)
    {
      continue;
    }
    const vtkIdType a = points->InsertNextPoint(t0, f / 1000.0, z);
    const vtkIdType b = points->InsertNextPoint(t1, f / 1000.0, z);
    const vtkIdType ids[2] = { a, b };
    cells->InsertNextCell(2, ids);
    key->InsertNextValue(k);
    hz->InsertNextValue(f);
  }
  lines->SetPoints(points);
  lines->SetLines(cells);
  lines->GetCellData()->AddArray(key);
  lines->GetCellData()->AddArray(hz);
}
} // namespace

int vtkSpectrogram::RequestInformation(vtkInformationVector** inputs, vtkInformationVector* outputs)
{
  // The image's whole extent follows the table's row count, which information does not
  // carry (and the executive copied the scanned image's extent from Ray Sonification's
  // output). ParaView's image representations need the true extent before they request data,
  // so the table is brought up to date here through its producer, once; the REQUEST_DATA
  // that follows finds it current.
  vtkInformation* outInfo = outputs->GetInformationObject(0);
  outputs->GetInformationObject(1)->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
  if (!connection || !connection->GetProducer())
  {
    return 1;
  }
  connection->GetProducer()->Update(connection->GetIndex());
  vtkTable* table = vtkTable::GetData(inputs[0]);
  double hz = 0.0;
  if (!AudioSampleRate(table, hz))
  {
    return 1; // RequestData reports the error
  }
  const int extent[6] = { 0, FrameCount(table->GetNumberOfRows(), this->Hop) - 1, 0,
    ShownBins(hz, this->WindowLength, ShownMaximum(this->MaximumFrequency, hz)) - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkSpectrogram::RequestData(
  vtkInformation*, vtkInformationVector** inputs, vtkInformationVector* outputs)
{
  vtkTable* table = vtkTable::GetData(inputs[0]);
  vtkImageData* image = vtkImageData::GetData(outputs, 0);
  vtkPolyData* lines = vtkPolyData::GetData(outputs, 1);
  if (!table || !image || !lines)
  {
    vtkErrorMacro("Spectrogram: needs a table input.");
    return 0;
  }
  double rate = 0.0;
  if (!AudioSampleRate(table, rate))
  {
    vtkErrorMacro("Spectrogram: the input is not an audio table (no positive SampleRate in "
                  "its field data). Use the Audio output (port 0) of Ray Sonification or "
                  "Symmetry Probe.");
    return 0;
  }
  double t0 = 0.0;
  if (auto* time = vtkDataArray::SafeDownCast(table->GetColumnByName("Time")))
  {
    t0 = time->GetNumberOfTuples() > 0 ? time->GetTuple1(0) : 0.0;
  }

  sonicvolume::SpectrogramSettings settings;
  settings.windowLength = this->WindowLength;
  settings.hop = this->Hop;
  settings.window = static_cast<sonicvolume::SpectrogramWindow>(this->Window);
  const double maxHz = ShownMaximum(this->MaximumFrequency, rate);

  int frames = -1, shownBins = 0;
  double binHz = 0.0, hopSeconds = 0.0;
  std::vector<float> samples;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    auto* column = vtkDataArray::SafeDownCast(table->GetColumn(c));
    const char* name = table->GetColumnName(c);
    if (!column || !name || std::string(name) == "Time" || column->GetNumberOfComponents() != 1 ||
      !(column->GetDataType() == VTK_FLOAT || column->GetDataType() == VTK_DOUBLE))
    {
      continue;
    }
    samples.resize(static_cast<std::size_t>(column->GetNumberOfTuples()));
    for (vtkIdType n = 0; n < column->GetNumberOfTuples(); ++n)
    {
      samples[n] = static_cast<float>(column->GetTuple1(n));
    }
    sonicvolume::SpectrogramResult result;
    std::string error;
    if (!sonicvolume::ComputeSpectrogram(samples.data(), samples.size(), rate, settings, result, error))
    {
      vtkErrorMacro("Spectrogram of column '" << name << "': " << error);
      return 0;
    }
    if (frames < 0)
    {
      frames = result.frames;
      binHz = result.binHz;
      hopSeconds = result.hopSeconds;
      shownBins = ShownBins(rate, this->WindowLength, maxHz);
      image->SetExtent(0, frames - 1, 0, shownBins - 1, 0, 0);
      image->SetOrigin(t0, 0.0, 0.0);
      image->SetSpacing(hopSeconds, binHz / 1000.0, 1.0);
    }
    const std::vector<float> db = sonicvolume::SpectrogramDecibels(result, this->FloorDecibels);
    vtkNew<vtkFloatArray> values;
    values->SetName(name);
    values->SetNumberOfTuples(static_cast<vtkIdType>(frames) * shownBins);
    // Point (t, k) of the image is index k * frames + t (x varies fastest).
    for (int k = 0; k < shownBins; ++k)
    {
      for (int t = 0; t < frames; ++t)
      {
        values->SetValue(static_cast<vtkIdType>(k) * frames + t,
          db[static_cast<std::size_t>(t) * result.bins + k]);
      }
    }
    image->GetPointData()->AddArray(values);
    if (!image->GetPointData()->GetScalars())
    {
      image->GetPointData()->SetScalars(values);
    }
  }
  if (frames < 0)
  {
    vtkErrorMacro("Spectrogram: the audio table has no channel (float columns other than Time).");
    return 0;
  }
  for (const auto& v : { std::make_pair("SampleRate", rate), std::make_pair("BinWidth", binHz),
         std::make_pair("FrameStep", hopSeconds) })
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(v.first);
    a->InsertNextValue(v.second);
    image->GetFieldData()->AddArray(a);
  }
  WriteNoteLines(lines, table->GetFieldData(), this->NoteLines, t0,
    t0 + (frames - 1) * hopSeconds, maxHz);
  return 1;
}

void vtkSpectrogram::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "WindowLength: " << this->WindowLength << "\n";
  os << indent << "Hop: " << this->Hop << "\n";
  os << indent << "Window: " << this->Window << "\n";
  os << indent << "MaximumFrequency: " << this->MaximumFrequency << "\n";
  os << indent << "FloorDecibels: " << this->FloorDecibels << "\n";
  os << indent << "NoteLines: " << this->NoteLines << "\n";
}
