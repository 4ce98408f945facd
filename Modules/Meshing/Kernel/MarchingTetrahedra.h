// Iso-surface extraction by marching tetrahedra on a regular grid.
//
// Every voxel is split into six tetrahedra around its main diagonal (the
// Kuhn / Freudenthal split: the paths from the voxel's lowest corner to its
// highest along the three axes in every order), so each face of the grid is
// cut along the diagonal from its lowest to its highest corner in every voxel
// that shares it: neighbours agree, and the surface is watertight and
// 2-manifold (every edge of the surface inside the grid borders exactly two
// triangles), with none of the ambiguous cases of marching cubes. (The
// split's tables: KuhnTetrahedra.h; the grid and the mesh: GridGeometry.h,
// TriangleMesh.h.)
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
// Two ways to run it, giving the same surface (the same points, in another
// order, and the same triangles):
// - slabs of z-layers that can run in parallel (extractSlab), then merged by
//   sorting their edge ids (mergeSlabs);
// - the fast path (marchingTetrahedra with a ParallelFor, or
//   MarchingTetrahedraExtraction for callers that own the output arrays),
//   after vtkFlyingEdges3D: one pass classifies the nodes (one byte each) and
//   finds per x-row the first and last crossed x-edge; one pass over the rows
//   of voxels trims each to the range [begin, end) that can hold crossed
//   voxels and counts its triangles and the crossed edges of the node rows it
//   owns; prefix sums give every row its first point and triangle; then the
//   points and the triangles are written straight into the final arrays, the
//   point of a crossed edge numbered from its row's count (no sort, no map).
//   Inside a range, voxels with all corners on one side are skipped eight at
//   a time, and each row of voxels prefetches the values the next one reads.
//   The quadrilateral of a tetrahedron with two corners on each side is split
//   along its shorter diagonal, as in extractSlab, and the orientation of
//   every triangle comes from a case table (it is fixed by which corners are
//   high, and the sign of the spacings).
#pragma once

#include "GridGeometry.h"
#include "TriangleMesh.h"

#include "Geometry2.h"
#include "ParallelFor.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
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

/// The iso-surface of `values` on the grid at `iso`, on the calling thread
/// (the fast path with sequentialFor). Throws std::invalid_argument for a
/// grid with fewer than 2 points along an axis.
TriangleMesh marchingTetrahedra(const GridGeometry& grid, const double* values, double iso);

/// The same surface by the fast path, its passes run with `parallel`. Points
/// are ordered by node row (y, then z), then edge direction, then x; the
/// triangles by voxel (x, then y, then z), whatever the threads.
TriangleMesh marchingTetrahedra(
  const GridGeometry& grid, const double* values, double iso, const ParallelFor& parallel);

/// The fast path in two steps for callers that own the output arrays (the VTK
/// filter): extract classifies and counts, fill writes. `values` must
/// outlive the run. An object can run again and again: it keeps its buffers
/// (no allocation when the grid does not grow).
class MarchingTetrahedraExtraction
{
public:
  explicit MarchingTetrahedraExtraction(const ParallelFor& parallel);
  /// Constructs, then extract(grid, values, iso).
  MarchingTetrahedraExtraction(const GridGeometry& grid, const double* values, double iso, const ParallelFor& parallel);
  ~MarchingTetrahedraExtraction();

  /// Classifies the nodes and counts the points and triangles, replacing the
  /// last run. Throws std::invalid_argument (leaving the last run) for a grid
  /// with fewer than 2 points along an axis.
  void extract(const GridGeometry& grid, const double* values, double iso);
  MarchingTetrahedraExtraction(const MarchingTetrahedraExtraction&) = delete;
  MarchingTetrahedraExtraction& operator=(const MarchingTetrahedraExtraction&) = delete;

  std::int64_t numberOfPoints() const { return PointCount; }
  std::int64_t numberOfTriangles() const { return TriangleCount; }

  /// Writes 3 * numberOfPoints() coordinates (x, y, z of each point) and
  /// 3 * numberOfTriangles() point ids. Points are computed in double; with
  /// Real = float they are rounded, and the diagonal of a quadrilateral is
  /// chosen on the rounded points (so in a near tie it may differ from the
  /// double result). Instantiated for Real = float, double and Index =
  /// std::int32_t, std::int64_t, long long (Index must hold the point ids
  /// and 3 * numberOfTriangles()).
  template <typename Real, typename Index>
  void fill(Real* points, Index* triangles) const;

private:
  struct Row
  {
    int begin = 0, end = 0; // voxels [begin, end) of the row may be crossed
  };
  GridGeometry Grid;
  const double* Values = nullptr;
  double Iso = 0;
  ParallelFor Parallel;
  int Orientation = 1; // sign of the product of the spacings
  std::vector<std::uint8_t> Side;          // 1 where value >= iso, per node
  std::vector<double> Coordinates[3];      // of the grid points along x, y, z
  std::vector<int> XFirst, XLast;          // per node row: first and last crossed x-edge
  std::vector<Row> Rows;                   // per row of voxels
  std::vector<std::int64_t> FirstPoint;    // per node row and direction, then the total
  std::vector<std::int64_t> FirstTriangle; // per row of voxels, then the total
  std::int64_t PointCount = 0, TriangleCount = 0;
};
}
