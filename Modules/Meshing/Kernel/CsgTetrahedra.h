// The boundary of a set made of several functions at once, exactly for
// their interpolants: marching tetrahedra for a CSG set.
//
// The set is a union of clauses, each the intersection of half-spaces
// f >= 0 (or f <= 0, a negated literal) of functions sampled on a regular
// grid. Every voxel is split into the six Kuhn tetrahedra of
// KuhnTetrahedra.h, and in each tetrahedron every function is taken
// affine (interpolated from its four corners). There the set is a union of
// convex polyhedra, and its boundary is found exactly: pieces of the
// functions' planes, meeting at sharp creases where two of them are zero
// together and at corners where three are. Sampling the minimum of the
// functions instead (one field for marching tetrahedra) rounds every
// crease off, and loses a wedge where it is thinner than the grid: there
// all four corners of a tetrahedron may lie outside the set while the set
// passes through it. Here the wedge keeps its edge, down to where the
// interpolants cross.
//
// How it is found, per tetrahedron that the set neither fills nor misses:
// - The functions that matter there (the cutting set): those that change
//   sign on its corners in a clause with no literal negative at all four.
// - On the plane of each of them, the polygon of the tetrahedron is cut by
//   every other plane of the cutting set; a piece is on the boundary when
//   the set lies on one side of the plane there and not on the other
//   (decided from the sides of the other planes, exactly).
// - Points are named by what they lie on: a grid edge and a function, a
//   face of the grid's tetrahedra and two functions, a tetrahedron and
//   three; every tetrahedron that meets a point computes it the same way
//   (from the corners of its edge, face or tetrahedron, in one order), so
//   the pieces of neighbouring tetrahedra share their points.
// - Two tetrahedra sharing a face may have different cutting sets. A
//   piece's edge on the face takes the points where the other one's planes
//   cross it too, so the surface has no T-junctions; such a piece is fanned
//   from its centre. (Only a function that changes sign on the face can
//   cross it, so most faces need no look across.)
// - The set is cut to the grid: where it reaches a face of the grid, the
//   face's part inside the set is a cap, cut by the same planes and joined
//   to its neighbours' caps in the same way.
// - Where the set is two wedges touching along a crease (two blocks of two
//   faults, diagonally opposite), or two corners touching at a point where
//   three planes cross, each keeps its own points there, so every edge
//   borders two triangles and every point one fan of them.
// - A value of exactly 0 counts as positive (the grid point lies in the
//   half-space f >= 0), and a value v within k = 1e-3 of its node's largest
//   difference to an axis neighbour is pushed out to (k + |v|) / 2 on its
//   side: the interpolant's zero set keeps off the grid's points, two
//   functions that differ at the node still differ there (a series'
//   function taken at two close surfaces), and no two named points fall
//   on one place.
// - Points are numbered layer of voxels by layer, in the order each layer
//   made them: the same surface on any threads.
//
// The surface is closed and 2-manifold where the functions are in general
// position (no two zero sets along one face of the grid's tetrahedra, as
// two axis-aligned planes through a diagonal of the grid would be), and
// its triangles face out of the set.
//
// The implementation, by idea: CsgTetrahedra.cxx (the input checked, the
// layers run, their points numbered); CsgExtractor.h/.cxx (the values kept
// off 0, the clauses' signs per node, which path a voxel takes);
// CsgShortPaths.cxx (one function alone changing sign, filled caps on the
// grid's boundary); CsgGeneralPath.cxx (the planes of a tetrahedron cut by
// each other); CsgTouchingSheets.h/.cxx (touching wedges and corners);
// CsgPointNames.h (the names of points and one layer's points by name).
#pragma once

#include "GridGeometry.h"
#include "ParallelFor.h"
#include "TriangleMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
/// The half-space function >= 0, or <= 0 when negated.
struct CsgLiteral
{
  std::uint32_t function = 0;
  bool negated = false;
};

/// The intersection of its literals' half-spaces (at most 64; one with a
/// function and its negation holds only on that function's zero set, and is
/// left out).
using CsgClause = std::vector<CsgLiteral>;

struct CsgSurface
{
  TriangleMesh mesh;
  /// Per triangle, the function whose zero set it lies on (NoFunction on a
  /// cap: a face of the grid).
  std::vector<std::uint32_t> function;
  /// Per point, the functions that are zero there (one on a plane, two on
  /// a crease, three at a corner; the rest NoFunction, all three at a node
  /// of the grid on a cap, and the piece's own function at the centre of a
  /// piece fanned from it).
  std::vector<std::array<std::uint32_t, 3>> pointFunctions;
  static constexpr std::uint32_t NoFunction = 0xffffffffu;
};

/// The boundary of the union of `clauses` within the grid, function f given
/// on the grid's points by values[f] (grid.size() values, x fastest).
/// Throws std::invalid_argument for a clause of more than 64 literals, a
/// function without values or with a value that is not finite, more than 64
/// functions changing sign in one tetrahedron, or (below) a layout whose
/// rows or layers overlap. The same surface (points and triangles in the
/// same order) on any threads.
///
/// Voxels where only one function changes sign, and voxels on the grid's
/// boundary that the set fills, take short paths; `path` GeneralOnly sends
/// every voxel through the general one, which gives the same surface (for
/// tests).
enum class CsgPath
{
  Fastest,
  GeneralOnly
};
CsgSurface csgTetrahedra(const GridGeometry& grid, const std::vector<const double*>& values,
  const std::vector<CsgClause>& clauses, const ParallelFor& parallel = sequentialFor, CsgPath path = CsgPath::Fastest);

/// Bricks of BrickSize voxels a side (their nodes included) of the grid a
/// function's values are given on: what a function's least and greatest
/// values are given for (CsgFunction::bricks), so that the clauses that
/// cannot hold in a brick are not evaluated there.
constexpr int CsgBrickSize = 4;

/// A function's least and greatest value per brick, for the bricks
/// lo..hi (inclusive, brick coordinates); a brick outside them takes the
/// nearest one's (a function given over a box: the bricks that meet the
/// box; its values beyond are those of the box's nearest node).
struct CsgBricks
{
  const double* least = nullptr;
  const double* greatest = nullptr;
  std::array<int, 3> lo{ { 0, 0, 0 } }, hi{ { -1, -1, -1 } };
};

/// A function as scale * (values[n] - shift) at node n: many functions
/// may share one array of samples (a series' values, with each rock's
/// iso-value as its shift).
struct CsgFunction
{
  const double* values = nullptr;
  double scale = 1;
  double shift = 0;
  /// The largest of the values less the smallest, over the grid or more
  /// (a value beyond a thousandth of it is never pushed off 0), when the
  /// caller knows it and that every value is finite; below 0: measured
  /// (and the values checked) by csgTetrahedra.
  double spread = -1;
  /// Values given over a box of the values' grid only (a layout with the
  /// grid's node coordinates, CsgLayout::node): `values` holds the box's
  /// nodes, x fastest, and a node outside the box takes the value of the
  /// box's node nearest to it (each coordinate clamped into the box), so
  /// a large grid's function needs memory only where it is known. Then a
  /// linear term is added at every node (i, j, k) of the values' grid:
  /// (tilt[1] (j step[1] - 1) + tilt[2] (k step[2] - 1)) + tilt[0] (i step[0] - 1).
  bool boxed = false;
  std::array<int, 3> lo{ { 0, 0, 0 } }, hi{ { 0, 0, 0 } };
  std::array<double, 3> tilt{ { 0, 0, 0 } }, step{ { 0, 0, 0 } };
  /// Per brick, the least and greatest value (the tilt not included; null
  /// when not known): a clause with a literal false at every node of a
  /// brick is not evaluated there.
  CsgBricks bricks;
};
/// Where node (i, j, k) of the grid is in every function's values:
/// origin + i + rowStride * j + layerStride * k (a stride of 0: the
/// grid's own, nx and nx * ny), so that the grid may be a box of the one
/// the values were sampled on. For boxed functions and bricks, also where
/// the grid's first node is in the values' grid (node, its coordinates)
/// and the values' grid's size (nodes along each axis).
struct CsgLayout
{
  std::size_t origin = 0;
  std::size_t rowStride = 0;
  std::size_t layerStride = 0;
  std::array<int, 3> node{ { 0, 0, 0 } };
  std::array<int, 3> valuesSize{ { 0, 0, 0 } };
};
CsgSurface csgTetrahedra(const GridGeometry& grid, const std::vector<CsgFunction>& functions,
  const std::vector<CsgClause>& clauses, const ParallelFor& parallel = sequentialFor, CsgPath path = CsgPath::Fastest,
  const CsgLayout& layout = CsgLayout());
}
