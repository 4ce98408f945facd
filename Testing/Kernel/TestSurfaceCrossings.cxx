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
