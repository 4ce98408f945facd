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
/// (SolidProbes.h's, shared with the unit tests.)
using geosketch::testing::closedSurfaceProblem;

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
