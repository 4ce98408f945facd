// Sharp CSG edges on a surface extracted by marching tetrahedra from the
// minimum of several terms (RockSolids.h): every vertex lies on one term (the
// surface it belongs to); an edge between vertices on different terms
// crosses their crease, so it is split at the crease point (both terms zero)
// and its triangles are re-triangulated. Split edges are shared by both
// their triangles, so a closed surface stays closed.
//
// - Not split: an edge with an end already on the other end's surface (2%
//   of the spacing), or whose crease point is a third vertex of its
//   triangles (a contact meeting an edge of the box), or between parallel
//   surfaces (a bed thinner than the grid: no crease), or with an end on no
//   surface (a vertex without a known term whose smallest term is farther
//   than a tenth of the spacing from 0).
// - The crease point: minimum-norm Gauss-Newton steps from where the two
//   terms' samples are equal along the edge, first on the trilinear
//   interpolants of the samples (cheap, to within the sampling error), then
//   with the exact functions until a step moves less than 0.2% of the spacing.
//   An edge on a face of the box keeps its point on that face.
// - It stays on its edge when the projection fails, leaves the box, moves
//   farther than the edge is long, or lands where another term of the rock
//   is negative.
// - Where moving it the whole way would fold a triangle, make one
//   degenerate, or push the surface through another part of itself
//   (SurfaceCrossings.h), it is pulled back halfway, again, and finally
//   onto its edge: the surface stays embedded.
#pragma once

#include "Hbrbf.h" // Box3
#include "MarchingTetrahedra.h"
#include "ParallelFor.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace geosketch
{
struct CreaseStatistics
{
  std::size_t splits = 0;    // edges split at a crease
  std::size_t projected = 0; // split points moved onto their crease
  std::size_t partly = 0;    // moved part of the way (the whole way would fold a triangle)
  // Of those, the creases where the surfaces meet at more than 45 degrees
  // (between their normals), and how many of their points end within 5%
  // of the spacing of both surfaces (projected, or part of the way).
  std::size_t steepSplits = 0, steepSharp = 0;
  double largestResidual = 0; // max over projected points of |term| / |grad term|, both terms, exactly
  // The surface's vertices (before splitting) that lie farther than 10% of
  // the spacing from the term they are on (from the samples): a vertex on
  // the wrong term splits the wrong edges, and its pieces fold.
  std::size_t offTheirTerm = 0;
};

/// Splits the edges of `piece` that cross a crease between its terms. The
/// terms come in groups of `termCount` (one per fault block); vertex v is on
/// term known[v] when that is >= 0, else on the smallest of group[v]'s from
/// the samples. `sampled(q, x, g)` is term q at x from the grid samples
/// (trilinear) and, when g is not null, its gradient there; `exact(q, x, g)`
/// its exact value with the gradient g; `hmin` is the
/// smallest grid spacing, `box` the model box.
void splitAtCreases(TriangleMesh& piece, std::size_t termCount, const std::vector<int>& group,
  const std::vector<int>& known, const std::function<double(std::size_t, const Point3&, Eigen::Vector3d*)>& sampled,
  const std::function<double(std::size_t, const Point3&, Eigen::Vector3d&)>& exact, double hmin, const Box3& box,
  const ParallelFor& parallel, CreaseStatistics* statistics = nullptr);
}
