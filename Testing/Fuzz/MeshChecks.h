// What the meshing fuzzers ask of every surface the kernel makes: indices
// in range, no triangle repeating a point, every directed edge once with its
// reverse once (SolidProbes.h badEdges), one fan of triangles around every
// point (2-manifold there too), finite points; and the volume enclosed,
// measured about a point near the surface (the box's centre) so that a box
// far from the origin loses no digits.
#pragma once

#include "SolidProbes.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace geosketch::fuzz
{
/// "" when `m` is a closed, oriented 2-manifold surface; else what is wrong.
inline std::string closedSurfaceProblem(const TriangleMesh& m)
{
  const auto points = static_cast<std::int64_t>(m.points.size());
  for (const Point3& p : m.points)
    if (!p.allFinite())
      return "a point that is not finite";
  for (const auto& t : m.triangles)
  {
    for (std::int64_t i : t)
      if (i < 0 || i >= points)
        return "a triangle's point index out of range";
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      return "a triangle repeats a point";
  }
  if (const int bad = geosketch::testing::badEdges(m); bad != 0)
    return std::to_string(bad) + " directed edges not matched by exactly one opposite edge";
  // Around every point: (next point, the one after it) of each triangle
  // through it; walking next -> after must visit all of them in one loop.
  std::vector<std::vector<std::pair<std::int64_t, std::int64_t>>> around(m.points.size());
  for (const auto& t : m.triangles)
    for (std::size_t c = 0; c < 3; ++c)
      around[static_cast<std::size_t>(t[c])].push_back({ t[(c + 1) % 3], t[(c + 2) % 3] });
  for (std::size_t p = 0; p < around.size(); ++p)
  {
    auto& fan = around[p];
    if (fan.empty())
      continue;
    std::sort(fan.begin(), fan.end());
    std::size_t steps = 0;
    std::int64_t at = fan.front().first;
    do
    {
      const auto next = std::lower_bound(fan.begin(), fan.end(), std::make_pair(at, std::int64_t(-1)));
      if (next == fan.end() || next->first != at)
        return "the triangles around point " + std::to_string(p) + " do not close";
      at = next->second;
      ++steps;
    } while (at != fan.front().first && steps <= fan.size());
    if (steps != fan.size())
    {
      std::ostringstream s;
      s << "the triangles around point " << p << " (" << m.points[p].transpose() << ") make more than one fan";
      return s.str();
    }
  }
  return {};
}

/// The directed edges of `m` not matched by exactly one opposite edge (what
/// badEdges counts), with the triangle each belongs to.
inline std::vector<std::pair<std::array<std::int64_t, 2>, std::size_t>> unmatchedEdges(const TriangleMesh& m)
{
  std::map<std::array<std::int64_t, 2>, std::vector<std::size_t>> directed;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e)
      directed[{ m.triangles[t][static_cast<std::size_t>(e)], m.triangles[t][static_cast<std::size_t>((e + 1) % 3)] }].push_back(t);
  std::vector<std::pair<std::array<std::int64_t, 2>, std::size_t>> out;
  for (const auto& [edge, triangles] : directed)
  {
    const auto reverse = directed.find({ edge[1], edge[0] });
    if (triangles.size() != 1 || reverse == directed.end() || reverse->second.size() != 1)
      for (std::size_t t : triangles)
        out.push_back({ edge, t });
  }
  return out;
}

/// The volume enclosed by a closed, outward surface, about `centre`.
inline double volumeAbout(const TriangleMesh& m, const Point3& centre)
{
  double v = 0;
  for (const auto& t : m.triangles)
  {
    const Point3 a = m.points[static_cast<std::size_t>(t[0])] - centre;
    const Point3 b = m.points[static_cast<std::size_t>(t[1])] - centre;
    const Point3 c = m.points[static_cast<std::size_t>(t[2])] - centre;
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

/// "" when every point of `m` lies in the box [lo, hi] (to `slack`).
inline std::string outsideProblem(const TriangleMesh& m, const Point3& lo, const Point3& hi, double slack)
{
  for (std::size_t i = 0; i < m.points.size(); ++i)
  {
    const Point3& p = m.points[i];
    if ((p.array() < lo.array() - slack).any() || (p.array() > hi.array() + slack).any())
    {
      std::ostringstream s;
      s << "point " << i << " (" << p.transpose() << ") lies outside the box";
      return s.str();
    }
  }
  return {};
}
}
