// Marching tetrahedra: closed, 2-manifold, consistently oriented surfaces
// (every directed edge once, its reverse once), the volume of a sphere, and
// no degenerate triangles where grid values equal the iso-value.
#include "MarchingTetrahedra.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

using namespace geosketch;

namespace
{
std::vector<double> sample(const GridGeometry& g, const std::function<double(const Point3&)>& f)
{
  std::vector<double> v(g.size());
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        v[static_cast<std::size_t>(i + g.nx * (j + g.ny * k))] = f(g.point(i, j, k));
  return v;
}

/// Every directed edge appears once and its reverse once: closed, manifold,
/// consistently oriented.
void expectClosedAndOriented(const TriangleMesh& m)
{
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e)
      ++directed[{ t[e], t[(e + 1) % 3] }];
  for (const auto& [edge, count] : directed)
  {
    ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice in one direction";
    ASSERT_EQ(directed.count({ edge.second, edge.first }), 1u) << "open edge " << edge.first << "-" << edge.second;
  }
}

double signedVolume(const TriangleMesh& m)
{
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.points[t[0]].dot(m.points[t[1]].cross(m.points[t[2]])) / 6.0;
  return v;
}

double minArea(const TriangleMesh& m)
{
  double a = 1e300;
  for (const auto& t : m.triangles)
    a = std::min(a, 0.5 * (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]).norm());
  return a;
}
}

TEST(MarchingTetrahedra, SphereIsClosedOrientedAndHasItsVolume)
{
  GridGeometry g;
  g.origin = Point3(-1.2, -1.2, -1.2);
  g.spacing = Point3::Constant(2.4 / 40);
  g.nx = g.ny = g.nz = 41;
  // f = 1 - |x|: high inside; normals point toward higher values, inward.
  const auto v = sample(g, [](const Point3& p) { return 1.0 - p.norm(); });
  const TriangleMesh m = marchingTetrahedra(g, v.data(), 0.0);
  ASSERT_GT(m.triangles.size(), 1000u);
  expectClosedAndOriented(m);
  // Euler characteristic of a sphere.
  std::map<std::pair<std::int64_t, std::int64_t>, int> edges;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e)
      edges[{ std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3]) }]++;
  EXPECT_EQ(static_cast<long>(m.points.size()) - static_cast<long>(edges.size()) + static_cast<long>(m.triangles.size()), 2);
  // Normals point inward (toward the high side): the signed volume is negative.
  const double exact = 4.0 / 3.0 * M_PI;
  EXPECT_NEAR(-signedVolume(m), exact, 0.01 * exact);
  for (const auto& p : m.points)
    EXPECT_NEAR(p.norm(), 1.0, 0.01);
}

TEST(MarchingTetrahedra, SlabsMergeToTheSameSurface)
{
  GridGeometry g;
  g.origin = Point3(0, 0, 0);
  g.spacing = Point3(1, 2, 0.5);
  g.nx = 20, g.ny = 15, g.nz = 30;
  const auto v = sample(g, [](const Point3& p) { return std::sin(p.x() / 3) + std::cos(p.y() / 5) + p.z() / 4; });
  const TriangleMesh whole = marchingTetrahedra(g, v.data(), 1.5);
  std::vector<SlabSurface> slabs;
  for (int k = 0; k < g.nz - 1; k += 7)
    slabs.push_back(extractSlab(g, v.data(), 1.5, k, std::min(k + 7, g.nz - 1)));
  const TriangleMesh merged = mergeSlabs(slabs);
  EXPECT_EQ(merged.points.size(), whole.points.size());
  EXPECT_EQ(merged.triangles.size(), whole.triangles.size());
  EXPECT_NEAR(signedVolume(merged), signedVolume(whole), 1e-9);
}

TEST(MarchingTetrahedra, ValuesEqualToTheIsoValueMakeNoDegenerateTriangles)
{
  // A plane through grid points (values exactly 0 on a whole grid layer and
  // on scattered points), and a field that is 0 on many grid points.
  GridGeometry g;
  g.spacing = Point3::Ones();
  g.nx = g.ny = g.nz = 12;
  for (const auto& f : std::vector<std::function<double(const Point3&)>>{
         [](const Point3& p) { return p.z() - 5.0; },
         [](const Point3& p) { return p.x() + p.y() - 11.0; },
         [](const Point3& p) { return std::round(std::sin(p.x()) * 2) * std::round(std::cos(p.y() + p.z())); } })
  {
    const auto v = sample(g, f);
    const TriangleMesh m = marchingTetrahedra(g, v.data(), 0.0);
    ASSERT_FALSE(m.triangles.empty());
    EXPECT_GT(minArea(m), 1e-7);
    // Inside the grid every surface edge is shared by two triangles, each way once.
    std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
    for (const auto& t : m.triangles)
      for (int e = 0; e < 3; ++e)
        ++directed[{ t[e], t[(e + 1) % 3] }];
    for (const auto& [edge, count] : directed)
      EXPECT_EQ(count, 1);
  }
  // The plane z = 5 on its grid layer: the surface sits within Snap of it.
  const auto v = sample(g, [](const Point3& p) { return p.z() - 5.0; });
  const TriangleMesh m = marchingTetrahedra(g, v.data(), 0.0);
  for (const auto& p : m.points)
    EXPECT_NEAR(p.z(), 5.0, MarchingTetrahedraSnap + 1e-12);
}

TEST(MarchingTetrahedra, RejectsFlatGrids)
{
  GridGeometry g;
  g.nx = 1, g.ny = 5, g.nz = 5;
  std::vector<double> v(25, 0.0);
  EXPECT_THROW(marchingTetrahedra(g, v.data(), 0.0), std::invalid_argument);
}
