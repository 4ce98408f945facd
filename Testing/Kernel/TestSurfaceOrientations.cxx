// Orientations of dense surfaces (SurfaceOrientations.h): the local planes
// of many contact points, turned by the column, each fault's walls apart.
#include "SurfaceOrientations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace geosketch;

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// A horizon z = base + slope * x (dipping towards -x when slope > 0),
/// sampled at jittered grid points over 2 km square, `step` apart.
void addHorizon(MapDocument& doc, const std::string& rock, double base, double slope, double step, std::mt19937& random,
  double offsetBeyond = 0, double faultX = 1e30)
{
  std::uniform_real_distribution<double> jitter(-0.3 * step, 0.3 * step);
  for (double x = 0; x <= 2000; x += step)
    for (double y = 0; y <= 2000; y += step)
    {
      const double px = x + jitter(random), py = y + jitter(random);
      doc.contactObservations.push_back({ Point3(px, py, base + slope * px + (px > faultX ? offsetBeyond : 0.0)), rock });
    }
}

MapDocument columnOf(const std::vector<std::string>& rocks)
{
  MapDocument doc;
  ColumnSeries s;
  s.series = "series1";
  s.rocks = rocks;
  doc.column.push_back(s);
  return doc;
}

/// The angle (degrees) between an orientation's normal (to the younger
/// side) and n.
double angleTo(const OrientationObservation& o, const Eigen::Vector3d& n)
{
  const double d = o.dip * Pi / 180, a = o.dipDirection * Pi / 180;
  const Eigen::Vector3d g(std::sin(d) * std::sin(a), std::sin(d) * std::cos(a), std::cos(d));
  return std::acos(std::clamp(g.dot(n.normalized()), -1.0, 1.0)) * 180 / Pi;
}
}

TEST(SurfaceOrientations, DenseHorizonsGiveTheirPlanesTurnedTowardsTheYoungerRocks)
{
  std::mt19937 random(3);
  MapDocument doc = columnOf({ "basement", "Old", "Young" });
  const double slope = std::tan(20 * Pi / 180);
  addHorizon(doc, "Old", -1000, slope, 40, random);
  addHorizon(doc, "Young", -600, slope, 40, random);
  const auto reports = addSurfaceOrientations(doc);
  ASSERT_EQ(reports.size(), 2u);
  const Eigen::Vector3d up(-slope, 0, 1); // the planes' normal, to the younger side (above)
  for (const auto& r : reports)
  {
    EXPECT_GT(r.added, 20u) << r.rock;
    EXPECT_EQ(r.added, r.byYounger + r.byOlder + r.upwards);
  }
  // Old is turned by Young above it, Young (the youngest) away from Old.
  EXPECT_EQ(reports[0].rock, "Old");
  EXPECT_EQ(reports[0].byYounger, reports[0].added);
  EXPECT_EQ(reports[1].byOlder, reports[1].added);
  ASSERT_FALSE(doc.orientationObservations.empty());
  for (const auto& o : doc.orientationObservations)
    EXPECT_LT(angleTo(o, up), 2.0) << o.rock << " at " << o.position.transpose();
}

TEST(SurfaceOrientations, OverturnedOrderTurnsTheNormalsDown)
{
  // The younger horizon below the older: the beds are overturned, and the
  // normals point down to it.
  std::mt19937 random(4);
  MapDocument doc = columnOf({ "basement", "Old", "Young" });
  addHorizon(doc, "Old", -600, 0.0, 40, random);
  addHorizon(doc, "Young", -1000, 0.0, 40, random);
  addSurfaceOrientations(doc);
  ASSERT_FALSE(doc.orientationObservations.empty());
  for (const auto& o : doc.orientationObservations)
    EXPECT_GT(o.dip, 178.0) << o.rock;
}

TEST(SurfaceOrientations, SparseSurfacesAreLeftAlone)
{
  std::mt19937 random(5);
  MapDocument doc = columnOf({ "basement", "Old" });
  addHorizon(doc, "Old", -1000, 0.1, 250, random); // 81 points (GemPy's sparse models give at most 57)
  EXPECT_TRUE(addSurfaceOrientations(doc).empty());
  EXPECT_TRUE(doc.orientationObservations.empty());
  // 121 points (a horizon picked every 30th pick) are a dense surface.
  MapDocument picked = columnOf({ "basement", "Old" });
  addHorizon(picked, "Old", -1000, 0.1, 200, random);
  EXPECT_FALSE(addSurfaceOrientations(picked).empty());
}

TEST(SurfaceOrientations, AFaultsWallsAreFittedApart)
{
  // A flat horizon thrown 150 m down beyond x = 1000: a plane fitted across
  // the fault would tilt by tens of degrees there; fitted wall by wall, every
  // normal stays vertical.
  std::mt19937 random(6);
  MapDocument doc = columnOf({ "basement", "Old", "Young" });
  addHorizon(doc, "Old", -1000, 0.0, 40, random, -150, 1000);
  addHorizon(doc, "Young", -600, 0.0, 40, random, -150, 1000);
  const std::vector<std::pair<Point3, Eigen::Vector3d>> faults = { { Point3(1000, 0, 0), Eigen::Vector3d(1, 0, 0) } };
  MapDocument across = doc;
  addSurfaceOrientations(doc, faults);
  ASSERT_FALSE(doc.orientationObservations.empty());
  for (const auto& o : doc.orientationObservations)
    EXPECT_LT(o.dip, 2.0) << o.rock << " at " << o.position.transpose();
  addSurfaceOrientations(across);
  double steepest = 0;
  for (const auto& o : across.orientationObservations)
    steepest = std::max(steepest, o.dip);
  EXPECT_GT(steepest, 10.0) << "(the fault's planes are what keeps the walls apart)";
}
