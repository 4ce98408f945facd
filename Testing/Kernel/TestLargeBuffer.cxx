// Large buffers (LargeBuffer.h): once a process keeps its freed memory, a
// large block freed is handed out again to the next request of nearly its
// size, as it was (not a fresh mapping: glibc maps blocks above 32 MiB
// afresh every time, and the kernel clears every page of them).
#include "LargeBuffer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <sys/resource.h>

using namespace geosketch;

namespace
{
constexpr std::size_t MiB = std::size_t(1) << 20;

void fill(void* p, std::size_t bytes, unsigned char value)
{
  std::memset(p, value, bytes);
}

bool holds(const void* p, std::size_t bytes, unsigned char value)
{
  const auto* c = static_cast<const unsigned char*>(p);
  return c[bytes / 2] == value && c[bytes - 1] == value;
}
}

TEST(LargeBuffer, AFreedLargeBlockIsHandedOutAgainAsItWas)
{
  // (Its glibc settings may not take: under AddressSanitizer mallopt does
  // nothing. The large blocks are kept all the same.)
  keepFreedMemory();
  const std::size_t big = 40 * MiB; // (above glibc's largest mmap threshold)
  void* a = allocateLarge(big);
  fill(a, big, 0xab);
  releaseLarge(a, big);
  void* b = allocateLarge(big - 1000);
  EXPECT_EQ(b, a);
  EXPECT_TRUE(holds(b, big - 1000, 0xab)) << "a kept block is not cleared";
  // While it is in use another request gets another block.
  void* c = allocateLarge(big);
  EXPECT_NE(c, b);
  releaseLarge(b, big - 1000);
  releaseLarge(c, big);
  // A request of under two thirds of every kept block gets a fresh one.
  void* d = allocateLarge(20 * MiB);
  EXPECT_NE(d, a);
  EXPECT_NE(d, c);
  releaseLarge(d, 20 * MiB);
  // Through the allocator: a vector made again of the same size.
  const double* first = nullptr;
  {
    LargeVector<double> v(6 * MiB);
    first = v.data();
  }
  LargeVector<double> w(6 * MiB);
  EXPECT_EQ(w.data(), first);
}

TEST(LargeBuffer, SmallBlocksAreOrdinaryAllocations)
{
  keepFreedMemory();
  void* p = allocateLarge(1000);
  ASSERT_NE(p, nullptr);
  fill(p, 1000, 1);
  releaseLarge(p, 1000);
  void* q = allocateLarge(0); // (zero bytes: still a block to free)
  ASSERT_NE(q, nullptr);
  releaseLarge(q, 0);
}

// Memory reserved is in the thread's allocator afterwards: allocations of
// that much take pages already faulted in (glibc keeping freed memory; under
// AddressSanitizer, whose allocator ignores that, the reservation only runs).
TEST(LargeBuffer, ReservedMemoryTakesNoFreshPages)
{
  const bool kept = keepFreedMemory();
  const std::size_t reserved = 24 * MiB;
  reserveMemory(reserved, sequentialFor);
  reserveMemory(reserved, sequentialFor); // (a second time: nothing more)
  if (!kept)
    return;
  auto faults = []()
  {
    rusage usage{};
    getrusage(RUSAGE_THREAD, &usage);
    return usage.ru_minflt;
  };
  const long before = faults();
  std::vector<char*> chunks;
  for (std::size_t taken = 0; taken < reserved / 2; taken += 256 * 1024)
  {
    chunks.push_back(static_cast<char*>(std::malloc(256 * 1024)));
    ASSERT_NE(chunks.back(), nullptr);
    std::memset(chunks.back(), 1, 256 * 1024);
  }
  const long taken = faults() - before;
  for (char* p : chunks)
    std::free(p);
  // (12 MiB of fresh pages would be 3,072 faults; a few for the vector.)
  EXPECT_LT(taken, 100) << "the reserved pages were not reused";
}
