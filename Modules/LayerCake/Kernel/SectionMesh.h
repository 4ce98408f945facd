// The section triangulated: one constrained Delaunay triangulation of the
// whole section with every boundary and fault as constraints, so neighbouring
// layers share their boundary's vertices; each triangle labelled with its
// layer, its layer block (a connected part of a layer: a fault that
// separates a layer completely makes two) and its texture piece (a block cut
// along the faults: textures are discontinuous there).
#pragma once

#include "LayerCakeModel.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
struct SectionMeshOptions
{
  /// The longest edge of the triangulation before the 1-to-4 refinement;
  /// 0 takes 1/40 of the section's diagonal.
  double edgeLength = 0.0;
  /// CGAL's shape bound B (0.125: no angle under 20.7 degrees).
  double shapeBound = 0.125;
};

struct SectionMesh
{
  std::vector<Point2> points;
  std::vector<std::array<int, 3>> triangles; // counter-clockwise
  /// The triangle across the edge opposite corner i; -1 on the section's edge.
  std::vector<std::array<int, 3>> neighbors;
  /// Bit i: the edge opposite corner i lies on a fault.
  std::vector<std::uint8_t> faultEdges;
  std::vector<int> layer, block, piece; // per triangle

  struct Block
  {
    int layer = 0;
    int index = 0; // among its layer's blocks, left to right
  };
  std::vector<Block> blocks;
  std::vector<int> pieceBlock; // per piece
  /// How many blocks each layer has (0 for a layer with no area).
  std::vector<int> blocksPerLayer;
};

/// The section of the model triangulated and labelled (CGAL CDT, refined).
SectionMesh meshSection(const LayerCakeModel& model, const SectionMeshOptions& options = {});

/// Each triangle split into four at its edges' midpoints; labels, neighbours
/// and fault edges carried over. Shared edges are split once, so the mesh
/// stays conforming.
SectionMesh refineOneToFour(const SectionMesh& mesh);

/// The area of each layer (summed over its triangles).
std::vector<double> layerAreas(const SectionMesh& mesh, int layers);
}
