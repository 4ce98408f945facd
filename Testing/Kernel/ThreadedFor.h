// A ParallelFor for tests that runs its body on four threads in small
// interleaved chunks, so neighbouring rows (or items) run on different
// threads: what a result that must not depend on threads is checked with.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace geosketch::testing
{
inline void threadedFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
{
  constexpr std::size_t chunk = 3, threads = 4;
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threads; ++t)
    pool.emplace_back(
      [&, t]
      {
        for (std::size_t b = t * chunk; b < count; b += threads * chunk)
          body(b, std::min(count, b + chunk));
      });
  for (auto& thread : pool)
    thread.join();
}
}
