// Geometry shared by the importers of other modellers' tables: bedding
// normals to dip and dip direction, and a fault surface to the trace, dip
// and hanging wall a `geosketch-map/1` document describes it by.
#pragma once

#include "MapDocument.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace geosketch
{
/// GemPy's pole vector of a bedding orientation:
/// G = (sin dip sin az, sin dip cos az, cos dip) * polarity.
Eigen::Vector3d gempyPole(double azimuthDegrees, double dipDegrees, double polarity);

/// Dip (0-180; above 90 overturned) and dip direction (0-360) of a bedding
/// normal that points to the younger side. Throws std::invalid_argument for
/// a zero vector.
void dipOfNormal(const Eigen::Vector3d& normal, double& dipDegrees, double& dipDirectionDegrees);

/// A fault plane through `centre` with normal `normal` (either sign) as the
/// document's fault: the plane's trace on the map surface z = map.top,
/// clipped to the map (or, when the trace misses the map, a segment one map
/// diagonal long next to it), drawn along the strike with the dip to its
/// right (hanging wall "right"), type normal-fault, no throw. Throws
/// std::invalid_argument for a horizontal plane.
Structure faultFromPlane(const Point3& centre, const Eigen::Vector3d& normal, const MapFrame& map);

/// The least-squares plane through points (centroid, unit normal); the
/// normal is the direction of least spread. Needs three points not on a line.
bool fitPlane(const std::vector<Point3>& points, Point3& centroid, Eigen::Vector3d& normal);
}
