// A fault's implicit function: zero on the fault plane, positive on the
// hanging wall, its gradient the normal.
#include "FaultSurface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace geosketch;

namespace
{
MapFrame frame()
{
  MapFrame map;
  map.bounds = { 0, 0, 1000, 1000 };
  map.top = 0;
  map.bottom = -400;
  return map;
}

Structure normalFault(Polyline2 trace, double dip, Side hangingWall)
{
  Structure s;
  s.type = StructureType::NormalFault;
  s.trace = std::move(trace);
  s.dip = dip;
  s.hangingWall = hangingWall;
  return s;
}
}

TEST(FaultSurface, NormalPointsToTheHangingWallAndUp)
{
  // Trace drawn northwards; hanging wall right = east; dip 60.
  const Eigen::Vector3d n = faultNormal({ 0, 1 }, Side::Right, 60);
  EXPECT_NEAR(n.x(), std::sin(M_PI / 3), 1e-15);
  EXPECT_NEAR(n.y(), 0.0, 1e-15);
  EXPECT_NEAR(n.z(), 0.5, 1e-15);
  EXPECT_NEAR(n.norm(), 1.0, 1e-15);
  EXPECT_NEAR(faultNormal({ 0, 1 }, Side::Left, 60).x(), -std::sin(M_PI / 3), 1e-15);
  // Vertical fault: horizontal normal.
  EXPECT_NEAR(faultNormal({ 1, 0 }, Side::Left, 90).y(), 1.0, 1e-15);
}

TEST(FaultSurface, StraightTraceGivesThePlane)
{
  const MapFrame map = frame();
  const Structure fault = normalFault({ { 500, -50 }, { 500, 1050 } }, 60, Side::Right);
  HbrbfReport report;
  const Hbrbf f = solveFaultSurface(fault, map, 3, &report);
  EXPECT_LT(report.maxValueResidual, 1e-6 * 1000);
  const Eigen::Vector3d n = faultNormal({ 0, 1 }, Side::Right, 60);
  // The plane through (500, y, 0) with normal n: f = n . (p - (500, 0, 0)).
  for (double y : { 100.0, 500.0, 900.0 })
    for (double z : { 0.0, -150.0, -400.0 })
    {
      const Point3 onFault(500 + (-z) / std::tan(M_PI / 3), y, z);
      EXPECT_NEAR(f.value(onFault), 0.0, 1e-6 * 1000) << y << " " << z;
      EXPECT_GT(f.value(onFault + 20 * n), 0.0);  // hanging wall
      EXPECT_LT(f.value(onFault - 20 * n), 0.0);  // footwall
      EXPECT_NEAR(f.value(onFault + 20 * n), 20.0, 1e-3);
    }
}

TEST(FaultSurface, CurvedTraceIsHonoured)
{
  const MapFrame map = frame();
  const Structure fault =
    normalFault({ { 200, -20 }, { 350, 300 }, { 420, 600 }, { 380, 1020 } }, 70, Side::Left);
  const FaultConstraints c = faultConstraints(fault, map, 50.0);
  EXPECT_EQ(c.gradients.size(), 3u);
  const Hbrbf f = solveFaultSurface(fault, map);
  // Every trace point at the surface is on the fault.
  for (const auto& p : fault.trace)
    if (p.y() >= 0 && p.y() <= 1000)
      EXPECT_NEAR(f.value(Point3(p.x(), p.y(), 0)), 0.0, 1e-6 * 1000);
  // West of the trace (left of a northward trace) is the hanging wall.
  EXPECT_GT(f.value(Point3(100, 500, -10)), 0.0);
  EXPECT_LT(f.value(Point3(700, 500, -10)), 0.0);
}

TEST(FaultSurface, TraceFarBeyondTheMapIsSampledNearItOnly)
{
  // A 60-degree fault: the map grown by half its diagonal (707) and the
  // fault's sideways travel to the base (400 / tan 60 = 231) is what is sampled.
  const MapFrame map = frame();
  const double reach = 0.5 * map.bounds.diagonal() + 400.0 / std::tan(60.0 * 3.14159265358979323846 / 180.0);
  const Structure far = normalFault({ { 500, -1e6 }, { 500, 2e6 } }, 60, Side::Right);
  const Structure clipped = normalFault({ { 500, -reach }, { 500, 1000 + reach } }, 60, Side::Right);
  const FaultConstraints a = faultConstraints(far, map, 50.0);
  const FaultConstraints b = faultConstraints(clipped, map, 50.0);
  ASSERT_EQ(a.values.size(), b.values.size());
  EXPECT_EQ(a.values.size(), 3u * (static_cast<std::size_t>(std::ceil((1000 + 2 * reach) / 50.0)) + 1));
  for (std::size_t i = 0; i < a.values.size(); ++i)
    EXPECT_LT((a.values[i].position - b.values[i].position).norm(), 1e-6);
  // A corner cut twice: the part between is dropped, the pieces near the map kept.
  const Structure out = normalFault({ { 500, 500 }, { 500, 1e7 }, { 600, 1e7 }, { 600, 500 } }, 60, Side::Right);
  const FaultConstraints c = faultConstraints(out, map, 50.0);
  EXPECT_EQ(c.gradients.size(), 2u);
  for (const auto& v : c.values)
    EXPECT_LT(v.position.y(), 1000 + reach + 400.0);
  // A very low dip reaches far; the trace is then sampled at most 600 times.
  const Structure low = normalFault({ { 500, -1e9 }, { 500, 1e9 } }, 1e-4, Side::Right);
  EXPECT_LE(faultConstraints(low, map, 50.0).values.size(), 3u * 601);
}

TEST(FaultSurface, TraceNowhereNearTheMapIsNamed)
{
  const MapFrame map = frame();
  const Structure away = normalFault({ { 1e6, 0 }, { 1e6, 1000 } }, 60, Side::Left);
  try
  {
    faultConstraints(away, map, 10.0, 2);
    FAIL() << "a fault 1000 km away was sampled";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("structure 2"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("nowhere near the map"), std::string::npos);
  }
}

TEST(FaultSurface, BadFaultsAreNamed)
{
  const MapFrame map = frame();
  Structure flat = normalFault({ { 0, 0 }, { 1000, 1000 } }, 0, Side::Left);
  try
  {
    faultConstraints(flat, map, 10.0, 4);
    FAIL() << "a 0-degree fault was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("structure 4"), std::string::npos);
  }
  Structure noSide = normalFault({ { 0, 0 }, { 1000, 1000 } }, 60, Side::Unspecified);
  EXPECT_THROW(faultConstraints(noSide, map, 10.0), std::invalid_argument);
  Structure dip;
  dip.type = StructureType::DipStrike;
  EXPECT_THROW(faultConstraints(dip, map, 10.0), std::invalid_argument);
}

#include "FaultDisplacement.h"

TEST(FaultDisplacement, RestoresTheHangingWallAlongTheDip)
{
  // N-S fault at x = 500 dipping 60 east (hanging wall east: right of a
  // south-to-north trace), throw 100.
  const MapFrame map = frame();
  const Structure s = normalFault({ { 500, -10 }, { 500, 1010 } }, 60, Side::Right);
  FaultDisplacement normal(s, map, solveFaultSurface(s, map), 100);
  // A footwall point stays.
  EXPECT_EQ(normal.restore(Point3(300, 500, -100)), Point3(300, 500, -100));
  // A hanging-wall point goes back up the dip: 100 up and 100 / tan 60 west.
  const Point3 r = normal.restore(Point3(800, 500, -300));
  EXPECT_NEAR(r.z(), -200, 1e-6);
  EXPECT_NEAR(r.x(), 800 - 100 / std::tan(60 * M_PI / 180), 1e-6);
  EXPECT_NEAR(r.y(), 500, 1e-6);
  // A reverse fault moves it the other way.
  Structure rs = s;
  rs.type = StructureType::ReverseFault;
  FaultDisplacement reverse(rs, map, solveFaultSurface(rs, map), 100);
  EXPECT_NEAR(reverse.restore(Point3(800, 500, -300)).z(), -400, 1e-6);
  EXPECT_DOUBLE_EQ(normal.taper(Point3(800, 500, 0)), 1.0); // both ends on the map's edge
}

TEST(FaultDisplacement, TapersTowardATipInsideTheMap)
{
  const MapFrame map = frame();
  const Structure s = normalFault({ { 500, -10 }, { 500, 600 } }, 60, Side::Right); // tip at y = 600
  FaultDisplacement f(s, map, solveFaultSurface(s, map), 100);
  EXPECT_DOUBLE_EQ(f.taper(Point3(700, 100, -50)), 1.0);
  EXPECT_DOUBLE_EQ(f.taper(Point3(700, 650, -50)), 0.0); // beyond the tip
  EXPECT_DOUBLE_EQ(f.taper(Point3(700, 600, -50)), 0.0); // at the tip
  // Smooth and monotone over the last quarter (length 610: from y = 447.5).
  double previous = 1.0;
  for (double y = 440; y <= 600; y += 10)
  {
    const double t = f.taper(Point3(700, y, -50));
    EXPECT_LE(t, previous + 1e-12);
    previous = t;
  }
  const double half = f.taper(Point3(700, 600 - 0.5 * 0.25 * 610, -50));
  EXPECT_NEAR(half, 0.5, 1e-9);
  EXPECT_NEAR(f.restore(Point3(700, 650, -300)).z(), -300, 1e-12);
}

namespace
{
/// A listric fault: x = 500 + d cot 70 + d^2 / 800 at depth d = -z
/// (steepening upwards, 70 degrees at the surface, 846 m east at the base).
double listricX(double z)
{
  const double d = -z;
  return 500 + d / std::tan(70 * M_PI / 180) + d * d / 800;
}

/// Where the fault function crosses 0 along x at (y, z), by bisection
/// between x = 300 and 1000 (the footwall west, negative).
double crossingX(const Hbrbf& f, double y, double z)
{
  double lo = 300, hi = 1000;
  EXPECT_LT(f.value(Point3(lo, y, z)), 0.0) << y << " " << z;
  EXPECT_GT(f.value(Point3(hi, y, z)), 0.0) << y << " " << z;
  for (int k = 0; k < 60; ++k)
  {
    const double mid = 0.5 * (lo + hi);
    (f.value(Point3(mid, y, z)) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}

TEST(FaultSurface, SurfacePointsBendItAwayFromThePlane)
{
  // Points picked on a listric fault between y = 300 and 700, every 50 m
  // and every 50 m of depth, and the plane a table's fit would give it
  // (the trace at x = 500, 60 degrees: 114 m west of the fault at the
  // base). The surface follows the points to within 5 m (their smooth fit,
  // a quadric off their plane, which a listric fault nearly is), between
  // them too, with
  // the hanging wall east; beyond them (more than twice the constraints'
  // spacing, 141 m, away along the plane) it is the plane again.
  const MapFrame map = frame();
  Structure fault = normalFault({ { 500, -50 }, { 500, 1050 } }, 60, Side::Right);
  const Hbrbf plane = solveFaultSurface(fault, map);
  for (double y = 300; y <= 700; y += 50)
    for (double z = 0; z >= -400; z -= 50)
      fault.surfacePoints.push_back(Point3(listricX(z), y, z));
  EXPECT_GT(std::abs(crossingX(plane, 500, -400) - listricX(-400)), 100.0);

  HbrbfReport report;
  const Hbrbf bent = solveFaultSurface(fault, map, 0, &report);
  for (const Point3& p : fault.surfacePoints)
    EXPECT_NEAR(crossingX(bent, p.y(), p.z()), p.x(), 5.0) << p.transpose();
  // Between the points.
  for (double y : { 325.0, 475.0, 675.0 })
    for (double z : { -25.0, -175.0, -375.0 })
      EXPECT_NEAR(crossingX(bent, y, z), listricX(z), 5.0) << y << " " << z;
  // The hanging wall east of it.
  EXPECT_GT(bent.value(Point3(listricX(-200) + 20, 500, -200)), 0.0);
  EXPECT_LT(bent.value(Point3(listricX(-200) - 20, 500, -200)), 0.0);
  // Beyond the points, the plane: near the map's south and north edges the
  // surface at the base lies nearer the plane's 731 m than the points' 846.
  const double planeAtBase = 500 + 400 / std::tan(60 * M_PI / 180);
  for (double y : { 20.0, 980.0 })
  {
    const double x = crossingX(bent, y, -400);
    EXPECT_LT(std::abs(x - planeAtBase), std::abs(x - listricX(-400))) << y << ": " << x;
  }
}

TEST(FaultSurface, ScatteredPicksGiveASmoothSurface)
{
  // Picks on a plane dipping 60 degrees east, scattered by up to 30 m about
  // it (seismic picks of a fault, as Claudius' are by 21 m root mean
  // square): the surface keeps within half the scatter of the plane, and every
  // vertical line through the picks' footprint crosses it once. (Through
  // each pick it folded.)
  const MapFrame map = frame();
  Structure fault = normalFault({ { 500, -50 }, { 500, 1050 } }, 60, Side::Right);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> scatter(-30.0, 30.0);
  const Eigen::Vector3d n = faultNormal({ 0, 1 }, Side::Right, 60);
  for (double y = 300; y <= 700; y += 40)
    for (double z = -20; z >= -380; z -= 40)
      fault.surfacePoints.push_back(Point3(500 - z / std::tan(M_PI / 3), y, z) + scatter(rng) * n);
  const Hbrbf f = solveFaultSurface(fault, map);
  for (double y = 300; y <= 700; y += 25)
    for (double z = -30; z >= -370; z -= 20)
      EXPECT_NEAR(crossingX(f, y, z), 500 - z / std::tan(M_PI / 3), 15.0 / std::sin(M_PI / 3)) << y << " " << z;
  for (double y = 300; y <= 700; y += 25)
    for (double x = 520; x <= 700; x += 20)
    {
      int changes = 0;
      double previous = f.value(Point3(x, y, 0));
      for (double z = -4; z >= -400; z -= 4)
      {
        const double v = f.value(Point3(x, y, z));
        changes += (v < 0) != (previous < 0);
        previous = v;
      }
      EXPECT_EQ(changes, 1) << x << " " << y;
    }
}
