// SonicVolume core: note patterns as text (ParseNoteName, ParseNotePattern with run-length
// bounds, KeysToString, KeysToNoteNames, CollapseRepeatedKeys, RunBoundsToString; see
// NotePattern.h). Run-length encoding is in
// NotePatternRuns.cxx, the matcher in NotePatternMatch.cxx.
#include "NotePattern.h"

#include "ScaleMapping.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>

namespace sonicvolume
{

namespace
{

// A token for a message: printable ASCII kept, other bytes as \xNN, long tokens cut.
std::string Quote(const std::string& token)
{
  const std::size_t maxShown = 32;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < maxShown; ++i)
  {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7F)
    {
      out += static_cast<char>(c);
    }
    else
    {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02X", c);
      out += buf;
    }
  }
  if (token.size() > maxShown)
  {
    out += "...";
  }
  return out + "'";
}

bool IsSeparator(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f' || c == ',' ||
    c == ';';
}

enum class NameError
{
  None,
  Unknown,
  NoOctave,
  Octave,
  MixedAccidentals,
  TooManyAccidentals,
  Range
};

// The note-name grammar: letter, accidentals, octave. On failure `detail` holds the octave or
// key for the message.
NameError ParseName(const std::string& t, int& key, long& detail)
{
  if (t.empty())
  {
    return NameError::Unknown;
  }
  static const int pitchClass[7] = { 9, 11, 0, 2, 4, 5, 7 }; // A B C D E F G
  const char letter = static_cast<char>(t[0] >= 'a' && t[0] <= 'z' ? t[0] - 'a' + 'A' : t[0]);
  if (letter < 'A' || letter > 'G')
  {
    return NameError::Unknown;
  }
  const int pc = pitchClass[letter - 'A'];
  std::size_t i = 1;
  int sharps = 0;
  int flats = 0;
  for (;;)
  {
    if (i < t.size() && t[i] == '#')
    {
      ++sharps;
      ++i;
    }
    else if (i < t.size() && t[i] == 'x')
    {
      sharps += 2;
      ++i;
    }
    else if (i < t.size() && t[i] == 'b')
    {
      ++flats;
      ++i;
    }
    else if (t.compare(i, 3, "\xE2\x99\xAF") == 0) // U+266F MUSIC SHARP SIGN
    {
      ++sharps;
      i += 3;
    }
    else if (t.compare(i, 3, "\xE2\x99\xAD") == 0) // U+266D MUSIC FLAT SIGN
    {
      ++flats;
      i += 3;
    }
    else
    {
      break;
    }
    if (sharps > 4 || flats > 4)
    {
      return NameError::TooManyAccidentals;
    }
  }
  if (sharps > 0 && flats > 0)
  {
    return NameError::MixedAccidentals;
  }
  if (i == t.size())
  {
    return NameError::NoOctave;
  }
  bool negative = false;
  if (t[i] == '-')
  {
    negative = true;
    ++i;
  }
  if (i == t.size())
  {
    return NameError::Unknown;
  }
  long octave = 0;
  for (; i < t.size(); ++i)
  {
    if (t[i] < '0' || t[i] > '9')
    {
      return NameError::Unknown;
    }
    octave = std::min(octave * 10 + (t[i] - '0'), 1000000L); // saturate: no overflow
  }
  if (negative)
  {
    octave = -octave;
  }
  if (octave < -1 || octave > 9)
  {
    detail = octave;
    return NameError::Octave;
  }
  const long k = 12 * (octave + 1) + pc + sharps - flats;
  if (k < 0 || k > 127)
  {
    detail = k;
    return NameError::Range;
  }
  key = static_cast<int>(k);
  return NameError::None;
}

// "-?[0-9]+": a MIDI key number (saturated, so a huge number stays out of range).
bool ParseNumber(const std::string& t, long& value)
{
  std::size_t i = 0;
  bool negative = false;
  if (i < t.size() && t[i] == '-')
  {
    negative = true;
    ++i;
  }
  if (i == t.size())
  {
    return false;
  }
  value = 0;
  for (; i < t.size(); ++i)
  {
    if (t[i] < '0' || t[i] > '9')
    {
      return false;
    }
    value = std::min(value * 10 + (t[i] - '0'), 1000000000L);
  }
  if (negative)
  {
    value = -value;
  }
  return true;
}

const char* const BoundsHint = "write C4{4} (exactly 4 samples), C4{5,} (at least 5), "
                               "C4{,2} (at most 2) or C4{3,8}";

// One bound of "{...}": digits, spaces around them allowed. False with the reason.
bool ParseBound(std::string t, std::size_t& value, std::string& why)
{
  const std::size_t first = t.find_first_not_of(" \t");
  const std::size_t last = t.find_last_not_of(" \t");
  t = first == std::string::npos ? std::string() : t.substr(first, last - first + 1);
  if (!t.empty() && t[0] == '-' && t.size() > 1 &&
    t.find_first_not_of("0123456789", 1) == std::string::npos)
  {
    why = "the bound " + Quote(t) + " is negative: bounds count samples";
    return false;
  }
  if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos)
  {
    why = "the bound " + Quote(t) + " is not a number of samples";
    return false;
  }
  value = 0;
  for (char c : t)
  {
    value = std::min<std::size_t>(value * 10 + static_cast<std::size_t>(c - '0'), MaximumRunBound + 1);
  }
  if (value > MaximumRunBound)
  {
    why = "the bound " + Quote(t) + " is above " + std::to_string(MaximumRunBound) +
      " samples (the largest scan)";
    return false;
  }
  return true;
}

// The text between the braces: "k", "k,", ",k" or "j,k". False with the reason.
bool ParseBounds(const std::string& inside, RunBounds& bounds, std::string& why)
{
  bounds = RunBounds();
  const std::size_t comma = inside.find(',');
  if (inside.find_first_not_of(" \t,") == std::string::npos)
  {
    why = "give at least one bound";
    return false;
  }
  if (comma != std::string::npos && inside.find(',', comma + 1) != std::string::npos)
  {
    why = "give at most two bounds, separated by one comma";
    return false;
  }
  const auto blank = [](const std::string& t) {
    return t.find_first_not_of(" \t") == std::string::npos;
  };
  std::size_t value = 0;
  if (comma == std::string::npos)
  {
    if (!ParseBound(inside, value, why))
    {
      return false;
    }
    bounds.minimum = value;
    bounds.maximum = value;
  }
  else
  {
    const std::string lo = inside.substr(0, comma);
    const std::string hi = inside.substr(comma + 1);
    if (!blank(lo))
    {
      if (!ParseBound(lo, value, why))
      {
        return false;
      }
      bounds.minimum = value;
    }
    if (!blank(hi))
    {
      if (!ParseBound(hi, value, why))
      {
        return false;
      }
      bounds.maximum = value;
    }
  }
  if (bounds.maximum == 0)
  {
    why = "a run lasts at least 1 sample, so a maximum of 0 never matches";
    return false;
  }
  if (bounds.minimum > bounds.maximum)
  {
    why = "the minimum " + std::to_string(bounds.minimum) + " exceeds the maximum " +
      std::to_string(bounds.maximum);
    return false;
  }
  bounds.minimum = std::max<std::size_t>(bounds.minimum, 1); // "at least 0": no lower bound
  return true;
}

const char* const PatternHint =
  "expected a note name in scientific pitch notation such as C4, Bb3 or F#2, or a MIDI key 0..127";

} // namespace

bool ParseNoteName(const std::string& token, int& key, std::string& reason)
{
  long detail = 0;
  switch (ParseName(token, key, detail))
  {
    case NameError::None:
      return true;
    case NameError::Unknown:
      reason = "unknown note " + Quote(token);
      return false;
    case NameError::NoOctave:
      reason = "note " + Quote(token) + " has no octave";
      return false;
    case NameError::Octave:
      reason = "note " + Quote(token) + " has octave " + std::to_string(detail) +
        ", outside -1..9";
      return false;
    case NameError::MixedAccidentals:
      reason = "note " + Quote(token) + " mixes sharps and flats";
      return false;
    case NameError::TooManyAccidentals:
      reason = "note " + Quote(token) + " has more than 4 accidentals";
      return false;
    case NameError::Range:
      reason = "note " + Quote(token) + " is MIDI key " + std::to_string(detail) +
        ", outside 0..127";
      return false;
  }
  reason = "unknown note " + Quote(token);
  return false;
}

bool ParseNotePattern(const std::string& text, std::vector<int>& keys, std::string& error)
{
  std::vector<RunBounds> bounds;
  return ParseNotePattern(text, keys, bounds, error);
}

bool ParseNotePattern(const std::string& text, std::vector<int>& keys,
  std::vector<RunBounds>& bounds, std::string& error)
{
  keys.clear();
  bounds.clear();
  std::size_t tokenIndex = 0;
  std::size_t characters = 0; // code points before position i (for the message)
  std::size_t i = 0;
  const auto advance = [&](std::size_t to) {
    for (; i < to; ++i)
    {
      if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) // not a UTF-8 continuation
      {
        ++characters;
      }
    }
  };
  while (i < text.size())
  {
    if (IsSeparator(text[i]))
    {
      advance(i + 1);
      continue;
    }
    // A token ends at a separator outside braces: "C4{3, 8}" is one token.
    std::size_t end = i;
    bool braced = false;
    while (end < text.size() && (braced || !IsSeparator(text[end])))
    {
      braced = text[end] == '{' ? true : text[end] == '}' ? false : braced;
      ++end;
    }
    const std::string whole = text.substr(i, end - i);
    ++tokenIndex;
    const std::string where =
      " at token " + std::to_string(tokenIndex) + " (character " + std::to_string(characters + 1) + ")";
    const std::size_t open = whole.find('{');
    const std::string token = whole.substr(0, open);
    RunBounds noteBounds;
    if (open != std::string::npos)
    {
      const std::size_t close = whole.find('}', open);
      std::string why;
      if (close == std::string::npos)
      {
        why = "the '{' has no closing '}'";
      }
      else if (close + 1 != whole.size())
      {
        why = "unexpected " + Quote(whole.substr(close + 1)) + " after the '}'";
      }
      else if (token.empty())
      {
        why = "they follow no note";
      }
      else
      {
        ParseBounds(whole.substr(open + 1, close - open - 1), noteBounds, why);
      }
      if (!why.empty())
      {
        error = "run-length bounds " + Quote(whole.substr(open)) + " of " + Quote(whole) + where +
          ": " + why + " (" + BoundsHint + ")";
        keys.clear();
        bounds.clear();
        return false;
      }
    }
    long number = 0;
    int key = 0;
    long detail = 0;
    if (ParseNumber(token, number))
    {
      if (number <= -1000000000L || number >= 1000000000L)
      {
        // ParseNumber saturates: name the token, not the saturated value.
        error = "the number " + Quote(token) + where + " is out of range 0..127 (a MIDI key)";
        keys.clear();
        bounds.clear();
        return false;
      }
      if (number < 0 || number > 127)
      {
        error = "MIDI key " + std::to_string(number) + where + " is outside 0..127";
        keys.clear();
        bounds.clear();
        return false;
      }
      keys.push_back(static_cast<int>(number));
      bounds.push_back(noteBounds);
    }
    else
    {
      const NameError result = ParseName(token, key, detail);
      switch (result)
      {
        case NameError::None:
          keys.push_back(key);
          bounds.push_back(noteBounds);
          break;
        case NameError::Unknown:
          error = "unknown note " + Quote(token) + where + " (" + PatternHint + ")";
          break;
        case NameError::NoOctave:
          error = "note " + Quote(token) + where +
            " has no octave: write it in scientific pitch notation, e.g. '" + token.substr(0, 8) +
            "4' (C4 is middle C, MIDI key 60)";
          break;
        case NameError::Octave:
          error = "note " + Quote(token) + where + " has octave " + std::to_string(detail) +
            ", outside -1..9";
          break;
        case NameError::MixedAccidentals:
          error = "note " + Quote(token) + where + " mixes sharps and flats";
          break;
        case NameError::TooManyAccidentals:
          error = "note " + Quote(token) + where + " has more than 4 accidentals";
          break;
        case NameError::Range:
          error = "note " + Quote(token) + where + " is MIDI key " + std::to_string(detail) +
            ", outside 0..127";
          break;
      }
      if (result != NameError::None)
      {
        keys.clear();
        bounds.clear();
        return false;
      }
    }
    advance(end);
  }
  if (keys.empty())
  {
    error = "the pattern is empty: give note names such as 'C4 E4 G4' or MIDI keys such as "
            "'60 64 67'";
    return false;
  }
  return true;
}

std::string KeysToString(const std::vector<int>& keys)
{
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    if (i > 0)
    {
      out += ' ';
    }
    out += std::to_string(keys[i]);
  }
  return out;
}

std::string KeysToNoteNames(const std::vector<int>& keys)
{
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    if (i > 0)
    {
      out += ' ';
    }
    out += KeyName(keys[i]);
  }
  return out;
}

std::size_t CollapseRepeatedKeys(std::vector<int>& keys)
{
  const std::size_t before = keys.size();
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return before - keys.size();
}

std::size_t CollapseRepeatedKeys(std::vector<int>& keys, std::vector<RunBounds>& bounds)
{
  if (bounds.empty())
  {
    return CollapseRepeatedKeys(keys);
  }
  const auto add = [](std::size_t a, std::size_t b) {
    return (a == RunBounds::NoMaximum || b == RunBounds::NoMaximum) ? RunBounds::NoMaximum : a + b;
  };
  std::size_t kept = 0;
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    if (kept > 0 && keys[kept - 1] == keys[i])
    {
      if (!bounds[kept - 1].Bounded() && !bounds[i].Bounded())
      {
        continue; // unbounded notes stay one unbounded note, as without bounds
      }
      bounds[kept - 1].minimum = add(bounds[kept - 1].minimum, bounds[i].minimum);
      bounds[kept - 1].maximum = add(bounds[kept - 1].maximum, bounds[i].maximum);
      continue;
    }
    keys[kept] = keys[i];
    bounds[kept] = bounds[i];
    ++kept;
  }
  const std::size_t removed = keys.size() - kept;
  keys.resize(kept);
  bounds.resize(kept);
  return removed;
}

std::string RunBoundsToString(const RunBounds& b)
{
  if (!b.Bounded())
  {
    return std::string();
  }
  if (b.minimum == b.maximum)
  {
    return "{" + std::to_string(b.minimum) + "}";
  }
  return "{" + (b.minimum > 1 ? std::to_string(b.minimum) : std::string()) + "," +
    (b.maximum != RunBounds::NoMaximum ? std::to_string(b.maximum) : std::string()) + "}";
}

} // namespace sonicvolume
