// SonicVolume superconductor: what the parts of the vortex lattice models share (VortexLattice,
// VortexLatticeGeometry, VortexGauge, VortexTDGL .cxx). Private to Filters/Superconductor;
// callers include VortexLattice.h.
#ifndef SonicVolume_VortexLatticeDetail_h
#define SonicVolume_VortexLatticeDetail_h

#include <sstream>
#include <string>

namespace sonicvolume
{
namespace vortex
{
namespace lattice_detail
{

constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2.0 * Pi;
constexpr double GaussianCut = 40.0; // exp(-40) = 4e-18

inline std::string Num(double x)
{
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

} // namespace lattice_detail
} // namespace vortex
} // namespace sonicvolume

#endif
