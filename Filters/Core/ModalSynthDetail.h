// SonicVolume core: what the mode builder (ModalModes.cxx) and the synthesiser
// (ModalSynth.cxx) share. Private to Filters/Core; callers include ModalSynth.h.
#ifndef SonicVolume_ModalSynthDetail_h
#define SonicVolume_ModalSynthDetail_h

#include <sstream>
#include <string>

namespace sonicvolume
{
namespace modal_detail
{

constexpr double TinyAmplitude = 1e-30;

inline std::string Str(double v)
{
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

inline bool Fail(std::string& error, const std::string& message)
{
  error = message;
  return false;
}

} // namespace modal_detail
} // namespace sonicvolume

#endif
