#include "FaultExtent.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace geosketch
{
FaultExtent measureFaultExtent(const MapDocument& doc, const Point3& centre, const Eigen::Vector3d& normalIn,
  const std::vector<Point3>& faultPoints, const std::set<std::string>& offsetRocks, double sense,
  const FaultThrowOptions& options)
{
  FaultExtent out;
  const std::optional<FaultFrame> frame = faultFrame(normalIn);
  if (!frame || faultPoints.empty() || offsetRocks.empty())
    return out;
  const Eigen::Vector3d &n = frame->normal, &strike = frame->strike;
  out.strike = strike;
  // The fault's own stretch, and the map's extent, along the strike.
  const std::pair<double, double> stretch = stretchAlong(faultPoints, centre, strike);
  const double from = stretch.first, to = stretch.second;
  const Box2& b = doc.map.bounds;
  double first = std::numeric_limits<double>::infinity(), last = -first;
  for (const Point2& corner : { Point2(b.xmin, b.ymin), Point2(b.xmax, b.ymin), Point2(b.xmin, b.ymax),
         Point2(b.xmax, b.ymax) })
  {
    const double s = strike.dot(Point3(corner.x(), corner.y(), centre.z()) - centre);
    first = std::min(first, s), last = std::max(last, s);
  }
  // (At most a hundred windows across the map, however short the stretch.)
  const double window = std::max(options.stretchShare * (to - from), 0.01 * (last - first));
  if (!(window > 0))
    return out;
  std::map<std::string, std::vector<Point3>> horizons;
  for (const ContactObservation& o : doc.contactObservations)
    if (offsetRocks.count(o.rock))
      horizons[o.rock].push_back(o.position);
  const double height = doc.map.top - doc.map.bottom;
  // The first window (from `start`, `direction` +1 or -1) one of the
  // horizons contradicts, if any before the map's edge.
  auto walk = [&](double start, double direction, FaultEnd& end)
  {
    for (double inner = start; direction > 0 ? inner < last : inner > first; inner += direction * window)
    {
      const double outer = inner + direction * window;
      const double lo = std::min(inner, outer), hi = std::max(inner, outer);
      for (const auto& [rock, points] : horizons)
      {
        const double band = std::max(window, horizonSpacing(points));
        const std::optional<HorizonThrow> h =
          measureHorizonThrow(rock, points, centre, n, strike, lo, hi, band, height, options);
        if (h && sense * h->measured < -2.0 * h->error &&
          (!end.ends || sense * h->measured / h->error < sense * end.contradiction.measured / end.contradiction.error))
        {
          end.ends = true;
          end.strike = inner;
          end.beyond = std::abs(inner - start);
          end.contradiction = *h;
        }
      }
      if (end.ends)
        return;
    }
  };
  walk(to, +1.0, out.after);
  walk(from, -1.0, out.before);
  return out;
}
}
