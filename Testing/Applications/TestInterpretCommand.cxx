// `geosketch interpret` as a user runs it: the report on stdout, exit codes,
// and every malformed document answered with exit 2 and its JSON pointer.
#include "CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace geosketch::clitest;

namespace
{
const char* const Valid = R"({"format": "geosketch-map/1",
  "map": {"bounds": [0, 0, 1000, 1000], "bottom": -400},
  "strokes": [{"pen": "contact", "rock": "B", "points": [[600, -10], [600, 1010]]}]})";
}

TEST(InterpretCommand, HelpExitsZero)
{
  const Outcome r = run("interpret --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("MAP.json"), std::string::npos);
  EXPECT_EQ(run("--help").code, 0);
}

TEST(InterpretCommand, WorkedExample)
{
  const Outcome r = run(std::string("interpret ") + GEOSKETCH_SHARED_DIR "/examples/unconformity.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["series"].size(), 2u);
  EXPECT_EQ(report["series"][1]["unconformity"], 0);
  EXPECT_EQ(report["series"][1]["parent"], 0);
  EXPECT_EQ(report["rocks"][0]["name"], "Limestone");
}

TEST(InterpretCommand, UnorderedSeriesWarnsAndExitsZero)
{
  const Outcome r = run("interpret " + writeTemp("valid.json", Valid));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("not ordered"), std::string::npos);
  EXPECT_FALSE(nlohmann::json::parse(r.out)["series"][0]["ordered"].get<bool>());
}

TEST(InterpretCommand, MalformedDocumentsExitTwoWithThePointer)
{
  struct Case
  {
    const char* text;
    const char* pointer;
  };
  const Case cases[] = {
    { "this is not json", "(document)" },
    { R"({"format": "geosketch-section/1"})", "/format" },
    { R"({"format": "geosketch-map/1"})", "(document)" },
    { R"({"format": "geosketch-map/1", "map": {"bounds": [10, 0, 0, 1], "bottom": -1}})", "/map/bounds" },
    { R"({"format": "geosketch-map/1", "map": {"bounds": [0, 0, 1, 1], "bottom": -1},
        "strokes": [{"pen": "contact", "points": [[0, 0], [1, 1]]},
                    {"pen": "contact", "points": [[0, 0], [1, 1, 2]]}]})", "/strokes/1/points/1" },
    { R"({"format": "geosketch-map/1", "map": {"bounds": [0, 0, 1, 1], "bottom": -1},
        "strokes": [{"pen": "brush", "points": [[0, 0], [1, 1]]}]})", "/strokes/0/pen" },
    { R"({"format": "geosketch-map/1", "map": {"bounds": [0, 0, 1, 1], "bottom": -1},
        "strokes": [{"pen": "contact", "points": [[0, 0]]}]})", "/strokes/0/points" },
    { R"({"format": "geosketch-map/1", "map": {"bounds": [0, 0, 1, 1], "bottom": -1},
        "structures": [{"type": "dip-strike", "at": [0, 0], "dip": 91, "dip_direction": 0}]})",
      "/structures/0/dip" },
    { R"({"format": "geosketch-map/1", "map": {"bounds": [0, 0, 1e300, 1], "bottom": -1}})",
      "/map/bounds/2" },
  };
  int i = 0;
  for (const auto& c : cases)
  {
    const std::string file = writeTemp("bad" + std::to_string(i++) + ".json", c.text);
    const Outcome r = run("interpret " + file);
    EXPECT_EQ(r.code, 2) << c.text;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string(c.pointer) + ":"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  const Outcome missing = run("interpret /nonexistent/map.json");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/map.json"), std::string::npos);
  EXPECT_EQ(run("interpret").code, 2); // usage error
}
