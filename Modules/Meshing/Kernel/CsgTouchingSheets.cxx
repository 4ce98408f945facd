#include "CsgTouchingSheets.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <tuple>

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

namespace
{
/// Four triangles around an edge, in angle about it; they pair as
/// (ring[first], ring[first + 1]) and the other two.
struct Crease
{
  std::int64_t a = 0, b = 0;
  std::array<std::size_t, 4> ring{};
  std::size_t first = 0;
};

/// Disjoint sets of 0 .. n-1 (union-find with path halving).
struct Sets
{
  std::vector<std::size_t> parent;
  explicit Sets(std::size_t n) : parent(n)
  {
    for (std::size_t i = 0; i < n; ++i)
      parent[i] = i;
  }
  std::size_t find(std::size_t x)
  {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

/// Where triangle t is in the ascending list ts (which holds it).
std::size_t indexIn(const std::vector<std::size_t>& ts, std::size_t t)
{
  return static_cast<std::size_t>(std::lower_bound(ts.begin(), ts.end(), t) - ts.begin());
}
}

void separateTouchingSheets(CsgSurface& surface, std::vector<std::int64_t> suspects)
{
  auto& mesh = surface.mesh;
  std::sort(suspects.begin(), suspects.end());
  suspects.erase(std::unique(suspects.begin(), suspects.end()), suspects.end());
  auto suspectIndex = [&](std::int64_t v) -> std::ptrdiff_t
  {
    const auto at = std::lower_bound(suspects.begin(), suspects.end(), v);
    return at != suspects.end() && *at == v ? at - suspects.begin() : -1;
  };
  // The triangles around each suspect.
  std::vector<std::vector<std::size_t>> around(suspects.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::int64_t v : mesh.triangles[t])
      if (const std::ptrdiff_t s = suspectIndex(v); s >= 0)
        around[static_cast<std::size_t>(s)].push_back(t);
  auto third = [&](std::size_t t, std::int64_t a, std::int64_t b)
  {
    for (std::int64_t v : mesh.triangles[t])
      if (v != a && v != b)
        return mesh.points[static_cast<std::size_t>(v)];
    return mesh.points[static_cast<std::size_t>(a)];
  };
  // Per suspect, its triangles by the other end of each of their edges at
  // it; and every edge that four of them share (a crease).
  std::vector<std::vector<std::pair<std::int64_t, std::size_t>>> ends(suspects.size());
  std::vector<Crease> creases;
  for (std::size_t s = 0; s < suspects.size(); ++s)
  {
    const std::int64_t p = suspects[s];
    for (std::size_t t : around[s])
      for (std::int64_t v : mesh.triangles[t])
        if (v != p)
          ends[s].emplace_back(v, t);
    std::sort(ends[s].begin(), ends[s].end());
    for (std::size_t i = 0; i + 3 < ends[s].size(); ++i)
      if (ends[s][i].first == ends[s][i + 3].first && (i + 4 == ends[s].size() || ends[s][i + 4].first != ends[s][i].first) &&
        (i == 0 || ends[s][i - 1].first != ends[s][i].first))
      {
        const std::int64_t q = ends[s][i].first, a = std::min(p, q), b = std::max(p, q);
        if (a != p && suspectIndex(a) >= 0)
          continue; // (found from a)
        // Around the edge in angle; each triangle's outward normal points
        // away from its wedge, so the turn from the first into the set
        // tells which neighbours are paired.
        Crease c;
        c.a = a;
        c.b = b;
        const Point3 pa = mesh.points[static_cast<std::size_t>(a)];
        const Eigen::Vector3d axis = (mesh.points[static_cast<std::size_t>(b)] - pa).normalized();
        const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
        std::array<std::pair<double, std::size_t>, 4> order;
        for (std::size_t k = 0; k < 4; ++k)
        {
          const Eigen::Vector3d w = third(ends[s][i + k].second, a, b) - pa;
          order[k] = { std::atan2(w.dot(e2), w.dot(e1)), ends[s][i + k].second };
        }
        std::sort(order.begin(), order.end());
        for (std::size_t k = 0; k < 4; ++k)
          c.ring[k] = order[k].second;
        const auto& t0 = mesh.triangles[c.ring[0]];
        const Eigen::Vector3d normal = (mesh.points[static_cast<std::size_t>(t0[1])] - mesh.points[static_cast<std::size_t>(t0[0])])
                                         .cross(mesh.points[static_cast<std::size_t>(t0[2])] - mesh.points[static_cast<std::size_t>(t0[0])]);
        const Eigen::Vector3d w = third(c.ring[0], a, b) - pa;
        const Eigen::Vector3d forward = axis.cross(w - axis * axis.dot(w));
        c.first = forward.dot(normal) < 0 ? 0 : 1;
        creases.push_back(c);
      }
  }
  std::sort(creases.begin(), creases.end(), [](const Crease& x, const Crease& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  auto creaseOf = [&](std::int64_t p, std::int64_t q) -> Crease*
  {
    const std::int64_t a = std::min(p, q), b = std::max(p, q);
    const auto at = std::lower_bound(creases.begin(), creases.end(), std::make_pair(a, b),
      [](const Crease& x, const std::pair<std::int64_t, std::int64_t>& key) { return std::tie(x.a, x.b) < std::tie(key.first, key.second); });
    return at != creases.end() && at->a == a && at->b == b ? &*at : nullptr;
  };
  // The fans at suspect s: its triangles joined through the edges two of
  // them share, and through each crease's pairs (fan[i]: the fan of
  // around[s][i], the index of one of its triangles).
  auto fans = [&](std::size_t s)
  {
    const std::vector<std::size_t>& ts = around[s];
    Sets sets(ts.size());
    const auto& e = ends[s];
    for (std::size_t i = 0; i < e.size();)
    {
      std::size_t j = i;
      while (j < e.size() && e[j].first == e[i].first)
        ++j;
      if (j - i == 2)
        sets.join(indexIn(ts, e[i].second), indexIn(ts, e[i + 1].second));
      else if (j - i == 4)
        if (const Crease* c = creaseOf(suspects[s], e[i].first))
          for (std::size_t k : { c->first, c->first + 2 })
            sets.join(indexIn(ts, c->ring[k % 4]), indexIn(ts, c->ring[(k + 1) % 4]));
      i = j;
    }
    for (std::size_t i = 0; i < ts.size(); ++i)
      sets.parent[i] = sets.find(i);
    return sets.parent;
  };
  std::vector<std::vector<std::size_t>> fan(suspects.size());
  for (std::size_t s = 0; s < suspects.size(); ++s)
    fan[s] = fans(s);
  // The angles' pairing parts every crease where the set is two wedges
  // (at one end at least, its two pairs fall in two fans); where a sliver
  // (nearly equal functions) turned the angles, it may leave a crease's
  // ends one fan each, and the other pairing is the one that parts it.
  // Creases that meet at a point decide together (along a line of creases,
  // the pairings of the two at a point part it only as a pair): each group
  // of creases joined by their points takes the pairings that part the
  // most of them and then give its points the most fans, the angles' where
  // these are as many (small groups: every choice is tried; larger ones,
  // one crease at a time).
  auto partedAt = [&](const Crease& c)
  {
    for (std::int64_t v : { c.a, c.b })
    {
      const std::ptrdiff_t s = suspectIndex(v);
      if (s < 0)
        continue;
      const auto& ts = around[static_cast<std::size_t>(s)];
      const auto& f = fan[static_cast<std::size_t>(s)];
      if (f[indexIn(ts, c.ring[c.first])] != f[indexIn(ts, c.ring[(c.first + 2) % 4])])
        return true;
    }
    return false;
  };
  Sets group(creases.size());
  {
    std::vector<std::pair<std::int64_t, std::size_t>> byPoint;
    for (std::size_t i = 0; i < creases.size(); ++i)
    {
      byPoint.emplace_back(creases[i].a, i);
      byPoint.emplace_back(creases[i].b, i);
    }
    std::sort(byPoint.begin(), byPoint.end());
    for (std::size_t i = 1; i < byPoint.size(); ++i)
      if (byPoint[i].first == byPoint[i - 1].first)
        group.join(byPoint[i].second, byPoint[i - 1].second);
  }
  std::vector<std::vector<std::size_t>> groups(creases.size());
  for (std::size_t i = 0; i < creases.size(); ++i)
    groups[group.find(i)].push_back(i);
  for (const std::vector<std::size_t>& members : groups)
  {
    if (members.empty())
      continue;
    std::vector<std::size_t> points; // (the suspects at the group's creases)
    for (std::size_t i : members)
      for (std::int64_t v : { creases[i].a, creases[i].b })
        if (const std::ptrdiff_t s = suspectIndex(v); s >= 0)
          points.push_back(static_cast<std::size_t>(s));
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    std::vector<std::size_t> angles(members.size());
    for (std::size_t k = 0; k < members.size(); ++k)
      angles[k] = creases[members[k]].first;
    std::vector<std::uint8_t> flips(members.size(), 0);
    auto choose = [&](const std::vector<std::uint8_t>& flip)
    {
      for (std::size_t k = 0; k < members.size(); ++k)
        creases[members[k]].first = angles[k] ^ flip[k];
      for (std::size_t s : points)
        fan[s] = fans(s);
      std::size_t parted = 0, fans = 0;
      for (std::size_t i : members)
        parted += partedAt(creases[i]) ? 1 : 0;
      for (std::size_t s : points)
        for (std::size_t i = 0; i < fan[s].size(); ++i)
          fans += fan[s][i] == i ? 1 : 0;
      return std::make_pair(parted, fans);
    };
    std::vector<std::uint8_t> best = flips;
    std::pair<std::size_t, std::size_t> bestScore = choose(best);
    std::size_t bestFlips = 0;
    if (members.size() <= 10)
      for (std::uint32_t set = 1; set < (1u << members.size()); ++set)
      {
        for (std::size_t k = 0; k < members.size(); ++k)
          flips[k] = static_cast<std::uint8_t>((set >> k) & 1u);
        const auto score = choose(flips);
        const auto count = static_cast<std::size_t>(__builtin_popcount(set));
        if (score > bestScore || (score == bestScore && count < bestFlips))
        {
          best = flips;
          bestScore = score;
          bestFlips = count;
        }
      }
    else
      for (std::size_t k = 0; k < members.size(); ++k)
      {
        flips = best;
        flips[k] = 1;
        if (const auto score = choose(flips); score > bestScore)
        {
          best = flips;
          bestScore = score;
        }
      }
    choose(best);
  }
  // A copy of each suspect for every fan but the first (the fans were all
  // found on the points as they were, so a copy made at one suspect does
  // not change another's).
  for (std::size_t s = 0; s < suspects.size(); ++s)
  {
    const std::int64_t p = suspects[s];
    const std::vector<std::size_t>& ts = around[s];
    std::vector<std::int64_t> copyOf(ts.size(), -1);
    const std::size_t firstFan = ts.empty() ? 0 : fan[s][0];
    for (std::size_t i = 0; i < ts.size(); ++i)
    {
      const std::size_t f = fan[s][i];
      if (f == firstFan)
        continue;
      if (copyOf[f] < 0)
      {
        copyOf[f] = static_cast<std::int64_t>(mesh.points.size());
        const Point3 x = mesh.points[static_cast<std::size_t>(p)];
        mesh.points.push_back(x);
        const auto functions = surface.pointFunctions[static_cast<std::size_t>(p)];
        surface.pointFunctions.push_back(functions);
      }
      for (std::int64_t& v : mesh.triangles[ts[i]])
        if (v == p)
          v = copyOf[f];
    }
  }
}
}
}
