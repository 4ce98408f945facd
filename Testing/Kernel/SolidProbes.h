// Probes of rock solids for tests: a surface closed, 2-manifold, oriented
// and without flat triangles; the model box's volume.
#pragma once

#include "GeologicModel.h"
#include "MarchingTetrahedra.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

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
