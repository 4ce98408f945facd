// GeoSketch Studio run as a user runs it (cli.md `geosketch-studio`), under
// the X display the suite runs with (Xvfb in CI): every bundled map and its
// hand-drawn version replayed through the canvas's pen events and saved
// interprets as the original; the window after a replay shows the sketch and
// the model in the rocks' colours, as its baseline does; a session killed
// mid-way comes back from its autosave; an unusable document is refused
// with exit 2.
#include "CliRun.h"
#include "PictureChecks.h"

#include "MapDocumentIO.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <sys/wait.h>
#include <string>
#include <vector>

using namespace geosketch;
using namespace geosketch::clitest;

namespace
{
Outcome studio(const std::string& arguments)
{
  return runProgram(GEOSKETCH_STUDIO_EXECUTABLE, arguments);
}

/// Where two reports differ: the same keys, lengths, strings and booleans,
/// numbers within 1e-9 of their size (the canvas's transform and back
/// leaves the last digits of a coordinate).
std::string difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& at = "")
{
  if (a.is_number() && b.is_number())
  {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= 1e-9 * std::max({ 1.0, std::abs(x), std::abs(y) }) ? "" : at + ": " + a.dump() + " vs " + b.dump();
  }
  if (a.type() != b.type())
    return at + ": " + a.dump() + " vs " + b.dump();
  if (a.is_object())
  {
    for (auto it = a.begin(); it != a.end(); ++it)
    {
      if (!b.contains(it.key()))
        return at + "/" + it.key() + ": missing";
      if (std::string d = difference(it.value(), b[it.key()], at + "/" + it.key()); !d.empty())
        return d;
    }
    return a.size() == b.size() ? "" : at + ": other keys";
  }
  if (a.is_array())
  {
    if (a.size() != b.size())
      return at + ": " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " items";
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::string d = difference(a[i], b[i], at + "/" + std::to_string(i)); !d.empty())
        return d;
    return "";
  }
  return a == b ? "" : at + ": " + a.dump() + " vs " + b.dump();
}

std::vector<std::string> bundledMaps()
{
  std::vector<std::string> maps;
  for (const std::string folder : { "/maps", "/maps/drawn" })
    for (const auto& e : std::filesystem::directory_iterator(std::string(GEOSKETCH_DATA_DIR) + folder))
      if (e.path().extension() == ".json")
        maps.push_back(folder.substr(1) + "/" + e.path().filename().string());
  std::sort(maps.begin(), maps.end());
  return maps;
}

class StudioReplay : public ::testing::TestWithParam<std::string>
{
};
}

TEST_P(StudioReplay, SavesADocumentThatInterpretsAsTheOriginal)
{
  const std::string map = std::string(GEOSKETCH_DATA_DIR) + "/" + GetParam();
  const std::string saved = tempPath("replayed.json");
  const Outcome r = studio(map + " --replay --save " + saved + " --quit");
  ASSERT_EQ(r.code, 0) << r.err;
  // The pen-to-model figures of the replay.
  const nlohmann::json times = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(times.is_object()) << r.out;
  EXPECT_GT(times["strokes"].get<int>(), 0);
  const Outcome a = run("interpret " + map), b = run("interpret " + saved);
  ASSERT_EQ(a.code, b.code) << b.err;
  EXPECT_EQ(difference(nlohmann::json::parse(a.out), nlohmann::json::parse(b.out)), "");
  // Every stroke as drawn: the pen, the points (to the transform's rounding).
  const MapDocument original = readMapDocument(map), replayed = readMapDocument(saved);
  ASSERT_EQ(original.strokes.size(), replayed.strokes.size());
  for (std::size_t i = 0; i < original.strokes.size(); ++i)
  {
    EXPECT_EQ(original.strokes[i].pen, replayed.strokes[i].pen) << i;
    EXPECT_EQ(original.strokes[i].rock, replayed.strokes[i].rock) << i;
    ASSERT_EQ(original.strokes[i].points.size(), replayed.strokes[i].points.size()) << i;
    for (std::size_t k = 0; k < original.strokes[i].points.size(); ++k)
      EXPECT_LT((original.strokes[i].points[k] - replayed.strokes[i].points[k]).norm(), 1e-9 * original.map.bounds.diagonal());
  }
}

INSTANTIATE_TEST_SUITE_P(BundledMaps, StudioReplay, ::testing::ValuesIn(bundledMaps()),
  [](const ::testing::TestParamInfo<std::string>& info)
  {
    std::string name = info.param.substr(0, info.param.size() - 5);
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)))
        c = '_';
    return name;
  });

TEST(Studio, TheWindowShowsTheSketchAndItsModel)
{
  // The E-W unconformity map of the paper's Fig. 11 replayed: the canvas
  // (left) shows the strokes in ink, the 3D view (right) the block in the
  // rocks' colours, and the window matches its baseline.
  const std::string map = std::string(GEOSKETCH_DATA_DIR) + "/maps/fig11-unconformity-step3.json";
  const std::string png = std::string(GEOSKETCH_TEST_TEMP) + "/studio-fig11.png";
  std::filesystem::remove(png);
  const Outcome r = studio(map + " --replay --screenshot " + png + " --quit");
  ASSERT_EQ(r.code, 0) << r.err;
  const Picture picture = readPng(png);
  ASSERT_EQ(picture.width, 1280);
  const Rocks rocks = mapRocks(map);
  ASSERT_GE(rocks.names.size(), 5u);
  std::vector<int> seen(rocks.names.size(), 0);
  int ink = 0;
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x)
    {
      const Vec3 c = picture.at(x, y);
      if (x < picture.width / 2)
        ink += std::max({ c[0], c[1], c[2] }) < 0.2;
      else
      {
        const int k = classify(c, rocks.colors, 0.0, 0.04);
        if (k >= 0)
          ++seen[static_cast<std::size_t>(k)];
      }
    }
  EXPECT_GT(ink, 2000) << "the strokes are not on the canvas";
  int shown = 0;
  for (std::size_t k = 0; k < seen.size(); ++k)
    shown += seen[k] > 300;
  EXPECT_GE(shown, static_cast<int>(rocks.names.size()) - 1) << "rocks in the 3D view: " << shown;
  EXPECT_TRUE(matchesBaseline(png, "StudioFig11Replay"));
}

TEST(Studio, AnUnusableDocumentIsRefused)
{
  const std::string broken = writeTemp("broken.json", "{\"format\": \"geosketch-map/1\", \"map\": 3}");
  const Outcome r = studio(broken + " --quit");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("broken.json"), std::string::npos) << r.err;
  EXPECT_EQ(studio("--replay --quit").code, 2);
}

TEST(Studio, ASessionKilledMidwayComesBackFromItsAutosave)
{
  // The Fig. 11 map sketched (replayed) into a copy whose file has no
  // strokes, the process killed once the sketch is drawn, never saved: the
  // next start on that file brings the whole sketch back.
  const MapDocument original = readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig11-unconformity-step3.json");
  const std::string copy = tempPath("unsaved.json");
  writeMapDocument(original, copy);
  const std::string out = tempPath("studio-out.txt");
  // (Started directly, its output to a file, so that the kill is its own.)
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  const std::string executable = GEOSKETCH_STUDIO_EXECUTABLE;
  const char* argv[] = { executable.c_str(), copy.c_str(), "--replay", nullptr };
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, executable.c_str(), &files, nullptr, const_cast<char* const*>(argv), environ);
  posix_spawn_file_actions_destroy(&files);
  ASSERT_EQ(spawned, 0);
  // (The replay prints its figures when the last stroke's model is up.)
  bool drawn = false;
  for (int i = 0; i < 600 && !drawn; ++i)
  {
    std::ifstream in(out);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    drawn = text.find("pen_to_model") != std::string::npos;
    if (!drawn)
      usleep(100000);
  }
  kill(pid, SIGKILL); // (never saved: a crash as far as the sketch knows)
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(drawn) << "the replay did not finish";
  // The file on disk: the map without its strokes (what had been saved).
  MapDocument empty = original;
  empty.strokes.clear();
  writeMapDocument(empty, copy);
  const std::string recovered = tempPath("recovered.json");
  const Outcome r = studio(copy + " --save " + recovered + " --quit");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("recovered the unsaved sketch"), std::string::npos) << r.err;
  const MapDocument back = readMapDocument(recovered);
  EXPECT_EQ(back.strokes.size(), original.strokes.size());
}
