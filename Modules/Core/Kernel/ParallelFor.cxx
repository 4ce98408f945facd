#include "ParallelFor.h"

namespace geosketch
{
void sequentialFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
{
  body(0, count);
}
}
