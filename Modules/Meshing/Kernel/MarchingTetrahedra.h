// Iso-surface extraction by marching tetrahedra on a regular grid.
//
// Every voxel is split into six tetrahedra around its main diagonal (the
// Kuhn / Freudenthal split: the paths from the voxel's lowest corner to its
// highest along the three axes in every order), so each face of the grid is
// cut along the diagonal from its lowest to its highest corner in every voxel
// that shares it: neighbours agree, and the surface is watertight and
// 2-manifold (every edge of the surface inside the grid borders exactly two
// triangles), with none of the ambiguous cases of marching cubes.
//
// - A grid point belongs to the "high" side when its value is >= the
//   iso-value, so points that equal it are classified, never straddled.
// - Surface points lie on grid edges (seven per grid point: +x, +y, +z,
//   +x+y, +x+z, +y+z, +x+y+z) and are shared by every tetrahedron using the
//   edge: one point per crossed edge.
// - A crossing is placed by linear interpolation, clamped to the middle
//   [Snap, 1 - Snap] of its edge, so a grid value equal (or very close) to
//   the iso-value never yields coincident points or zero-area triangles;
//   the surface moves by at most Snap of an edge there.
// - Triangles are oriented so that their normals (right-hand rule) point to
//   the high side (the direction the field grows).
//
// The work is split into slabs of z-layers that can run in parallel
// (extractSlab), then merged (mergeSlabs); marchingTetrahedra does both in
// sequence.
#pragma once

#include "Geometry2.h"

#include <array>
#include <cstdint>
#include <vector>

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

struct TriangleMesh
{
  std::vector<Point3> points;
  std::vector<std::array<std::int64_t, 3>> triangles;
};

/// What one slab found: its crossing points with their global edge ids, and
/// its triangles (indices into its points).
struct SlabSurface
{
  std::vector<std::int64_t> edges; // edge id of each point
  std::vector<Point3> points;
  std::vector<std::array<std::int64_t, 3>> triangles;
};

constexpr double MarchingTetrahedraSnap = 1e-3;

/// The surface of the voxels with lowest corner in z-layers [k0, k1).
SlabSurface extractSlab(const GridGeometry& grid, const double* values, double iso, int k0, int k1);

/// Joins slabs (in any order) into one mesh: one point per crossed edge.
TriangleMesh mergeSlabs(const std::vector<SlabSurface>& slabs);

/// The iso-surface of `values` on the grid at `iso`. Throws
/// std::invalid_argument for a grid with fewer than 2 points along an axis.
TriangleMesh marchingTetrahedra(const GridGeometry& grid, const double* values, double iso);
}
