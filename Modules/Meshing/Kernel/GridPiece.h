// A piece of a model's grid, for running the model on several processes
// (MPI): each process samples and meshes the nodes of its piece only, and
// the pieces together give what the whole grid gives (the same nodes with
// the same values, the same rocks and volumes).
//
// The grid is split along the longer of its horizontal axes (every piece
// spans the model's whole height, so that a rock's place in the column and
// its exploded view do not depend on the piece), at multiples of the coarse
// step of the narrow-band sampling (NarrowBandSampling.h): each coarse cell
// lies in one piece and is sampled as in the whole grid, so every node lies
// on the side of every surface the whole grid puts it (near a face between
// pieces, a node far from any surface may be interpolated from other
// nodes). Neighbouring pieces share one plane of nodes. The rock volumes of
// the pieces add up to the whole grid's within about 3e-7 of the box where a
// face between pieces crosses a fault block near a rock's edge (Fig. 14 in 3
// pieces at 40 x 40 x 16), within 1e-10 to 2e-9 in the cases measured
// otherwise (Fig. 14 and Hamersley in 2 pieces); Hamersley in 4 pieces at 50 x
// 50 x 18, pieces one or two coarse cells wide, differs by 1.2e-5.
#pragma once

#include "Hbrbf.h" // Box3
#include "TriangleMesh.h"

#include <array>

namespace geosketch
{
struct GridPiece
{
  std::array<int, 3> whole{ { 0, 0, 0 } };        // nodes across the model box
  std::array<int, 6> nodes{ { 0, -1, 0, -1, 0, -1 } }; // first and last node along x, y, z (inclusive)

  bool empty() const { return nodes[1] < nodes[0] || nodes[3] < nodes[2] || nodes[5] < nodes[4]; }
  bool isWhole() const
  {
    return nodes[0] == 0 && nodes[2] == 0 && nodes[4] == 0 && nodes[1] == whole[0] - 1 && nodes[3] == whole[1] - 1 &&
      nodes[5] == whole[2] - 1;
  }
  /// Nodes of the piece along each axis.
  std::array<int, 3> resolution() const
  {
    return { nodes[1] - nodes[0] + 1, nodes[3] - nodes[2] + 1, nodes[5] - nodes[4] + 1 };
  }
  /// The piece's box within the model box (the model box's own faces exactly).
  Box3 box(const Box3& model) const;
};

/// Piece `piece` of `pieces` (0 <= piece < pieces) of the grid of nx x ny x
/// nz nodes with this coarse step. More pieces than coarse cells along the
/// split axis leave some pieces empty. Throws std::invalid_argument for a
/// piece out of range or a grid of fewer than 2 nodes along an axis.
GridPiece gridPiece(int nx, int ny, int nz, int coarseStep, int piece, int pieces);

/// The mesh without the triangles that lie on the piece's faces inside the
/// model box (within 1e-6 of a node spacing): the caps a piece's solids
/// have where the next piece goes on. The points are kept.
void dropInnerCaps(TriangleMesh& mesh, const GridPiece& piece, const Box3& model);
}
