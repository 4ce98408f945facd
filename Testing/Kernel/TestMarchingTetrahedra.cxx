// Marching tetrahedra: closed, 2-manifold, consistently oriented surfaces
// (every directed edge once, its reverse once), the volume of a sphere, and
// no degenerate triangles where grid values equal the iso-value. The fast
// path gives exactly the slab path's points and triangles, on any threads.
#include "MarchingTetrahedra.h"
#include "ThreadedFor.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <string>

using namespace geosketch;
using geosketch::testing::threadedFor;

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

namespace
{
using Triple = std::array<std::array<double, 3>, 3>;

/// The triangles as point-coordinate triples, each rotated to start at its
/// smallest point (orientation kept), sorted.
std::vector<Triple> triangleTriples(const TriangleMesh& m)
{
  std::vector<Triple> out;
  for (const auto& t : m.triangles)
  {
    Triple c;
    for (int v = 0; v < 3; ++v)
    {
      const Point3& p = m.points[static_cast<std::size_t>(t[v])];
      c[v] = { p.x(), p.y(), p.z() };
    }
    const int first = static_cast<int>(std::min_element(c.begin(), c.end()) - c.begin());
    std::rotate(c.begin(), c.begin() + first, c.end());
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::array<double, 3>> sortedPoints(const TriangleMesh& m)
{
  std::vector<std::array<double, 3>> out;
  for (const auto& p : m.points)
    out.push_back({ p.x(), p.y(), p.z() });
  std::sort(out.begin(), out.end());
  return out;
}

/// The slab path as RockSolids runs it (one slab per layer), and in one slab.
void expectFastPathMatchesSlabs(const GridGeometry& g, const std::vector<double>& v, double iso, const std::string& what)
{
  SCOPED_TRACE(what);
  std::vector<SlabSurface> layers;
  for (int k = 0; k + 1 < g.nz; ++k)
    layers.push_back(extractSlab(g, v.data(), iso, k, k + 1));
  const TriangleMesh slabs = mergeSlabs(layers);
  const TriangleMesh one = mergeSlabs({ extractSlab(g, v.data(), iso, 0, g.nz - 1) });
  const TriangleMesh fast = marchingTetrahedra(g, v.data(), iso, sequentialFor);
  const TriangleMesh threaded = marchingTetrahedra(g, v.data(), iso, threadedFor);
  const auto expected = triangleTriples(slabs);
  ASSERT_EQ(triangleTriples(one), expected);
  EXPECT_EQ(triangleTriples(fast), expected);
  EXPECT_EQ(sortedPoints(fast), sortedPoints(slabs));
  // One point per crossed edge: as many points as the slabs, none unused.
  EXPECT_EQ(fast.points.size(), slabs.points.size());
  std::vector<bool> used(fast.points.size(), false);
  for (const auto& t : fast.triangles)
    for (std::int64_t p : t)
    {
      ASSERT_GE(p, 0);
      ASSERT_LT(p, static_cast<std::int64_t>(fast.points.size()));
      used[static_cast<std::size_t>(p)] = true;
    }
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
  // Threads change nothing, not even the order.
  EXPECT_EQ(threaded.triangles, fast.triangles);
  EXPECT_EQ(threaded.points, fast.points);
}
}

TEST(MarchingTetrahedra, FastPathGivesTheSlabPathTriangles)
{
  GridGeometry g;
  g.origin = Point3(-3, 2, -10);
  g.spacing = Point3(0.7, 1.3, 0.45);
  g.nx = 23, g.ny = 17, g.nz = 19;
  const std::vector<std::pair<std::string, std::function<double(const Point3&)>>> fields = {
    { "waves", [](const Point3& p) { return std::sin(p.x()) + std::cos(p.y() / 2) + std::sin(p.z() + p.x() / 3); } },
    { "sphere", [](const Point3& p) { return 4.0 - (p - Point3(4, 12, -6)).norm(); } },
    { "all high", [](const Point3&) { return 1.0; } },
    { "crossing the sides", [](const Point3& p) { return p.y() - 13.5 + 0.3 * p.x(); } },
  };
  for (const auto& [name, f] : fields)
    expectFastPathMatchesSlabs(g, sample(g, f), 0.5, name);

  // Values exactly equal to the iso-value: a plane through grid layers and a
  // field that is 0 on many nodes, on an integer grid.
  GridGeometry h;
  h.spacing = Point3::Ones();
  h.nx = 12, h.ny = 9, h.nz = 11;
  expectFastPathMatchesSlabs(h, sample(h, [](const Point3& p) { return p.z() - 5.0; }), 0.0, "plane on a layer");
  expectFastPathMatchesSlabs(h, sample(h, [](const Point3& p) { return p.x() + p.y() - 11.0; }), 0.0, "diagonal plane");
  expectFastPathMatchesSlabs(h,
    sample(h, [](const Point3& p) { return std::round(std::sin(p.x()) * 2) * std::round(std::cos(p.y() + p.z())); }),
    0.0, "many zeros");

  // Negative spacings turn the triangles; on a flat grid (a zero spacing)
  // the slab path never turns them.
  GridGeometry m = h;
  m.spacing = Point3(1, -2, 0.5);
  expectFastPathMatchesSlabs(m, sample(h, [](const Point3& p) { return std::sin(p.x() + 2 * p.y()) - p.z() / 8; }), 0.1,
    "negative y spacing");
  m.spacing = Point3(-1, -2, -0.5);
  expectFastPathMatchesSlabs(m, sample(h, [](const Point3& p) { return std::sin(p.x() + 2 * p.y()) - p.z() / 8; }), 0.1,
    "all negative");
  m.spacing = Point3(1, 1, 0);
  expectFastPathMatchesSlabs(m, sample(h, [](const Point3& p) { return std::sin(p.x() + 2 * p.y()) - p.z() / 8; }), 0.1,
    "flat");
}

TEST(MarchingTetrahedra, FastPathGivesTheSlabPathOnEveryVoxel)
{
  // A single voxel (a 2 x 2 x 2 grid) with every pattern of corner values in
  // {-1, 0, 1} at iso-value 0 (0 counts as high), and with random values.
  GridGeometry g;
  g.origin = Point3(1, 2, 3);
  g.spacing = Point3(1, 1.5, 0.8);
  g.nx = g.ny = g.nz = 2;
  std::vector<double> v(8);
  int surfaces = 0;
  for (int code = 0; code < 6561; ++code)
  {
    for (int c = 0, rest = code; c < 8; ++c, rest /= 3)
      v[static_cast<std::size_t>(c)] = (rest % 3) - 1.0;
    const TriangleMesh slab = mergeSlabs({ extractSlab(g, v.data(), 0.0, 0, 1) });
    const TriangleMesh fast = marchingTetrahedra(g, v.data(), 0.0, sequentialFor);
    ASSERT_EQ(triangleTriples(fast), triangleTriples(slab)) << "values code " << code;
    ASSERT_EQ(sortedPoints(fast), sortedPoints(slab)) << "values code " << code;
    surfaces += !fast.triangles.empty();
  }
  EXPECT_GT(surfaces, 6000);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int n = 0; n < 300; ++n)
  {
    for (double& x : v)
      x = uniform(random);
    expectFastPathMatchesSlabs(g, v, uniform(random) * 0.5, "random voxel " + std::to_string(n));
  }
}

TEST(MarchingTetrahedra, FastPathIsClosedAndOrientedOnThreads)
{
  GridGeometry g;
  g.origin = Point3(-1.2, -1.3, -1.1);
  g.spacing = Point3(2.4 / 30, 2.6 / 33, 2.2 / 27);
  g.nx = 31, g.ny = 34, g.nz = 28;
  const auto v = sample(g, [](const Point3& p) { return 1.0 - p.norm(); });
  const TriangleMesh m = marchingTetrahedra(g, v.data(), 0.0, threadedFor);
  ASSERT_GT(m.triangles.size(), 1000u);
  expectClosedAndOriented(m);
  const double exact = 4.0 / 3.0 * M_PI;
  EXPECT_NEAR(-signedVolume(m), exact, 0.01 * exact);
}

TEST(MarchingTetrahedra, ExtractionCountsWhatItFills)
{
  GridGeometry g;
  g.spacing = Point3(1, 1, 1);
  g.nx = 9, g.ny = 7, g.nz = 6;
  const auto v = sample(g, [](const Point3& p) { return std::cos(p.x() / 2) * std::sin(p.y() / 2) + p.z() / 6 - 0.4; });
  const MarchingTetrahedraExtraction extraction(g, v.data(), 0.0, sequentialFor);
  const TriangleMesh mesh = marchingTetrahedra(g, v.data(), 0.0);
  ASSERT_EQ(extraction.numberOfPoints(), static_cast<std::int64_t>(mesh.points.size()));
  ASSERT_EQ(extraction.numberOfTriangles(), static_cast<std::int64_t>(mesh.triangles.size()));
  // Float points: the double points rounded, the same triangles here (no near tie).
  std::vector<float> points(static_cast<std::size_t>(3 * extraction.numberOfPoints()));
  std::vector<long long> triangles(static_cast<std::size_t>(3 * extraction.numberOfTriangles()));
  extraction.fill(points.data(), triangles.data());
  for (std::size_t p = 0; p < mesh.points.size(); ++p)
    for (int a = 0; a < 3; ++a)
      EXPECT_EQ(points[3 * p + a], static_cast<float>(mesh.points[p](a)));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int a = 0; a < 3; ++a)
      EXPECT_EQ(triangles[3 * t + a], mesh.triangles[t][a]);
  GridGeometry flat = g;
  flat.nz = 1;
  EXPECT_THROW(MarchingTetrahedraExtraction(flat, v.data(), 0.0, sequentialFor), std::invalid_argument);
}

TEST(MarchingTetrahedra, ExtractionRunsAgainOnOtherGrids)
{
  // One object, grids that grow and shrink: each run as a fresh one.
  MarchingTetrahedraExtraction reused(threadedFor);
  for (const int n : { 14, 6, 23, 2, 9 })
  {
    GridGeometry g;
    g.origin = Point3(-1, -1, -1);
    g.spacing = Point3::Constant(2.0 / (n - 1));
    g.nx = n, g.ny = n + 1, g.nz = n + 2;
    const auto v = sample(g, [](const Point3& p) { return 0.8 - p.norm() + 0.1 * std::sin(5 * p.x()); });
    reused.extract(g, v.data(), 0.0);
    const TriangleMesh fresh = marchingTetrahedra(g, v.data(), 0.0);
    ASSERT_EQ(reused.numberOfPoints(), static_cast<std::int64_t>(fresh.points.size())) << n;
    ASSERT_EQ(reused.numberOfTriangles(), static_cast<std::int64_t>(fresh.triangles.size())) << n;
    TriangleMesh again;
    again.points.resize(fresh.points.size());
    again.triangles.resize(fresh.triangles.size());
    reused.fill(again.points.empty() ? nullptr : again.points.front().data(),
      again.triangles.empty() ? nullptr : again.triangles.front().data());
    EXPECT_EQ(again.points, fresh.points) << n;
    EXPECT_EQ(again.triangles, fresh.triangles) << n;
  }
  GridGeometry flat;
  flat.nx = 3, flat.ny = 1, flat.nz = 3;
  std::vector<double> v(9, 0.0);
  EXPECT_THROW(reused.extract(flat, v.data(), 0.0), std::invalid_argument);
}

TEST(MarchingTetrahedra, RejectsFlatGrids)
{
  GridGeometry g;
  g.nx = 1, g.ny = 5, g.nz = 5;
  std::vector<double> v(25, 0.0);
  EXPECT_THROW(marchingTetrahedra(g, v.data(), 0.0), std::invalid_argument);
}
