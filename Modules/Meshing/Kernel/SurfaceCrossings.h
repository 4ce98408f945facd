// Where a triangulated surface crosses itself: which of some of its
// triangles meet another of its triangles other than at the corners or
// along the edges they share. Crease splitting (CreaseSplitting.h) moves
// points off their edges and checks with this that the surface stays
// embedded (a closed surface that crosses itself cannot be capped by a
// plane cut, filled with tetrahedra, or read as a solid elsewhere).
#pragma once

#include "MarchingTetrahedra.h" // TriangleMesh
#include "ParallelFor.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
/// For each of `suspects` (indices into mesh.triangles), 1 when it crosses
/// another triangle of `mesh`: a triangle sharing no corner with it that it
/// meets, or one sharing a single corner whose opposite edge meets it (or
/// the reverse). Triangles sharing an edge are not compared (a fold about
/// the edge is a flip, which the caller checks by orientation). Candidates
/// are found through a uniform grid of cells `cell` wide over the suspects'
/// bounding box; the predicates are CGAL's exact ones.
std::vector<char> crossingTriangles(
  const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, double cell, const ParallelFor& parallel);
}
