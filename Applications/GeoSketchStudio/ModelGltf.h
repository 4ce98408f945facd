// The rock solids of a map (blocks as RockSolidBlocks.h makes them: one
// closed surface per rock, its colour in the field data `Color`) as a glTF
// 2.0 file (TexturedMeshFiles.h): one node and mesh per rock, named by the
// rock, flat-shaded (each triangle its own normal, as the solids' faces are
// planes meeting at sharp edges), in the rock's colour.
#pragma once

#include <string>

class vtkMultiBlockDataSet;

namespace geosketch::studio
{
/// The glTF text of `solids`.
std::string modelGltf(vtkMultiBlockDataSet* solids);
}
