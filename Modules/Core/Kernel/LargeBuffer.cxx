#include "LargeBuffer.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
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
}
