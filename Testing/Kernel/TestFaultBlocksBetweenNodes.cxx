// Fault blocks that lie between the grid's nodes (FaultBlocks.h): where two
// faults cross within a voxel, or coincide, the faults' interpolants may
// realise a combination of sides that no node has. It is a block all the
// same, with the functions sampled at the voxels where it lies, so that the
// rocks cover it and the solids tile the box. The cases are FuzzRockSolids'
// (Testing/Data/FuzzCrashes/rocksolids-*.json, with its model options) and
// the Hamersley map at coarse grids. And a rock's box of nodes reaches the
// wedges of it across a fault that only other blocks' nodes are near.
#include "LoopImport.h"
#include "MapDocumentIO.h"
#include "ModelProbes.h"
#include "ModelSampler.h"
#include "RockSolids.h"
#include "SolidProbes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
/// A reproducer's model, built as FuzzRockSolids builds it.
GeologicModel fuzzCaseModel(const std::string& file)
{
  const MapDocument doc = readMapDocument(GEOSKETCH_TESTING_DATA_DIR "/FuzzCrashes/" + file);
  GeologicModelOptions options;
  options.contactSpacing = 0.05 * doc.map.bounds.diagonal(); // (FuzzRockSolids' own)
  return GeologicModel::build(doc, interpretMap(doc), nullptr, options);
}

/// The volume a closed surface holds, about the box's centre (the rounding
/// of points far from the origin kept out).
double volumeAbout(const TriangleMesh& m, const Point3& centre)
{
  double v = 0;
  for (const auto& t : m.triangles)
    v += (m.points[t[0]] - centre).dot((m.points[t[1]] - centre).cross(m.points[t[2]] - centre)) / 6.0;
  return v;
}

/// The solids at nx x ny x nz: every one closed and oriented; their
/// volumes against the box's, as a share of it.
double tilingError(const GeologicModel& model, int nx, int ny, int nz, int coarseStep, const std::string& what)
{
  RockSolidsOptions options;
  options.nx = nx, options.ny = ny, options.nz = nz;
  options.coarseStep = coarseStep;
  const Point3 centre = 0.5 * (model.box().min + model.box().max);
  double total = 0;
  for (const RockSolid& s : rockSolids(model, options))
  {
    EXPECT_EQ(badEdges(s.mesh), 0) << what << ": rock " << model.rockNames()[static_cast<std::size_t>(s.rock)];
    total += volumeAbout(s.mesh, centre);
  }
  return (total - boxVolume(model)) / boxVolume(model);
}

/// The number of the grid's nodes in block `mask`, and whether it is a
/// block at all.
std::size_t nodesOfBlock(const FaultBlocks& blocks, std::uint64_t mask, bool* found)
{
  *found = std::binary_search(blocks.blocks.begin(), blocks.blocks.end(), mask);
  return static_cast<std::size_t>(std::count(blocks.mask.begin(), blocks.mask.end(), mask));
}
}

TEST(FaultBlocksBetweenNodes, AWedgeOfTwoFaultsBetweenTheNodesIsABlock)
{
  // Two faults cross near the map's south edge; at 6 x 6 x 6 the footwall
  // of both (block 0) holds no node of the grid: it is a block without
  // nodes, realised in two voxels, whose nodes are its ghosts.
  const GeologicModel model = fuzzCaseModel("rocksolids-block-without-nodes.json");
  ASSERT_EQ(model.faults().size(), 2u);
  ModelSampler sampler;
  const auto samples = sampler.sample(model, 6, 6, 6, 1, sequentialFor);
  const FaultBlocks& blocks = *samples->blocks;
  bool found = false;
  EXPECT_EQ(nodesOfBlock(blocks, 0, &found), 0u);
  ASSERT_TRUE(found) << "the footwall of both faults is no block";
  const std::size_t b = blocks.blockIndex(0);
  EXPECT_FALSE(blocks.hidden[b].empty());
  for (const std::size_t v0 : blocks.hidden[b])
  {
    int c[3];
    samples->grid.coordinates(v0, c);
    for (int d = 0; d < 8; ++d)
      EXPECT_GE(blocks.ghostSlot(b, samples->grid.index(c[0] + (d & 1), c[1] + ((d >> 1) & 1), c[2] + ((d >> 2) & 1))), 0)
        << "a corner of a voxel of the block is not its ghost";
  }
  // Blocks with nodes have no voxel of this kind.
  for (std::size_t k = 0; k < blocks.blocks.size(); ++k)
    if (k != b)
      EXPECT_TRUE(blocks.hidden[k].empty());
  // The solids tile the box (0.14% of it was in no rock).
  EXPECT_NEAR(tilingError(model, 6, 6, 6, 1, "6x6x6"), 0.0, 1e-9);
}

TEST(FaultBlocksBetweenNodes, TheCrossingFaultsTileTheBoxAtEveryResolution)
{
  // The same map at 5 to 14 points a side, cubes and not, coarse steps 1
  // and 8: wherever the wedge falls, the solids add up to the box.
  const GeologicModel model = fuzzCaseModel("rocksolids-block-without-nodes.json");
  for (int n = 5; n <= 14; ++n)
    for (const int step : { 1, 8 })
      EXPECT_NEAR(tilingError(model, n, n, n, step, std::to_string(n)), 0.0, 1e-9) << n << " points a side, step " << step;
  for (const auto& [nx, ny, nz] : { std::array<int, 3>{ 6, 8, 7 }, std::array<int, 3>{ 8, 6, 6 }, std::array<int, 3>{ 7, 6, 8 } })
    EXPECT_NEAR(tilingError(model, nx, ny, nz, 1, "box"), 0.0, 1e-9) << nx << "x" << ny << "x" << nz;
}

TEST(FaultBlocksBetweenNodes, AFaultDrawnTwiceLeavesNoHollowSheet)
{
  // A normal fault given twice: the nodes are in the footwall of both or
  // the hanging wall of both, and the sliver between the two surfaces (one
  // restored through the other, the two tilted apart) holds no node. Both
  // mixed blocks are blocks without nodes, and the solid has no hollow
  // sheet along the fault (it was 1e-7 of the box short).
  const GeologicModel model = fuzzCaseModel("rocksolids-fault-drawn-twice.json");
  ASSERT_EQ(model.faults().size(), 2u);
  ModelSampler sampler;
  const auto samples = sampler.sample(model, 9, 9, 9, 1, sequentialFor);
  for (const std::uint64_t mixed : { 1u, 2u })
  {
    bool found = false;
    EXPECT_EQ(nodesOfBlock(*samples->blocks, mixed, &found), 0u);
    EXPECT_TRUE(found) << "block " << mixed << " is none";
  }
  for (int n = 5; n <= 12; ++n)
    EXPECT_NEAR(tilingError(model, n, n, n, 1, std::to_string(n)), 0.0, 1e-9) << n << " points a side";
}

TEST(FaultBlocksBetweenNodes, TheHamersleyMapTilesItsBoxAtCoarseGrids)
{
  // The Hamersley map's six faults: at 24 x 24 x 9 two combinations of
  // sides lie between the nodes only (1.4e-4 of the box was in no rock), at
  // 20 x 20 x 7 and 30 x 30 x 11 one (4e-6). Every solid is closed too (a
  // few had a few edges used twice one way, where a sliver of a piece was
  // turned inside).
  const MapDocument doc = importLoop(GEOSKETCH_SHARED_DIR "/data/peers/loopstructural_geological_map", true);
  const GeologicModel model = buildModel(doc).model;
  for (const auto& [n, nz] : { std::pair<int, int>{ 20, 7 }, std::pair<int, int>{ 24, 9 }, std::pair<int, int>{ 30, 11 } })
    EXPECT_NEAR(tilingError(model, n, n, nz, 8, "Hamersley"), 0.0, 1e-9) << n << "x" << n << "x" << nz;
}

TEST(FaultBlocksBetweenNodes, AModelWhoseBlocksHaveNodesGetsNoMore)
{
  // Fig. 14's two faults at 50 x 50 x 18: every combination of sides the
  // interpolants realise has nodes, and nothing is added.
  const BuiltModel m = buildModel(readMapDocument(GEOSKETCH_DATA_DIR "/maps/fig14-complex.json"));
  ModelSampler sampler;
  const auto samples = sampler.sample(m.model, 50, 50, 18, 8, sequentialFor);
  const FaultBlocks& blocks = *samples->blocks;
  ASSERT_EQ(blocks.blocks.size(), 4u);
  for (std::size_t b = 0; b < blocks.blocks.size(); ++b)
  {
    bool found = false;
    EXPECT_GT(nodesOfBlock(blocks, blocks.blocks[b], &found), 0u);
    EXPECT_TRUE(blocks.hidden[b].empty());
  }
}

TEST(RockBoxesAcrossFaults, ARockInAWedgeAcrossAFaultIsInItsBox)
{
  // Two reverse faults crossing, every block with nodes: a rock goes on
  // across a fault into a wedge of a block near none of that block's nodes
  // where the rock is, so the rock's box of nodes, made from the nodes'
  // values in their own blocks, missed the wedge's voxels (2.6e-7 of the
  // box short at 11 to 24 points a side). The block's values at its ghosts
  // reach the box.
  const GeologicModel model = fuzzCaseModel("rocksolids-rock-box-misses-a-wedge.json");
  ASSERT_EQ(model.faults().size(), 2u);
  EXPECT_NEAR(tilingError(model, 12, 9, 12, 4, "12x9x12"), 0.0, 1e-9);
  for (int n = 11; n <= 16; ++n)
    for (const int step : { 1, 4 })
      EXPECT_NEAR(tilingError(model, n, n, n, step, std::to_string(n)), 0.0, 1e-9) << n << " points a side, step " << step;
}
