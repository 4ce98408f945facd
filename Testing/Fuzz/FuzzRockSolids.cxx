// libFuzzer target: rockSolids (RockSolids.h) on the geologic models of
// small random map documents (RockFuzzCase.h says which, and what must
// hold: closed, oriented, 2-manifold solids inside the box whose volumes add
// up to the box's, or the cut's part of it, the same on threads; a refusal
// only by std::invalid_argument or std::runtime_error). A failed property
// prints what failed, with the document, and aborts; any other exception,
// sanitizer report or crash is a finding too.
#include "RockFuzzCase.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string problem = geosketch::fuzz::rockFuzzCase(data, size);
  if (!problem.empty())
  {
    std::fprintf(stderr, "FuzzRockSolids: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
