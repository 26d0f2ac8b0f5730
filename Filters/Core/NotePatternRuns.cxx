// SonicVolume core: run-length encoding of key sequences and the gathering of rays from a key
// grid (RunLengthEncode, GatherRays; see NotePattern.h).
#include "NotePattern.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace sonicvolume
{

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

} // namespace sonicvolume
