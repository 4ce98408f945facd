// `geosketch query` as a user runs it: rocks on stdout, one per point, "-"
// outside the model box, "?" in a series that could not be built; exit 2
// with the file and line for bad points, exit 1 when nothing is modelled.
#include "CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

using namespace geosketch::clitest;

namespace
{
const std::string Normal = GEOSKETCH_DATA_DIR "/maps/fig10-normal-fault.json";

std::vector<std::string> lines(const std::string& text)
{
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    out.push_back(line);
  return out;
}
}

TEST(QueryCommand, HelpExitsZero)
{
  const Outcome r = run("query --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--points"), std::string::npos);
}

TEST(QueryCommand, RocksFromStdinAndFromAFile)
{
  // Fig. 10: Limestone < Shale < Siltstone < Sandstone, west to east at the surface.
  const std::string points = "50 250 -1\n950 250 -1  # east\n\n500 500 -399\n2000 0 0\n500 500 1\n";
  const std::string file = writeTemp("points.txt", points);
  const Outcome a = run("query " + Normal + " < " + file);
  ASSERT_EQ(a.code, 0) << a.err;
  const auto rocks = lines(a.out);
  ASSERT_EQ(rocks.size(), 5u) << a.out;
  EXPECT_EQ(rocks[0], "Limestone");
  EXPECT_EQ(rocks[1], "Sandstone");
  EXPECT_EQ(rocks[2], "Limestone"); // the oldest rock at depth
  EXPECT_EQ(rocks[3], "-");         // outside the map
  EXPECT_EQ(rocks[4], "-");         // above the map surface
  const Outcome b = run("query " + Normal + " --points " + file);
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(b.out, a.out);
}

TEST(QueryCommand, UnbuiltSeriesAnswersQuestionMark)
{
  // Fig. 11 step 2 with a dip in the Conglomerate (north of stroke 0):
  // series 1 is built, series 0 (unordered) is not.
  std::ifstream in(GEOSKETCH_DATA_DIR "/maps/fig11-unconformity-step2.json");
  auto doc = nlohmann::json::parse(in);
  doc["structures"] = nlohmann::json::parse(R"([{"type": "dip-strike", "at": [500, 900], "dip": 10, "dip_direction": 0}])");
  const std::string map = writeTemp("step2-dipping.json", doc.dump());
  const Outcome r = run("query " + map + " < " + writeTemp("deep.txt", "500 100 -399\n500 990 -1\n"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "?\nConglomerate\n");
  EXPECT_NE(r.err.find("not ordered"), std::string::npos);
}

TEST(QueryCommand, NothingModelledExitsOne)
{
  const std::string map = GEOSKETCH_DATA_DIR "/maps/fig11-unconformity-step1.json";
  const Outcome r = run("query " + map + " < " + writeTemp("one.txt", "500 500 -10\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no series"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(QueryCommand, BadPointsExitTwoWithTheLine)
{
  const std::string file = writeTemp("bad-points.txt", "1 2 3\n4 five 6\n");
  const Outcome r = run("query " + Normal + " --points " + file);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad-points.txt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(run("query " + Normal + " < " + writeTemp("four.txt", "1 2 3 4\n")).code, 2);
  EXPECT_EQ(run("query " + Normal + " --points /nonexistent/points.txt").code, 2);
  EXPECT_EQ(run("query /nonexistent/map.json < " + file).code, 2);
}
