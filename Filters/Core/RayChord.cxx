#include "RayChord.h"

#include "ScaleMapping.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace sonicvolume
{

std::vector<Mode> RayChordModes(const std::vector<Mode>& modes, double seconds)
{
  std::vector<Mode> chord;
  if (!(seconds > 0.0) || !std::isfinite(seconds))
  {
    return chord;
  }
  std::map<int, Mode> loudest; // ordered: ascending keys
  for (const Mode& m : modes)
  {
    if (m.key == SilentKey || !(m.amplitude > 0.0) || !(m.frequency > 0.0))
    {
      continue;
    }
    auto it = loudest.find(m.key);
    if (it == loudest.end() || m.amplitude > it->second.amplitude)
    {
      loudest[m.key] = m;
    }
  }
  for (const auto& entry : loudest)
  {
    Mode note;
    note.key = entry.first;
    note.degree = entry.second.degree;
    note.frequency = entry.second.frequency;
    note.amplitude = entry.second.amplitude;
    note.onset = 0.0;
    note.duration = seconds;
    note.distance = entry.second.distance;
    note.length = entry.second.length;
    chord.push_back(note);
  }
  return chord;
}

} // namespace sonicvolume
