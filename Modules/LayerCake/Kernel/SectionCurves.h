// Polylines on a vertical section (../shared/spec/section-sketch.md): the
// geometry the layer-cake operations are made of. A *boundary curve* is a
// simple polyline from the section's left edge (x = 0) to its right edge
// (x = width); before any fault it is a function of x, after a reverse fault
// it may overhang. Points below a curve are those inside the polygon closed
// by the curve and a path far below the section.
#pragma once

#include "Geometry2.h"

#include <optional>

namespace geosketch
{
/// The polyline with every segment longer than `spacing` split into equal
/// parts; the input points are all kept, so the shape is unchanged.
Polyline2 densify(const Polyline2& points, double spacing);

/// Why a stroke cannot be a boundary (or a fold stroke): the rule id of
/// section-sketch.md, or nothing when it is fine.
enum class CurveFault
{
  None,
  SelfIntersection,
  NotAFunctionOfX
};

/// Checks a stroke that must be a function of x: first that it does not
/// self-intersect, then that its x never turns back (nor stands still along
/// a vertical segment). Consecutive equal points are ignored.
CurveFault checkFunctionOfX(const Polyline2& points);

/// The stroke ordered by increasing x, consecutive equal points dropped.
/// Expects a stroke that passed checkFunctionOfX.
Polyline2 orderedByX(const Polyline2& points);

/// A function-of-x stroke as a boundary curve over [0, width]: clipped to
/// the interval where it goes beyond it, extended flat (with its end
/// heights) where it stops short of an edge.
Polyline2 spanSection(const Polyline2& ordered, double width);

/// The height of an x-ordered polyline at x, clamped to its end heights
/// outside its x-range.
double heightAt(const Polyline2& ordered, double x);

/// Whether p lies below (-1), on (0, within `tolerance`) or above (+1) the
/// boundary curve (a simple polyline whose ends lie on x = 0 and x = width).
/// Defined for 0 <= p.x <= width.
int sideOfCurve(const Polyline2& curve, const Point2& p, double tolerance);

/// Whether two boundary curves cross (rather than touch): some vertex of one
/// lies strictly above the other and some strictly below, or the other way
/// round. Only vertices strictly inside (0, width) count.
bool curvesCross(const Polyline2& a, const Polyline2& b, double width, double tolerance);

/// Whether boundary curve a lies below b: the first vertex of either that is
/// not on the other decides. Curves that coincide compare equal (false).
bool curveBelow(const Polyline2& a, const Polyline2& b, double width, double tolerance);

/// Distance from p to the polyline and the closest point.
double distanceToPolyline(const Polyline2& line, const Point2& p, Point2* closest = nullptr);

/// Which side of an open polyline p lies on: +1 left, -1 right (of the
/// direction from its first point to its last), 0 on it; the side of the
/// nearest piece decides (the outer side of a corner when a vertex is nearest).
int sideOfPolyline(const Polyline2& line, const Point2& p);

/// The point reached by walking `distance` along the polyline from the point
/// at arc length `start` (negative distances walk backwards); beyond the ends
/// the walk goes on along the end segments' directions. `path`, when given,
/// receives the polyline's vertices passed on the way (not the end points).
Point2 walkAlong(const Polyline2& line, double start, double distance, Polyline2* path = nullptr);

/// Arc length along the polyline of a point on its segment `segment`.
double arcLengthAt(const Polyline2& line, std::size_t segment, const Point2& onSegment);

/// The first crossing, along `curve`, of the curve with `cut`: the curve's
/// segment, the cut's segment and the (rounded) point; nothing when they do
/// not meet.
struct CurveCrossing
{
  std::size_t curveSegment = 0;
  std::size_t cutSegment = 0;
  Point2 point = Point2::Zero();
};
std::optional<CurveCrossing> firstCrossing(const Polyline2& curve, const Polyline2& cut);

/// Signed area of a closed polygon (counter-clockwise positive).
double signedArea(const Polyline2& polygon);
}
