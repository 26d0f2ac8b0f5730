// libFuzzer target for the NotePattern core: the pattern parser, the Standard MIDI File
// reader, and (differentially) the run-length encoder and matchers against a naive
// reference. Built with clang++ -fsanitize=fuzzer,address,undefined (Testing/Fuzz/
// CMakeLists.txt); a crash, a sanitizer report or a broken invariant (__builtin_trap) fails.
//
// The first byte selects the target, the rest is its input:
//   0  pattern text       ParseNotePattern: success => keys non-empty, all 0..127, and the
//                         keys written back as numbers parse to the same keys; failure =>
//                         keys empty and a message. Run-length bounds ("C4{3,8}"): one per
//                         key, non-empty, and written back they parse to the same bounds.
//   1  .mid bytes         ReadMidiNoteKeys: success => keys non-empty, all 0..127.
//   2  keys and pattern   RunLengthEncode invariants; NotePatternMatcher::Find equals the
//                         naive matcher for both modes and the tolerance encoded in the input.
//   3  one note name      ParseNoteName: success => 0..127 and KeyName round trip.
#include "MidiFileReader.h"
#include "NotePattern.h"
#include "ScaleMapping.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

using namespace sonicvolume;

namespace
{
void Require(bool condition)
{
  if (!condition)
  {
    __builtin_trap();
  }
}

void FuzzPattern(const std::string& text)
{
  std::vector<int> keys = { 1 };
  std::string error;
  if (ParseNotePattern(text, keys, error))
  {
    Require(!keys.empty());
    for (int k : keys)
    {
      Require(IsNoteKey(k));
    }
    std::vector<int> again;
    Require(ParseNotePattern(KeysToString(keys), again, error));
    Require(again == keys);
    Require(ParseNotePattern(KeysToNoteNames(keys), again, error));
    Require(again == keys);
  }
  else
  {
    Require(keys.empty());
    Require(!error.empty());
  }
  // Run-length bounds: one per key, never empty, and written back they parse the same.
  std::vector<RunBounds> bounds;
  std::string boundsError;
  if (ParseNotePattern(text, keys, bounds, boundsError))
  {
    Require(bounds.size() == keys.size());
    std::string written;
    for (std::size_t i = 0; i < keys.size(); ++i)
    {
      Require(bounds[i].minimum >= 1 && bounds[i].minimum <= bounds[i].maximum);
      written += std::to_string(keys[i]) + RunBoundsToString(bounds[i]) + " ";
    }
    std::vector<int> againKeys;
    std::vector<RunBounds> againBounds;
    Require(ParseNotePattern(written, againKeys, againBounds, boundsError));
    Require(againKeys == keys && againBounds == bounds);
  }
  else
  {
    Require(keys.empty() && bounds.empty() && !boundsError.empty());
  }
}

void FuzzMidi(const uint8_t* data, std::size_t size)
{
  std::vector<int> keys = { 1 };
  std::string error;
  if (ReadMidiNoteKeys(data, size, keys, error))
  {
    Require(!keys.empty());
    for (int k : keys)
    {
      Require(IsNoteKey(k));
    }
  }
  else
  {
    Require(keys.empty());
    Require(!error.empty());
  }
}

std::vector<RunMatch> Naive(
  const std::vector<int>& text, const std::vector<int>& pattern, MatchMode mode, int tolerance)
{
  std::vector<RunMatch> out;
  const std::size_t m = pattern.size();
  for (std::size_t b = 0; b + m <= text.size(); ++b)
  {
    bool ok = true;
    for (std::size_t j = 0; j < m && ok; ++j)
    {
      ok = IsNoteKey(text[b + j]);
      if (ok && mode == MatchMode::Exact)
        ok = std::abs(text[b + j] - pattern[j]) <= tolerance;
      if (ok && mode == MatchMode::Transposed && j > 0)
        ok = std::abs((text[b + j] - text[b + j - 1]) - (pattern[j] - pattern[j - 1])) <= tolerance;
    }
    if (ok)
      out.push_back(RunMatch{ b, b + m });
  }
  return out;
}

void FuzzMatch(const uint8_t* data, std::size_t size)
{
  if (size < 2)
  {
    return;
  }
  const int tolerance = data[0] % 4;
  const std::size_t minRun = (data[0] >> 2) % 4;
  // Patterns up to 135 notes, so the multi-word Shift-And is reached too.
  const std::size_t m = 1 + data[1] % 135;
  if (size < 2 + m)
  {
    return;
  }
  std::vector<int> pattern(m);
  for (std::size_t j = 0; j < m; ++j)
  {
    pattern[j] = 60 + data[2 + j] % 5; // a small alphabet: many matches
  }
  std::vector<int> samples;
  for (std::size_t i = 2 + m; i < size; ++i)
  {
    const uint8_t b = data[i];
    samples.push_back(b >= 250 ? (b == 255 ? -1 : 200) : 58 + b % 9);
  }
  std::vector<KeyRun> runs;
  RunLengthEncode(samples.data(), samples.size(), minRun, runs);
  std::vector<int> runKeys;
  for (std::size_t r = 0; r < runs.size(); ++r)
  {
    const KeyRun& run = runs[r];
    Require(run.begin < run.end && run.end <= samples.size());
    Require(samples[run.begin] == run.key && samples[run.end - 1] == run.key);
    Require(run.Length() >= minRun);
    if (r > 0)
    {
      Require(runs[r - 1].end <= run.begin);
      Require(runs[r - 1].key != run.key);
    }
    runKeys.push_back(run.key);
  }
  for (MatchMode mode : { MatchMode::Exact, MatchMode::Transposed })
  {
    NotePatternMatcher matcher;
    std::string error;
    Require(matcher.Configure(pattern, mode, tolerance, error));
    std::vector<RunMatch> got;
    matcher.Find(runKeys, got);
    Require(got == Naive(runKeys, pattern, mode, tolerance));
  }
}

void FuzzName(const std::string& token)
{
  int key = -1;
  std::string reason;
  if (ParseNoteName(token, key, reason))
  {
    Require(IsNoteKey(key));
    int again = -1;
    Require(ParseNoteName(KeyName(key), again, reason) && again == key);
  }
  else
  {
    Require(!reason.empty());
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  const uint8_t* rest = data + 1;
  const std::size_t n = size - 1;
  switch (data[0] % 4)
  {
    case 0:
      FuzzPattern(std::string(reinterpret_cast<const char*>(rest), n));
      break;
    case 1:
      FuzzMidi(rest, n);
      break;
    case 2:
      FuzzMatch(rest, n);
      break;
    default:
      FuzzName(std::string(reinterpret_cast<const char*>(rest), n));
      break;
  }
  return 0;
}
