// libFuzzer target: csgTetrahedra (CsgTetrahedra.h) on small random grids,
// functions and sets that tile the grid's box (CsgFuzzCase.h says which, and
// what must hold: closed, oriented, 2-manifold surfaces whose volumes add up
// to the box's, the same on threads and through the general path, bad input
// refused with std::invalid_argument). A failed property prints what failed
// and aborts; any other exception, sanitizer report or crash is a finding too.
// With GEOSKETCH_FUZZ_DUMP set, each case is written out in full (every value,
// clause and surface) to the standard error: run one input so to look into it.
#include "CsgFuzzCase.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool dump = std::getenv("GEOSKETCH_FUZZ_DUMP") != nullptr;
  const std::string problem = geosketch::fuzz::csgFuzzCase(data, size, dump ? &std::cerr : nullptr);
  if (!problem.empty())
  {
    std::fprintf(stderr, "FuzzCsgTetrahedra: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
