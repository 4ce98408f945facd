#include "LargeBuffer.h"

#include <atomic>
#include <cstdlib>
#include <map>
#include <mutex>
#include <vector>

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

/// The large blocks freed since keepFreedMemory, by size, for the next
/// allocations (so a build repeated as the pen moves takes no page fresh
/// from the kernel: every fresh page is a fault, and a fresh huge page is
/// 2 MiB cleared). At most HeldLimit bytes are held; a block is reused for a
/// request of at least two thirds of its size.
class FreedBlocks
{
public:
  static constexpr std::size_t HeldLimit = std::size_t(4) << 30;

  void* take(std::size_t bytes)
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    const auto it = Blocks.lower_bound(bytes);
    if (it == Blocks.end() || it->first / 3 * 2 > bytes)
      return nullptr;
    void* p = it->second;
    Held -= it->first;
    Sizes[p] = it->first;
    Blocks.erase(it);
    return p;
  }
  /// The size of a block this cache handed out or was given (0: unknown).
  std::size_t sizeOf(void* p)
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    const auto it = Sizes.find(p);
    return it == Sizes.end() ? 0 : it->second;
  }
  void given(void* p, std::size_t bytes)
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    Sizes[p] = bytes;
  }
  /// Keeps p (of its recorded size) when there is room; false: free it.
  bool keep(void* p)
  {
    const std::lock_guard<std::mutex> lock(Mutex);
    const auto it = Sizes.find(p);
    if (it == Sizes.end())
      return false;
    const std::size_t bytes = it->second;
    Sizes.erase(it);
    if (!Enabled || Held + bytes > HeldLimit)
      return false;
    Blocks.emplace(bytes, p);
    Held += bytes;
    return true;
  }
  std::atomic<bool> Enabled{ false };

private:
  std::mutex Mutex;
  std::multimap<std::size_t, void*> Blocks; // freed, by size
  std::map<void*, std::size_t> Sizes;       // handed out, with their sizes
  std::size_t Held = 0;
};

FreedBlocks& freedBlocks()
{
  static FreedBlocks* blocks = new FreedBlocks; // (never destroyed: buffers may be freed at exit)
  return *blocks;
}
}

void* allocateLarge(std::size_t bytes)
{
  if (bytes == 0)
    bytes = 1;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= HugePage)
  {
    const std::size_t rounded = (bytes + HugePage - 1) / HugePage * HugePage;
    FreedBlocks& freed = freedBlocks();
    const bool keeping = freed.Enabled.load(std::memory_order_relaxed);
    try
    {
      if (keeping)
        if (void* p = freed.take(rounded))
          return p;
    }
    catch (...) // (no room to record it: a fresh block)
    {
    }
    if (void* p = std::aligned_alloc(HugePage, rounded))
    {
      madvise(p, rounded, MADV_HUGEPAGE); // (a hint: no huge pages is no error)
      try
      {
        if (keeping)
          freed.given(p, rounded);
      }
      catch (...) // (not recorded: freed as usual)
      {
      }
      return p;
    }
    throw std::bad_alloc();
  }
#endif
  if (void* p = std::malloc(bytes))
    return p;
  throw std::bad_alloc();
}

void releaseLarge(void* p, std::size_t bytes) noexcept
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (p && bytes >= HugePage && freedBlocks().Enabled.load(std::memory_order_relaxed))
  {
    try
    {
      if (freedBlocks().keep(p))
        return;
    }
    catch (...) // (no room to record it: freed)
    {
    }
  }
#endif
  (void)bytes;
  std::free(p);
}

void reserveMemory(std::size_t bytesPerThread, const ParallelFor& parallel)
{
  constexpr std::size_t Chunk = std::size_t(1) << 20; // (below glibc's mmap threshold: from the thread's arena)
  constexpr std::size_t Page = 4096;
  // (More items than threads, so that every thread takes some; each
  // thread reserves once, on its first.)
  parallel(64,
    [&](std::size_t begin, std::size_t end)
    {
      static thread_local bool reserved = false;
      if (reserved || begin == end)
        return;
      reserved = true;
      std::vector<char*> chunks;
      chunks.reserve((bytesPerThread + Chunk - 1) / Chunk);
      for (std::size_t taken = 0; taken < bytesPerThread; taken += Chunk)
      {
        char* p = static_cast<char*>(std::malloc(Chunk));
        if (!p)
          break; // (less memory than asked: as much as there is)
        for (std::size_t at = 0; at < Chunk; at += Page)
          static_cast<volatile char*>(p)[at] = 0;
        chunks.push_back(p); // (room reserved above: no throw)
      }
      for (char* p : chunks)
        std::free(p);
    });
}

bool keepFreedMemory()
{
  freedBlocks().Enabled.store(true);
#if defined(__GLIBC__)
  // (Setting the trim threshold turns glibc's moving mmap threshold off:
  // it is set too, to the largest glibc takes.)
  return mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1 && mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;
#else
  return true;
#endif
}
}
