#include "FunctionClasses.h"

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace geosketch
{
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

CsgFunction FunctionClass::function(double scale, double shift) const
{
  CsgFunction f;
  f.values = values.data();
  f.scale = scale;
  f.shift = shift;
  f.spread = values.empty() ? -1.0 : spread;
  f.boxed = !dense;
  f.lo = lo;
  f.hi = hi;
  f.tilt = tilt;
  f.step = step;
  if (!brickLeast.empty())
  {
    f.bricks.least = brickLeast.data();
    f.bricks.greatest = brickGreatest.data();
    f.bricks.lo = brickLo;
    f.bricks.hi = brickHi;
  }
  return f;
}

FunctionClass makeFunctionClass(const ModelGrid& grid, const FaultBlocks& blocks, const FunctionSource& source,
  std::uint64_t depends, std::uint64_t classMask, int sibling, const ParallelFor& parallel)
{
  FunctionClass out;
  const GridGeometry& inner = grid.boxNodes;
  const int size[3] = { inner.nx, inner.ny, inner.nz };
  // The blocks of the class, and the box of the nodes where it is known
  // (their own nodes and ghosts; everywhere for a function without blocks).
  std::vector<std::size_t> sameFunction;
  for (std::size_t c = 0; c < blocks.blocks.size(); ++c)
    if ((blocks.blocks[c] & depends) == classMask)
      sameFunction.push_back(c);
  const bool everywhere = source.atGhosts.empty(); // (the cut: one class, no blocks)
  int lo[3] = { size[0], size[1], size[2] }, hi[3] = { -1, -1, -1 };
  if (everywhere)
    for (int a = 0; a < 3; ++a)
      lo[a] = 0, hi[a] = size[a] - 1;
  else
    for (std::size_t c : sameFunction)
      for (int a = 0; a < 3; ++a)
        if (blocks.boxes[c][static_cast<std::size_t>(a + 3)] >= 0)
        {
          // (Full-grid coordinates to the box's nodes'.)
          lo[a] = std::min(lo[a], std::max(blocks.boxes[c][static_cast<std::size_t>(a)] - 1, 0));
          hi[a] = std::max(hi[a], std::min(blocks.boxes[c][static_cast<std::size_t>(a + 3)] - 1, size[a] - 1));
        }
  if (hi[0] < lo[0] || hi[1] < lo[1] || hi[2] < lo[2])
    return out;
  GridGeometry box;
  box.origin = inner.point(lo[0], lo[1], lo[2]);
  box.spacing = inner.spacing;
  box.nx = hi[0] - lo[0] + 1, box.ny = hi[1] - lo[1] + 1, box.nz = hi[2] - lo[2] + 1;
  UninitializedLargeVector<double> v(box.size());
  std::atomic<bool> known{ false };
  const std::size_t boxRows = static_cast<std::size_t>(box.ny) * static_cast<std::size_t>(box.nz);
  parallel(boxRows,
    [&](std::size_t from, std::size_t to)
    {
      bool any = false;
      for (std::size_t row = from; row < to; ++row)
      {
        const int cj = lo[1] + static_cast<int>(row % static_cast<std::size_t>(box.ny)),
                  ck = lo[2] + static_cast<int>(row / static_cast<std::size_t>(box.ny));
        const std::size_t p0 = grid.index(1 + lo[0], 1 + cj, 1 + ck), q0 = row * static_cast<std::size_t>(box.nx);
        for (int ci = 0; ci < box.nx; ++ci)
        {
          const std::size_t p = p0 + static_cast<std::size_t>(ci);
          double raw = std::numeric_limits<double>::quiet_NaN();
          if (everywhere || (blocks.blocks[blocks.blockOfNode[p]] & depends) == classMask)
            raw = source.own[p];
          any = any || !std::isnan(raw);
          v[q0 + static_cast<std::size_t>(ci)] = raw;
        }
      }
      if (any)
        known = true;
    });
  // The other nodes take their value as a ghost of the first block of the
  // class that has them for one (the ghosts are few: each block's list
  // gone through once, not every node looked up in every block's).
  if (!everywhere)
    for (std::size_t c : sameFunction)
    {
      const std::vector<std::size_t>& ghosts = blocks.ghosts[c];
      const auto& values = *source.atGhosts[c];
      for (std::size_t slot = 0; slot < ghosts.size(); ++slot)
      {
        const std::size_t p = ghosts[slot];
        int at[3];
        grid.coordinates(p, at);
        bool inside = true;
        for (int a = 0; a < 3; ++a)
        {
          at[a] -= 1; // (full-grid coordinates to the box's nodes')
          inside = inside && at[a] >= lo[a] && at[a] <= hi[a];
        }
        if (!inside || (blocks.blocks[blocks.blockOfNode[p]] & depends) == classMask)
          continue; // (outside the class's box, or one of its own nodes)
        double& x = v[static_cast<std::size_t>(at[0] - lo[0]) +
          static_cast<std::size_t>(box.nx) * (static_cast<std::size_t>(at[1] - lo[1]) + static_cast<std::size_t>(box.ny) * static_cast<std::size_t>(at[2] - lo[2]))];
        if (std::isnan(x))
        {
          x = values[slot];
          known = known || !std::isnan(x);
        }
      }
    }
  if (!known)
    return out;
  // (The filling of the box is the whole grid's there: every node known
  // lies in it, and beyond it the filling takes the box's nearest node.)
  fillUnknown(v, box, 0.0, parallel);
  const auto [low, high] = std::minmax_element(v.begin(), v.end());
  if (!std::isfinite(*low) || !std::isfinite(*high))
    throw std::runtime_error("rock solids: the model has values that are not finite");
  out.spread = *high - *low;
  for (int a = 0; a < 3; ++a)
  {
    out.lo[static_cast<std::size_t>(a)] = lo[a];
    out.hi[static_cast<std::size_t>(a)] = hi[a];
  }
  out.dense = lo[0] == 0 && lo[1] == 0 && lo[2] == 0 && hi[0] == size[0] - 1 && hi[1] == size[1] - 1 && hi[2] == size[2] - 1;
  if (sibling >= 0)
  {
    const double golden = 2.399963229728653; // (the golden angle: directions spread apart)
    const double z = 1.0 - 2.0 * (static_cast<double>(sibling % 97) + 0.5) / 97.0, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d tilt = 1e-8 * out.spread *
      Eigen::Vector3d(r * std::cos(golden * static_cast<double>(sibling)), r * std::sin(golden * static_cast<double>(sibling)), z);
    const Eigen::Vector3d step(2.0 / std::max(size[0] - 1, 1), 2.0 / std::max(size[1] - 1, 1), 2.0 / std::max(size[2] - 1, 1));
    if (out.dense)
      // Known over the whole box: the tilt in the values themselves.
      parallel(boxRows,
        [&](std::size_t from, std::size_t to)
        {
          for (std::size_t row = from; row < to; ++row)
          {
            const double cj = static_cast<double>(row % static_cast<std::size_t>(box.ny)),
                         ck = static_cast<double>(row / static_cast<std::size_t>(box.ny));
            const double base = tilt.y() * (cj * step.y() - 1.0) + tilt.z() * (ck * step.z() - 1.0);
            double* line = v.data() + row * static_cast<std::size_t>(box.nx);
            for (int ci = 0; ci < box.nx; ++ci)
              line[ci] += base + tilt.x() * (ci * step.x() - 1.0);
          }
        });
    else
      for (int a = 0; a < 3; ++a)
      {
        out.tilt[static_cast<std::size_t>(a)] = tilt(a);
        out.step[static_cast<std::size_t>(a)] = step(a);
      }
  }
  // The least and greatest value per brick meeting the box, over the
  // brick's nodes within it (a brick beyond takes the nearest of these,
  // whose nodes hold those it clamps to).
  const int B = CsgBrickSize;
  std::size_t bricks = 1;
  for (std::size_t a = 0; a < 3; ++a)
  {
    out.brickLo[a] = std::max(0, (lo[a] - 1) / B);
    out.brickHi[a] = std::max(out.brickLo[a], std::min(hi[a], size[static_cast<int>(a)] - 2) / B);
    bricks *= static_cast<std::size_t>(out.brickHi[a] - out.brickLo[a] + 1);
  }
  out.brickLeast.assign(bricks, 0.0);
  out.brickGreatest.assign(bricks, 0.0);
  const int nbx = out.brickHi[0] - out.brickLo[0] + 1, nby = out.brickHi[1] - out.brickLo[1] + 1;
  parallel(bricks,
    [&](std::size_t from, std::size_t to)
    {
      for (std::size_t b = from; b < to; ++b)
      {
        const int index[3] = { out.brickLo[0] + static_cast<int>(b % static_cast<std::size_t>(nbx)),
          out.brickLo[1] + static_cast<int>((b / static_cast<std::size_t>(nbx)) % static_cast<std::size_t>(nby)),
          out.brickLo[2] + static_cast<int>(b / (static_cast<std::size_t>(nbx) * static_cast<std::size_t>(nby))) };
        int from3[3], to3[3];
        for (int a = 0; a < 3; ++a)
        {
          from3[a] = std::clamp(B * index[a], lo[a], hi[a]) - lo[a];
          to3[a] = std::clamp(B * index[a] + B, lo[a], hi[a]) - lo[a];
        }
        double least = std::numeric_limits<double>::infinity(), greatest = -least;
        for (int k = from3[2]; k <= to3[2]; ++k)
          for (int j = from3[1]; j <= to3[1]; ++j)
          {
            const double* line = v.data() + (static_cast<std::size_t>(k) * static_cast<std::size_t>(box.ny) + static_cast<std::size_t>(j)) * static_cast<std::size_t>(box.nx);
            for (int i = from3[0]; i <= to3[0]; ++i)
            {
              least = std::min(least, line[i]);
              greatest = std::max(greatest, line[i]);
            }
          }
        out.brickLeast[b] = least;
        out.brickGreatest[b] = greatest;
      }
    });
  out.values = std::move(v);
  return out;
}
}
