#include "CsgExtractor.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace geosketch
{
namespace csg
{
Extractor::Extractor(const GridGeometry& grid, const std::vector<CsgFunction>& values, const std::vector<CsgClause>& clauses,
  const CsgLayout& layout)
  : Grid(grid)
  , Values(values)
  , Clauses(clauses)
{
  Origin = layout.origin;
  for (std::size_t a = 0; a < 3; ++a)
  {
    NodeOrigin[a] = layout.node[a];
    ValuesSize[a] = layout.valuesSize[a];
  }
  Step[0] = 1;
  Step[1] = layout.rowStride != 0 ? layout.rowStride : static_cast<std::size_t>(grid.nx);
  Step[2] = layout.layerStride != 0 ? layout.layerStride : Step[1] * static_cast<std::size_t>(grid.ny);
  for (std::size_t a = 0; a < 3; ++a)
    InverseStep[a] = 1.0 / static_cast<double>(Step[a]);
  Span = nodeIndex({ grid.nx - 1, grid.ny - 1, grid.nz - 1 }) + 1 - Origin;
  // Per kind of tetrahedron, the inverse of its edges from corner 0 (the
  // gradient of an interpolant from its corner differences).
  for (int t = 0; t < 6; ++t)
  {
    Eigen::Matrix3d edges;
    for (int i = 0; i < 3; ++i)
    {
      const int corner = kuhn::Tetrahedra[t][i + 1];
      edges.row(i) = Eigen::Vector3d((corner & 1) * grid.spacing.x(), ((corner >> 1) & 1) * grid.spacing.y(),
        ((corner >> 2) & 1) * grid.spacing.z()).transpose();
    }
    Inverse[static_cast<std::size_t>(t)] = edges.inverse();
  }
}

namespace
{
/// scale * (v - shift) over v in [least, greatest] (size and offset:
/// |scale| and |shift|) as [low, high], and a margin for the rounding of
/// the tilt, so that only values clear of a literal's zero decide.
struct ScaledRange
{
  double low, high, margin;
};

inline ScaledRange scaledRange(double scale, double shift, double size, double offset, double least, double greatest)
{
  ScaledRange r{ scale * (least - shift), scale * (greatest - shift),
    1e-9 * size * (std::abs(least) + std::abs(greatest) + offset) + 1e-300 };
  if (r.low > r.high)
    std::swap(r.low, r.high);
  return r;
}

/// Whether a literal of scale * (v - shift) is false for every v in
/// [least, greatest] (false where scale * (v - shift) < 0; negated: >= 0).
inline bool literalDeadFor(bool negated, double scale, double shift, double size, double offset, double least, double greatest)
{
  const ScaledRange r = scaledRange(scale, shift, size, offset, least, greatest);
  return negated ? r.low > r.margin : r.high < -r.margin;
}

/// Whether it is true for every v in [least, greatest].
inline bool literalTrueFor(bool negated, double scale, double shift, double size, double offset, double least, double greatest)
{
  const ScaledRange r = scaledRange(scale, shift, size, offset, least, greatest);
  return negated ? r.high < -r.margin : r.low > r.margin;
}
}

void Extractor::computeMasks(const ParallelFor& parallel)
{
  const std::size_t rows = static_cast<std::size_t>(Grid.ny) * static_cast<std::size_t>(Grid.nz);
  const std::size_t nx = static_cast<std::size_t>(Grid.nx);
  auto rowStart = [&](std::size_t row)
  { return nodeIndex({ 0, static_cast<int>(row % static_cast<std::size_t>(Grid.ny)), static_cast<int>(row / static_cast<std::size_t>(Grid.ny)) }); };
  // Per function, a bound on Keep times any node's largest difference to
  // an axis neighbour (Keep times its range): values above it are kept
  // as they are.
  Threshold.assign(Values.size(), 0.0);
  std::vector<char> used(Values.size(), 0);
  for (const CsgClause& clause : Clauses)
    for (const CsgLiteral& l : clause)
      used[l.function] = 1;
  parallel(Values.size(),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t f = begin; f < end; ++f)
      {
        if (!used[f])
          continue;
        if (Values[f].spread >= 0)
        {
          Threshold[f] = std::max(Keep * std::abs(Values[f].scale) * Values[f].spread, std::numeric_limits<double>::min());
          continue;
        }
        double low = std::numeric_limits<double>::infinity(), high = -low;
        bool finite = true;
        for (std::size_t row = 0; row < rows; ++row)
          for (std::size_t p = rowStart(row), end = p + nx; p < end; ++p)
          {
            const double v = sampled(static_cast<std::uint32_t>(f), p);
            low = std::min(low, v), high = std::max(high, v);
            finite = finite && std::isfinite(v);
          }
        Threshold[f] = std::max(Keep * (high - low), std::numeric_limits<double>::min());
        if (!finite)
          NotFinite = true;
      }
    });
  // The clauses' bits packed into words, a clause within one word (most
  // sets fit one word a node: Fig. 14's rocks have 4 clauses of 5).
  Word.resize(Clauses.size());
  Shift.resize(Clauses.size());
  Bits.resize(Clauses.size());
  Words = 0;
  for (std::size_t c = 0, used = 0; c < Clauses.size(); ++c)
  {
    const std::size_t size = Clauses[c].size();
    if (Words == 0 || used + size > 64)
      ++Words, used = 0;
    Word[c] = Words - 1;
    Shift[c] = static_cast<unsigned>(used);
    Bits[c] = size == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << size) - 1;
    used += size;
  }
  Masks.resize(Words * Span); // (every node's words written below)

  // Bricks (CsgBrickSize voxels a side of the values' grid) where a clause
  // cannot hold: a literal false at every node of the brick, by the
  // least and greatest values its function is given there (with a margin
  // for the rounding of the tilt, so that only values clear of the
  // literal's zero decide). At a node whose every brick is such, the
  // clause's literals are all set false without being evaluated: a
  // tetrahedron there lies in one of those bricks, where that literal is
  // false at its four corners either way, so the clause holds in none of
  // them, as evaluated it would not.
  const int B = CsgBrickSize;
  // (Only the grid's own voxels are extracted: the bricks of those.)
  int brickLo[3], brickCount[3], firstVoxel[3], lastVoxel[3];
  bool bricked = false;
  for (const CsgFunction& f : Values)
    bricked = bricked || f.bricks.least != nullptr;
  for (std::size_t a = 0; a < 3; ++a)
  {
    const int size = a == 0 ? Grid.nx : a == 1 ? Grid.ny : Grid.nz;
    firstVoxel[a] = NodeOrigin[a];
    lastVoxel[a] = NodeOrigin[a] + size - 2;
    brickLo[a] = firstVoxel[a] / B;
    brickCount[a] = lastVoxel[a] / B - brickLo[a] + 1;
    bricked = bricked && ValuesSize[a] >= NodeOrigin[a] + size && size >= 2;
  }
  // dead[c][brick], the bricks meeting this grid, x fastest.
  std::vector<std::vector<char>> dead, deadRow; // (deadRow[c][by + bz * brickCount[1]]: dead in every brick of the row)
  // Per literal (a function, negated or not) the bricks where it is true
  // throughout, and per clause and literal that table (null: none): there
  // its bits are left as cleared, the literal true, without evaluating it
  // (a brick's bounds hold at its nodes, the faces' included).
  std::vector<std::vector<char>> literalTrueIn;
  std::vector<std::vector<const char*>> trueOf(Clauses.size());
  if (bricked)
  {
    const std::size_t brickTotal = static_cast<std::size_t>(brickCount[0]) * brickCount[1] * brickCount[2];
    dead.assign(Clauses.size(), std::vector<char>());
    deadRow.assign(Clauses.size(), std::vector<char>());
    auto literalDead = [&](const CsgLiteral& l, int bx, int by, int bz)
    {
      const CsgFunction& f = Values[l.function];
      const CsgBricks& b = f.bricks;
      if (!b.least)
        return false;
      const int at[3] = { std::clamp(bx, b.lo[0], b.hi[0]), std::clamp(by, b.lo[1], b.hi[1]), std::clamp(bz, b.lo[2], b.hi[2]) };
      const std::size_t k = static_cast<std::size_t>(at[0] - b.lo[0]) +
        static_cast<std::size_t>(b.hi[0] - b.lo[0] + 1) *
          (static_cast<std::size_t>(at[1] - b.lo[1]) + static_cast<std::size_t>(b.hi[1] - b.lo[1] + 1) * static_cast<std::size_t>(at[2] - b.lo[2]));
      double least = b.least[k], greatest = b.greatest[k];
      // The tilt over the brick's nodes (linear: its ends).
      const int index[3] = { bx, by, bz };
      for (std::size_t a = 0; a < 3; ++a)
        if (f.tilt[a] != 0)
        {
          const int first = B * index[a], last = std::min(B * index[a] + B, ValuesSize[a] - 1);
          const double t0 = f.tilt[a] * (first * f.step[a] - 1.0), t1 = f.tilt[a] * (last * f.step[a] - 1.0);
          least += std::min(t0, t1);
          greatest += std::max(t0, t1);
        }
      return literalDeadFor(l.negated, f.scale, f.shift, std::abs(f.scale), std::abs(f.shift), least, greatest);
    };
    // Per literal (a function, negated or not) the bricks where it is
    // false throughout, then per clause the bricks where one of its
    // literals is.
    std::vector<std::pair<std::uint32_t, bool>> literals;
    for (const CsgClause& clause : Clauses)
      for (const CsgLiteral& l : clause)
        if (Values[l.function].bricks.least)
          literals.emplace_back(l.function, l.negated);
    std::sort(literals.begin(), literals.end());
    literals.erase(std::unique(literals.begin(), literals.end()), literals.end());
    std::vector<std::vector<char>> literalDeadIn(literals.size());
    literalTrueIn.assign(literals.size(), std::vector<char>());
    parallel(literals.size(),
      [&](std::size_t from, std::size_t to)
      {
        // (literalDead brick by brick, its clamped indices and the tilt's
        // least and greatest per axis taken once: the same sums in the
        // same order.)
        std::array<std::vector<std::size_t>, 3> clamped;
        std::array<std::vector<double>, 3> tiltLow, tiltHigh;
        for (std::size_t k = from; k < to; ++k)
        {
          const CsgLiteral l{ literals[k].first, literals[k].second };
          const CsgFunction& f = Values[l.function];
          const CsgBricks& b = f.bricks;
          std::vector<char>& d = literalDeadIn[k];
          d.resize(brickTotal);
          std::vector<char>& alive = literalTrueIn[k];
          alive.resize(brickTotal);
          const std::size_t rowLength = static_cast<std::size_t>(b.hi[0] - b.lo[0] + 1);
          const std::size_t planeSize = rowLength * static_cast<std::size_t>(b.hi[1] - b.lo[1] + 1);
          const std::size_t along[3] = { 1, rowLength, planeSize };
          for (std::size_t a = 0; a < 3; ++a)
          {
            clamped[a].resize(static_cast<std::size_t>(brickCount[a]));
            tiltLow[a].assign(static_cast<std::size_t>(brickCount[a]), 0.0);
            tiltHigh[a].assign(static_cast<std::size_t>(brickCount[a]), 0.0);
            for (int i = 0; i < brickCount[a]; ++i)
            {
              const int index = brickLo[a] + i;
              clamped[a][static_cast<std::size_t>(i)] = along[a] * static_cast<std::size_t>(std::clamp(index, b.lo[a], b.hi[a]) - b.lo[a]);
              if (f.tilt[a] != 0)
              {
                const int first = B * index, last = std::min(B * index + B, ValuesSize[a] - 1);
                const double t0 = f.tilt[a] * (first * f.step[a] - 1.0), t1 = f.tilt[a] * (last * f.step[a] - 1.0);
                tiltLow[a][static_cast<std::size_t>(i)] = std::min(t0, t1);
                tiltHigh[a][static_cast<std::size_t>(i)] = std::max(t0, t1);
              }
            }
          }
          const double scale = f.scale, shift = f.shift, size = std::abs(f.scale), offset = std::abs(f.shift);
          const bool tilted[3] = { f.tilt[0] != 0, f.tilt[1] != 0, f.tilt[2] != 0 };
          std::size_t at = 0;
          for (int bz = 0; bz < brickCount[2]; ++bz)
            for (int by = 0; by < brickCount[1]; ++by)
            {
              const std::size_t yz = clamped[1][static_cast<std::size_t>(by)] + clamped[2][static_cast<std::size_t>(bz)];
              for (int bx = 0; bx < brickCount[0]; ++bx)
              {
                const std::size_t q = clamped[0][static_cast<std::size_t>(bx)] + yz;
                double least = b.least[q], greatest = b.greatest[q];
                const std::size_t index[3] = { static_cast<std::size_t>(bx), static_cast<std::size_t>(by), static_cast<std::size_t>(bz) };
                for (std::size_t a = 0; a < 3; ++a)
                  if (tilted[a])
                  {
                    least += tiltLow[a][index[a]];
                    greatest += tiltHigh[a][index[a]];
                  }
                alive[at] = literalTrueFor(l.negated, scale, shift, size, offset, least, greatest);
                d[at++] = literalDeadFor(l.negated, scale, shift, size, offset, least, greatest);
              }
            }
        }
      });
    parallel(Clauses.size(),
      [&](std::size_t from, std::size_t to)
      {
        for (std::size_t c = from; c < to; ++c)
        {
          std::vector<const char*> mine;
          trueOf[c].assign(Clauses[c].size(), nullptr);
          for (std::size_t k = 0; k < Clauses[c].size(); ++k)
          {
            const CsgLiteral& l = Clauses[c][k];
            const auto it = std::lower_bound(literals.begin(), literals.end(), std::make_pair(l.function, l.negated));
            if (it != literals.end() && *it == std::make_pair(l.function, l.negated))
            {
              mine.push_back(literalDeadIn[static_cast<std::size_t>(it - literals.begin())].data());
              trueOf[c][k] = literalTrueIn[static_cast<std::size_t>(it - literals.begin())].data();
            }
          }
          if (mine.empty())
            continue; // (empty: never dead by brick)
          std::vector<char>& d = dead[c];
          d.assign(brickTotal, 0);
          for (const char* literal : mine)
            for (std::size_t b = 0; b < brickTotal; ++b)
              d[b] |= literal[b];
          // (And whether it is dead in every brick of a row of bricks.)
          const std::size_t rowsOfBricks = static_cast<std::size_t>(brickCount[1]) * static_cast<std::size_t>(brickCount[2]);
          std::vector<char>& r = deadRow[c];
          r.assign(rowsOfBricks, 1);
          for (std::size_t row = 0; row < rowsOfBricks; ++row)
            for (std::size_t bx = 0; bx < static_cast<std::size_t>(brickCount[0]) && r[row]; ++bx)
              r[row] = d[row * static_cast<std::size_t>(brickCount[0]) + bx];
        }
      });
  }
  // Per brick, the clauses live there, and those live there or in a brick
  // across one of its faces.
  AllClauses.resize(Clauses.size());
  for (std::size_t c = 0; c < Clauses.size(); ++c)
    AllClauses[c] = static_cast<std::uint32_t>(c);
  Bricked = bricked;
  if (bricked)
  {
    for (std::size_t a = 0; a < 3; ++a)
      BrickLo[a] = brickLo[a], BrickCount[a] = brickCount[a];
    const std::size_t brickTotal = static_cast<std::size_t>(brickCount[0]) * brickCount[1] * brickCount[2];
    auto liveIn = [&](std::size_t c, std::size_t b) { return dead[c].empty() || !dead[c][b]; };
    LiveStart.assign(brickTotal + 1, 0);
    NearStart.assign(brickTotal + 1, 0);
    LiveClauses.clear();
    NearClauses.clear();
    const std::size_t stride[3] = { 1, static_cast<std::size_t>(brickCount[0]),
      static_cast<std::size_t>(brickCount[0]) * static_cast<std::size_t>(brickCount[1]) };
    std::size_t b = 0;
    for (int bz = 0; bz < brickCount[2]; ++bz)
      for (int by = 0; by < brickCount[1]; ++by)
        for (int bx = 0; bx < brickCount[0]; ++bx, ++b)
        {
          const int at[3] = { bx, by, bz };
          for (std::size_t c = 0; c < Clauses.size(); ++c)
          {
            const bool live = liveIn(c, b);
            bool near = live;
            for (std::size_t a = 0; a < 3 && !near; ++a)
              near = (at[a] > 0 && liveIn(c, b - stride[a])) || (at[a] + 1 < brickCount[a] && liveIn(c, b + stride[a]));
            if (live)
              LiveClauses.push_back(static_cast<std::uint32_t>(c));
            if (near)
              NearClauses.push_back(static_cast<std::uint32_t>(c));
          }
          LiveStart[b + 1] = static_cast<std::uint32_t>(LiveClauses.size());
          NearStart[b + 1] = static_cast<std::uint32_t>(NearClauses.size());
        }
  }
  // Each word with every literal of its clauses negative.
  std::vector<std::uint64_t> allNegative(Words, 0);
  for (std::size_t c = 0; c < Clauses.size(); ++c)
    allNegative[Word[c]] |= Bits[c] << Shift[c];

  // The bricks a node of the values' grid touches along one axis (those
  // of the voxels on either side of it), as local brick indices (-1: none).
  auto bricksOfNode = [&](std::size_t a, int g, int out[2])
  {
    out[0] = out[1] = -1;
    int k = 0;
    for (int voxel : { g - 1, g })
      if (voxel >= firstVoxel[a] && voxel <= lastVoxel[a])
      {
        const int b = voxel / B - brickLo[a];
        if (k == 0 || out[0] != b)
          out[k++] = b;
      }
  };

  // A node's own brick along an axis (local index): the brick whose
  // voxels it is the lower corner of, or the last voxel's brick for the
  // last node (a brick's bounds hold at its nodes, its far face's too).
  auto ownBrick = [&](std::size_t a, int g) { return std::min(g, lastVoxel[a]) / B - brickLo[a]; };

  parallel(rows,
    [&](std::size_t firstRow, std::size_t lastRow)
    {
      // The row's live runs of nodes [first, last) per clause.
      std::vector<std::pair<std::size_t, std::size_t>> runs, literalRuns;
      std::vector<char> liveBrick(static_cast<std::size_t>(bricked ? brickCount[0] : 0));
      for (std::size_t row = firstRow; row < lastRow; ++row)
      {
        const int j = static_cast<int>(row % static_cast<std::size_t>(Grid.ny)), k = static_cast<int>(row / static_cast<std::size_t>(Grid.ny));
        const std::size_t begin = rowStart(row), end = begin + nx;
        // (Every literal negative to begin with; each clause's live runs
        // of nodes cleared and evaluated below.)
        for (std::size_t p = begin; p < end; ++p)
          for (std::size_t w = 0; w < Words; ++w)
            Masks[(p - Origin) * Words + w] = allNegative[w];
        int byOf[2] = { -1, -1 }, bzOf[2] = { -1, -1 };
        std::size_t ownRow = 0; // the row of bricks of the row's nodes' own bricks
        if (bricked)
        {
          bricksOfNode(1, NodeOrigin[1] + j, byOf);
          bricksOfNode(2, NodeOrigin[2] + k, bzOf);
          ownRow = static_cast<std::size_t>(brickCount[0]) *
            (static_cast<std::size_t>(ownBrick(1, NodeOrigin[1] + j)) +
              static_cast<std::size_t>(brickCount[1]) * static_cast<std::size_t>(ownBrick(2, NodeOrigin[2] + k)));
        }
        // (A literal at a time along the row: each function read in order.)
        for (std::size_t c = 0; c < Clauses.size(); ++c)
        {
          std::uint64_t* out = Masks.data() + Word[c];
          const std::size_t stride = Words;
          runs.assign(1, { std::size_t(0), nx });
          if (bricked && !dead[c].empty())
          {
            // (Nothing to do in a row whose bricks the clause is dead in,
            // every literal false there as set above: most clauses, a
            // fault block's, in most rows.)
            bool anyLive = false;
            for (int by : byOf)
              for (int bz : bzOf)
                anyLive = anyLive ||
                  (by >= 0 && bz >= 0 && !deadRow[c][static_cast<std::size_t>(by) + static_cast<std::size_t>(brickCount[1]) * static_cast<std::size_t>(bz)]);
            if (!anyLive)
              continue;
            // The x bricks where the clause may hold in one of the row's
            // bricks along y and z; a node is live when a brick on either
            // side of it is.
            std::fill(liveBrick.begin(), liveBrick.end(), 0);
            for (int by : byOf)
              for (int bz : bzOf)
                if (by >= 0 && bz >= 0)
                {
                  const char* deadRow = dead[c].data() + static_cast<std::size_t>(brickCount[0]) *
                      (static_cast<std::size_t>(by) + static_cast<std::size_t>(brickCount[1]) * static_cast<std::size_t>(bz));
                  for (std::size_t bx = 0; bx < liveBrick.size(); ++bx)
                    liveBrick[bx] |= static_cast<char>(deadRow[bx] == 0);
                }
            runs.clear();
            for (int bx = 0; bx < brickCount[0]; ++bx)
            {
              if (!liveBrick[static_cast<std::size_t>(bx)])
                continue;
              // The brick's voxels' nodes, within the row.
              const int g0 = std::max(B * (brickLo[0] + bx), firstVoxel[0]);
              const int g1 = std::min(B * (brickLo[0] + bx) + B, lastVoxel[0] + 1); // (a voxel's far node)
              const std::size_t first = static_cast<std::size_t>(g0 - NodeOrigin[0]), last = static_cast<std::size_t>(g1 - NodeOrigin[0]) + 1;
              if (!runs.empty() && runs.back().second >= first)
                runs.back().second = std::max(runs.back().second, last);
              else
                runs.emplace_back(first, last);
            }
          }
          // (Every literal false between the runs, as set above.)
          const std::uint64_t clear = ~(Bits[c] << Shift[c]);
          for (const auto& [first, last] : runs)
            for (std::size_t i = first; i < last; ++i)
              out[(begin + i - Origin) * stride] &= clear;
          for (std::size_t l = 0; l < Clauses[c].size(); ++l)
          {
            const CsgFunction& f = Values[Clauses[c][l].function];
            const double scale = f.scale, shift = f.shift;
            const std::uint64_t bit = std::uint64_t(1) << (Shift[c] + l);
            const bool negated = Clauses[c][l].negated;
            // (The runs but the nodes whose own brick has the literal true
            // throughout.)
            const std::vector<std::pair<std::size_t, std::size_t>>* evaluated = &runs;
            if (bricked && !trueOf[c].empty() && trueOf[c][l])
            {
              const char* aliveRow = trueOf[c][l] + ownRow;
              literalRuns.clear();
              for (const auto& [first, last] : runs)
                for (std::size_t i = first; i < last;)
                {
                  const int bx = ownBrick(0, NodeOrigin[0] + static_cast<int>(i));
                  const std::size_t end = bx + 1 == brickCount[0]
                    ? last
                    : std::min(last, static_cast<std::size_t>((bx + 1 + brickLo[0]) * B - NodeOrigin[0]));
                  if (!aliveRow[bx])
                  {
                    if (!literalRuns.empty() && literalRuns.back().second == i)
                      literalRuns.back().second = end;
                    else
                      literalRuns.emplace_back(i, end);
                  }
                  i = end;
                }
              evaluated = &literalRuns;
            }
            if (!f.boxed)
            {
              const double* v = f.values + begin;
              for (const auto& [first, last] : *evaluated)
              {
                if (negated)
                  for (std::size_t i = first; i < last; ++i)
                    out[(begin + i - Origin) * stride] |= scale * (v[i] - shift) >= 0 ? bit : 0;
                else
                  for (std::size_t i = first; i < last; ++i)
                    out[(begin + i - Origin) * stride] |= scale * (v[i] - shift) >= 0 ? 0 : bit;
              }
              continue;
            }
            // A boxed function: its row clamped into the box, the tilt added.
            const int gj = NodeOrigin[1] + j, gk = NodeOrigin[2] + k;
            const int qj = std::clamp(gj, f.lo[1], f.hi[1]), qk = std::clamp(gk, f.lo[2], f.hi[2]);
            const std::size_t rowLength = static_cast<std::size_t>(f.hi[0] - f.lo[0] + 1);
            const double* boxRow = f.values +
              rowLength * (static_cast<std::size_t>(qj - f.lo[1]) + static_cast<std::size_t>(f.hi[1] - f.lo[1] + 1) * static_cast<std::size_t>(qk - f.lo[2]));
            const bool tilted = f.tilt[0] != 0 || f.tilt[1] != 0 || f.tilt[2] != 0;
            const double base = tilted ? f.tilt[1] * (gj * f.step[1] - 1.0) + f.tilt[2] * (gk * f.step[2] - 1.0) : 0.0;
            for (const auto& [first, last] : *evaluated)
              for (std::size_t i = first; i < last; ++i)
              {
                const int gi = NodeOrigin[0] + static_cast<int>(i);
                double v = boxRow[std::clamp(gi, f.lo[0], f.hi[0]) - f.lo[0]];
                if (tilted)
                  v += base + f.tilt[0] * (gi * f.step[0] - 1.0);
                const bool nonNegative = scale * (v - shift) >= 0;
                out[(begin + i - Origin) * stride] |= (negated ? nonNegative : !nonNegative) ? bit : 0;
              }
          }
        }
      }
    });
}

Scratch& Extractor::scratch()
{
  thread_local Scratch s;
  return s;
}

void Extractor::row(int j, int k, LayerOutput& out, std::vector<std::uint64_t>& columns) const
{
  columns.resize(4 * Words);
  std::uint64_t* all[2] = { columns.data(), columns.data() + Words };
  std::uint64_t* some[2] = { columns.data() + 2 * Words, columns.data() + 3 * Words };
  auto column = [&](int i, int slot)
  {
    const std::size_t n0 = (nodeIndex({ i, j, k }) - Origin) * Words, n1 = n0 + Step[1] * Words, n2 = n0 + Step[2] * Words,
                      n3 = n2 + Step[1] * Words;
    for (std::size_t w = 0; w < Words; ++w)
    {
      const std::uint64_t* m = Masks.data() + w;
      all[slot][w] = m[n0] & m[n1] & m[n2] & m[n3];
      some[slot][w] = m[n0] | m[n1] | m[n2] | m[n3];
    }
  };
  const bool rowOnBoundary = j == 0 || k == 0 || j + 2 == Grid.ny || k + 2 == Grid.nz;
  Scratch& z = scratch();
  bool known = false; // whether the column of voxel i's lower x is in its slot
  for (int i = 0; i + 1 < Grid.nx; ++i)
  {
    const int here = i & 1, next = here ^ 1;
    const BrickClauses live = liveClauses({ i, j, k });
    if (live.begin == live.end)
    {
      known = false;
      continue; // missed: every clause has a literal negative throughout
    }
    if (!known)
      column(i, here);
    column(i + 1, next);
    known = true;
    bool filled = false, missed = true;
    for (const std::uint32_t* at = live.begin; at != live.end && !filled; ++at)
    {
      const std::size_t c = *at;
      const std::size_t w = Word[c];
      filled = (((some[here][w] | some[next][w]) >> Shift[c]) & Bits[c]) == 0;
      missed = missed && (((all[here][w] & all[next][w]) >> Shift[c]) & Bits[c]) != 0;
    }
    const bool onBoundary = rowOnBoundary || i == 0 || i + 2 == Grid.nx;
    if ((filled && !onBoundary) || (missed && !filled))
      continue;
    voxel({ i, j, k }, out, z);
  }
}

void Extractor::voxel(const Int3& base, LayerOutput& out, Scratch& z) const
{
  std::array<std::size_t, 8> corners{};
  for (int c = 0; c < 8; ++c)
    corners[static_cast<std::size_t>(c)] = nodeIndex({ base[0] + (c & 1), base[1] + ((c >> 1) & 1), base[2] + ((c >> 2) & 1) });
  const bool onBoundary = base[0] == 0 || base[1] == 0 || base[2] == 0 || base[0] + 2 == Grid.nx ||
    base[1] + 2 == Grid.ny || base[2] + 2 == Grid.nz;
  bool any = false;
  // The one function changing sign here, if only one does (None: none
  // yet; `single` false: more than one, or a voxel on the grid's
  // boundary, where caps are made).
  std::uint32_t only = None;
  bool single = !GeneralOnly;
  // (On the boundary: whether a clause fills the voxel, and whether any
  // literal changes sign between its corners on the grid's faces.)
  bool filled = false, changingOnFaces = false;
  int onFaces = 0; // those corners, as bits
  if (onBoundary)
    for (int i = 0; i < 8; ++i)
      for (int a = 0; a < 3; ++a)
      {
        const int at = base[static_cast<std::size_t>(a)] + ((i >> a) & 1);
        if (at == 0 || at + 1 == (a == 0 ? Grid.nx : a == 1 ? Grid.ny : Grid.nz))
          onFaces |= 1 << i;
      }
  const BrickClauses near = nearClauses(base);
  for (const std::uint32_t* at = near.begin; at != near.end; ++at)
  {
    const std::size_t c = *at;
    std::uint64_t all = ~std::uint64_t(0), some = 0, allOnFaces = ~std::uint64_t(0), someOnFaces = 0;
    // (A clause that holds neither here nor in the voxels across this
    // one's faces cuts no tetrahedron here, nor puts points on their
    // faces or, on the boundary, on the caps' edges from across: the
    // boundary's triangles across a cap's edge lie in this voxel or one
    // across its faces.)
    int away = -1; // whether so (-1: not known yet)
    auto awayHere = [&]()
    {
      if (away < 0)
        away = all != 0 && deadAround(base, corners, c);
      return away == 1;
    };
    for (std::size_t i = 0; i < 8; ++i)
    {
      const std::uint64_t m = mask(c, corners[i]);
      all &= m;
      some |= m;
      if ((onFaces >> i) & 1)
      {
        allOnFaces &= m;
        someOnFaces |= m;
      }
    }
    if (some == 0 && !onBoundary)
      return; // filled
    filled = filled || some == 0;
    changingOnFaces = changingOnFaces || ((someOnFaces & ~allOnFaces) != 0 && !awayHere());
    any = any || all == 0;
    if (!single || (some & ~all) == 0 || awayHere())
      continue;
    for (std::uint64_t m = some & ~all; m && single; m &= m - 1)
    {
      const std::uint32_t f = Clauses[c][static_cast<std::size_t>(__builtin_ctzll(m))].function;
      single = only == None || f == only;
      only = f;
    }
  }
  if (!any)
    return; // missed
  if (single && only != None && singleFunctionVoxel(base, corners, only, onBoundary, out))
    return;
  if (filled && !changingOnFaces && !GeneralOnly)
  {
    filledVoxelCaps(base, corners, out);
    return;
  }
  for (int t = 0; t < 6; ++t)
    tetrahedron(base, t, onBoundary, out, z);
}

bool Extractor::deadAround(const Int3& base, const std::array<std::size_t, 8>& corners, std::size_t c) const
{
  const std::size_t* step = Step;
  const int size[3] = { Grid.nx, Grid.ny, Grid.nz };
  for (int axis = 0; axis < 3; ++axis)
    for (int high = 0; high < 2; ++high)
    {
      if (high ? base[static_cast<std::size_t>(axis)] + 2 >= size[axis] : base[static_cast<std::size_t>(axis)] == 0)
        continue; // (no voxel there)
      std::uint64_t all = ~std::uint64_t(0);
      for (std::size_t i = 0; i < 8; ++i)
        if (((i >> axis) & 1) == static_cast<std::size_t>(high))
        {
          const std::size_t n = corners[i];
          all &= mask(c, n) & mask(c, high ? n + step[axis] : n - step[axis]);
        }
      if (all == 0)
        return false;
    }
  return true;
}
}
}
