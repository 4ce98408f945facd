// The touching-sheet repair of csgTetrahedra (CsgTouchingSheets.h), on
// surfaces made by hand: two tetrahedra touching along an edge (the four
// triangles around it paired each with its own solid's, however the pair
// is turned about the edge) or at a corner come apart into two closed
// solids, each with its own copies of the points they shared; a point
// whose triangles make one fan is left alone.
#include "CsgTouchingSheets.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace geosketch;

namespace
{
/// Appends a closed tetrahedron on points a, b, c, d (indices into the
/// surface's points), its triangles facing out; per point, its functions.
void addTetrahedron(CsgSurface& s, std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d)
{
  const std::int64_t v[4] = { a, b, c, d };
  Point3 centre = Point3::Zero();
  for (std::int64_t i : v)
    centre += s.mesh.points[static_cast<std::size_t>(i)] / 4;
  for (int k = 0; k < 4; ++k)
  {
    std::array<std::int64_t, 3> t{};
    for (int i = 0, j = 0; i < 4; ++i)
      if (i != k)
        t[static_cast<std::size_t>(j++)] = v[i];
    const Point3& p = s.mesh.points[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (s.mesh.points[static_cast<std::size_t>(t[1])] - p).cross(s.mesh.points[static_cast<std::size_t>(t[2])] - p);
    if (n.dot(p - centre) < 0)
      std::swap(t[1], t[2]);
    s.mesh.triangles.push_back(t);
    s.function.push_back(static_cast<std::uint32_t>(k));
  }
}

CsgSurface withPoints(const std::vector<Point3>& points)
{
  CsgSurface s;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    s.mesh.points.push_back(points[i]);
    s.pointFunctions.push_back({ static_cast<std::uint32_t>(i), CsgSurface::NoFunction, CsgSurface::NoFunction });
  }
  return s;
}

/// Every undirected edge borders two triangles, once each way, and the
/// triangles around every point make one fan.
void expectManifold(const TriangleMesh& m)
{
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  std::map<std::int64_t, std::map<std::int64_t, std::int64_t>> around;
  for (const auto& t : m.triangles)
    for (std::size_t c = 0; c < 3; ++c)
    {
      ++directed[{ t[c], t[(c + 1) % 3] }];
      around[t[c]][t[(c + 1) % 3]] = t[(c + 2) % 3];
    }
  for (const auto& [edge, count] : directed)
  {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({ edge.second, edge.first }), 1u);
  }
  for (const auto& [point, fan] : around)
  {
    std::size_t steps = 0;
    std::int64_t at = fan.begin()->first;
    do
    {
      at = fan.at(at);
      ++steps;
    } while (at != fan.begin()->first && steps <= fan.size());
    EXPECT_EQ(steps, fan.size()) << "point " << point << " has more than one fan";
  }
}

/// The points of triangles [first, first + count).
std::set<std::int64_t> pointsOf(const TriangleMesh& m, std::size_t first, std::size_t count)
{
  std::set<std::int64_t> points;
  for (std::size_t t = first; t < first + count; ++t)
    points.insert(m.triangles[t].begin(), m.triangles[t].end());
  return points;
}

Point3 turned(const Point3& p, double angle)
{
  return Point3(std::cos(angle) * p.x() - std::sin(angle) * p.y(), std::sin(angle) * p.x() + std::cos(angle) * p.y(), p.z());
}

/// Two tetrahedra sharing the edge from point 0 to point 1 (and nothing
/// else): one between 0 and 90 degrees about it, the other between 180
/// and 270, the whole turned about the edge by `angle`.
CsgSurface wedgesTouchingAlongAnEdge(double angle)
{
  CsgSurface s = withPoints({ Point3(0, 0, 0), Point3(0, 0, 1), turned(Point3(1, 0, 0.5), angle), turned(Point3(0, 1, 0.4), angle),
    turned(Point3(-1, 0, 0.6), angle), turned(Point3(0, -1, 0.5), angle) });
  addTetrahedron(s, 0, 1, 2, 3);
  addTetrahedron(s, 0, 1, 4, 5);
  return s;
}
}

TEST(CsgTouchingSheets, WedgesTouchingAlongAnEdgeComeApart)
{
  // Around the edge from p to q: one wedge between 0 and 90 degrees, the
  // other between 180 and 270, the whole turned about the edge.
  for (int turn = 0; turn < 12; ++turn)
  {
    SCOPED_TRACE("turn " + std::to_string(turn));
    const double angle = 0.53 * turn;
    CsgSurface s = wedgesTouchingAlongAnEdge(angle);
    const CsgSurface before = s;
    csg::separateTouchingSheets(s, { 1, 0, 1 }); // (in any order, repeated)
    ASSERT_EQ(s.mesh.points.size(), 8u);
    ASSERT_EQ(s.pointFunctions.size(), 8u);
    ASSERT_EQ(s.mesh.triangles.size(), 8u);
    expectManifold(s.mesh);
    // Each solid has its own points; the copies are where the points were,
    // with their functions.
    const std::set<std::int64_t> first = pointsOf(s.mesh, 0, 4), second = pointsOf(s.mesh, 4, 4);
    EXPECT_EQ(first.size(), 4u);
    EXPECT_EQ(second.size(), 4u);
    for (std::int64_t v : first)
      EXPECT_EQ(second.count(v), 0u) << v;
    for (std::size_t t = 0; t < 8; ++t)
      for (std::size_t c = 0; c < 3; ++c)
      {
        const auto was = static_cast<std::size_t>(before.mesh.triangles[t][c]), is = static_cast<std::size_t>(s.mesh.triangles[t][c]);
        EXPECT_EQ(s.mesh.points[is], before.mesh.points[was]);
        EXPECT_EQ(s.pointFunctions[is], before.pointFunctions[was]);
      }
    EXPECT_EQ(s.function, before.function);
  }
}

TEST(CsgTouchingSheets, ACreaseTheAnglesCannotPartComesApartTheOtherWay)
{
  // Two tetrahedral holes touching along an edge (the wedges' triangles
  // turned inward): around the edge the angles pair each hole's triangle
  // with the other hole's, which leaves each end one fan and the edge
  // shared by four triangles. Where the extractor meets this (slivers of
  // nearly equal functions turn the angles' pairing), the other pairing
  // is the one that gives a closed surface: each hole its own points.
  for (int turn = 0; turn < 12; ++turn)
  {
    SCOPED_TRACE("turn " + std::to_string(turn));
    const double angle = 0.53 * turn;
    CsgSurface s = wedgesTouchingAlongAnEdge(angle);
    for (auto& t : s.mesh.triangles)
      std::swap(t[1], t[2]);
    csg::separateTouchingSheets(s, { 0, 1 });
    ASSERT_EQ(s.mesh.points.size(), 8u);
    expectManifold(s.mesh);
    const std::set<std::int64_t> first = pointsOf(s.mesh, 0, 4), second = pointsOf(s.mesh, 4, 4);
    for (std::int64_t v : first)
      EXPECT_EQ(second.count(v), 0u) << v;
  }
}

TEST(CsgTouchingSheets, ALineOfCreasesTheAnglesCannotPartComesApart)
{
  // The same two holes touching along an edge through a third point (two
  // creases in a line, p0-p1 and p1-p2): both creases take the other
  // pairing, and each hole has its own copies of the three points.
  for (int turn = 0; turn < 12; ++turn)
  {
    SCOPED_TRACE("turn " + std::to_string(turn));
    const double angle = 0.53 * turn;
    CsgSurface s = wedgesTouchingAlongAnEdge(angle);
    s.mesh.points.push_back(Point3(0, 0, 0.45));
    s.pointFunctions.push_back({ 6, CsgSurface::NoFunction, CsgSurface::NoFunction });
    // Each triangle on the edge 0-1 split at point 6.
    decltype(s.mesh.triangles) split;
    for (const auto& t : s.mesh.triangles)
    {
      const auto has = [&](std::int64_t v) { return std::find(t.begin(), t.end(), v) != t.end(); };
      if (!(has(0) && has(1)))
      {
        split.push_back(t);
        continue;
      }
      for (std::int64_t end : { 0, 1 })
      {
        auto half = t;
        std::replace(half.begin(), half.end(), static_cast<std::int64_t>(1 - end), static_cast<std::int64_t>(6));
        split.push_back(half);
      }
    }
    s.mesh.triangles = split;
    s.function.assign(split.size(), 0);
    for (auto& t : s.mesh.triangles)
      std::swap(t[1], t[2]);
    csg::separateTouchingSheets(s, { 0, 6, 1 });
    ASSERT_EQ(s.mesh.points.size(), 10u);
    expectManifold(s.mesh);
  }
}

TEST(CsgTouchingSheets, CornersTouchingAtAPointComeApart)
{
  CsgSurface s = withPoints({ Point3(0, 0, 0), Point3(1, 0, 0), Point3(0, 1, 0), Point3(0, 0, 1), Point3(-1, 0, 0), Point3(0, -1, 0),
    Point3(0, 0, -1) });
  addTetrahedron(s, 0, 1, 2, 3);
  addTetrahedron(s, 0, 4, 5, 6);
  csg::separateTouchingSheets(s, { 0 });
  ASSERT_EQ(s.mesh.points.size(), 8u);
  EXPECT_EQ(s.mesh.points[7], Point3(0, 0, 0));
  expectManifold(s.mesh);
  const std::set<std::int64_t> first = pointsOf(s.mesh, 0, 4), second = pointsOf(s.mesh, 4, 4);
  EXPECT_EQ(first.count(0) + second.count(0), 1u);
  EXPECT_EQ(first.count(7) + second.count(7), 1u);
}

TEST(CsgTouchingSheets, OneFanIsLeftAlone)
{
  CsgSurface s = withPoints({ Point3(0, 0, 0), Point3(1, 0, 0), Point3(0, 1, 0), Point3(0, 0, 1) });
  addTetrahedron(s, 0, 1, 2, 3);
  const CsgSurface before = s;
  csg::separateTouchingSheets(s, { 0, 1, 2, 3 });
  EXPECT_EQ(s.mesh.points, before.mesh.points);
  EXPECT_EQ(s.mesh.triangles, before.mesh.triangles);
  EXPECT_EQ(s.pointFunctions, before.pointFunctions);
}

TEST(CsgTouchingSheets, OnlySuspectsArePartedAlongACrease)
{
  // The same two wedges with only one end of their edge looked at: that end
  // parts, the other stays shared (csgTetrahedra marks both ends).
  CsgSurface s = withPoints({ Point3(0, 0, 0), Point3(0, 0, 1), Point3(1, 0, 0.5), Point3(0, 1, 0.4), Point3(-1, 0, 0.6),
    Point3(0, -1, 0.5) });
  addTetrahedron(s, 0, 1, 2, 3);
  addTetrahedron(s, 0, 1, 4, 5);
  csg::separateTouchingSheets(s, { 0 });
  ASSERT_EQ(s.mesh.points.size(), 7u);
  const std::set<std::int64_t> first = pointsOf(s.mesh, 0, 4), second = pointsOf(s.mesh, 4, 4);
  EXPECT_EQ(first.count(1) + second.count(1), 2u); // q in both
  EXPECT_EQ(first.count(0) + second.count(0), 1u); // p in one, its copy in the other
  EXPECT_EQ(first.count(6) + second.count(6), 1u);
}
