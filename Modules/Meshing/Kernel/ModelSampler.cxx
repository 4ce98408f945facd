#include "ModelSampler.h"

#include <stdexcept>

#include "RockSolids.h"

#include <atomic>

namespace geosketch
{
namespace
{
std::uint64_t nextUid()
{
  static std::atomic<std::uint64_t> counter{ 0 };
  return ++counter;
}
}

void ModelSamples::rockLabels(const GeologicModel& model, int* labels, const ParallelFor& parallel) const
{
  // Per series, youngest first: its rocks and their bases.
  struct Series
  {
    const SeriesSamples* samples = nullptr;
    bool oldest = false;
    std::vector<int> rocks;
    std::vector<double> bases;
  };
  std::vector<Series> order;
  for (auto it = model.seriesByAge().rbegin(); it != model.seriesByAge().rend(); ++it)
  {
    Series s;
    s.samples = series[static_cast<std::size_t>(*it)].get();
    s.oldest = model.seriesIsOldest(*it);
    for (int r = 0; r < static_cast<int>(model.rockNames().size()); ++r)
      if (model.seriesOfRock(r) == *it)
      {
        s.rocks.push_back(r);
        s.bases.push_back(s.samples ? model.surfaceValue(*it, model.ageOfRock(r)) : 0.0);
      }
    order.push_back(std::move(s));
  }
  const int nx = grid.resolution[0], ny = grid.resolution[1];
  const std::size_t rows = static_cast<std::size_t>(ny) * static_cast<std::size_t>(grid.resolution[2]);
  parallel(rows,
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t row = from; row < to; ++row)
      {
        const int j = static_cast<int>(row % static_cast<std::size_t>(ny)), k = static_cast<int>(row / static_cast<std::size_t>(ny));
        const std::size_t p0 = grid.index(1, j + 1, k + 1);
        for (int i = 0; i < nx; ++i)
        {
          const std::size_t p = p0 + static_cast<std::size_t>(i);
          int label = GeologicModel::Undecided;
          for (const Series& s : order)
          {
            const auto inSeries = [&](double f)
            {
              std::size_t age = 0;
              for (std::size_t a = 1; a < s.bases.size(); ++a)
                if (f >= s.bases[a])
                  age = a;
              return s.rocks[age];
            };
            if (s.oldest)
            {
              if (s.samples)
                label = s.rocks.size() == 1 ? s.rocks.front() : inSeries(s.samples->own[p]);
              break;
            }
            if (!s.samples)
              continue;
            const double f = s.samples->own[p];
            if (f >= s.bases.front())
            {
              label = inSeries(f);
              break;
            }
          }
          labels[row * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)] = label;
        }
      }
    });
}

std::shared_ptr<const ModelSamples> ModelSampler::sample(const GeologicModel& model, int nx, int ny, int nz, int coarseStep,
  const ParallelFor& parallel)
{
  return sample(model, gridPiece(nx, ny, nz, coarseStep, 0, 1), coarseStep, parallel);
}

std::shared_ptr<const ModelSamples> ModelSampler::sample(const GeologicModel& model, const GridPiece& piece, int coarseStep,
  const ParallelFor& parallel)
{
  Last = {};
  if (piece.empty())
    throw std::invalid_argument("model sampling: an empty piece of the grid");
  const std::array<int, 3> n = piece.resolution();
  checkRockSolidsMemory(model, n[0], n[1], n[2]); // (a grid too large refused before any work)
  auto out = std::make_shared<ModelSamples>();
  out->grid = makeModelGrid(piece.box(model.box()), n[0], n[1], n[2]);
  out->piece = piece;
  out->coarseStep = coarseStep;
  const ModelSamples* previous = Previous && Previous->grid.sameAs(out->grid) && Previous->coarseStep == coarseStep
    ? Previous.get() : nullptr;
  std::vector<std::uint64_t> faultIds;
  for (std::size_t f = 0; f < model.faults().size(); ++f)
    faultIds.push_back(model.faultFunctionId(static_cast<int>(f)));
  if (previous && previous->blocks->faultIds == faultIds)
  {
    out->blocks = previous->blocks;
    out->blocksUid = previous->blocksUid;
    Last.blocksKept = true;
  }
  else
  {
    auto blocks = std::make_shared<FaultBlocks>(sampleFaultBlocks(model, out->grid, coarseStep, parallel));
    Last.evaluations += blocks->statistics.evaluations;
    out->blocks = std::move(blocks);
    out->blocksUid = nextUid();
    previous = Last.blocksKept ? previous : nullptr; // (series sampled on other blocks are of no use)
  }
  const std::size_t seriesCount = model.numberOfSeries();
  out->series.assign(seriesCount, nullptr);
  std::vector<int> missing;
  for (std::size_t s = 0; s < seriesCount; ++s)
  {
    if (!model.seriesBuilt(static_cast<int>(s)))
      continue;
    const std::uint64_t id = model.seriesFunctionId(static_cast<int>(s));
    if (previous)
      for (const auto& kept : previous->series)
        if (kept && kept->seriesId == id)
        {
          out->series[s] = kept;
          break;
        }
    if (out->series[s])
      ++Last.seriesKept;
    else
      missing.push_back(static_cast<int>(s));
  }
  std::vector<SeriesSamples> sampled = sampleSeries(model, missing, out->grid, *out->blocks, coarseStep, parallel);
  for (std::size_t k = 0; k < missing.size(); ++k)
  {
    sampled[k].uid = nextUid();
    Last.evaluations += sampled[k].statistics.evaluations;
    out->series[static_cast<std::size_t>(missing[k])] = std::make_shared<const SeriesSamples>(std::move(sampled[k]));
  }
  Last.seriesSampled = missing.size();
  Previous = out;
  return out;
}
}
