// Probes of rock solids for tests: a surface closed, 2-manifold, oriented
// and without flat triangles (closedSurfaceProblem says what is wrong); the
// model box's volume.
#pragma once

#include "GeologicModel.h"
#include "MarchingTetrahedra.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace geosketch::testing
{
/// The triangles collapsed to a line or a point: their area against the
/// square of their longest edge 1e-6 or less. (Where several planes meet
/// within a voxel the triangles may be tiny, a few 1e-5 m across, but not
/// flat.)
inline std::size_t flatTriangles(const TriangleMesh& m, double* flattest = nullptr)
{
  std::size_t flat = 0;
  if (flattest)
    *flattest = 1;
  for (const auto& t : m.triangles)
  {
    const Point3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    const double longest = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
    const double shape = (b - a).cross(c - a).norm() / longest;
    if (flattest)
      *flattest = std::min(*flattest, shape);
    flat += !(shape > 1e-6);
  }
  return flat;
}

/// The directed edges of `m` not matched by exactly one opposite edge
/// (0: every edge shared by exactly two oppositely oriented triangles).
inline int badEdges(const TriangleMesh& m)
{
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e)
      ++directed[{ t[e], t[(e + 1) % 3] }];
  int bad = 0;
  for (const auto& [edge, count] : directed)
    bad += count != 1 || directed.count({ edge.second, edge.first }) != 1;
  return bad;
}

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
  if (const int bad = badEdges(m); bad != 0)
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

/// Every edge shared by exactly two oppositely oriented triangles, and (when
/// `flatToo`) no flat triangle.
inline void expectClosedAndOriented(const TriangleMesh& m, const std::string& what, bool flatToo = true)
{
  EXPECT_EQ(badEdges(m), 0) << what << ": edges not shared by exactly two oppositely oriented triangles";
  if (!flatToo)
    return;
  double flattest = 1;
  EXPECT_EQ(flatTriangles(m, &flattest), 0u) << what << ": degenerate triangles (the flattest: " << flattest << ")";
}

inline double boxVolume(const GeologicModel& model)
{
  const Point3 d = model.box().max - model.box().min;
  return d.x() * d.y() * d.z();
}
}
