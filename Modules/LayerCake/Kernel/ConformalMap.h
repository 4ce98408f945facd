// Least-squares conformal maps (Levy, Petitjean, Ray and Maillot 2002) of
// planar triangle meshes, and how far a map is from conformal.
#pragma once

#include "Geometry2.h"

#include <array>
#include <vector>

namespace geosketch
{
/// The map u of the mesh (points in the plane, counter-clockwise triangles)
/// that minimises the LSCM energy sum_T area(T) |grad v - rot90 grad u|^2 with
/// the `pinned` vertices held at `pinnedUv`. Needs at least two pins on a
/// connected mesh; with the whole boundary pinned it is the discrete harmonic
/// (cotangent) map of that boundary. Throws std::invalid_argument on bad
/// input (too few pins, indices out of range).
std::vector<Point2> leastSquaresConformalMap(const std::vector<Point2>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<int>& pinned,
  const std::vector<Point2>& pinnedUv);

/// One coordinate of one vertex held fixed: `component` 0 for u, 1 for v.
struct UvPin
{
  int vertex = 0;
  int component = 0;
  double value = 0.0;
};

/// The same energy with single coordinates pinned: e.g. v on two sides of a
/// strip and u at one point, which leaves the map free to be conformal while
/// its v = const lines follow the strip's sides. Needs enough pins to fix a
/// similarity (throws std::invalid_argument when the system is singular).
std::vector<Point2> leastSquaresConformalMap(const std::vector<Point2>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<UvPin>& pins);

struct AngleDistortion
{
  double mean = 0.0;    // degrees, mean over the triangles' corners of |angle in uv - angle in the plane|
  double largest = 0.0; // degrees
  int flipped = 0;      // triangles whose image is turned over (or flat)
  int triangles = 0;
};

/// Angle distortion of a map given per triangle corner (uv[t][i] is the image
/// of triangles[t][i]).
AngleDistortion angleDistortion(const std::vector<Point2>& points, const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::array<Point2, 3>>& uv);
}
