// SonicVolume core: matching a note pattern against run-length encoded keys, with optional
// bounds on each note's run length (NotePatternMatcher, MatchModeName; see NotePattern.h).
#include "NotePattern.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace sonicvolume
{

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
  this->BoundsValue.clear();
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

bool NotePatternMatcher::SetRunBounds(const std::vector<RunBounds>& bounds, std::string& error)
{
  if (!this->Configured)
  {
    error = "run-length bounds need a configured pattern";
    return false;
  }
  if (bounds.size() != this->Keys.size())
  {
    error = std::to_string(bounds.size()) + " run-length bounds for a pattern of " +
      std::to_string(this->Keys.size()) + " notes";
    return false;
  }
  bool any = false;
  for (std::size_t i = 0; i < bounds.size(); ++i)
  {
    const RunBounds& b = bounds[i];
    if (b.maximum == 0 || b.minimum > b.maximum)
    {
      error = "the run-length bounds of note " + std::to_string(i + 1) + " (" +
        std::to_string(b.minimum) + " to " + std::to_string(b.maximum) +
        " samples) admit no run";
      return false;
    }
    any = any || b.Bounded();
  }
  this->BoundsValue.clear();
  if (any)
  {
    this->BoundsValue = bounds;
  }
  return true;
}

void NotePatternMatcher::Find(const int* keys, const std::size_t* lengths, std::size_t n,
  std::vector<RunMatch>& matches) const
{
  if (!this->Configured || n == 0)
  {
    return;
  }
  const std::size_t before = matches.size();
  this->FindKeys(keys, n, matches);
  if (!lengths || this->BoundsValue.empty())
  {
    return;
  }
  // The key matches whose runs also last within the bounds, in place.
  const RunBounds* bounds = this->BoundsValue.data();
  const auto within = [&](const RunMatch& m) {
    for (std::size_t r = m.beginRun; r < m.endRun; ++r)
    {
      if (!bounds[r - m.beginRun].Contains(lengths[r]))
      {
        return false;
      }
    }
    return true;
  };
  matches.erase(std::remove_if(matches.begin() + static_cast<std::ptrdiff_t>(before),
                  matches.end(), [&](const RunMatch& m) { return !within(m); }),
    matches.end());
}

void NotePatternMatcher::FindKeys(const int* keys, std::size_t n, std::vector<RunMatch>& matches) const
{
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
