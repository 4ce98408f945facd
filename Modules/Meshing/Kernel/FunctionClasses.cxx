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

FunctionClass makeFunctionClass(const ModelGrid& grid, const FaultBlocks& blocks, const FunctionSource& source,
  std::uint64_t depends, std::uint64_t classMask, int sibling, const ParallelFor& parallel)
{
  FunctionClass out;
  const GridGeometry& inner = grid.boxNodes;
  // The blocks of the class.
  std::vector<std::size_t> sameFunction;
  for (std::size_t c = 0; c < blocks.blocks.size(); ++c)
    if ((blocks.blocks[c] & depends) == classMask)
      sameFunction.push_back(c);
  const bool everywhere = source.atGhosts.empty(); // (the cut: one class, no blocks)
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
        const std::size_t p0 = grid.index(1, 1 + cj, 1 + ck), q0 = row * static_cast<std::size_t>(inner.nx);
        for (int ci = 0; ci < inner.nx; ++ci)
        {
          const std::size_t p = p0 + static_cast<std::size_t>(ci);
          double raw = std::numeric_limits<double>::quiet_NaN();
          if (everywhere || (blocks.blocks[blocks.blockOfNode[p]] & depends) == classMask)
            raw = source.own[p];
          else
            for (std::size_t c : sameFunction)
            {
              const std::ptrdiff_t at = blocks.ghostSlot(c, p);
              if (at >= 0)
              {
                raw = (*source.atGhosts[c])[static_cast<std::size_t>(at)];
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
  if (!known)
    return out;
  fillUnknown(v, inner, 0.0, parallel);
  const auto [low, high] = std::minmax_element(v.begin(), v.end());
  if (!std::isfinite(*low) || !std::isfinite(*high))
    throw std::runtime_error("rock solids: the model has values that are not finite");
  out.spread = *high - *low;
  if (sibling >= 0)
  {
    const double golden = 2.399963229728653; // (the golden angle: directions spread apart)
    const double z = 1.0 - 2.0 * (static_cast<double>(sibling % 97) + 0.5) / 97.0, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d tilt = 1e-8 * out.spread *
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
  }
  out.values = std::move(v);
  return out;
}
}
