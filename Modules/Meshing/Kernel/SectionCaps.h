// The caps of a plane section: the closed loops where a plane cuts a closed
// surface, filled with triangles on the loops' own points, so the cut
// surface and its caps form a closed surface again; and the cut itself
// (clipWithPlane), which makes those loops.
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

/// A closed surface's part on one side of a plane, closed again by its
/// section.
struct ClippedSurface
{
  /// The surface's points that are kept (on the kept side or on the
  /// plane, and used), in their order, then the points where its edges
  /// cross the plane, then the copies of points where the part kept
  /// touches itself (clipWithPlane).
  std::vector<Point3> points;
  /// Per point, the surface's point it is (-1: a crossing).
  std::vector<std::int64_t> source;
  /// The surface's triangles on the kept side (those the plane crosses cut
  /// and fanned), then from `capsFrom` on the caps, facing the normal.
  std::vector<std::array<std::int64_t, 3>> triangles;
  std::size_t capsFrom = 0;
};

/// A point is on the plane (clipWithPlane) when its distance to it is at
/// most this fraction of the distance from the plane's origin to the
/// surface's farthest point: the rounding of a point meant to lie on it.
constexpr double OnPlane = 1e-9;

/// The part of a closed surface (triangles facing out) on the side of the
/// plane through `origin` that `normal` points away from, closed by the
/// caps of its section (capSection). A point on the plane (within
/// OnPlane) is kept as it is and the section passes through it: an edge
/// is cut only where its ends lie strictly on either side, so a plane
/// through the surface's points, along its edges or along its faces gives
/// no new point at an old one (a triangle in the plane is left to the
/// caps). The point where an edge crosses is computed from its ends in
/// one order (the kept one first), so two surfaces sharing the edge share
/// the point. Where the part kept touches itself at a point on the plane
/// (pieces of the solid meeting there only, as where the plane runs along
/// a face with the solid beyond it), each fan of triangles around the
/// point after the first has its own copy of it, so the result is closed
/// and 2-manifold (as csgTetrahedra's corners that touch at a point are). Throws std::invalid_argument for a zero normal,
/// a triangle with a bad point, or (capSection) a section whose loops are
/// not simple.
ClippedSurface clipWithPlane(const std::vector<Point3>& points, const std::vector<std::array<std::int64_t, 3>>& triangles,
  const Point3& origin, const Point3& normal);
}
