// Stroke processing of the map-sketch paper (section 6): equidistant
// super-sampling and reverse Chaikin filtering.
#pragma once

#include "Geometry2.h"

#include <cstddef>

namespace geosketch
{
/// Total length of the polyline (closing segment included when `closed`).
double polylineLength(const Polyline2& points, bool closed = false);

/// The most points resampleEquidistant makes from one polyline.
constexpr std::size_t MaximumResampledPoints = 1000000;

/// Points at equal arc-length spacing (at most `spacing`) along the polyline,
/// first and last point kept. Consecutive duplicate input points are ignored.
/// `spacing` must be positive; the output has at least two points when the
/// input has two distinct points.
Polyline2 resampleEquidistant(const Polyline2& points, double spacing);

/// One level of reverse Chaikin subdivision (Samavati and Bartels, reversing
/// subdivision by least-squares data fitting): the coarse polyline c whose
/// Chaikin corner cutting P c is closest to `fine` in the least-squares sense,
/// from the tridiagonal normal equations (P^T P) c = P^T f. It reproduces c
/// exactly from chaikin(c), and it removes noise: the fine curve is projected
/// on the curves that one Chaikin step can make from half as many points. For
/// an open curve the end points are kept; a closed curve (last point not
/// repeated) is treated periodically. An odd count first drops the point next
/// to the end. Returns `fine` unchanged when it has fewer than 8 points.
Polyline2 reverseChaikin(const Polyline2& fine, bool closed = false);

/// The forward rule (Chaikin corner cutting) for an open curve with kept end
/// points; reverseChaikin inverts it exactly on its interior.
Polyline2 chaikin(const Polyline2& coarse, bool closed = false);

/// The distance from p to the segment ab (to a when a = b).
double segmentDistance(const Point2& a, const Point2& b, const Point2& p);

/// The segment of the polyline nearest to p, by the index of its first
/// point (segments of no length skipped; the first of equally near ones),
/// with its distance in `distance` when given; points.size() when the
/// polyline has no segment of any length.
std::size_t nearestSegment(const Polyline2& points, const Point2& p, double* distance = nullptr);

/// The polyline with fewer points, none of those dropped farther than
/// `tolerance` from it (Douglas-Peucker); the ends are kept. A tolerance of
/// 0 or less keeps every point.
Polyline2 simplifyPolyline(const Polyline2& points, double tolerance);

/// How a contact stroke is prepared before it enters the contacts graph:
/// super-sampling at `spacing`, then `levels` reverse Chaikin passes.
Polyline2 processStroke(const Polyline2& points, double spacing, int levels = 4);

/// The super-sampling spacing of a stroke drawn at `zoom` map units per
/// screen pixel (one pixel). Without a zoom the map is taken as drawn on a
/// canvas 1000 pixels across its larger side. Never below 1e-5 of the map's
/// diagonal, however small the zoom.
double strokeSpacing(const Box2& bounds, const double* zoom);
}
