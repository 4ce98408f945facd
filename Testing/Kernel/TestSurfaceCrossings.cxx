// Surfaces that cross themselves: the detector on hand-made triangles, and
// the rock solids of every bundled map, checked with CGAL's own
// self-intersection test (Polygon_mesh_processing) as an independent judge.
#include "MapDocumentIO.h"
#include "ModelProbes.h"
#include "RockSolids.h"
#include "SurfaceCrossings.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
TriangleMesh mesh(std::vector<Point3> points, std::vector<std::array<std::int64_t, 3>> triangles)
{
  TriangleMesh m;
  m.points.assign(points.begin(), points.end());
  m.triangles.assign(triangles.begin(), triangles.end());
  return m;
}

bool crossesCgal(const TriangleMesh& m)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_3> points;
  for (const auto& p : m.points)
    points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : m.triangles)
    polygons.push_back({ static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]) });
  CGAL::Surface_mesh<Kernel::Point_3> surface;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, surface);
  return CGAL::Polygon_mesh_processing::does_self_intersect(surface);
}
}

TEST(SurfaceCrossings, CrossingDisjointTrianglesAreFound)
{
  const auto m = mesh({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { 0.5, 0.5, -1 }, { 0.5, 0.5, 1 }, { 3, 3, 0 } },
    { { 0, 1, 2 }, { 3, 4, 5 } });
  EXPECT_EQ(crossingTriangles(m, { 0, 1 }, 0.5, sequentialFor), (std::vector<char>{ 1, 1 }));
}

TEST(SurfaceCrossings, TrianglesSharingACornerCrossOnlyThroughTheOppositeEdge)
{
  // Both fans from the origin: the second one's far edge passes through the
  // first (crossing), or stays beside it (not).
  const auto crossing = mesh({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { 0.5, 0.5, -1 }, { 0.5, 0.5, 1 } }, { { 0, 1, 2 }, { 0, 3, 4 } });
  EXPECT_EQ(crossingTriangles(crossing, { 0, 1 }, 0.5, sequentialFor), (std::vector<char>{ 1, 1 }));
  const auto beside = mesh({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { -1, -1, -1 }, { -1, -1, 1 } }, { { 0, 1, 2 }, { 0, 3, 4 } });
  EXPECT_EQ(crossingTriangles(beside, { 0, 1 }, 0.5, sequentialFor), (std::vector<char>{ 0, 0 }));
}

TEST(SurfaceCrossings, NeighboursAlongAnEdgeAndDistantTrianglesDoNotCross)
{
  const auto m = mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0.3 }, { 5, 5, 5 }, { 6, 5, 5 }, { 5, 6, 5 } },
    { { 0, 1, 2 }, { 1, 3, 2 }, { 4, 5, 6 } });
  EXPECT_EQ(crossingTriangles(m, { 0, 1, 2 }, 0.25, sequentialFor), (std::vector<char>{ 0, 0, 0 }));
  EXPECT_TRUE(crossingTriangles(m, {}, 0.25, sequentialFor).empty());
}

namespace
{
/// Which triangles of m cross another, pair by pair with CGAL's exact
/// predicates only, as crossingTriangles defines it: a reference that
/// shares none of its filters.
std::vector<char> crossingByCgal(const TriangleMesh& m)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto p = [&](std::int64_t v)
  {
    const Point3& x = m.points[static_cast<std::size_t>(v)];
    return Kernel::Point_3(x.x(), x.y(), x.z());
  };
  auto crosses = [&](const std::array<std::int64_t, 3>& s, const std::array<std::int64_t, 3>& t)
  {
    int shared = 0, si = -1, ti = -1;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (s[static_cast<std::size_t>(i)] == t[static_cast<std::size_t>(j)])
          ++shared, si = i, ti = j;
    if (shared == 3)
      return false;
    if (shared == 2)
    {
      int so = 0, to = 0;
      for (int i = 0; i < 3; ++i)
      {
        if (std::find(t.begin(), t.end(), s[static_cast<std::size_t>(i)]) == t.end())
          so = i;
        if (std::find(s.begin(), s.end(), t[static_cast<std::size_t>(i)]) == s.end())
          to = i;
      }
      const auto a = p(s[static_cast<std::size_t>((so + 1) % 3)]), b = p(s[static_cast<std::size_t>((so + 2) % 3)]);
      const auto c = p(s[static_cast<std::size_t>(so)]), d = p(t[static_cast<std::size_t>(to)]);
      return !CGAL::collinear(a, b, c) && CGAL::coplanar(a, b, c, d) && CGAL::coplanar_orientation(a, b, c, d) == CGAL::POSITIVE;
    }
    const Kernel::Triangle_3 a(p(s[0]), p(s[1]), p(s[2])), b(p(t[0]), p(t[1]), p(t[2]));
    if (a.is_degenerate() || b.is_degenerate())
      return false;
    if (shared == 0)
      return CGAL::do_intersect(a, b);
    const Kernel::Segment_3 sa(p(s[static_cast<std::size_t>((si + 1) % 3)]), p(s[static_cast<std::size_t>((si + 2) % 3)]));
    const Kernel::Segment_3 tb(p(t[static_cast<std::size_t>((ti + 1) % 3)]), p(t[static_cast<std::size_t>((ti + 2) % 3)]));
    return CGAL::do_intersect(sa, b) || CGAL::do_intersect(tb, a);
  };
  std::vector<char> out(m.triangles.size(), 0);
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (std::size_t j = i + 1; j < m.triangles.size(); ++j)
      if (crosses(m.triangles[i], m.triangles[j]))
        out[i] = out[j] = 1;
  return out;
}
}

TEST(SurfaceCrossings, RandomTrianglesAgreeWithCgalPairByPair)
{
  // Triangles on a few shared points (so that many share a corner or an
  // edge), the points on a coarse lattice (so that many are exactly
  // coplanar, as on the box's faces, or collinear), or anywhere: every
  // double-precision shortcut must give CGAL's answer.
  std::mt19937 random(7);
  for (const bool lattice : { true, false })
    for (int trial = 0; trial < 40; ++trial)
    {
      std::uniform_real_distribution<double> anywhere(0.0, 1.0);
      std::uniform_int_distribution<int> step(0, 4);
      TriangleMesh m;
      for (int k = 0; k < 14; ++k)
        m.points.push_back(lattice ? Point3(0.25 * step(random), 0.25 * step(random), 0.25 * step(random))
                                   : Point3(anywhere(random), anywhere(random), anywhere(random)));
      std::uniform_int_distribution<std::int64_t> corner(0, 13);
      std::vector<std::size_t> all;
      for (int k = 0; k < 12; ++k)
      {
        std::array<std::int64_t, 3> t{ corner(random), corner(random), corner(random) };
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
          continue;
        all.push_back(m.triangles.size());
        m.triangles.push_back(t);
      }
      EXPECT_EQ(crossingTriangles(m, all, 0.3, sequentialFor), crossingByCgal(m)) << "lattice " << lattice << ", trial " << trial;
    }
}

TEST(SurfaceCrossings, NoRockSolidOfABundledMapCrossesItself)
{
  // Crease splitting moves points off their edges; it keeps every surface
  // embedded (each rock closed, 2-manifold and not crossing itself), at the
  // pen's resolution and at an odd one.
  for (const auto& entry : std::filesystem::directory_iterator(std::string(GEOSKETCH_DATA_DIR) + "/maps"))
  {
    if (entry.path().extension() != ".json")
      continue;
    const auto m = buildModel(readMapDocument(entry.path().string()));
    for (const std::array<int, 3> resolution : { std::array<int, 3>{ 50, 50, 18 }, std::array<int, 3>{ 37, 41, 13 } })
    {
      RockSolidsOptions options;
      options.nx = resolution[0], options.ny = resolution[1], options.nz = resolution[2];
      for (const auto& s : rockSolids(m.model, options))
        EXPECT_FALSE(crossesCgal(s.mesh)) << entry.path().filename() << " at " << resolution[0] << "x" << resolution[1]
                                          << "x" << resolution[2] << ": " << m.model.rockNames()[static_cast<std::size_t>(s.rock)];
    }
  }
}
