// Plain 2D geometry types shared by the whole kernel.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace geosketch
{
/// A point (or vector) in map or section coordinates.
using Point2 = Eigen::Vector2d;
/// An ordered list of points; a stroke, a contact or a boundary.
using Polyline2 = std::vector<Point2>;
/// A point in model coordinates (x east, y north, z up).
using Point3 = Eigen::Vector3d;

/// Axis-aligned rectangle.
struct Box2
{
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
  double diagonal() const;
  bool contains(const Point2& p) const
  {
    return p.x() >= xmin && p.x() <= xmax && p.y() >= ymin && p.y() <= ymax;
  }
  bool containsStrictly(const Point2& p) const
  {
    return p.x() > xmin && p.x() < xmax && p.y() > ymin && p.y() < ymax;
  }
};

/// The signed area of the triangle abc (positive counter-clockwise).
inline double triangleArea(const Point2& a, const Point2& b, const Point2& c)
{
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

/// The parameter interval [t0, t1] (within [0, 1]) of the segment a + t (b - a)
/// that lies in the box (Liang-Barsky); false when no part does.
bool clipSegment(const Box2& box, const Point2& a, const Point2& b, double& t0, double& t1);
}
