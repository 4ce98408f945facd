#include "Geometry2.h"

#include <cmath>

namespace geosketch
{
double Box2::diagonal() const
{
  return std::hypot(width(), height());
}
}
