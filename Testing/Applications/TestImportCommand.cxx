// `geosketch import gempy|loop` as a user runs it: a map document written
// atomically, and bad tables answered with exit 2 naming the file and line.
#include "CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace geosketch::clitest;

namespace
{
const std::string Peers = GEOSKETCH_SHARED_DIR "/data/peers/";

nlohmann::json readJson(const std::string& path)
{
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}
}

TEST(ImportCommand, HelpExitsZero)
{
  EXPECT_EQ(run("import --help").code, 0);
  EXPECT_EQ(run("import gempy --help").code, 0);
  EXPECT_EQ(run("import loop --help").code, 0);
}

TEST(ImportCommand, GempyFaultModelThenQuery)
{
  const std::string out = tempPath("model5.json");
  std::remove(out.c_str());
  const Outcome r = run("import gempy " + Peers + "model5_fault/model5_surface_points.csv " + Peers +
    "model5_fault/model5_orientations.csv --column rock1,rock2 --faults fault --bounds 0,0,0,1000,1000,1000 -o " +
    out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("inferred"), std::string::npos) << r.err;
  const auto doc = readJson(out);
  EXPECT_EQ(doc["format"], "geosketch-map/1");
  EXPECT_EQ(doc["map"]["base_rock"], "basement");
  ASSERT_EQ(doc["structures"].size(), 1u);
  EXPECT_EQ(doc["structures"][0]["type"], "normal-fault");
  EXPECT_NEAR(doc["structures"][0]["throw"].get<double>(), 400.0, 1.0);
  EXPECT_EQ(doc["observations"]["contacts"].size(), 16u);
  ASSERT_EQ(doc["column"].size(), 1u);
  EXPECT_EQ(doc["column"][0]["rocks"], nlohmann::json::array({ "basement", "rock1", "rock2" }));
  // West block: rock1 from 600; east block: from 200.
  const Outcome q = run("query " + out + " < " + writeTemp("m5.txt", "100 500 650\n100 500 550\n900 500 250\n900 500 150\n"));
  ASSERT_EQ(q.code, 0) << q.err;
  EXPECT_EQ(q.out, "rock1\nbasement\nrock1\nbasement\n");
}

TEST(ImportCommand, GempyUnconformityMakesTwoSeries)
{
  const std::string out = tempPath("model6.json");
  const Outcome r = run("import gempy " + Peers + "model6_unconformity/model6_surface_points.csv " + Peers +
    "model6_unconformity/model6_orientations.csv --column rock1,rock2/rock3 --basement Granite -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = readJson(out);
  ASSERT_EQ(doc["column"].size(), 2u);
  EXPECT_EQ(doc["column"][1]["rocks"], nlohmann::json::array({ "rock3" }));
  EXPECT_EQ(doc["column"][1]["overlies"], doc["column"][0]["series"]);
  EXPECT_EQ(doc["map"]["base_rock"], "Granite");
  // The bounds default to the data's extent.
  EXPECT_EQ(doc["map"]["bounds"], nlohmann::json::array({ 0.0, 200.0, 1000.0, 800.0 }));
  // GemPy's dip 315 at azimuth 90: 45 degrees toward the west.
  bool west = false;
  for (const auto& o : doc["observations"]["orientations"])
    west = west || (std::abs(o[3].get<double>() - 45.0) < 1e-9 && std::abs(o[4].get<double>() - 270.0) < 1e-9);
  EXPECT_TRUE(west);
}

TEST(ImportCommand, LoopHamersley)
{
  const std::string out = tempPath("hamersley.json");
  const Outcome r = run("import loop " + Peers + "loopstructural_geological_map --faults -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = readJson(out);
  EXPECT_EQ(doc["structures"].size(), 6u);
  EXPECT_EQ(doc["column"][0]["rocks"].size(), 13u); // 12 units and the basement
  EXPECT_EQ(doc["column"][0]["rocks"].back(), "Turee_Creek_Group");
  EXPECT_EQ(doc["observations"]["contacts"].size(), 656u);
  int thick = 0;
  for (const auto& rock : doc["rocks"])
    thick += rock.contains("thickness");
  EXPECT_EQ(thick, 12);
  const Outcome noFaults = run("import loop " + Peers + "loopstructural_geological_map -o " + out);
  ASSERT_EQ(noFaults.code, 0) << noFaults.err;
  EXPECT_FALSE(readJson(out).contains("structures") && !readJson(out)["structures"].empty());
}

TEST(ImportCommand, BadTablesExitTwoNamingFileAndLine)
{
  const std::string orientations = Peers + "model1_horizontal/model1_orientations.csv";
  const std::string out = tempPath("never.json");
  std::remove(out.c_str());
  struct Case
  {
    std::string points, column, expect;
  };
  const std::vector<Case> cases = {
    { writeTemp("p1.csv", "X,Y,Z,formation\n1,2,3,rock1\n4,five,6,rock1\n"), "rock1,rock2", "line 3, column \"Y\"" },
    { writeTemp("p2.csv", "X,Y,Z,formation\n1,2,3,rock1\n4,5,6\n"), "rock1,rock2", "line 3" },
    { writeTemp("p3.csv", "X,Y,Z,formation\n1,2,3,rock9\n"), "rock1,rock2", "rock9" },
    { writeTemp("p4.csv", "X,Y,formation\n1,2,rock1\n"), "rock1,rock2", "\"Z\"" },
    { writeTemp("p5.csv", "X,Y,Z,formation\n1,2,3,rock1\n"), "rock1,,rock2", "--column" },
  };
  for (const auto& c : cases)
  {
    const Outcome r = run("import gempy " + c.points + " " + orientations + " --column " + c.column + " -o " + out);
    EXPECT_EQ(r.code, 2) << c.points << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(exists(out)) << "no half-written file";
  }
  const Outcome missing = run("import loop /nonexistent -o " + out);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("bbox.csv"), std::string::npos) << missing.err;
  EXPECT_EQ(run("import gempy a.csv b.csv -o " + out).code, 2); // --column missing
}
