// Exact geometric predicates on segments (CGAL's exact predicates on double
// input), for the places where topology depends on them.
#pragma once

#include "Geometry2.h"

#include <optional>
#include <utility>

namespace geosketch
{
/// Orientation of c relative to the directed line a->b: +1 left, -1 right, 0 on it. Exact.
int orientation(const Point2& a, const Point2& b, const Point2& c);

/// Whether the closed segments [a, b] and [c, d] share a point. Exact.
bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// The (rounded) intersection point of two segments that intersect in one point,
/// or nothing when they do not intersect or overlap along a piece.
std::optional<Point2> segmentIntersectionPoint(
  const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// The first pair of non-adjacent segments (i < j, segment i = points[i]..points[i+1])
/// that intersect, or a pair of adjacent segments that fold back onto each other.
/// For a closed curve the closing segment (index n-1, last point to first) counts.
/// O(n log n + k) by a sweep over the segments' x-extents.
std::optional<std::pair<std::size_t, std::size_t>> findSelfIntersection(
  const Polyline2& points, bool closed = false);
}
