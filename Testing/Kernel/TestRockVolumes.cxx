// Tetrahedral solids of closed surfaces: every tetrahedron positively
// oriented, their volumes summing to the volume the surface encloses, their
// boundary a closed, 2-manifold surface on the input (a unit cube, with its
// corners and edges kept sharp as features; two disjoint cubes; the rocks of
// a planar dip, with the box corners and the crease where the dipping
// contact meets the map surface kept sharp); an open surface is refused.
#include "MapDocumentIO.h"
#include "ModelProbes.h"
#include "RockSolids.h"
#include "RockVolumes.h"
#include "SolidProbes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
/// A closed, outward box surface of 8 points and 12 triangles.
TriangleMesh boxSurface(const Point3& lo, const Point3& hi)
{
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.points.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  // Outward quads (counterclockwise seen from outside), split in two.
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    m.triangles.push_back({ q[0], q[1], q[2] });
    m.triangles.push_back({ q[0], q[2], q[3] });
  }
  return m;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b)
{
  TriangleMesh m = a;
  const auto offset = static_cast<std::int64_t>(a.points.size());
  m.points.insert(m.points.end(), b.points.begin(), b.points.end());
  for (const auto& t : b.triangles)
    m.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  return m;
}

/// Distance from p to the triangle (a, b, c) (Ericson, Real-Time Collision
/// Detection, 5.1.5).
double distanceToTriangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c)
{
  const Point3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return ap.norm();
  const Point3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Point3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

double distanceToSurface(const Point3& p, const TriangleMesh& s)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles)
    best = std::min(best, distanceToTriangle(p, s.points[static_cast<std::size_t>(t[0])],
                            s.points[static_cast<std::size_t>(t[1])], s.points[static_cast<std::size_t>(t[2])]));
  return best;
}

/// Edges of `m` not used as often in one direction as in the other: 0 for a
/// closed, consistently oriented surface (possibly with edges of four faces).
int openEdges(const TriangleMesh& m)
{
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e)
      ++directed[{ t[e], t[(e + 1) % 3] }];
  int bad = 0;
  for (const auto& [edge, count] : directed)
  {
    const auto reverse = directed.find({ edge.second, edge.first });
    bad += reverse == directed.end() || reverse->second != count;
  }
  return bad;
}

/// The checks every tetrahedral solid passes: positive tetrahedra whose
/// volumes sum to the enclosed volume within `volumeTolerance` (relative),
/// and a closed boundary with every vertex within `distance` of the input.
void expectSolidOf(const TriangleMesh& surface, const TetrahedralMesh& solid, double volumeTolerance, double distance,
  const std::string& what, bool manifold = true)
{
  ASSERT_FALSE(solid.tetrahedra.empty()) << what;
  int flat = 0;
  for (const auto& t : solid.tetrahedra)
    flat += !(tetrahedronVolume(solid.points[static_cast<std::size_t>(t[0])], solid.points[static_cast<std::size_t>(t[1])],
                solid.points[static_cast<std::size_t>(t[2])], solid.points[static_cast<std::size_t>(t[3])]) > 0);
  EXPECT_EQ(flat, 0) << what << ": tetrahedra not positively oriented";
  const double enclosed = enclosedVolume(surface);
  EXPECT_NEAR(tetrahedraVolume(solid), enclosed, volumeTolerance * enclosed) << what;
  const TriangleMesh boundary = boundaryOf(solid);
  EXPECT_EQ(openEdges(boundary), 0) << what << ": the boundary of the tetrahedra is not a closed surface";
  if (manifold)
    EXPECT_EQ(badEdges(boundary), 0) << what << ": the boundary of the tetrahedra is not 2-manifold";
  // The boundary's volume by the divergence theorem equals the tetrahedra's:
  // it is outward.
  EXPECT_NEAR(enclosedVolume(boundary), tetrahedraVolume(solid), 1e-9 * enclosed) << what;
  std::vector<bool> onBoundary(solid.points.size(), false);
  for (const auto& t : boundary.triangles)
    for (auto v : t)
      onBoundary[static_cast<std::size_t>(v)] = true;
  double worst = 0;
  for (std::size_t v = 0; v < solid.points.size(); ++v)
    if (onBoundary[v])
      worst = std::max(worst, distanceToSurface(solid.points[v], surface));
  EXPECT_LE(worst, distance) << what << ": a boundary vertex off the input surface";
}
}

TEST(RockVolumes, UnitCubeIsFilledWithItsCornersKept)
{
  const TriangleMesh cube = boxSurface({ 0, 0, 0 }, { 1, 1, 1 });
  RockVolumeOptions options;
  options.size = 0.25;
  options.featureAngle = 60;
  RockVolumeReport report;
  const TetrahedralMesh solid = tetrahedralize(cube, options, &report);
  expectSolidOf(cube, solid, 0.01, 1e-9, "unit cube");
  EXPECT_EQ(report.size, 0.25);
  EXPECT_EQ(report.featureCurves, 12u) << "the cube's edges are its features";
  // Sharp: the corners are vertices of the tetrahedra.
  for (const auto& corner : cube.points)
  {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : solid.points)
      nearest = std::min(nearest, (p - corner).norm());
    EXPECT_LT(nearest, 1e-9) << "corner " << corner.transpose();
  }
  // And the volume is exact up to rounding: the boundary is flat.
  EXPECT_NEAR(tetrahedraVolume(solid), 1.0, 1e-9);
}

TEST(RockVolumes, SizeBoundDefaultsToTheSurfaceEdgeLength)
{
  const TriangleMesh cube = boxSurface({ 0, 0, 0 }, { 2, 2, 2 });
  double sum = 0;
  for (const auto& t : cube.triangles)
    for (int e = 0; e < 3; ++e)
      sum += (cube.points[static_cast<std::size_t>(t[(e + 1) % 3])] - cube.points[static_cast<std::size_t>(t[e])]).norm();
  RockVolumeOptions options;
  options.sizeFactor = 0.25;
  options.featureAngle = 60;
  RockVolumeReport report;
  const TetrahedralMesh coarse = tetrahedralize(cube, options, &report);
  EXPECT_NEAR(report.size, 0.25 * sum / (3.0 * 12), 1e-12);
  options.sizeFactor = 0.125;
  const TetrahedralMesh fine = tetrahedralize(cube, options, &report);
  EXPECT_GT(fine.tetrahedra.size(), 4 * coarse.tetrahedra.size()) << "half the size bound, several times the tetrahedra";
  expectSolidOf(cube, fine, 0.01, 1e-9, "cube, fine");
}

TEST(RockVolumes, SeveralClosedComponentsAreAllFilled)
{
  const TriangleMesh two = merged(boxSurface({ 0, 0, 0 }, { 1, 1, 1 }), boxSurface({ 3, 0, 0 }, { 4, 2, 1 }));
  RockVolumeOptions options;
  options.size = 0.3;
  options.featureAngle = 60;
  const TetrahedralMesh solid = tetrahedralize(two, options);
  expectSolidOf(two, solid, 0.01, 1e-9, "two boxes");
  double left = 0, right = 0;
  for (const auto& t : solid.tetrahedra)
  {
    const auto& p = solid.points;
    const double v = tetrahedronVolume(p[static_cast<std::size_t>(t[0])], p[static_cast<std::size_t>(t[1])],
      p[static_cast<std::size_t>(t[2])], p[static_cast<std::size_t>(t[3])]);
    (p[static_cast<std::size_t>(t[0])].x() < 2 ? left : right) += v;
  }
  EXPECT_NEAR(left, 1.0, 1e-9);
  EXPECT_NEAR(right, 2.0, 1e-9);
}

TEST(RockVolumes, AnOpenSurfaceIsRefusedNamingAnEdge)
{
  TriangleMesh open = boxSurface({ 0, 0, 0 }, { 1, 1, 1 });
  open.triangles.pop_back();
  try
  {
    tetrahedralize(open);
    FAIL() << "an open surface was tetrahedralized";
  }
  catch (const std::invalid_argument& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("open"), std::string::npos) << what;
    EXPECT_NE(what.find("edge"), std::string::npos) << what;
  }
  TriangleMesh flipped = boxSurface({ 0, 0, 0 }, { 1, 1, 1 });
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_THROW(tetrahedralize(flipped), std::invalid_argument);
  EXPECT_THROW(tetrahedralize(TriangleMesh{}), std::invalid_argument);
  RockVolumeOptions negative;
  negative.size = -1;
  negative.sizeFactor = -1;
  EXPECT_THROW(tetrahedralize(boxSurface({ 0, 0, 0 }, { 1, 1, 1 }), negative), std::invalid_argument);
}

/// The smallest distance from p to a vertex of the boundary of `solid`.
double nearestBoundaryVertex(const TetrahedralMesh& solid, const Point3& p)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : boundaryOf(solid).triangles)
    for (auto v : t)
      best = std::min(best, (solid.points[static_cast<std::size_t>(v)] - p).norm());
  return best;
}

struct Worst
{
  double worst = 0;
  int count = 0;
};
struct CreaseDistances
{
  Worst top, front;
};

/// The planar dip's creases (below): the largest distance from the
/// surface's vertices within 1 m of each crease line to `boundary`.
CreaseDistances creaseDistances(const TriangleMesh& surface, const TriangleMesh& boundary)
{
  const double slope = std::tan(30.0 * M_PI / 180.0);
  CreaseDistances d;
  for (const auto& p : surface.points)
  {
    Worst* line = nullptr;
    if (std::abs(p.z()) < 1e-6 && std::abs(p.x() - 500) < 1 && p.y() > 50 && p.y() < 950)
      line = &d.top; // on the map surface, away from the box's faces
    else if (std::abs(p.y()) < 1e-6 && p.x() > 550 && p.x() < 950 && std::abs(p.z() + (p.x() - 500) * slope) < 1)
      line = &d.front;
    if (!line)
      continue;
    line->worst = std::max(line->worst, distanceToSurface(p, boundary));
    ++line->count;
  }
  return d;
}

TEST(RockVolumes, PlanarDipRocksAreFilledToTheirSurfacesWithSharpEdges)
{
  // Contact B over A dipping 30 degrees east, through (500, y, 0) on the map
  // surface (z = 0): the crease where it meets the map surface is the line
  // x = 500, z = 0; where it meets the box's front face y = 0 the line
  // z = -(x - 500) tan 30.
  const auto m = planarDipModel();
  RockSolidsOptions options;
  options.nx = 21, options.ny = 11, options.nz = 9;
  const auto solids = rockSolids(m.model, options);
  ASSERT_EQ(solids.size(), 2u);
  for (const auto& s : solids)
  {
    const std::string name = m.model.rockNames()[static_cast<std::size_t>(s.rock)];
    RockVolumeReport report;
    const TetrahedralMesh solid = tetrahedralize(s.mesh, {}, &report);
    // Boundary vertices are on the surface up to rounding of the mesher's
    // intersections (1e-6 of the 1000 m box).
    expectSolidOf(s.mesh, solid, 0.01, 1e-3, name);
    EXPECT_EQ(report.nonManifoldEdges, 0u) << name;
    EXPECT_GT(report.featureCurves, 0u) << name << ": features are on by default";
    // Sharp corners: every box corner the rock's surface reaches is a
    // vertex of the boundary (protected), within 1 mm.
    for (double x : { 0.0, 1000.0 })
      for (double y : { 0.0, 1000.0 })
        for (double z : { -400.0, 0.0 })
        {
          const Point3 corner(x, y, z);
          if (distanceToSurface(corner, s.mesh) > 1e-6)
            continue;
          EXPECT_LT(nearestBoundaryVertex(solid, corner), 1e-3) << name << ": corner " << corner.transpose();
        }
    // Sharp creases: the input's vertices on the crease lines (within 1 m
    // of them) are within 0.2 m of the boundary; cut by the boundary
    // facets, as without features (next test), they are metres off.
    const CreaseDistances crease = creaseDistances(s.mesh, boundaryOf(solid));
    EXPECT_GT(crease.top.count, 3) << name;
    EXPECT_GT(crease.front.count, 3) << name;
    EXPECT_LT(crease.top.worst, 0.2) << name << ": the crease on the map surface is cut";
    EXPECT_LT(crease.front.worst, 0.2) << name << ": the crease on the box's front face is cut";
  }
}

TEST(RockVolumes, WithoutFeaturesACreaseIsCut)
{
  // The reverse check, so that the crease test above can fail: with
  // featureAngle = 0 the same crease is cut by the boundary facets.
  const auto m = planarDipModel();
  RockSolidsOptions options;
  options.nx = 21, options.ny = 11, options.nz = 9;
  const auto solids = rockSolids(m.model, options);
  ASSERT_EQ(solids.size(), 2u);
  RockVolumeOptions off;
  off.featureAngle = 0;
  off.repair = false;
  const TetrahedralMesh solid = tetrahedralize(solids[0].mesh, off);
  const CreaseDistances crease = creaseDistances(solids[0].mesh, boundaryOf(solid));
  EXPECT_GT(std::max(crease.top.worst, crease.front.worst), 0.5) << "the creases were kept without features";
}
