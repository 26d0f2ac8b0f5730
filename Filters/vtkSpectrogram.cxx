#include "vtkSpectrogram.h"

#include "Spectrogram.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDemandDrivenPipeline.h"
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
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputs, outputs);
  }
  return this->Superclass::ProcessRequest(request, inputs, outputs);
}

namespace
{
// The note lines: keys from the mapping recorded in the field data, or every key of the band.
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
  auto* rateArray =
    vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("SampleRate"));
  if (!rateArray || rateArray->GetNumberOfTuples() < 1 || !(rateArray->GetTuple1(0) > 0.0))
  {
    vtkErrorMacro("Spectrogram: the input is not an audio table (no positive SampleRate in "
                  "its field data). Use the Audio output (port 0) of Ray Sonification or "
                  "Symmetry Probe.");
    return 0;
  }
  const double rate = rateArray->GetTuple1(0);
  double t0 = 0.0;
  if (auto* time = vtkDataArray::SafeDownCast(table->GetColumnByName("Time")))
  {
    t0 = time->GetNumberOfTuples() > 0 ? time->GetTuple1(0) : 0.0;
  }

  sonicvolume::SpectrogramSettings settings;
  settings.windowLength = this->WindowLength;
  settings.hop = this->Hop;
  settings.window = static_cast<sonicvolume::SpectrogramWindow>(this->Window);
  const double nyquist = rate / 2.0;
  const double maxHz = this->MaximumFrequency > 0.0 ? std::min(this->MaximumFrequency, nyquist) : nyquist;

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
      shownBins = std::min(result.bins, static_cast<int>(std::floor(maxHz / binHz)) + 1);
      image->SetDimensions(frames, shownBins, 1);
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
