// The kernel's ParallelFor (Kernel/ParallelFor.h) over vtkSMPTools::For: what
// the VTK filters pass to the kernel, and what the benchmarks time it with.
#pragma once

#include "vtkSMPTools.h"

#include <cstddef>
#include <functional>

namespace geosketch
{
/// body(begin, end) over [0, count) through vtkSMPTools (its backend and
/// thread count; nested calls run in parallel only with nested parallelism on).
inline void smpFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(count),
    [&](vtkIdType b, vtkIdType e) { body(static_cast<std::size_t>(b), static_cast<std::size_t>(e)); });
}
}
