// `geosketch view` driven as a person drives it: interaction sessions
// recorded in its window (Testing/Applications/ViewEvents/*.log, made by
// ViewEvents/record.py through the X server) are played back with --play,
// and the window's picture (--screenshot) and state are checked: against a
// baseline (vtkTesting) and by content, from the model itself (`geosketch
// query`). Moving the cut plane shows the section at its new place in the
// rocks' colours; the gap slider opens background between consecutive
// rocks; the z scale slider makes the model taller; key c shows the whole
// block. These tests need an X display and fail without one.
#include "PictureChecks.h"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace geosketch::clitest;

namespace
{
const std::string Fig10 = GEOSKETCH_DATA_DIR "/maps/fig10-normal-fault.json";
const std::array<double, 6> MapBox = { 0, 1000, 0, 1000, -400, 0 };

void requireDisplay()
{
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "no X display: the viewer needs one (run ctest under xvfb-run -a -s \"-screen "
                                      "0 1280x1024x24\")";
}

struct Session
{
  std::string png;
  nlohmann::json state;
  Picture picture;
};

/// `view` with the events of ViewEvents/<events>.log played (none when
/// empty), its picture and state.
Session play(const std::string& events)
{
  Session s;
  const std::string name = events.empty() ? "start" : events;
  s.png = tempPath("view-" + name + ".png");
  std::remove(s.png.c_str());
  const std::string play = events.empty() ? "" : " --play " GEOSKETCH_VIEW_EVENTS_DIR "/" + events + ".log";
  const Outcome r = run("view " + Fig10 + " --resolution 60x60x24" + play + " --screenshot " + s.png);
  EXPECT_EQ(r.code, 0) << r.err;
  s.state = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(s.state.is_discarded()) << "not JSON: " << r.out;
  s.picture = readPng(s.png);
  EXPECT_EQ(s.picture.width, 1200);
  EXPECT_EQ(s.picture.height, 900);
  return s;
}

Vec3 vec(const nlohmann::json& a)
{
  return { a[0].get<double>(), a[1].get<double>(), a[2].get<double>() };
}

/// Not under the legend (top right), the sliders (bottom left) or the help
/// line (bottom).
bool clearOfOverlays(double x, double y)
{
  const bool legend = x > 0.78 * 1200 && y > 0.5 * 900;
  const bool sliders = x < 0.33 * 1200 && y < 0.28 * 900;
  return !legend && !sliders && y > 30;
}

/// The faces of the block as the window shows it: the box's outside on the
/// kept side of the cut (when it is on), and the cut's section. Points are
/// in the model's coordinates (what `query` is asked); the scene scales z
/// by `zscale` about the model's base.
std::vector<Face> shownFaces(const nlohmann::json& state, double margin)
{
  const bool cut = state["cut"]["enabled"].get<bool>();
  const double zscale = state["zscale"].get<double>();
  const Vec3 origin = vec(state["cut"]["origin"]), normal = unit(vec(state["cut"]["normal"]));
  // The plane in model coordinates: z' = base + (z - base) s.
  const double base = MapBox[4];
  const Vec3 modelOrigin = { origin[0], origin[1], base + (origin[2] - base) / zscale };
  const Vec3 modelNormal = unit(Vec3{ normal[0], normal[1], normal[2] * zscale });
  std::vector<Face> faces = boxFaces(MapBox);
  if (!cut)
    return faces;
  for (Face& f : faces)
    f.keep = [=](const Vec3& p) { return dot(p - modelOrigin, modelNormal) < -margin; };
  // The section of a vertical plane: across the box at the plane.
  EXPECT_NEAR(modelNormal[2], 0.0, 1e-6) << "the recorded sessions keep the cut plane vertical";
  const Vec3 along = { -modelNormal[1], modelNormal[0], 0 };
  // Where the plane's line crosses the map's square, from one side to the other.
  double lo = -1e300, hi = 1e300;
  for (int a = 0; a < 2; ++a)
  {
    if (std::abs(along[a]) < 1e-12)
      continue;
    const double t0 = (MapBox[2 * a] - modelOrigin[a]) / along[a], t1 = (MapBox[2 * a + 1] - modelOrigin[a]) / along[a];
    lo = std::max(lo, std::min(t0, t1));
    hi = std::min(hi, std::max(t0, t1));
  }
  const Vec3 start = { modelOrigin[0] + lo * along[0], modelOrigin[1] + lo * along[1], MapBox[4] };
  // The widget's translucent plane lies on the section.
  faces.push_back({ "section", start, (hi - lo) * along, { 0, 0, MapBox[5] - MapBox[4] }, modelNormal,
    [](const Vec3&) { return true; }, true });
  return faces;
}

std::function<Vec3(const Vec3&)> sceneOf(const nlohmann::json& state)
{
  const double zscale = state["zscale"].get<double>(), base = MapBox[4];
  return [=](const Vec3& p) { return Vec3{ p[0], p[1], base + (p[2] - base) * zscale }; };
}

/// The display row of the highest point of the block the state shows (its
/// top face, as far as the cut leaves it).
double topOfBlock(const nlohmann::json& state)
{
  const Camera camera = Camera::fromState(state);
  const auto place = sceneOf(state);
  std::vector<Vec3> corners;
  for (double x : { MapBox[0], MapBox[1] })
    for (double y : { MapBox[2], MapBox[3] })
      corners.push_back({ x, y, MapBox[5] });
  std::vector<Face> faces = shownFaces(state, 0.0);
  if (faces.back().name == "section")
  {
    const Face& section = faces.back();
    for (Vec3 end : { section.corner + section.v, section.corner + section.u + section.v })
      corners.push_back(end);
    // The corners on the removed side go.
    corners.erase(std::remove_if(corners.begin(), corners.end(),
                    [&](const Vec3& p) { return dot(p - section.corner, section.outward) > 1e-6; }),
      corners.end());
  }
  double top = -1e300;
  for (const Vec3& p : corners)
    top = std::max(top, camera.project(place(p))[1]);
  return top;
}

/// The window shows the block the state describes: every face it turns to
/// the camera has the model's rocks where the model has them.
Agreement checkShownRocks(const Session& s, const Rocks& rocks, const std::string& what)
{
  const std::vector<Face> faces = shownFaces(s.state, 20.0);
  const std::vector<Sample> samples = surfaceRocks(Fig10, faces, 24, 20.0);
  const Agreement a = agreement(s.picture, Camera::fromState(s.state), faces, samples, rocks,
    s.state["zscale"].get<double>(), sceneOf(s.state), clearOfOverlays);
  std::cout << what << ": " << a.summary() << "\n";
  EXPECT_GE(a.points, 300) << what << ": " << a.summary();
  EXPECT_GE(a.fraction(), 0.9) << what << ": " << a.summary();
  for (const auto& [rock, n] : a.byRock)
    if (n[0] >= 5)
      EXPECT_GE(n[1], (n[0] + 1) / 2) << what << ": " << rock << " is not where the model has it: " << a.summary();
  return a;
}
}

TEST(ViewPlayback, StartsWithTheSouthernHalfCutAway)
{
  requireDisplay();
  const Session s = play("");
  EXPECT_TRUE(matchesBaseline(s.png, "TestViewCommand-start"));
  EXPECT_TRUE(s.state["cut"]["enabled"].get<bool>());
  const Vec3 origin = vec(s.state["cut"]["origin"]), normal = vec(s.state["cut"]["normal"]);
  EXPECT_NEAR(origin[1], 500, 1e-6);
  EXPECT_NEAR(normal[1], -1, 1e-9);
  EXPECT_EQ(s.state["gap"].get<double>(), 0.0);
  EXPECT_EQ(s.state["zscale"].get<double>(), 1.0);
  const Rocks rocks = mapRocks(Fig10);
  const Agreement a = checkShownRocks(s, rocks, "start");
  EXPECT_GE(a.byFace.count("section") ? a.byFace.at("section")[0] : 0, 100) << "the section is in sight";
}

TEST(ViewPlayback, DraggingThePlaneMovesTheSection)
{
  requireDisplay();
  const Session s = play("move-plane");
  EXPECT_TRUE(matchesBaseline(s.png, "TestViewCommand-move-plane"));
  // The plane moved north along its normal, away from the middle.
  const Vec3 origin = vec(s.state["cut"]["origin"]), normal = vec(s.state["cut"]["normal"]);
  EXPECT_TRUE(s.state["cut"]["enabled"].get<bool>());
  EXPECT_NEAR(normal[1], -1, 1e-6) << "dragging the plane keeps its normal";
  EXPECT_LT(dot(origin - Vec3{ 500, 500, -200 }, unit(normal)), -50) << "the plane did not move north: " << s.state;
  const Rocks rocks = mapRocks(Fig10);
  const Agreement a = checkShownRocks(s, rocks, "plane moved");
  ASSERT_TRUE(a.byFace.count("section"));
  EXPECT_GE(a.byFace.at("section")[0], 100) << "the section is in sight";
  // The check sees where the section is: the first picture, with the
  // section in the middle, does not show these rocks there.
  const Session start = play("");
  const std::vector<Face> faces = shownFaces(s.state, 20.0);
  std::vector<Face> section(faces.end() - 1, faces.end());
  const std::vector<Sample> samples = surfaceRocks(Fig10, section, 24, 20.0);
  const Agreement b = agreement(start.picture, Camera::fromState(s.state), section, samples, rocks, 1.0,
    sceneOf(s.state), clearOfOverlays);
  std::cout << "the first picture at the moved section: " << b.summary() << "\n";
  EXPECT_LT(b.fraction(), 0.8) << b.summary();
}

TEST(ViewPlayback, TheGapSliderPullsTheRocksApart)
{
  requireDisplay();
  // The session: key c (the cut off, so the whole block), then the slider.
  const Session s = play("gap");
  EXPECT_TRUE(matchesBaseline(s.png, "TestViewCommand-gap"));
  EXPECT_FALSE(s.state["cut"]["enabled"].get<bool>());
  const double gap = s.state["gap"].get<double>();
  EXPECT_GT(gap, 50) << s.state;
  EXPECT_LE(gap, 100) << "at most a quarter of the model's height: " << s.state;
  const Rocks rocks = mapRocks(Fig10);
  std::vector<int> byAge(rocks.names.size());
  for (std::size_t r = 0; r < rocks.names.size(); ++r)
    byAge[static_cast<std::size_t>(rocks.ages[r])] = static_cast<int>(r);
  // Down vertical lines through the model (clear of the legend and the
  // sliders): each rock right above background right above the rock one older.
  expectGapsInAgeOrder(s.picture, rocks, byAge, clearOfOverlays);
  // Without the gap (the whole block after key c alone) no column has
  // background between rocks.
  const Session whole = play("cut-off");
  const auto none = gapsBetweenRocks(whole.picture, rocks.colors, 0.0, 3, clearOfOverlays);
  int columns = 0;
  for (const auto& [pair, n] : none)
    columns += n;
  EXPECT_LE(columns, 2) << "the whole block already has gaps";
}

TEST(ViewPlayback, TheZScaleSliderMakesTheModelTaller)
{
  requireDisplay();
  const Session s = play("zscale");
  EXPECT_TRUE(matchesBaseline(s.png, "TestViewCommand-zscale"));
  const double zscale = s.state["zscale"].get<double>();
  EXPECT_GT(zscale, 1.4) << s.state;
  const Rocks rocks = mapRocks(Fig10);
  checkShownRocks(s, rocks, "z scale " + std::to_string(zscale));
  // Taller than in the first picture, from the same camera: the top of the
  // block is where the camera puts the top of the exaggerated block.
  const Session start = play("");
  EXPECT_EQ(s.state["camera"], start.state["camera"]);
  const auto rows = rockRows(s.picture, rocks.colors, 0.2, clearOfOverlays);
  const auto rows0 = rockRows(start.picture, rocks.colors, 0.2, clearOfOverlays);
  const double top = topOfBlock(s.state), top0 = topOfBlock(start.state);
  std::cout << "highest rock row " << rows[1] << " (the block's top at " << top << "), at first " << rows0[1]
            << " (" << top0 << ")\n";
  EXPECT_NEAR(rows[1], top, 4);
  EXPECT_NEAR(rows0[1], top0, 4);
  EXPECT_GT(rows[1] - rows0[1], 50) << "not taller";
}

TEST(ViewPlayback, KeyCShowsTheWholeBlock)
{
  requireDisplay();
  const Session s = play("cut-off");
  EXPECT_TRUE(matchesBaseline(s.png, "TestViewCommand-cut-off"));
  EXPECT_FALSE(s.state["cut"]["enabled"].get<bool>());
  const Rocks rocks = mapRocks(Fig10);
  const Agreement a = checkShownRocks(s, rocks, "cut off");
  // The southern half is there again: its south face is in sight.
  ASSERT_TRUE(a.byFace.count("south"));
  EXPECT_GE(a.byFace.at("south")[0], 100);
}
