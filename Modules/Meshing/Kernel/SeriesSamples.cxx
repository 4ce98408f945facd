#include "SeriesSamples.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace geosketch
{
std::vector<SeriesSamples> sampleSeries(const GeologicModel& model, const std::vector<int>& series,
  const ModelGrid& grid, const FaultBlocks& blocks, int coarseStep, const ParallelFor& parallel)
{
  std::vector<SeriesSamples> out(series.size());
  if (series.empty())
    return out;
  const std::size_t blockCount = blocks.blocks.size();
  NarrowBandOptions band;
  band.step = coarseStep;
  band.curvature = true; // (each function is smooth within one fault block)
  band.numbering = grid.boxNumbering;
  std::vector<std::pair<std::size_t, std::size_t>> pairs; // (block, entry of `out`)
  for (std::size_t k = 0; k < series.size(); ++k)
  {
    SeriesSamples& samples = out[k];
    const int s = series[k];
    samples.series = s;
    samples.seriesId = model.seriesFunctionId(s);
    for (int a = 0; a < static_cast<int>(model.rockNames().size()); ++a)
      if (model.seriesOfRock(a) == s && std::isfinite(model.surfaceValue(s, model.ageOfRock(a))))
        samples.isoValues.push_back(model.surfaceValue(s, model.ageOfRock(a)));
    samples.own.resize(grid.nodes);
    samples.atGhosts.resize(blockCount);
    for (std::size_t b = 0; b < blockCount; ++b)
    {
      samples.atGhosts[b].resize(blocks.ghosts[b].size());
      pairs.emplace_back(b, k);
    }
  }
  std::vector<NarrowBandStatistics> pairStatistics(pairs.size());
  auto inBox = [&](const Point3& x) { return grid.clampToBox(x); };
  parallel(pairs.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t w = from; w < to; ++w)
      {
        const std::size_t b = pairs[w].first, k = pairs[w].second; // (not a structured binding: the lambdas below capture them)
        const std::uint64_t m = blocks.blocks[b];
        // (Each pair makes its block's flags and lets them go: a grid's
        // worth per block held at once was 16 x 3 MB of fresh pages on
        // Hamersley, where those of the pairs under way reuse a few.)
        const UninitializedLargeVector<char> needed = blocks.neededBy(b, parallel);
        const char* flags = needed.data();
        const int s = series[k];
        auto& own = out[k].own;
        auto& ghost = out[k].atGhosts[b];
        sampleNarrowBand([&](const Point3& x, Eigen::Vector3d* g) { return model.seriesInBlock(s, inBox(x), m, g); },
          grid.boxNodes, out[k].isoValues, band, parallel, &pairStatistics[w], flags,
          [&](std::size_t p, double v, bool)
          {
            if (flags[p] == 1)
              own[p] = v;
            else if (flags[p] == 2)
              ghost[static_cast<std::size_t>(blocks.ghostSlot(b, p))] = v;
          });
        for (const auto& [p, at] : grid.outerLayer)
          if (flags[p] == 1)
            own[p] = own[at];
          else if (flags[p] == 2)
          {
            // (A node of the box next to the same block's nodes: a ghost too.)
            const std::ptrdiff_t slot = blocks.ghostSlot(b, p), copied = blocks.ghostSlot(b, at);
            if (slot >= 0 && copied >= 0)
              ghost[static_cast<std::size_t>(slot)] = ghost[static_cast<std::size_t>(copied)];
          }
      }
    });
  // The rocks' boxes of nodes, from the series' values and its bases (-inf
  // below the oldest, +inf above the youngest).
  for (std::size_t k = 0; k < series.size(); ++k)
  {
    const int s = series[k];
    std::vector<double> bases;
    for (int a = 0; a < static_cast<int>(model.rockNames().size()); ++a)
      if (model.seriesOfRock(a) == s)
        bases.push_back(bases.empty() ? -std::numeric_limits<double>::infinity() : model.surfaceValue(s, model.ageOfRock(a)));
    bases.push_back(std::numeric_limits<double>::infinity());
    const std::size_t rocks = bases.size() - 1;
    const std::array<int, 6> none{ { grid.n[0], grid.n[1], grid.n[2], -1, -1, -1 } };
    std::vector<std::array<int, 6>> range(rocks, none);
    const LargeVector<double>& values = out[k].own;
    std::mutex merging;
    parallel(grid.nodes,
      [&](std::size_t from, std::size_t to)
      {
        std::vector<std::array<int, 6>> mine(rocks, none);
        for (std::size_t p = from; p < to; ++p)
        {
          int c[3];
          grid.coordinates(p, c);
          double low = values[p], high = low;
          for (int a = 0; a < 3; ++a)
            if (c[a] + 1 < grid.n[a])
            {
              const double f = values[p + (a == 0 ? grid.sx : a == 1 ? grid.sy : grid.sz)];
              low = std::min(low, f), high = std::max(high, f);
            }
          // Rock a of the series spans [bases[a], bases[a + 1]).
          for (std::size_t a = 0; a < rocks; ++a)
            if (high >= bases[a] && low < bases[a + 1])
            {
              auto& box6 = mine[a];
              for (int d = 0; d < 3; ++d)
              {
                box6[static_cast<std::size_t>(d)] = std::min(box6[static_cast<std::size_t>(d)], c[d]);
                box6[static_cast<std::size_t>(d + 3)] = std::max(box6[static_cast<std::size_t>(d + 3)], c[d]);
              }
            }
        }
        const std::lock_guard<std::mutex> lock(merging);
        for (std::size_t a = 0; a < rocks; ++a)
          for (int d = 0; d < 3; ++d)
          {
            range[a][static_cast<std::size_t>(d)] = std::min(range[a][static_cast<std::size_t>(d)], mine[a][static_cast<std::size_t>(d)]);
            range[a][static_cast<std::size_t>(d + 3)] =
              std::max(range[a][static_cast<std::size_t>(d + 3)], mine[a][static_cast<std::size_t>(d + 3)]);
          }
      });
    // A block between the nodes (FaultBlocks::hidden): the rocks its
    // values at a voxel's corners span reach that voxel.
    for (std::size_t b = 0; b < blockCount; ++b)
      for (const std::size_t v0 : blocks.hidden[b])
      {
        int c[3];
        grid.coordinates(v0, c);
        double low = std::numeric_limits<double>::infinity(), high = -low;
        for (int d = 0; d < 8; ++d)
        {
          const std::size_t p = v0 + static_cast<std::size_t>(d & 1) * grid.sx + static_cast<std::size_t>((d >> 1) & 1) * grid.sy +
            static_cast<std::size_t>((d >> 2) & 1) * grid.sz;
          const double f = out[k].atGhosts[b][static_cast<std::size_t>(blocks.ghostSlot(b, p))];
          low = std::min(low, f), high = std::max(high, f);
        }
        for (std::size_t a = 0; a < rocks; ++a)
          if (high >= bases[a] && low < bases[a + 1])
            for (int d = 0; d < 3; ++d)
            {
              range[a][static_cast<std::size_t>(d)] = std::min(range[a][static_cast<std::size_t>(d)], c[d]);
              range[a][static_cast<std::size_t>(d + 3)] = std::max(range[a][static_cast<std::size_t>(d + 3)], c[d] + 1);
            }
      }
    // A block's ghosts: the rock may go on across a fault into a wedge of
    // the block that holds none of the block's own nodes where the rock
    // is (the nodes' own values above are of their own blocks); the rocks
    // its values at a ghost and at the ghost's neighbours of the block
    // span reach the ghost.
    for (std::size_t b = 0; b < blockCount; ++b)
    {
      const std::vector<std::size_t>& ghosts = blocks.ghosts[b];
      const auto& atGhosts = out[k].atGhosts[b];
      auto inBlock = [&](std::size_t p, double& f)
      {
        if (blocks.blockOfNode[p] == b)
        {
          f = values[p];
          return true;
        }
        const std::ptrdiff_t slot = blocks.ghostSlot(b, p);
        if (slot < 0)
          return false;
        f = atGhosts[static_cast<std::size_t>(slot)];
        return true;
      };
      for (std::size_t slot = 0; slot < ghosts.size(); ++slot)
      {
        const std::size_t p = ghosts[slot];
        int c[3];
        grid.coordinates(p, c);
        double low = atGhosts[slot], high = low;
        for (int a = 0; a < 3; ++a)
        {
          const std::size_t step = a == 0 ? grid.sx : a == 1 ? grid.sy : grid.sz;
          double f = 0;
          if (c[a] > 0 && inBlock(p - step, f))
            low = std::min(low, f), high = std::max(high, f);
          if (c[a] + 1 < grid.n[a] && inBlock(p + step, f))
            low = std::min(low, f), high = std::max(high, f);
        }
        for (std::size_t a = 0; a < rocks; ++a)
          if (high >= bases[a] && low < bases[a + 1])
            for (int d = 0; d < 3; ++d)
            {
              range[a][static_cast<std::size_t>(d)] = std::min(range[a][static_cast<std::size_t>(d)], c[d]);
              range[a][static_cast<std::size_t>(d + 3)] = std::max(range[a][static_cast<std::size_t>(d + 3)], c[d]);
            }
      }
    }
    out[k].rockRanges = std::move(range);
  }
  for (std::size_t w = 0; w < pairs.size(); ++w)
  {
    NarrowBandStatistics& s = out[pairs[w].second].statistics;
    s.evaluations += pairStatistics[w].evaluations;
    s.exact += pairStatistics[w].exact;
    s.interpolated += pairStatistics[w].interpolated;
  }
  return out;
}
}
