#include "SonicLargeArrays.h"

#include <cstdlib>

#include <sys/mman.h>

namespace sonicvolume
{
namespace adapter
{

void* AllocateLarge(std::size_t bytes)
{
  constexpr std::size_t hugePage = std::size_t(2) << 20;
  if (bytes < 2 * hugePage)
  {
    return std::malloc(bytes);
  }
  if (bytes > static_cast<std::size_t>(-1) - hugePage)
  {
    return nullptr;
  }
  // aligned_alloc needs a size that is a multiple of the alignment.
  const std::size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
  void* memory = std::aligned_alloc(hugePage, rounded);
#ifdef MADV_HUGEPAGE
  if (memory)
  {
    // Advice only: without transparent huge pages the memory is still good.
    madvise(memory, rounded, MADV_HUGEPAGE);
  }
#endif
  return memory;
}

} // namespace adapter
} // namespace sonicvolume
