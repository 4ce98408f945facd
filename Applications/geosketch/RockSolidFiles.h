// The rock solids of a map model (one block per rock, as vtkSeriesCSG and
// RockSolidBlocks.h make them) written as `build` writes them: .vtm (VTK
// XML multiblock), .ts (GOCAD TSurf, one TSURF per rock, then a TSolid per
// rock when the blocks have volumes) or .obj (one object per rock), each
// rock in its block's colour; to a temporary name, then renamed.
#pragma once

#include <memory>
#include <string>
#include <vector>

class vtkMultiBlockDataSet;

namespace geosketch
{
struct LegendRock;
struct RockSolid;
struct TetrahedralMesh;
}

namespace geosketch::cli
{
/// Writes `blocks` to `path` by its extension (.vtm, .ts or .obj); throws
/// DocumentError for another extension.
void writeRockSolids(vtkMultiBlockDataSet* blocks, const std::string& path);

/// The same written rock by rock, as the rocks are made (rockSolids with a
/// sink), so that a large model's solids are never all in memory: add()
/// each solid (from any thread, in any order) with its tetrahedral solid
/// when volumes are written, then finish() writes what ties them together
/// and moves everything into place (the .vtm file and its folder; .ts and
/// .obj keep the surfaces and write the file at the end). Nothing is left
/// behind when finish() is not reached or fails. For .vtm each rock is
/// written on a thread of the writer's own while the caller goes on (the
/// next rock is meshed as the last is written); add() waits for the rock
/// before to be written, so one rock at a time is in the writer's hands,
/// and throws what writing an earlier rock threw.
class RockSolidsWriter
{
public:
  RockSolidsWriter(const std::string& path, const std::vector<LegendRock>& legend, bool volumes);
  ~RockSolidsWriter();
  RockSolidsWriter(const RockSolidsWriter&) = delete;
  RockSolidsWriter& operator=(const RockSolidsWriter&) = delete;

  void add(RockSolid&& solid, const TetrahedralMesh* volume);
  /// Throws std::runtime_error naming the file when it cannot be written.
  void finish();

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
};
}
