// Throws that change with depth: the profile's throw at a point's depth
// restores it, the throws measured on horizons across a fault are the ones
// the data were made with, and a GemPy import of a growth fault writes them
// as the fault's throw profile. A fault known by points ends where the
// horizons it offsets contradict it.
#include "FaultDisplacement.h"
#include "FaultExtent.h"
#include "FaultSurface.h"
#include "FaultThrows.h"
#include "GempyImport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

using namespace geosketch;

namespace
{
// A fault striking north through x = 500 at z = 0, dipping 60 degrees to
// the east (its upward normal leans east: the hanging wall is east of it).
const double Dip = 60.0 * M_PI / 180.0;
const Eigen::Vector3d Normal(std::sin(Dip), 0.0, std::cos(Dip));
const Point3 Centre(500.0, 500.0, 0.0);

/// The throw (vertical separation of a horizon's two cutoffs on the fault)
/// of horizons dipping 2% east whose hanging wall was lowered by `offset`
/// at each map point: the cutoffs meet the fault at depths z with
/// z = z0 + 0.02 x, x = 500 - z / tan(dip), and z0 - offset for the hanging
/// wall, so they lie offset / (1 + 0.02 / tan(dip)) apart.
double cutoffSeparation(double offset)
{
  return offset / (1.0 + 0.02 / std::tan(Dip));
}

/// Horizons at depths `depths` dipping gently east (2%) over 1000 x 1000,
/// the hanging wall's lowered by `throws` (same order), about `count`
/// points each: a footwall point where the horizon lies below the fault, a
/// hanging-wall one where the lowered horizon lies above it (none between:
/// the fault's heave).
std::vector<ContactObservation> offsetHorizons(const std::vector<double>& depths, const std::vector<double>& throws,
  int count, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::vector<ContactObservation> out;
  for (std::size_t h = 0; h < depths.size(); ++h)
    for (int i = 0; i < count; ++i)
    {
      const double x = u(rng), y = u(rng);
      const Point3 footwall(x, y, depths[h] + 0.02 * x), hangingWall(x, y, footwall.z() - throws[h]);
      if (Normal.dot(footwall - Centre) < 0)
        out.push_back({ footwall, "R" + std::to_string(h) });
      else if (Normal.dot(hangingWall - Centre) > 0)
        out.push_back({ hangingWall, "R" + std::to_string(h) });
    }
  return out;
}
}

TEST(FaultThrows, ProfileThrowAtEachDepth)
{
  MapFrame map;
  map.bounds = { 0, 0, 1000, 1000 };
  map.top = 0, map.bottom = -1000;
  Structure st;
  st.type = StructureType::NormalFault;
  st.trace = { Point2(500, 0), Point2(500, 1000) };
  st.dip = 60;
  st.hangingWall = Side::Right; // east of a trace drawn north
  const std::vector<std::array<double, 2>> profile{ { -800.0, 60.0 }, { -400.0, 20.0 }, { -100.0, 0.0 } };
  const FaultDisplacement fault(st, map, solveFaultSurface(st, map), 10.0, profile);
  EXPECT_EQ(fault.throwValue(), 60.0); // the largest
  EXPECT_EQ(fault.throwAt(-900.0), 60.0);
  EXPECT_EQ(fault.throwAt(-800.0), 60.0);
  EXPECT_DOUBLE_EQ(fault.throwAt(-600.0), 40.0);
  EXPECT_DOUBLE_EQ(fault.throwAt(-250.0), 10.0);
  EXPECT_EQ(fault.throwAt(-50.0), 0.0);
  // A hanging-wall point is carried up the dip by its depth's throw; a
  // footwall point stays.
  for (const double z : { -700.0, -400.0, -250.0 })
  {
    // (The fault lies at x = 500 - z / tan 60 at depth z.)
    const double x = 500.0 - z / std::tan(Dip);
    const Point3 east(x + 50.0, 500.0, z), west(x - 50.0, 500.0, z);
    EXPECT_NEAR(fault.restore(east).z() - z, fault.throwAt(z), 1e-9);
    EXPECT_EQ(fault.restore(west), west);
  }
  // Without a profile, the throw everywhere.
  const FaultDisplacement constant(st, map, solveFaultSurface(st, map), 10.0);
  EXPECT_EQ(constant.throwAt(-900.0), 10.0);
  EXPECT_NEAR(constant.restore(Point3(990.0, 500.0, -700.0)).z(), -690.0, 1e-9);
}

TEST(FaultThrows, MeasuredOnEachHorizonAcrossTheFault)
{
  std::mt19937 rng(9);
  MapDocument doc;
  doc.map.top = 0, doc.map.bottom = -1000;
  const std::vector<double> depths{ -200.0, -450.0, -700.0 }, throws{ 3.0, 25.0, 70.0 };
  doc.contactObservations = offsetHorizons(depths, throws, 3000, rng);
  // A horizon of ten points: too few near the fault to be measured.
  for (int i = 0; i < 10; ++i)
    doc.contactObservations.push_back({ Point3(100.0 * i, 300.0, -900.0), "Sparse" });
  const std::vector<Point3> faultPoints{ Point3(500 + 200 / std::tan(Dip), 200, -200),
    Point3(500 + 600 / std::tan(Dip), 800, -600) };
  const std::vector<HorizonThrow> measured = measureFaultThrows(doc, Centre, -Normal, faultPoints);
  ASSERT_EQ(measured.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
  {
    const HorizonThrow& h = measured[k];
    const std::size_t horizon = 2 - k; // (by increasing z: the deepest first)
    EXPECT_EQ(h.rock, "R" + std::to_string(horizon));
    EXPECT_NEAR(h.measured, cutoffSeparation(throws[horizon]), 0.05) << h.rock;
    EXPECT_GE(h.hangingWallPoints, 8u);
    EXPECT_GE(h.footwallPoints, 8u);
    // The hanging wall's cutoff on the fault, at the middle of the
    // fault points' stretch (y = 500 there; x where the plane meets it).
    const double x = 500.0 - Normal.z() / Normal.x() * (h.z - 0.0);
    EXPECT_NEAR(h.z, depths[horizon] - throws[horizon] + 0.02 * x, 0.05) << h.rock;
  }
  // A reverse fault measures negative.
  MapDocument reversed;
  reversed.map = doc.map;
  reversed.contactObservations = offsetHorizons(depths, { -3.0, -25.0, -70.0 }, 3000, rng);
  const std::vector<HorizonThrow> up = measureFaultThrows(reversed, Centre, Normal, {});
  ASSERT_EQ(up.size(), 3u);
  EXPECT_NEAR(up[0].measured, cutoffSeparation(-70.0), 0.05);
  EXPECT_NEAR(up[2].measured, cutoffSeparation(-3.0), 0.05);
}

TEST(FaultThrows, GempyImportOfAGrowthFaultWritesItsProfile)
{
  std::mt19937 rng(21);
  const std::vector<double> depths{ -200.0, -450.0, -700.0 }, throws{ 3.0, 25.0, 70.0 };
  const std::vector<ContactObservation> horizons = offsetHorizons(depths, throws, 1500, rng);
  const auto folder = std::filesystem::temp_directory_path() / ("geosketch-fault-throws-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  {
    std::ofstream points(folder / "points.csv"), orientations(folder / "orientations.csv");
    points << "X,Y,Z,formation\n";
    const char* names[] = { "Top", "Middle", "Deep" }; // R0, R1, R2
    for (const ContactObservation& o : horizons)
      points << o.position.x() << "," << o.position.y() << "," << o.position.z() << ","
             << names[o.rock.back() - '0'] << "\n";
    for (int i = 0; i < 12; ++i)
    {
      const double z = -80.0 * i;
      points << 500 - z / std::tan(Dip) << "," << 80.0 * i + 40 << "," << z << ",F\n";
    }
    orientations << "X,Y,Z,G_x,G_y,G_z,formation\n500,500,-100,0.02,0,1,Top\n"
                 << 500 + 300 / std::tan(Dip) << ",500,-300," << Normal.x() << ",0," << Normal.z() << ",F\n";
  }
  GempyImportOptions options;
  options.column = "Deep,Middle,Top";
  options.faults = { "F" };
  options.bounds = std::array<double, 6>{ 0, 0, -1000, 1000, 1000, 0 };
  std::vector<std::string> warnings;
  const MapDocument doc = importGempy((folder / "points.csv").string(), (folder / "orientations.csv").string(), options, &warnings);
  std::filesystem::remove_all(folder);
  ASSERT_EQ(doc.structures.size(), 1u);
  const Structure& st = doc.structures[0];
  EXPECT_EQ(st.type, StructureType::NormalFault);
  ASSERT_EQ(st.throwProfile.size(), 3u);
  EXPECT_NEAR(st.throwProfile[0][1], cutoffSeparation(70.0), 0.05);
  EXPECT_NEAR(st.throwProfile[1][1], cutoffSeparation(25.0), 0.05);
  EXPECT_NEAR(st.throwProfile[2][1], cutoffSeparation(3.0), 0.05);
  EXPECT_NEAR(st.throwValue.value_or(0), st.throwProfile[0][1], 1e-12);
  bool reported = false;
  for (const std::string& w : warnings)
    reported = reported || (w.find("fault \"F\"") != std::string::npos && w.find("taken with depth") != std::string::npos &&
                             w.find("Deep") != std::string::npos);
  EXPECT_TRUE(reported);
  // Its 12 points kept on the fault, and said so.
  ASSERT_EQ(st.surfacePoints.size(), 12u);
  EXPECT_NEAR(st.surfacePoints[3].z(), -240.0, 1e-9);
  EXPECT_NEAR(st.surfacePoints[3].x(), 500 + 240 / std::tan(Dip), 1e-3); // (as the table writes it)
  bool pointsReported = false;
  for (const std::string& w : warnings)
    pointsReported = pointsReported || w.find("its surface fitted to its 12 points") != std::string::npos;
  EXPECT_TRUE(pointsReported);
}

TEST(FaultThrows, ARoughHorizonMeasuresAlikeDenseOrSparse)
{
  // Horizons with relief (25 m bumps some 900 m across, the same on both
  // walls before the fault lowered the hanging wall by 70 m at depth and
  // by a few metres up), picked at 6,000 points, then every 30th of them.
  // The throw is measured over the same ground (half the fault points'
  // stretch) at either density, and agrees within some 10 m; the
  // relief near the fault biases it either way by less than its height;
  // and the deep horizon's throw decides the sense, not the shallow
  // ones' few metres of the other sign.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  const std::vector<double> depths{ -200.0, -450.0, -700.0 }, throws{ -2.0, -1.0, 70.0 };
  std::vector<ContactObservation> dense;
  for (std::size_t h = 0; h < depths.size(); ++h)
    for (int i = 0; i < 6000; ++i)
    {
      const double x = u(rng), y = u(rng);
      const double relief = 25.0 * std::sin(2 * M_PI * x / 900.0 + h) * std::cos(2 * M_PI * y / 1100.0);
      const Point3 footwall(x, y, depths[h] + 0.02 * x + relief), hangingWall(x, y, footwall.z() - throws[h]);
      if (Normal.dot(footwall - Centre) < 0)
        dense.push_back({ footwall, "R" + std::to_string(h) });
      else if (Normal.dot(hangingWall - Centre) > 0)
        dense.push_back({ hangingWall, "R" + std::to_string(h) });
    }
  const std::vector<Point3> faultPoints{ Point3(500 + 100 / std::tan(Dip), 100, -100),
    Point3(500 + 800 / std::tan(Dip), 900, -800) };
  // And a horizon folded beside the fault on one wall (200 m waves on the
  // hanging wall only): one set of slopes does not fit it (a misfit of a
  // tenth of the model's height, though its many picks pin the fit's
  // throw to a few metres), and it is not measured.
  for (int i = 0; i < 6000; ++i)
  {
    const double x = u(rng), y = u(rng);
    const Point3 footwall(x, y, -320.0 + 0.02 * x);
    const Point3 hangingWall(x, y, -340.0 + 200.0 * std::sin(2 * M_PI * y / 700.0) * std::sin(2 * M_PI * x / 500.0));
    if (Normal.dot(footwall - Centre) < 0)
      dense.push_back({ footwall, "Folded" });
    else if (Normal.dot(hangingWall - Centre) > 0)
      dense.push_back({ hangingWall, "Folded" });
  }
  MapDocument all, sparse;
  all.map.top = sparse.map.top = 0;
  all.map.bottom = sparse.map.bottom = -1000;
  all.contactObservations = dense;
  for (std::size_t i = 0; i < dense.size(); i += 30)
    sparse.contactObservations.push_back(dense[i]);
  const std::vector<HorizonThrow> a = measureFaultThrows(all, Centre, Normal, faultPoints);
  const std::vector<HorizonThrow> b = measureFaultThrows(sparse, Centre, Normal, faultPoints);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
  {
    const std::size_t horizon = 2 - k; // (the deepest first)
    ASSERT_EQ(a[k].rock, "R" + std::to_string(horizon));
    ASSERT_EQ(b[k].rock, a[k].rock);
    EXPECT_NEAR(b[k].measured, a[k].measured, 12.0) << a[k].rock << ": sparse and dense";
    EXPECT_NEAR(a[k].measured, cutoffSeparation(throws[horizon]), 25.0) << a[k].rock;
    EXPECT_EQ(a[k].band, b[k].band) << "the same ground at either density";
    EXPECT_GT(a[k].error, 0.0);
    EXPECT_LT(a[k].error, b[k].error) << "more picks, a smaller error";
  }
  EXPECT_GT(a[0].measured, 40.0);
}

namespace
{
/// Horizons at `depths` dipping 2% east over 1000 x 1000, about `count`
/// points each, offset by the fault above by `offset(y)` (the hanging wall
/// lowered; negative: raised).
template <class Offset>
std::vector<ContactObservation> horizonsOffsetAlongStrike(
  const std::vector<double>& depths, Offset offset, int count, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::vector<ContactObservation> out;
  for (std::size_t h = 0; h < depths.size(); ++h)
    for (int i = 0; i < count; ++i)
    {
      const double x = u(rng), y = u(rng);
      const Point3 footwall(x, y, depths[h] + 0.02 * x), hangingWall(x, y, footwall.z() - offset(y));
      if (Normal.dot(footwall - Centre) < 0)
        out.push_back({ footwall, "R" + std::to_string(h) });
      else if (Normal.dot(hangingWall - Centre) > 0)
        out.push_back({ hangingWall, "R" + std::to_string(h) });
    }
  return out;
}

/// The fault's points over y = 0-400 (its southern part), on its plane.
std::vector<Point3> southernFaultPoints()
{
  std::vector<Point3> points;
  for (int i = 0; i <= 8; ++i)
    for (const double z : { -100.0, -450.0, -800.0 })
      points.emplace_back(500 - z / std::tan(Dip), 50.0 * i, z);
  return points;
}
}

TEST(FaultExtent, EndsWhereTheHorizonsItOffsetsContradictIt)
{
  // The fault lowers its hanging wall by 70 m as far as y = 600; north of
  // that the plane, followed on, has the "hanging wall" 60 m higher: no
  // normal fault does that, so the fault has ended at y = 600 (the windows
  // past its points, 200 m long, start at y = 400).
  std::mt19937 rng(31);
  MapDocument doc;
  doc.map.bounds = { 0, 0, 1000, 1000 };
  doc.map.top = 0, doc.map.bottom = -1000;
  doc.contactObservations =
    horizonsOffsetAlongStrike({ -300.0, -600.0 }, [](double y) { return y < 600 ? 70.0 : -60.0; }, 4000, rng);
  const std::vector<Point3> points = southernFaultPoints();
  const FaultExtent e = measureFaultExtent(doc, Centre, Normal, points, { "R0", "R1" }, +1.0);
  ASSERT_TRUE(e.after.ends);
  EXPECT_NEAR(e.strike.y(), 1.0, 1e-12); // (north, for this normal)
  EXPECT_NEAR(Centre.y() + e.after.strike, 600.0, 1e-9);
  EXPECT_NEAR(e.after.beyond, 200.0, 1e-9);
  EXPECT_NEAR(e.after.contradiction.measured, cutoffSeparation(-60.0), 3.0);
  EXPECT_FALSE(e.before.ends) << "its points reach the map's southern edge";
  // Where the horizons go on showing its offset, it runs to the edge; so it
  // does where they say nothing (a few picks, none measured), and when
  // none of the horizons it offsets is given.
  MapDocument throughout = doc;
  throughout.contactObservations = horizonsOffsetAlongStrike({ -300.0, -600.0 }, [](double) { return 70.0; }, 4000, rng);
  EXPECT_FALSE(measureFaultExtent(throughout, Centre, Normal, points, { "R0", "R1" }, +1.0).after.ends);
  MapDocument sparse = doc;
  sparse.contactObservations.resize(40);
  EXPECT_FALSE(measureFaultExtent(sparse, Centre, Normal, points, { "R0", "R1" }, +1.0).after.ends);
  EXPECT_FALSE(measureFaultExtent(doc, Centre, Normal, points, {}, +1.0).after.ends);
  // A horizon the fault does not offset (its throw 0 there) says nothing
  // about where it ends.
  EXPECT_FALSE(measureFaultExtent(doc, Centre, Normal, points, { "Other" }, +1.0).after.ends);
  // Picked in the middle (y = 400-600; windows of 100 m), it ends on both
  // sides, where the offset turns at y = 200 and y = 800.
  std::vector<Point3> middle;
  for (const Point3& p : points)
    middle.emplace_back(p.x(), 400.0 + p.y() / 2.0, p.z());
  MapDocument both = doc;
  both.contactObservations = horizonsOffsetAlongStrike(
    { -300.0, -600.0 }, [](double y) { return y > 200 && y < 800 ? 70.0 : -60.0; }, 4000, rng);
  const FaultExtent m = measureFaultExtent(both, Centre, Normal, middle, { "R0", "R1" }, +1.0);
  ASSERT_TRUE(m.before.ends);
  ASSERT_TRUE(m.after.ends);
  EXPECT_NEAR(Centre.y() + m.before.strike, 200.0, 1e-9);
  EXPECT_NEAR(Centre.y() + m.after.strike, 800.0, 1e-9);
  EXPECT_NEAR(m.before.beyond, 200.0, 1e-9);
  // A reverse fault is contradicted by a lowered hanging wall.
  MapDocument reverse = doc;
  reverse.contactObservations =
    horizonsOffsetAlongStrike({ -300.0, -600.0 }, [](double y) { return y < 600 ? -70.0 : 60.0; }, 4000, rng);
  const FaultExtent r = measureFaultExtent(reverse, Centre, Normal, points, { "R0", "R1" }, -1.0);
  ASSERT_TRUE(r.after.ends);
  EXPECT_NEAR(Centre.y() + r.after.strike, 600.0, 1e-9);
}

TEST(FaultExtent, GempyImportEndsTheTraceAndSaysWhere)
{
  std::mt19937 rng(32);
  const std::vector<ContactObservation> horizons =
    horizonsOffsetAlongStrike({ -300.0, -600.0 }, [](double y) { return y < 600 ? 70.0 : -60.0; }, 2000, rng);
  const auto folder = std::filesystem::temp_directory_path() / ("geosketch-fault-extent-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  {
    std::ofstream table(folder / "points.csv"), orientations(folder / "orientations.csv");
    table << "X,Y,Z,formation\n";
    const char* names[] = { "Top", "Deep" }; // R0, R1
    for (const ContactObservation& o : horizons)
      table << o.position.x() << "," << o.position.y() << "," << o.position.z() << "," << names[o.rock.back() - '0']
            << "\n";
    for (const Point3& p : southernFaultPoints())
      table << p.x() << "," << p.y() << "," << p.z() << ",F\n";
    orientations << "X,Y,Z,G_x,G_y,G_z,formation\n500,500,-100,0.02,0,1,Top\n";
  }
  GempyImportOptions options;
  options.column = "Deep,Top";
  options.faults = { "F" };
  options.bounds = std::array<double, 6>{ 0, 0, -1000, 1000, 1000, 0 };
  std::vector<std::string> warnings;
  const MapDocument doc =
    importGempy((folder / "points.csv").string(), (folder / "orientations.csv").string(), options, &warnings);
  std::filesystem::remove_all(folder);
  ASSERT_EQ(doc.structures.size(), 1u);
  const Structure& st = doc.structures[0];
  ASSERT_EQ(st.trace.size(), 2u);
  // The trace, x = 500 on the map's top, from the southern edge to the tip.
  const double south = std::min(st.trace[0].y(), st.trace[1].y()), north = std::max(st.trace[0].y(), st.trace[1].y());
  EXPECT_NEAR(south, 0.0, 0.01); // (the table rounds to 6 digits)
  EXPECT_NEAR(north, 600.0, 0.01);
  EXPECT_NEAR(st.trace[0].x(), 500.0, 0.01);
  bool reported = false;
  for (const std::string& w : warnings)
    reported = reported || (w.find("fault \"F\"") != std::string::npos && w.find("so it ends there") != std::string::npos &&
                             w.find("tapers to 0") != std::string::npos);
  EXPECT_TRUE(reported);
  // Restored: a hanging-wall point moves by the throw where the fault is
  // whole (its points' stretch), and nothing moves beyond the tip.
  ASSERT_TRUE(st.throwValue.has_value());
  const FaultDisplacement fault(st, doc.map, solveFaultSurface(st, doc.map), *st.throwValue, st.throwProfile);
  const double z = -500.0, x = 500.0 - z / std::tan(Dip) + 60.0; // (60 m into the hanging wall)
  EXPECT_NEAR(fault.restore(Point3(x, 150.0, z)).z() - z, fault.throwAt(z), 1.0);
  EXPECT_GT(fault.throwAt(z), 50.0);
  EXPECT_EQ(fault.restore(Point3(x, 800.0, z)), Point3(x, 800.0, z));
}
