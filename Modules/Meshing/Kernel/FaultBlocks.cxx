#include "FaultBlocks.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>

namespace geosketch
{
std::size_t FaultBlocks::blockIndex(std::uint64_t m) const
{
  return static_cast<std::size_t>(std::lower_bound(blocks.begin(), blocks.end(), m) - blocks.begin());
}

LargeVector<char> FaultBlocks::neededBy(std::size_t b, const ParallelFor& parallel) const
{
  LargeVector<char> flags(mask.size());
  const std::uint64_t m = blocks[b];
  parallel(mask.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t p = from; p < to; ++p)
        flags[p] = mask[p] == m;
    });
  for (const std::size_t g : ghosts[b])
    flags[g] = 2;
  return flags;
}

FaultBlocks sampleFaultBlocks(const GeologicModel& model, const ModelGrid& grid, int coarseStep, const ParallelFor& parallel)
{
  if (model.faults().size() > 64)
    throw std::invalid_argument("rock solids: more than 64 faults");
  FaultBlocks out;
  const std::size_t nodes = grid.nodes, faultCount = model.faults().size();
  for (std::size_t f = 0; f < faultCount; ++f)
    out.faultIds.push_back(model.faultFunctionId(static_cast<int>(f)));
  NarrowBandOptions band;
  band.step = coarseStep;
  band.curvature = true; // (each function is smooth within one fault block)
  band.numbering = grid.boxNumbering;
  auto inBox = [&](const Point3& x) { return grid.clampToBox(x); };

  // Fault f at every node as in the node's own block: sampled once per
  // block of the younger faults, in a narrow band around its zero; its sign
  // then gives the node's side of it. (The blocks at once, each in
  // parallel within: each writes its own nodes only.)
  out.mask.assign(nodes, 0);
  out.faultValue.assign(faultCount, LargeVector<double>(nodes));
  std::vector<std::uint64_t> present{ 0 }; // the blocks of the younger faults found so far
  for (std::size_t f = 0; f < faultCount; ++f)
  {
    const std::uint64_t bit = std::uint64_t(1) << f;
    const std::size_t partials = present.size();
    std::vector<LargeVector<char>> needed(partials);
    for (std::size_t w = 0; w < partials; ++w)
    {
      needed[w].resize(nodes);
      const std::uint64_t partial = present[w];
      char* flags = needed[w].data();
      parallel(nodes,
        [&](std::size_t b, std::size_t e)
        {
          for (std::size_t p = b; p < e; ++p)
            flags[p] = out.mask[p] == partial;
        });
    }
    std::vector<NarrowBandStatistics> partialStatistics(partials);
    parallel(partials,
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t w = from; w < to; ++w)
        {
          const std::uint64_t partial = present[w];
          const char* flags = needed[w].data();
          const int fault = static_cast<int>(f);
          auto& values = out.faultValue[f];
          sampleNarrowBand([&](const Point3& x, Eigen::Vector3d* g) { return model.faultInBlock(fault, inBox(x), partial, g); },
            grid.boxNodes, { 0.0 }, band, parallel, &partialStatistics[w], flags,
            [&](std::size_t p, double v, bool)
            {
              if (flags[p])
                values[p] = v;
            });
          for (const auto& [p, copied] : grid.outerLayer)
            if (flags[p])
              values[p] = values[copied];
        }
      });
    std::vector<std::uint64_t> next;
    for (std::size_t w = 0; w < partials; ++w)
    {
      out.statistics.evaluations += partialStatistics[w].evaluations;
      out.statistics.exact += partialStatistics[w].exact;
      out.statistics.interpolated += partialStatistics[w].interpolated;
      const char* flags = needed[w].data();
      std::atomic<bool> hanging{ false }, foot{ false };
      parallel(nodes,
        [&](std::size_t from, std::size_t to)
        {
          bool h = false, o = false;
          for (std::size_t p = from; p < to; ++p)
            if (flags[p])
            {
              if (out.faultValue[f][p] > 0)
              {
                out.mask[p] |= bit;
                h = true;
              }
              else
                o = true;
            }
          if (h)
            hanging = true;
          if (o)
            foot = true;
        });
      if (foot)
        next.push_back(present[w]);
      if (hanging)
        next.push_back(present[w] | bit);
    }
    present = std::move(next);
  }
  std::sort(present.begin(), present.end());
  out.blocks = present;
  const std::size_t blockCount = out.blocks.size();
  out.blockOfNode.assign(nodes, 0);
  parallel(nodes,
    [&](std::size_t from, std::size_t to)
    {
      std::size_t last = 0;
      for (std::size_t p = from; p < to; ++p)
      {
        if (out.blocks[last] != out.mask[p])
          last = out.blockIndex(out.mask[p]);
        out.blockOfNode[p] = static_cast<std::uint32_t>(last);
      }
    });

  // The nodes that may be next to another block (26-neighbourhood): those
  // with an axis neighbour in another block, and the nodes around them (a
  // node with a diagonal neighbour in another block is next to one of
  // those). The ghosts are then found among them exactly.
  out.ghosts.assign(blockCount, {});
  if (blockCount > 1)
  {
    const auto& mask = out.mask;
    LargeVector<char> edgeOfBlock(nodes, 0);
    const std::size_t sx = grid.sx, sy = grid.sy, sz = grid.sz;
    const std::size_t rowCount = static_cast<std::size_t>(grid.n[1]) * static_cast<std::size_t>(grid.n[2]);
    const std::size_t stride[3] = { sx, sy, sz };
    parallel(rowCount,
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t row = from; row < to; ++row)
        {
          const int j = static_cast<int>(row % static_cast<std::size_t>(grid.n[1]));
          const int k = static_cast<int>(row / static_cast<std::size_t>(grid.n[1]));
          const std::size_t p0 = grid.index(0, j, k);
          for (int i = 0; i < grid.n[0]; ++i)
          {
            const std::size_t p = p0 + static_cast<std::size_t>(i);
            const std::uint64_t m = mask[p];
            edgeOfBlock[p] = (i > 0 && mask[p - 1] != m) || (i + 1 < grid.n[0] && mask[p + 1] != m) ||
              (j > 0 && mask[p - sy] != m) || (j + 1 < grid.n[1] && mask[p + sy] != m) ||
              (k > 0 && mask[p - sz] != m) || (k + 1 < grid.n[2] && mask[p + sz] != m);
          }
        }
      });
    LargeVector<char> grown(nodes);
    for (int a = 0; a < 3; ++a)
    {
      parallel(rowCount,
        [&](std::size_t from, std::size_t to)
        {
          for (std::size_t row = from; row < to; ++row)
          {
            const int c[3] = { 0, static_cast<int>(row % static_cast<std::size_t>(grid.n[1])),
              static_cast<int>(row / static_cast<std::size_t>(grid.n[1])) };
            const std::size_t p0 = grid.index(0, c[1], c[2]);
            const bool before = a == 0 || c[a] > 0, after = a == 0 || c[a] + 1 < grid.n[a];
            for (int i = 0; i < grid.n[0]; ++i)
            {
              const std::size_t p = p0 + static_cast<std::size_t>(i);
              char any = edgeOfBlock[p];
              if (a == 0)
                any |= (i > 0 && edgeOfBlock[p - 1]) | (i + 1 < grid.n[0] && edgeOfBlock[p + 1]);
              else
                any |= (before && edgeOfBlock[p - stride[a]]) | (after && edgeOfBlock[p + stride[a]]);
              grown[p] = any;
            }
          }
        });
      edgeOfBlock.swap(grown);
    }
    // Per block, the nodes of other blocks next to it (layer by layer in
    // parallel, then joined in order: each block's list is sorted).
    std::vector<std::vector<std::vector<std::size_t>>> ghostsOfLayer(static_cast<std::size_t>(grid.n[2]),
      std::vector<std::vector<std::size_t>>(blockCount));
    parallel(static_cast<std::size_t>(grid.n[2]),
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t layer = from; layer < to; ++layer)
          for (std::size_t p = layer * sz; p < (layer + 1) * sz; ++p)
            if (edgeOfBlock[p])
            {
              int c[3];
              grid.coordinates(p, c);
              std::uint64_t seen[27];
              int distinct = 0;
              for (int k = std::max(0, c[2] - 1); k <= std::min(grid.n[2] - 1, c[2] + 1); ++k)
                for (int j = std::max(0, c[1] - 1); j <= std::min(grid.n[1] - 1, c[1] + 1); ++j)
                  for (int i = std::max(0, c[0] - 1); i <= std::min(grid.n[0] - 1, c[0] + 1); ++i)
                  {
                    const std::uint64_t other = mask[grid.index(i, j, k)];
                    if (other != mask[p] && std::find(seen, seen + distinct, other) == seen + distinct)
                    {
                      seen[distinct++] = other;
                      ghostsOfLayer[layer][out.blockIndex(other)].push_back(p);
                    }
                  }
            }
      });
    for (std::size_t b = 0; b < blockCount; ++b)
      for (const auto& layer : ghostsOfLayer)
        out.ghosts[b].insert(out.ghosts[b].end(), layer[b].begin(), layer[b].end());
  }
  out.ghostSlots.resize(blockCount);
  for (std::size_t b = 0; b < blockCount; ++b)
    out.ghostSlots[b] = NodeSlots(out.ghosts[b]);

  // Each block's box of nodes (its own and its ghosts).
  {
    const std::array<int, 6> none{ { grid.n[0], grid.n[1], grid.n[2], -1, -1, -1 } };
    out.boxes.assign(blockCount, none);
    auto include = [](std::array<int, 6>& box, const int c[3])
    {
      for (std::size_t a = 0; a < 3; ++a)
      {
        box[a] = std::min(box[a], c[a]);
        box[a + 3] = std::max(box[a + 3], c[a]);
      }
    };
    std::mutex merging;
    parallel(static_cast<std::size_t>(grid.n[2]),
      [&](std::size_t from, std::size_t to)
      {
        std::vector<std::array<int, 6>> mine(blockCount, none);
        for (std::size_t layer = from; layer < to; ++layer)
          for (int j = 0; j < grid.n[1]; ++j)
          {
            const std::size_t p0 = grid.index(0, j, static_cast<int>(layer));
            for (int i = 0; i < grid.n[0]; ++i)
            {
              const int c[3] = { i, j, static_cast<int>(layer) };
              include(mine[out.blockOfNode[p0 + static_cast<std::size_t>(i)]], c);
            }
          }
        const std::lock_guard<std::mutex> lock(merging);
        for (std::size_t b = 0; b < blockCount; ++b)
          if (mine[b][3] >= 0)
          {
            const int lo[3] = { mine[b][0], mine[b][1], mine[b][2] }, hi[3] = { mine[b][3], mine[b][4], mine[b][5] };
            include(out.boxes[b], lo);
            include(out.boxes[b], hi);
          }
      });
    for (std::size_t b = 0; b < blockCount; ++b)
      for (const std::size_t g : out.ghosts[b])
      {
        int c[3];
        grid.coordinates(g, c);
        include(out.boxes[b], c);
      }
  }

  // The faults at the ghosts, as in each block (few nodes: exactly).
  out.faultAtGhosts.assign(blockCount, {});
  for (std::size_t b = 0; b < blockCount; ++b)
  {
    const std::uint64_t m = out.blocks[b];
    auto& values = out.faultAtGhosts[b];
    values.assign(faultCount, std::vector<double>(out.ghosts[b].size()));
    parallel(out.ghosts[b].size(),
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t g = from; g < to; ++g)
          for (std::size_t f = 0; f < faultCount; ++f)
            values[f][g] = model.faultInBlock(static_cast<int>(f), inBox(grid.point(out.ghosts[b][g])), m, nullptr);
      });
    out.statistics.evaluations += out.ghosts[b].size() * faultCount;
  }
  return out;
}
}
