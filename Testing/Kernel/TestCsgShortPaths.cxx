// The short paths of csgTetrahedra (CsgShortPaths.cxx) give what the
// general path gives, point for point and triangle for triangle: a voxel
// where one function alone changes sign (a plane, a ball, with other
// literals that keep their sign over the voxel, in grids of either
// handedness), and a voxel on the grid's boundary that the set fills (a
// set filling the whole grid, a half-space's caps). The plane's half is
// exact: its volume is the polyhedron's.
#include "CsgTetrahedra.h"
#include "RockSolids.h" // enclosedVolume

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

using namespace geosketch;

namespace
{
using Function = std::function<double(const Point3&)>;

GridGeometry grid(int n, const Point3& spacing, const Point3& origin = Point3::Zero())
{
  GridGeometry g;
  g.origin = origin;
  g.spacing = spacing;
  g.nx = n, g.ny = n + 1, g.nz = n - 1;
  return g;
}

std::vector<std::vector<double>> sampled(const GridGeometry& g, const std::vector<Function>& functions)
{
  std::vector<std::vector<double>> out;
  for (const Function& f : functions)
  {
    std::vector<double> v(g.size());
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          v[static_cast<std::size_t>(i + g.nx * (j + g.ny * k))] = f(g.point(i, j, k));
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<const double*> pointers(const std::vector<std::vector<double>>& values)
{
  std::vector<const double*> out;
  for (const auto& v : values)
    out.push_back(v.data());
  return out;
}

/// The fast paths' surface and the general path's: the same points,
/// triangles and functions, in the same order; closed.
CsgSurface expectBothPathsAlike(const GridGeometry& g, const std::vector<const double*>& values, const std::vector<CsgClause>& clauses)
{
  const CsgSurface fast = csgTetrahedra(g, values, clauses);
  const CsgSurface general = csgTetrahedra(g, values, clauses, sequentialFor, CsgPath::GeneralOnly);
  EXPECT_GT(fast.mesh.triangles.size(), 0u);
  EXPECT_EQ(fast.mesh.points.size(), general.mesh.points.size());
  EXPECT_EQ(fast.mesh.triangles.size(), general.mesh.triangles.size());
  if (fast.mesh.points.size() == general.mesh.points.size())
    for (std::size_t i = 0; i < fast.mesh.points.size(); ++i)
    {
      EXPECT_EQ(fast.mesh.points[i], general.mesh.points[i]) << "point " << i;
      EXPECT_EQ(fast.pointFunctions[i], general.pointFunctions[i]) << "point " << i;
    }
  if (fast.mesh.triangles.size() == general.mesh.triangles.size())
    for (std::size_t i = 0; i < fast.mesh.triangles.size(); ++i)
    {
      EXPECT_EQ(fast.mesh.triangles[i], general.mesh.triangles[i]) << "triangle " << i;
      EXPECT_EQ(fast.function[i], general.function[i]) << "triangle " << i;
    }
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (const auto& t : fast.mesh.triangles)
    for (std::size_t c = 0; c < 3; ++c)
      ++directed[{ t[c], t[(c + 1) % 3] }];
  for (const auto& [edge, count] : directed)
  {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({ edge.second, edge.first }), 1u) << "open edge";
  }
  return fast;
}
}

TEST(CsgShortPaths, APlaneAloneIsTheGeneralPathsAndExact)
{
  // The box under a tilted plane: every crossed voxel has that one function
  // changing sign; the box's faces under it are caps.
  const GridGeometry g = grid(9, Point3(0.125, 0.1, 0.15));
  const auto plane = [](const Point3& p) { return 0.61 - p.z() - 0.21 * p.x() + 0.13 * p.y(); };
  const auto values = sampled(g, { plane });
  for (bool negated : { false, true })
  {
    SCOPED_TRACE(negated ? "above" : "below");
    const CsgSurface s = expectBothPathsAlike(g, pointers(values), { { { 0, negated } } });
    // The exact volume of the part of the box on that side of the plane
    // (it stays inside the box's height: an affine height over x and y).
    const double w = 8 * 0.125, d = 9 * 0.1, h = 7 * 0.15;
    const double below = w * d * (0.61 - 0.21 * w / 2 + 0.13 * d / 2);
    EXPECT_NEAR(enclosedVolume(s.mesh), negated ? w * d * h - below : below, 1e-12);
  }
}

TEST(CsgShortPaths, OtherLiteralsThatKeepTheirSignChangeNothing)
{
  // A ball (one function changing sign) in a clause with a literal positive
  // everywhere, and a second clause dead everywhere (a literal negative
  // everywhere) that would otherwise fill a slab.
  const GridGeometry g = grid(11, Point3(0.1, 0.1, 0.1));
  const auto values = sampled(g, { [](const Point3& p) { return 0.16 - (p - Point3(0.52, 0.47, 0.43)).squaredNorm(); },
                                   [](const Point3& p) { return 2 + p.x(); }, [](const Point3& p) { return -1 - p.y(); },
                                   [](const Point3& p) { return p.z() - 0.5; } });
  const CsgSurface ball = expectBothPathsAlike(g, pointers(values), { { { 0, false }, { 1, false } } });
  const CsgSurface same = expectBothPathsAlike(g, pointers(values), { { { 0, false }, { 1, false } }, { { 2, false }, { 3, false } } });
  EXPECT_EQ(ball.mesh.points, same.mesh.points);
  EXPECT_EQ(ball.mesh.triangles, same.mesh.triangles);
}

TEST(CsgShortPaths, GridsOfEitherHandednessAgree)
{
  // Spacings of both signs: the caps' and the pieces' orientation from the
  // grid's, on both paths.
  for (const Point3 spacing : { Point3(0.1, 0.12, 0.09), Point3(-0.1, 0.12, 0.09), Point3(0.1, -0.12, -0.09), Point3(-0.1, -0.12, -0.09) })
  {
    SCOPED_TRACE("spacing " + std::to_string(spacing.x()) + " " + std::to_string(spacing.y()) + " " + std::to_string(spacing.z()));
    const GridGeometry g = grid(8, spacing, Point3(0.3, -0.2, 0.1));
    const Point3 centre = g.point(3, 4, 3) + Point3(0.013, -0.021, 0.017);
    const auto values = sampled(g, { [centre](const Point3& p) { return (p - centre).squaredNorm() - 0.04; } });
    const CsgSurface s = expectBothPathsAlike(g, pointers(values), { { { 0, false } } }); // outside the ball, to the box
    const double box = std::abs(7 * spacing.x() * 8 * spacing.y() * 6 * spacing.z());
    EXPECT_NEAR(enclosedVolume(s.mesh), box - 4.0 / 3 * M_PI * 0.008, 0.02 * box);
  }
}

TEST(CsgShortPaths, ASetFillingTheGridIsItsCaps)
{
  const GridGeometry g = grid(6, Point3(0.2, 0.25, 0.3));
  const auto values = sampled(g, { [](const Point3& p) { return 5 + p.x(); } });
  const CsgSurface s = expectBothPathsAlike(g, pointers(values), { { { 0, false } } });
  // Two triangles per boundary face of every voxel on the grid's faces.
  const std::size_t x = 5, y = 6, z = 4;
  EXPECT_EQ(s.mesh.triangles.size(), 4 * (x * y + y * z + x * z));
  EXPECT_EQ(s.mesh.points.size(), 6 * 7 * 5 - 4 * 5 * 3);
  EXPECT_NEAR(enclosedVolume(s.mesh), 5 * 0.2 * 6 * 0.25 * 4 * 0.3, 1e-12);
  for (std::uint32_t f : s.function)
    EXPECT_EQ(f, CsgSurface::NoFunction);
}
