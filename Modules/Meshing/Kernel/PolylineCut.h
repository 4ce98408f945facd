// The vertical cut along a polyline drawn on the map (cli.md, `render --cut`
// and the `cut` pen of map-sketch.md): the vertical surface through the
// polyline, its first and last segments continued to infinity as rays, so
// that it divides the plane (and the model) in two. The part on the
// right-hand side of the drawing direction is the part a cut removes.
#pragma once

#include "Geometry2.h"
#include "MapDocument.h"

#include <optional>
#include <string>

namespace geosketch
{
class PolylineCut
{
public:
  /// The cut through `polyline` (its z, if any, is irrelevant: the surface is
  /// vertical). Consecutive repeated points are dropped; fewer than two
  /// distinct points left throws std::invalid_argument.
  explicit PolylineCut(const Polyline2& polyline);

  /// The signed horizontal distance from x to the cut surface: positive on
  /// the right-hand side of the drawing direction (the removed part),
  /// negative on the left, 0 on the surface; z is ignored. `gradient`, when
  /// given, receives the gradient: horizontal, of unit length. Where the
  /// distance is not differentiable (on the surface, or equally near two
  /// pieces) it is the gradient of one of the nearest pieces; on the surface,
  /// the normal of the nearest piece toward the positive side (at a vertex:
  /// the angle-bisector pseudo-normal).
  ///
  /// The sign. When the line with its two rays does not cross or touch
  /// itself, the sign is the side of the nearest piece: a segment's or ray's
  /// own side, and for a point nearest a vertex the side of the vertex's
  /// angle-bisector pseudo-normal (the sum of the right-hand normals of the
  /// two segments that meet there), which decides correctly at non-convex
  /// corners and zig-zags.
  ///
  /// Self-intersecting lines. When the line crosses or touches itself, or a
  /// ray crosses it or the other ray (a line that doubles back across its
  /// own continuation), "the right-hand side" is not one region. Then the
  /// sign follows the even-odd rule of the line closed at infinity by the
  /// arc that turns clockwise from the last ray's direction to the first
  /// ray's: a point is positive when a ray from it to infinity crosses that
  /// closed curve an odd number of times. Crossing any piece of the line
  /// therefore flips the sign, the zero set is exactly the line, the
  /// function stays continuous (|value| is the distance to the line), and far
  /// from all crossings, beside the two rays, the positive side is the
  /// right-hand side of the drawing direction. For a line that does not
  /// cross itself both rules give the same sign.
  double value(const Point3& x, Eigen::Vector3d* gradient = nullptr) const;

  /// The same on the map (x, y).
  double value(const Point2& x, Point2* gradient = nullptr) const;

  /// The polyline without consecutive repeated points.
  const Polyline2& points() const { return Points; }

  /// Whether the line with its rays crosses or touches itself (the even-odd
  /// rule decides the sign then).
  bool selfIntersecting() const { return SelfIntersecting; }

private:
  struct Nearest;
  Nearest nearest(const Point2& q) const;
  bool oddCrossings(const Point2& q) const;

  Polyline2 Points;
  std::vector<Point2> Tangents;      // unit direction of segment i
  std::vector<Point2> VertexNormals; // angle-bisector pseudo-normal of vertex i (unit)
  Point2 StartRay,
    EndRay;           // unit directions of the two rays, away from the line
  double Scale = 1.0; // the polyline's extent (for the nudge on the surface)
  bool SelfIntersecting = false;
};

/// The document's cut line: its last `cut` stroke (a later cut replaces an
/// earlier one, as drawing a new cutting line does in the sketching tool),
/// de-noised as contact strokes are (processStroke: super-sampled at one
/// pixel of its zoom, reverse Chaikin four times), or nothing when it has none. `file` names the document in errors: a cut
/// stroke with fewer than two distinct points is a DocumentError at
/// `/strokes/N/points`.
std::optional<PolylineCut> documentCut(const MapDocument& document, const std::string& file);
} // namespace geosketch
