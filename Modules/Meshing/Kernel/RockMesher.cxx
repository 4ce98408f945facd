#include "RockMesher.h"

#include "CsgTetrahedra.h"
#include "NarrowBandSampling.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace geosketch
{
namespace
{
std::uint64_t nextUid()
{
  static std::atomic<std::uint64_t> counter{ 0 };
  return ++counter;
}

/// Points within 1e-9 of a spacing of a face of the box exactly on it (the
/// grid's nodes there carry the rounding of origin + i * spacing).
void snapToBox(LargeVector<Point3>& points, const Box3& box, const Point3& spacing, const ParallelFor& parallel)
{
  parallel(points.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t v = from; v < to; ++v)
        for (int a = 0; a < 3; ++a)
        {
          double& x = points[v](a);
          if (std::abs(x - box.min(a)) < 1e-9 * spacing(a))
            x = box.min(a);
          else if (std::abs(x - box.max(a)) < 1e-9 * spacing(a))
            x = box.max(a);
        }
    });
}
}

void RockMesher::clear()
{
  Classes.clear();
  Rocks.clear();
  CutSamples.reset();
  CutSamplesUid = CutId = 0;
}

SharedRockSolids RockMesher::mesh(const GeologicModel& model, const ModelSamples& samples,
  const RockSolidsOptions& options, const ParallelFor& parallel, RockSolidsReport* report)
{
  return meshWith(model, samples, nullptr, options, parallel, report, nullptr);
}

void RockMesher::meshEach(const GeologicModel& model, std::shared_ptr<const ModelSamples> samples,
  const RockSolidsOptions& options, const ParallelFor& parallel, const std::function<void(RockSolid&&)>& sink,
  RockSolidsReport* report)
{
  const ModelSamples& given = *samples;
  meshWith(model, given, &samples, options, parallel, report, &sink);
}

SharedRockSolids RockMesher::meshWith(const GeologicModel& model, const ModelSamples& samples,
  std::shared_ptr<const ModelSamples>* release, const RockSolidsOptions& options, const ParallelFor& parallel,
  RockSolidsReport* report, const std::function<void(RockSolid&&)>* sink)
{
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  auto phase = Clock::now();
  ++Meshings;
  RockSolidsReport made;
  const ModelGrid& grid = samples.grid;
  const FaultBlocks& blocks = *samples.blocks;
  const std::size_t faultCount = model.faults().size(), blockCount = blocks.blocks.size();
  const Box3& box = model.box();

  // The cut, exactly near its zero (on the whole grid: it has no kink at
  // the box's faces).
  const bool hasCut = static_cast<bool>(options.cut);
  if (!hasCut)
  {
    CutSamples.reset();
    CutSamplesUid = CutId = 0;
  }
  else if (!(options.cutId != 0 && options.cutId == CutId && CutSamples && CutSamples->size() == grid.nodes))
  {
    auto values = std::make_shared<LargeVector<double>>(grid.nodes);
    NarrowBandOptions band;
    band.step = samples.coarseStep;
    band.curvature = true;
    NarrowBandStatistics statistics;
    sampleNarrowBand([&](const Point3& x, Eigen::Vector3d* g) { return options.cut(x, g); }, grid.full, { 0.0 }, band,
      parallel, &statistics, nullptr, [&](std::size_t p, double v, bool) { (*values)[p] = v; });
    made.exact += statistics.evaluations;
    made.interpolated += statistics.interpolated;
    CutSamples = std::move(values);
    CutSamplesUid = nextUid();
    CutId = options.cutId;
  }
  made.sampling += since(phase);
  phase = Clock::now();

  // The rocks' terms, and the function classes they use: each term in each
  // block (its class: kind, index and the block's sides of the faults it
  // depends on), and every fault in every block.
  const std::vector<std::vector<RockTerm>> terms = rockTerms(model, hasCut);
  const int rocks = static_cast<int>(model.rockNames().size());
  using Class = std::tuple<int, int, std::uint64_t>; // kind, index, mask
  auto classOf = [&](const RockTerm& t, std::size_t b)
  { return Class(static_cast<int>(t.kind), t.index, blocks.blocks[b] & termDependence(model, t)); };
  std::map<Class, RockTerm> classTerm;
  for (int r = 0; r < rocks; ++r)
    for (std::size_t b = 0; b < blockCount; ++b)
      for (const RockTerm& t : terms[static_cast<std::size_t>(r)])
        if (t.kind != RockTerm::Coordinate)
          classTerm.emplace(classOf(t, b), t);
  for (std::size_t b = 0; b < blockCount; ++b)
    for (std::size_t f = 0; f < faultCount; ++f)
    {
      const RockTerm t{ RockTerm::Fault, static_cast<int>(f), 1.0, 0.0 };
      classTerm.emplace(classOf(t, b), t);
    }
  std::map<std::pair<int, int>, int> classesOfFunction;
  for (const auto& entry : classTerm)
    ++classesOfFunction[{ std::get<0>(entry.first), std::get<1>(entry.first) }];
  // Each class's samples: kept when they are made of the same samples, else made.
  std::map<Class, std::shared_ptr<const FunctionClass>> classes;
  std::map<ClassKey, std::shared_ptr<const FunctionClass>> kept;
  {
    std::map<std::pair<int, int>, int> siblings;
    std::vector<std::pair<Class, ClassKey>> toMake;
    for (const auto& [key, t] : classTerm)
    {
      const std::pair<int, int> function(std::get<0>(key), std::get<1>(key));
      const int sibling = classesOfFunction[function] > 1 ? siblings[function]++ : -1;
      std::uint64_t functionId = 0, sourceUid = 0;
      if (t.kind == RockTerm::Fault)
        functionId = model.faultFunctionId(t.index), sourceUid = samples.blocksUid;
      else if (t.kind == RockTerm::Series)
        functionId = model.seriesFunctionId(t.index), sourceUid = samples.series[static_cast<std::size_t>(t.index)]->uid;
      else
        sourceUid = CutSamplesUid;
      const ClassKey id(static_cast<int>(t.kind), functionId, std::get<2>(key), sibling, sourceUid);
      const auto found = Classes.find(id);
      if (found != Classes.end())
      {
        classes[key] = found->second;
        kept[id] = found->second;
        ++made.classesKept;
      }
      else
        toMake.emplace_back(key, id);
    }
    std::vector<std::shared_ptr<FunctionClass>> fresh(toMake.size());
    bool releasable = release && release->use_count() == 1 && samples.blocks.use_count() == 1;
    for (const auto& series : samples.series)
      releasable = releasable && (!series || series.use_count() == 1);
    std::vector<std::string> errors(toMake.size());
    // (The classes one after another, each in parallel within.)
    for (std::size_t w = 0; w < toMake.size(); ++w)
    {
      const Class& key = toMake[w].first;
      const RockTerm& t = classTerm.at(key);
      FunctionSource source;
      if (t.kind == RockTerm::Cut)
        source.own = CutSamples->data();
      else if (t.kind == RockTerm::Fault)
      {
        source.own = blocks.faultValue[static_cast<std::size_t>(t.index)].data();
        for (std::size_t c = 0; c < blockCount; ++c)
          source.atGhosts.push_back(&blocks.faultAtGhosts[c][static_cast<std::size_t>(t.index)]);
      }
      else
      {
        const SeriesSamples& s = *samples.series[static_cast<std::size_t>(t.index)];
        source.own = s.own.data();
        for (std::size_t c = 0; c < blockCount; ++c)
          source.atGhosts.push_back(&s.atGhosts[c]);
      }
      fresh[w] = std::make_shared<FunctionClass>(
        makeFunctionClass(grid, blocks, source, termDependence(model, t), std::get<2>(key), std::get<3>(toMake[w].second), parallel));
      fresh[w]->uid = nextUid();
      classes[key] = fresh[w];
      kept[toMake[w].second] = fresh[w];
      // One meshing of samples held here alone: a function's samples let go
      // once its last class is made (the classes come function by function).
      // (The samples were made, not const, by the sampler: changing them is
      // well defined, and nobody else holds them.)
      const bool lastOfFunction = w + 1 == toMake.size() || std::get<0>(toMake[w + 1].first) != std::get<0>(key) ||
        std::get<1>(toMake[w + 1].first) != std::get<1>(key);
      if (releasable && lastOfFunction && t.kind == RockTerm::Fault)
        UninitializedLargeVector<double>().swap(const_cast<FaultBlocks&>(blocks).faultValue[static_cast<std::size_t>(t.index)]);
      else if (releasable && lastOfFunction && t.kind == RockTerm::Series)
      {
        SeriesSamples& s = const_cast<SeriesSamples&>(*samples.series[static_cast<std::size_t>(t.index)]);
        LargeVector<double>().swap(s.own);
        std::vector<std::vector<double>>().swap(s.atGhosts);
      }
    }
    made.classesMade = toMake.size();
  }
  if (Keep)
    Classes = std::move(kept); // (only what this meshing used)
  else
    Classes.clear();

  // One surface per rock around all its fault blocks at once: a clause per
  // block, the block's terms as its literals, on the box's nodes. A term
  // that is the same function in several blocks is one function (its
  // class), with a negated literal for a block on a fault's footwall (and
  // for a term below an iso-value): the blocks then meet exactly, and where
  // the rock lies on both sides of a fault there is no face on it.
  const GridGeometry& inner = grid.boxNodes;
  struct Work
  {
    int rock = -1;
    GridGeometry sub;
    CsgLayout layout;
    std::vector<CsgFunction> functions;
    std::vector<CsgClause> clauses;
    KeptRock key;
    const KeptRock* found = nullptr;
  };
  std::vector<Work> work;
  for (int r = 0; r < rocks; ++r)
  {
    const auto& rockTermList = terms[static_cast<std::size_t>(r)];
    const int s = model.seriesOfRock(r);
    if (rockTermList.empty() || !samples.series[static_cast<std::size_t>(s)])
      continue; // not built
    const auto& range = samples.series[static_cast<std::size_t>(s)]->rockRanges[static_cast<std::size_t>(model.ageOfRock(r))];
    if (range[3] < 0)
      continue; // nowhere on the grid
    // The nodes around the rock (two more on every side), within the box's.
    int lo[3], hi[3];
    bool tooSmall = false;
    for (int a = 0; a < 3; ++a)
    {
      const int rlo = std::max(0, range[static_cast<std::size_t>(a)] - 2);
      const int rdims = std::min(grid.n[a] - 1, range[static_cast<std::size_t>(a + 3)] + 2) - rlo + 1;
      tooSmall = tooSmall || rdims < 2;
      lo[a] = std::max(rlo, 1);
      hi[a] = std::min(rlo + rdims - 1, grid.n[a] - 2);
    }
    if (tooSmall || hi[0] - lo[0] < 1 || hi[1] - lo[1] < 1 || hi[2] - lo[2] < 1)
      continue;
    Work w;
    w.rock = r;
    w.sub.origin = grid.node(lo[0], lo[1], lo[2]);
    w.sub.spacing = grid.spacing;
    w.sub.nx = hi[0] - lo[0] + 1, w.sub.ny = hi[1] - lo[1] + 1, w.sub.nz = hi[2] - lo[2] + 1;
    w.layout.rowStride = static_cast<std::size_t>(inner.nx);
    w.layout.layerStride = static_cast<std::size_t>(inner.nx) * static_cast<std::size_t>(inner.ny);
    w.layout.origin = static_cast<std::size_t>(lo[0] - 1) + w.layout.rowStride * static_cast<std::size_t>(lo[1] - 1) +
      w.layout.layerStride * static_cast<std::size_t>(lo[2] - 1);
    w.layout.node = { lo[0] - 1, lo[1] - 1, lo[2] - 1 };
    w.layout.valuesSize = { inner.nx, inner.ny, inner.nz };
    w.key.box = { lo[0], lo[1], lo[2], w.sub.nx, w.sub.ny, w.sub.nz };
    std::map<std::tuple<int, int, double, double, std::uint64_t>, std::uint32_t> functionOf;
    for (std::size_t b = 0; b < blockCount; ++b)
    {
      // The block's terms: the rock's, then its side of every fault.
      std::vector<RockTerm> blockTerms = rockTermList;
      for (std::size_t f = 0; f < faultCount; ++f)
        blockTerms.push_back({ RockTerm::Fault, static_cast<int>(f), ((blocks.blocks[b] >> f) & 1) ? 1.0 : -1.0, 0.0 });
      CsgClause clause;
      bool absent = false;
      for (std::size_t k = 0; k < blockTerms.size() && !absent; ++k)
      {
        const RockTerm& t = blockTerms[k];
        if (t.kind == RockTerm::Coordinate)
          continue; // the grid's faces
        const FunctionClass& samplesOf = *classes.at(classOf(t, b));
        absent = samplesOf.values.empty(); // the block is nowhere on the box
        // (A term below a series' iso-value, or on a fault's footwall, is
        // the negated literal of the function the rock beyond it, or the
        // hanging wall, has: f < 0 against f >= 0, so the two sides part
        // exactly, even where a node's value is exactly 0.)
        const bool complement = t.kind == RockTerm::Fault || t.kind == RockTerm::Series;
        const double sign = complement ? 1.0 : t.sign;
        const auto [it, isNew] = functionOf.try_emplace(
          std::make_tuple(static_cast<int>(t.kind), t.index, sign, t.offset, std::get<2>(classOf(t, b))),
          static_cast<std::uint32_t>(w.functions.size()));
        clause.push_back({ it->second, complement && t.sign < 0 });
        if (isNew)
        {
          const double spread = absent ? -1.0 : samplesOf.spread;
          w.functions.push_back(samplesOf.function(sign, t.offset));
          w.key.classes.push_back(samplesOf.uid);
          w.key.numbers.insert(w.key.numbers.end(), { sign, t.offset, spread });
        }
      }
      if (!absent)
      {
        std::vector<std::pair<std::uint32_t, bool>> literals;
        for (const CsgLiteral& l : clause)
          literals.emplace_back(l.function, l.negated);
        w.key.clauses.push_back(std::move(literals));
        w.clauses.push_back(std::move(clause));
      }
    }
    const std::string& name = model.rockNames()[static_cast<std::size_t>(r)];
    const auto [first, last] = Rocks.equal_range(name);
    for (auto it = first; it != last; ++it)
      if (it->second.box == w.key.box && it->second.classes == w.key.classes && it->second.numbers == w.key.numbers &&
        it->second.clauses == w.key.clauses)
      {
        w.found = &it->second;
        it->second.usedBy = Meshings;
        break;
      }
    work.push_back(std::move(w));
  }
  // The rocks to mesh, in parallel (and the loops within each too): a
  // rock's work is independent of the others'.
  std::vector<std::size_t> toMesh;
  for (std::size_t w = 0; w < work.size(); ++w)
    if (!work[w].found)
      toMesh.push_back(w);
  // (With a sink: the samples let go now, the rocks' sets being made of
  // the classes; each solid handed on as it is made.)
  const Point3 spacing = grid.spacing;
  if (release)
    release->reset();
  std::vector<TriangleMesh> meshes(sink ? 0 : work.size());
  std::mutex reporting;
  // (With a sink, one rock after another, each in parallel within: one
  // rock's scratch space in memory at a time.)
  const ParallelFor oneByOne = [](std::size_t count, const std::function<void(std::size_t, std::size_t)>& body) { body(0, count); };
  (sink ? oneByOne : parallel)(toMesh.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t k = from; k < to; ++k)
      {
        Work& w = work[toMesh[k]];
        TriangleMesh mesh = csgTetrahedra(w.sub, w.functions, w.clauses, parallel, CsgPath::Fastest, w.layout).mesh;
        snapToBox(mesh.points, box, spacing, parallel);
        if (!sink)
        {
          meshes[toMesh[k]] = std::move(mesh);
          continue;
        }
        RockSolid solid;
        solid.rock = w.rock;
        solid.series = model.seriesOfRock(w.rock);
        solid.volume = enclosedVolume(mesh);
        solid.mesh = std::move(mesh);
        {
          const std::lock_guard<std::mutex> lock(reporting);
          made.meshedRocks.push_back(solid.rock);
        }
        if (!solid.mesh.triangles.empty())
          (*sink)(std::move(solid));
      }
    });
  SharedRockSolids out;
  for (std::size_t w = 0; w < work.size() && !sink; ++w)
  {
    std::shared_ptr<const RockSolid> solid;
    if (work[w].found)
    {
      // (A rock kept: its series' place may have moved.)
      solid = work[w].found->solid;
      if (solid->series != model.seriesOfRock(work[w].rock) || solid->rock != work[w].rock)
      {
        auto moved = std::make_shared<RockSolid>(*solid);
        moved->rock = work[w].rock;
        moved->series = model.seriesOfRock(work[w].rock);
        solid = std::move(moved);
      }
      ++made.rocksKept;
    }
    else
    {
      auto fresh = std::make_shared<RockSolid>();
      fresh->rock = work[w].rock;
      fresh->series = model.seriesOfRock(work[w].rock);
      fresh->mesh = std::move(meshes[w]);
      fresh->volume = enclosedVolume(fresh->mesh);
      made.meshedRocks.push_back(fresh->rock);
      solid = std::move(fresh);
      if (Keep)
      {
        KeptRock entry = std::move(work[w].key);
        entry.solid = solid;
        entry.usedBy = Meshings;
        Rocks.emplace(model.rockNames()[static_cast<std::size_t>(solid->rock)], std::move(entry));
      }
    }
    if (!solid->mesh.triangles.empty())
      out.push_back(std::move(solid));
  }
  // Kept: the rocks of the last two meshings (an undo finds its rocks).
  for (auto it = Rocks.begin(); it != Rocks.end();)
    it = it->second.usedBy < Meshings - 1 ? Rocks.erase(it) : std::next(it);
  made.extraction += since(phase);
  if (report)
  {
    report->exact += made.exact;
    report->interpolated += made.interpolated;
    report->sampling += made.sampling;
    report->extraction += made.extraction;
    report->classesMade += made.classesMade;
    report->classesKept += made.classesKept;
    report->rocksKept += made.rocksKept;
    report->meshedRocks.insert(report->meshedRocks.end(), made.meshedRocks.begin(), made.meshedRocks.end());
  }
  return out;
}
}
