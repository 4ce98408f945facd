// GeoSketch Studio run as a user runs it (cli.md `geosketch-studio`), under
// the X display the suite runs with (Xvfb in CI): every bundled map and its
// hand-drawn version, and every bundled section, replayed through the
// canvas's pen events and saved interprets (builds) as the original; the
// window after a replay shows the sketch and the model in the rocks' (the
// layers') colours, as its baseline does; a session killed mid-way comes
// back from its autosave; an unusable document is refused with exit 2.
#include "CliRun.h"
#include "PictureChecks.h"

#include "LithologyPatterns.h"
#include "MapDocumentIO.h"
#include "RockColors.h"
#include "SectionDocument.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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

std::vector<std::string> bundledSections()
{
  std::vector<std::string> sections;
  for (const auto& e : std::filesystem::directory_iterator(std::string(GEOSKETCH_DATA_DIR) + "/sections"))
    if (e.path().extension() == ".json")
      sections.push_back("sections/" + e.path().filename().string());
  std::sort(sections.begin(), sections.end());
  return sections;
}

std::string testName(const std::string& path)
{
  std::string name = path.substr(0, path.size() - 5);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)))
      c = '_';
  return name;
}

/// The distance between two polylines of as many points (the largest),
/// infinite for another number of points.
double polylineGap(const Polyline2& a, const Polyline2& b)
{
  if (a.size() != b.size())
    return std::numeric_limits<double>::infinity();
  double gap = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    gap = std::max(gap, (a[k] - b[k]).norm());
  return gap;
}

/// Runs the studio on `document` with `arguments` as a separate process
/// (its output to `out`), killed once the replay has said its figures:
/// the sketch drawn, never saved. False when the replay did not finish.
bool replayAndKill(const std::string& document, const std::string& out)
{
  // (Started directly, its output to a file, so that the kill is its own.)
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  const std::string executable = GEOSKETCH_STUDIO_EXECUTABLE;
  const char* argv[] = { executable.c_str(), document.c_str(), "--replay", nullptr };
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, executable.c_str(), &files, nullptr, const_cast<char* const*>(argv), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0)
    return false;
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
  return drawn;
}

class StudioReplay : public ::testing::TestWithParam<std::string>
{
};

class StudioSectionReplay : public ::testing::TestWithParam<std::string>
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
  [](const ::testing::TestParamInfo<std::string>& info) { return testName(info.param); });

TEST_P(StudioSectionReplay, SavesADocumentThatBuildsAsTheOriginal)
{
  // Every operation drawn as a user draws it (the boundaries and layers it
  // needs picked with the Select pen): the saved section gives the same
  // report (each stroke's outcome, the blocks of each layer), the same
  // layer at every point, and holds the same operations.
  const std::string section = std::string(GEOSKETCH_DATA_DIR) + "/" + GetParam();
  const std::string saved = tempPath("replayed-section.json");
  const Outcome r = studio(section + " --replay --save " + saved + " --quit");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("cannot be picked"), std::string::npos) << r.err;
  const SectionDocument original = readSectionDocument(section), replayed = readSectionDocument(saved);
  const nlohmann::json times = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(times.is_object()) << r.out;
  EXPECT_EQ(times["strokes"].get<std::size_t>(), original.strokes.size());
  const Outcome a = run("section " + section + " --report"), b = run("section " + saved + " --report");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(difference(nlohmann::json::parse(a.out), nlohmann::json::parse(b.out)), "");
  std::string points;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 20; ++j)
      points += std::to_string(original.section.width * i / 40) + " " + std::to_string(original.section.height * j / 20) + "\n";
  const std::string queries = writeTemp("section-points.txt", points);
  const Outcome qa = run("section " + section + " --query < " + queries), qb = run("section " + saved + " --query < " + queries);
  EXPECT_EQ(qa.out, qb.out);
  EXPECT_GT(qa.out.size(), 800u);

  ASSERT_EQ(original.strokes.size(), replayed.strokes.size());
  const double tolerance = 1e-9 * std::hypot(original.section.width, original.section.height);
  for (std::size_t i = 0; i < original.strokes.size(); ++i)
  {
    const SectionStroke &o = original.strokes[i], &p = replayed.strokes[i];
    EXPECT_EQ(o.op, p.op) << i;
    EXPECT_LT(polylineGap(o.points, p.points), tolerance) << i;
    if (o.op == SectionOp::Redraw)
      EXPECT_EQ(o.boundary, p.boundary) << i;
    if (o.op == SectionOp::Fold)
    {
      EXPECT_EQ(o.allBoundaries, p.allBoundaries) << i;
      EXPECT_EQ(o.boundaries, p.boundaries) << i;
    }
    if (o.op == SectionOp::Fault)
      EXPECT_LT(std::max((o.forceFrom - p.forceFrom).norm(), (o.forceTo - p.forceTo).norm()), tolerance) << i;
    if (o.op == SectionOp::Texture)
    {
      EXPECT_EQ(o.layer, p.layer) << i;
      ASSERT_EQ(o.guides.size(), p.guides.size()) << i;
      for (std::size_t g = 0; g < o.guides.size(); ++g)
        EXPECT_LT(polylineGap(o.guides[g], p.guides[g]), tolerance) << i;
    }
    if (o.op == SectionOp::Draw)
    {
      EXPECT_EQ(o.view, p.view) << i;
      EXPECT_EQ(o.color, p.color) << i;
      EXPECT_EQ(o.width, p.width) << i;
    }
  }
  // The layers' looks: the same section's.
  SectionDocument looksA = original, looksB = replayed;
  looksA.strokes.clear();
  looksB.strokes.clear();
  EXPECT_EQ(formatSectionDocument(looksA), formatSectionDocument(looksB));
}

INSTANTIATE_TEST_SUITE_P(BundledSections, StudioSectionReplay, ::testing::ValuesIn(bundledSections()),
  [](const ::testing::TestParamInfo<std::string>& info) { return testName(info.param); });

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
  // A section with an unknown pattern: refused, the place named.
  const std::string section = writeTemp("broken-section.json",
    R"({"format": "geosketch-section/1", "section": {"width": 1000, "height": 400, "depth": 600},
        "layers": [{"pattern": "marble"}], "strokes": []})");
  const Outcome s = studio(section + " --quit");
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find("/layers/0/pattern"), std::string::npos) << s.err;
}

TEST(Studio, ASessionKilledMidwayComesBackFromItsAutosave)
{
  // The Fig. 11 map sketched (replayed) into a copy whose file has no
  // strokes, the process killed once the sketch is drawn, never saved: the
  // next start on that file brings the whole sketch back.
  const MapDocument original = readMapDocument(std::string(GEOSKETCH_DATA_DIR) + "/maps/fig11-unconformity-step3.json");
  const std::string copy = tempPath("unsaved.json");
  writeMapDocument(original, copy);
  ASSERT_TRUE(replayAndKill(copy, tempPath("studio-out.txt"))) << "the replay did not finish";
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

TEST(Studio, TheSectionWindowShowsTheSectionAndItsBlock)
{
  // The illustrative section of the paper's Fig. 14 replayed: the canvas
  // (left) shows every layer in its colour and pattern, the 3D view (right)
  // the textured block with every layer, and the window matches its
  // baseline.
  const std::string section = std::string(GEOSKETCH_DATA_DIR) + "/sections/fig14-illustrative.json";
  const std::string png = std::string(GEOSKETCH_TEST_TEMP) + "/studio-section-fig14.png";
  std::filesystem::remove(png);
  const Outcome r = studio(section + " --replay --screenshot " + png + " --quit");
  ASSERT_EQ(r.code, 0) << r.err;
  const Picture picture = readPng(png);
  ASSERT_EQ(picture.width, 1280);
  const SectionDocument document = readSectionDocument(section);
  std::vector<Vec3> colors;
  for (std::size_t k = 0; k < document.layers.size(); ++k)
  {
    const SectionLayer& l = document.layers[k];
    Vec3 c = defaultLayerColor(l.pattern ? &*l.pattern : nullptr, static_cast<int>(k));
    if (l.color)
      if (const auto parsed = parseHexColor(*l.color))
        c = *parsed;
    colors.push_back(c);
  }
  ASSERT_EQ(colors.size(), 6u);
  std::vector<int> onCanvas(colors.size(), 0), inView(colors.size(), 0);
  for (int y = 80; y < picture.height - 240; ++y)
    for (int x = 0; x < picture.width; ++x)
    {
      const int k = classify(picture.at(x, y), colors, 0.0, 0.02);
      if (k >= 0)
        ++(x < picture.width / 2 ? onCanvas : inView)[static_cast<std::size_t>(k)];
    }
  for (std::size_t k = 0; k < colors.size(); ++k)
  {
    EXPECT_GT(onCanvas[k], 1500) << "layer " << k << " on the canvas";
    EXPECT_GT(inView[k], 1000) << "layer " << k << " in the 3D view";
  }
  EXPECT_TRUE(matchesBaseline(png, "StudioSectionFig14Replay"));
}

TEST(Studio, ASectionKilledMidwayComesBackFromItsAutosave)
{
  // As for a map: the Fig. 8 section sketched into a copy whose file has
  // no strokes, the process killed, the next start brings it all back.
  const SectionDocument original = readSectionDocument(std::string(GEOSKETCH_DATA_DIR) + "/sections/fig08-multiple-faults.json");
  const std::string copy = tempPath("unsaved-section.json");
  writeSectionDocument(original, copy);
  ASSERT_TRUE(replayAndKill(copy, tempPath("studio-section-out.txt"))) << "the replay did not finish";
  SectionDocument empty = original;
  empty.strokes.clear();
  writeSectionDocument(empty, copy);
  const std::string recovered = tempPath("recovered-section.json");
  const Outcome r = studio(copy + " --save " + recovered + " --quit");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("recovered the unsaved sketch"), std::string::npos) << r.err;
  const SectionDocument back = readSectionDocument(recovered);
  EXPECT_EQ(back.strokes.size(), original.strokes.size());
}
