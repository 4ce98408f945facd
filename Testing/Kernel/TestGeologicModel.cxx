// The geologic model against answers worked out by hand: a planar dip is a
// plane; folds, domes and basins keep the oldest or youngest rock in their
// core; an unconformity truncates the older series; faults shift a contact
// by their throw on the hanging wall only; bad data are reported by name
// while the rest of the model is built.
#include "MapDocumentIO.h"
#include "ModelProbes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geosketch;
using namespace geosketch::testing;

namespace
{
const double Tan30 = std::tan(30.0 * 3.14159265358979323846 / 180.0);

MapDocument parse(const std::string& text)
{
  return parseMapDocument(text, "test.json");
}

/// A N-S contact at x = 500 (A west, B east) dipping 30 degrees east, plus
/// whatever structures are appended.
std::string planarMap(const std::string& moreStructures = "", const std::string& legend = "")
{
  return R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},
    "rocks": [)" + (legend.empty() ? std::string(R"({"name": "A"}, {"name": "B"})") : legend) + R"(],
    "strokes": [{"pen": "contact", "rock": "B", "side": "right",
      "points": [[500, -50], [500, 1050]]}],
    "structures": [{"type": "dip-strike", "at": [300, 500], "dip": 30, "dip_direction": 90})" +
    moreStructures + "]}";
}

void expectBuilt(const BuiltModel& m)
{
  for (const auto& s : m.report.series)
    EXPECT_TRUE(s.built) << s.message;
  for (const auto& f : m.report.faults)
    EXPECT_TRUE(f.built) << f.message;
}

double boxSize(const GeologicModel& model)
{
  return (model.box().max - model.box().min).maxCoeff();
}
}

TEST(GeologicModel, PlanarDipReproducesThePlane)
{
  const auto m = buildModel(parse(planarMap()));
  expectBuilt(m);
  ASSERT_EQ(m.model.rockNames().size(), 2u);
  // The contact plane: through x = 500 on the surface, dipping 30 degrees east.
  const Eigen::Vector3d n(std::sin(30.0 * M_PI / 180), 0, std::cos(30.0 * M_PI / 180));
  for (double y : { 100.0, 500.0, 900.0 })
    for (double depth : { 50.0, 100.0, 250.0 })
    {
      const Point3 onPlane(500 + depth / Tan30, y, -depth);
      if (onPlane.x() > 1000 - 25)
        continue;
      EXPECT_EQ(rockName(m.model, onPlane + 20 * n), "B") << onPlane.transpose();
      EXPECT_EQ(rockName(m.model, onPlane - 20 * n), "A") << onPlane.transpose();
    }
  for (double x : { 520.0, 600.0, 800.0, 1000.0 })
    EXPECT_NEAR(baseElevation(m.model, x, 500, "B"), -(x - 500) * Tan30, 1e-6 * boxSize(m.model)) << x;
  // Contacts honoured to 1e-6 of the box.
  EXPECT_LE(m.report.series[0].solve.maxValueResidual, 1e-6 * boxSize(m.model));
}

TEST(GeologicModel, ThicknessFromTheLegendOrFromOutcropWidthAndDip)
{
  // Three rocks: A | B (x = 400) | C (x = 600), dipping 30 east. B's outcrop
  // is 200 wide: its true thickness is 200 sin 30 = 100.
  const std::string strokes = R"("strokes": [
      {"pen": "contact", "rock": "B", "side": "right", "points": [[400, -50], [400, 1050]]},
      {"pen": "contact", "rock": "C", "side": "right", "points": [[600, -50], [600, 1050]]}],
    "structures": [{"type": "dip-strike", "at": [500, 500], "dip": 30, "dip_direction": 90}]})";
  const std::string head = R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},)";
  {
    const auto m = buildModel(parse(head + R"("rocks": [{"name": "A"}, {"name": "B"}, {"name": "C"}],)" + strokes));
    expectBuilt(m);
    const auto& v = m.report.series[0].surfaceValues;
    ASSERT_EQ(v.size(), 3u);
    EXPECT_NEAR(v[2] - v[1], 100.0, 1e-6);
  }
  {
    // The legend's thickness wins: 150 (the map then is not planar).
    const auto m = buildModel(parse(head +
      R"("rocks": [{"name": "A"}, {"name": "B", "thickness": 150}, {"name": "C"}],)" + strokes));
    expectBuilt(m);
    const auto& v = m.report.series[0].surfaceValues;
    EXPECT_NEAR(v[2] - v[1], 150.0, 1e-9);
    EXPECT_LE(m.report.series[0].solve.maxValueResidual, 1e-6 * boxSize(m.model));
  }
}

TEST(GeologicModel, FoldsDomesAndBasinsKeepTheirCore)
{
  struct Case
  {
    const char* file;
    Point2 core;
    const char* rock; // at depth in the core (anticline, dome) or just below the surface (syncline, basin)
    double depth;
  };
  for (const Case& c : { Case{ "fig09-anticline.json", { 500, 500 }, "Dolomite", 350 },
         Case{ "fig09-dome.json", { 500, 500 }, "Dolomite", 350 },
         Case{ "fig09-syncline.json", { 500, 500 }, "Sandstone", 20 },
         Case{ "fig09-basin.json", { 500, 500 }, "Sandstone", 20 } })
  {
    const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + c.file));
    expectBuilt(m);
    EXPECT_EQ(rockName(m.model, Point3(c.core.x(), c.core.y(), -c.depth)), c.rock) << c.file;
    // The base of the second-oldest rock rises toward the core of an
    // anticline or a dome and sinks toward the core of a syncline or basin.
    const std::string probe = m.model.rockNames()[1];
    const bool up = std::string(c.rock) == m.model.rockNames()[0];
    const double nearer = baseElevation(m.model, c.core.x() + (up ? 250 : 0), c.core.y(), probe);
    const double farther = baseElevation(m.model, c.core.x() + (up ? 450 : 300), c.core.y(), probe);
    if (up)
      EXPECT_GT(nearer, farther + 50) << c.file;
    else
      EXPECT_LT(nearer, farther - 50) << c.file;
  }
}

TEST(GeologicModel, UnconformityTruncatesTheOlderSeries)
{
  // Field data only: the older series A < B with the base of B on the plane
  // z = -300 + 0.5 x; the younger series U on the flat erosion surface z = -50.
  std::string contacts, sep;
  for (double x : { 0.0, 200.0, 400.0, 600.0, 800.0, 1000.0 })
    for (double y : { 0.0, 500.0, 1000.0 })
    {
      const double z = -300 + 0.5 * x;
      if (z < -50)
        contacts += sep + "[" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) + ",\"B\"]", sep = ",";
      contacts += sep + "[" + std::to_string(x) + "," + std::to_string(y) + ",-50,\"U\"]";
    }
  const double dip = std::atan(0.5) * 180 / M_PI;
  const auto m = buildModel(parse(R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},
    "column": [{"series": "old", "rocks": ["A", "B"]}, {"series": "young", "rocks": ["U"], "overlies": "old"}],
    "observations": {"contacts": [)" + contacts + R"(],
      "orientations": [[100, 500, -250, )" + std::to_string(dip) + R"(, 270, "B"], [500, 500, -50, 0, 0, "U"]]}})"));
  expectBuilt(m);
  ASSERT_EQ(m.interpretation.series.size(), 2u);
  for (double x = 0; x <= 1000; x += 50)
    for (double z = -395; z <= 0; z += 15)
    {
      const double zB = -300 + 0.5 * x;
      const std::string expected = z >= -50 ? "U" : (z >= zB ? "B" : "A");
      if (std::abs(z + 50) < 1 || std::abs(z - zB) < 1)
        continue;
      EXPECT_EQ(rockName(m.model, Point3(x, 300, z)), expected) << x << " " << z;
    }
}

TEST(GeologicModel, NormalAndReverseFaultsShiftTheHangingWallByTheThrow)
{
  for (const char* type : { "normal-fault", "reverse-fault" })
  {
    // An E-W fault through y = 500 dipping 60 degrees north (hanging wall
    // north: left of the west-to-east trace), throw 50.
    const auto m = buildModel(parse(planarMap(std::string(R"(, {"type": ")") + type +
      R"(", "trace": [[-10, 500], [1010, 500]], "dip": 60, "hanging_wall": "left", "throw": 50})")));
    expectBuilt(m);
    const double sign = std::string(type) == "normal-fault" ? -1.0 : 1.0;
    for (double x : { 600.0, 700.0, 900.0 })
    {
      const double z0 = -(x - 500) * Tan30;
      // Footwall (south, and under the fault): unchanged.
      EXPECT_NEAR(baseElevation(m.model, x, 200, "B"), z0, 1e-3) << type << " " << x;
      // Hanging wall: moved by the throw. The bed strikes N-S, so moving
      // along the fault's dip (north-south) does not change it otherwise.
      EXPECT_NEAR(baseElevation(m.model, x, 900, "B"), z0 + sign * 50, 1e-3) << type << " " << x;
    }
  }
}

TEST(GeologicModel, ThrowTapersToZeroAtATipInsideTheMap)
{
  // The trace ends at x = 500 inside the map: east of it nothing moves.
  const auto m = buildModel(parse(planarMap(R"(, {"type": "normal-fault",
    "trace": [[-10, 500], [500, 500]], "dip": 60, "hanging_wall": "left", "throw": 50})")));
  expectBuilt(m);
  const double x = 700, z0 = -(x - 500) * Tan30;
  EXPECT_NEAR(baseElevation(m.model, x, 900, "B"), z0, 1e-3); // beyond the tip
  // Before the taper (the first three quarters of the trace) the full throw.
  const auto& fault = m.model.faults().at(0);
  EXPECT_DOUBLE_EQ(fault.taper(Point3(100, 600, 0)), 1.0);
  EXPECT_DOUBLE_EQ(fault.taper(Point3(600, 600, 0)), 0.0);
  const double mid = fault.taper(Point3(440, 600, 0));
  EXPECT_GT(mid, 0.0);
  EXPECT_LT(mid, 1.0);
}

TEST(GeologicModel, BundledMapsAgreeWithTheInterpretation)
{
  // Every ordered series of the figure maps is built: the age order read
  // from the field agrees with the interpretation's, and the contacts are
  // honoured to 1e-6 of the box.
  for (const char* file : { "fig09-anticline.json", "fig09-basin.json", "fig09-dome.json", "fig09-syncline.json",
         "fig10-normal-fault.json", "fig10-reverse-fault.json", "fig11-unconformity-step3.json",
         "fig12-plunging-syncline-w.json", "fig12-plunging-w.json", "fig13-plunging-v.json", "fig14-complex.json" })
  {
    const auto m = buildModel(readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/" + file));
    EXPECT_TRUE(m.report.errors.empty()) << file << ": " << (m.report.errors.empty() ? "" : m.report.errors[0]);
    for (const auto& s : m.report.series)
    {
      EXPECT_TRUE(s.built) << file << ": " << s.message;
      EXPECT_LE(s.solve.maxValueResidual, 1e-6 * boxSize(m.model)) << file;
      // The surfaces rise with age, as the interpretation orders the rocks.
      for (std::size_t a = 2; a < s.surfaceValues.size(); ++a)
        EXPECT_GT(s.surfaceValues[a], s.surfaceValues[a - 1]) << file;
    }
    // On the map surface every point lies in the rock the sketch shows.
    int agree = 0, total = 0;
    for (double x = 25; x < 1000; x += 50)
      for (double y = 25; y < 1000; y += 50)
      {
        const auto here = m.interpretation.graph->locate(Point2(x, y));
        if (!here)
          continue;
        ++total;
        agree += rockName(m.model, Point3(x, y, -0.01)) == here->rock;
      }
    if (m.document.structures.end() == std::find_if(m.document.structures.begin(), m.document.structures.end(),
                                          [](const Structure& s) { return isFault(s.type); }))
      EXPECT_GE(agree, total * 97 / 100) << file << ": " << agree << "/" << total;
  }
}

TEST(GeologicModel, SeriesWithoutOrientationIsNamedAndTheRestBuilt)
{
  // The younger series has contacts but no orientation and no thickness.
  const auto m = buildModel(parse(R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},
    "column": [{"series": "old", "rocks": ["A", "B"]}, {"series": "young", "rocks": ["U", "V"], "overlies": "old"}],
    "observations": {"contacts": [[0, 0, -200, "B"], [1000, 0, -200, "B"], [0, 1000, -200, "B"],
        [0, 0, -50, "U"], [1000, 0, -60, "U"], [0, 1000, -55, "U"], [0, 0, -20, "V"], [1000, 0, -30, "V"]],
      "orientations": [[500, 500, -200, 0, 0, "B"]]}})"));
  ASSERT_EQ(m.report.series.size(), 2u);
  EXPECT_TRUE(m.report.series[0].built);
  EXPECT_FALSE(m.report.series[1].built);
  EXPECT_NE(m.report.series[1].message.find("series 1 (U, V)"), std::string::npos) << m.report.series[1].message;
  EXPECT_NE(m.report.series[1].message.find("no orientation"), std::string::npos) << m.report.series[1].message;
  // The older series fills the model.
  EXPECT_EQ(rockName(m.model, Point3(500, 500, -10)), "B");
  EXPECT_EQ(rockName(m.model, Point3(500, 500, -300)), "A");
}

TEST(GeologicModel, FaultWithoutDipIsNamedAndTheRestBuilt)
{
  const auto m = buildModel(parse(planarMap(R"(, {"type": "normal-fault",
    "trace": [[-10, 500], [1010, 500]], "dip": 0, "hanging_wall": "left", "throw": 50})")));
  ASSERT_EQ(m.report.faults.size(), 1u);
  EXPECT_FALSE(m.report.faults[0].built);
  EXPECT_NE(m.report.faults[0].message.find("normal-fault (structure 1)"), std::string::npos)
    << m.report.faults[0].message;
  EXPECT_TRUE(m.report.series[0].built);
  EXPECT_TRUE(m.model.faults().empty());
  EXPECT_NEAR(baseElevation(m.model, 700, 900, "B"), -200 * Tan30, 1e-3);
}

TEST(GeologicModel, ContradictoryDataAreNamed)
{
  // The column makes B younger, but the bedding says A's side is younger.
  {
    const auto m = buildModel(parse(R"({"format": "geosketch-map/1",
      "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},
      "column": [{"series": "s", "rocks": ["A", "B", "C"]}],
      "observations": {"contacts": [[0, 0, -100, "B"], [1000, 0, -100, "B"], [0, 1000, -100, "B"],
          [0, 0, -300, "C"], [1000, 0, -300, "C"], [0, 1000, -300, "C"]],
        "orientations": [[500, 500, -200, 0, 0, "B"]]}})"));
    ASSERT_EQ(m.report.series.size(), 1u);
    EXPECT_FALSE(m.report.series[0].built);
    EXPECT_NE(m.report.series[0].message.find("series 0 (A, B, C)"), std::string::npos) << m.report.series[0].message;
    EXPECT_NE(m.report.series[0].message.find("base of C"), std::string::npos) << m.report.series[0].message;
    EXPECT_EQ(m.model.rockAt(Point3(500, 500, -200)), GeologicModel::Undecided);
  }
  // The same point on two surfaces: a singular system, named.
  {
    const auto m = buildModel(parse(R"({"format": "geosketch-map/1",
      "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},
      "column": [{"series": "s", "rocks": ["A", "B", "C"]}],
      "observations": {"contacts": [[0, 0, -100, "B"], [1000, 0, -100, "B"], [0, 1000, -100, "B"],
          [0, 0, -100, "C"], [1000, 0, -50, "C"]],
        "orientations": [[500, 500, -200, 0, 0, "B"]]}})"));
    EXPECT_FALSE(m.report.series[0].built);
    EXPECT_NE(m.report.series[0].message.find("series 0 (A, B, C)"), std::string::npos) << m.report.series[0].message;
  }
}
