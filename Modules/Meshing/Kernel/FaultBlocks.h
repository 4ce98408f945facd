// The fault blocks of a geologic model on its grid (ModelGrid.h): every
// fault sampled, youngest first, and each node's block, the bit mask of the
// faults whose hanging wall it lies on (GeologicModel::blockOf), taken at
// the node restored through the younger faults.
//
// - Fault f is smooth within each block of the younger faults, so it is
//   sampled once per such block, in a narrow band around its zero
//   (NarrowBandSampling.h), on that block's nodes.
// - A block's ghosts are the nodes of other blocks next to it (the
//   26-neighbourhood): the far ends of the grid edges its surfaces may
//   cross. There its functions are needed as in the block (continued across
//   its faults), so that every function is smooth where the real one jumps;
//   the faults' values at the ghosts are kept here (exactly, they are few).
// - A block may also lie between the nodes: where two faults cross within a
//   voxel, the linear interpolants of their functions (what the rock solids
//   are extracted from, on the voxel's Kuhn tetrahedra) may realise a
//   combination of sides that no node of the grid has (a wedge thinner than
//   the grid; or the sliver between two faults on one surface). It is a
//   block all the same, without a node of its own: each voxel where it is
//   realised is found (`hidden`) and its eight nodes are the block's
//   ghosts, so that its functions are sampled there as in the block and
//   every rock has a clause for its wedge. (Found with a margin for what
//   the extraction does to the values: the tilt of coinciding classes,
//   FunctionClasses.h, and the push off 0, CsgTetrahedra.h.) A model whose
//   every such combination has nodes gets nothing more.
#pragma once

#include "LargeBuffer.h"
#include "ModelGrid.h"
#include "NarrowBandSampling.h"
#include "NodeSlots.h"
#include "ParallelFor.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
struct FaultBlocks
{
  /// The faults' ids (GeologicModel::faultFunctionId), youngest first: the
  /// blocks of another model with the same ids on the same grid are these.
  std::vector<std::uint64_t> faultIds;
  LargeVector<std::uint64_t> mask;        // per node, its block's mask
  std::vector<std::uint64_t> blocks;      // the masks found (at nodes or between them), sorted
  LargeVector<std::uint32_t> blockOfNode; // per node, its block's index
  /// Per fault, its value at every node as in the node's own block.
  std::vector<UninitializedLargeVector<double>> faultValue;
  /// Per block, its ghosts (sorted), and where each is among them.
  std::vector<std::vector<std::size_t>> ghosts;
  std::vector<NodeSlots> ghostSlots;
  /// Per block and fault, the fault's value at each ghost as in the block.
  std::vector<std::vector<std::vector<double>>> faultAtGhosts;
  /// Per block, for a block without a node of its own, the voxels (their
  /// lowest node, sorted) where the faults' interpolants realise it; their
  /// corners are its ghosts. Empty for every block that has nodes.
  std::vector<std::vector<std::size_t>> hidden;
  /// Per block, the box of its own nodes and ghosts: lowest i, j, k, then
  /// highest (the highest -1 for a block with no node).
  std::vector<std::array<int, 6>> boxes;
  NarrowBandStatistics statistics;

  std::size_t blockIndex(std::uint64_t m) const;
  /// Where node p is among block b's ghosts, or -1.
  std::ptrdiff_t ghostSlot(std::size_t b, std::size_t p) const { return ghostSlots[b].find(p); }
  /// 1 at block b's own nodes, 2 at its ghosts, 0 elsewhere (the flags a
  /// narrow-band sampling of the block's functions takes).
  UninitializedLargeVector<char> neededBy(std::size_t b, const ParallelFor& parallel) const;
};

/// The fault blocks of `model` on `grid`, the faults sampled exactly every
/// `coarseStep` nodes and near their zeros (NarrowBandOptions::step).
/// Throws std::invalid_argument for a model of more than 64 faults.
FaultBlocks sampleFaultBlocks(const GeologicModel& model, const ModelGrid& grid, int coarseStep, const ParallelFor& parallel);
}
