// A regular grid of points: where marching tetrahedra (MarchingTetrahedra.h,
// CsgTetrahedra.h) and the narrow-band sampling (NarrowBandSampling.h) take
// their values.
#pragma once

#include "Geometry2.h"

#include <cstddef>

namespace geosketch
{
/// The points of a regular grid: nx * ny * nz values, x fastest.
struct GridGeometry
{
  Point3 origin = Point3::Zero();
  Point3 spacing = Point3::Ones();
  int nx = 0, ny = 0, nz = 0;
  std::size_t size() const { return static_cast<std::size_t>(nx) * ny * nz; }
  Point3 point(int i, int j, int k) const
  {
    return origin + Point3(i * spacing.x(), j * spacing.y(), k * spacing.z());
  }
};
}
