// A series of a geologic model sampled on its grid, per fault block: at
// every node as in the node's own block, and at each block's ghosts as in
// that block (the block's geometry continued across its faults, so the
// function is smooth there where the real one jumps; FaultBlocks.h). In a
// narrow band around the bases of its rocks exactly, interpolated elsewhere
// (NarrowBandSampling.h).
#pragma once

#include "FaultBlocks.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
struct SeriesSamples
{
  int series = -1;             // index into the model's series
  std::uint64_t seriesId = 0;  // GeologicModel::seriesFunctionId
  std::vector<double> isoValues; // the bases of its rocks (finite ones), oldest first
  LargeVector<double> own;     // per node, as in the node's block
  std::vector<std::vector<double>> atGhosts; // per block, at its ghosts as in the block
  /// Per rock of the series (oldest first), the box of nodes its set may
  /// reach: lowest and highest i, j, k (the highest -1 when none). Every
  /// node where the series' values at the node and at its next nodes along
  /// x, y and z span part of the rock's range: a wedge cut off by a younger
  /// series goes on between the nodes under it, within a voxel of those
  /// where its own series' value lies in its range (whatever the younger
  /// series), and a bed thinner than the grid lies between two nodes whose
  /// values straddle its range. Also every voxel where a block that lies
  /// between the nodes (FaultBlocks::hidden) has values at the corners
  /// that span part of it, and every ghost of a block where the block's
  /// values there and at the ghost's neighbours of the block span part of
  /// it (the rock across a fault, in a wedge of another block).
  std::vector<std::array<int, 6>> rockRanges;
  NarrowBandStatistics statistics;
  std::uint64_t uid = 0; // this sampling's identity (ModelSampler)
};

/// The series `series` (indices into the model's series, each built) on
/// `grid` over `blocks` (made for this model on this grid), every pair of a
/// block and a series sampled at once (each in parallel within).
std::vector<SeriesSamples> sampleSeries(const GeologicModel& model, const std::vector<int>& series,
  const ModelGrid& grid, const FaultBlocks& blocks, int coarseStep, const ParallelFor& parallel);
}
