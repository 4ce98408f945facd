// `geosketch replay` as a user runs it (cli.md): one JSON line per stroke
// (index, pen, accepted, rule, ms, rebuilt), then the summary; a rejected
// stroke has its rule and rebuilds nothing; -o writes the final solids,
// the same as `build` gives for the whole document; bad input is exit 2
// before any work, a map with nothing to build and -o exit 1.
#include "CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vtkCompositeDataSet.h"
#include "vtkFieldData.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkXMLMultiBlockDataReader.h"

#include <filesystem>
#include <sstream>

using namespace geosketch::clitest;

namespace
{
const std::string Fig14 = GEOSKETCH_DATA_DIR "/maps/fig14-complex.json";

std::vector<nlohmann::json> lines(const std::string& out)
{
  std::vector<nlohmann::json> parsed;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    parsed.push_back(nlohmann::json::parse(line));
  return parsed;
}

vtkSmartPointer<vtkMultiBlockDataSet> readVtm(const std::string& path)
{
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
}
}

TEST(ReplayCommand, OneLinePerStrokeThenTheSummary)
{
  const Outcome r = run("replay " + Fig14 + " --resolution 24x24x10");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 12u) << r.out; // eleven strokes, the summary
  std::vector<double> ms;
  for (int i = 0; i < 11; ++i)
  {
    const nlohmann::json& line = out[static_cast<std::size_t>(i)];
    EXPECT_EQ(line.at("index"), i);
    EXPECT_EQ(line.at("pen"), i < 10 ? "contact" : "cut");
    EXPECT_EQ(line.at("accepted"), true);
    EXPECT_TRUE(line.at("rule").is_null());
    EXPECT_GT(line.at("ms").get<double>(), 0.0);
    ms.push_back(line.at("ms"));
    EXPECT_TRUE(line.at("rebuilt").is_array());
  }
  // The first contact makes Conglomerate over the base rock; the last makes
  // Chalk; the cut stroke changes no solid.
  EXPECT_NE(std::find(out[0]["rebuilt"].begin(), out[0]["rebuilt"].end(), "Conglomerate"), out[0]["rebuilt"].end());
  EXPECT_NE(std::find(out[9]["rebuilt"].begin(), out[9]["rebuilt"].end(), "Chalk"), out[9]["rebuilt"].end());
  EXPECT_TRUE(out[10]["rebuilt"].empty());
  const nlohmann::json& summary = out.back();
  EXPECT_EQ(summary.at("strokes"), 11);
  std::sort(ms.begin(), ms.end());
  EXPECT_NEAR(summary.at("median_ms").get<double>(), ms[5], 0.01);
  EXPECT_NEAR(summary.at("max_ms").get<double>(), ms.back(), 0.01);
}

TEST(ReplayCommand, TheFinalSolidsAreBuilds)
{
  const std::string replayed = tempPath("replayed.vtm"), built = tempPath("built.vtm");
  ASSERT_EQ(run("replay " + Fig14 + " --resolution 30x30x12 -o " + replayed).code, 0);
  ASSERT_EQ(run("build " + Fig14 + " --resolution 30x30x12 -o " + built).code, 0);
  const auto a = readVtm(replayed), b = readVtm(built);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->GetNumberOfBlocks(), b->GetNumberOfBlocks());
  double box = 1000.0 * 1000.0 * 400.0;
  for (unsigned int k = 0; k < a->GetNumberOfBlocks(); ++k)
  {
    EXPECT_STREQ(a->GetMetaData(k)->Get(vtkCompositeDataSet::NAME()), b->GetMetaData(k)->Get(vtkCompositeDataSet::NAME()));
    auto* x = vtkPolyData::SafeDownCast(a->GetBlock(k));
    auto* y = vtkPolyData::SafeDownCast(b->GetBlock(k));
    ASSERT_TRUE(x && y);
    EXPECT_EQ(x->GetNumberOfCells(), y->GetNumberOfCells());
    const double va = x->GetFieldData()->GetArray("Volume")->GetTuple1(0);
    const double vb = y->GetFieldData()->GetArray("Volume")->GetTuple1(0);
    EXPECT_LE(std::abs(va - vb), 1e-9 * box) << k;
  }
  // .obj too, as build writes it, with its materials, into a folder made for it.
  const std::string folder = tempPath("replayed-obj-folder");
  std::filesystem::remove_all(folder);
  const std::string obj = folder + "/replayed.obj";
  EXPECT_EQ(run("replay " + Fig14 + " --resolution 16x16x8 -o " + obj).code, 0);
  EXPECT_TRUE(exists(obj));
  EXPECT_TRUE(exists(folder + "/replayed.mtl"));
}

TEST(ReplayCommand, ARejectedStrokeHasItsRuleAndRebuildsNothing)
{
  const std::string map = writeTemp("replay-rejected.json", R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "bottom": -400, "base_rock": "A"},
    "strokes": [{"pen": "contact", "rock": "B", "points": [[500, -20], [500, 1020]]},
                {"pen": "contact", "rock": "C", "points": [[100, 100], [300, 300], [300, 100], [100, 300]]}],
    "structures": [{"type": "dip-strike", "at": [300, 500], "dip": 30, "dip_direction": 90}]})");
  const Outcome r = run("replay " + map + " --resolution 16x16x8");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].at("accepted"), false);
  EXPECT_EQ(out[1].at("rule"), "self-intersection");
  // What interpret's report says of it, for a person reading the lines.
  ASSERT_TRUE(out[1].contains("message"));
  EXPECT_FALSE(out[1].at("message").get<std::string>().empty());
  EXPECT_FALSE(out[0].contains("message")) << "an accepted stroke has no message";
  EXPECT_TRUE(out[1].at("rebuilt").empty());
}

TEST(ReplayCommand, BadInput)
{
  const std::string out = tempPath("never.vtm");
  std::remove(out.c_str());
  EXPECT_EQ(run("replay /nonexistent/map.json").code, 2);
  EXPECT_EQ(run("replay " + Fig14 + " --resolution 10x10").code, 2);
  EXPECT_EQ(run("replay " + Fig14 + " -o " + tempPath("model.png")).code, 2);
  const Outcome bad = run("replay " + writeTemp("bad-replay.json", R"({"format": "geosketch-map/1", "map": {"bounds": [0, 0, 1]}})"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("/map/bounds"), std::string::npos) << bad.err;
  // Nothing to build (no orientation) and -o: exit 1, no file.
  const std::string flat = writeTemp("replay-flat.json", R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "bottom": -400},
    "strokes": [{"pen": "contact", "rock": "B", "points": [[500, -20], [500, 1020]]}]})");
  EXPECT_EQ(run("replay " + flat + " --resolution 16x16x8 -o " + out).code, 1);
  EXPECT_FALSE(exists(out));
  EXPECT_EQ(run("replay --help").code, 0);
}
