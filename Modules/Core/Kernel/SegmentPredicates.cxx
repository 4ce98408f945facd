#include "SegmentPredicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <numeric>
#include <vector>

namespace geosketch
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
K::Point_2 cg(const Point2& p)
{
  return K::Point_2(p.x(), p.y());
}
}

int orientation(const Point2& a, const Point2& b, const Point2& c)
{
  switch (CGAL::orientation(cg(a), cg(b), cg(c)))
  {
    case CGAL::LEFT_TURN: return 1;
    case CGAL::RIGHT_TURN: return -1;
    default: return 0;
  }
}

bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  return CGAL::do_intersect(K::Segment_2(cg(a), cg(b)), K::Segment_2(cg(c), cg(d)));
}

std::optional<Point2> segmentIntersectionPoint(
  const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const K::Segment_2 s(cg(a), cg(b)), t(cg(c), cg(d));
  if (!CGAL::do_intersect(s, t))
    return std::nullopt;
  const auto result = CGAL::intersection(s, t);
  if (!result)
    return std::nullopt;
  if (const K::Point_2* p = boost::get<K::Point_2>(&*result))
    return Point2(p->x(), p->y());
  return std::nullopt;
}

std::optional<std::pair<std::size_t, std::size_t>> findSelfIntersection(
  const Polyline2& points, bool closed)
{
  const std::size_t n = points.size();
  if (n < 3)
    return std::nullopt;
  const std::size_t segments = closed ? n : n - 1;
  auto end = [&](std::size_t i) -> const Point2& { return points[(i + 1) % n]; };
  auto adjacent = [&](std::size_t i, std::size_t j)
  {
    if (j == i + 1)
      return true;
    return closed && i == 0 && j == segments - 1;
  };
  // A fold-back: two consecutive segments on one line pointing opposite ways.
  auto foldsBack = [&](std::size_t i, std::size_t j)
  {
    // segments i and j share the point between them
    const Point2 &a = points[i], &b = end(i), &c = points[j], &d = end(j);
    const Point2 shared = (b == c) ? b : a;
    const Point2 p = (b == c) ? a : b;
    const Point2 q = (b == c) ? d : c;
    if (p == shared || q == shared)
      return false;
    return orientation(p, shared, q) == 0 && (p - shared).dot(q - shared) > 0;
  };

  // A sweep along the longer side of the curve's bounding box (along x, a
  // long straight vertical stroke would keep every segment active at once).
  Point2 lo = points.front(), hi = points.front();
  for (const Point2& p : points)
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int along = (hi.y() - lo.y()) > (hi.x() - lo.x()) ? 1 : 0, across = 1 - along;
  std::vector<std::size_t> order(segments);
  std::iota(order.begin(), order.end(), 0);
  auto xmin = [&](std::size_t i) { return std::min(points[i](along), end(i)(along)); };
  auto xmax = [&](std::size_t i) { return std::max(points[i](along), end(i)(along)); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return xmin(a) < xmin(b); });
  std::vector<std::size_t> active;
  std::optional<std::pair<std::size_t, std::size_t>> best;
  for (std::size_t idx : order)
  {
    const double x0 = xmin(idx);
    active.erase(std::remove_if(active.begin(), active.end(),
                   [&](std::size_t a) { return xmax(a) < x0; }),
      active.end());
    const double y0 = std::min(points[idx](across), end(idx)(across));
    const double y1 = std::max(points[idx](across), end(idx)(across));
    for (std::size_t other : active)
    {
      const double oy0 = std::min(points[other](across), end(other)(across));
      const double oy1 = std::max(points[other](across), end(other)(across));
      if (oy1 < y0 || oy0 > y1)
        continue;
      std::size_t i = std::min(idx, other), j = std::max(idx, other);
      const bool hit = adjacent(i, j)
        ? foldsBack(i, j)
        : segmentsIntersect(points[i], end(i), points[j], end(j));
      if (hit && (!best || std::make_pair(i, j) < *best))
        best = std::make_pair(i, j);
    }
    active.push_back(idx);
  }
  return best;
}
}
