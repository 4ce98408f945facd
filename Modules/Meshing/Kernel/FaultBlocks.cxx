#include "FaultBlocks.h"

#include "KuhnTetrahedra.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace geosketch
{
std::size_t FaultBlocks::blockIndex(std::uint64_t m) const
{
  return static_cast<std::size_t>(std::lower_bound(blocks.begin(), blocks.end(), m) - blocks.begin());
}

UninitializedLargeVector<char> FaultBlocks::neededBy(std::size_t b, const ParallelFor& parallel) const
{
  UninitializedLargeVector<char> flags(mask.size()); // (each written below, by both threads: no clearing first)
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

namespace
{
/// Whether some point of a tetrahedron satisfies every constraint: in its
/// barycentric coordinates l (l >= 0, their sum 1), a . l >= 0 for every
/// row a (each scaled to a largest entry of 1). Found among the vertices of
/// that part, the points where three of the planes (the faces l_i = 0 and
/// the constraints' zeros) meet.
bool someCornerOfThePartHolds(const std::vector<std::array<double, 4>>& constraints)
{
  const double tolerance = 1e-12;
  // (In the coordinates l1, l2, l3, l0 being 1 less their sum: a plane
  // n . x = d.)
  auto holds = [&](const Eigen::Vector3d& x)
  {
    const double l0 = 1.0 - x.sum();
    if (l0 < -tolerance || x.minCoeff() < -tolerance)
      return false;
    for (const auto& a : constraints)
      if (a[0] * l0 + a[1] * x(0) + a[2] * x(1) + a[3] * x(2) < -tolerance)
        return false;
    return true;
  };
  for (int i = 0; i < 4; ++i)
    if (holds(i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(Eigen::Vector3d::Unit(i - 1))))
      return true;
  const std::size_t planes = 4 + constraints.size();
  auto plane = [&](std::size_t k, Eigen::Vector3d& n)
  {
    if (k == 0)
    {
      n = Eigen::Vector3d::Ones();
      return 1.0;
    }
    if (k < 4)
    {
      n = Eigen::Vector3d::Unit(static_cast<Eigen::Index>(k - 1));
      return 0.0;
    }
    const auto& a = constraints[k - 4];
    n = Eigen::Vector3d(a[1] - a[0], a[2] - a[0], a[3] - a[0]);
    return -a[0];
  };
  Eigen::Vector3d na, nb, nc;
  for (std::size_t a = 0; a < planes; ++a)
  {
    const double da = plane(a, na);
    for (std::size_t b = a + 1; b < planes; ++b)
    {
      const double db = plane(b, nb);
      for (std::size_t c = std::max<std::size_t>(b + 1, 4); c < planes; ++c) // (three faces meet at a corner: done)
      {
        const double dc = plane(c, nc);
        const Eigen::Vector3d bc = nb.cross(nc), ca = nc.cross(na), ab = na.cross(nb);
        const double det = na.dot(bc);
        if (!(std::abs(det) > 1e-14 * na.norm() * nb.norm() * nc.norm()))
          continue; // (parallel planes)
        if (holds((da * bc + db * ca + dc * ab) / det))
          return true;
      }
    }
  }
  return false;
}

/// Whether every combination of sides with given sides of faults 0..f is
/// one of the blocks (then no block without a node has those sides).
class FullSides
{
public:
  FullSides(const std::vector<std::uint64_t>& blocks, std::size_t faultCount)
    : Faults(faultCount)
    , Counts(faultCount)
  {
    for (std::size_t f = 0; f < faultCount; ++f)
    {
      auto& level = Counts[f];
      for (const std::uint64_t b : blocks)
        level.push_back(b & lowBits(f + 1));
      std::sort(level.begin(), level.end());
    }
  }
  bool full(std::size_t f, std::uint64_t sides) const
  {
    if (Faults - 1 - f >= 32)
      return false;
    const auto& level = Counts[f];
    const auto [first, last] = std::equal_range(level.begin(), level.end(), sides);
    return static_cast<std::size_t>(last - first) == std::size_t(1) << (Faults - 1 - f);
  }
  static std::uint64_t lowBits(std::size_t n) { return n >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << n) - 1; }

private:
  std::size_t Faults;
  std::vector<std::vector<std::uint64_t>> Counts; // per f, the blocks' sides of faults 0..f, sorted
};

/// The combinations of sides that the faults' interpolants realise in a
/// voxel of the box and that no node has (FaultBlocks::hidden), as pairs
/// (mask, the voxel's lowest node), sorted.
///
/// In each Kuhn tetrahedron a point's block is decided as a node's is,
/// youngest fault first: its side of fault f by the interpolant of f as in
/// the sides found so far (the class of f those sides make, whose values
/// at the voxel's nodes are the node's own where its block has those sides,
/// else as in such a block: the ghosts' values, or evaluated). Each side
/// where the part of the tetrahedron decided so far reaches it is followed.
/// The extraction reads the values tilted (by at most `tilt[f]`; `nearZero[f]`:
/// the nodes where fault f's own value is within that of 0) and pushed
/// off 0 (by at most 1e-3 of a difference to a neighbour, keeping their
/// sides): every corner's value is taken as large as those could make it,
/// so that what the extraction realises is found.
///
/// Only voxels where such a block can be are looked at: a corner on the
/// other side of a fault as in the block of another corner than that block
/// is (the other corner's own blocks differing from it at a younger fault),
/// or a value within the tilt of 0. Elsewhere every side followed is one of
/// a corner's. And sides that every combination of which is a block are
/// not followed.
std::vector<std::pair<std::uint64_t, std::size_t>> blocksBetweenNodes(const GeologicModel& model, const ModelGrid& grid,
  const FaultBlocks& blocks, const std::vector<double>& tilt, const std::vector<std::vector<std::size_t>>& nearZero,
  const ParallelFor& parallel, std::size_t& evaluations)
{
  const std::size_t faultCount = blocks.faultIds.size(), blockCount = blocks.blocks.size();
  std::vector<std::pair<std::uint64_t, std::size_t>> found;
  if (faultCount == 0)
    return found;
  const FullSides sides(blocks.blocks, faultCount);
  std::mutex merging;

  // The nodes where it may start: a value within the tilt of 0 (for a
  // fault whose other side there may be no block's)...
  // (With the block a voxel of theirs must have at a corner.)
  std::vector<std::pair<std::size_t, std::uint64_t>> suspects;
  for (std::size_t f = 0; f < faultCount; ++f)
    for (const std::size_t p : nearZero[f])
      if (!sides.full(f, (blocks.mask[p] & FullSides::lowBits(f + 1)) ^ (std::uint64_t(1) << f)))
        suspects.emplace_back(p, blocks.mask[p]);
  // ... or a ghost of a block on the other side of a fault as in it.
  for (std::size_t c = 0; c < blockCount; ++c)
  {
    const std::uint64_t m = blocks.blocks[c];
    const auto& ghosts = blocks.ghosts[c];
    const auto& values = blocks.faultAtGhosts[c];
    parallel(ghosts.size(),
      [&](std::size_t from, std::size_t to)
      {
        std::vector<std::pair<std::size_t, std::uint64_t>> mine;
        for (std::size_t g = from; g < to; ++g)
        {
          const std::size_t p = ghosts[g];
          const std::uint64_t differ = blocks.mask[p] ^ m;
          if (differ == 0)
            continue; // (not a ghost: of the block itself)
          std::size_t first = 0;
          while (!((differ >> first) & 1))
            ++first;
          for (std::size_t f = first + 1; f < faultCount; ++f)
          {
            const double v = values[f][g];
            if ((((m >> f) & 1) ? v <= tilt[f] : v >= -tilt[f]) &&
              !sides.full(f, (m & FullSides::lowBits(f + 1)) ^ (std::uint64_t(1) << f)))
            {
              mine.emplace_back(p, m);
              break;
            }
          }
        }
        if (!mine.empty())
        {
          const std::lock_guard<std::mutex> lock(merging);
          suspects.insert(suspects.end(), mine.begin(), mine.end());
        }
      });
  }
  if (suspects.empty())
    return found;

  // The voxels of the box with such a corner and a corner in that block.
  auto cornerNode = [&](std::size_t v0, int c)
  {
    return v0 + static_cast<std::size_t>(kuhn::cornerOffset(c, 0)) * grid.sx +
      static_cast<std::size_t>(kuhn::cornerOffset(c, 1)) * grid.sy + static_cast<std::size_t>(kuhn::cornerOffset(c, 2)) * grid.sz;
  };
  std::vector<std::size_t> voxels;
  for (const auto& [p, m] : suspects)
  {
    int c[3];
    grid.coordinates(p, c);
    for (int d = 0; d < 8; ++d)
    {
      const int v[3] = { c[0] - (d & 1), c[1] - ((d >> 1) & 1), c[2] - ((d >> 2) & 1) };
      if (!(v[0] >= 1 && v[1] >= 1 && v[2] >= 1 && v[0] <= grid.n[0] - 3 && v[1] <= grid.n[1] - 3 && v[2] <= grid.n[2] - 3))
        continue;
      const std::size_t v0 = grid.index(v[0], v[1], v[2]);
      bool withBlock = false;
      for (int k = 0; k < 8 && !withBlock; ++k)
        withBlock = blocks.mask[cornerNode(v0, k)] == m;
      if (withBlock)
        voxels.push_back(v0);
    }
  }
  std::sort(voxels.begin(), voxels.end());
  voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());

  // Per voxel (each chunk with its own scratch space).
  struct Voxel
  {
    const GeologicModel& model;
    const ModelGrid& grid;
    const FaultBlocks& blocks;
    const std::vector<double>& tilt;
    const FullSides& sides;
    std::size_t faultCount;
    std::size_t node[8];
    std::uint64_t mask[8];
    std::vector<std::size_t> cornerBlocks; // (their indices)
    // Fault f as in the sides `prefix` (of the faults younger than f) at
    // the voxel's corners, and how far the push may move each.
    struct Class
    {
      std::size_t fault;
      std::uint64_t prefix;
      double value[8], push[8];
    };
    std::vector<Class> known;
    std::vector<std::uint64_t> realised;
    std::vector<std::array<double, 4>> constraints;
    const int* corners = nullptr;
    std::size_t evaluated = 0;

    std::size_t classAt(std::size_t f, std::uint64_t prefix)
    {
      for (std::size_t k = 0; k < known.size(); ++k)
        if (known[k].fault == f && known[k].prefix == prefix)
          return k;
      Class k{ f, prefix, {}, {} };
      const std::uint64_t younger = (std::uint64_t(1) << f) - 1;
      for (int c = 0; c < 8; ++c)
      {
        const std::size_t p = node[c];
        if ((mask[c] & younger) == prefix)
        {
          k.value[c] = blocks.faultValue[f][p];
          continue;
        }
        bool have = false;
        for (const std::size_t b : cornerBlocks)
          if ((blocks.blocks[b] & younger) == prefix)
          {
            const std::ptrdiff_t slot = blocks.ghostSlot(b, p);
            if (slot >= 0)
            {
              k.value[c] = blocks.faultAtGhosts[b][f][static_cast<std::size_t>(slot)];
              have = true;
              break;
            }
          }
        if (!have)
        {
          k.value[c] = model.faultInBlock(static_cast<int>(f), grid.clampToBox(grid.point(p)), prefix, nullptr);
          ++evaluated;
        }
      }
      for (int c = 0; c < 8; ++c)
      {
        double largest = 0;
        for (int a = 0; a < 3; ++a)
          largest = std::max(largest, std::abs(k.value[c ^ (1 << a)] - k.value[c]));
        k.push[c] = 2e-3 * largest; // (the push: 1e-3 of the largest difference to a neighbour)
      }
      known.push_back(k);
      return known.size() - 1;
    }

    /// Whether a block without a node may lie in the voxel at all: each
    /// side followed where some corner of the voxel reaches it (whatever
    /// the other sides there).
    bool mayHoldOne(std::size_t f, std::uint64_t prefix)
    {
      if (f == faultCount)
        return true; // (a combination that is no block: `sides` prunes blocks)
      const Class& k = known[classAt(f, prefix)];
      bool foot = false, hanging = false;
      for (int c = 0; c < 8; ++c)
      {
        const double v = k.value[c];
        const double reach = tilt[f] + (std::abs(v) < k.push[c] + tilt[f] ? k.push[c] : 0.0);
        foot = foot || -v + reach >= 0;
        hanging = hanging || v + reach >= 0;
      }
      const std::uint64_t hangingSides = prefix | (std::uint64_t(1) << f);
      return (foot && !sides.full(f, prefix) && mayHoldOne(f + 1, prefix)) ||
        (hanging && !sides.full(f, hangingSides) && mayHoldOne(f + 1, hangingSides));
    }

    void descend(std::size_t f, std::uint64_t prefix)
    {
      if (f == faultCount)
      {
        if (std::find(realised.begin(), realised.end(), prefix) == realised.end())
          realised.push_back(prefix);
        return;
      }
      const std::size_t at = classAt(f, prefix);
      for (const double side : { -1.0, 1.0 })
      {
        std::array<double, 4> u;
        bool anyHolds = false, allHold = true;
        for (std::size_t i = 0; i < 4; ++i)
        {
          const Class& k = known[at]; // (`known` grows below: read it here)
          const int c = corners[i];
          const double v = k.value[c], signedValue = side * v;
          u[i] = signedValue + tilt[f] + (signedValue >= -tilt[f] && std::abs(v) < k.push[c] + tilt[f] ? k.push[c] : 0.0);
          anyHolds = anyHolds || u[i] >= 0;
          allHold = allHold && u[i] >= 0;
        }
        if (!anyHolds)
          continue;
        const std::uint64_t next = side > 0 ? prefix | (std::uint64_t(1) << f) : prefix;
        if (sides.full(f, next))
          continue; // (every block beyond has nodes)
        if (allHold)
        {
          descend(f + 1, next);
          continue;
        }
        const double scale = std::max({ std::abs(u[0]), std::abs(u[1]), std::abs(u[2]), std::abs(u[3]) });
        for (double& x : u)
          x /= scale;
        constraints.push_back(u);
        // (One constraint holds at a corner, so somewhere.)
        if (constraints.size() == 1 || someCornerOfThePartHolds(constraints))
          descend(f + 1, next);
        constraints.pop_back();
      }
    }
  };
  std::atomic<std::size_t> evaluated{ 0 };
  parallel(voxels.size(),
    [&](std::size_t from, std::size_t to)
    {
      std::vector<std::pair<std::uint64_t, std::size_t>> mine;
      Voxel voxel{ model, grid, blocks, tilt, sides, faultCount, {}, {}, {}, {}, {}, {}, nullptr, 0 };
      for (std::size_t w = from; w < to; ++w)
      {
        const std::size_t v0 = voxels[w];
        voxel.cornerBlocks.clear();
        voxel.known.clear();
        voxel.realised.clear();
        for (int c = 0; c < 8; ++c)
        {
          voxel.node[c] = cornerNode(v0, c);
          voxel.mask[c] = blocks.mask[voxel.node[c]];
          const std::size_t b = blocks.blockOfNode[voxel.node[c]];
          if (std::find(voxel.cornerBlocks.begin(), voxel.cornerBlocks.end(), b) == voxel.cornerBlocks.end())
            voxel.cornerBlocks.push_back(b);
        }
        if (!voxel.mayHoldOne(0, 0))
          continue;
        for (int t = 0; t < 6; ++t)
        {
          voxel.corners = kuhn::Tetrahedra[t];
          voxel.descend(0, 0);
        }
        for (const std::uint64_t m : voxel.realised)
          if (std::find(voxel.mask, voxel.mask + 8, m) == voxel.mask + 8)
            mine.emplace_back(m, v0);
      }
      evaluated += voxel.evaluated;
      if (!mine.empty())
      {
        const std::lock_guard<std::mutex> lock(merging);
        found.insert(found.end(), mine.begin(), mine.end());
      }
    });
  evaluations += evaluated;
  std::sort(found.begin(), found.end());
  return found;
}

/// Makes the blocks of `between` (pairs of a mask and a voxel's lowest
/// node, sorted) blocks of `out`, and the voxels' nodes their ghosts.
void addBlocksBetweenNodes(const GeologicModel& model, const ModelGrid& grid,
  const std::vector<std::pair<std::uint64_t, std::size_t>>& between, FaultBlocks& out, const ParallelFor& parallel)
{
  const std::size_t faultCount = out.faultIds.size();
  std::vector<std::uint64_t> all = out.blocks;
  for (const auto& entry : between)
    all.push_back(entry.first);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  if (all.size() != out.blocks.size())
  {
    // The blocks found at nodes move to their places among all.
    std::vector<std::vector<std::size_t>> ghosts(all.size());
    std::vector<NodeSlots> slots(all.size());
    std::vector<std::vector<std::vector<double>>> atGhosts(all.size(), std::vector<std::vector<double>>(faultCount));
    for (std::size_t b = 0; b < out.blocks.size(); ++b)
    {
      const std::size_t to = static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), out.blocks[b]) - all.begin());
      ghosts[to] = std::move(out.ghosts[b]);
      slots[to] = std::move(out.ghostSlots[b]);
      atGhosts[to] = std::move(out.faultAtGhosts[b]);
    }
    out.blocks = std::move(all);
    out.ghosts = std::move(ghosts);
    out.ghostSlots = std::move(slots);
    out.faultAtGhosts = std::move(atGhosts);
    parallel(out.mask.size(),
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t p = from; p < to; ++p)
          out.blockOfNode[p] = static_cast<std::uint32_t>(out.blockIndex(out.mask[p]));
      });
  }
  out.hidden.assign(out.blocks.size(), {});
  for (const auto& [m, voxel] : between)
    out.hidden[out.blockIndex(m)].push_back(voxel);
  std::atomic<std::size_t> evaluated{ 0 };
  for (std::size_t b = 0; b < out.blocks.size(); ++b)
  {
    if (out.hidden[b].empty())
      continue;
    std::vector<std::size_t> merged = out.ghosts[b];
    for (const std::size_t v0 : out.hidden[b])
      for (int c = 0; c < 8; ++c)
        merged.push_back(v0 + static_cast<std::size_t>(kuhn::cornerOffset(c, 0)) * grid.sx +
          static_cast<std::size_t>(kuhn::cornerOffset(c, 1)) * grid.sy + static_cast<std::size_t>(kuhn::cornerOffset(c, 2)) * grid.sz);
    std::sort(merged.begin(), merged.end());
    merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
    std::vector<std::vector<double>> values(faultCount, std::vector<double>(merged.size()));
    const std::uint64_t m = out.blocks[b];
    parallel(merged.size(),
      [&](std::size_t from, std::size_t to)
      {
        std::size_t mine = 0;
        double at[64];
        for (std::size_t g = from; g < to; ++g)
        {
          const std::ptrdiff_t old = out.ghostSlots[b].find(merged[g]);
          if (old < 0)
            model.faultsInBlock(grid.clampToBox(grid.point(merged[g])), m, at);
          for (std::size_t f = 0; f < faultCount; ++f)
            values[f][g] = old >= 0 ? out.faultAtGhosts[b][f][static_cast<std::size_t>(old)] : at[f];
          mine += old >= 0 ? 0 : faultCount;
        }
        evaluated += mine;
      });
    out.ghostSlots[b] = NodeSlots(merged);
    out.ghosts[b] = std::move(merged);
    out.faultAtGhosts[b] = std::move(values);
  }
  out.statistics.evaluations += evaluated;
}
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
  // (Their pages cleared by both threads: 8 bytes a node for each fault is
  // the most memory sampled here, and a fresh page's first touch is dear.)
  out.faultValue.resize(faultCount);
  for (auto& values : out.faultValue)
  {
    values.resize(nodes);
    double* v = values.data();
    parallel(nodes,
      [&](std::size_t b, std::size_t e)
      {
        std::fill(v + b, v + e, 0.0);
      });
  }
  std::vector<std::uint64_t> present{ 0 }; // the blocks of the younger faults found so far
  std::vector<double> tilt(faultCount, 0.0);
  std::vector<std::vector<std::size_t>> nearZero(faultCount);
  const int step = std::max(coarseStep, 1);
  for (std::size_t f = 0; f < faultCount; ++f)
  {
    const std::uint64_t bit = std::uint64_t(1) << f;
    const std::size_t partials = present.size();
    // (All the partial blocks' flags in one pass over the masks: a pass
    // per block read the 8-byte masks as many times as there are blocks.)
    std::vector<UninitializedLargeVector<char>> needed(partials); // (every flag written below)
    std::vector<char*> flagsOf(partials);
    for (std::size_t w = 0; w < partials; ++w)
    {
      needed[w].resize(nodes);
      flagsOf[w] = needed[w].data();
    }
    parallel(nodes,
      [&](std::size_t b, std::size_t e)
      {
        // (A run of nodes at a time, its masks in the cache while each
        // block's flags are written, in a loop that vectorises.)
        const std::uint64_t* mask = out.mask.data();
        for (std::size_t run = b; run < e; run += 2048)
        {
          const std::size_t end = std::min(e, run + 2048);
          for (std::size_t w = 0; w < partials; ++w)
          {
            const std::uint64_t partial = present[w];
            char* flags = flagsOf[w];
            for (std::size_t p = run; p < end; ++p)
              flags[p] = mask[p] == partial;
          }
        }
      });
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
    // (A bound on the tilt of the fault's classes, 1e-8 of their spread
    // along each axis: 1e-6 of the fault's largest value on the nodes
    // every coarse step apart, which the spread hardly exceeds twice. The
    // nodes whose value is within it of 0 are kept: there the extraction
    // may find them on the other side, blocksBetweenNodes.)
    {
      double largest = 0;
      const UninitializedLargeVector<double>& values = out.faultValue[f];
      auto next = [&](int c, int a) { return c == grid.n[a] - 1 || c + step < grid.n[a] - 1 ? c + step : grid.n[a] - 1; };
      for (int k = 0; k < grid.n[2]; k = next(k, 2))
        for (int j = 0; j < grid.n[1]; j = next(j, 1))
          for (int i = 0; i < grid.n[0]; i = next(i, 0))
            largest = std::max(largest, std::abs(values[grid.index(i, j, k)]));
      tilt[f] = 1e-6 * largest;
      const double near = tilt[f];
      std::mutex keeping;
      parallel(nodes,
        [&](std::size_t from, std::size_t to)
        {
          std::vector<std::size_t> mine;
          for (std::size_t p = from; p < to; p += 8)
          {
            const std::size_t end = std::min(p + 8, to);
            bool any = false;
            for (std::size_t q = p; q < end; ++q)
              any |= std::abs(values[q]) <= near;
            if (any)
              for (std::size_t q = p; q < end; ++q)
                if (std::abs(values[q]) <= near)
                  mine.push_back(q);
          }
          if (!mine.empty())
          {
            const std::lock_guard<std::mutex> lock(keeping);
            nearZero[f].insert(nearZero[f].end(), mine.begin(), mine.end());
          }
        });
    }
    // Each node's side of the fault, and which sides each partial block
    // has (one pass over the nodes, each node's partial block found among
    // them: the last one found first, as neighbours mostly share it).
    for (std::size_t w = 0; w < partials; ++w)
    {
      out.statistics.evaluations += partialStatistics[w].evaluations;
      out.statistics.exact += partialStatistics[w].exact;
      out.statistics.interpolated += partialStatistics[w].interpolated;
    }
    std::vector<char> hanging(partials, 0), foot(partials, 0);
    std::mutex sides;
    parallel(nodes,
      [&](std::size_t from, std::size_t to)
      {
        std::vector<char> h(partials, 0), o(partials, 0);
        const double* values = out.faultValue[f].data();
        std::size_t w = 0;
        for (std::size_t p = from; p < to; ++p)
        {
          const std::uint64_t m = out.mask[p];
          if (w >= partials || present[w] != m)
          {
            w = static_cast<std::size_t>(std::find(present.begin(), present.end(), m) - present.begin());
            if (w == partials)
              continue; // (cannot be: every node's mask is one of them)
          }
          if (values[p] > 0)
          {
            out.mask[p] = m | bit;
            h[w] = 1;
          }
          else
            o[w] = 1;
        }
        const std::lock_guard<std::mutex> lock(sides);
        for (std::size_t k = 0; k < partials; ++k)
          hanging[k] |= h[k], foot[k] |= o[k];
      });
    std::vector<std::uint64_t> next;
    for (std::size_t w = 0; w < partials; ++w)
    {
      if (foot[w])
        next.push_back(present[w]);
      if (hanging[w])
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
        double at[64]; // (every fault at once: the restoration through the younger ones is shared)
        for (std::size_t g = from; g < to; ++g)
        {
          model.faultsInBlock(inBox(grid.point(out.ghosts[b][g])), m, at);
          for (std::size_t f = 0; f < faultCount; ++f)
            values[f][g] = at[f];
        }
      });
    out.statistics.evaluations += out.ghosts[b].size() * faultCount;
  }

  // The blocks realised between the nodes (blocksBetweenNodes): each is a
  // block, and the nodes of the voxels where it is are its ghosts.
  {
    // (Only the blocks without a node: one with nodes is a clause of every
    // rock already, and covers such a voxel with its functions as its
    // classes have them there: through the corners' blocks for the sides
    // of the faults the corners have, filled in beyond, FunctionClasses.h.)
    std::vector<std::pair<std::uint64_t, std::size_t>> between;
    if (faultCount < 64 && out.blocks.size() < (std::uint64_t(1) << faultCount)) // (else every block has nodes)
      between = blocksBetweenNodes(model, grid, out, tilt, nearZero, parallel, out.statistics.evaluations);
    out.hidden.assign(blockCount, {});
    if (!between.empty())
      addBlocksBetweenNodes(model, grid, between, out, parallel);
  }

  // Each block's box of nodes (its own and its ghosts).
  {
    const std::array<int, 6> none{ { grid.n[0], grid.n[1], grid.n[2], -1, -1, -1 } };
    out.boxes.assign(out.blocks.size(), none);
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
        std::vector<std::array<int, 6>> mine(out.blocks.size(), none);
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
        for (std::size_t b = 0; b < out.blocks.size(); ++b)
          if (mine[b][3] >= 0)
          {
            const int lo[3] = { mine[b][0], mine[b][1], mine[b][2] }, hi[3] = { mine[b][3], mine[b][4], mine[b][5] };
            include(out.boxes[b], lo);
            include(out.boxes[b], hi);
          }
      });
    for (std::size_t b = 0; b < out.blocks.size(); ++b)
      for (const std::size_t g : out.ghosts[b])
      {
        int c[3];
        grid.coordinates(g, c);
        include(out.boxes[b], c);
      }
  }

  return out;
}
}
