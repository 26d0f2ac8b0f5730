// libFuzzer target for the SOFA loading path: sonicvolume::OpenSofaHrtf (Filters/Core/Hrtf.h,
// libmysofa underneath) on arbitrary bytes, then GetFilter in a few directions. The API takes
// a path, so each input is written to one file in a private temporary folder (FuzzTempFile.h)
// and given a fresh modification time (OpenSofaHrtf caches handles by path, size, time and
// rate; with a new time no input can be answered from an earlier input's handle, and a
// changed file replaces its older handle, so the cache stays at one entry).
//
// Input: byte 0 selects the sample rate (mostly the seed's own 44.1 kHz, so libmysofa does not
// resample on every run; also 48 kHz, the [8 kHz, 384 kHz] ends and rates outside them, which
// must be refused), the rest is the file.
//
// Invariants: failure gives null and a message; success gives the asked rate, 1..2^20 taps
// per filter, a non-empty description and, for every direction (zero and non-finite ones
// included), finite taps. libmysofa itself is not built with the sanitizers; a crash inside it
// still fails, and names libmysofa in the stack.
//
// Seeds: corpus-sofa/ holds small SimpleFreeFieldHRIR files written by make_sofa_seed.c
// (netCDF-4); Debian's 1.1 MB MIT KEMAR file (/usr/share/libmysofa/default.sofa) can be added
// as a further corpus folder for long runs.
#include "FuzzTempFile.h"
#include "SofaHrtf.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>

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
} // namespace

// libmysofa 1.3.1 leaks a few allocations on some of its own error paths (malformed HDF5 found
// by this target: 482 bytes in 30 allocations, all allocated inside libmysofa.so); those are
// not ours to fix, so LeakSanitizer ignores leaks whose stack passes through libmysofa.
// Leaks anywhere else still fail.
extern "C" const char* __lsan_default_suppressions()
{
  return "leak:libmysofa.so\n";
}

// libmysofa 1.3.1 never returns from mysofa_open on some malformed files (reproducers/), and
// the smoke run finds such inputs from the seeds within seconds. OpenSofaHrtf gives up on them
// after SONICVOLUME_SOFA_TIMEOUT seconds (20 by default); here 1 s, well inside libFuzzer's
// 10 s per input, so that such an input is checked as what it is for a user (an error with a
// message) instead of failing the run as a libFuzzer timeout. The abandoned libmysofa thread
// spins until the process ends; a smoke run is short enough for that.
extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  ::setenv("SONICVOLUME_SOFA_TIMEOUT", "1", 0); // an explicit setting wins
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  static const double rates[] = { 44100.0, 44100.0, 44100.0, 44100.0, 48000.0, 8000.0,
    384000.0, 7999.0, 384001.0, 0.0, -44100.0, std::numeric_limits<double>::quiet_NaN() };
  const double rate = rates[data[0] % (sizeof rates / sizeof rates[0])];
  const std::string path = sonicvolume_fuzz::WriteTemp("in.sofa", data + 1, size - 1);
  static long long stamp = 1000000000;
  const struct timespec times[2] = { { ++stamp, 0 }, { stamp, 0 } };
  Require(::utimensat(AT_FDCWD, path.c_str(), times, 0) == 0);

  std::string error;
  const std::shared_ptr<const HrtfSource> hrtf = OpenSofaHrtf(path, rate, error);
  if (!hrtf)
  {
    Require(!error.empty());
    return 0;
  }
  Require(rate >= 8000.0 && rate <= 384000.0);
  Require(hrtf->SampleRate() == rate);
  const int taps = hrtf->FilterLength();
  Require(taps >= 1 && taps <= (1 << 20));
  Require(!hrtf->Description().empty());
  std::vector<float> left(static_cast<std::size_t>(taps)), right(static_cast<std::size_t>(taps));
  const double inf = std::numeric_limits<double>::infinity();
  const double directions[][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { -1, -1, -1 }, { 0, 0, 0 }, { inf, 0, 0 }, { std::nan(""), 1, 0 }, { 1e-300, 0, 0 },
    { 1e300, 1e300, 0 } };
  for (const auto& dir : directions)
  {
    hrtf->GetFilter(dir, left.data(), right.data());
    for (int i = 0; i < taps; ++i)
    {
      Require(std::isfinite(left[i]) && std::isfinite(right[i]));
    }
  }
  return 0;
}
