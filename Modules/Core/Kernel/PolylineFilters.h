// Stroke processing of the map-sketch paper (section 6): equidistant
// super-sampling and reverse Chaikin filtering.
#pragma once

#include "Geometry2.h"

namespace geosketch
{
/// Total length of the polyline (closing segment included when `closed`).
double polylineLength(const Polyline2& points, bool closed = false);

/// Points at equal arc-length spacing (at most `spacing`) along the polyline,
/// first and last point kept. Consecutive duplicate input points are ignored.
/// `spacing` must be positive; the output has at least two points when the
/// input has two distinct points.
Polyline2 resampleEquidistant(const Polyline2& points, double spacing);

/// One level of reverse Chaikin subdivision (Bartels and Samavati): the coarse
/// polyline whose Chaikin corner cutting reproduces `fine` best, by the local
/// rule c[j] = -1/4 f[2j-1] + 3/4 f[2j] + 3/4 f[2j+1] - 1/4 f[2j+2]. For an open
/// curve the end points are kept; a closed curve (last point not repeated) is
/// treated periodically. Returns `fine` unchanged when it has fewer than 8 points.
Polyline2 reverseChaikin(const Polyline2& fine, bool closed = false);

/// The forward rule (Chaikin corner cutting) for an open curve with kept end
/// points; reverseChaikin inverts it exactly on its interior.
Polyline2 chaikin(const Polyline2& coarse, bool closed = false);

/// How a contact stroke is prepared before it enters the contacts graph:
/// super-sampling at `spacing`, then `levels` reverse Chaikin passes.
Polyline2 processStroke(const Polyline2& points, double spacing, int levels = 4);

/// The super-sampling spacing of a stroke drawn at `zoom` map units per
/// screen pixel (one pixel). Without a zoom the map is taken as drawn on a
/// canvas 1000 pixels across its larger side.
double strokeSpacing(const Box2& bounds, const double* zoom);
}
