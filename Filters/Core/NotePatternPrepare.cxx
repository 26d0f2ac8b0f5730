// SonicVolume core: a query's pattern made ready to search (PreparePattern, with the notes'
// run-length bounds and Held At Least / At Most; PatternWithBounds, TooFewRunsWarning; see
// PatternScan.h).
#include "PatternScan.h"

#include <algorithm>
#include <sstream>

namespace sonicvolume
{

// ---- the pattern -----------------------------------------------------------------------------

namespace
{
// Held At Least / At Most (0: none) on every note without bounds of its own.
bool ApplyHeldBounds(
  const PatternQuerySettings& settings, std::vector<RunBounds>& bounds, std::string& error)
{
  const int least = settings.heldAtLeast;
  const int most = settings.heldAtMost;
  if (least < 0 || most < 0 || (most > 0 && least > most))
  {
    error = "Held At Least (" + std::to_string(least) + ") and Held At Most (" +
      std::to_string(most) + ") must be 0 (no bound) or a number of samples, the first no " +
      "larger than the second.";
    return false;
  }
  RunBounds held;
  held.minimum = static_cast<std::size_t>(std::max(1, least));
  held.maximum = most > 0 ? static_cast<std::size_t>(most) : RunBounds::NoMaximum;
  for (RunBounds& b : bounds)
  {
    if (!b.Bounded())
    {
      b = held;
    }
  }
  return true;
}
} // namespace

std::string PatternWithBounds(const std::vector<int>& keys, const std::vector<RunBounds>& bounds)
{
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    out += (i > 0 ? " " : "") + KeyName(keys[i]);
    if (i < bounds.size())
    {
      out += RunBoundsToString(bounds[i]);
    }
  }
  return out;
}

bool PreparePattern(const PatternQuerySettings& settings, PreparedPattern& pattern,
  std::vector<std::string>& warnings, std::string& error)
{
  std::vector<int>& keys = pattern.keys;
  keys.clear();
  std::vector<RunBounds> bounds;
  if (settings.fromMidiFile)
  {
    if (settings.file.empty())
    {
      error = "Pattern Source is MIDI File but no Pattern File is set.";
      return false;
    }
    if (!settings.fileReadable)
    {
      error = settings.fileError + ".";
      return false;
    }
    keys = settings.fileKeys;
    bounds.assign(keys.size(), RunBounds());
  }
  else if (!ParseNotePattern(settings.text, keys, bounds, error))
  {
    error += ".";
    return false;
  }
  if (!ApplyHeldBounds(settings, bounds, error))
  {
    return false;
  }
  if (settings.tolerance == 0)
  {
    const std::vector<int> given = keys;
    const std::vector<RunBounds> givenBounds = bounds;
    if (CollapseRepeatedKeys(keys, bounds) > 0)
    {
      warnings.push_back("the pattern repeats notes (" + PatternWithBounds(given, givenBounds) +
        "); neighbouring runs never share a key, so repeated notes were merged: searching for " +
        PatternWithBounds(keys, bounds) + ".");
    }
  }
  if (!pattern.matcher.Configure(keys, settings.mode, settings.tolerance, error) ||
    !pattern.matcher.SetRunBounds(bounds, error))
  {
    error += ".";
    return false;
  }
  if (keys.size() == 1 && settings.mode == MatchMode::Transposed && !pattern.matcher.HasRunBounds())
  {
    warnings.push_back("a one-note pattern in Transposed mode matches every run.");
  }
  pattern.minRun = static_cast<std::size_t>(std::max(1, settings.minimumRunLength));
  pattern.recordRunLengths = settings.reportRunLengths;
  return true;
}

std::string TooFewRunsWarning(std::size_t patternNotes, std::int64_t maximumRunsPerRay)
{
  if (maximumRunsPerRay >= static_cast<std::int64_t>(patternNotes))
  {
    return std::string();
  }
  std::ostringstream os;
  os << "the pattern has " << patternNotes << " notes but no ray has more than "
     << maximumRunsPerRay
     << " runs of one key: no match. Try a shorter pattern, a smaller Minimum Run Length or "
        "more octaves in the mapping.";
  return os.str();
}

} // namespace sonicvolume
