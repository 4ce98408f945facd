// The layer blocks as closed solids: the section face of each block (its
// triangles of the section mesh) at z = 0 and its copy at z = depth, joined
// by walls along the block's outline, every triangle turned outward.
// Texture coordinates: the faces take the section's conformal map; a wall
// takes the face's coordinates at its edge and carries them on around the
// corner by the distance from z = depth ("side faces follow the
// extrusion"): u for the walls at the ends, v for those facing up or down. Points are repeated where the texture is discontinuous
// (face to wall, piece to piece across a fault), with identical coordinates.
#pragma once

#include "LayerTexturing.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
enum class SolidFace : std::uint8_t
{
  Section, // z = 0
  Copy,    // z = depth
  Wall,    // along the outline, facing sideways or down
  Upper,   // along the outline, facing up: the block's upper surface inside the section
  Top      // the wall on the section's top edge (the model's top surface)
};

struct LayerBlockSolid
{
  int layer = 0;
  int index = 0;  // among the layer's blocks, left to right
  int blocks = 1; // how many the layer has
  std::vector<Point3> points;
  std::vector<Point2> uv; // per point, in section units
  std::vector<std::array<int, 3>> triangles;
  std::vector<SolidFace> faces; // per triangle
};

/// One solid per block of the mesh, in the order of mesh.blocks.
std::vector<LayerBlockSolid> extrudeBlocks(
  const SectionMesh& mesh, const SectionTexture& texture, double depth, double height);

/// The volume a closed, outward solid encloses (divergence theorem).
double enclosedVolume(const LayerBlockSolid& solid);
}
