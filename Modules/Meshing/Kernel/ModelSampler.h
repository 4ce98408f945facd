// A geologic model sampled on its grid: the fault blocks (FaultBlocks.h)
// and every built series per block (SeriesSamples.h). What the rock solids
// are meshed from (RockMesher.h), and what the model's pipeline stage shows
// as fields on a grid (the series' values, the rock and the block at every
// node).
//
// A ModelSampler keeps its last samples: sampling a model again (the same
// grid, after a change), it keeps the fault blocks when the faults are the
// same (by id, GeologicModel::faultFunctionId) and each series whose
// function is the same (seriesFunctionId) on the same blocks, and samples
// only the others.
#pragma once

#include "FaultBlocks.h"
#include "GridPiece.h"
#include "SeriesSamples.h"

#include <memory>
#include <vector>

namespace geosketch
{
struct ModelSamples
{
  ModelGrid grid;   // over the piece's box (the model box for the whole grid)
  GridPiece piece;  // which nodes of the whole grid these are
  int coarseStep = 8;
  std::shared_ptr<const FaultBlocks> blocks;
  std::uint64_t blocksUid = 0;
  /// Per series of the model (its index), null when the series was not built.
  std::vector<std::shared_ptr<const SeriesSamples>> series;

  /// The rock (index into GeologicModel::rockNames(), or
  /// GeologicModel::Undecided) at every node of the box, x fastest
  /// (resolution[0] * resolution[1] * resolution[2] labels), decided from
  /// the samples as GeologicModel::rockAt decides from the functions.
  void rockLabels(const GeologicModel& model, int* labels, const ParallelFor& parallel) const;
};

class ModelSampler
{
public:
  /// The model on the grid of its box with nx x ny x nz nodes across it,
  /// the functions sampled exactly every `coarseStep` nodes and near their
  /// iso-values. Throws std::invalid_argument for fewer than 2 nodes along
  /// an axis or more than 64 faults, std::length_error for a grid too large
  /// for the machine's memory (checkRockSolidsMemory).
  std::shared_ptr<const ModelSamples> sample(const GeologicModel& model, int nx, int ny, int nz, int coarseStep,
    const ParallelFor& parallel);
  /// The same for one piece of that grid (GridPiece.h; gridPiece gives
  /// them): the nodes of the piece only, with the values the whole grid's
  /// sampling gives them. A piece that is the whole grid is sample().
  std::shared_ptr<const ModelSamples> sample(const GeologicModel& model, const GridPiece& piece, int coarseStep,
    const ParallelFor& parallel);

  /// What the last sampling made and what it kept.
  struct Statistics
  {
    bool blocksKept = false;
    std::size_t seriesSampled = 0, seriesKept = 0;
    std::size_t evaluations = 0; // function evaluations made
  };
  const Statistics& lastSampling() const { return Last; }
  /// Forgets the last samples.
  void clear() { Previous.reset(); }

private:
  std::shared_ptr<const ModelSamples> Previous;
  Statistics Last;
};
}
