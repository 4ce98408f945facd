// The caps of a plane section: the closed loops where a plane cuts a closed
// surface, filled with triangles on the loops' own points, so the cut
// surface and its caps form a closed surface again.
//
// The loops are given as segments between points already projected into the
// plane; nested loops are filled by the even-odd rule (a loop inside a loop
// is a hole, one inside that is filled again), as a section through nested
// solids is. The triangulation is CGAL's constrained Delaunay triangulation
// with exact predicates, so near-collinear points and segments of very
// different lengths (a section 1 km long with a feature of a few
// centimetres, which vtkContourTriangulator fails on) are handled alike.
#pragma once

#include "Geometry2.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace geosketch
{
/// Triangles (indices into `points`, counter-clockwise in the plane's
/// coordinates) that fill the region inside the loops formed by
/// `segments`. Every point on a segment is a triangle corner; no point is
/// added. Throws std::invalid_argument when two points coincide or
/// segments cross other than at their ends (the loops are not simple).
std::vector<std::array<std::int64_t, 3>> capSection(
  const std::vector<Point2>& points, const std::vector<std::pair<std::int64_t, std::int64_t>>& segments);
}
