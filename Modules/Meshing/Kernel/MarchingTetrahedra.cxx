#include "MarchingTetrahedra.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>

namespace geosketch
{
namespace
{
// Voxel corners by bits: x = 1, y = 2, z = 4.
// The six tetrahedra: 0 -> 0+a -> 0+a+b -> 7 for every order (a, b, c) of the axes.
constexpr int Tetrahedra[6][4] = {
  { 0, 1, 3, 7 }, // x, y, z
  { 0, 1, 5, 7 }, // x, z, y
  { 0, 2, 3, 7 }, // y, x, z
  { 0, 2, 6, 7 }, // y, z, x
  { 0, 4, 5, 7 }, // z, x, y
  { 0, 4, 6, 7 }, // z, y, x
};

/// The edge direction index (0..6) of the step from corner a to corner b
/// (b's bits a superset of a's): +x, +y, +z, +x+y, +x+z, +y+z, +x+y+z.
int direction(int a, int b)
{
  switch (b & ~a)
  {
    case 1: return 0;
    case 2: return 1;
    case 4: return 2;
    case 3: return 3;
    case 5: return 4;
    case 6: return 5;
    default: return 6; // 7
  }
}
}

SlabSurface extractSlab(const GridGeometry& g, const double* f, double iso, int k0, int k1)
{
  SlabSurface out;
  const std::int64_t nx = g.nx, ny = g.ny;
  auto index = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + nx * (j + ny * k); };
  // Local point of each edge starting in layers k0..k1 (dense: no hashing).
  const std::int64_t first = index(0, 0, k0);
  std::vector<std::int32_t> seen(static_cast<std::size_t>(nx * ny * (k1 - k0 + 1) * 7), -1);
  auto local = [&](std::int64_t id) -> std::int32_t& { return seen[static_cast<std::size_t>(id - first * 7)]; };
  auto crossing = [&](std::int64_t base, const int ci[3], int a, int b, const double fa, const double fb)
  {
    // a is the corner with the lower bits (the edge starts there).
    const std::int64_t ia = base + (a & 1) + nx * (((a >> 1) & 1) + ny * ((a >> 2) & 1));
    const std::int64_t id = ia * 7 + direction(a, b);
    if (local(id) < 0)
    {
      double t = (iso - fa) / (fb - fa);
      t = std::clamp(t, MarchingTetrahedraSnap, 1.0 - MarchingTetrahedraSnap);
      const Point3 pa = g.point(ci[0] + (a & 1), ci[1] + ((a >> 1) & 1), ci[2] + ((a >> 2) & 1));
      const Point3 pb = g.point(ci[0] + (b & 1), ci[1] + ((b >> 1) & 1), ci[2] + ((b >> 2) & 1));
      local(id) = static_cast<std::int32_t>(out.points.size());
      out.edges.push_back(id);
      out.points.push_back(pa + t * (pb - pa));
    }
    return id;
  };
  for (int k = k0; k < k1; ++k)
    for (int j = 0; j + 1 < g.ny; ++j)
      for (int i = 0; i + 1 < g.nx; ++i)
      {
        double v[8];
        int high = 0;
        for (int c = 0; c < 8; ++c)
        {
          v[c] = f[index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
          high |= (v[c] >= iso) << c;
        }
        if (high == 0 || high == 255)
          continue;
        const std::int64_t base = index(i, j, k);
        const int ci[3] = { i, j, k };
        for (const auto& tet : Tetrahedra)
        {
          int up[4], down[4], nu = 0, nd = 0;
          for (int c : tet)
            ((high >> c) & 1 ? up[nu++] : down[nd++]) = c;
          if (nu == 0 || nd == 0)
            continue;
          // Crossed edges, each from the lower-bit corner to the higher one.
          auto edge = [&](int p, int q)
          {
            const int a = std::min(p, q), b = std::max(p, q);
            return crossing(base, ci, a, b, v[a], v[b]);
          };
          Point3 highCentre = Point3::Zero(), lowCentre = Point3::Zero();
          for (int u = 0; u < nu; ++u)
            highCentre += g.point(i + (up[u] & 1), j + ((up[u] >> 1) & 1), k + ((up[u] >> 2) & 1));
          for (int d = 0; d < nd; ++d)
            lowCentre += g.point(i + (down[d] & 1), j + ((down[d] >> 1) & 1), k + ((down[d] >> 2) & 1));
          const Point3 towardHigh = highCentre / nu - lowCentre / nd;
          auto emit = [&](std::int64_t a, std::int64_t b, std::int64_t c)
          {
            const Point3& pa = out.points[static_cast<std::size_t>(local(a))];
            const Point3& pb = out.points[static_cast<std::size_t>(local(b))];
            const Point3& pc = out.points[static_cast<std::size_t>(local(c))];
            std::int64_t la = local(a), lb = local(b), lc = local(c);
            if ((pb - pa).cross(pc - pa).dot(towardHigh) < 0)
              std::swap(lb, lc);
            out.triangles.push_back({ la, lb, lc });
          };
          if (nu == 1 || nd == 1)
          {
            // One corner apart: a triangle on its three edges.
            const int lone = nu == 1 ? up[0] : down[0];
            const int* others = nu == 1 ? down : up;
            emit(edge(lone, others[0]), edge(lone, others[1]), edge(lone, others[2]));
          }
          else
          {
            // Two and two: a quadrilateral u0d0, u0d1, u1d1, u1d0 in cyclic
            // order, split along its shorter diagonal.
            const std::int64_t e00 = edge(up[0], down[0]), e01 = edge(up[0], down[1]);
            const std::int64_t e11 = edge(up[1], down[1]), e10 = edge(up[1], down[0]);
            const Point3& p00 = out.points[static_cast<std::size_t>(local(e00))];
            const Point3& p01 = out.points[static_cast<std::size_t>(local(e01))];
            const Point3& p11 = out.points[static_cast<std::size_t>(local(e11))];
            const Point3& p10 = out.points[static_cast<std::size_t>(local(e10))];
            if ((p00 - p11).squaredNorm() <= (p01 - p10).squaredNorm())
            {
              emit(e00, e01, e11);
              emit(e00, e11, e10);
            }
            else
            {
              emit(e01, e11, e10);
              emit(e01, e10, e00);
            }
          }
        }
      }
  return out;
}

TriangleMesh mergeSlabs(const std::vector<SlabSurface>& slabs)
{
  // One point per edge id: sort (edge, slab, point) and keep the first of
  // each edge; slabs share only the edges of their common layer.
  struct Entry
  {
    std::int64_t edge;
    std::uint32_t slab, point;
  };
  std::vector<Entry> entries;
  std::size_t total = 0;
  for (const auto& s : slabs)
    total += s.points.size();
  entries.reserve(total);
  for (std::size_t s = 0; s < slabs.size(); ++s)
    for (std::size_t p = 0; p < slabs[s].points.size(); ++p)
      entries.push_back({ slabs[s].edges[p], static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(p) });
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b)
    { return a.edge < b.edge || (a.edge == b.edge && a.slab < b.slab); });
  TriangleMesh mesh;
  mesh.points.reserve(total);
  std::vector<std::vector<std::int64_t>> id(slabs.size());
  for (std::size_t s = 0; s < slabs.size(); ++s)
    id[s].assign(slabs[s].points.size(), -1);
  for (std::size_t k = 0; k < entries.size(); ++k)
  {
    const Entry& e = entries[k];
    if (k == 0 || entries[k - 1].edge != e.edge)
      mesh.points.push_back(slabs[e.slab].points[e.point]);
    id[e.slab][e.point] = static_cast<std::int64_t>(mesh.points.size()) - 1;
  }
  // Triangles refer to their slab's points.
  for (std::size_t s = 0; s < slabs.size(); ++s)
    for (const auto& t : slabs[s].triangles)
      mesh.triangles.push_back({ id[s][static_cast<std::size_t>(t[0])], id[s][static_cast<std::size_t>(t[1])],
        id[s][static_cast<std::size_t>(t[2])] });
  return mesh;
}

TriangleMesh marchingTetrahedra(const GridGeometry& grid, const double* values, double iso)
{
  if (grid.nx < 2 || grid.ny < 2 || grid.nz < 2)
    throw std::invalid_argument("marching tetrahedra: the grid needs at least 2 points along each axis");
  return mergeSlabs({ extractSlab(grid, values, iso, 0, grid.nz - 1) });
}
}
