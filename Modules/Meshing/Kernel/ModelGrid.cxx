#include "ModelGrid.h"

#include <algorithm>
#include <stdexcept>

namespace geosketch
{
ModelGrid makeModelGrid(const Box3& box, int nx, int ny, int nz)
{
  if (nx < 2 || ny < 2 || nz < 2)
    throw std::invalid_argument("rock solids: the resolution needs at least 2 points along each axis");
  ModelGrid g;
  g.box = box;
  g.resolution = { nx, ny, nz };
  const int res[3] = { nx, ny, nz };
  for (int a = 0; a < 3; ++a)
  {
    g.spacing(a) = (box.max(a) - box.min(a)) / (res[a] - 1);
    g.n[a] = res[a] + 2; // one node outside the box on each side
  }
  g.origin = box.min - g.spacing;
  g.nodes = static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2];
  g.sx = 1;
  g.sy = static_cast<std::size_t>(g.n[0]);
  g.sz = g.sy * static_cast<std::size_t>(g.n[1]);
  g.full.origin = g.origin;
  g.full.spacing = g.spacing;
  g.full.nx = g.n[0], g.full.ny = g.n[1], g.full.nz = g.n[2];
  g.boxNodes.origin = box.min;
  g.boxNodes.spacing = g.spacing;
  g.boxNodes.nx = nx, g.boxNodes.ny = ny, g.boxNodes.nz = nz;
  g.boxNumbering = { g.index(1, 1, 1), g.sx, g.sy, g.sz };
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
      {
        const int c[3] = { i, j, k };
        int nearest[3];
        bool outer = false;
        for (int a = 0; a < 3; ++a)
        {
          nearest[a] = std::clamp(c[a], 1, g.n[a] - 2);
          outer = outer || nearest[a] != c[a];
        }
        if (outer)
          g.outerLayer.emplace_back(g.index(i, j, k), g.index(nearest[0], nearest[1], nearest[2]));
        else if (i == 1)
          i = g.n[0] - 2; // (the row's inner nodes)
      }
  return g;
}
}
