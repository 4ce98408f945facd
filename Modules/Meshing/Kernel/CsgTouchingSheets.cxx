#include "CsgTouchingSheets.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace geosketch
{
namespace csg
{
void markTouchingSuspects(const std::vector<Piece>& pieces, const std::vector<Vertex>& pool, std::size_t cutting,
  std::vector<std::array<int, 2>>& creases, LayerOutput& out)
{
  creases.clear();
  // An edge of more than two pieces: the set is two wedges touching along
  // a crease there (four pieces around it).
  for (const Piece& piece : pieces)
    for (std::size_t i = 0; i < piece.cell.v.size(); ++i)
      if (piece.cell.support[i] >= 0)
      {
        const int a = piece.cell.v[i], b = piece.cell.v[(i + 1) % piece.cell.v.size()];
        creases.push_back({ std::min(a, b), std::max(a, b) });
      }
  std::sort(creases.begin(), creases.end());
  for (std::size_t i = 0; i + 2 < creases.size(); ++i)
    if (creases[i] == creases[i + 2])
      for (const int v : creases[i])
        out.suspects.push_back(out.add(pool[static_cast<std::size_t>(v)]));
  // Or two corners of the set touching at a point where three planes cross
  // (all their edges shared by two pieces): such points are looked at too.
  if (cutting >= 3)
    for (const Piece& piece : pieces)
      for (const std::int16_t v : piece.cell.v)
        if ((pool[static_cast<std::size_t>(v)].key.functions & Pad) != Pad && pool[static_cast<std::size_t>(v)].count == 4)
          out.suspects.push_back(out.add(pool[static_cast<std::size_t>(v)]));
}

void separateTouchingSheets(CsgSurface& surface, std::vector<std::int64_t> suspects)
{
  auto& mesh = surface.mesh;
  std::sort(suspects.begin(), suspects.end());
  suspects.erase(std::unique(suspects.begin(), suspects.end()), suspects.end());
  // The triangles around each suspect.
  std::vector<std::vector<std::size_t>> around(suspects.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::int64_t v : mesh.triangles[t])
    {
      const auto at = std::lower_bound(suspects.begin(), suspects.end(), v);
      if (at != suspects.end() && *at == v)
        around[static_cast<std::size_t>(at - suspects.begin())].push_back(t);
    }
  auto third = [&](std::size_t t, std::int64_t a, std::int64_t b)
  {
    for (std::int64_t v : mesh.triangles[t])
      if (v != a && v != b)
        return mesh.points[static_cast<std::size_t>(v)];
    return mesh.points[static_cast<std::size_t>(a)];
  };
  for (std::size_t s = 0; s < suspects.size(); ++s)
  {
    const std::int64_t p = suspects[s];
    const std::vector<std::size_t>& ts = around[s];
    std::vector<std::size_t> parent(ts.size());
    for (std::size_t i = 0; i < parent.size(); ++i)
      parent[i] = i;
    auto find = [&](std::size_t x)
    {
      while (parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return x;
    };
    auto join = [&](std::size_t a, std::size_t b) { parent[find(a)] = find(b); };
    // The triangles by the other end of each of their edges at p (now: a
    // copy made at another suspect already shows).
    std::vector<std::pair<std::int64_t, std::size_t>> ends;
    for (std::size_t i = 0; i < ts.size(); ++i)
      for (std::int64_t v : mesh.triangles[ts[i]])
        if (v != p)
          ends.emplace_back(v, i);
    std::sort(ends.begin(), ends.end());
    for (std::size_t i = 0; i < ends.size();)
    {
      std::size_t j = i;
      while (j < ends.size() && ends[j].first == ends[i].first)
        ++j;
      const std::int64_t q = ends[i].first;
      if (j - i == 2)
        join(ends[i].second, ends[i + 1].second);
      else if (j - i == 4)
      {
        // Around the edge in angle; each triangle's outward normal points
        // away from its wedge, so the turn from the first into the set
        // tells which neighbours are paired.
        const std::int64_t a = std::min(p, q), b = std::max(p, q);
        const Point3 pa = mesh.points[static_cast<std::size_t>(a)];
        const Eigen::Vector3d axis = (mesh.points[static_cast<std::size_t>(b)] - pa).normalized();
        const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
        std::array<std::pair<double, std::size_t>, 4> order;
        for (std::size_t k = 0; k < 4; ++k)
        {
          const Eigen::Vector3d w = third(ts[ends[i + k].second], a, b) - pa;
          order[k] = { std::atan2(w.dot(e2), w.dot(e1)), ends[i + k].second };
        }
        std::sort(order.begin(), order.end());
        const auto& t0 = mesh.triangles[ts[order[0].second]];
        const Eigen::Vector3d normal = (mesh.points[static_cast<std::size_t>(t0[1])] - mesh.points[static_cast<std::size_t>(t0[0])])
                                         .cross(mesh.points[static_cast<std::size_t>(t0[2])] - mesh.points[static_cast<std::size_t>(t0[0])]);
        const Eigen::Vector3d w = third(ts[order[0].second], a, b) - pa;
        const Eigen::Vector3d forward = axis.cross(w - axis * axis.dot(w));
        const std::size_t first = forward.dot(normal) < 0 ? 0 : 1;
        join(order[first].second, order[first + 1].second);
        join(order[(first + 2) % 4].second, order[(first + 3) % 4].second);
      }
      i = j;
    }
    // A copy of p for every fan but the first.
    std::vector<std::int64_t> copyOf(ts.size(), -1);
    const std::size_t firstFan = ts.empty() ? 0 : find(0);
    for (std::size_t i = 0; i < ts.size(); ++i)
    {
      const std::size_t fan = find(i);
      if (fan == firstFan)
        continue;
      if (copyOf[fan] < 0)
      {
        copyOf[fan] = static_cast<std::int64_t>(mesh.points.size());
        const Point3 x = mesh.points[static_cast<std::size_t>(p)];
        mesh.points.push_back(x);
        const auto f = surface.pointFunctions[static_cast<std::size_t>(p)];
        surface.pointFunctions.push_back(f);
      }
      for (std::int64_t& v : mesh.triangles[ts[i]])
        if (v == p)
          v = copyOf[fan];
    }
  }
}
}
}
