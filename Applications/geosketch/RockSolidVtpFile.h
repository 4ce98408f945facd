// One rock's solid as a VTK XML PolyData file (.vtp), written straight from
// the kernel's mesh: the file vtkXMLPolyDataWriter writes for the block
// rockSolidBlock makes of it (RockSolidBlocks.h: points, triangles, cell
// data rock, series and color, field data Volume, AgeRank, Color and
// Pattern), appended raw data in LZ4 blocks with UInt32 headers, byte for
// byte, without making the block.
//
// Why: the block's cell data `rock` is a string per triangle, and a
// vtkStringArray holds each as a std::string of its own (a heap block for
// a name longer than 15 characters). A map of 7.8 million triangles made
// and let go that many strings on the writer's thread, beside the meshing
// on both cores (a tenth of `geosketch build`'s time on the Hamersley map).
// Here the names are repeated into each 32 KB block as it is compressed,
// and the points and triangles compressed from the mesh itself.
#pragma once

#include "ModelLegend.h"
#include "RockSolids.h"

#include <filesystem>

namespace geosketch::cli
{
/// Writes `solid` to `file` as vtkXMLPolyDataWriter writes
/// rockSolidBlock(solid, rock) in appended, unencoded mode with LZ4
/// compression, and returns true; false, writing nothing, for a solid
/// without triangles or one whose ids 32 bits do not hold (VTK's writer
/// writes those). Throws std::runtime_error when the file cannot be
/// written.
bool writeRockSolidVtp(const RockSolid& solid, const LegendRock& rock, const std::filesystem::path& file);
}
