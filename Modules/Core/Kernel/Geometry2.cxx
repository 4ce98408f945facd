#include "Geometry2.h"

#include <algorithm>
#include <cmath>

namespace geosketch
{
double Box2::diagonal() const
{
  return std::hypot(width(), height());
}

bool clipSegment(const Box2& box, const Point2& a, const Point2& b, double& t0, double& t1)
{
  t0 = 0.0;
  t1 = 1.0;
  const Point2 d = b - a;
  auto clip = [&](double p, double q)
  {
    if (p == 0)
      return q >= 0;
    const double r = q / p;
    if (p < 0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
    return t0 <= t1;
  };
  return clip(-d.x(), a.x() - box.xmin) && clip(d.x(), box.xmax - a.x()) &&
    clip(-d.y(), a.y() - box.ymin) && clip(d.y(), box.ymax - a.y());
}
}
