// Marching tetrahedra for CSG sets: closed, 2-manifold, outward surfaces;
// exact volumes where the functions are affine (their interpolants are the
// functions themselves, so the polyhedron found is the set); a wedge far
// thinner than the grid kept to its edge; two fault blocks with no face
// where the bed continues across the fault; curved sets; the same surface
// on any threads; bad input refused.
#include "CsgTetrahedra.h"
#include "RockSolids.h" // enclosedVolume
#include "ThreadedFor.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>

using namespace geosketch;
using geosketch::testing::threadedFor;

namespace
{
using Function = std::function<double(const Point3&)>;

/// A grid over the unit cube.
GridGeometry unitGrid(double h = 0.1)
{
  GridGeometry g;
  g.spacing = Point3::Constant(h);
  g.nx = g.ny = g.nz = static_cast<int>(std::lround(1 / h)) + 1;
  return g;
}

struct Sampled
{
  std::vector<std::vector<double>> samples;
  std::vector<const double*> values;
};

Sampled sample(const GridGeometry& g, const std::vector<Function>& functions)
{
  Sampled s;
  for (const Function& f : functions)
  {
    std::vector<double> v(g.size());
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          v[static_cast<std::size_t>(i + g.nx * (j + g.ny * k))] = f(g.point(i, j, k));
    s.samples.push_back(std::move(v));
  }
  for (const auto& v : s.samples)
    s.values.push_back(v.data());
  return s;
}

/// Every directed edge once and its reverse once.
void expectClosedAndOriented(const TriangleMesh& m)
{
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (const auto& t : m.triangles)
  {
    ASSERT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) << "a triangle repeats a point";
    for (int e = 0; e < 3; ++e)
      ++directed[{ t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)] }];
  }
  for (const auto& [edge, count] : directed)
  {
    ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice in one direction";
    ASSERT_EQ(directed.count({ edge.second, edge.first }), 1u) << "open edge " << edge.first << "-" << edge.second;
  }
  // Around every point its triangles make one fan (a disk, not two
  // touching at the point).
  std::map<std::int64_t, std::map<std::int64_t, std::int64_t>> around; // point -> (next point -> the one after it)
  for (const auto& t : m.triangles)
    for (std::size_t c = 0; c < 3; ++c)
      around[t[c]][t[(c + 1) % 3]] = t[(c + 2) % 3];
  for (const auto& [point, fan] : around)
  {
    std::size_t steps = 0;
    std::int64_t at = fan.begin()->first;
    do
    {
      at = fan.at(at);
      ++steps;
    } while (at != fan.begin()->first && steps <= fan.size());
    ASSERT_EQ(steps, fan.size()) << "the triangles around point " << point << " make more than one fan";
  }
}


bool on(const CsgSurface& s, std::size_t point, std::uint32_t f)
{
  for (std::uint32_t g : s.pointFunctions[point])
    if (g == f)
      return true;
  return false;
}
}

/// The same surface: points, triangles and functions in the same order.
void expectSame(const CsgSurface& a, const CsgSurface& b)
{
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  ASSERT_EQ(a.mesh.triangles.size(), b.mesh.triangles.size());
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i)
  {
    ASSERT_EQ(a.mesh.points[i], b.mesh.points[i]);
    ASSERT_EQ(a.pointFunctions[i], b.pointFunctions[i]);
  }
  for (std::size_t i = 0; i < a.mesh.triangles.size(); ++i)
  {
    ASSERT_EQ(a.mesh.triangles[i], b.mesh.triangles[i]);
    ASSERT_EQ(a.function[i], b.function[i]);
  }
}

TEST(CsgTetrahedra, ABoxFilledIsCapped)
{
  const GridGeometry g = unitGrid();
  const Sampled s = sample(g, { [](const Point3&) { return 1.0; } });
  const CsgSurface surface = csgTetrahedra(g, s.values, { { { 0, false } } });
  expectClosedAndOriented(surface.mesh);
  EXPECT_NEAR(enclosedVolume(surface.mesh), 1, 1e-12);
  EXPECT_EQ(surface.mesh.triangles.size(), 6u * 2 * 10 * 10);
  EXPECT_TRUE(csgTetrahedra(g, s.values, { { { 0, true } } }).mesh.triangles.empty());
}

TEST(CsgTetrahedra, BoxUnderAPlaneIsExact)
{
  // (No grid point on the plane: 0.6137 is no sum of tenths.)
  const GridGeometry g = unitGrid();
  const std::vector<Function> functions = { [](const Point3& p) { return 0.6137 - 0.3 * p.x() - 0.2 * p.y() - p.z(); } };
  const Sampled s = sample(g, functions);
  const CsgSurface surface = csgTetrahedra(g, s.values, { { { 0, false } } });
  expectClosedAndOriented(surface.mesh);
  EXPECT_NEAR(enclosedVolume(surface.mesh), 0.6137 - 0.15 - 0.1, 1e-12);
  // Every point on its functions, every triangle on its own (or the box).
  for (std::size_t i = 0; i < surface.mesh.points.size(); ++i)
    for (std::uint32_t f : surface.pointFunctions[i])
      if (f != CsgSurface::NoFunction)
        EXPECT_NEAR(functions[f](surface.mesh.points[i]), 0, 1e-12);
  std::size_t onPlane = 0;
  for (std::size_t t = 0; t < surface.mesh.triangles.size(); ++t)
  {
    if (surface.function[t] == CsgSurface::NoFunction)
      continue;
    ++onPlane;
    for (std::int64_t v : surface.mesh.triangles[t])
      EXPECT_NEAR(functions[surface.function[t]](surface.mesh.points[static_cast<std::size_t>(v)]), 0, 1e-12);
  }
  EXPECT_GT(onPlane, 100u);
}

TEST(CsgTetrahedra, WedgeThinnerThanTheGridKeepsItsEdge)
{
  // A bed above z = 0.4037 + 0.1 x and below z = 0.4537: 0.05 thick at
  // x = 0, half a spacing, pinching out at x = 0.5.
  const GridGeometry g = unitGrid();
  const std::vector<Function> functions = {
    [](const Point3& p) { return p.z() - 0.4037 - 0.1 * p.x(); }, // above the base
    [](const Point3& p) { return 0.4537 - p.z(); },               // below the unconformity
  };
  const Sampled s = sample(g, functions);
  const CsgSurface surface = csgTetrahedra(g, s.values, { { { 0, false }, { 1, false } } });
  expectClosedAndOriented(surface.mesh);
  EXPECT_NEAR(enclosedVolume(surface.mesh), 0.0125, 1e-12);
  // The pinch-out: points on both surfaces lie on the line x = 0.5,
  // z = 0.4537, and reach across the box.
  double low = 1, high = 0;
  std::size_t crease = 0;
  for (std::size_t i = 0; i < surface.mesh.points.size(); ++i)
    if (on(surface, i, 0) && on(surface, i, 1))
    {
      ++crease;
      EXPECT_NEAR(surface.mesh.points[i].x(), 0.5, 1e-12);
      EXPECT_NEAR(surface.mesh.points[i].z(), 0.4537, 1e-12);
      low = std::min(low, surface.mesh.points[i].y());
      high = std::max(high, surface.mesh.points[i].y());
    }
  EXPECT_GT(crease, 10u);
  EXPECT_NEAR(low, 0, 1e-12);
  EXPECT_NEAR(high, 1, 1e-12);
}

TEST(CsgTetrahedra, FaultBlocksJoinWhereTheBedContinues)
{
  // Fault x = 0.5037 - 0.2 z: the bed is 0.3037-0.5037 on its positive
  // side, 0.4037-0.6037 on the other; between 0.4037 and 0.5037 it
  // continues across.
  const GridGeometry g = unitGrid();
  const double c = 0.5037;
  const std::vector<Function> functions = {
    [c](const Point3& p) { return p.x() - c + 0.2 * p.z(); }, // 0: the fault
    [](const Point3& p) { return p.z() - 0.3037; },           // 1
    [](const Point3& p) { return 0.5037 - p.z(); },           // 2
    [](const Point3& p) { return p.z() - 0.4037; },           // 3
    [](const Point3& p) { return 0.6037 - p.z(); },           // 4
  };
  const Sampled s = sample(g, functions);
  const CsgSurface surface =
    csgTetrahedra(g, s.values, { { { 0, false }, { 1, false }, { 2, false } }, { { 0, true }, { 3, false }, { 4, false } } });
  expectClosedAndOriented(surface.mesh);
  // The hanging wall's length in x is 1 - c + 0.2 z, the footwall's c - 0.2 z.
  auto integral = [](double a, double b, double k, double slope) { return k * (b - a) + slope * (b * b - a * a) / 2; };
  EXPECT_NEAR(enclosedVolume(surface.mesh), integral(0.3037, 0.5037, 1 - c, 0.2) + integral(0.4037, 0.6037, c, -0.2), 1e-12);
  double faultArea = 0;
  for (std::size_t t = 0; t < surface.mesh.triangles.size(); ++t)
  {
    if (surface.function[t] != 0)
      continue;
    const auto& tri = surface.mesh.triangles[t];
    const Point3 a = surface.mesh.points[static_cast<std::size_t>(tri[0])], b = surface.mesh.points[static_cast<std::size_t>(tri[1])],
                 d = surface.mesh.points[static_cast<std::size_t>(tri[2])];
    const double z = (a.z() + b.z() + d.z()) / 3;
    EXPECT_FALSE(z > 0.4037 + 1e-9 && z < 0.5037 - 1e-9) << "a fault face where the bed continues, at z = " << z;
    faultArea += 0.5 * (b - a).cross(d - a).norm();
  }
  // Faces on the fault from 0.3037 to 0.4037 and from 0.5037 to 0.6037,
  // each 0.1 high on a plane of slope 0.2, across y.
  EXPECT_NEAR(faultArea, 0.2 * std::sqrt(1.04), 1e-12);
}

TEST(CsgTetrahedra, CurvedSetsAreClosed)
{
  const GridGeometry g = unitGrid(0.04);
  const std::vector<Function> functions = {
    [](const Point3& p) { return 0.09 - (p - Point3(0.4, 0.5, 0.5)).squaredNorm(); },
    [](const Point3& p) { return 0.09 - (p - Point3(0.65, 0.5, 0.5)).squaredNorm(); },
  };
  const Sampled s = sample(g, functions);
  const double r = 0.3, d = 0.25;
  const double ball = 4.0 / 3 * M_PI * r * r * r;
  const double lens = M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
  const CsgSurface both = csgTetrahedra(g, s.values, { { { 0, false }, { 1, false } } });
  expectClosedAndOriented(both.mesh);
  EXPECT_NEAR(enclosedVolume(both.mesh), lens, 0.02 * lens);
  const CsgSurface either = csgTetrahedra(g, s.values, { { { 0, false } }, { { 1, false } } });
  expectClosedAndOriented(either.mesh);
  EXPECT_NEAR(enclosedVolume(either.mesh), 2 * ball - lens, 0.02 * (2 * ball - lens));
  const CsgSurface difference = csgTetrahedra(g, s.values, { { { 0, false }, { 1, true } } });
  expectClosedAndOriented(difference.mesh);
  EXPECT_NEAR(enclosedVolume(difference.mesh), ball - lens, 0.02 * (ball - lens));
}

TEST(CsgTetrahedra, RandomSetsAreClosedAndTheSameOnThreads)
{
  // Random sets made as rock solids make theirs: the rock in some of the
  // blocks of up to two faults (a clause per block: the block's sides of
  // the faults, its own terms, and a term every block shares), the
  // functions random planes and quadrics. Where the rock is in two
  // diagonally opposite blocks of two faults only, the set is two wedges
  // touching along the faults' line: each keeps its own points there.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto randomFunction = [&](bool curved)
  {
    const Eigen::Vector3d n = Eigen::Vector3d(u(random), u(random), u(random)).normalized();
    const Point3 c(0.5 + 0.3 * u(random), 0.5 + 0.3 * u(random), 0.5 + 0.3 * u(random));
    const double curvature = curved ? 2 * u(random) : 0.0;
    return Function([n, c, curvature](const Point3& p) { return n.dot(p - c) + curvature * (p - c).squaredNorm(); });
  };
  const GridGeometry g = unitGrid(0.0625);
  for (int round = 0; round < 60; ++round)
  {
    const int faults = round % 3;
    std::vector<Function> functions;
    for (int f = 0; f < faults; ++f)
      functions.push_back(randomFunction(round % 2 == 0));
    const std::uint32_t shared = static_cast<std::uint32_t>(functions.size());
    functions.push_back(randomFunction(true));
    const int blocks = 1 << faults;
    int present = 0;
    while (present == 0)
      present = static_cast<int>(std::uniform_int_distribution<int>(1, (1 << blocks) - 1)(random));
    std::vector<CsgClause> clauses;
    for (int b = 0; b < blocks; ++b)
    {
      if (!((present >> b) & 1))
        continue;
      CsgClause clause;
      for (int f = 0; f < faults; ++f)
        clause.push_back({ static_cast<std::uint32_t>(f), ((b >> f) & 1) != 0 });
      if (u(random) > 0)
        clause.push_back({ shared, false });
      const int own = std::uniform_int_distribution<int>(1, 3)(random);
      for (int t = 0; t < own; ++t)
      {
        clause.push_back({ static_cast<std::uint32_t>(functions.size()), u(random) > 0 });
        functions.push_back(randomFunction(t % 2 == 0));
      }
      clauses.push_back(clause);
    }
    const Sampled s = sample(g, functions);
    const CsgSurface one = csgTetrahedra(g, s.values, clauses);
    SCOPED_TRACE("round " + std::to_string(round));
    expectClosedAndOriented(one.mesh);
    EXPECT_GE(enclosedVolume(one.mesh), -1e-12);
    EXPECT_LE(enclosedVolume(one.mesh), 1 + 1e-12);
    expectSame(one, csgTetrahedra(g, s.values, clauses, threadedFor));
    // The short path for voxels of one function gives what the general
    // one does, point for point.
    expectSame(one, csgTetrahedra(g, s.values, clauses, sequentialFor, CsgPath::GeneralOnly));
  }
}

TEST(CsgTetrahedra, NoiseInAnyClausesIsClosed)
{
  // Random values on small grids, random clauses (each function once per
  // clause, either side): cutting sets that differ wildly across faces, a
  // filled tetrahedron next to cut ones on the grid's faces, corners of the
  // set touching at a point.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int round = 0; round < 400; ++round)
  {
    GridGeometry g;
    g.nx = 2 + round % 3, g.ny = 2 + (round / 3) % 3, g.nz = 2 + (round / 9) % 2;
    const std::size_t functions = 2 + static_cast<std::size_t>(round % 4);
    Sampled s;
    for (std::size_t f = 0; f < functions; ++f)
    {
      std::vector<double> v(g.size());
      for (double& x : v)
        x = u(random);
      s.samples.push_back(std::move(v));
    }
    for (const auto& v : s.samples)
      s.values.push_back(v.data());
    std::vector<CsgClause> clauses;
    for (int c = 0, count = 1 + round % 3; c < count; ++c)
    {
      CsgClause clause;
      for (std::uint32_t f = 0; f < functions; ++f)
        if (u(random) > -0.3)
          clause.push_back({ f, u(random) > 0 });
      clauses.push_back(clause);
    }
    SCOPED_TRACE("round " + std::to_string(round));
    const CsgSurface surface = csgTetrahedra(g, s.values, clauses);
    expectClosedAndOriented(surface.mesh);
    expectSame(surface, csgTetrahedra(g, s.values, clauses, sequentialFor, CsgPath::GeneralOnly));
  }
}

TEST(CsgTetrahedra, CornersTouchingAtAPointKeepTheirOwnPoints)
{
  // Three planes through one point inside the grid, and the set two
  // opposite corners of the eight they make: the corners touch at that
  // point only (every edge there borders two triangles), yet each is a
  // solid of its own.
  GridGeometry g;
  g.spacing = Point3::Constant(0.25);
  g.nx = g.ny = g.nz = 5;
  const Point3 c(0.5137, 0.4871, 0.5093);
  const Sampled s = sample(g, { [c](const Point3& p) { return p.x() - c.x() + 0.1 * (p.y() - c.y()); },
                                [c](const Point3& p) { return p.y() - c.y() + 0.1 * (p.z() - c.z()); },
                                [c](const Point3& p) { return p.z() - c.z() + 0.1 * (p.x() - c.x()); } });
  const CsgSurface surface = csgTetrahedra(g, s.values, { { { 0, false }, { 1, true }, { 2, false } }, { { 0, true }, { 1, false }, { 2, true } } });
  expectClosedAndOriented(surface.mesh);
  EXPECT_GT(enclosedVolume(surface.mesh), 0.0);
}

TEST(CsgTetrahedra, SliversWhereThreePlanesNearlyMeetFaceOut)
{
  // Three planes passing within 1e-12 to 1e-6 of a spacing of one point
  // (on a face of the grid, on an edge of it, or inside), and the set some
  // of the eight corners they make: the pieces there are slivers, some far
  // too thin to say which way their points turn. Each turns as its plane's
  // polygon in the tetrahedron does, and the surface is closed and faces
  // out (a sliver turned inside left edges used twice one way).
  std::mt19937 random(23);
  std::uniform_real_distribution<double> u(-1, 1);
  GridGeometry g;
  g.spacing = Point3::Constant(0.25);
  g.nx = g.ny = g.nz = 5;
  for (int round = 0; round < 300; ++round)
  {
    Point3 c(0.5 + 0.45 * u(random), 0.5 + 0.45 * u(random), 0.5 + 0.45 * u(random));
    if (round % 3 == 0)
      c.x() = 1.0; // on a face
    else if (round % 3 == 1)
      c.x() = 1.0, c.y() = 0.0; // on an edge
    std::vector<Function> functions;
    for (int f = 0; f < 3; ++f)
    {
      const Eigen::Vector3d n = Eigen::Vector3d(u(random), u(random), u(random)).normalized();
      const double off = std::pow(10.0, -12 + 6 * (0.5 + 0.5 * u(random))) * g.spacing.x() * (u(random) > 0 ? 1 : -1);
      functions.push_back([n, c, off](const Point3& p) { return n.dot(p - c) + off; });
    }
    std::vector<CsgClause> clauses;
    int present = 0;
    while (present == 0 || present == 255)
      present = std::uniform_int_distribution<int>(1, 254)(random);
    for (int corner = 0; corner < 8; ++corner)
      if ((present >> corner) & 1)
        clauses.push_back({ { 0, (corner & 1) != 0 }, { 1, (corner & 2) != 0 }, { 2, (corner & 4) != 0 } });
    const Sampled s = sample(g, functions);
    SCOPED_TRACE("round " + std::to_string(round));
    const CsgSurface surface = csgTetrahedra(g, s.values, clauses);
    expectClosedAndOriented(surface.mesh);
    EXPECT_GE(enclosedVolume(surface.mesh), -1e-12);
    EXPECT_LE(enclosedVolume(surface.mesh), 1 + 1e-12);
  }
}

TEST(CsgTetrahedra, ManyClausesAreExact)
{
  // 27 boxes apart from each other, a clause of six planes each: 162
  // literals, more than one word of signs a node holds (the clauses are
  // packed, each within one word). Their union's volume is their sum, exactly.
  const GridGeometry g = unitGrid(0.0625);
  std::vector<Function> functions;
  std::vector<CsgClause> clauses;
  double expected = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
      {
        // (Clear of the grid's planes and of its tetrahedra's diagonal
        // faces: their corners are not in general position there.)
        const Point3 lo(0.0513 + 0.31 * i + 0.0071 * k, 0.0617 + 0.31 * j, 0.0429 + 0.31 * k + 0.0031 * i);
        const Point3 hi = lo + Point3(0.2113 + 0.0101 * j, 0.1709, 0.2291 - 0.0097 * i);
        expected += (hi - lo).prod();
        CsgClause clause;
        for (int a = 0; a < 3; ++a)
        {
          clause.push_back({ static_cast<std::uint32_t>(functions.size()), false });
          functions.push_back([a, x = lo(a)](const Point3& p) { return p(a) - x; });
          clause.push_back({ static_cast<std::uint32_t>(functions.size()), false });
          functions.push_back([a, x = hi(a)](const Point3& p) { return x - p(a); });
        }
        clauses.push_back(clause);
      }
  const Sampled s = sample(g, functions);
  const CsgSurface surface = csgTetrahedra(g, s.values, clauses, threadedFor);
  expectClosedAndOriented(surface.mesh);
  EXPECT_NEAR(enclosedVolume(surface.mesh), expected, 1e-12);
  expectSame(surface, csgTetrahedra(g, s.values, clauses, sequentialFor, CsgPath::GeneralOnly));
}

TEST(CsgTetrahedra, ABedThinnerThanTheKeptDistanceIsClosed)
{
  // A bed 3e-6 thick, 0 <= f <= 3e-6, f = z - 0.5 tilted by 5e-5 across
  // the cube: along the layer of nodes z = 0.5 both its functions lie
  // within 1e-3 of a spacing's difference (1e-4) of 0. Pushed out to that
  // distance both, they were equal at every such node, and both crossed
  // each edge of the layer at one place: two named points there, edges
  // without their opposite (a fuzzer's map: a series' two surfaces 2 cm
  // apart under the box's top at 80 m a spacing).
  const GridGeometry g = unitGrid();
  const std::vector<Function> functions = { [](const Point3& p)
    { return p.z() - 0.5 + 5e-5 * (p.x() + 0.7 * p.y() - 0.83); } };
  const Sampled s = sample(g, functions);
  std::vector<double> upper = s.samples[0];
  for (double& v : upper)
    v -= 3e-6;
  const std::vector<const double*> values = { s.values[0], upper.data() };
  const CsgSurface surface = csgTetrahedra(g, values, { { { 0, false }, { 1, true } } });
  expectClosedAndOriented(surface.mesh);
  EXPECT_GT(surface.mesh.triangles.size(), 200u);
  EXPECT_NEAR(enclosedVolume(surface.mesh), 0.0, 1e-4);
  expectSame(surface, csgTetrahedra(g, values, { { { 0, false }, { 1, true } } }, sequentialFor, CsgPath::GeneralOnly));
}

TEST(CsgTetrahedra, RefusesBadInput)
{
  const GridGeometry g = unitGrid();
  const Sampled s = sample(g, { [](const Point3& p) { return p.x() - 0.5037; } });
  EXPECT_THROW(csgTetrahedra(g, s.values, { { { 1, false } } }), std::invalid_argument);
  CsgClause wide(65, CsgLiteral{ 0, false });
  EXPECT_THROW(csgTetrahedra(g, s.values, { wide }), std::invalid_argument);
  // A function and its negation in one clause: only their zero set, left out.
  EXPECT_TRUE(csgTetrahedra(g, s.values, { { { 0, false }, { 0, true } } }).mesh.triangles.empty());
  Sampled holed = sample(g, { [](const Point3& p) { return p.x() - 0.5037; } });
  holed.samples[0][7] = std::nan("");
  EXPECT_THROW(csgTetrahedra(g, holed.values, { { { 0, false } } }), std::invalid_argument);
}
