#include "vtkMIDIMapping.h"

#include "ScaleMapping.h"

#include "vtkObjectFactory.h"

#include <sstream>

vtkStandardNewMacro(vtkMIDIMapping);

const char* vtkMIDIMapping::GetLegendAnnotations()
{
  // The keys depend on the scale settings only, so a nominal range serves.
  sonicvolume::ScaleMapping mapping;
  std::string error;
  this->LegendAnnotations.clear();
  if (this->ToCore(0.0, 1.0, mapping, error))
  {
    std::ostringstream out;
    for (size_t n = 0; n < mapping.Keys().size(); ++n)
    {
      out << (n ? ";" : "") << mapping.Keys()[n] << ";" << sonicvolume::KeyName(mapping.Keys()[n]);
    }
    this->LegendAnnotations = out.str();
  }
  return this->LegendAnnotations.c_str();
}

bool vtkMIDIMapping::ToCore(
  double lo, double hi, sonicvolume::ScaleMapping& mapping, std::string& error)
{
  sonicvolume::MappingParameters p;
  p.scale = static_cast<sonicvolume::Scale>(this->GetScale());
  if (p.scale == sonicvolume::Scale::Custom &&
    !sonicvolume::ParseSteps(
      this->GetCustomSteps() ? this->GetCustomSteps() : "", p.customSteps, error))
  {
    return false;
  }
  p.octaves = this->GetOctaves();
  p.tonicKey = this->GetTonicKey();
  p.a4Hz = this->GetA4Frequency();
  p.rangeMin = lo;
  p.rangeMax = hi;
  p.outside = static_cast<sonicvolume::OutsideRange>(this->GetOutsideRange());
  p.continuousPitch = this->GetContinuousPitch();
  p.topNote = this->GetTopNote() == CLOSING_OCTAVE ? sonicvolume::TopNote::ClosingOctave
                                                  : sonicvolume::TopNote::TopDegree;
  return mapping.Configure(p, error);
}

std::string vtkMIDIMapping::KeyName(int key)
{
  return sonicvolume::KeyName(key);
}

double vtkMIDIMapping::KeyToFrequency(double key, double a4Frequency)
{
  return sonicvolume::KeyToFrequency(key, a4Frequency);
}

void vtkMIDIMapping::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "CustomSteps: " << this->CustomSteps << "\n";
  os << indent << "Octaves: " << this->Octaves << "\n";
  os << indent << "TonicKey: " << this->TonicKey << "\n";
  os << indent << "A4Frequency: " << this->A4Frequency << "\n";
  os << indent << "UseCustomRange: " << this->UseCustomRange << "\n";
  os << indent << "CustomRange: " << this->CustomRange[0] << " " << this->CustomRange[1] << "\n";
  os << indent << "RangeOverTime: " << this->RangeOverTime << "\n";
  os << indent << "OutsideRange: " << this->OutsideRange << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "Component: " << this->Component << "\n";
  os << indent << "ContinuousPitch: " << this->ContinuousPitch << "\n";
  os << indent << "TopNote: " << this->TopNote << "\n";
}
