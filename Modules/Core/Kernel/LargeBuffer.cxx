#include "LargeBuffer.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace geosketch
{
namespace
{
constexpr std::size_t HugePage = std::size_t(1) << 21;
}

void* allocateLarge(std::size_t bytes)
{
  if (bytes == 0)
    bytes = 1;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= HugePage)
  {
    const std::size_t rounded = (bytes + HugePage - 1) / HugePage * HugePage;
    if (void* p = std::aligned_alloc(HugePage, rounded))
    {
      madvise(p, rounded, MADV_HUGEPAGE); // (a hint: no huge pages is no error)
      return p;
    }
    throw std::bad_alloc();
  }
#endif
  if (void* p = std::malloc(bytes))
    return p;
  throw std::bad_alloc();
}

void releaseLarge(void* p) noexcept
{
  std::free(p);
}

bool keepFreedMemory()
{
#if defined(__GLIBC__)
  // (Setting the trim threshold turns glibc's moving mmap threshold off:
  // it is set too, to the largest glibc takes.)
  return mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1 && mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;
#else
  return false;
#endif
}
}
