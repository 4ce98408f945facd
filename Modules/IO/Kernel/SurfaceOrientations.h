// The orientations dense contact points carry: where a surface is given by
// many points (horizons picked from seismic) and few or no measured
// orientations, the surface's local planes, each turned to face the younger
// rocks, become orientation observations. Without them the interpolant is
// free away from the measured orientations: it passes through every point
// but need not grow from older to younger there, and a horizon far from the
// measurements (Claudius' deepest, D) may have the wrong rocks on either
// side.
//
// Per surface (the contact observations of one rock, the base of that rock)
// of at least `minimumPoints` points:
// - Spacing h: the square root of the points' map area (their x-y bounding
//   box) per point. Sites: one point per cell of `cellFactor` h across (the
//   point nearest the cell's centre).
// - At each site, the points of the same surface within `radiusFactor` h
//   (and on the same side of every fault plane given) are fitted by least
//   squares (principal axes). A site is kept when it has at least
//   `minimumNeighbours` of them spread over an area (the middle axis at
//   least a tenth of the largest) and lying near their plane (spread across
//   it under a quarter of the radius).
// - The plane's normal is turned by the stratigraphic order: towards the
//   points of the next younger surface of the series near the site (in map
//   view, within twice the radius, on the same walls), or else away from
//   those of the next older one, or else upwards.
#pragma once

#include "MapDocument.h"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace geosketch
{
struct SurfaceOrientationOptions
{
  std::size_t minimumPoints = 100;
  double cellFactor = 3.0;
  double radiusFactor = 4.0;
  std::size_t minimumNeighbours = 8;
};

/// What was added for one surface.
struct SurfaceOrientationReport
{
  std::string rock;
  std::size_t points = 0;
  std::size_t added = 0;    // orientations added
  double cell = 0, radius = 0;
  std::size_t byYounger = 0, byOlder = 0, upwards = 0; // how each was turned
};

/// Adds to document.orientationObservations the local planes of every dense
/// surface of its contact observations, turned by document.column (a rock's
/// series and its place there); `faults`: planes (a point, a normal) that
/// part the points. Returns a report per surface that had enough points.
std::vector<SurfaceOrientationReport> addSurfaceOrientations(MapDocument& document,
  const std::vector<std::pair<Point3, Eigen::Vector3d>>& faults = {}, const SurfaceOrientationOptions& options = {});
}
