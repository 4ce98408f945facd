// Builds the geologic model of a map and keeps what it solved. Built again
// after a change (a stroke added or removed, a structure moved), it solves
// again only the faults and series whose inputs changed, and takes the
// others as they were, with the ids they had (GeologicModel::seriesFunctionId,
// faultFunctionId), so that what was made from them downstream (the grids
// they are sampled on, the rock solids) can be kept too.
//
// - A fault's inputs: its structure and index, the map frame, its throw
//   and the younger faults it is restored through (by id).
// - A series': its label, rocks, order and place in the tree (root or
//   not), its constraints (MapConstraints.h), the legend's thicknesses of
//   its rocks, the model box, the options, and the faults that displace it
//   (by id).
// Inputs are compared whole (not hashed): a series or fault is kept only
// when every input is equal, so the model is exactly the one
// GeologicModel::build makes of the same document.
//
// What it keeps: the solutions used by the last few builds (an undo finds
// the state before its change). Not thread-safe: one build at a time.
#pragma once

#include "GeologicModel.h"
#include "FaultSolution.h"
#include "SeriesSolution.h"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

namespace geosketch
{
class GeologicModeller
{
public:
  explicit GeologicModeller(const GeologicModelOptions& options = {});

  /// The model of the document as interpreted (GeologicModel::build).
  GeologicModel build(const MapDocument& document, const MapInterpretation& interpretation,
    GeologicModelReport* report = nullptr);

  /// What the last build solved and what it kept.
  struct Statistics
  {
    std::size_t faultsSolved = 0, faultsKept = 0;
    std::size_t seriesSolved = 0, seriesKept = 0;
  };
  const Statistics& lastBuild() const { return Last; }

  const GeologicModelOptions& options() const { return Options; }
  /// Forgets every solution (the next build solves everything).
  void clear();

  /// Builds whose solutions are kept (default 4).
  static constexpr int KeptBuilds = 4;

private:
  struct FaultEntry
  {
    Structure structure;
    int index = 0;
    MapFrame frame;
    double throwValue = 0.0;
    std::vector<std::uint64_t> younger;
    FaultSolution solution;
    std::uint64_t id = 0;
    long long usedBy = 0; // the last build that used it
  };
  struct SeriesEntry
  {
    std::string label;
    SeriesOutcome series;
    std::vector<std::optional<double>> thickness;
    SeriesConstraints constraints;
    std::vector<std::uint64_t> faults;
    SeriesSolution solution;
    std::uint64_t id = 0;
    long long usedBy = 0;
  };

  GeologicModelOptions Options;
  std::deque<FaultEntry> Faults;
  std::deque<SeriesEntry> Series;
  long long Builds = 0;
  Statistics Last;
};
}
