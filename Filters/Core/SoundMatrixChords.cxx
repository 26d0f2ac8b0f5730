// SonicVolume core: the sound matrix as chords (see SoundMatrixChords.h for the rules).
#include "SoundMatrixChords.h"

#include "ScaleMapping.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sonicvolume
{

bool ParseRayList(const std::string& text, std::vector<int>& rays, std::string& error)
{
  rays.clear();
  std::string token;
  auto flush = [&]() -> bool
  {
    if (token.empty())
    {
      return true;
    }
    char* end = nullptr;
    const long value = std::strtol(token.c_str(), &end, 10);
    if (end == token.c_str() || *end != '\0' || value < 0 || value > 1000000)
    {
      error = "ray list: '" + token + "' is not a ray index (a whole number >= 0)";
      return false;
    }
    rays.push_back(static_cast<int>(value));
    token.clear();
    return true;
  };
  for (char ch : text)
  {
    if (ch == ' ' || ch == ',' || ch == '\t' || ch == '\n' || ch == ';')
    {
      if (!flush())
      {
        return false;
      }
    }
    else
    {
      token += ch;
    }
  }
  if (!flush())
  {
    return false;
  }
  if (rays.empty())
  {
    error = "ray list: no ray given (write ray indices such as \"0 3 5\")";
    return false;
  }
  return true;
}

bool ChosenRays(const ChordSettings& settings, int rays, std::vector<int>& chosen, std::string& error)
{
  chosen.clear();
  switch (settings.choice)
  {
    case RayChoice::All:
      for (int r = 0; r < rays; ++r)
      {
        chosen.push_back(r);
      }
      break;
    case RayChoice::EveryKth:
      if (settings.stride < 1)
      {
        error = "ray stride " + std::to_string(settings.stride) + " is below 1";
        return false;
      }
      for (int r = 0; r < rays; r += settings.stride)
      {
        chosen.push_back(r);
      }
      break;
    case RayChoice::List:
      for (int r : settings.rayList)
      {
        if (r < 0 || r >= rays)
        {
          error = "ray " + std::to_string(r) + " of the ray list does not exist: the matrix has " +
            std::to_string(rays) + " rays (0 to " + std::to_string(rays - 1) + ")";
          return false;
        }
        if (std::find(chosen.begin(), chosen.end(), r) == chosen.end())
        {
          chosen.push_back(r);
        }
      }
      break;
  }
  if (chosen.empty())
  {
    error = "the ray choice is empty: no ray of the matrix is chosen";
    return false;
  }
  return true;
}

namespace
{
// `voices` in priority order; keeps `limit` of them as `priority` says.
void ApplyVoiceLimit(std::vector<ChordVoice>& voices, int limit, VoicePriority priority)
{
  const int n = static_cast<int>(voices.size());
  if (limit <= 0 || n <= limit)
  {
    return;
  }
  if (priority == VoicePriority::RayOrder || limit == 1)
  {
    voices.resize(static_cast<std::size_t>(limit));
    return;
  }
  std::vector<ChordVoice> kept;
  kept.reserve(static_cast<std::size_t>(limit));
  for (int i = 0; i < limit; ++i)
  {
    // Strictly increasing for limit < n, so no voice is taken twice.
    const int index = static_cast<int>(std::lround(static_cast<double>(i) * (n - 1) / (limit - 1)));
    kept.push_back(voices[static_cast<std::size_t>(index)]);
  }
  voices.swap(kept);
}
} // namespace

bool BuildChordFrames(const KeyMatrix& matrix, const ChordSettings& settings,
  std::vector<ChordFrame>& frames, std::string& error)
{
  frames.clear();
  if (matrix.rays < 1 || matrix.columns < 1 ||
    matrix.keys.size() != static_cast<std::size_t>(matrix.rays) * matrix.columns)
  {
    std::ostringstream s;
    s << "the sound matrix is malformed: " << matrix.rays << " rays x " << matrix.columns
      << " columns but " << matrix.keys.size() << " keys";
    error = s.str();
    return false;
  }
  if (settings.voiceLimit < 0)
  {
    error = "voice limit " + std::to_string(settings.voiceLimit) + " is negative (0: no limit)";
    return false;
  }
  std::vector<int> chosen;
  if (!ChosenRays(settings, matrix.rays, chosen, error))
  {
    return false;
  }
  frames.resize(static_cast<std::size_t>(matrix.columns));
  for (int c = 0; c < matrix.columns; ++c)
  {
    ChordFrame& frame = frames[static_cast<std::size_t>(c)];
    frame.column = c;
    for (int r : chosen)
    {
      const int key = matrix.At(r, c);
      if (key == SilentKey)
      {
        continue;
      }
      if (key < 0 || key > 127)
      {
        error = "key " + std::to_string(key) + " of ray " + std::to_string(r) + " at column " +
          std::to_string(c) + " is not a MIDI key (0 to 127, or -1 for silence)";
        frames.clear();
        return false;
      }
      const bool doubled = std::any_of(frame.voices.begin(), frame.voices.end(),
        [key](const ChordVoice& v) { return v.key == key; });
      if (!doubled)
      {
        frame.voices.push_back({ r, key });
      }
    }
    ApplyVoiceLimit(frame.voices, settings.voiceLimit, settings.priority);
    std::sort(frame.voices.begin(), frame.voices.end(),
      [](const ChordVoice& a, const ChordVoice& b) { return a.key < b.key; });
  }
  return true;
}

std::vector<ChordNote> ChordNotes(const std::vector<ChordFrame>& frames, bool hold)
{
  std::vector<ChordNote> notes;
  int maxRay = -1;
  for (const ChordFrame& f : frames)
  {
    for (const ChordVoice& v : f.voices)
    {
      maxRay = std::max(maxRay, v.ray);
    }
  }
  // open[r]: the note of ray r that reaches the previous frame, or -1.
  std::vector<int> open(static_cast<std::size_t>(maxRay + 1), -1);
  std::vector<int> nextOpen(open.size(), -1);
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    const ChordFrame& f = frames[i];
    std::fill(nextOpen.begin(), nextOpen.end(), -1);
    for (const ChordVoice& v : f.voices)
    {
      const int o = open[static_cast<std::size_t>(v.ray)];
      if (hold && o >= 0 && notes[static_cast<std::size_t>(o)].key == v.key &&
        notes[static_cast<std::size_t>(o)].firstColumn + notes[static_cast<std::size_t>(o)].columns == f.column)
      {
        ++notes[static_cast<std::size_t>(o)].columns;
        nextOpen[static_cast<std::size_t>(v.ray)] = o;
      }
      else
      {
        notes.push_back({ v.ray, v.key, f.column, 1 });
        nextOpen[static_cast<std::size_t>(v.ray)] = static_cast<int>(notes.size()) - 1;
      }
    }
    open.swap(nextOpen);
  }
  // Notes were appended frame by frame (first column ascending); order each frame's by ray.
  std::stable_sort(notes.begin(), notes.end(), [](const ChordNote& a, const ChordNote& b)
    { return a.firstColumn != b.firstColumn ? a.firstColumn < b.firstColumn : a.ray < b.ray; });
  return notes;
}

std::vector<Mode> ChordModes(
  const std::vector<ChordNote>& notes, const ChordTiming& timing, const std::vector<int>& degreeKeys)
{
  std::vector<Mode> modes;
  modes.reserve(notes.size());
  const double v = timing.columnSeconds > 0.0 ? timing.columnDistance / timing.columnSeconds : 1.0;
  for (const ChordNote& n : notes)
  {
    Mode m;
    m.distance = n.firstColumn * timing.columnDistance;
    m.length = n.columns * timing.columnDistance;
    const auto degree = std::find(degreeKeys.begin(), degreeKeys.end(), n.key);
    m.degree = degree == degreeKeys.end() ? SilentDegree : static_cast<int>(degree - degreeKeys.begin());
    m.key = n.key;
    m.frequency = KeyToFrequency(n.key, timing.a4Hz);
    m.onset = n.firstColumn * timing.columnSeconds;
    m.duration = n.columns * timing.columnSeconds;
    m.durationDistance = m.length;
    m.distancePerSecond = v;
    m.amplitude = timing.amplitude;
    modes.push_back(m);
  }
  return modes;
}

int SoundingFrames(const std::vector<ChordFrame>& frames)
{
  return static_cast<int>(std::count_if(
    frames.begin(), frames.end(), [](const ChordFrame& f) { return !f.voices.empty(); }));
}

} // namespace sonicvolume
