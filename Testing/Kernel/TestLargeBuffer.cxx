// Large buffers (LargeBuffer.h): once a process keeps its freed memory, a
// large block freed is handed out again to the next request of nearly its
// size, as it was (not a fresh mapping: glibc maps blocks above 32 MiB
// afresh every time, and the kernel clears every page of them).
#include "LargeBuffer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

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
