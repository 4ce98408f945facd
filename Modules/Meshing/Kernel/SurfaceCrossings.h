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
#include <cmath>
#include <cstdint>
#include <vector>

namespace geosketch
{
/// The triangles of a surface near some of its triangles (the suspects),
/// indexed in a uniform grid of cells `cell` wide over the suspects'
/// bounding box, to ask repeatedly which suspects cross another triangle
/// while points move: point v >= sweepFrom may move anywhere on the segment
/// from where it is to sweep[v - sweepFrom], and the index holds for all
/// those places. (The mesh's triangles must stay the same.)
class CrossingIndex
{
public:
  CrossingIndex(const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, const std::vector<Point3>& sweep,
    std::size_t sweepFrom, double cell, const ParallelFor& parallel);
  /// As crossingTriangles, for suspects among those the index was made for,
  /// at the points' present places.
  std::vector<char> crossing(const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, const ParallelFor& parallel) const;
  /// The same, giving for each suspect the first triangle (in the mesh) it crosses, or -1. (A
  /// pair of suspects is looked at once, and both learn of their crossing.)
  std::vector<std::int64_t> partners(
    const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, const ParallelFor& parallel) const;

private:
  bool range(const Point3& lo, const Point3& hi, std::array<std::int64_t, 6>& cells) const;
  std::size_t cellIndex(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    return static_cast<std::size_t>(i + Cells[0] * (j + Cells[1] * k));
  }
  /// The cell along `axis` holding coordinate x, clamped to the grid (as
  /// range gives it: the same rounding).
  std::int64_t cellOf(int axis, double x) const
  {
    const double last = static_cast<double>(Cells[static_cast<std::size_t>(axis)] - 1);
    const double c = std::floor((x - Low(axis)) * InverseSize);
    return static_cast<std::int64_t>(c < 0 ? 0 : c > last ? last : c);
  }
  Point3 Low = Point3::Zero();
  double Size = 1, InverseSize = 1;
  std::array<std::int64_t, 3> Cells{ { 1, 1, 1 } };
  bool isTouched(std::size_t cell) const { return (Touched[cell >> 6] >> (cell & 63)) & 1; }
  /// A touched cell's number among the touched cells.
  std::size_t slotOf(std::size_t cell) const
  {
    const std::uint64_t below = Touched[cell >> 6] & ((std::uint64_t(1) << (cell & 63)) - 1);
    return Rank[cell >> 6] + static_cast<std::size_t>(__builtin_popcountll(below));
  }
  std::vector<std::uint64_t> Touched; // a bit per cell: may a suspect be in it
  std::vector<std::uint32_t> Rank;    // per word of Touched, the touched cells before it
  std::vector<std::uint32_t> Near;    // the triangles that may be in a touched cell
  std::vector<std::uint32_t> Start;   // per touched cell, where its entries begin (and the end)
  std::vector<std::uint32_t> Entry;   // indices into Near, cell by cell
};

/// For each of `suspects` (indices into mesh.triangles), 1 when it crosses
/// another triangle of `mesh`: a triangle sharing no corner with it that it
/// meets, or one sharing a single corner whose opposite edge meets it (or
/// the reverse), or one sharing an edge that lies folded flat onto it (in
/// its plane, on the same side of the edge). Candidates
/// are found through a uniform grid of cells `cell` wide over the suspects'
/// bounding box; the predicates are CGAL's exact ones.
std::vector<char> crossingTriangles(
  const TriangleMesh& mesh, const std::vector<std::size_t>& suspects, double cell, const ParallelFor& parallel);

/// Whether triangles s and t of `mesh` (indices into mesh.triangles) cross,
/// as crossingTriangles says, for callers that know the candidates.
bool trianglesCross(const TriangleMesh& mesh, std::size_t s, std::size_t t);
}
