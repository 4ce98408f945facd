// The rock solids of a sampled geologic model (RockSolids.h): each rock's
// CSG set over its fault blocks, meshed exactly for the functions'
// interpolants (CsgTetrahedra.h) within its box of nodes.
//
// A RockMesher keeps what it made: meshing again after a change, it keeps
// every function class (FunctionClasses.h) whose samples are the same (the
// same fault blocks, series samples and cut, by identity), and every rock
// whose set is made of the same classes with the same signs and iso-values
// within the same box of nodes, and meshes only the others. A rock kept is
// the mesh it would be made again: the extraction is a function of those
// inputs alone.
#pragma once

#include "FunctionClasses.h"
#include "ModelSampler.h"
#include "RockSolids.h"
#include "RockTerms.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace geosketch
{
class RockMesher
{
public:
  /// `keep`: keep the classes and rocks for the next meshing (off for a
  /// single meshing: the rocks' meshes are not copied).
  explicit RockMesher(bool keep = true)
    : Keep(keep)
  {
  }

  /// The solids of `model` from its samples (made by a ModelSampler for
  /// this model). options.cut cuts them; options.cutId names the cut: the
  /// same non-zero id says the cut function is the same as last time (its
  /// samples are kept), 0 that it is new. options.nx, ny, nz and
  /// coarseStep are the samples' own and are not read here. Throws
  /// std::invalid_argument for a rock of more than 64 terms in a block.
  SharedRockSolids mesh(const GeologicModel& model, const ModelSamples& samples, const RockSolidsOptions& options,
    const ParallelFor& parallel, RockSolidsReport* report = nullptr);

  /// The same, for one meshing of a large model by a mesher that keeps
  /// nothing: the samples are let go (this reference to them reset) once
  /// the rocks' sets are made of their classes, and each solid is handed to
  /// `sink` as soon as it is made (from the thread that made it, in no set
  /// order; a rock of no triangles is not), so that the solids need not be
  /// in memory all at once. The report's meshedRocks lists every rock meshed.
  void meshEach(const GeologicModel& model, std::shared_ptr<const ModelSamples> samples, const RockSolidsOptions& options,
    const ParallelFor& parallel, const std::function<void(RockSolid&&)>& sink, RockSolidsReport* report = nullptr);

  /// Forgets everything kept.
  void clear();

private:
  SharedRockSolids meshWith(const GeologicModel& model, const ModelSamples& samples,
    std::shared_ptr<const ModelSamples>* release, const RockSolidsOptions& options, const ParallelFor& parallel,
    RockSolidsReport* report, const std::function<void(RockSolid&&)>* sink);
  using ClassKey = std::tuple<int, std::uint64_t, std::uint64_t, int, std::uint64_t>; // kind, function id, mask, sibling, source uid
  struct KeptRock
  {
    std::vector<int> box;               // lo and dims of its nodes
    std::vector<std::uint64_t> classes; // per function: its class's uid
    std::vector<double> numbers;        // per function: sign, shift, spread
    std::vector<std::vector<std::pair<std::uint32_t, bool>>> clauses;
    std::shared_ptr<const RockSolid> solid;
    long long usedBy = 0;
  };
  std::map<ClassKey, std::shared_ptr<const FunctionClass>> Classes;
  std::uint64_t CutSamplesUid = 0, CutId = 0;
  std::shared_ptr<const LargeVector<double>> CutSamples;
  std::multimap<std::string, KeptRock> Rocks;
  long long Meshings = 0;
  bool Keep = true;
};
}
