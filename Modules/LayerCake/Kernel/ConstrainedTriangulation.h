// A planar domain bounded by polylines, triangulated by CGAL's constrained
// Delaunay triangulation and refined to quality triangles (Delaunay_mesher_2,
// Shewchuk's refinement: no angle below about 20.7 degrees away from small
// input angles, no edge longer than asked).
#pragma once

#include "Geometry2.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
struct PlanarMesh
{
  std::vector<Point2> points;
  std::vector<std::array<int, 3>> triangles; // counter-clockwise
  /// The triangle across the edge opposite corner i, or -1 outside the domain.
  std::vector<std::array<int, 3>> neighbors;
  /// Bit i: the edge opposite corner i is a piece of a constraint.
  std::vector<std::uint8_t> constrained;
};

/// Makes the constraints meet exactly where they nearly meet, before the
/// triangulation. Vertices within `tolerance` of one another become one, and
/// a vertex within `tolerance` of a segment's interior becomes a vertex of
/// it: CGAL's mesher with inexact constructions does not survive a point a
/// rounding error off a segment. Between different lines the same is done
/// within `joinDistance` (>= tolerance): curves that run closer than that are
/// made to coincide there, since the mesher would otherwise fill the gap with
/// about (length / gap) triangles (a layer 1e-6 thick never finishes). The
/// earlier line keeps its shape: the later one's vertices move onto it, and
/// the later one takes on its vertices. Points move as a whole (with every
/// line through them), two points of one line are never joined, and no point
/// joins a segment one of its own lines also has. A pass at `tolerance`
/// follows the joins.
void snapConstraints(std::vector<Polyline2>& lines, double tolerance, double joinDistance);

/// The triangles of the domain the constraints bound: every face that cannot
/// be reached from outside the convex hull without crossing a constraint.
/// Constraints may touch and cross (crossings are computed). `edgeLength`
/// bounds the longest edge (0: no bound); `shapeBound` is CGAL's B = 1/(4 sin^2
/// of the smallest angle), 0.125 for 20.7 degrees. Constraints that all lie
/// on one line bound no area: the mesh is empty.
PlanarMesh triangulateDomain(
  const std::vector<Polyline2>& constraints, double edgeLength, double shapeBound = 0.125);
}
