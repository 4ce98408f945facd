// Folds mended after the crossings of marching tetrahedra are moved along
// their edges (RockSolids.h places each where the first term of the rock's
// CSG field reaches 0, instead of where the interpolated minimum does).
//
// A moved point may turn a triangle over, or make it degenerate, where two
// creases pass close together. Such a triangle first tries flipping one of
// its edges: with the neighbour across it in the same voxel, the quad's
// other diagonal, which moves no point. The flip is kept when
//   - both new triangles are proper (not degenerate) and face as the quad
//     does, where the points are now and where they were interpolated (so
//     taking points back later folds nothing);
//   - the new diagonal is not an edge already (the surface stays 2-manifold);
//   - neither new triangle crosses another triangle (SurfaceCrossings.h).
// Otherwise the triangle's points go back to their interpolated places, as
// marching tetrahedra put them, and lose their term (it is then the one that
// is smallest there, from the samples: marching tetrahedra interpolated the
// minimum). A flip undone for a crossing takes the quad's points back too.
//
// Every triangle lies in one voxel of the grid (its points are on the
// voxel's edges or at its corners; a flip joins two triangles of one voxel
// and keeps that), so only triangles of touching voxels can share an edge
// or cross: those are the only ones looked at, the triangles sorted by
// voxel once a flip is tried. (A triangle's voxel is that of its centre;
// marching tetrahedra's order is not quite theirs, as a triangle on a voxel
// face falls to the voxel beyond it.)
//
// Four passes at most, as before flips existed: the last only takes points
// back. Marching tetrahedra's own slivers (every point where it was
// interpolated, or within rounding of it) are left alone.
#pragma once

#include "LargeBuffer.h"
#include "MarchingTetrahedra.h"
#include "ParallelFor.h"

#include <vector>

namespace geosketch
{
struct FoldStatistics
{
  std::size_t folded = 0;   // folded triangles found, over the passes
  std::size_t flips = 0;    // flips kept
  std::size_t undone = 0;   // flips undone (they crossed another triangle)
  std::size_t restored = 0; // points taken back to their interpolated places
};

/// Mends the folds of `mesh`, whose points were at `interpolated` (as
/// marching tetrahedra on `grid` put them) before moving along their edges.
/// `term[v]` is set to -1 for every point taken back.
void mendFolds(TriangleMesh& mesh, const LargeVector<Point3>& interpolated, std::vector<int>& term,
  const GridGeometry& grid, const ParallelFor& parallel, FoldStatistics* statistics = nullptr);
}
