// The rock solids of a map model (one block per rock, as vtkSeriesCSG and
// RockSolidBlocks.h make them) written as `build` writes them: .vtm (VTK
// XML multiblock), .ts (GOCAD TSurf, one TSURF per rock, then a TSolid per
// rock when the blocks have volumes) or .obj (one object per rock), each
// rock in its block's colour; to a temporary name, then renamed.
#pragma once

#include <string>

class vtkMultiBlockDataSet;

namespace geosketch::cli
{
/// Writes `blocks` to `path` by its extension (.vtm, .ts or .obj); throws
/// DocumentError for another extension.
void writeRockSolids(vtkMultiBlockDataSet* blocks, const std::string& path);
}
