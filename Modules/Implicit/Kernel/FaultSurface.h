// A fault's own implicit function (the map-sketch paper, section 7): zero on
// the fault surface, its gradient the fault normal pointing to the hanging
// wall, so the sign of the function tells on which side a point lies.
#pragma once

#include "Hbrbf.h"
#include "MapDocument.h"

namespace geosketch
{
struct FaultConstraints
{
  std::vector<ValueConstraint> values;       // 0 on the fault surface
  std::vector<GradientConstraint> gradients; // the unit normal, toward the hanging wall
};

/// The unit normal of a fault plane with this dip under a trace segment of
/// horizontal direction `along` (any length), hanging wall on `side` of it:
/// sin(dip) m + cos(dip) z, with m the horizontal unit vector toward the
/// hanging wall (the fault dips under its hanging wall).
Eigen::Vector3d faultNormal(const Point2& along, Side hangingWall, double dipDegrees);

/// Constraints from the fault's trace (on the map surface, z = map.top) and
/// dip: points along the trace every `spacing` and the same points carried
/// down the dip to mid-depth and to the model's base, all at value 0, and the
/// normal at the middle of every trace segment. Only the trace within half
/// the map's diagonal plus the fault's sideways travel to the base of the map
/// is sampled, at most 600 points along it (wider apart than `spacing` when
/// that would give more). A fault with surface points (Structure::surfacePoints)
/// has their smooth fit (smoothedFaultPoints, every half `spacing`) as value
/// constraints too, and keeps only the trace's points
/// farther than twice `spacing` from every one of them along the plane: its
/// surface follows its points, and is the plane of its trace and dip beyond
/// them. Throws
/// std::invalid_argument (naming the structure)
/// for a fault that is not a fault, dips 0 degrees, has no hanging wall, or
/// whose trace has no length or none near the map.
FaultConstraints faultConstraints(
  const Structure& fault, const MapFrame& map, double spacing, int structureIndex = -1);

/// Points picked on a fault smoothed: the least-squares quadric off their
/// own plane (w = f(u, v), u and v along the plane; a plane where six points
/// do not pin a quadric down), sampled every `step` over their footprint on
/// the plane (the nodes within `step` of a point). Seismic picks of a fault
/// scatter by tens of metres about its surface, and an interpolant through
/// each of them folds (a vertical line crossing it three times); the fit
/// keeps the fault's curvature (a listric fault) without the scatter.
/// Fewer than six points, or points on a line: the points themselves.
std::vector<Point3> smoothedFaultPoints(const std::vector<Point3>& points, double step);

/// The fault's HBRBF in the model box of the map.
Hbrbf solveFaultSurface(const Structure& fault, const MapFrame& map, int structureIndex = -1,
  HbrbfReport* report = nullptr);
}
