// SonicVolume core: the chord of a ray, a short preview of what the ray crosses (issue 26).
//
// While a ray is dragged the user may hear it as a chord instead of a quick sweep: every key
// the ray's modes sound, struck together and decaying. Plain C++17, no VTK.
#ifndef SonicVolume_RayChord_h
#define SonicVolume_RayChord_h

#include "ModalSynth.h"

#include <vector>

namespace sonicvolume
{

/// One mode per distinct key of `modes` (silent keys and modes without amplitude left out),
/// ascending by key, all from onset 0 lasting `seconds`: the key's loudest mode gives its
/// frequency (so a continuous pitch or another A4 is kept) and its amplitude (an absorbed,
/// distant note stays quieter). Synthesised with the NonOverlapping envelope, each note decays
/// to the decay level by `seconds`: a struck chord that dies away. Empty for no sounding mode
/// or a non-positive duration.
std::vector<Mode> RayChordModes(const std::vector<Mode>& modes, double seconds);

} // namespace sonicvolume

#endif
