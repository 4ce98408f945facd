// How the meshing kernel runs loops in parallel without depending on VTK:
// callers pass a ParallelFor (the VTK filters wrap vtkSMPTools::For), and
// the kernel calls it with the number of items and a body over [begin, end).
#pragma once

#include <cstddef>
#include <functional>

namespace geosketch
{
/// Runs body(begin, end) over [0, count), possibly in parallel.
using ParallelFor = std::function<void(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)>;

/// body(0, count) on the calling thread.
void sequentialFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body);
}
