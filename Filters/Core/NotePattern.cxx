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
  keys.clear();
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
    std::size_t end = i;
    while (end < text.size() && !IsSeparator(text[end]))
    {
      ++end;
    }
    const std::string token = text.substr(i, end - i);
    ++tokenIndex;
    const std::string where =
      " at token " + std::to_string(tokenIndex) + " (character " + std::to_string(characters + 1) + ")";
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
        return false;
      }
      if (number < 0 || number > 127)
      {
        error = "MIDI key " + std::to_string(number) + where + " is outside 0..127";
        keys.clear();
        return false;
      }
      keys.push_back(static_cast<int>(number));
    }
    else
    {
      const NameError result = ParseName(token, key, detail);
      switch (result)
      {
        case NameError::None:
          keys.push_back(key);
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

// ---------------------------------------------------------------------------------------------
// Run-length encoding

namespace
{
// End of the run of keys[begin] in keys[begin, n): the first index whose key differs.
std::size_t RunEnd(const int* keys, std::size_t begin, std::size_t n)
{
  const int key = keys[begin];
  std::size_t end = begin + 1;
  while (end < n && keys[end] == key)
  {
    ++end;
  }
  return end;
}

// The same for bytes, eight at a time: XOR with the key repeated in every byte leaves the
// first differing byte as the lowest non-zero byte (little-endian loads via memcpy).
std::size_t RunEnd(const std::int8_t* keys, std::size_t begin, std::size_t n)
{
  const std::uint8_t key = static_cast<std::uint8_t>(keys[begin]);
  const std::uint64_t repeated = 0x0101010101010101ull * key;
  std::size_t end = begin + 1;
  while (end + 8 <= n)
  {
    std::uint64_t word;
    std::memcpy(&word, keys + end, 8);
    const std::uint64_t diff = word ^ repeated;
    if (diff != 0)
    {
      return end + static_cast<std::size_t>(__builtin_ctzll(diff) / 8);
    }
    end += 8;
  }
  while (end < n && static_cast<std::uint8_t>(keys[end]) == key)
  {
    ++end;
  }
  return end;
}

template <typename KeyT>
void EncodeRuns(const KeyT* keys, std::size_t n, std::size_t minRun, std::vector<KeyRun>& runs)
{
  runs.clear();
  std::size_t begin = 0;
  while (begin < n)
  {
    const int key = keys[begin];
    const std::size_t end = RunEnd(keys, begin, n);
    if (end - begin >= minRun)
    {
      if (!runs.empty() && runs.back().key == key)
      {
        runs.back().end = end; // merged across dropped short runs
      }
      else
      {
        runs.push_back(KeyRun{ key, begin, end });
      }
    }
    begin = end;
  }
}
} // namespace

void RunLengthEncode(const int* keys, std::size_t n, std::size_t minRun, std::vector<KeyRun>& runs)
{
  EncodeRuns(keys, n, minRun, runs);
}

namespace
{
// Transposes an 8 x 8 byte matrix held as eight little-endian words (row k = x[k], column m
// = byte m): three rounds of swapping off-diagonal blocks of 4, 2 and 1 bytes.
inline void Transpose8x8(std::uint64_t x[8])
{
  for (int k = 0; k < 4; ++k)
  {
    const std::uint64_t t = ((x[k] >> 32) ^ x[k + 4]) & 0x00000000FFFFFFFFull;
    x[k] ^= t << 32;
    x[k + 4] ^= t;
  }
  for (int k : { 0, 1, 4, 5 })
  {
    const std::uint64_t t = ((x[k] >> 16) ^ x[k + 2]) & 0x0000FFFF0000FFFFull;
    x[k] ^= t << 16;
    x[k + 2] ^= t;
  }
  for (int k : { 0, 2, 4, 6 })
  {
    const std::uint64_t t = ((x[k] >> 8) ^ x[k + 1]) & 0x00FF00FF00FF00FFull;
    x[k] ^= t << 8;
    x[k + 1] ^= t;
  }
}
} // namespace

void GatherRays(const std::int8_t* grid, std::ptrdiff_t sampleStride, std::size_t samples,
  std::size_t rays, std::int8_t* out)
{
  const std::size_t fullRays = rays / 8 * 8;
  const std::size_t fullSamples = samples / 8 * 8;
  for (std::size_t j0 = 0; j0 < fullSamples; j0 += 8)
  {
    for (std::size_t r0 = 0; r0 < fullRays; r0 += 8)
    {
      std::uint64_t x[8];
      for (int k = 0; k < 8; ++k)
      {
        std::memcpy(&x[k], grid + static_cast<std::ptrdiff_t>(j0 + k) * sampleStride + r0, 8);
      }
      Transpose8x8(x);
      for (int m = 0; m < 8; ++m)
      {
        std::memcpy(out + (r0 + m) * samples + j0, &x[m], 8);
      }
    }
  }
  // The edges: rays past the last group of eight, and samples past the last eight.
  for (std::size_t j = 0; j < samples; ++j)
  {
    const std::int8_t* row = grid + static_cast<std::ptrdiff_t>(j) * sampleStride;
    for (std::size_t r = j < fullSamples ? fullRays : 0; r < rays; ++r)
    {
      out[r * samples + j] = row[r];
    }
  }
}

void RunLengthEncode(
  const std::int8_t* keys, std::size_t n, std::size_t minRun, std::vector<KeyRun>& runs)
{
  EncodeRuns(keys, n, minRun, runs);
}

// ---------------------------------------------------------------------------------------------
// Matching

const char* MatchModeName(MatchMode mode)
{
  switch (mode)
  {
    case MatchMode::Exact:
      return "Exact";
    case MatchMode::Transposed:
      return "Transposed";
  }
  return "Unknown";
}

bool NotePatternMatcher::Configure(
  const std::vector<int>& pattern, MatchMode mode, int tolerance, std::string& error)
{
  this->Configured = false;
  if (pattern.empty())
  {
    error = "the pattern is empty";
    return false;
  }
  for (std::size_t i = 0; i < pattern.size(); ++i)
  {
    if (!IsNoteKey(pattern[i]))
    {
      error = "pattern key " + std::to_string(pattern[i]) + " at position " +
        std::to_string(i + 1) + " is outside 0..127";
      return false;
    }
  }
  if (mode != MatchMode::Exact && mode != MatchMode::Transposed)
  {
    error = "unknown match mode " + std::to_string(static_cast<int>(mode));
    return false;
  }
  if (tolerance < 0 || tolerance > 127)
  {
    error = "tolerance " + std::to_string(tolerance) + " semitones is outside 0..127";
    return false;
  }
  this->Keys = pattern;
  this->ModeValue = mode;
  this->Tol = tolerance;
  this->Symbols.clear();
  if (mode == MatchMode::Exact)
  {
    this->Symbols = pattern;
  }
  else
  {
    for (std::size_t i = 1; i < pattern.size(); ++i)
    {
      this->Symbols.push_back(pattern[i] - pattern[i - 1]);
    }
  }
  const std::size_t s = this->Symbols.size();
  this->UseShiftAnd = tolerance > 0;
  this->Failure.assign(s, 0);
  this->Masks.clear();
  this->Words = 0;
  this->MaskLow = 0;
  this->MaskCount = 0;
  if (s > 0 && !this->UseShiftAnd)
  {
    // Prefix function: Failure[q] = length of the longest proper border of Symbols[0..q].
    std::size_t k = 0;
    for (std::size_t q = 1; q < s; ++q)
    {
      while (k > 0 && this->Symbols[q] != this->Symbols[k])
      {
        k = this->Failure[k - 1];
      }
      if (this->Symbols[q] == this->Symbols[k])
      {
        ++k;
      }
      this->Failure[q] = k;
    }
  }
  else if (s > 0)
  {
    const auto [lo, hi] = std::minmax_element(this->Symbols.begin(), this->Symbols.end());
    this->MaskLow = *lo - tolerance;
    this->MaskCount = *hi + tolerance - this->MaskLow + 1;
    this->Words = (s + 63) / 64;
    this->Masks.assign(static_cast<std::size_t>(this->MaskCount) * this->Words, 0);
    for (int c = 0; c < this->MaskCount; ++c)
    {
      const int symbol = this->MaskLow + c;
      std::uint64_t* mask = &this->Masks[static_cast<std::size_t>(c) * this->Words];
      for (std::size_t j = 0; j < s; ++j)
      {
        const int d = symbol - this->Symbols[j];
        if (d >= -tolerance && d <= tolerance)
        {
          mask[j / 64] |= std::uint64_t(1) << (j % 64);
        }
      }
    }
  }
  this->Configured = true;
  return true;
}

namespace
{
// The text the matcher sees: run keys (exact) or the intervals between neighbouring runs
// (transposed). Symbol i of a transposed text is run i+1 - run i. A symbol touching a "no
// note" run is a barrier: no match spans it.
struct SymbolText
{
  const int* Keys;
  std::size_t N;
  bool Intervals;

  std::size_t Size() const { return this->Intervals ? (this->N > 0 ? this->N - 1 : 0) : this->N; }
  bool Barrier(std::size_t i) const
  {
    return this->Intervals ? !(IsNoteKey(this->Keys[i]) && IsNoteKey(this->Keys[i + 1]))
                           : !IsNoteKey(this->Keys[i]);
  }
  int Symbol(std::size_t i) const
  {
    return this->Intervals ? this->Keys[i + 1] - this->Keys[i] : this->Keys[i];
  }
  // The runs [begin, end) of the match whose last symbol is symbol i, for s symbols.
  RunMatch Runs(std::size_t i, std::size_t s) const
  {
    const std::size_t first = i + 1 - s;
    return RunMatch{ first, i + 1 + (this->Intervals ? 1 : 0) };
  }
};
} // namespace

void NotePatternMatcher::Find(const int* keys, std::size_t n, std::vector<RunMatch>& matches) const
{
  if (!this->Configured || n == 0)
  {
    return;
  }
  if (this->Symbols.empty())
  {
    // A one-note transposed pattern: any note is that note transposed.
    for (std::size_t i = 0; i < n; ++i)
    {
      if (IsNoteKey(keys[i]))
      {
        matches.push_back(RunMatch{ i, i + 1 });
      }
    }
    return;
  }
  if (this->UseShiftAnd)
  {
    this->FindShiftAnd(keys, n, matches);
  }
  else
  {
    this->FindKmp(keys, n, matches);
  }
}

void NotePatternMatcher::FindKmp(const int* keys, std::size_t n, std::vector<RunMatch>& matches) const
{
  const SymbolText text{ keys, n, this->ModeValue == MatchMode::Transposed };
  const std::size_t s = this->Symbols.size();
  const std::size_t size = text.Size();
  std::size_t q = 0; // symbols of the pattern matched so far
  for (std::size_t i = 0; i < size; ++i)
  {
    if (text.Barrier(i))
    {
      q = 0;
      continue;
    }
    const int c = text.Symbol(i);
    while (q > 0 && this->Symbols[q] != c)
    {
      q = this->Failure[q - 1];
    }
    if (this->Symbols[q] == c)
    {
      ++q;
    }
    if (q == s)
    {
      matches.push_back(text.Runs(i, s));
      q = this->Failure[q - 1];
    }
  }
}

void NotePatternMatcher::FindShiftAnd(
  const int* keys, std::size_t n, std::vector<RunMatch>& matches) const
{
  const SymbolText text{ keys, n, this->ModeValue == MatchMode::Transposed };
  const std::size_t s = this->Symbols.size();
  const std::size_t size = text.Size();
  const std::size_t words = this->Words;
  const std::size_t lastWord = (s - 1) / 64;
  const std::uint64_t lastBit = std::uint64_t(1) << ((s - 1) % 64);
  const auto maskOf = [&](int c) -> const std::uint64_t* {
    const long index = static_cast<long>(c) - this->MaskLow;
    if (index < 0 || index >= this->MaskCount)
    {
      return nullptr;
    }
    return &this->Masks[static_cast<std::size_t>(index) * words];
  };
  if (words == 1)
  {
    std::uint64_t state = 0; // bit j: pattern symbols 0..j match ending at the current symbol
    for (std::size_t i = 0; i < size; ++i)
    {
      const std::uint64_t* mask = text.Barrier(i) ? nullptr : maskOf(text.Symbol(i));
      state = mask ? (((state << 1) | 1u) & mask[0]) : 0;
      if (state & lastBit)
      {
        matches.push_back(text.Runs(i, s));
      }
    }
    return;
  }
  std::vector<std::uint64_t> state(words, 0);
  for (std::size_t i = 0; i < size; ++i)
  {
    const std::uint64_t* mask = text.Barrier(i) ? nullptr : maskOf(text.Symbol(i));
    if (!mask)
    {
      std::fill(state.begin(), state.end(), 0);
      continue;
    }
    std::uint64_t carry = 1;
    for (std::size_t w = 0; w < words; ++w)
    {
      const std::uint64_t next = state[w] >> 63;
      state[w] = ((state[w] << 1) | carry) & mask[w];
      carry = next;
    }
    if (state[lastWord] & lastBit)
    {
      matches.push_back(text.Runs(i, s));
    }
  }
}

} // namespace sonicvolume
