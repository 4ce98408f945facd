// A surface of triangles: points and, per triangle, the indices of its
// three points. What marching tetrahedra (MarchingTetrahedra.h,
// CsgTetrahedra.h) make, the rock solids are (RockSolids.h) and the surface
// files write (SurfaceFiles.h).
#pragma once

#include "Geometry2.h"
#include "LargeBuffer.h"

#include <array>
#include <cstdint>

namespace geosketch
{
/// (In large buffers: LargeBuffer.h.)
struct TriangleMesh
{
  LargeVector<Point3> points;
  LargeVector<std::array<std::int64_t, 3>> triangles;
};
}
