// How the kernel runs loops in parallel without depending on VTK:
// callers pass a ParallelFor (the VTK filters pass geosketch::smpFor of
// Modules/Core/SMPParallelFor.h, over vtkSMPTools::For), and
// the kernel calls it with the number of items and a body over [begin, end).
// The kernel also calls it from within a body (rock solids build the rocks
// in parallel, and run the loops of each rock through it too). A
// vtkSMPTools-based ParallelFor runs such inner loops in parallel only with
// nested parallelism on, which vtkSMPTools leaves off by default:
// vtkSeriesCSG turns it on around its build (vtkSMPTools::LocalScope), and
// so should a caller of rockSolids that wants the same speed.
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
