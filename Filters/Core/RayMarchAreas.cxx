// SonicVolume core: the modal areas' continuous frequencies from the integrals of the field
// over the march's pieces (RayMarchDetail.h), shared by every march.
#include "RayMarchDetail.h"

#include <cmath>

namespace sonicvolume
{
namespace raymarch_detail
{

void AssignContinuousFrequencies(std::vector<ModalArea>& areas, const std::vector<ValuePiece>& pieces,
  const ScaleMapping& mapping)
{
  std::size_t p = 0;
  for (ModalArea& area : areas)
  {
    if (area.key == SilentKey)
    {
      continue;
    }
    double sum = 0.0;
    double covered = 0.0;
    while (p < pieces.size() && 0.5 * (pieces[p].start + pieces[p].end) < area.start)
    {
      ++p;
    }
    std::size_t q = p;
    while (q < pieces.size() && 0.5 * (pieces[q].start + pieces[q].end) <= area.end)
    {
      if (std::isfinite(pieces[q].integral))
      {
        sum += pieces[q].integral;
        covered += pieces[q].end - pieces[q].start;
      }
      ++q;
    }
    p = q;
    if (covered > 0.0)
    {
      area.frequency = mapping.ContinuousFrequency(sum / covered);
    }
  }
}


} // namespace raymarch_detail
} // namespace sonicvolume
