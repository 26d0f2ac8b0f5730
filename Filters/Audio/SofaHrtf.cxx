// SonicVolume audio: HRTFs read from SOFA files through libmysofa (SofaHrtf.h).
#include "SofaHrtf.h"

#include <mysofa.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>

namespace sonicvolume
{
namespace
{
std::string SofaErrorText(int err)
{
  switch (err)
  {
    case MYSOFA_INTERNAL_ERROR:
      return "libmysofa internal error";
    case MYSOFA_INVALID_FORMAT:
      return "not a valid SOFA (HDF5/netCDF-4) file (MYSOFA_INVALID_FORMAT)";
    case MYSOFA_UNSUPPORTED_FORMAT:
      return "a SOFA variant libmysofa does not support (MYSOFA_UNSUPPORTED_FORMAT)";
    case MYSOFA_NO_MEMORY:
      return "out of memory (MYSOFA_NO_MEMORY)";
    case MYSOFA_READ_ERROR:
      return "read error, the file may be truncated (MYSOFA_READ_ERROR)";
    case MYSOFA_INVALID_ATTRIBUTES:
      return "invalid SOFA attributes (MYSOFA_INVALID_ATTRIBUTES)";
    case MYSOFA_INVALID_DIMENSIONS:
      return "invalid SOFA dimensions (MYSOFA_INVALID_DIMENSIONS)";
    case MYSOFA_INVALID_DIMENSION_LIST:
      return "invalid SOFA dimension list (MYSOFA_INVALID_DIMENSION_LIST)";
    case MYSOFA_INVALID_COORDINATE_TYPE:
      return "invalid coordinate type (MYSOFA_INVALID_COORDINATE_TYPE)";
    case MYSOFA_ONLY_EMITTER_WITH_ECI_SUPPORTED:
      return "only emitters with ECI dimensions are supported";
    case MYSOFA_ONLY_DELAYS_WITH_IR_OR_MR_SUPPORTED:
      return "only delays with IR or MR dimensions are supported";
    case MYSOFA_ONLY_THE_SAME_SAMPLING_RATE_SUPPORTED:
      return "all measurements must share one sampling rate";
    case MYSOFA_RECEIVERS_WITH_RCI_SUPPORTED:
      return "only receivers with RCI dimensions are supported";
    case MYSOFA_RECEIVERS_WITH_CARTESIAN_SUPPORTED:
      return "only receivers in Cartesian coordinates are supported";
    case MYSOFA_INVALID_RECEIVER_POSITIONS:
      return "invalid receiver (ear) positions";
    case MYSOFA_ONLY_SOURCES_WITH_MC_SUPPORTED:
      return "only sources with MC dimensions are supported";
    default:
      break;
  }
  if (err > 0 && err < MYSOFA_INVALID_FORMAT)
  {
    return std::strerror(err); // libmysofa passes errno through for file errors
  }
  return "libmysofa error " + std::to_string(err);
}

// One opened SOFA file. libmysofa writes a scratch buffer inside the handle on every lookup,
// so lookups are serialised by a per-handle lock.
class SofaHrtf final : public HrtfSource
{
public:
  SofaHrtf(MYSOFA_EASY* easy, int length, double rate, std::string path)
    : Easy(easy)
    , TapCount(length)
    , Rate(rate)
    , Path(std::move(path))
    , ScratchLeft(static_cast<size_t>(length))
    , ScratchRight(static_cast<size_t>(length))
  {
    // Room for the largest Data.Delay of the file (SOFA stores delays in samples).
    const MYSOFA_HRTF* h = easy->hrtf;
    double maxDelay = 0.0;
    for (unsigned i = 0; i < h->DataDelay.elements; ++i)
    {
      if (std::isfinite(h->DataDelay.values[i]))
      {
        maxDelay = std::max(maxDelay, static_cast<double>(h->DataDelay.values[i]));
      }
    }
    const double fileRate = h->DataSamplingRate.elements > 0 ? h->DataSamplingRate.values[0] : rate;
    this->DelayRoom = static_cast<int>(std::ceil(maxDelay / std::max(1.0, fileRate) * rate)) + 1;
    if (maxDelay == 0.0)
    {
      this->DelayRoom = 0;
    }
    if (h->SourcePosition.elements >= 3)
    {
      const float* p = h->SourcePosition.values; // Cartesian after mysofa_open
      this->Distance = std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]);
    }
  }
  ~SofaHrtf() override { mysofa_close(this->Easy); }

  double SampleRate() const override { return this->Rate; }
  int FilterLength() const override { return this->TapCount + this->DelayRoom; }
  double MeasurementDistance() const override { return this->Distance; }
  std::string Description() const override
  {
    std::ostringstream s;
    s << "SOFA " << this->Path << " (" << this->TapCount << " taps at " << this->Rate << " Hz)";
    return s.str();
  }

  void GetFilter(const double dir[3], float* left, float* right) const override
  {
    double d[3];
    SafeDirection(dir, d);
    float delayLeft = 0.0f, delayRight = 0.0f;
    std::lock_guard<std::mutex> lock(this->Lock);
    mysofa_getfilter_float(this->Easy, static_cast<float>(d[0]), static_cast<float>(d[1]),
      static_cast<float>(d[2]), this->ScratchLeft.data(), this->ScratchRight.data(), &delayLeft,
      &delayRight);
    this->Place(this->ScratchLeft, delayLeft, left);
    this->Place(this->ScratchRight, delayRight, right);
  }

private:
  // Copies the taps after the (whole-sample) delay, in seconds; NaN taps become silence.
  void Place(const std::vector<float>& taps, float delaySeconds, float* out) const
  {
    const int total = this->FilterLength();
    std::fill(out, out + total, 0.0f);
    int shift = 0;
    if (this->DelayRoom > 0 && std::isfinite(delaySeconds))
    {
      shift = std::clamp(static_cast<int>(std::lround(delaySeconds * this->Rate)), 0, this->DelayRoom);
    }
    for (int i = 0; i < this->TapCount; ++i)
    {
      out[i + shift] = std::isfinite(taps[i]) ? taps[i] : 0.0f;
    }
  }

  MYSOFA_EASY* Easy;
  int TapCount;
  int DelayRoom = 0;
  double Rate;
  double Distance = 0.0;
  std::string Path;
  mutable std::mutex Lock;
  mutable std::vector<float> ScratchLeft, ScratchRight;
};

// The process-wide cache of opened files.
using CacheKey = std::tuple<std::string, std::uintmax_t, long long, double>;
std::mutex CacheMutex;
std::map<CacheKey, std::shared_ptr<const HrtfSource>>& Cache()
{
  static std::map<CacheKey, std::shared_ptr<const HrtfSource>> cache;
  return cache;
}
int OpenCount = 0;
} // namespace

namespace
{
// mysofa_open on its own thread, waited for at most `seconds`. libmysofa 1.3 loops forever on
// some malformed files (Testing/Fuzz/reproducers/sofa-libmysofa-hang.sofa): rather than hang
// ParaView, the caller gets an error and the thread is left to finish (or spin) on its own,
// closing whatever it eventually opens.
struct PendingOpen
{
  std::mutex Mutex;
  std::condition_variable Done;
  bool Finished = false;
  bool Abandoned = false;
  MYSOFA_EASY* Easy = nullptr;
  int Length = 0;
  int Error = 0;
};

double SofaOpenTimeout()
{
  const char* text = std::getenv("SONICVOLUME_SOFA_TIMEOUT"); // seconds; tests shorten it
  const double seconds = text ? std::atof(text) : 0.0;
  return seconds > 0.0 ? seconds : 20.0;
}

MYSOFA_EASY* OpenWithTimeout(
  const std::string& path, float rate, int& length, int& err, double seconds, bool& timedOut)
{
  auto pending = std::make_shared<PendingOpen>();
  std::thread([pending, path, rate]() {
    int n = 0, e = 0;
    MYSOFA_EASY* easy = mysofa_open(path.c_str(), rate, &n, &e);
    std::lock_guard<std::mutex> lock(pending->Mutex);
    if (pending->Abandoned)
    {
      if (easy)
      {
        mysofa_close(easy);
      }
      return;
    }
    pending->Easy = easy;
    pending->Length = n;
    pending->Error = e;
    pending->Finished = true;
    pending->Done.notify_one();
  }).detach();
  std::unique_lock<std::mutex> lock(pending->Mutex);
  timedOut = !pending->Done.wait_for(lock, std::chrono::duration<double>(seconds),
    [&pending] { return pending->Finished; });
  if (timedOut)
  {
    pending->Abandoned = true;
    return nullptr;
  }
  length = pending->Length;
  err = pending->Error;
  return pending->Easy;
}
} // namespace

std::shared_ptr<const HrtfSource> OpenSofaHrtf(
  const std::string& path, double sampleRate, std::string& error)
{
  namespace fs = std::filesystem;
  if (!(sampleRate >= 8000.0 && sampleRate <= 384000.0))
  {
    error = "HRTF sample rate " + std::to_string(sampleRate) + " Hz is outside [8000, 384000]";
    return nullptr;
  }
  if (path.empty())
  {
    error = "no HRTF (SOFA) file given";
    return nullptr;
  }
  std::error_code ec;
  const fs::path canonical = fs::canonical(fs::path(path), ec);
  if (ec)
  {
    error = "cannot open HRTF file '" + path + "': " + ec.message();
    return nullptr;
  }
  if (!fs::is_regular_file(canonical, ec))
  {
    error = "HRTF file '" + path + "' is not a regular file";
    return nullptr;
  }
  const std::uintmax_t size = fs::file_size(canonical, ec);
  const auto mtime = fs::last_write_time(canonical, ec);
  const long long stamp = static_cast<long long>(mtime.time_since_epoch().count());
  const CacheKey key(canonical.string(), size, stamp, sampleRate);

  std::lock_guard<std::mutex> lock(CacheMutex);
  auto found = Cache().find(key);
  if (found != Cache().end())
  {
    return found->second;
  }
  int length = 0;
  int err = 0;
  ++OpenCount;
  bool timedOut = false;
  const double timeout = SofaOpenTimeout();
  MYSOFA_EASY* easy = OpenWithTimeout(
    canonical.string(), static_cast<float>(sampleRate), length, err, timeout, timedOut);
  if (timedOut)
  {
    std::ostringstream message;
    message << "libmysofa did not finish reading HRTF file '" << path << "' within " << timeout
            << " s: the file is malformed (libmysofa loops on some broken files); choose "
               "another SOFA file";
    error = message.str();
    return nullptr;
  }
  if (!easy || err != MYSOFA_OK)
  {
    if (easy)
    {
      mysofa_close(easy);
    }
    error = "cannot read HRTF file '" + path + "': " + SofaErrorText(err);
    return nullptr;
  }
  if (length <= 0 || !easy->hrtf || easy->hrtf->R != 2)
  {
    mysofa_close(easy);
    error = "HRTF file '" + path + "' does not hold two-ear impulse responses";
    return nullptr;
  }
  auto source = std::make_shared<SofaHrtf>(easy, length, sampleRate, canonical.string());
  // A file that changed (another size or modification time) replaces its older handles, so
  // the cache holds one version per file and rate however often the file is rewritten; users
  // of an old handle keep it alive until they let go.
  for (auto it = Cache().begin(); it != Cache().end();)
  {
    const bool stale = std::get<0>(it->first) == std::get<0>(key) &&
      (std::get<1>(it->first) != size || std::get<2>(it->first) != stamp);
    it = stale ? Cache().erase(it) : std::next(it);
  }
  Cache()[key] = source;
  return source;
}

int SofaOpenCount()
{
  std::lock_guard<std::mutex> lock(CacheMutex);
  return OpenCount;
}

} // namespace sonicvolume
