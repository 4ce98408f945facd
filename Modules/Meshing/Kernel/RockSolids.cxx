#include "RockSolids.h"

#include "CsgTetrahedra.h"
#include "LargeBuffer.h"
#include "NarrowBandSampling.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <tuple>

namespace geosketch
{
double enclosedVolume(const TriangleMesh& m)
{
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.points[static_cast<std::size_t>(t[0])].dot(
           m.points[static_cast<std::size_t>(t[1])].cross(m.points[static_cast<std::size_t>(t[2])])) /
      6.0;
  return v;
}

namespace
{
/// The places of sorted, distinct node indices, found in constant time (open
/// addressing): a block's ghosts are looked up for every sample near a fault
/// (a binary search over them cost 3-6% of a 50x50x18 build).
class NodeSlots
{
public:
  NodeSlots() = default;
  explicit NodeSlots(const std::vector<std::size_t>& nodes)
  {
    int bits = 4;
    while ((std::size_t(1) << bits) < 2 * nodes.size())
      ++bits;
    Shift = 64 - bits;
    Table.assign(std::size_t(1) << bits, Entry{});
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      std::size_t h = home(nodes[k]);
      while (Table[h].node != Empty)
        h = (h + 1) & (Table.size() - 1);
      Table[h] = { nodes[k], k };
    }
  }
  /// Node p's place, or -1.
  std::ptrdiff_t find(std::size_t p) const
  {
    if (Table.empty())
      return -1;
    for (std::size_t h = home(p);; h = (h + 1) & (Table.size() - 1))
    {
      if (Table[h].node == p)
        return static_cast<std::ptrdiff_t>(Table[h].slot);
      if (Table[h].node == Empty)
        return -1;
    }
  }

private:
  static constexpr std::size_t Empty = ~std::size_t(0);
  struct Entry
  {
    std::size_t node = Empty, slot = 0;
  };
  std::size_t home(std::size_t p) const { return static_cast<std::size_t>((std::uint64_t(p) * 0x9E3779B97F4A7C15ull) >> Shift); }
  int Shift = 60;
  std::vector<Entry> Table;
};

/// One term of a rock's CSG field: sign * (value - offset), where value is a
/// series function, a fault function or a coordinate.
struct Term
{
  enum Kind
  {
    Series,
    Fault,
    Coordinate,
    Cut
  } kind;
  int index;  // series, fault (into faults()) or axis
  double sign;
  double offset;
};

/// A fault block: its mask (bit f set: the hanging wall of fault f).
struct Block
{
  std::uint64_t mask = 0;
};

struct FullGrid
{
  Point3 origin;
  Point3 spacing;
  int n[3];
  Box3 box; // nodes 1 and n - 2 along each axis lie on its faces
  Point3 node(int i, int j, int k) const
  {
    const int c[3] = { i, j, k };
    Point3 x;
    for (int a = 0; a < 3; ++a) // (the faces exactly, free of rounding)
      x(a) = c[a] == 1 ? box.min(a) : c[a] == n[a] - 2 ? box.max(a) : origin(a) + c[a] * spacing(a);
    return x;
  }
};

/// Fills the NaN values of a grid array with the last known value before
/// them along x in their row (the first after them at the row's start);
/// rows with none, from the last filled row before them along y in their
/// layer (the first after it at the layer's start); layers with none, the
/// same along z; `unknown` when nothing is known.
void fillUnknown(UninitializedLargeVector<double>& v, const GridGeometry& g, double unknown, const ParallelFor& parallel)
{
  const std::size_t nx = static_cast<std::size_t>(g.nx), ny = static_cast<std::size_t>(g.ny), nz = static_cast<std::size_t>(g.nz);
  auto fillLine = [](double* first, std::size_t count, std::size_t step)
  {
    // Returns whether anything on the line is known.
    std::size_t known = count;
    for (std::size_t i = 0; i < count; ++i)
      if (!std::isnan(first[i * step]))
      {
        known = i;
        break;
      }
    if (known == count)
      return false;
    for (std::size_t i = 0; i < known; ++i)
      first[i * step] = first[known * step];
    double last = first[known * step];
    for (std::size_t i = known + 1; i < count; ++i)
    {
      double& x = first[i * step];
      if (std::isnan(x))
        x = last;
      else
        last = x;
    }
    return true;
  };
  std::vector<char> rowKnown(ny * nz), layerKnown(nz);
  parallel(ny * nz,
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t row = from; row < to; ++row)
        rowKnown[row] = fillLine(v.data() + row * nx, nx, 1);
    });
  // Unknown rows take a known row's values, whole rows copied (the layers
  // apart from each other).
  parallel(nz,
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t k = from; k < to; ++k)
      {
        std::size_t known = ny;
        for (std::size_t j = 0; j < ny; ++j)
          if (rowKnown[k * ny + j])
          {
            known = j;
            break;
          }
        layerKnown[k] = known < ny;
        if (known == ny)
          continue;
        std::size_t last = known;
        for (std::size_t j = 0; j < ny; ++j)
        {
          if (rowKnown[k * ny + j])
          {
            last = j;
            continue;
          }
          const std::size_t source = j < known ? known : last;
          std::copy_n(v.data() + (k * ny + source) * nx, nx, v.data() + (k * ny + j) * nx);
        }
      }
    });
  std::size_t known = nz;
  for (std::size_t k = 0; k < nz; ++k)
    if (layerKnown[k])
    {
      known = k;
      break;
    }
  std::size_t last = known;
  for (std::size_t k = 0; k < nz; ++k)
  {
    if (layerKnown[k])
    {
      last = k;
      continue;
    }
    if (known == nz)
      std::fill_n(v.data() + k * nx * ny, nx * ny, unknown);
    else
      std::copy_n(v.data() + (k < known ? known : last) * nx * ny, nx * ny, v.data() + k * nx * ny);
  }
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

Point3 clampToBox(const Point3& p, const Box3& box)
{
  return p.cwiseMax(box.min).cwiseMin(box.max);
}

}

std::vector<RockSolid> rockSolids(const GeologicModel& model, const RockSolidsOptions& options, const ParallelFor& parallel,
  RockSolidsReport* report)
{
  RockSolidsReport evaluated;
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  auto phase = Clock::now();
  if (options.nx < 2 || options.ny < 2 || options.nz < 2)
    throw std::invalid_argument("rock solids: the resolution needs at least 2 points along each axis");
  if (model.faults().size() > 64)
    throw std::invalid_argument("rock solids: more than 64 faults");
  const Box3& box = model.box();
  FullGrid grid;
  const int res[3] = { options.nx, options.ny, options.nz };
  for (int a = 0; a < 3; ++a)
  {
    grid.spacing(a) = (box.max(a) - box.min(a)) / (res[a] - 1);
    grid.n[a] = res[a] + 2; // one node outside the box on each side
  }
  grid.origin = box.min - grid.spacing;
  grid.box = box;
  const std::size_t nodes = static_cast<std::size_t>(grid.n[0]) * grid.n[1] * grid.n[2];
  const std::size_t sx = 1, sy = static_cast<std::size_t>(grid.n[0]), sz = sy * static_cast<std::size_t>(grid.n[1]);
  auto nodeIndex = [&](int i, int j, int k)
  { return static_cast<std::size_t>(i) * sx + static_cast<std::size_t>(j) * sy + static_cast<std::size_t>(k) * sz; };
  auto nodeCoordinates = [&](std::size_t p, int c[3])
  {
    c[0] = static_cast<int>(p % sy);
    c[1] = static_cast<int>((p / sy) % static_cast<std::size_t>(grid.n[1]));
    c[2] = static_cast<int>(p / sz);
  };
  auto nodePoint = [&](std::size_t p)
  {
    int c[3];
    nodeCoordinates(p, c);
    return grid.node(c[0], c[1], c[2]);
  };
  GridGeometry full;
  full.origin = grid.origin;
  full.spacing = grid.spacing;
  full.nx = grid.n[0], full.ny = grid.n[1], full.nz = grid.n[2];
  const std::size_t faultCount = model.faults().size(), seriesCount = model.numberOfSeries();
  NarrowBandOptions band;
  band.step = options.coarseStep;
  // (Each function is smooth within one fault block.)
  band.curvature = true;
  NarrowBandStatistics statistics;
  auto count = [&]()
  {
    evaluated.exact += statistics.evaluations;
    evaluated.interpolated += statistics.interpolated;
  };
  // Nodes outside the box take the functions at the nearest point of the
  // box: the box planes decide there, and the block is that of the box.
  auto inBox = [&](const Point3& x) { return clampToBox(x, box); };
  // So a node of the outer layer has the values of the node of the box it
  // is nearest to (and the same block, and is a ghost of the same blocks):
  // the functions are sampled on the box's nodes, where they are smooth (no
  // kink at the faces to widen the band), and the outer layer copies them.
  GridGeometry boxGrid;
  boxGrid.origin = box.min;
  boxGrid.spacing = grid.spacing;
  boxGrid.nx = grid.n[0] - 2, boxGrid.ny = grid.n[1] - 2, boxGrid.nz = grid.n[2] - 2;
  NarrowBandOptions boxBand = band;
  boxBand.numbering = { nodeIndex(1, 1, 1), sx, sy, sz };
  // The outer layer's nodes, each with the node of the box it copies.
  std::vector<std::pair<std::size_t, std::size_t>> outerLayer;
  for (int k = 0; k < grid.n[2]; ++k)
    for (int j = 0; j < grid.n[1]; ++j)
      for (int i = 0; i < grid.n[0]; ++i)
      {
        const int c[3] = { i, j, k };
        int nearest[3];
        bool outer = false;
        for (int a = 0; a < 3; ++a)
        {
          nearest[a] = std::clamp(c[a], 1, grid.n[a] - 2);
          outer = outer || nearest[a] != c[a];
        }
        if (outer)
          outerLayer.emplace_back(nodeIndex(i, j, k), nodeIndex(nearest[0], nearest[1], nearest[2]));
        else if (i == 1)
          i = grid.n[0] - 2; // (the row's inner nodes)
      }

  // The functions at every node as in the node's own block: fault f's
  // (which with the younger faults' sides gives the block) and every series'.
  LargeVector<std::uint64_t> mask(nodes, 0);
  std::vector<LargeVector<double>> faultValue(faultCount, LargeVector<double>(nodes)), seriesValue(seriesCount);
  std::vector<std::uint64_t> present{ 0 }; // the blocks of the younger faults found so far
  for (std::size_t f = 0; f < faultCount; ++f)
  {
    // Fault f is smooth within each block of the younger faults: sampled
    // once per such block, in a narrow band around its zero. (The blocks
    // at once, each in parallel within: each writes its own nodes only.)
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
            flags[p] = mask[p] == partial;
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
          auto& values = faultValue[f];
          sampleNarrowBand([&](const Point3& x, Eigen::Vector3d* g) { return model.faultInBlock(fault, inBox(x), partial, g); },
            boxGrid, { 0.0 }, boxBand, parallel, &partialStatistics[w], flags,
            [&](std::size_t p, double v, bool)
            {
              if (flags[p])
                values[p] = v;
            });
          for (const auto& [p, copied] : outerLayer)
            if (flags[p])
              values[p] = values[copied];
        }
      });
    std::vector<std::uint64_t> next;
    for (std::size_t w = 0; w < partials; ++w)
    {
      evaluated.exact += partialStatistics[w].evaluations;
      evaluated.interpolated += partialStatistics[w].interpolated;
      const char* flags = needed[w].data();
      std::atomic<bool> hanging{ false }, foot{ false };
      parallel(nodes,
        [&](std::size_t from, std::size_t to)
        {
          bool h = false, o = false;
          for (std::size_t p = from; p < to; ++p)
            if (flags[p])
            {
              if (faultValue[f][p] > 0)
              {
                mask[p] |= bit;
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
  // The blocks found.
  std::vector<Block> blocks(present.size());
  auto blockIndex = [&](std::uint64_t m)
  { return static_cast<std::size_t>(std::lower_bound(present.begin(), present.end(), m) - present.begin()); };
  for (std::size_t b = 0; b < blocks.size(); ++b)
    blocks[b].mask = present[b];
  // The nodes that may be next to another block (26-neighbourhood): those
  // with an axis neighbour in another block, and the nodes around them (a
  // node with a diagonal neighbour in another block is next to one of
  // those). The ghosts are then found among them exactly.
  LargeVector<char> edgeOfBlock(nodes, 0);
  if (blocks.size() > 1)
  {
    const std::size_t rowCount = static_cast<std::size_t>(grid.n[1]) * static_cast<std::size_t>(grid.n[2]);
    const std::size_t stride[3] = { sx, sy, sz };
    parallel(rowCount,
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t row = from; row < to; ++row)
        {
          const int j = static_cast<int>(row % static_cast<std::size_t>(grid.n[1]));
          const int k = static_cast<int>(row / static_cast<std::size_t>(grid.n[1]));
          const std::size_t p0 = nodeIndex(0, j, k);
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
            const std::size_t p0 = nodeIndex(0, c[1], c[2]);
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
  }
  // Per block, the nodes of other blocks next to it (the far ends of the
  // grid edges its surfaces may cross), where its functions continued
  // across its faults are needed too.
  // (Layer by layer in parallel, then joined in order: each block's list
  // is sorted.)
  std::vector<std::vector<std::size_t>> ghosts(blocks.size());
  if (blocks.size() > 1)
  {
    std::vector<std::vector<std::vector<std::size_t>>> ghostsOfLayer(static_cast<std::size_t>(grid.n[2]),
      std::vector<std::vector<std::size_t>>(blocks.size()));
    parallel(static_cast<std::size_t>(grid.n[2]),
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t layer = from; layer < to; ++layer)
          for (std::size_t p = layer * sz; p < (layer + 1) * sz; ++p)
            if (edgeOfBlock[p])
            {
              int c[3];
              nodeCoordinates(p, c);
              std::uint64_t seen[27];
              int distinct = 0;
              for (int k = std::max(0, c[2] - 1); k <= std::min(grid.n[2] - 1, c[2] + 1); ++k)
                for (int j = std::max(0, c[1] - 1); j <= std::min(grid.n[1] - 1, c[1] + 1); ++j)
                  for (int i = std::max(0, c[0] - 1); i <= std::min(grid.n[0] - 1, c[0] + 1); ++i)
                  {
                    const std::uint64_t other = mask[nodeIndex(i, j, k)];
                    if (other != mask[p] && std::find(seen, seen + distinct, other) == seen + distinct)
                    {
                      seen[distinct++] = other;
                      ghostsOfLayer[layer][blockIndex(other)].push_back(p);
                    }
                  }
            }
      });
    for (std::size_t b = 0; b < blocks.size(); ++b)
      for (const auto& layer : ghostsOfLayer)
        ghosts[b].insert(ghosts[b].end(), layer[b].begin(), layer[b].end());
  }
  // Ghost values: per block, per function (faults first, then series).
  std::vector<std::vector<std::vector<double>>> ghostValue(blocks.size());
  // Where node p is among block b's ghosts, or -1.
  std::vector<NodeSlots> ghostSlots(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b)
    ghostSlots[b] = NodeSlots(ghosts[b]);
  auto ghostSlot = [&](std::size_t b, std::size_t p) { return ghostSlots[b].find(p); };
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    ghostValue[b].assign(faultCount + seriesCount, std::vector<double>(ghosts[b].size()));
  }
  // Series (and, off their own block, faults) sampled per block on its
  // nodes and its ghosts: each function is smooth within one block.
  // (Every pair of a block and a series at once, each in parallel within:
  // the pairs' serial steps overlap, and a small block's few coarse cells
  // do not leave a thread idle. Each pair writes its own block's nodes and
  // ghost slots only.)
  std::vector<LargeVector<char>> neededBy(blocks.size()); // 1: the block's node, 2: its ghost
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    const std::uint64_t m = blocks[b].mask;
    auto& flags = neededBy[b];
    flags.resize(nodes);
    parallel(nodes,
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t p = from; p < to; ++p)
          flags[p] = mask[p] == m;
      });
    for (const std::size_t g : ghosts[b])
      flags[g] = 2;
  }
  std::vector<std::vector<double>> seriesIsoValues(seriesCount);
  std::vector<std::pair<std::size_t, std::size_t>> pairs; // (block, series)
  for (std::size_t s = 0; s < seriesCount; ++s)
  {
    if (!model.seriesBuilt(static_cast<int>(s)))
      continue;
    for (int a = 0; a < static_cast<int>(model.rockNames().size()); ++a)
      if (model.seriesOfRock(a) == static_cast<int>(s) &&
        std::isfinite(model.surfaceValue(static_cast<int>(s), model.ageOfRock(a))))
        seriesIsoValues[s].push_back(model.surfaceValue(static_cast<int>(s), model.ageOfRock(a)));
    seriesValue[s].resize(nodes);
    for (std::size_t b = 0; b < blocks.size(); ++b)
      pairs.emplace_back(b, s);
  }
  std::vector<NarrowBandStatistics> pairStatistics(pairs.size());
  parallel(pairs.size(),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t w = from; w < to; ++w)
      {
        const std::size_t b = pairs[w].first, s = pairs[w].second; // (not a structured binding: the lambdas below capture them)
        const std::uint64_t m = blocks[b].mask;
        const char* flags = neededBy[b].data();
        const int series = static_cast<int>(s);
        auto& own = seriesValue[s];
        auto& ghost = ghostValue[b][faultCount + s];
        sampleNarrowBand([&](const Point3& x, Eigen::Vector3d* g) { return model.seriesInBlock(series, inBox(x), m, g); },
          boxGrid, seriesIsoValues[s], boxBand, parallel, &pairStatistics[w], flags,
          [&](std::size_t p, double v, bool)
          {
            if (flags[p] == 1)
              own[p] = v;
            else if (flags[p] == 2)
              ghost[static_cast<std::size_t>(ghostSlot(b, p))] = v;
          });
        for (const auto& [p, at] : outerLayer)
          if (flags[p] == 1)
            own[p] = own[at];
          else if (flags[p] == 2)
          {
            // (A node of the box next to the same block's nodes: a ghost too.)
            const std::ptrdiff_t slot = ghostSlot(b, p), copied = ghostSlot(b, at);
            if (slot >= 0 && copied >= 0)
              ghost[static_cast<std::size_t>(slot)] = ghost[static_cast<std::size_t>(copied)];
          }
      }
    });
  for (const NarrowBandStatistics& pairCount : pairStatistics)
  {
    evaluated.exact += pairCount.evaluations;
    evaluated.interpolated += pairCount.interpolated;
  }
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    const std::uint64_t m = blocks[b].mask;
    // The faults at the ghosts, as in this block (few nodes: exactly).
    parallel(ghosts[b].size(),
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t g = from; g < to; ++g)
          for (std::size_t f = 0; f < faultCount; ++f)
            ghostValue[b][f][g] = model.faultInBlock(static_cast<int>(f), inBox(nodePoint(ghosts[b][g])), m, nullptr);
      });
    evaluated.exact += ghosts[b].size() * faultCount;
  }
  // The cut, exactly near its zero.
  LargeVector<double> cutValue;
  if (options.cut)
  {
    cutValue.resize(nodes);
    sampleNarrowBand([&](const Point3& x, Eigen::Vector3d* g) { return options.cut(x, g); }, full, { 0.0 }, band, parallel,
      &statistics, nullptr, [&](std::size_t p, double v, bool) { cutValue[p] = v; });
    count();
  }
  evaluated.sampling += since(phase);
  phase = Clock::now();

  // The rocks and their terms (the block's fault sides are added per block).
  const auto& order = model.seriesByAge();
  std::vector<int> rank(seriesCount, 0);
  for (std::size_t r = 0; r < order.size(); ++r)
    rank[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
  const int rocks = static_cast<int>(model.rockNames().size());
  std::vector<std::vector<Term>> rockTerms(static_cast<std::size_t>(rocks));
  std::vector<char> rockBuilt(static_cast<std::size_t>(rocks), 0);
  for (int r = 0; r < rocks; ++r)
  {
    const int s = model.seriesOfRock(r), a = model.ageOfRock(r);
    if (!model.seriesBuilt(s))
      continue;
    rockBuilt[static_cast<std::size_t>(r)] = 1;
    auto& terms = rockTerms[static_cast<std::size_t>(r)];
    int inSeries = 0;
    for (int q = 0; q < rocks; ++q)
      inSeries += model.seriesOfRock(q) == s;
    if (a > 0 || !model.seriesIsOldest(s))
      terms.push_back({ Term::Series, s, 1.0, model.surfaceValue(s, a) });
    if (a + 1 < inSeries)
      terms.push_back({ Term::Series, s, -1.0, model.surfaceValue(s, a + 1) });
    for (std::size_t t = 0; t < seriesCount; ++t)
      if (rank[t] > rank[static_cast<std::size_t>(s)] && model.seriesBuilt(static_cast<int>(t)) &&
        !model.seriesIsOldest(static_cast<int>(t)))
        terms.push_back({ Term::Series, static_cast<int>(t), -1.0, model.surfaceValue(static_cast<int>(t), 0) });
    for (int axis = 0; axis < 3; ++axis)
    {
      terms.push_back({ Term::Coordinate, axis, 1.0, box.min(axis) });
      terms.push_back({ Term::Coordinate, axis, -1.0, box.max(axis) });
    }
    if (options.cut)
      terms.push_back({ Term::Cut, 0, -1.0, 0.0 });
    // (An exact clause holds the rock's terms but the box's, and a side of
    // every fault: CsgTetrahedra takes 64 literals.)
    if (terms.size() - 6 + faultCount > 64)
      throw std::invalid_argument("rock solids: at most 64 terms per fault block; rock " + model.rockNames()[static_cast<std::size_t>(r)] +
        " has " + std::to_string(terms.size() - 6 + faultCount));
  }

  // Each series' rocks, oldest first, and their bases (-inf below the
  // oldest, +inf above the youngest): for the exact sets' ranges.
  std::vector<std::vector<int>> seriesRocks(seriesCount);
  std::vector<std::vector<double>> seriesBases(seriesCount);
  for (int q = 0; q < rocks; ++q)
  {
    const std::size_t s = static_cast<std::size_t>(model.seriesOfRock(q));
    const int a = static_cast<int>(seriesRocks[s].size());
    seriesRocks[s].push_back(q);
    seriesBases[s].push_back(a == 0 ? -std::numeric_limits<double>::infinity() : model.surfaceValue(static_cast<int>(s), a));
  }
  for (auto& bases : seriesBases)
    bases.push_back(std::numeric_limits<double>::infinity());
  // Each rock's range of nodes, and each node's block (by index).
  std::vector<std::array<int, 6>> range(static_cast<std::size_t>(rocks), { grid.n[0], grid.n[1], grid.n[2], -1, -1, -1 });
  LargeVector<std::uint32_t> blockOfNode(nodes, 0);
  {
    std::mutex merging;
    parallel(nodes,
      [&](std::size_t from, std::size_t to)
      {
        std::vector<std::array<int, 6>> mine(static_cast<std::size_t>(rocks), { grid.n[0], grid.n[1], grid.n[2], -1, -1, -1 });
        std::size_t last = 0;
        for (std::size_t p = from; p < to; ++p)
        {
          if (blocks[last].mask != mask[p])
            last = blockIndex(mask[p]);
          blockOfNode[p] = static_cast<std::uint32_t>(last);
          int c[3];
          nodeCoordinates(p, c);
          auto include = [&](int rock)
          {
            auto& box6 = mine[static_cast<std::size_t>(rock)];
            for (int a = 0; a < 3; ++a)
            {
              box6[static_cast<std::size_t>(a)] = std::min(box6[static_cast<std::size_t>(a)], c[a]);
              box6[static_cast<std::size_t>(a + 3)] = std::max(box6[static_cast<std::size_t>(a + 3)], c[a]);
            }
          };
          // The exact set of a rock reaches beyond the nodes it holds: a
          // wedge cut off by a younger series goes on between the nodes
          // under it, within a voxel of those where its own series' value
          // lies in its range (whatever the younger series), and a bed
          // thinner than the grid lies between two nodes whose values
          // straddle its range. So a rock's range takes in every node
          // where the values of its series at the node and at its next
          // nodes along x, y and z span part of the rock's range.
          for (std::size_t s = 0; s < seriesCount; ++s)
          {
            if (!model.seriesBuilt(static_cast<int>(s)))
              continue;
            double low = seriesValue[s][p], high = low;
            for (int a = 0; a < 3; ++a)
              if (c[a] + 1 < grid.n[a])
              {
                const double f = seriesValue[s][p + (a == 0 ? sx : a == 1 ? sy : sz)];
                low = std::min(low, f), high = std::max(high, f);
              }
            // Rock a of the series spans [bases[a], bases[a + 1]).
            const std::vector<double>& bases = seriesBases[s];
            for (std::size_t a = 0; a + 1 < bases.size(); ++a)
              if (high >= bases[a] && low < bases[a + 1])
                include(seriesRocks[s][a]);
          }
        }
        const std::lock_guard<std::mutex> lock(merging);
        for (std::size_t r = 0; r < range.size(); ++r)
          for (int a = 0; a < 3; ++a)
          {
            range[r][static_cast<std::size_t>(a)] = std::min(range[r][static_cast<std::size_t>(a)], mine[r][static_cast<std::size_t>(a)]);
            range[r][static_cast<std::size_t>(a + 3)] =
              std::max(range[r][static_cast<std::size_t>(a + 3)], mine[r][static_cast<std::size_t>(a + 3)]);
          }
      });
  }

  // One surface per rock around all its fault blocks at once, the rock's
  // set exactly for the functions' interpolants (CsgTetrahedra.h): a clause per fault
  // block, the block's terms as its literals, on the box's nodes (the
  // box's faces are the grid's, so the caps are exact). A term that is the
  // same function in several blocks (a fault's, as far as the younger
  // faults' sides agree; a series', as far as the sides of the faults that
  // displace it agree) is one function, with a negated literal for a block
  // on a fault's footwall (and for a term below an iso-value): the blocks
  // then meet exactly, and where the rock lies on both sides of a fault
  // there is no face on it.
  // Such a function's samples, before its sign and iso-value (its class:
  // kind, index and the blocks' sides of the faults it depends on), are
  // made once for all the rocks, on the box's nodes.
  GridGeometry inner; // the box's nodes
  inner.origin = grid.node(1, 1, 1);
  inner.spacing = grid.spacing;
  inner.nx = grid.n[0] - 2, inner.ny = grid.n[1] - 2, inner.nz = grid.n[2] - 2;
  using FunctionClass = std::tuple<int, int, std::uint64_t>;
  auto dependsOn = [&](const Term& t) -> std::uint64_t
  {
    if (t.kind == Term::Fault)
      return (std::uint64_t(1) << t.index) - 1; // the younger faults
    if (t.kind == Term::Series)
      return model.faultsDisplacingSeries(t.index);
    return 0;
  };
  auto classOf = [&](const Term& t, std::size_t b) { return FunctionClass(static_cast<int>(t.kind), t.index, blocks[b].mask & dependsOn(t)); };
  // Samples of each class (empty: known nowhere on the box, so no block of
  // the class is there).
  std::map<FunctionClass, UninitializedLargeVector<double>> classSamples;
  std::map<FunctionClass, double> classSpread; // the largest value less the smallest
  // The classes the rocks use, and how many there are of each function
  // (kind and index).
  std::map<FunctionClass, Term> classTerm;
  for (int r = 0; r < rocks; ++r)
    if (rockBuilt[static_cast<std::size_t>(r)])
      for (std::size_t b = 0; b < blocks.size(); ++b)
        for (const Term& t : rockTerms[static_cast<std::size_t>(r)])
          if (t.kind != Term::Coordinate)
            classTerm.emplace(classOf(t, b), t);
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (std::size_t f = 0; f < faultCount; ++f)
      classTerm.emplace(classOf({ Term::Fault, static_cast<int>(f), 1.0, 0.0 }, b), Term{ Term::Fault, static_cast<int>(f), 1.0, 0.0 });
  std::map<std::pair<int, int>, int> classesOfFunction;
  for (const auto& [key, t] : classTerm)
    ++classesOfFunction[{ std::get<0>(key), std::get<1>(key) }];
  auto makeClass = [&](const FunctionClass& key, const Term& t, int sibling)
  {
    const std::uint64_t depends = dependsOn(t), classMask = std::get<2>(key);
    // At each node: its own value when its block is of the class, else
    // the continued one of a block of the class that the node is a ghost
    // of. (The narrow band samples each function exactly where it changes
    // sign, so the interpolants take exact values there: on the maps no
    // interpolated value lies next to a node of the other side.)
    std::vector<std::size_t> sameFunction;
    for (std::size_t c = 0; c < blocks.size(); ++c)
      if ((blocks[c].mask & depends) == classMask)
        sameFunction.push_back(c);
    const std::size_t fn = t.kind == Term::Fault ? static_cast<std::size_t>(t.index) : faultCount + static_cast<std::size_t>(t.index);
    const double* own = t.kind == Term::Cut ? cutValue.data()
      : t.kind == Term::Fault              ? faultValue[static_cast<std::size_t>(t.index)].data()
                                           : seriesValue[static_cast<std::size_t>(t.index)].data();
    UninitializedLargeVector<double> v(inner.size());
    std::atomic<bool> known{ false };
    const std::size_t innerRows = static_cast<std::size_t>(inner.ny) * static_cast<std::size_t>(inner.nz);
    parallel(innerRows,
      [&](std::size_t from, std::size_t to)
      {
        bool any = false;
        for (std::size_t row = from; row < to; ++row)
        {
          const int cj = static_cast<int>(row % static_cast<std::size_t>(inner.ny)), ck = static_cast<int>(row / static_cast<std::size_t>(inner.ny));
          const std::size_t p0 = nodeIndex(1, 1 + cj, 1 + ck), q0 = row * static_cast<std::size_t>(inner.nx);
          for (int ci = 0; ci < inner.nx; ++ci)
          {
            const std::size_t p = p0 + static_cast<std::size_t>(ci);
            double raw = std::numeric_limits<double>::quiet_NaN();
            if (t.kind == Term::Cut || (blocks[blockOfNode[p]].mask & depends) == classMask)
              raw = own[p];
            else
              for (std::size_t c : sameFunction)
              {
                if (neededBy[c][p] != 2)
                  continue;
                const std::ptrdiff_t at = ghostSlot(c, p);
                if (at >= 0)
                {
                  raw = ghostValue[c][fn][static_cast<std::size_t>(at)];
                  break;
                }
              }
            any = any || !std::isnan(raw);
            v[q0 + static_cast<std::size_t>(ci)] = raw;
          }
        }
        if (any)
          known = true;
      });
    // Beyond every block of the class and its ghosts (two nodes or more
    // from such a block: no tetrahedron there holds one of its nodes, so
    // with one fault the block's side of it is negative at all the corners
    // and the clause holds nowhere; where the corners lie in blocks across
    // different faults it may hold in a sliver between them, with these
    // values), the last known value along x, else y, else z stands in, so
    // the function stays continuous in size there. (A constant far
    // outside would push the values next to it off 0 by its size,
    // CsgTetrahedra's Keep, and move their surfaces; another function's
    // values would lie on its zero set.)
    if (known)
    {
      fillUnknown(v, inner, 0.0, parallel);
      const auto [low, high] = std::minmax_element(v.begin(), v.end());
      if (!std::isfinite(*low) || !std::isfinite(*high))
        throw std::runtime_error("rock solids: the model has values that are not finite");
      const double spread = *high - *low;
      classSpread[key] = spread;
      // Two classes of one function may have the same values over a
      // region: where a fault in their dependence does not displace the
      // function there, or where both are filled from the same values. Their
      // zero sets would then lie on one another, which no exact set can
      // part (no point where both cross is defined: the Hamersley map's six
      // faults put points 1e19 m away, and a GemPy unconformity model's
      // rocks overlapped by 6e-5 of the box). So each class of a function
      // with several (its `sibling` number among them) is tilted by a
      // linear function of its own direction, 1e-8 of its spread across the
      // box: coinciding zero sets cross at a small angle instead, and its
      // surfaces move by at most 1e-8 of the function's range (10
      // micrometres for a range of 1 km).
      if (sibling < 0)
        return std::move(v);
      const double golden = 2.399963229728653; // (the golden angle: directions spread apart)
      const double z = 1.0 - 2.0 * (static_cast<double>(sibling % 97) + 0.5) / 97.0, r = std::sqrt(1.0 - z * z);
      const Eigen::Vector3d tilt = 1e-8 * spread *
        Eigen::Vector3d(r * std::cos(golden * static_cast<double>(sibling)), r * std::sin(golden * static_cast<double>(sibling)), z);
      const Eigen::Vector3d step(2.0 / std::max(inner.nx - 1, 1), 2.0 / std::max(inner.ny - 1, 1), 2.0 / std::max(inner.nz - 1, 1));
      parallel(innerRows,
        [&](std::size_t from, std::size_t to)
        {
          for (std::size_t row = from; row < to; ++row)
          {
            const double cj = static_cast<double>(row % static_cast<std::size_t>(inner.ny)),
                         ck = static_cast<double>(row / static_cast<std::size_t>(inner.ny));
            const double base = tilt.y() * (cj * step.y() - 1.0) + tilt.z() * (ck * step.z() - 1.0);
            double* line = v.data() + row * static_cast<std::size_t>(inner.nx);
            for (int ci = 0; ci < inner.nx; ++ci)
              line[ci] += base + tilt.x() * (ci * step.x() - 1.0);
          }
        });
      return std::move(v);
    }
    return UninitializedLargeVector<double>();
  };
  {
    std::map<std::pair<int, int>, int> siblings;
    for (const auto& [key, t] : classTerm)
    {
      const std::pair<int, int> function(std::get<0>(key), std::get<1>(key));
      const int sibling = classesOfFunction[function] > 1 ? siblings[function]++ : -1;
      classSamples.emplace(key, makeClass(key, t, sibling));
    }
  }
  auto exactSurface = [&](const std::vector<Term>& terms, std::size_t termCount, const int rlo[3], const int rdims[3], TriangleMesh& mesh)
  {
    // The rock's box of nodes, within the box's.
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::max(rlo[a], 1);
      hi[a] = std::min(rlo[a] + rdims[a] - 1, grid.n[a] - 2);
    }
    GridGeometry sub;
    sub.origin = grid.node(lo[0], lo[1], lo[2]);
    sub.spacing = grid.spacing;
    sub.nx = hi[0] - lo[0] + 1, sub.ny = hi[1] - lo[1] + 1, sub.nz = hi[2] - lo[2] + 1;
    if (sub.nx < 2 || sub.ny < 2 || sub.nz < 2)
      return;
    CsgLayout layout;
    layout.rowStride = static_cast<std::size_t>(inner.nx);
    layout.layerStride = static_cast<std::size_t>(inner.nx) * static_cast<std::size_t>(inner.ny);
    layout.origin = static_cast<std::size_t>(lo[0] - 1) + layout.rowStride * static_cast<std::size_t>(lo[1] - 1) +
      layout.layerStride * static_cast<std::size_t>(lo[2] - 1);
    std::vector<CsgFunction> functions;
    std::vector<CsgClause> clauses;
    std::map<std::tuple<int, int, double, double, std::uint64_t>, std::uint32_t> functionOf;
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
      CsgClause clause;
      bool absent = false;
      for (std::size_t k = b * termCount; k < (b + 1) * termCount && !absent; ++k)
      {
        const Term& t = terms[k];
        if (t.kind == Term::Coordinate)
          continue; // the grid's faces
        const UninitializedLargeVector<double>& samples = classSamples.at(classOf(t, b));
        absent = samples.empty(); // the block is nowhere on the box
        // (A term below a series' iso-value, or on a fault's footwall, is
        // the negated literal of the function the rock beyond it, or the
        // hanging wall, has: f < 0 against f >= 0, so the two sides part
        // exactly, even where a node's value is exactly 0.)
        const bool complement = t.kind == Term::Fault || t.kind == Term::Series;
        const double sign = complement ? 1.0 : t.sign;
        const auto [it, fresh] = functionOf.try_emplace(std::make_tuple(static_cast<int>(t.kind), t.index, sign, t.offset,
                                                          std::get<2>(classOf(t, b))),
          static_cast<std::uint32_t>(functions.size()));
        clause.push_back({ it->second, complement && t.sign < 0 });
        if (fresh)
          functions.push_back({ samples.data(), sign, t.offset, absent ? -1.0 : classSpread.at(classOf(t, b)) });
      }
      if (!absent)
        clauses.push_back(std::move(clause));
    }
    mesh = csgTetrahedra(sub, functions, clauses, parallel, CsgPath::Fastest, layout).mesh;
    snapToBox(mesh.points, box, grid.spacing, parallel);
  };
  // The rocks in parallel (and the loops within each too): a rock's work
  // is independent of the others'.
  std::vector<RockSolid> solids(static_cast<std::size_t>(rocks));
  auto buildRock = [&](const int r)
  {
    const auto& rockRange = range[static_cast<std::size_t>(r)];
    if (!rockBuilt[static_cast<std::size_t>(r)] || rockRange[3] < 0)
      return; // not built, or nowhere on the grid
    // The terms of each block: the rock's, then its side of every fault.
    const std::size_t termCount = rockTerms[static_cast<std::size_t>(r)].size() + faultCount;
    std::vector<Term> terms; // block b's are [b * termCount, (b + 1) * termCount)
    for (const Block& block : blocks)
    {
      terms.insert(terms.end(), rockTerms[static_cast<std::size_t>(r)].begin(), rockTerms[static_cast<std::size_t>(r)].end());
      for (std::size_t f = 0; f < faultCount; ++f)
        terms.push_back({ Term::Fault, static_cast<int>(f), ((block.mask >> f) & 1) ? 1.0 : -1.0, 0.0 });
    }
    // The nodes around the rock (two more on every side).
    int rlo[3], rdims[3];
    for (int a = 0; a < 3; ++a)
    {
      rlo[a] = std::max(0, rockRange[static_cast<std::size_t>(a)] - 2);
      rdims[a] = std::min(grid.n[a] - 1, rockRange[static_cast<std::size_t>(a + 3)] + 2) - rlo[a] + 1;
    }
    if (rdims[0] < 2 || rdims[1] < 2 || rdims[2] < 2)
      return;
    RockSolid solid;
    solid.rock = r;
    solid.series = model.seriesOfRock(r);
    exactSurface(terms, termCount, rlo, rdims, solid.mesh);
    solid.volume = enclosedVolume(solid.mesh);
    solids[static_cast<std::size_t>(r)] = std::move(solid);
  };
  parallel(static_cast<std::size_t>(rocks),
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t r = from; r < to; ++r)
        buildRock(static_cast<int>(r));
    });
  evaluated.extraction += since(phase);
  if (report)
    *report = evaluated;
  std::vector<RockSolid> out;
  for (auto& s : solids)
    if (!s.mesh.triangles.empty())
      out.push_back(std::move(s)); // (its volume found with its surface)
  return out;
}
}
