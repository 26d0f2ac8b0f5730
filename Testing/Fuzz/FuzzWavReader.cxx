// libFuzzer target for the WAV reader (sonicvolume::ReadWav, Filters/Core/AudioFormats.h),
// which takes a path: each input is written to a file in a private temporary folder
// (FuzzTempFile.h) and read back. Built with clang++ -fsanitize=fuzzer,address,undefined
// (Testing/Fuzz/CMakeLists.txt); a crash, a sanitizer report or a broken invariant
// (__builtin_trap) fails.
//
// Invariants:
//   - failure: a message, and the outputs untouched;
//   - success: at least one channel, all of one length, a positive rate, a known encoding,
//     no more sample bytes than the file holds, PCM16 samples in [-32768, 32767] / 32767;
//   - a successful read written again with WriteWav (same encoding and rate) reads back to
//     the same samples bit for bit (WriteWav rejects non-finite float samples and rates whose
//     byte rate overflows 32 bits with a message, and those files are not written again).
// The bytes are parsed by libsndfile since issue 13 (not instrumented); the wrapper is ours.
#include "AudioFormats.h"
#include "FuzzTempFile.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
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

bool SameBits(const std::vector<std::vector<float>>& a, const std::vector<std::vector<float>>& b)
{
  if (a.size() != b.size())
    return false;
  for (std::size_t c = 0; c < a.size(); ++c)
  {
    if (a[c].size() != b[c].size())
      return false;
    if (!a[c].empty() && std::memcmp(a[c].data(), b[c].data(), a[c].size() * sizeof(float)) != 0)
      return false;
  }
  return true;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  const std::string path = sonicvolume_fuzz::WriteTemp("in.wav", data, size);
  std::vector<std::vector<float>> channels = { { 7.0f } };
  int rate = -123;
  WavEncoding encoding = WavEncoding::PCM16;
  std::string error;
  if (!ReadWav(path, channels, rate, encoding, error))
  {
    Require(!error.empty());
    Require(channels.size() == 1 && channels[0].size() == 1 && channels[0][0] == 7.0f);
    Require(rate == -123);
    return 0;
  }
  Require(!channels.empty());
  Require(rate > 0);
  Require(encoding == WavEncoding::PCM16 || encoding == WavEncoding::Float32);
  const std::size_t frames = channels[0].size();
  const std::size_t bytesPerSample = encoding == WavEncoding::PCM16 ? 2 : 4;
  for (const auto& channel : channels)
  {
    Require(channel.size() == frames);
  }
  Require(frames * channels.size() * bytesPerSample <= size);
  bool finite = true;
  for (const auto& channel : channels)
  {
    for (float x : channel)
    {
      if (encoding == WavEncoding::PCM16)
      {
        Require(x >= -32768.0f / 32767.0f && x <= 1.0f);
      }
      finite = finite && std::isfinite(x);
    }
  }

  // Write it again and read that back: the same samples.
  const std::string again = sonicvolume_fuzz::TempDir() + "/again.wav";
  std::string writeError;
  if (!WriteWav(again, channels, rate, encoding, writeError))
  {
    Require(!writeError.empty());
    // Only non-finite float samples, a zero-length file, or a rate whose byte rate overflows
    // the 32-bit field may be refused (libsndfile reads files whose byte-rate field is
    // inconsistent; the writer refuses to write one).
    const bool byteRateOverflows =
      static_cast<std::uint64_t>(rate) * channels.size() * bytesPerSample > 0xFFFFFFFFull;
    Require(!finite || frames == 0 || byteRateOverflows);
    return 0;
  }
  std::vector<std::vector<float>> back;
  int rateBack = 0;
  WavEncoding encodingBack = WavEncoding::PCM16;
  Require(ReadWav(again, back, rateBack, encodingBack, error));
  Require(rateBack == rate && encodingBack == encoding);
  Require(SameBits(back, channels));
  return 0;
}
