// SonicVolume core: what the ray march (RayMarch.cxx) and its cubic root finder
// (RayMarchCubic.cxx) share. Private to Filters/Core; callers include RayMarch.h.
#ifndef SonicVolume_RayMarchDetail_h
#define SonicVolume_RayMarchDetail_h

namespace sonicvolume
{
namespace raymarch_detail
{

// k[0] + k[1] t + k[2] t^2 + k[3] t^3 (Horner).
inline double Evaluate(const double k[4], double t)
{
  return ((k[3] * t + k[2]) * t + k[1]) * t + k[0];
}

} // namespace raymarch_detail
} // namespace sonicvolume

#endif
