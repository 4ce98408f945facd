// A closed surface clipped by a plane and closed by its section
// (clipWithPlane, SectionCaps.h), where the plane passes through the
// surface's points, along its edges and along its faces: the result is
// closed and 2-manifold with no two points in one place, the caps lie in
// the plane and face its normal, nothing is left on the removed side, and
// the volume is the kept part's (computed here on its own: the surface's
// triangles clipped one by one, their cones from a point of the plane).
#include "SectionCaps.h"
#include "SolidProbes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

using namespace geosketch;

namespace
{
using Triangles = std::vector<std::array<std::int64_t, 3>>;

struct Surface
{
  std::vector<Point3> points;
  Triangles triangles;
};

/// The box [0, nx] x [0, ny] x [0, nz] (times `size`), each face a grid of
/// unit squares cut along their low-to-high diagonal (as csgTetrahedra's
/// caps are), facing out.
Surface gridBox(int nx, int ny, int nz, const Point3& size = Point3::Ones(), const Point3& corner = Point3::Zero())
{
  Surface s;
  std::map<std::array<int, 3>, std::int64_t> id;
  auto point = [&](int i, int j, int k)
  {
    const auto it = id.emplace(std::array<int, 3>{ i, j, k }, static_cast<std::int64_t>(s.points.size()));
    if (it.second)
      s.points.push_back(corner + Point3(i * size.x(), j * size.y(), k * size.z()));
    return it.first->second;
  };
  const int n[3] = { nx, ny, nz };
  for (int axis = 0; axis < 3; ++axis)
    for (int high = 0; high < 2; ++high)
    {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3; // (a, b, axis) right-handed
      for (int u = 0; u < n[a]; ++u)
        for (int v = 0; v < n[b]; ++v)
        {
          auto at = [&](int du, int dv)
          {
            int c[3];
            c[axis] = high ? n[axis] : 0;
            c[a] = u + du, c[b] = v + dv;
            return point(c[0], c[1], c[2]);
          };
          const std::int64_t p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          if (high)
          {
            s.triangles.push_back({ p00, p10, p11 });
            s.triangles.push_back({ p00, p11, p01 });
          }
          else
          {
            s.triangles.push_back({ p00, p11, p10 });
            s.triangles.push_back({ p00, p01, p11 });
          }
        }
    }
  return s;
}

/// An icosahedron's faces subdivided `levels` times, on a sphere.
Surface sphere(int levels, const Point3& centre, double radius)
{
  const double t = (1 + std::sqrt(5.0)) / 2;
  Surface s;
  s.points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t },
    { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  s.triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 },
    { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 },
    { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (Point3& p : s.points)
    p.normalize();
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> middle;
    auto mid = [&](std::int64_t a, std::int64_t b)
    {
      const auto it = middle.emplace(std::make_pair(std::min(a, b), std::max(a, b)), static_cast<std::int64_t>(s.points.size()));
      if (it.second)
        s.points.push_back((s.points[static_cast<std::size_t>(a)] + s.points[static_cast<std::size_t>(b)]).normalized());
      return it.first->second;
    };
    Triangles next;
    for (const auto& f : s.triangles)
    {
      const std::int64_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({ f[0], ab, ca });
      next.push_back({ f[1], bc, ab });
      next.push_back({ f[2], ca, bc });
      next.push_back({ ab, bc, ca });
    }
    s.triangles = next;
  }
  for (Point3& p : s.points)
    p = centre + radius * p;
  return s;
}

double enclosed(const std::vector<Point3>& p, const Triangles& triangles)
{
  double v = 0;
  for (const auto& t : triangles)
    v += p[static_cast<std::size_t>(t[0])].dot(p[static_cast<std::size_t>(t[1])].cross(p[static_cast<std::size_t>(t[2])])) / 6;
  return v;
}

/// The volume of the closed surface's part where n . (x - origin) <= 0,
/// found without caps: each triangle clipped to that side, its cone from
/// the origin (on the plane, where the caps' cones have no volume).
double keptVolume(const Surface& s, const Point3& origin, const Point3& normal)
{
  double v = 0;
  for (const auto& t : s.triangles)
  {
    std::vector<Point3> polygon;
    for (int i = 0; i < 3; ++i)
    {
      const Point3 a = s.points[static_cast<std::size_t>(t[static_cast<std::size_t>(i)])] - origin,
                   b = s.points[static_cast<std::size_t>(t[static_cast<std::size_t>((i + 1) % 3)])] - origin;
      const double da = normal.dot(a), db = normal.dot(b);
      if (da <= 0)
        polygon.push_back(a);
      if ((da < 0 && db > 0) || (da > 0 && db < 0))
        polygon.push_back(a + da / (da - db) * (b - a));
    }
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
      v += polygon[0].dot(polygon[i].cross(polygon[i + 1])) / 6;
  }
  return v;
}

/// Closed, oriented and 2-manifold (every directed edge once and its
/// reverse once, one fan of triangles around every point), with no two
/// points in one place (but the copies of a point where the part kept
/// touches itself) and no triangle repeating a point.
void expectClosed(const ClippedSurface& c)
{
  TriangleMesh mesh;
  mesh.points.assign(c.points.begin(), c.points.end());
  mesh.triangles.assign(c.triangles.begin(), c.triangles.end());
  const std::string problem = geosketch::testing::closedSurfaceProblem(mesh);
  ASSERT_TRUE(problem.empty()) << problem;
  EXPECT_EQ(c.points.size(), c.source.size());
  std::map<std::array<double, 3>, std::int64_t> places; // -> the surface's point there
  for (std::size_t p = 0; p < c.points.size(); ++p)
  {
    const auto it = places.emplace(std::array<double, 3>{ c.points[p].x(), c.points[p].y(), c.points[p].z() }, c.source[p]);
    ASSERT_TRUE(it.second || (c.source[p] >= 0 && it.first->second == c.source[p])) << "two points at " << c.points[p].transpose();
  }
}

/// clipWithPlane's result checked: closed, on the kept side, caps in the
/// plane facing the normal, the kept volume; returns it.
ClippedSurface expectClip(const Surface& s, const Point3& origin, const Point3& normal, double scale)
{
  const Point3 n = normal.normalized();
  const ClippedSurface c = clipWithPlane(s.points, s.triangles, origin, normal);
  expectClosed(c);
  for (const Point3& p : c.points)
    EXPECT_LE(n.dot(p - origin), OnPlane * scale) << "a point on the removed side";
  for (std::size_t t = c.capsFrom; t < c.triangles.size(); ++t)
  {
    const Point3 a = c.points[static_cast<std::size_t>(c.triangles[t][0])], b = c.points[static_cast<std::size_t>(c.triangles[t][1])],
                 d = c.points[static_cast<std::size_t>(c.triangles[t][2])];
    for (const Point3& p : { a, b, d })
      EXPECT_LE(std::abs(n.dot(p - origin)), OnPlane * scale) << "a cap's point off the plane";
    EXPECT_GT((b - a).cross(d - a).dot(n), 0) << "a cap facing away from the normal";
  }
  // Points kept from the surface are the surface's own.
  for (std::size_t p = 0; p < c.points.size(); ++p)
    if (c.source[p] >= 0)
      EXPECT_EQ(c.points[p], s.points[static_cast<std::size_t>(c.source[p])]);
  EXPECT_NEAR(enclosed(c.points, c.triangles), keptVolume(s, origin, n), 1e-12 * scale * scale * scale);
  return c;
}

double capArea(const ClippedSurface& c)
{
  double a = 0;
  for (std::size_t t = c.capsFrom; t < c.triangles.size(); ++t)
    a += 0.5 * (c.points[static_cast<std::size_t>(c.triangles[t][1])] - c.points[static_cast<std::size_t>(c.triangles[t][0])])
                 .cross(c.points[static_cast<std::size_t>(c.triangles[t][2])] - c.points[static_cast<std::size_t>(c.triangles[t][0])])
                 .norm();
  return a;
}
}

TEST(ClipWithPlane, APlaneThroughTheNodesOfABoxsFaces)
{
  // The box 0..1000 x 0..600 x 0..400 in squares of 100, cut as Fig. 14's
  // block at 60 x 60 x 24 was (a vertical plane through (500, 500) with
  // normal (-1, -0.6, 0)): it passes through the nodes where
  // x + 0.6 y = 800, (800, 0) and (500, 500) at every height, along the
  // vertical edges there.
  const Surface box = gridBox(10, 6, 4, Point3(100, 100, 100));
  const Point3 origin(500, 500, -200), normal(-1, -0.6, 0);
  const ClippedSurface c = expectClip(box, origin, normal, 1000);
  // The part where x + 0.6 y >= 800: (2 + 0.6 y / 100) * 100 over y = 0..600, 400 high.
  EXPECT_NEAR(enclosed(c.points, c.triangles), 22.8e4 * 400, 1e-6);
  // The section: 400 high, from (800, 0) to (440, 600).
  EXPECT_NEAR(capArea(c), 400 * std::hypot(360.0, 600.0), 1e-6);
  std::size_t onPlane = 0;
  for (std::size_t p = 0; p < c.points.size(); ++p)
    onPlane += c.source[p] >= 0 && std::abs(c.points[p].x() + 0.6 * c.points[p].y() - 800) < 1e-9;
  EXPECT_EQ(onPlane, 5u + 2u); // (800, 0) at the 5 heights of the face y = 0; (500, 500) on the top and the bottom
}

TEST(ClipWithPlane, PlanesAlongTheEdgesAndFacesOfABox)
{
  const Surface box = gridBox(4, 3, 2);
  const double volume = 24;
  struct Cut
  {
    Point3 origin, normal;
    double kept;
  };
  const Cut cuts[] = {
    { { 2, 0, 0 }, { 1, 0, 0 }, 12 }, // along the grid's lines on four faces
    { { 2, 0, 0 }, { -1, 0, 0 }, 12 },
    { { 1, 0, 0 }, { 1, -1, 0 }, 2 * (12 - 4.5) }, // along the diagonals of the top and bottom squares (x - y <= 1 kept)
    { { 0, 0, 1 }, { 0, 0, 1 }, 12 }, // half way up
    { { 0, 0, 0 }, { -1, 0, 0 }, volume }, // along the face x = 0: all kept, that face the cap
    { { 0, 0, 2 }, { 0, 0, 1 }, volume }, // along the top
    { { 4, 3, 2 }, { 1, 1, 0 }, volume }, // touching the corner edge (x = 4, y = 3) only
  };
  for (const Cut& cut : cuts)
  {
    SCOPED_TRACE("plane through " + std::to_string(cut.origin.x()) + " " + std::to_string(cut.origin.y()) + " " +
      std::to_string(cut.origin.z()) + " normal " + std::to_string(cut.normal.x()) + " " + std::to_string(cut.normal.y()) + " " +
      std::to_string(cut.normal.z()));
    const ClippedSurface c = expectClip(box, cut.origin, cut.normal, 5);
    EXPECT_NEAR(enclosed(c.points, c.triangles), cut.kept, 1e-12);
  }
  // A face in the plane on the removed side's edge: nothing is kept.
  for (const Cut& gone : { Cut{ { 0, 0, 0 }, { 1, 0, 0 }, 0 }, Cut{ { 0, 0, 0 }, { 0, 0, 1 }, 0 } })
  {
    const ClippedSurface c = clipWithPlane(box.points, box.triangles, gone.origin, gone.normal);
    EXPECT_TRUE(c.triangles.empty());
    EXPECT_TRUE(c.points.empty());
  }
  // Along the face x = 0, keeping all: the face itself is the cap.
  const ClippedSurface all = clipWithPlane(box.points, box.triangles, Point3::Zero(), Point3(-1, 0, 0));
  EXPECT_NEAR(capArea(all), 3 * 2, 1e-12);
  EXPECT_EQ(all.capsFrom, box.triangles.size() - 2 * 3 * 2);
}

TEST(ClipWithPlane, SurfacesTouchingThePlaneAtAPointOrAlongAnEdge)
{
  // An octahedron with a vertex on the plane: kept whole without a cap
  // (from the kept side) or gone (from the other side); with an edge on
  // the plane the same.
  Surface octahedron;
  octahedron.points = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  octahedron.triangles = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  const double volume = 4.0 / 3;
  for (const double sign : { 1.0, -1.0 })
  {
    const ClippedSurface c = expectClip(octahedron, Point3(0, 0, -1), Point3(0, 0, -sign), 2);
    if (sign > 0)
    {
      EXPECT_EQ(c.capsFrom, c.triangles.size());
      EXPECT_EQ(c.triangles.size(), octahedron.triangles.size());
      EXPECT_NEAR(enclosed(c.points, c.triangles), volume, 1e-15);
    }
    else
      EXPECT_TRUE(c.triangles.empty());
  }
  // Turned so that the edge from (1, 0, 0) to (0, 1, 0) is on x + y = 1.
  for (const double sign : { 1.0, -1.0 })
  {
    const ClippedSurface c = expectClip(octahedron, Point3(1, 0, 0), Point3(sign, sign, 0), 2);
    EXPECT_EQ(c.capsFrom, c.triangles.size());
    EXPECT_NEAR(enclosed(c.points, c.triangles), sign > 0 ? volume : 0.0, 1e-15);
  }
}

TEST(ClipWithPlane, ASaddleOnThePlaneIsCappedAroundIt)
{
  // The box [-1, 1]^2 x [-1, top] whose top is four triangles from its
  // centre (0, 0, 1) to corners at 1.5 and 0.5, alternately: cut at z = 1,
  // the top is kept around the low corners and capped toward the high
  // ones, the surface and the caps taking turns around the centre (one
  // fan: the part kept is one piece there).
  Surface s;
  s.points = { { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 }, // the bottom
    { -1, -1, 1.5 }, { 1, -1, 0.5 }, { 1, 1, 1.5 }, { -1, 1, 0.5 }, { 0, 0, 1 } };
  s.triangles = { { 0, 2, 1 }, { 0, 3, 2 }, { 8, 4, 5 }, { 8, 5, 6 }, { 8, 6, 7 }, { 8, 7, 4 } };
  for (std::int64_t side = 0; side < 4; ++side)
  {
    const std::int64_t a = side, b = (side + 1) % 4;
    s.triangles.push_back({ a, b, b + 4 });
    s.triangles.push_back({ a, b + 4, a + 4 });
  }
  ASSERT_NEAR(enclosed(s.points, s.triangles), 8, 1e-12); // (4 below z = 0; above, 4 quarters at a mean height of 1)
  const ClippedSurface c = expectClip(s, Point3(0, 0, 1), Point3(0, 0, 1), 3);
  std::size_t centres = 0;
  for (std::size_t p = 0; p < c.points.size(); ++p)
    centres += c.source[p] == 8;
  EXPECT_EQ(centres, 1u);
  EXPECT_NEAR(capArea(c), 2.0, 1e-12); // (half of each top triangle, around the high corners)
}

TEST(ClipWithPlane, PartsTouchingAtAPointOfThePlaneHaveACopyEach)
{
  // A slab [-1, 1]^2 x [0, 1] on two tetrahedral legs below the plane
  // z = 0, under the first and the third quarter, touching at the origin:
  // cut at z = 0 (the slab removed), the legs are kept, each closed by its
  // own cap, each with its own copy of the origin.
  Surface s;
  s.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0, -1, 0 }, // 0..4: the origin, the legs' tops
    { 1, 1, 0 }, { -1, 1, 0 }, { -1, -1, 0 }, { 1, -1, 0 },                      // 5..8: the slab's bottom corners
    { 1, 1, 1 }, { -1, 1, 1 }, { -1, -1, 1 }, { 1, -1, 1 },                      // 9..12: its top
    { 0.5, 0.5, -1 }, { -0.5, -0.5, -1 } };                                      // 13, 14: the legs' feet
  s.triangles = { // (facing out)
    // The slab's bottom but the legs' tops (facing down).
    { 1, 2, 5 }, { 3, 4, 7 }, { 0, 3, 6 }, { 0, 6, 2 }, { 0, 8, 4 }, { 0, 1, 8 },
    // Its top and sides (the sides through the bottom's midpoints).
    { 9, 10, 11 }, { 9, 11, 12 },
    { 8, 1, 12 }, { 1, 5, 9 }, { 1, 9, 12 }, // x = 1
    { 5, 2, 9 }, { 2, 6, 10 }, { 2, 10, 9 }, // y = 1
    { 6, 3, 10 }, { 3, 7, 11 }, { 3, 11, 10 }, // x = -1
    { 7, 4, 11 }, { 4, 8, 12 }, { 4, 12, 11 }, // y = -1
    // The legs.
    { 0, 13, 1 }, { 1, 13, 2 }, { 2, 13, 0 }, { 0, 14, 3 }, { 3, 14, 4 }, { 4, 14, 0 } };
  const double legs = 2 * (0.5 * 1) / 3; // two tetrahedra: a right triangle's area, a height of 1
  ASSERT_NEAR(enclosed(s.points, s.triangles), 4 + legs, 1e-12);
  const ClippedSurface c = expectClip(s, Point3::Zero(), Point3(0, 0, 1), 3);
  EXPECT_NEAR(enclosed(c.points, c.triangles), legs, 1e-12);
  std::size_t origins = 0;
  for (std::size_t p = 0; p < c.points.size(); ++p)
    origins += c.source[p] == 0;
  EXPECT_EQ(origins, 2u);
  EXPECT_NEAR(capArea(c), 2 * 0.5, 1e-12);
}

TEST(ClipWithPlane, ASphereCutThroughItsPointsEdgesAndFaces)
{
  const Surface s = sphere(3, Point3(120.5, -40.25, 8.75), 30);
  ASSERT_GT(enclosed(s.points, s.triangles), 0); // (facing out)
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<std::size_t> anyPoint(0, s.points.size() - 1), anyTriangle(0, s.triangles.size() - 1);
  for (int round = 0; round < 60; ++round)
  {
    SCOPED_TRACE("round " + std::to_string(round));
    Point3 origin, normal;
    switch (round % 3)
    {
      case 0: // through a point
        origin = s.points[anyPoint(random)];
        normal = Point3(u(random), u(random), u(random));
        break;
      case 1: // along an edge
      {
        const auto& t = s.triangles[anyTriangle(random)];
        origin = s.points[static_cast<std::size_t>(t[0])];
        normal = (s.points[static_cast<std::size_t>(t[1])] - origin).cross(Point3(u(random), u(random), u(random)));
        break;
      }
      default: // along a face
      {
        const auto& t = s.triangles[anyTriangle(random)];
        origin = s.points[static_cast<std::size_t>(t[0])];
        normal = (s.points[static_cast<std::size_t>(t[1])] - origin).cross(s.points[static_cast<std::size_t>(t[2])] - origin);
        if (round % 2)
          normal = -normal;
        break;
      }
    }
    expectClip(s, origin, normal, 160);
  }
}

TEST(ClipWithPlane, NeighboursShareTheirCrossings)
{
  // Two boxes sharing the face x = 2: where the plane crosses the edges of
  // that face, both have the same points.
  const Surface left = gridBox(2, 3, 2), right = gridBox(2, 3, 2, Point3::Ones(), Point3(2, 0, 0));
  const Point3 origin(2.3, 1.7, 0.9), normal(0.31, -0.77, 0.55);
  auto onFace = [](const ClippedSurface& c)
  {
    std::set<std::array<double, 3>> out;
    for (std::size_t p = 0; p < c.points.size(); ++p)
      if (c.source[p] < 0 && c.points[p].x() == 2)
        out.insert({ c.points[p].x(), c.points[p].y(), c.points[p].z() });
    return out;
  };
  const auto a = onFace(expectClip(left, origin, normal, 5)), b = onFace(expectClip(right, origin, normal, 5));
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

TEST(ClipWithPlane, RefusesBadInput)
{
  const Surface box = gridBox(1, 1, 1);
  EXPECT_THROW(clipWithPlane(box.points, box.triangles, Point3::Zero(), Point3::Zero()), std::invalid_argument);
  Triangles bad = box.triangles;
  bad[3][1] = 99;
  EXPECT_THROW(clipWithPlane(box.points, bad, Point3::Zero(), Point3::UnitX()), std::invalid_argument);
}
