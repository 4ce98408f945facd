// Where the set of csgTetrahedra (CsgTetrahedra.h) is two wedges touching
// along a line (two blocks of two faults, diagonally opposite), or two
// corners touching at a point where three planes cross: each keeps its own
// points there, so that every edge of the surface borders two triangles and
// every point one fan of them.
//
// - While a tetrahedron's pieces are made (CsgGeneralPath.cxx), the points
//   where that may be are marked: the ends of an edge along a function that
//   more than two pieces share, and (three or more cutting functions) the
//   points where three functions are zero.
// - Once the whole surface is numbered, separateTouchingSheets parts the
//   triangles around each marked point into fans and gives every fan but
//   the first a copy of the point.
//
// (Internal to the meshing kernel: not installed.)
#pragma once

#include "CsgExtractor.h"
#include "CsgTetrahedra.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
namespace csg
{
/// Marks (in out.suspects, adding the points to the layer) the points of a
/// tetrahedron's pieces, made with `cutting` functions in its cutting set
/// (two or more), where the set may pinch. `creases` is work space.
void markTouchingSuspects(const std::vector<Piece>& pieces, const std::vector<Vertex>& pool, std::size_t cutting,
  std::vector<std::array<int, 2>>& creases, LayerOutput& out);

/// Where the set is two wedges touching along a crease, four triangles
/// share each of its edges; where two corners touch at a point, its
/// triangles make two fans. At each suspect point its triangles are joined
/// into fans through the edges they share (of four around an edge, each
/// wedge's pair: the two with the wedge between them, around the edge),
/// and every fan but the first gets a copy of the point (appended to the
/// points, with the same point functions): each wedge or corner has its own
/// points there. Each crease's pairing is decided once, for both its ends.
/// Where slivers of nearly equal functions turn the angles about an edge,
/// their pairing may leave the crease whole (one fan at each end): the
/// creases joined by their points then take, together, the pairings that
/// part the most of them and give their points the most fans (the angles'
/// pairing where that is as good). A suspect whose triangles make one fan
/// is left as it is; suspects may repeat.
void separateTouchingSheets(CsgSurface& surface, std::vector<std::int64_t> suspects);
}
}
