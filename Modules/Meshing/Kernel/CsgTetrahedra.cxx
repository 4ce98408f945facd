// csgTetrahedra (CsgTetrahedra.h): the input checked, the layers of voxels
// extracted (CsgExtractor.h), their points numbered layer by layer, and the
// touching sheets parted (CsgTouchingSheets.h).
#include "CsgTetrahedra.h"

#include "CsgExtractor.h"
#include "CsgTouchingSheets.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace geosketch
{
CsgSurface csgTetrahedra(const GridGeometry& grid, const std::vector<const double*>& values,
  const std::vector<CsgClause>& clauses, const ParallelFor& parallel, CsgPath path)
{
  std::vector<CsgFunction> functions;
  for (const double* v : values)
    functions.push_back({ v, 1.0, 0.0 });
  return csgTetrahedra(grid, functions, clauses, parallel, path);
}

CsgSurface csgTetrahedra(const GridGeometry& grid, const std::vector<CsgFunction>& values,
  const std::vector<CsgClause>& clauses, const ParallelFor& parallel, CsgPath path, const CsgLayout& layout)
{
  if (grid.nx >= 1 && grid.ny >= 1 && ((layout.rowStride != 0 && layout.rowStride < static_cast<std::size_t>(grid.nx)) ||
        (layout.layerStride != 0 &&
          layout.layerStride < (layout.rowStride != 0 ? layout.rowStride : static_cast<std::size_t>(grid.nx)) * static_cast<std::size_t>(grid.ny))))
    throw std::invalid_argument("csgTetrahedra: a layout whose rows or layers overlap");
  for (const CsgClause& clause : clauses)
  {
    if (clause.size() > 64)
      throw std::invalid_argument("csgTetrahedra: a clause of more than 64 literals");
    for (const CsgLiteral& l : clause)
      if (l.function >= values.size() || values[l.function].values == nullptr)
        throw std::invalid_argument("csgTetrahedra: function " + std::to_string(l.function) + " has no values");
  }
  if (values.size() >= csg::Pad)
    throw std::invalid_argument("csgTetrahedra: too many functions");
  CsgSurface surface;
  if (grid.nx < 2 || grid.ny < 2 || grid.nz < 2 || clauses.empty())
    return surface;

  // A clause with a function and its negation holds only on its zero set
  // (no volume): left out.
  std::vector<CsgClause> kept;
  for (const CsgClause& clause : clauses)
  {
    bool contradicts = false;
    for (const CsgLiteral& a : clause)
      for (const CsgLiteral& b : clause)
        contradicts = contradicts || (a.function == b.function && a.negated != b.negated);
    if (!contradicts)
      kept.push_back(clause);
  }
  if (kept.empty())
    return surface;
  csg::Extractor extractor(grid, values, kept, layout);
  extractor.GeneralOnly = path == CsgPath::GeneralOnly;
  extractor.computeMasks(parallel);
  if (extractor.NotFinite)
    throw std::invalid_argument("csgTetrahedra: a function has a value that is not finite");

  // One layer of voxels per item: the order of the output does not depend
  // on the threads.
  const std::size_t layers = static_cast<std::size_t>(grid.nz - 1);
  std::vector<csg::LayerOutput> outputs(layers);
  parallel(layers,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::uint64_t> columns;
      for (std::size_t k = begin; k < end; ++k)
        for (int j = 0; j + 1 < grid.ny; ++j)
          extractor.row(j, static_cast<int>(k), outputs[k], columns);
    });

  // Points named alike are one. A layer shares only the points on the
  // plane of nodes below it with the layer below (every other point's
  // simplex reaches into the layer), and its own points are numbered after
  // the layers before it, in the order it made them.
  std::vector<std::vector<std::int64_t>> id(layers);
  std::vector<std::size_t> fresh(layers + 1, 0);
  parallel(layers,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
      {
        const csg::LayerOutput& out = outputs[k];
        id[k].assign(out.keys.size(), -1);
        for (std::size_t i = 0; i < out.keys.size(); ++i)
        {
          const csg::Key& key = out.keys[i];
          const std::uint64_t corners = key.simplex & 0xff;
          const bool onLowerPlane = (corners & 0xf0) == 0 && (key.functions & csg::CentreBit) == 0 &&
            static_cast<std::size_t>(extractor.coordsOf(key.simplex >> 8)[2]) == k;
          if (k > 0 && onLowerPlane)
          {
            const std::uint32_t below = outputs[k - 1].find(key);
            if (below != csg::LayerOutput::Empty)
            {
              id[k][i] = -2 - static_cast<std::int64_t>(below); // the layer below's point
              continue;
            }
          }
          id[k][i] = static_cast<std::int64_t>(fresh[k + 1]++);
        }
      }
    });
  for (std::size_t k = 0; k < layers; ++k)
    fresh[k + 1] += fresh[k];
  surface.mesh.points.resize(fresh[layers]);
  surface.pointFunctions.resize(fresh[layers]);
  parallel(layers,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
        for (std::size_t i = 0; i < outputs[k].keys.size(); ++i)
          if (id[k][i] >= 0)
          {
            const std::size_t at = fresh[k] + static_cast<std::size_t>(id[k][i]);
            surface.mesh.points[at] = outputs[k].points[i];
            surface.pointFunctions[at] = csg::functionsOf(outputs[k].keys[i].functions);
          }
    });
  // (A point shared with the layer below is that layer's own: not on its
  // own lower plane.)
  auto globalId = [&](std::size_t k, std::uint32_t i)
  {
    const std::int64_t v = id[k][i];
    if (v >= 0)
      return static_cast<std::int64_t>(fresh[k]) + v;
    return static_cast<std::int64_t>(fresh[k - 1]) + id[k - 1][static_cast<std::size_t>(-2 - v)];
  };
  std::vector<std::size_t> firstTriangle(layers + 1, 0);
  for (std::size_t k = 0; k < layers; ++k)
    firstTriangle[k + 1] = firstTriangle[k] + outputs[k].triangles.size();
  surface.mesh.triangles.resize(firstTriangle[layers]);
  surface.function.resize(firstTriangle[layers]);
  parallel(layers,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
        for (std::size_t t = 0; t < outputs[k].triangles.size(); ++t)
        {
          const auto& tri = outputs[k].triangles[t];
          surface.mesh.triangles[firstTriangle[k] + t] = { globalId(k, tri[0]), globalId(k, tri[1]), globalId(k, tri[2]) };
          surface.function[firstTriangle[k] + t] = outputs[k].function[t];
        }
    });
  std::vector<std::int64_t> suspects;
  for (std::size_t k = 0; k < layers; ++k)
    for (std::uint32_t i : outputs[k].suspects)
      suspects.push_back(globalId(k, i));
  if (!suspects.empty())
    csg::separateTouchingSheets(surface, suspects);
  return surface;
}
}

