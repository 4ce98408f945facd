// Sharp CSG edges on a surface extracted by marching tetrahedra from the
// minimum of several terms (RockSolids.h): every vertex lies on one term (the
// surface it belongs to); an edge between vertices on different terms
// crosses their crease, so it is split at the crease point (both terms zero,
// found with the exact functions by minimum-norm Gauss-Newton steps from
// where the two terms' samples are equal along the edge) and its triangles
// are re-triangulated. A split point stays on its edge when the projection
// fails (parallel surfaces), leaves the box, moves more than half its edge,
// or would fold a triangle or make it degenerate. Split edges are shared by
// both their triangles, so a closed surface stays closed.
#pragma once

#include "Hbrbf.h" // Box3
#include "MarchingTetrahedra.h"
#include "ParallelFor.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace geosketch
{
/// Splits the edges of `piece` that cross a crease between its terms. The
/// terms come in groups of `termCount` (one per fault block); vertex v is on
/// term known[v] when that is >= 0, else on the smallest of group[v]'s from
/// the samples. `sampled(q, x)` is term q at x from the grid samples,
/// `exact(q, x, g)` its exact value with the gradient g; `hmin` is the
/// smallest grid spacing, `box` the model box.
void splitAtCreases(TriangleMesh& piece, std::size_t termCount, const std::vector<int>& group,
  const std::vector<int>& known, const std::function<double(std::size_t, const Point3&)>& sampled,
  const std::function<double(std::size_t, const Point3&, Eigen::Vector3d&)>& exact, double hmin, const Box3& box,
  const ParallelFor& parallel);
}
