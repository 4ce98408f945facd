// Buffers of millions of elements (a value per grid node, the points of a
// surface) in memory the kernel backs with 2 MiB pages where it can.
//
// A fresh 4 KiB page costs a page fault on first touch; the per-node arrays
// of a 200 x 200 x 72 model (hundreds of MiB) cost some hundred thousand of
// them, which on a virtual machine is a fifth of a build. Allocations of
// 2 MiB or more are aligned to 2 MiB and marked MADV_HUGEPAGE (Linux), so
// with transparent huge pages in "madvise" or "always" mode they take one
// fault per 2 MiB; elsewhere, or with huge pages off, they are ordinary
// allocations. Smaller ones are plain malloc.
#pragma once

#include "ParallelFor.h"

#include <cstddef>
#include <new>
#include <utility>
#include <vector>

namespace geosketch
{
/// Allocates `bytes` (huge-page backed when large, see above); release with
/// releaseLarge and the same size.
void* allocateLarge(std::size_t bytes);
void releaseLarge(void* p, std::size_t bytes) noexcept;

/// Keeps the memory a process frees for its next allocations instead of
/// handing it back to the system (glibc: a trim threshold of 1 GiB and a
/// fixed mmap threshold of 32 MiB; and the blocks of allocateLarge of 2 MiB
/// or more, up to 4 GiB of them, kept by size for the next requests of
/// nearly their size). A program that builds a model again and again (as the
/// pen moves) otherwise takes every page of every build's buffers fresh from
/// the kernel, a fault each: at 50 x 50 x 18 that is a third of a build, and
/// at 200 x 200 x 72, where glibc maps the largest buffers afresh each time,
/// the kernel clearing huge pages was a sixth. A process-wide policy, so the
/// applications call it, not the library. Returns whether glibc's settings
/// took effect (not under AddressSanitizer, whose allocator ignores them);
/// the large blocks are kept either way (on Linux).
bool keepFreedMemory();

/// Takes `bytesPerThread` of memory on each thread that runs items of
/// `parallel`, writes to every page of it, and frees it again. Kept by
/// keepFreedMemory's policy (call that first: without it glibc hands the
/// pages back), those pages stay in each thread's allocator, and the first
/// models a session builds take them instead of faulting fresh pages in
/// one by one: a fault costs some microseconds, and the first strokes of a
/// sketch grow the process by tens of megabytes. What a process that must
/// answer the pen at full speed from its first stroke calls once, at start
/// (so the applications call it, not the library). A thread that runs none
/// of the items, or has reserved before, takes nothing.
void reserveMemory(std::size_t bytesPerThread, const ParallelFor& parallel);

/// A standard allocator over allocateLarge.
template <class T>
struct LargeAllocator
{
  using value_type = T;
  LargeAllocator() = default;
  template <class U>
  LargeAllocator(const LargeAllocator<U>&) noexcept
  {
  }
  T* allocate(std::size_t n) { return static_cast<T*>(allocateLarge(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { releaseLarge(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const LargeAllocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool operator!=(const LargeAllocator<U>&) const noexcept
  {
    return false;
  }
};

template <class T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

/// LargeAllocator whose elements made by resize are left uninitialized
/// (default-initialized: for arrays that are written whole before they are
/// read, so no time goes to clearing them first).
template <class T>
struct UninitializedLargeAllocator : LargeAllocator<T>
{
  template <class U>
  struct rebind
  {
    using other = UninitializedLargeAllocator<U>;
  };
  UninitializedLargeAllocator() = default;
  template <class U>
  UninitializedLargeAllocator(const UninitializedLargeAllocator<U>&) noexcept
  {
  }
  template <class U>
  void construct(U* p) noexcept
  {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
using UninitializedLargeVector = std::vector<T, UninitializedLargeAllocator<T>>;
}
