#include "SonicVoices.h"

#include "RayVoices.h"
#include "SonicFieldMarch.h"
#include "SonicFieldSampler.h"
#include "SonicMappingHolder.h"
#include "vtkRaySonification.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

namespace sonicvolume
{
namespace adapter
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();

// A voice's range from values that differ by rounding only would spread rounding noise over
// every degree: such a range counts as constant (the tonic). Rounding is judged twice: against
// the values' own size (1e-9 of it: a constant voice computed in float, e.g. an array from
// ParaView's Gradient filter) and, for a derived voice, against `roundingBound`, the bound on
// the finite differences' rounding error at its nodes (DerivedRoundingBound: relative to the
// field's size and the grid, not to the voice's values, which for a linear field's curvature
// are themselves nothing but rounding, +-1e-13 on f = 1000 + 0.001 x).
void CollapseRoundingRange(double range[2], double roundingBound)
{
  const double scale = std::max(std::abs(range[0]), std::abs(range[1]));
  if (range[1] - range[0] <= std::max(1e-9 * scale, 2.0 * roundingBound))
  {
    range[1] = range[0];
  }
}

// The relative error each value of `array` may carry as the march reads it (component -1: the
// magnitude, computed in double): its type's machine epsilon; 0 for integers a double holds
// exactly.
double ValueEpsilon(vtkDataArray* array, int component)
{
  double epsilon = DBL_EPSILON;
  switch (array->GetDataType())
  {
    case VTK_FLOAT:
      epsilon = FLT_EPSILON;
      break;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
      epsilon = 0.0;
      break;
    default:
      break;
  }
  const bool magnitude = component < 0 && array->GetNumberOfComponents() > 1;
  return epsilon + (magnitude ? 3.0 * DBL_EPSILON : 0.0);
}

// A field a voice is marched through: a derived grid (image point data, exact), or the
// input's array by the field's own march (SonicFieldMarch.h).
struct VoiceField
{
  bool derived = false;
  GridField grid;
  FieldMarch march;
};

// The ray's end points in the grid's frame.
void GridEnds(const GridField& field, const ScanRay& ray, double q1[3], double q2[3])
{
  if (field.toGrid)
  {
    field.toGrid(ray.p1, q1);
    field.toGrid(ray.p2, q2);
    return;
  }
  std::copy(ray.p1, ray.p1 + 3, q1);
  std::copy(ray.p2, ray.p2 + 3, q2);
}

// The bound on the rounding error of a derived voice's node values along every ray that hits
// (DerivedRoundingBound over the largest field value the crossed cells' stencils read).
double RoundingBoundAlongRays(const GridField& field, VoiceQuantity quantity,
  const double direction[3], const RayScan& scan, double valueEpsilon)
{
  double largest = 0.0;
  for (const ScanRay& ray : scan.Rays())
  {
    if (ray.hit)
    {
      double q1[3], q2[3];
      GridEnds(field, ray, q1, q2);
      largest = std::max(largest, MaxMagnitudeNearSegment(field.grid, q1, q2));
    }
  }
  return DerivedRoundingBound(field.grid, quantity, direction, largest, valueEpsilon);
}

// The finite range of the voice's values along every ray that hits the data: the node values
// of the cells it crosses.
bool RangeAlongRays(VoiceField& field, const RayScan& scan, double range[2])
{
  range[0] = Infinity;
  range[1] = -Infinity;
  bool any = false;
  for (const ScanRay& ray : scan.Rays())
  {
    if (!ray.hit)
    {
      continue;
    }
    if (field.derived)
    {
      double q1[3], q2[3];
      GridEnds(field.grid, ray, q1, q2);
      any = NodeRangeAlongSegment(field.grid.grid, q1, q2, range) || any;
      continue;
    }
    any = field.march.RangeAlong(ray, range) || any;
  }
  return any;
}

std::string VoiceLabel(VoiceQuantity quantity, const std::string& source, int component)
{
  const std::string name = VoiceQuantityName(quantity);
  if (quantity == VoiceQuantity::PointArray)
  {
    return source + (component < 0 ? "[magnitude]" : "[" + std::to_string(component) + "]");
  }
  return name + "(" + source + ")";
}
} // namespace

bool VoiceSettings::operator==(const VoiceSettings& o) const
{
  if (this->count != o.count)
  {
    return false;
  }
  for (int v = 0; v < this->count; ++v)
  {
    if (this->quantity[v] != o.quantity[v] || this->array[v] != o.array[v] ||
      this->component[v] != o.component[v] || this->scale[v] != o.scale[v] ||
      this->tonic[v] != o.tonic[v] || this->octaves[v] != o.octaves[v] ||
      this->useCustomRange[v] != o.useCustomRange[v] ||
      this->customRange[2 * v] != o.customRange[2 * v] ||
      this->customRange[2 * v + 1] != o.customRange[2 * v + 1])
    {
      return false;
    }
  }
  return true;
}

VoiceSettings ReadVoiceSettings(vtkRaySonification* filter)
{
  VoiceSettings s;
  s.count = std::min(3, std::max(0, filter->GetNumberOfVoices() - 1));
  const char* names[3] = { filter->GetVoice2Array(), filter->GetVoice3Array(),
    filter->GetVoice4Array() };
  for (int v = 0; v < s.count; ++v)
  {
    s.quantity[v] = filter->GetVoiceQuantity()[v];
    s.array[v] = names[v] ? names[v] : "";
    s.component[v] = filter->GetVoiceComponent()[v];
    s.scale[v] = filter->GetVoiceScale()[v];
    s.tonic[v] = filter->GetVoiceTonic()[v];
    s.octaves[v] = filter->GetVoiceOctaves()[v];
    s.useCustomRange[v] = filter->GetVoiceUseCustomRange()[v];
    s.customRange[2 * v] = filter->GetVoiceCustomRange()[2 * v];
    s.customRange[2 * v + 1] = filter->GetVoiceCustomRange()[2 * v + 1];
  }
  return s;
}

bool ApplyVoiceGains(vtkRaySonification* filter, RayScan& scan)
{
  const double* gains = filter->GetVoiceGain();
  const std::size_t voices = 1 + scan.ExtraVoices().size();
  for (std::size_t v = 0; v < voices; ++v)
  {
    if (!(gains[v] >= 0.0) || !std::isfinite(gains[v]))
    {
      vtkErrorWithObjectMacro(filter, "Ray Sonification: the gain of voice "
          << v + 1 << " must be a finite number >= 0, got " << gains[v] << ".");
      return false;
    }
  }
  scan.SetFieldGain(gains[0]);
  for (std::size_t v = 1; v < voices; ++v)
  {
    scan.ExtraVoices()[v - 1].gain = gains[v];
  }
  return true;
}

bool MarchVoices(vtkRaySonification* filter, vtkDataObject* input, const ScannedField& scanned,
  const MarchSettings& march, vtkMultiProcessController* controller, RayScan& scan,
  VoiceSettings& used)
{
  used = ReadVoiceSettings(filter);
  const VoiceSettings& settings = used;
  scan.ExtraVoices().clear();
  if (settings.count == 0)
  {
    return true;
  }
  if (controller)
  {
    // Reported on every rank, but the request still succeeds with the field voice: a failed
    // request is retried per output port a different number of times on different ranks,
    // and the field's collectives would then hang the session.
    vtkErrorWithObjectMacro(filter, "Ray Sonification: NumberOfVoices > 1 is not supported in "
                                    "distributed (MPI) runs yet (the gather carries the field "
                                    "voice only); the audio has the field voice alone. Set "
                                    "NumberOfVoices to 1, or run in serial.");
    return true;
  }
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  for (int v = 0; v < settings.count; ++v)
  {
    const int number = v + 2;
    const int q = settings.quantity[v];
    if (q < 0 || q > static_cast<int>(VoiceQuantity::PointArray))
    {
      vtkErrorWithObjectMacro(filter, "Ray Sonification: voice " << number
          << " has an unknown quantity " << q
          << " (0 Field, 1 GradientMagnitude, 2 Curvature, 3 PointArray).");
      return false;
    }
    const auto quantity = static_cast<VoiceQuantity>(q);
    const bool derived =
      quantity == VoiceQuantity::GradientMagnitude || quantity == VoiceQuantity::Curvature;
    VoiceField field;
    vtkDataArray* array = scanned.array;
    bool onPoints = scanned.onPoints;
    int component = scanned.component;
    std::string source = scanned.name, error;
    if (quantity == VoiceQuantity::PointArray)
    {
      // The array by name, on points first, then on cells, in every leaf.
      source = settings.array[v];
      array = nullptr;
      if (source.empty())
      {
        error = "names no array (set its Voice Array)";
      }
      for (int pass = 0; pass < 2 && !array && error.empty(); ++pass)
      {
        onPoints = pass == 0;
        field.march.Setup(input, source, onPoints, settings.component[v]);
        array = field.march.FirstArray();
      }
      if (!array && error.empty())
      {
        error = "names the array '" + source + "', which the input has neither as point nor as cell data";
      }
      component = array && array->GetNumberOfComponents() == 1 ? 0 : settings.component[v];
      if (array && (component < -1 || component >= array->GetNumberOfComponents()))
      {
        error = "asks for component " + std::to_string(component) + " of '" + source +
          "', which has " + std::to_string(array->GetNumberOfComponents()) +
          " (-1 is the magnitude)";
      }
      if (!error.empty())
      {
        vtkErrorWithObjectMacro(filter, "Ray Sonification: voice " << number << " " << error << ".");
        return false;
      }
    }
    else if (!derived && array)
    {
      field.march.Setup(input, source, onPoints, component, array);
    }
    vtkImageData* image = vtkImageData::SafeDownCast(input);
    field.derived = derived && image && onPoints && array;
    ScanVoice voice;
    voice.label = VoiceLabel(quantity, source, component);
    double roundingBound = 0.0; // of a derived voice's node values (exact on images)
    if (derived && !field.derived)
    {
      vtkWarningWithObjectMacro(filter, "Ray Sonification: voice "
          << number << " (" << VoiceQuantityName(quantity)
          << ") is computed on the fly on image point data only; for this input apply "
             "ParaView's Gradient filter upstream (it also gives the Hessian for curvature) "
             "and voice its output with Quantity PointArray. Voice "
          << number << " is silent.");
    }
    else if (field.derived)
    {
      field.grid = ImageField(image, array, component);
      const ScanRay& ray = scan.Rays()[0];
      double q1[3], q2[3];
      GridEnds(field.grid, ray, q1, q2);
      const double direction[3] = { q2[0] - q1[0], q2[1] - q1[1], q2[2] - q1[2] };
      roundingBound = RoundingBoundAlongRays(
        field.grid, quantity, direction, scan, ValueEpsilon(array, component));
      field.grid.grid = DerivedGrid(field.grid.grid, quantity, direction);
    }
    const bool marched = field.derived || (!derived && !field.march.Empty());

    // The voice's mapping: the field voice's settings (A4, outside policy, continuous pitch,
    // top note) with this voice's scale, tonic, octaves and range.
    MappingParameters params = scan.Mapping().Parameters();
    params.scale = static_cast<Scale>(settings.scale[v]);
    params.customSteps.clear();
    params.tonicKey = settings.tonic[v];
    params.octaves = settings.octaves[v];
    double range[2] = { 0.0, 1.0 };
    if (settings.useCustomRange[v])
    {
      range[0] = settings.customRange[2 * v];
      range[1] = settings.customRange[2 * v + 1];
      if (!(range[0] < range[1]) || !std::isfinite(range[0]) || !std::isfinite(range[1]))
      {
        vtkErrorWithObjectMacro(filter, "Ray Sonification: voice " << number
            << " needs a custom range with finite min < max, got [" << range[0] << ", "
            << range[1] << "].");
        return false;
      }
    }
    else if (marched && !RangeAlongRays(field, scan, range))
    {
      vtkWarningWithObjectMacro(filter, "Ray Sonification: voice "
          << number << " (" << voice.label
          << ") has no finite value along the rays; it follows the OutsideRange policy.");
      range[0] = range[1] = 0.0;
    }
    // A custom range is the user's: only the values' own rounding collapses it, as before.
    CollapseRoundingRange(range, settings.useCustomRange[v] ? 0.0 : roundingBound);
    params.rangeMin = range[0];
    params.rangeMax = range[1];
    if (params.scale == Scale::Custom || settings.scale[v] < 0 ||
      settings.scale[v] > static_cast<int>(Scale::Custom) ||
      !voice.mapping.Configure(params, error))
    {
      vtkErrorWithObjectMacro(filter, "Ray Sonification: voice "
          << number << ": "
          << (error.empty() ? "the scale must be a built-in one (0 Major .. 6 Whole Tone)" : error)
          << ".");
      return false;
    }
    scan.ExtraVoices().push_back(std::move(voice));
    ScanVoice& added = scan.ExtraVoices().back();
    added.areas.resize(scan.Rays().size());
    for (std::size_t j = 0; j < scan.Rays().size() && marched; ++j)
    {
      if (field.derived)
      {
        if (!scan.MarchVoiceExact(v, j, field.grid))
        {
          return false;
        }
        continue;
      }
      if (!scan.Rays()[j].hit)
      {
        continue;
      }
      ScanRay ray = scan.Rays()[j];
      MarchNotes notes;
      if (!field.march.March(ray, added.mapping, march, nullptr, notes, error))
      {
        vtkErrorWithObjectMacro(filter, "Ray Sonification: voice " << number << ": " << error << ".");
        return false;
      }
      if (ray.aborted)
      {
        return false;
      }
      added.areas[j] = std::move(ray.areas);
    }
  }
  return true;
}

void RecordVoices(const RayScan& scan, vtkFieldData* fieldData)
{
  for (std::size_t v = 0; v < scan.ExtraVoices().size(); ++v)
  {
    const ScanVoice& voice = scan.ExtraVoices()[v];
    const std::string prefix = "Voice" + std::to_string(v + 2) + "_";
    vtkNew<vtkFieldData> own;
    RecordMapping(voice.mapping, voice.label.c_str(), 0, own);
    for (int a = 0; a < own->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = own->GetAbstractArray(a);
      array->SetName((prefix + array->GetName()).c_str());
      fieldData->AddArray(array);
    }
    vtkNew<vtkStringArray> label;
    label->SetName((prefix + "Quantity").c_str());
    label->InsertNextValue(voice.label);
    fieldData->AddArray(label);
    vtkNew<vtkDoubleArray> gain;
    gain->SetName((prefix + "Gain").c_str());
    gain->InsertNextValue(voice.gain);
    fieldData->AddArray(gain);
  }
}

} // namespace adapter
} // namespace sonicvolume
